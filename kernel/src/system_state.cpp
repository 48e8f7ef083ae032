// State access of System: kinematics, reactions, energies, momenta,
// violations, checkpoints, loads set by outside systems.
#include "system_impl.h"
#include "contact_stage.h"

#include <cmath>

namespace motive {

namespace {
template <class Id>
void check_index(Id id, int count, const char* what) {
  if (id.index < 0 || id.index >= count)
    throw ModelError(std::string(what) + " index " + std::to_string(id.index) + " does not exist");
}
}  // namespace

int System::num_bodies() const { return static_cast<int>(impl_->bodies.size()); }
int System::num_shafts() const { return static_cast<int>(impl_->shafts.size()); }
int System::num_constraints() const { return static_cast<int>(impl_->constraints.size()); }
int System::num_constraint_equations() const {
  int m = 0;
  for (const auto& c : impl_->constraints) m += c->num_equations();
  return m;
}
int System::num_force_elements() const { return static_cast<int>(impl_->forces.size()); }
int System::num_coordinates() const {
  int n = 0;
  for (const auto& b : impl_->body_models) n += b.fixed ? 0 : 6;
  for (const auto& s : impl_->shaft_models) n += s.fixed ? 0 : 1;
  return n;
}

const BodyKinematics& System::body(BodyId b) const {
  check_index(b, num_bodies(), "body");
  return impl_->bodies[b.index];
}
const std::string& System::body_name(BodyId b) const {
  check_index(b, num_bodies(), "body");
  return impl_->body_models[b.index].name;
}
double System::body_mass(BodyId b) const {
  check_index(b, num_bodies(), "body");
  return impl_->body_models[b.index].mass;
}
bool System::body_fixed(BodyId b) const {
  check_index(b, num_bodies(), "body");
  return impl_->body_models[b.index].fixed;
}
const Mat3& System::body_inertia(BodyId b) const {
  check_index(b, num_bodies(), "body");
  return impl_->body_models[b.index].inertia;
}
Vec3 System::body_acceleration_W(BodyId b) const {
  check_index(b, num_bodies(), "body");
  const int o = impl_->body_models[b.index].offset;
  return (o < 0 || !impl_->finalized) ? Vec3::Zero() : Vec3(impl_->vdot.segment<3>(o));
}
Vec3 System::body_angular_acceleration_B(BodyId b) const {
  check_index(b, num_bodies(), "body");
  const int o = impl_->body_models[b.index].offset;
  return (o < 0 || !impl_->finalized) ? Vec3::Zero() : Vec3(impl_->vdot.segment<3>(o + 3));
}
const ShaftKinematics& System::shaft(ShaftId s) const {
  check_index(s, num_shafts(), "shaft");
  return impl_->shafts[s.index];
}
double System::shaft_acceleration(ShaftId s) const {
  check_index(s, num_shafts(), "shaft");
  const int o = impl_->shaft_models[s.index].offset;
  return (o < 0 || !impl_->finalized) ? 0.0 : impl_->vdot[o];
}
const std::string& System::shaft_name(ShaftId s) const {
  check_index(s, num_shafts(), "shaft");
  return impl_->shaft_models[s.index].name;
}
const Constraint& System::constraint(ConstraintId c) const {
  check_index(c, num_constraints(), "constraint");
  return *impl_->constraints[c.index];
}
const ForceElement& System::force_element(ForceId f) const {
  check_index(f, num_force_elements(), "force element");
  return *impl_->forces[f.index];
}

std::vector<double> System::multipliers(ConstraintId c) const {
  check_index(c, num_constraints(), "constraint");
  if (!impl_->finalized) return std::vector<double>(impl_->constraints[c.index]->num_equations(), 0.0);
  const ElementMap& map = impl_->constraint_maps[c.index];
  const auto seg = impl_->lambda.segment(map.first_equation, map.rows);
  return {seg.begin(), seg.end()};
}

Reaction System::reaction(ConstraintId c) const {
  check_index(c, num_constraints(), "constraint");
  const auto& s = *impl_;
  if (!s.finalized) return {};
  const Constraint& con = *s.constraints[c.index];
  const ElementMap& map = s.constraint_maps[c.index];
  std::vector<double> block(static_cast<std::size_t>(map.rows) * (map.cols + 2), 0.0);
  ConstraintOutput out{block.data(), block.data() + map.rows, block.data() + map.rows + map.rows * map.cols, map.cols};
  const KinematicsView kin = s.view();
  con.evaluate(kin, out);
  // the last body node is C; its generalized constraint force is -J_C^T lambda
  const auto nodes = con.nodes();
  int col = 0, c_col = -1, c_body = -1;
  for (const NodeRef& node : nodes) {
    if (node.kind == NodeRef::Kind::Body) {
      c_col = col;
      c_body = node.index;
    }
    col += node.local_size();
  }
  if (c_body < 0) return {};
  Vec6 Q = Vec6::Zero();
  for (int r = 0; r < map.rows; ++r)
    for (int k = 0; k < 6; ++k) Q[k] -= out.J(r, c_col + k) * s.lambda[map.first_equation + r];
  const BodyKinematics& C = s.bodies[c_body];
  const Vec3 point = detail::reaction_point_W(con, kin);
  Reaction result;
  result.force_W = Q.head<3>();
  result.torque_W = C.R_WB * Q.tail<3>() - (point - C.p_W).cross(result.force_W);
  return result;
}

Eigen::VectorXd System::force_on_node(ForceId f, int node) const {
  check_index(f, num_force_elements(), "force element");
  const ForceElement& fe = *impl_->forces[f.index];
  const auto nodes = fe.nodes();
  if (node < 0 || node >= static_cast<int>(nodes.size())) throw ModelError("force_on_node: no such node");
  int cols = 0, start = 0;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (i == node) start = cols;
    cols += nodes[i].local_size();
  }
  std::vector<double> block(static_cast<std::size_t>(cols) * (1 + 2 * cols), 0.0);
  ForceOutput out{block.data(), block.data() + cols, block.data() + cols + cols * cols, cols};
  fe.evaluate(impl_->view(), out);
  return Eigen::Map<Eigen::VectorXd>(block.data() + start, nodes[node].local_size());
}

