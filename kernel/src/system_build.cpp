// Building a System: validating and adding bodies, shafts and elements, and
// finalize(): coordinates, sparse structure, assembly checks and consistent
// initial accelerations.
#include "system_impl.h"
#include "format_number.h"

#include "contact_stage.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

namespace motive {

namespace {

using detail::fmt;

bool is_rotation(const Mat3& R) {
  return R.allFinite() && (R.transpose() * R - Mat3::Identity()).norm() < 1e-6 && R.determinant() > 0;
}

void check_frame(const Frame& f, const std::string& element) {
  if (!f.origin_W.allFinite()) throw ModelError(element + ": the frame origin is not finite");
  if (!is_rotation(f.R_WF)) throw ModelError(element + ": the frame axes are not a right-handed orthonormal triad");
}

}  // namespace

// ---- SystemImpl building helpers ---------------------------------------

void SystemImpl::require_not_finalized(const char* what) const {
  if (finalized) throw ModelError(std::string(what) + ": the system is already finalized; build it before finalize()");
}

void SystemImpl::check_body(BodyId b, const std::string& element) const {
  if (b.index < 0 || b.index >= static_cast<int>(body_models.size()))
    throw ModelError(element + ": body index " + std::to_string(b.index) + " does not exist");
}

void SystemImpl::check_shaft(ShaftId s, const std::string& element) const {
  if (s.index < 0 || s.index >= static_cast<int>(shaft_models.size()))
    throw ModelError(element + ": shaft index " + std::to_string(s.index) + " does not exist");
}

ConstraintId SystemImpl::add(std::unique_ptr<Constraint> c) {
  require_not_finalized("add constraint");
  const std::string label = std::string(c->kind()) + " '" + c->name() + "'";
  for (const auto& other : constraints)
    if (other->name() == c->name()) throw ModelError(label + ": a constraint of that name exists already");
  for (const NodeRef& n : c->nodes()) {
    if (n.kind == NodeRef::Kind::Body) check_body(BodyId{n.index}, label);
    else check_shaft(ShaftId{n.index}, label);
  }
  constraints.push_back(std::move(c));
  return ConstraintId{static_cast<int>(constraints.size()) - 1};
}

ForceId SystemImpl::add(std::unique_ptr<ForceElement> f) {
  require_not_finalized("add force element");
  const std::string label = std::string(f->kind()) + " '" + f->name() + "'";
  for (const auto& other : forces)
    if (other->name() == f->name()) throw ModelError(label + ": a force element of that name exists already");
  for (const NodeRef& n : f->nodes()) {
    if (n.kind == NodeRef::Kind::Body) check_body(BodyId{n.index}, label);
    else check_shaft(ShaftId{n.index}, label);
  }
  forces.push_back(std::move(f));
  return ForceId{static_cast<int>(forces.size()) - 1};
}

// ---- finalize ----------------------------------------------------------

void SystemImpl::map_elements() {
  n = 0;
  for (auto& b : body_models) b.offset = b.fixed ? -1 : (n += 6) - 6;
  for (auto& s : shaft_models) s.offset = s.fixed ? -1 : (n += 1) - 1;

  auto map_nodes = [this](std::span<const NodeRef> nodes, ElementMap& map) {
    map.coord.clear();
    for (const NodeRef& node : nodes) {
      const int off = node.kind == NodeRef::Kind::Body ? body_models[node.index].offset : shaft_models[node.index].offset;
      for (int k = 0; k < node.local_size(); ++k) map.coord.push_back(off < 0 ? -1 : off + k);
    }
    map.cols = static_cast<int>(map.coord.size());
  };
  std::size_t data = 0;
  m = 0;
  constraint_maps.assign(constraints.size(), {});
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    ElementMap& map = constraint_maps[i];
    map_nodes(constraints[i]->nodes(), map);
    map.rows = constraints[i]->num_equations();
    map.first_equation = m;
    m += map.rows;
    map.data = data;
    data += static_cast<std::size_t>(map.rows) * (map.cols + 2);
    bool any_free = false;
    for (int c : map.coord) any_free |= c >= 0;
    if (!any_free)
      throw ModelError(std::string(constraints[i]->kind()) + " '" + constraints[i]->name() +
                       "': connects only fixed bodies; nothing it constrains can move");
  }
  force_maps.assign(forces.size(), {});
  for (std::size_t i = 0; i < forces.size(); ++i) {
    ElementMap& map = force_maps[i];
    map_nodes(forces[i]->nodes(), map);
    map.data = data;
    data += static_cast<std::size_t>(map.cols) * (1 + 2 * map.cols);
  }
  arena.assign(data, 0.0);
}

void SystemImpl::finalize() {
  require_not_finalized("finalize");
  // every body's inertia, with the masses added to it, positive definite
  for (const BodyModel& b : body_models) {
    if (b.fixed) continue;
    const Vec3 p = Eigen::SelfAdjointEigenSolver<Mat3>(b.inertia).eigenvalues();
    if (!(p.minCoeff() > 0))
      throw ModelError("body '" + b.name + "': inertia with the masses added to it must be positive definite "
                       "(principal moments " + fmt(p[0]) + ", " + fmt(p[1]) + ", " + fmt(p[2]) + " kg m^2)");
  }
  // contact: its proxies join the force elements before the pattern is built
  if (contact) contact->build(*this);
  map_elements();

  // the entries of the KKT matrix: mass blocks, force element blocks with
  // Jacobians, constraint rows
  std::vector<std::pair<int, int>> entries;
  for (const auto& b : body_models)
    if (b.offset >= 0)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) entries.emplace_back(b.offset + i, b.offset + j);
  for (std::size_t f = 0; f < forces.size(); ++f) {
    if (!forces[f]->has_jacobian()) continue;
    for (int ci : force_maps[f].coord)
      for (int cj : force_maps[f].coord)
        if (ci >= 0 && cj >= 0) entries.emplace_back(ci, cj);
  }
  for (const auto& map : constraint_maps)
    for (int r = 0; r < map.rows; ++r)
      for (int c : map.coord)
        if (c >= 0) entries.emplace_back(n + map.first_equation + r, c);
  kkt.build(n, m, entries);
  ldl.analyze(kkt.size(), kkt.col_ptr(), kkt.row_idx());

  // slots: where each entry lives in the factor's layout (SparseLdl's
  // panels), so that the factorization copies the assembled matrix in whole
  const std::vector<int>& layout = ldl.layout_slots();
  auto in_layout = [&](int kkt_slot) { return kkt_slot < 0 ? -1 : layout[kkt_slot]; };
  for (std::size_t f = 0; f < forces.size(); ++f) {
    ElementMap& map = force_maps[f];
    map.slots.assign(static_cast<std::size_t>(map.cols) * map.cols, -1);
    if (!forces[f]->has_jacobian()) continue;
    for (int r = 0; r < map.cols; ++r)
      for (int c = 0; c < map.cols; ++c)
        if (map.coord[r] >= 0 && map.coord[c] >= 0)
          map.slots[r * map.cols + c] = in_layout(kkt.upper_slot(map.coord[r], map.coord[c]));
  }
  for (ElementMap& map : constraint_maps) {
    map.slots.assign(static_cast<std::size_t>(map.rows) * map.cols, -1);
    for (int r = 0; r < map.rows; ++r)
      for (int c = 0; c < map.cols; ++c)
        if (map.coord[c] >= 0) map.slots[r * map.cols + c] = in_layout(kkt.slot(n + map.first_equation + r, map.coord[c]));
  }
  base_values.assign(ldl.layout_size(), 0.0);
  values = base_values;
  mass_slots.clear();
  for (const auto& b : body_models) {
    if (b.offset < 0) continue;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        const int s = in_layout(kkt.upper_slot(b.offset + r, b.offset + c));
        mass_slots.push_back(s);
        if (s < 0) continue;
        if (r < 3 && c < 3 && r == c) base_values[s] += b.mass;
        if (r >= 3 && c >= 3) base_values[s] += b.inertia(r - 3, c - 3);
      }
  }
  for (const auto& s : shaft_models)
    if (s.offset >= 0) base_values[in_layout(kkt.slot(s.offset, s.offset))] += s.inertia;
  equation_diag_slots.resize(m);
  for (int e = 0; e < m; ++e) equation_diag_slots[e] = in_layout(kkt.slot(n + e, n + e));
  // inverse of the mass matrix diagonal, to scale each equation's regularization
  inverse_mass_diagonal.resize(n);
  for (const auto& b : body_models)
    if (b.offset >= 0)
      for (int i = 0; i < 6; ++i) inverse_mass_diagonal[b.offset + i] = 1 / (i < 3 ? b.mass : b.inertia(i - 3, i - 3));
  for (const auto& s : shaft_models)
    if (s.offset >= 0) inverse_mass_diagonal[s.offset] = 1 / s.inertia;

  equation_is_velocity.assign(m, 0);
  lo.assign(m, -std::numeric_limits<double>::infinity());
  hi.assign(m, std::numeric_limits<double>::infinity());
  bounded_equations.clear();
  bounded_constraints.clear();
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const ElementMap& map = constraint_maps[i];
    for (int r = 0; r < map.rows; ++r)
      equation_is_velocity[map.first_equation + r] = constraints[i]->level(r) == Constraint::Level::Velocity;
    double l[64], h[64];
    if (map.rows <= 64 && constraints[i]->multiplier_bounds(time, l, h)) {
      bounded_constraints.push_back(static_cast<int>(i));
      for (int r = 0; r < map.rows; ++r) bounded_equations.push_back(map.first_equation + r);
    }
  }
  slip.assign(m, SlipMode::Locked);

  const int N = n + m;
  vdot = Eigen::VectorXd::Zero(n);
  accel = Eigen::VectorXd::Zero(n);
  lambda = Eigen::VectorXd::Zero(m);
  force.resize(n);
  residual.resize(N);
  rhs_perm.resize(N);
  rhs_perm2.resize(N);
  kkt_rhs.resize(N);
  equation_eps = Eigen::VectorXd::Zero(m);
  velocity.resize(n);
  constraint_rhs.resize(m);
  constraint_value.resize(m);
  p0.resize(bodies.size());
  q0.resize(bodies.size());
  angle0.resize(shafts.size());
  vel0.resize(n);
  vdot0.resize(n);
  accel0.resize(n);
  dq.resize(n);
  dq_corr = Eigen::VectorXd::Zero(n);
  projection.resize(N);
  fd_plus.resize(m);
  fd_minus.resize(m);
  find_cyclic_coordinates();
  build_assembly_lists();
  finalized = true;

  check_assembly();
  compute_initial_accelerations();
}