namespace {
template <class List>
auto find_named(const List& list, const std::string& name) -> std::optional<int> {
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i]->name() == name) return static_cast<int>(i);
  return std::nullopt;
}
}  // namespace

std::optional<BodyId> System::find_body(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->body_models.size(); ++i)
    if (impl_->body_models[i].name == name) return BodyId{static_cast<int>(i)};
  return std::nullopt;
}
std::optional<ShaftId> System::find_shaft(const std::string& name) const {
  for (std::size_t i = 0; i < impl_->shaft_models.size(); ++i)
    if (impl_->shaft_models[i].name == name) return ShaftId{static_cast<int>(i)};
  return std::nullopt;
}
std::optional<ConstraintId> System::find_constraint(const std::string& name) const {
  if (auto i = find_named(impl_->constraints, name)) return ConstraintId{*i};
  return std::nullopt;
}
std::optional<ForceId> System::find_force_element(const std::string& name) const {
  if (auto i = find_named(impl_->forces, name)) return ForceId{*i};
  return std::nullopt;
}

double System::kinetic_energy() const { return impl_->kinetic_energy(); }

double System::gravity_potential_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i)
    if (!impl_->body_models[i].fixed) e -= impl_->body_models[i].mass * impl_->gravity_W.dot(impl_->bodies[i].p_W);
  return e;
}

double System::elastic_potential_energy() const {
  double e = 0;
  const KinematicsView kin = impl_->view();
  for (const auto& f : impl_->forces) e += f->potential_energy(kin);
  return e;
}

Vec3 System::linear_momentum_W() const {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i)
    if (!impl_->body_models[i].fixed) p += impl_->body_models[i].mass * impl_->bodies[i].v_W;
  return p;
}

Vec3 System::angular_momentum_W(const Vec3& about_W) const {
  Vec3 L = Vec3::Zero();
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    const BodyModel& bm = impl_->body_models[i];
    if (bm.fixed) continue;
    const BodyKinematics& b = impl_->bodies[i];
    L += (b.p_W - about_W).cross(bm.mass * b.v_W) + b.R_WB * (bm.inertia * b.w_B);
  }
  return L;
}

double System::position_violation() const {
  auto& s = *impl_;
  if (!s.finalized) return 0;
  s.gather_velocity(s.velocity);
  s.evaluate_constraints();
  double sum = 0;
  for (int e = 0; e < s.m; ++e)
    if (!s.equation_is_velocity[e]) sum += s.constraint_value[e] * s.constraint_value[e];
  return std::sqrt(sum);
}

double System::velocity_violation() const {
  auto& s = *impl_;
  if (!s.finalized) return 0;
  s.gather_velocity(s.velocity);
  s.evaluate_constraints();
  double sum = 0;
  for (int e = 0; e < s.m; ++e)
    if (s.slip[e] == SlipMode::Locked) sum += s.constraint_rhs[e] * s.constraint_rhs[e];
  return std::sqrt(sum);
}

int System::last_iterations() const { return impl_->last_iterations; }

StepStatistics System::step_statistics() const { return impl_->step_statistics; }

KernelTimings System::kernel_timings() const { return impl_->timings; }

SolverStatistics System::solver_statistics() const {
  if (!impl_->finalized) return {};
  const auto& ldl = impl_->ldl;
  return {impl_->kkt.size(), static_cast<long>(impl_->kkt.row_idx().size()), static_cast<long>(ldl.nnz_L()),
          ldl.group_rows(0) + ldl.group_rows(1), ldl.split_work_fraction()};
}

std::vector<double> System::save_state() const {
  const auto& s = *impl_;
  std::vector<double> out{s.time};
  for (const auto& b : s.bodies) {
    out.insert(out.end(), b.p_W.data(), b.p_W.data() + 3);
    out.insert(out.end(), b.q_WB.coeffs().data(), b.q_WB.coeffs().data() + 4);
    out.insert(out.end(), b.v_W.data(), b.v_W.data() + 3);
    out.insert(out.end(), b.w_B.data(), b.w_B.data() + 3);
  }
  for (const auto& sh : s.shafts) {
    out.push_back(sh.angle);
    out.push_back(sh.speed);
  }
  out.insert(out.end(), s.vdot.data(), s.vdot.data() + s.vdot.size());
  out.insert(out.end(), s.accel.data(), s.accel.data() + s.accel.size());
  out.insert(out.end(), s.lambda.data(), s.lambda.data() + s.lambda.size());
  for (SlipMode mode : s.slip) out.push_back(static_cast<double>(static_cast<int>(mode)));
  // the contacts as of the last force evaluation: a rigid tire reports them
  // at the next step's start, before the kernel evaluates again
  if (s.contact) s.contact->save_report(out);
  return out;
}

void System::restore_state(const std::vector<double>& state) {
  auto& s = *impl_;
  const std::size_t expected = 1 + 13 * s.bodies.size() + 2 * s.shafts.size() + 2 * s.vdot.size() +
                               s.lambda.size() + s.slip.size();
  // (the contacts' part, after these, varies with the number of points)
  if (state.size() < expected + (s.contact ? 2 : 0) || (!s.contact && state.size() != expected))
    throw ModelError("restore_state: the checkpoint has " + std::to_string(state.size()) + " values, this system needs " +
                     std::to_string(expected));
  std::size_t k = 0;
  s.time = state[k++];
  for (auto& b : s.bodies) {
    b.p_W = Vec3(state[k], state[k + 1], state[k + 2]);
    b.q_WB.coeffs() = Eigen::Vector4d(state[k + 3], state[k + 4], state[k + 5], state[k + 6]);
    b.R_WB = b.q_WB.toRotationMatrix();
    b.v_W = Vec3(state[k + 7], state[k + 8], state[k + 9]);
    b.w_B = Vec3(state[k + 10], state[k + 11], state[k + 12]);
    k += 13;
  }
  for (auto& sh : s.shafts) {
    sh.angle = state[k++];
    sh.speed = state[k++];
  }
  for (Eigen::Index i = 0; i < s.vdot.size(); ++i) s.vdot[i] = state[k++];
  for (Eigen::Index i = 0; i < s.accel.size(); ++i) s.accel[i] = state[k++];
  for (Eigen::Index i = 0; i < s.lambda.size(); ++i) s.lambda[i] = state[k++];
  for (auto& mode : s.slip) mode = static_cast<SlipMode>(static_cast<int>(state[k++]));
  if (s.contact) {
    const long read = s.contact->restore_report(state.data() + k, state.size() - k);
    if (read < 0 || k + static_cast<std::size_t>(read) != state.size())
      throw ModelError("restore_state: the checkpoint's contacts do not fit this system's " +
                       std::to_string(s.contact->shapes.size()) + " contact shapes and " +
                       std::to_string(s.bodies.size()) + " bodies");
  }
}

KinematicsView System::kinematics() const { return impl_->view(); }

void System::add_external_force(BodyId b, const Vec3& force_W, const Vec3& point_W) {
  check_index(b, num_bodies(), "body");
  auto& s = *impl_;
  if (!force_W.allFinite() || !point_W.allFinite())
    throw SimulationError("external force on body '" + s.body_models[b.index].name + "' is not finite at t = " +
                          std::to_string(s.time) + " s");
  s.body_loads[b.index].head<3>() += force_W;
  s.body_loads[b.index].tail<3>() += (point_W - s.bodies[b.index].p_W).cross(force_W);
}
void System::add_external_torque(BodyId b, const Vec3& torque_W) {
  check_index(b, num_bodies(), "body");
  auto& s = *impl_;
  if (!torque_W.allFinite())
    throw SimulationError("external torque on body '" + s.body_models[b.index].name + "' is not finite");
  s.body_loads[b.index].tail<3>() += torque_W;
}
void System::add_shaft_torque(ShaftId sh, double torque) {
  check_index(sh, num_shafts(), "shaft");
  auto& s = *impl_;
  if (!std::isfinite(torque)) throw SimulationError("torque on shaft '" + s.shaft_models[sh.index].name + "' is not finite");
  s.shaft_loads[sh.index] += torque;
}
void System::clear_external_loads() {
  for (auto& l : impl_->body_loads) l.setZero();
  for (auto& l : impl_->shaft_loads) l = 0;
}

}  // namespace motive