void SystemImpl::check_assembly() {
  gather_velocity(velocity);
  evaluate_constraints();
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const ElementMap& map = constraint_maps[i];
    for (int r = 0; r < map.rows; ++r) {
      const int e = map.first_equation + r;
      if (equation_is_velocity[e]) continue;
      const double v = arena[map.data + r];
      if (!(std::abs(v) <= 1e-6)) {
        std::string bodies_named;
        for (const NodeRef& node : constraints[i]->nodes())
          if (node.kind == NodeRef::Kind::Body)
            bodies_named += (bodies_named.empty() ? "'" : " and '") + body_models[node.index].name + "'";
        finalized = false;
        throw ModelError(std::string(constraints[i]->kind()) + " '" + constraints[i]->name() + "': equation " +
                         std::to_string(r) + " is violated by " + fmt(v) + " at assembly; its frames on " +
                         bodies_named + " do not satisfy the joint (points apart or axes misaligned)");
      }
    }
  }
}

// ---- System: building --------------------------------------------------

System::System() : impl_(std::make_unique<SystemImpl>()) {
  BodySpec ground;
  ground.name = "ground";
  ground.fixed = true;
  add_body(ground);
}
System::~System() = default;
System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;

void System::set_gravity(const Vec3& g) {
  if (!g.allFinite()) throw ModelError("set_gravity: gravity must be finite");
  impl_->gravity_W = g;
}
const Vec3& System::gravity() const { return impl_->gravity_W; }

BodyId System::add_body(const BodySpec& spec) {
  auto& s = *impl_;
  s.require_not_finalized("add_body");
  const std::string label = "body '" + spec.name + "'";
  for (const auto& b : s.body_models)
    if (b.name == spec.name) throw ModelError(label + ": a body of that name exists already");
  if (!s.body_models.empty() || !spec.fixed) {
    if (!(spec.mass > 0) || !std::isfinite(spec.mass))
      throw ModelError(label + ": mass must be a finite number > 0 kg, got " + fmt(spec.mass));
    const Mat3& J = spec.inertia_B;
    if (!J.allFinite() || (J - J.transpose()).norm() > 1e-9 * (1 + J.norm()))
      throw ModelError(label + ": inertia must be a finite symmetric matrix");
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(J);
    const Vec3 p = eig.eigenvalues();
    // positive semidefinite here: add_body_mass may complete it (a spindle
    // whose wheel and tire carry its inertia, as Chrono's ChWheel and ChTire
    // add theirs to the spindle body); finalize() requires the sum definite
    if (!(p.minCoeff() >= -1e-12 * (1 + J.norm())))
      throw ModelError(label + ": inertia must be positive definite (principal moments " + fmt(p[0]) + ", " +
                       fmt(p[1]) + ", " + fmt(p[2]) + " kg m^2)");
    // The triangle inequality I1 + I2 >= I3 of a real body is not required:
    // Chrono's vehicle data rounds many planar parts' inertias below it, the
    // dynamics is well posed for any positive definite inertia, and Motive
    // reads those files with their numbers unchanged.
  }
  if (!spec.position_W.allFinite() || !spec.velocity_W.allFinite() || !spec.angular_velocity_B.allFinite() ||
      !spec.orientation_WB.coeffs().allFinite() || spec.orientation_WB.norm() < 1e-12)
    throw ModelError(label + ": initial position, orientation and velocities must be finite");
  BodyModel model{spec.name, spec.mass, spec.inertia_B, spec.fixed, -1};
  BodyKinematics k;
  k.p_W = spec.position_W;
  k.q_WB = spec.orientation_WB.normalized();
  k.R_WB = k.q_WB.toRotationMatrix();
  k.v_W = spec.fixed ? Vec3::Zero() : spec.velocity_W;
  k.w_B = spec.fixed ? Vec3::Zero() : spec.angular_velocity_B;
  s.body_models.push_back(model);
  s.bodies.push_back(k);
  s.body_loads.push_back(Vec6::Zero());
  return BodyId{static_cast<int>(s.bodies.size()) - 1};
}

ShaftId System::add_shaft(const ShaftSpec& spec) {
  auto& s = *impl_;
  s.require_not_finalized("add_shaft");
  const std::string label = "shaft '" + spec.name + "'";
  for (const auto& m : s.shaft_models)
    if (m.name == spec.name) throw ModelError(label + ": a shaft of that name exists already");
  if (!(spec.inertia > 0) || !std::isfinite(spec.inertia))
    throw ModelError(label + ": inertia must be a finite number > 0 kg m^2, got " + fmt(spec.inertia));
  if (!std::isfinite(spec.angle) || !std::isfinite(spec.speed))
    throw ModelError(label + ": initial angle and speed must be finite");
  s.shaft_models.push_back({spec.name, spec.inertia, spec.fixed, -1});
  s.shafts.push_back({spec.angle, spec.fixed ? 0.0 : spec.speed});
  s.shaft_loads.push_back(0.0);
  return ShaftId{static_cast<int>(s.shafts.size()) - 1};
}

void System::set_body_velocity(BodyId b, const Vec3& v_W, const Vec3& w_B) {
  auto& s = *impl_;
  s.require_not_finalized("set_body_velocity");
  s.check_body(b, "set_body_velocity");
  const std::string label = "body '" + s.body_models[b.index].name + "'";
  if (s.body_models[b.index].fixed) throw ModelError(label + ": a fixed body has no velocity to set");
  if (!v_W.allFinite() || !w_B.allFinite()) throw ModelError(label + ": initial velocities must be finite");
  s.bodies[b.index].v_W = v_W;
  s.bodies[b.index].w_B = w_B;
}

void System::add_body_mass(BodyId b, double mass, const Mat3& inertia_B) {
  auto& s = *impl_;
  s.require_not_finalized("add_body_mass");
  s.check_body(b, "add_body_mass");
  BodyModel& model = s.body_models[b.index];
  const std::string label = "body '" + model.name + "'";
  if (model.fixed) throw ModelError(label + ": a fixed body carries no added mass");
  if (!(mass >= 0) || !std::isfinite(mass))
    throw ModelError(label + ": added mass must be a finite number >= 0 kg, got " + fmt(mass));
  if (!inertia_B.allFinite() || (inertia_B - inertia_B.transpose()).norm() > 1e-9 * (1 + inertia_B.norm()))
    throw ModelError(label + ": added inertia must be a finite symmetric matrix");
  const double smallest = Eigen::SelfAdjointEigenSolver<Mat3>(inertia_B).eigenvalues().minCoeff();
  if (smallest < -1e-12 * (1 + inertia_B.norm()))
    throw ModelError(label + ": added inertia must be positive semidefinite (smallest principal moment " +
                     fmt(smallest) + " kg m^2)");
  model.mass += mass;
  model.inertia += inertia_B;
}

void System::set_shaft_speed(ShaftId id, double speed) {
  auto& s = *impl_;
  s.require_not_finalized("set_shaft_speed");
  if (id.index < 0 || id.index >= static_cast<int>(s.shafts.size()))
    throw ModelError("set_shaft_speed: no shaft " + std::to_string(id.index));
  const std::string label = "shaft '" + s.shaft_models[id.index].name + "'";
  if (s.shaft_models[id.index].fixed) throw ModelError(label + ": a fixed shaft has no speed to set");
  if (!std::isfinite(speed)) throw ModelError(label + ": initial speed must be finite");
  s.shafts[id.index].speed = speed;
}

void System::set_shaft_inertia(ShaftId id, double inertia) {
  auto& s = *impl_;
  s.require_not_finalized("set_shaft_inertia");
  if (id.index < 0 || id.index >= static_cast<int>(s.shafts.size()))
    throw ModelError("set_shaft_inertia: no shaft " + std::to_string(id.index));
  ShaftModel& model = s.shaft_models[id.index];
  const std::string label = "shaft '" + model.name + "'";
  if (model.fixed) throw ModelError(label + ": a fixed shaft has no inertia to set");
  if (!(inertia > 0) || !std::isfinite(inertia))
    throw ModelError(label + ": inertia must be a finite number > 0 kg m^2, got " + fmt(inertia));
  model.inertia = inertia;
}

namespace {
std::unique_ptr<Constraint> joint(SystemImpl& s, detail::JointType type, const char* kind, const std::string& name,
                                  BodyId a, BodyId c, const JointFrames& f) {
  const std::string label = std::string(kind) + " '" + name + "'";
  s.check_body(a, label);
  s.check_body(c, label);
  if (a == c) throw ModelError(label + ": joins body '" + s.body_models[a.index].name + "' to itself");
  check_frame(f.on_A, label);
  check_frame(f.on_C, label);
  return detail::make_joint(type, name, a, s.pose(a), c, s.pose(c), f);
}
}  // namespace

ConstraintId System::add_lock(const std::string& name, BodyId a, BodyId c, const JointFrames& f) {
  return impl_->add(joint(*impl_, detail::JointType::Lock, "lock", name, a, c, f));
}
ConstraintId System::add_spherical(const std::string& name, BodyId a, BodyId c, const JointFrames& f) {
  return impl_->add(joint(*impl_, detail::JointType::Spherical, "spherical", name, a, c, f));
}
ConstraintId System::add_revolute(const std::string& name, BodyId a, BodyId c, const JointFrames& f) {
  return impl_->add(joint(*impl_, detail::JointType::Revolute, "revolute", name, a, c, f));
}
ConstraintId System::add_prismatic(const std::string& name, BodyId a, BodyId c, const JointFrames& f) {
  return impl_->add(joint(*impl_, detail::JointType::Prismatic, "prismatic", name, a, c, f));
}
ConstraintId System::add_cylindrical(const std::string& name, BodyId a, BodyId c, const JointFrames& f) {
  return impl_->add(joint(*impl_, detail::JointType::Cylindrical, "cylindrical", name, a, c, f));
}
ConstraintId System::add_universal(const std::string& name, BodyId a, BodyId c, const JointFrames& f) {
  return impl_->add(joint(*impl_, detail::JointType::Universal, "universal", name, a, c, f));
}
ConstraintId System::add_point_on_plane(const std::string& name, BodyId a, BodyId c, const JointFrames& f) {
  return impl_->add(joint(*impl_, detail::JointType::PointOnPlane, "point-on-plane", name, a, c, f));
}

ConstraintId System::add_distance(const std::string& name, BodyId a, const Vec3& pa, BodyId c, const Vec3& pc,
                                  std::optional<double> distance) {
  auto& s = *impl_;
  const std::string label = "distance '" + name + "'";
  s.check_body(a, label);
  s.check_body(c, label);
  if (a == c) throw ModelError(label + ": joins a body to itself");
  if (!pa.allFinite() || !pc.allFinite()) throw ModelError(label + ": points must be finite");
  const double d = distance.value_or((pc - pa).norm());
  if (!(d > 0) || !std::isfinite(d)) throw ModelError(label + ": the distance must be > 0 m, got " + fmt(d));
  return s.add(detail::make_distance(name, a, s.pose(a), pa, c, s.pose(c), pc, d));
}

ConstraintId System::add_revolute_spherical(const std::string& name, BodyId a, const Vec3& pa, const Vec3& axis,
                                            BodyId c, const Vec3& pc) {
  auto& s = *impl_;
  const std::string label = "revolute-spherical '" + name + "'";
  s.check_body(a, label);
  s.check_body(c, label);
  if (!pa.allFinite() || !pc.allFinite() || !(axis.norm() > 0)) throw ModelError(label + ": points and axis must be finite and the axis non-zero");
  if (!((pc - pa).norm() > 0)) throw ModelError(label + ": the revolute and spherical points coincide; the link has no length");
  return s.add(detail::make_revolute_spherical(name, a, s.pose(a), pa, axis, c, s.pose(c), pc));
}

ConstraintId System::add_revolute_translational(const std::string& name, BodyId a, const Vec3& pa, const Vec3& axis,
                                                BodyId c, const Vec3& pc, const Vec3& slide) {
  auto& s = *impl_;
  const std::string label = "revolute-translational '" + name + "'";
  s.check_body(a, label);
  s.check_body(c, label);
  if (!pa.allFinite() || !pc.allFinite() || !(axis.norm() > 0) || !(slide.norm() > 0))
    throw ModelError(label + ": points and directions must be finite and non-zero");
  return s.add(detail::make_revolute_translational(name, a, s.pose(a), pa, axis, c, s.pose(c), pc, slide));
}

namespace {
ConstraintId actuator(SystemImpl& s, detail::ActuatorType type, const char* kind, const std::string& name, BodyId a,
                      BodyId c, const Frame& f, TimeFunction fn) {
  const std::string label = std::string(kind) + " '" + name + "'";
  s.check_body(a, label);
  s.check_body(c, label);
  check_frame(f, label);
  if (!fn.value || !fn.rate) throw ModelError(label + ": the motion function is empty");
  return s.add(detail::make_actuator(type, name, a, s.pose(a), c, s.pose(c), f, std::move(fn)));
}
}  // namespace

ConstraintId System::add_rotation_actuator(const std::string& name, BodyId a, BodyId c, const Frame& f,
                                           TimeFunction angle) {
  return actuator(*impl_, detail::ActuatorType::RotationAngle, "rotation actuator", name, a, c, f, std::move(angle));
}
ConstraintId System::add_rotation_speed_actuator(const std::string& name, BodyId a, BodyId c, const Frame& f,
                                                 TimeFunction speed) {
  return actuator(*impl_, detail::ActuatorType::RotationSpeed, "rotation speed actuator", name, a, c, f,
                  std::move(speed));
}
ConstraintId System::add_linear_actuator(const std::string& name, BodyId a, BodyId c, const Frame& f,
                                         TimeFunction displacement) {
  return actuator(*impl_, detail::ActuatorType::LinearDisplacement, "linear actuator", name, a, c, f,
                  std::move(displacement));
}

ForceId System::add_spring_damper(const SpringDamperSpec& spec) {
  auto& s = *impl_;
  const std::string label = "spring-damper '" + spec.name + "'";
  s.check_body(spec.body_A, label);
  s.check_body(spec.body_C, label);
  return s.add(detail::make_spring_damper(spec, s.pose(spec.body_A), s.pose(spec.body_C)));
}
ForceId System::add_rotational_spring_damper(const RotationalSpringDamperSpec& spec) {
  auto& s = *impl_;
  const std::string label = "rotational spring-damper '" + spec.name + "'";
  s.check_body(spec.body_A, label);
  s.check_body(spec.body_C, label);
  check_frame(spec.frame, label);
  return s.add(detail::make_rotational_spring_damper(spec, s.pose(spec.body_A), s.pose(spec.body_C)));
}
ForceId System::add_bushing(const BushingSpec& spec) {
  auto& s = *impl_;
  const std::string label = "bushing '" + spec.name + "'";
  s.check_body(spec.body_A, label);
  s.check_body(spec.body_C, label);
  check_frame(spec.frame, label);
  return s.add(detail::make_bushing(spec, s.pose(spec.body_A), s.pose(spec.body_C)));
}

ConstraintId System::add_gear(const std::string& name, ShaftId in, ShaftId out, double ratio) {
  impl_->check_shaft(in, "gear '" + name + "'");
  impl_->check_shaft(out, "gear '" + name + "'");
  return impl_->add(detail::make_shaft_linear_coupling(name, "gear", {NodeRef::shaft(in), NodeRef::shaft(out)},
                                                       {ratio, -1.0}, std::nullopt));
}
ConstraintId System::add_planetary(const std::string& name, ShaftId s1, ShaftId s2, ShaftId s3, double r1, double r2,
                                   double r3) {
  for (ShaftId s : {s1, s2, s3}) impl_->check_shaft(s, "planetary '" + name + "'");
  return impl_->add(detail::make_shaft_linear_coupling(
      name, "planetary", {NodeRef::shaft(s1), NodeRef::shaft(s2), NodeRef::shaft(s3)}, {r1, r2, r3}, std::nullopt));
}
ConstraintId System::add_clutch(const std::string& name, ShaftId s1, ShaftId s2, double max_torque) {
  impl_->check_shaft(s1, "clutch '" + name + "'");
  impl_->check_shaft(s2, "clutch '" + name + "'");
  return impl_->add(detail::make_clutch(name, s1, s2, max_torque));
}
void System::set_clutch_modulation(ConstraintId clutch, double modulation) {
  if (clutch.index < 0 || clutch.index >= num_constraints()) throw ModelError("set_clutch_modulation: no such constraint");
  detail::set_clutch_modulation(*impl_->constraints[clutch.index], modulation);
}
ConstraintId System::add_rotational_brake(const std::string& name, BodyId a, BodyId c, const Vec3& axis_W,
                                          double max_torque) {
  auto& s = *impl_;
  const std::string label = "rotational brake '" + name + "'";
  s.check_body(a, label);
  s.check_body(c, label);
  if (a == c) throw ModelError(label + ": body A and body C must differ");
  return s.add(detail::make_rotational_brake(name, a, s.pose(a), c, axis_W, max_torque));
}

ConstraintId System::add_shaft_speed_motor(const std::string& name, ShaftId shaft, std::optional<ShaftId> reference,
                                           TimeFunction speed) {
  impl_->check_shaft(shaft, "shaft speed motor '" + name + "'");
  std::vector<NodeRef> nodes{NodeRef::shaft(shaft)};
  std::vector<double> ratios{1.0};
  if (reference) {
    impl_->check_shaft(*reference, "shaft speed motor '" + name + "'");
    nodes.push_back(NodeRef::shaft(*reference));
    ratios.push_back(-1.0);
  }
  return impl_->add(detail::make_shaft_linear_coupling(name, "shaft speed motor", std::move(nodes), std::move(ratios),
                                                       std::move(speed)));
}
ConstraintId System::add_shaft_body_coupling(const std::string& name, ShaftId shaft, BodyId a, BodyId c,
                                             const Vec3& axis_W) {
  auto& s = *impl_;
  const std::string label = "shaft-body coupling '" + name + "'";
  s.check_shaft(shaft, label);
  s.check_body(a, label);
  s.check_body(c, label);
  if (a == c) throw ModelError(label + ": body A and body C must differ");
  return s.add(detail::make_shaft_body_coupling(name, shaft, a, s.pose(a), c, axis_W));
}
ForceId System::add_shaft_torsion(const std::string& name, ShaftId shaft, std::optional<ShaftId> other,
                                  double stiffness, double damping) {
  auto& s = *impl_;
  s.check_shaft(shaft, "shaft torsion '" + name + "'");
  double free_angle = s.shafts[shaft.index].angle;
  if (other) {
    s.check_shaft(*other, "shaft torsion '" + name + "'");
    free_angle -= s.shafts[other->index].angle;
  }
  return s.add(detail::make_shaft_torsion(name, shaft, other, stiffness, damping, free_angle));
}

ConstraintId System::add_constraint(std::unique_ptr<Constraint> c) {
  if (!c) throw ModelError("add_constraint: null constraint");
  return impl_->add(std::move(c));
}
ForceId System::add_force_element(std::unique_ptr<ForceElement> f) {
  if (!f) throw ModelError("add_force_element: null force element");
  return impl_->add(std::move(f));
}

void System::set_integrator(const IntegratorSettings& s) {
  if (!(s.rho_infinity >= 0 && s.rho_infinity <= 1))
    throw ModelError("integrator: rho_infinity must be in [0, 1], got " + fmt(s.rho_infinity));
  if (s.max_iterations < 1) throw ModelError("integrator: max_iterations must be >= 1");
  if (!(s.tolerance > 0)) throw ModelError("integrator: tolerance must be > 0");
  if (s.threads < 1 || s.threads > 256)
    throw ModelError("integrator: threads must be in 1..256, got " + std::to_string(s.threads));
  if (s.threads != impl_->settings.threads || (s.threads > 1 && !impl_->team))
    impl_->team = s.threads > 1 ? std::make_unique<ThreadTeam>(s.threads) : nullptr;
  impl_->settings = s;
}
const IntegratorSettings& System::integrator() const { return impl_->settings; }
void System::finalize() { impl_->finalize(); }
bool System::finalized() const { return impl_->finalized; }
void System::step(double h) { impl_->step(h); }
double System::time() const { return impl_->time; }

}  // namespace motive
