// The contact stage (contact_stage.h): pair list, proxies, the pair loop.
#include "contact_stage.h"
#include "format_number.h"

#include "contact_fcl.h"

#include "system_impl.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace motive::detail {

namespace {


const char* kind_name(ShapeKind k) {
  switch (k) {
    case ShapeKind::Sphere: return "sphere";
    case ShapeKind::Box: return "box";
    case ShapeKind::Cylinder: return "cylinder";
    case ShapeKind::Capsule: return "capsule";
    case ShapeKind::ConvexHull: return "convex hull";
    case ShapeKind::Mesh: return "mesh";
    case ShapeKind::Plane: return "plane";
    case ShapeKind::HeightField: return "height field";
  }
  return "?";
}

// A force element that hands the stage's blocks for its body (or body
// pair) to the integrator.
class ContactProxy final : public ForceElement {
 public:
  ContactProxy(std::string name, std::vector<NodeRef> nodes, const ContactStage* stage, int index)
      : ForceElement(std::move(name)), nodes_(std::move(nodes)), stage_(stage), index_(index) {}
  const char* kind() const override { return "contact"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  bool writes_every_output() const override { return true; }
  void evaluate(const KinematicsView&, ForceOutput& out) const override {
    const ProxyBlock& b = stage_->block(index_);
    std::copy(b.force.begin(), b.force.end(), out.force);
    std::copy(b.stiffness.begin(), b.stiffness.end(), out.stiffness);
    std::copy(b.damping.begin(), b.damping.end(), out.damping);
  }
  double potential_energy(const KinematicsView&) const override { return stage_->block(index_).energy; }

 private:
  std::vector<NodeRef> nodes_;
  const ContactStage* stage_;
  int index_;
};

// The broad phase's margin (contact_broad_phase.h): any value gives the same
// candidates; this one, at the scale of vehicle parts, keeps the neighbour
// list a few times the candidates and rebuilds it every few steps at the
// speeds of a track's top run.
constexpr double kBroadPhaseMargin = 0.05;  // m

// dst += JA^T (D JA) for JA = [sign I | B], a point Jacobian
// (point_jacobian: sign 1) or its negative (sign -1), D 3 x 3: the values
// of Eigen's product of that expression, with the products by the
// identity's ones and zeros left out (they can only change the sign of a
// zero).  D JA is [sign D | D B], D B by Eigen as in the 3 x 6 product
// (the same sums: checked bitwise on random matrices); JA^T (D JA) has the
// rows sign (D JA) and B^T (D JA), the latter summed term by term in the
// order of Eigen's coefficient-based product.  Half the multiplications of
// the generic 6 x 3 x 6 product, a tenth of a tracked vehicle's contacts.
template <class Dst>
void add_point_damping(const Mat3& D, double sign, const Mat3& B, Dst&& dst) {
  Eigen::Matrix<double, 3, 6> T;  // D JA
  T.leftCols<3>() = sign * D;
  T.rightCols<3>().noalias() = D * B;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 3; ++i) {
      dst(i, j) += sign * T(i, j);
      dst(3 + i, j) += B(0, i) * T(0, j) + B(1, i) * T(1, j) + B(2, i) * T(2, j);
    }
}

void check_positive(double x, const std::string& label, const char* what, const char* unit) {
  if (!(x > 0) || !std::isfinite(x))
    throw ModelError(label + ": " + what + " must be a finite number > 0 " + unit + ", got " + fmt(x));
}

}  // namespace

int ContactStage::add_shape(const SystemImpl& system, const ContactShapeSpec& spec) {
  const std::string label = "contact shape '" + spec.name + "'";
  system.check_body(spec.body, label);
  for (const auto& s : shapes)
    if (s.spec.name == spec.name) throw ModelError(label + ": a contact shape of that name exists already");
  const ContactMaterial& m = spec.material;
  check_positive(m.young_modulus, label, "Young's modulus", "Pa");
  if (!(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5))
    throw ModelError(label + ": Poisson's ratio must be in [0, 0.5), got " + fmt(m.poisson_ratio));
  if (!(m.restitution >= 0 && m.restitution <= 1))
    throw ModelError(label + ": the coefficient of restitution must be in [0, 1], got " + fmt(m.restitution));
  if (!(m.friction >= 0) || !std::isfinite(m.friction))
    throw ModelError(label + ": the friction coefficient must be a finite number >= 0, got " + fmt(m.friction));
  const ContactShape& sh = spec.shape;
  if (!sh.p_BS.allFinite() || !sh.R_BS.allFinite() || (sh.R_BS.transpose() * sh.R_BS - Mat3::Identity()).norm() > 1e-6 ||
      sh.R_BS.determinant() < 0)
    throw ModelError(label + ": the shape's placement must be finite with a rotation R_BS");
  check_positive(sh.contact_radius, label, "the contact radius", "m");
  switch (sh.kind) {
    case ShapeKind::Sphere: check_positive(sh.radius, label, "the radius", "m"); break;
    case ShapeKind::Cylinder:
    case ShapeKind::Capsule:
      check_positive(sh.radius, label, "the radius", "m");
      check_positive(sh.half_length, label, "the half length", "m");
      break;
    case ShapeKind::Box:
      for (int i = 0; i < 3; ++i) check_positive(sh.half_extents[i], label, "each half extent", "m");
      break;
    case ShapeKind::ConvexHull:
    case ShapeKind::Mesh:
      if (sh.vertices_S.empty()) throw ModelError(label + ": the " + kind_name(sh.kind) + " has no vertex");
      for (const Vec3& v : sh.vertices_S)
        if (!v.allFinite()) throw ModelError(label + ": a vertex is not finite");
      for (const auto& t : sh.triangles)
        for (int i : t)
          if (i < 0 || i >= static_cast<int>(sh.vertices_S.size()))
            throw ModelError(label + ": triangle index " + std::to_string(i) + " refers to no vertex");
      if (sh.kind == ShapeKind::Mesh && sh.triangles.empty()) throw ModelError(label + ": the mesh has no triangle");
      break;
    case ShapeKind::HeightField: {
      if (!system.body_models[spec.body.index].fixed)
        throw ModelError(label + ": a height field is static terrain; put it on a fixed body (the ground)");
      if (sh.rows < 2 || sh.columns < 2 || sh.heights.size() != static_cast<std::size_t>(sh.rows) * sh.columns)
        throw ModelError(label + ": a height field needs rows, columns >= 2 and rows x columns heights, got " +
                         std::to_string(sh.rows) + " x " + std::to_string(sh.columns) + " and " +
                         std::to_string(sh.heights.size()) + " heights");
      for (double h : sh.heights)
        if (!std::isfinite(h)) throw ModelError(label + ": a height is not finite");
      check_positive(sh.half_extents.x(), label, "the half length (x)", "m");
      check_positive(sh.half_extents.y(), label, "the half width (y)", "m");
      break;
    }
    case ShapeKind::Plane:
      if (!system.body_models[spec.body.index].fixed)
        throw ModelError(label + ": a plane is static terrain; put it on a fixed body (the ground)");
      if (!(sh.half_extents.minCoeff() >= 0) || !sh.half_extents.allFinite())
        throw ModelError(label + ": the plane's bounds must be finite and >= 0 m");
      break;
  }
  ContactShapeRecord r;
  r.spec = spec;
  r.bound = bounding_radius(sh);
  shapes.push_back(std::move(r));
  return static_cast<int>(shapes.size()) - 1;
}

void ContactStage::build(SystemImpl& system) {
  if (!(settings.characteristic_speed > 0) || !(settings.slip_speed > 0))
    throw ModelError("contact settings: the characteristic speed and the slip speed must be > 0 m/s");
  for (auto& s : shapes) s.is_static = system.body_models[s.spec.body.index].fixed;
  // proxies keyed by body (static contacts) or by body pair
  std::vector<std::pair<int, int>> keys;
  auto proxy_of = [&](int a, int c) {
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (keys[k] == std::make_pair(a, c)) return static_cast<int>(k);
    keys.emplace_back(a, c);
    return static_cast<int>(keys.size()) - 1;
  };
  pairs_.clear();
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (std::size_t j = i + 1; j < shapes.size(); ++j) {
      const ContactShapeRecord *a = &shapes[i], *c = &shapes[j];
      if (a->spec.body == c->spec.body || (a->is_static && c->is_static)) continue;
      if (!(a->spec.group & c->spec.mask) || !(c->spec.group & a->spec.mask)) continue;
      if (!pair_supported(a->spec.shape.kind, c->spec.shape.kind))
        throw ModelError("contact shapes '" + a->spec.name + "' (" + kind_name(a->spec.shape.kind) + ") and '" +
                         c->spec.name + "' (" + kind_name(c->spec.shape.kind) +
                         "): this pair of shape kinds is not supported; exclude it with the collision filters");
      ContactPair p;
      p.shape_A = static_cast<int>(i), p.shape_C = static_cast<int>(j);
      if (a->is_static) std::swap(p.shape_A, p.shape_C), std::swap(a, c);
      const int ba = a->spec.body.index, bc = c->spec.body.index;
      const double ma = system.body_models[ba].mass, mc = system.body_models[bc].mass;
      p.body_body = !c->is_static;
      p.mass = p.body_body ? ma * mc / (ma + mc) : ma;
      const bool decoupled = p.body_body && (a->spec.matrix_coupling == ContactMatrixCoupling::BodyBlocks ||
                                             c->spec.matrix_coupling == ContactMatrixCoupling::BodyBlocks);
      if (decoupled) {
        p.proxy = proxy_of(ba, -1);
        p.proxy_C = proxy_of(bc, -1);
      } else {
        p.proxy = p.body_body ? proxy_of(std::min(ba, bc), std::max(ba, bc)) : proxy_of(ba, -1);
      }
      p.material = combine(a->spec.material, c->spec.material);
      pairs_.push_back(p);
    }
  // FCL geometry, once, for the shapes of pairs beyond the fast paths
  for (const ContactPair& p : pairs_)
    if (needs_fcl(shapes[p.shape_A].spec.shape.kind, shapes[p.shape_C].spec.shape.kind))
      for (int i : {p.shape_A, p.shape_C})
        if (!shapes[i].fcl)
          shapes[i].fcl = make_fcl_geometry(shapes[i].spec.shape, "contact shape '" + shapes[i].spec.name + "'");
  blocks_.assign(keys.size(), {});
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const auto [a, c] = keys[k];
    std::vector<NodeRef> nodes{NodeRef::body(BodyId{a})};
    std::string name = "contact '" + system.body_models[a].name + "'";
    if (c >= 0) {
      nodes.push_back(NodeRef::body(BodyId{c}));
      name = "contact '" + system.body_models[a].name + "'-'" + system.body_models[c].name + "'";
    }
    ProxyBlock& b = blocks_[k];
    b.cols = 6 * static_cast<int>(nodes.size());
    b.force.assign(b.cols, 0.0);
    b.stiffness.assign(b.cols * b.cols, 0.0);
    b.damping.assign(b.cols * b.cols, 0.0);
    system.add(std::make_unique<ContactProxy>(name, std::move(nodes), this, static_cast<int>(k)));
  }
  dirty_blocks_.clear();
  std::vector<char> used(shapes.size(), 0);
  for (const ContactPair& p : pairs_) used[p.shape_A] = used[p.shape_C] = 1;
  placed_shapes_.clear();
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (used[i]) placed_shapes_.push_back(static_cast<int>(i));
  placed_.assign(shapes.size(), {});
  axes_placed_.assign(shapes.size(), 0);
  placed_surfaces_.clear();
  for (int i : placed_shapes_)
    if (shapes[i].spec.shape.kind == ShapeKind::Plane || shapes[i].spec.shape.kind == ShapeKind::HeightField)
      placed_surfaces_.push_back(i);
  {
    std::vector<double> bounds;
    std::vector<char> surface;
    for (const ContactShapeRecord& r : shapes) {
      bounds.push_back(r.bound);
      surface.push_back(r.spec.shape.kind == ShapeKind::Plane || r.spec.shape.kind == ShapeKind::HeightField);
    }
    std::vector<ContactBroadPhase::Pair> list;
    for (const ContactPair& p : pairs_) list.push_back({p.shape_A, p.shape_C});
    broad_phase_.build(std::move(bounds), std::move(surface), std::move(list), kBroadPhaseMargin);
  }
  candidates_.clear();
  candidates_.reserve(pairs_.size());
  results_.assign(pairs_.size(), {});
  scratch_.assign(pairs_.size(), {});
  resultants_.assign(system.body_models.size(), {});
}

void ContactStage::place_shapes(const KinematicsView& kin) {
  // origins of all (the broad phase's test), axes of the planes and height
  // fields only (their test turns with them); the other shapes' axes when
  // a candidate pair needs them (place_axes)
  for (int i : placed_shapes_) {
    const ContactShapeRecord& s = shapes[i];
    const BodyKinematics& b = kin.bodies[s.spec.body.index];
    PlacedShape& p = placed_[i];
    p.shape = &s.spec.shape;
    p.p_WS = b.p_W + b.R_WB * s.spec.shape.p_BS;
    p.fcl = s.fcl.get();
    axes_placed_[i] = 0;
  }
  for (int i : placed_surfaces_) place_axes(kin, i);
}

void ContactStage::place_axes(const KinematicsView& kin, int i) {
  if (axes_placed_[i]) return;
  const ContactShapeRecord& s = shapes[i];
  placed_[i].R_WS = kin.bodies[s.spec.body.index].R_WB * s.spec.shape.R_BS;
  axes_placed_[i] = 1;
}

void ContactStage::evaluate_pair(const KinematicsView& kin, int index) {
  const ContactPair& p = pairs_[index];
  PairResult& r = results_[index];
  std::vector<RawContact>& raw = scratch_[index];
  r.points.clear();
  raw.clear();
  r.touching = false;
  const ContactShapeRecord& sa = shapes[p.shape_A];
  const ContactShapeRecord& sc = shapes[p.shape_C];
  const BodyKinematics& ba = kin.bodies[sa.spec.body.index];
  const BodyKinematics& bc = kin.bodies[sc.spec.body.index];
  // the broad phase (update) has placed both shapes and found their bounds
  // overlapping
  collide(placed_[p.shape_A], placed_[p.shape_C], raw);
  if (raw.empty()) return;
  r.touching = true;
  r.force.setZero();
  r.stiffness.setZero();
  r.damping.setZero();
  r.energy = 0;
  Eigen::Matrix<double, 3, 12> J;
  J.setZero();
  for (const RawContact& c : raw) {
    double radius = 1.0 / (1.0 / c.radius_A + 1.0 / c.radius_C);
    if (!std::isfinite(radius)) radius = sa.spec.shape.contact_radius;  // two flat faces
    const Vec3 s_A = ba.R_WB.transpose() * (c.point_W - ba.p_W);
    const Vec3 s_C = bc.R_WB.transpose() * (c.point_W - bc.p_W);
    const Vec3 v_rel = ba.point_velocity_W(s_A) - (sc.is_static ? Vec3::Zero() : bc.point_velocity_W(s_C));
    const Vec3& n = c.normal_W;
    const double vn = n.dot(v_rel);
    const NormalForce nf = normal_force(settings, p.material, radius, p.mass, c.depth, -vn);
    const Vec3 v_t = v_rel - vn * n;
    const FrictionForce ff =
        p.material.friction_law == FrictionLaw::SmcOneStep
            ? smc_friction_force(p.material.friction, nf.force,
                                 smc_tangential_coefficient(settings, p.material, radius, p.mass, c.depth, step), v_t, n)
            : friction_force(p.material.friction, nf.force, v_t, n, settings.slip_speed);
    const Vec3 F = nf.force * n + ff.force_W;
    r.points.push_back({p.shape_A, p.shape_C, c.point_W, n, c.depth, F});
    if (nf.force == 0) continue;
    // relative velocity of the point = J v over [A coordinates, C coordinates]
    J.leftCols<6>() = point_jacobian(ba, s_A);
    if (p.body_body) J.rightCols<6>() = -point_jacobian(bc, s_C);
    // (the coupling of friction to the normal force, -mu (v_t/s) df_n, is
    // non-symmetric and left to the residual: its symmetric part in the
    // iteration matrix made rigid mesh tires on a vehicle diverge)
    const Mat3 D = nf.damping * (n * n.transpose()) + ff.damping;
    if (p.proxy_C >= 0) {
      // decoupled (BodyBlocks): the reduction takes only each body's own
      // 6 x 6 diagonal blocks, so the cross blocks are not computed
      r.force.noalias() += J.transpose() * F;
      const Eigen::Matrix<double, 12, 1> Jn = J.transpose() * n;
      const Eigen::Matrix<double, 3, 6> JA = J.leftCols<6>(), JC = J.rightCols<6>();
      r.stiffness.topLeftCorner<6, 6>().noalias() += nf.stiffness * Jn.head<6>() * Jn.head<6>().transpose();
      r.stiffness.bottomRightCorner<6, 6>().noalias() += nf.stiffness * Jn.tail<6>() * Jn.tail<6>().transpose();
      add_point_damping(D, 1.0, JA.rightCols<3>(), r.damping.topLeftCorner<6, 6>());
      // C's columns hold minus its point Jacobian against a body, nothing
      // against a static shape
      if (p.body_body) add_point_damping(D, -1.0, JC.rightCols<3>(), r.damping.bottomRightCorner<6, 6>());
      else r.damping.bottomRightCorner<6, 6>().noalias() += JC.transpose() * (D * JC);
    } else if (p.body_body) {
      r.force.noalias() += J.transpose() * F;
      const Eigen::Matrix<double, 12, 1> Jn = J.transpose() * n;
      r.stiffness.noalias() += nf.stiffness * Jn * Jn.transpose();
      r.damping.noalias() += J.transpose() * (D * J);
    } else {
      // against a static shape only A's 6 x 6 block is nonzero: a rigid mesh
      // tire has tens of such points a step, and the 12 x 12 products were
      // most of its contact cost
      const Eigen::Matrix<double, 3, 6> JA = J.leftCols<6>();
      r.force.head<6>().noalias() += JA.transpose() * F;
      const Eigen::Matrix<double, 6, 1> Jn = JA.transpose() * n;
      r.stiffness.topLeftCorner<6, 6>().noalias() += nf.stiffness * Jn * Jn.transpose();
      add_point_damping(D, 1.0, JA.rightCols<3>(), r.damping.topLeftCorner<6, 6>());
    }
    r.energy += nf.energy;
  }
}

void ContactStage::update(const KinematicsView& kin) { update(kin, settings.parallel); }

void ContactStage::update(const KinematicsView& kin, bool parallel) {
  if (num_pairs() == 0) return;  // static shapes only (terrain without contact users): no cost
  // broad phase: each shape placed once, then the pairs whose bounds overlap
  place_shapes(kin);
  broad_phase_.find(placed_, candidates_);
  for (int i : candidates_) place_axes(kin, pairs_[i].shape_A), place_axes(kin, pairs_[i].shape_C);
  // narrow phase and forces over the candidates (the TBB threshold counts
  // them: a loop of a few cheap pairs is not worth the threads)
  const int count = static_cast<int>(candidates_.size());
  // (one thread, in the arena or allowed by a tbb::global_control such as
  // the CLI's --threads 1: the serial loop, the same results without TBB's
  // tasks)
  const bool threads = tbb::this_task_arena::max_concurrency() > 1 &&
                       tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) > 1;
  if (parallel && count >= settings.parallel_min_pairs && threads) {
    tbb::parallel_for(tbb::blocked_range<int>(0, count), [&](const tbb::blocked_range<int>& range) {
      for (int i = range.begin(); i != range.end(); ++i) evaluate_pair(kin, candidates_[i]);
    });
  } else {
    for (int i = 0; i < count; ++i) evaluate_pair(kin, candidates_[i]);
  }
  // serial reduction in pair order; only the blocks the last update wrote
  // need zeroing (a tracked vehicle has thousands of pairs, few touching)
  for (int k : dirty_blocks_) {
    ProxyBlock& b = blocks_[k];
    std::fill(b.force.begin(), b.force.end(), 0.0);
    std::fill(b.stiffness.begin(), b.stiffness.end(), 0.0);
    std::fill(b.damping.begin(), b.damping.end(), 0.0);
    b.energy = 0;
    b.dirty = false;
  }
  dirty_blocks_.clear();
  points_.clear();
  for (ContactResultant& res : resultants_) res = {};
  // adds rows/columns [first, first + b.cols) of the pair's 12 x 12 result,
  // in the order `col` maps them, to block b
  auto add_block = [&](int k, const PairResult& r, auto col) {
    ProxyBlock& b = blocks_[k];
    if (!b.dirty) {
      b.dirty = true;
      dirty_blocks_.push_back(k);
    }
    for (int rr = 0; rr < b.cols; ++rr) {
      const int pr = col(rr);
      b.force[rr] += r.force[pr];
      for (int cc = 0; cc < b.cols; ++cc) {
        const int pc = col(cc);
        b.stiffness[rr * b.cols + cc] += r.stiffness(pr, pc);
        b.damping[rr * b.cols + cc] += r.damping(pr, pc);
      }
    }
  };
  // a body's own 6 x 6 block at rows/columns [first, first + 6) of the
  // pair's result, the common case (a static contact, a decoupled pair):
  // the same additions with the sizes known to the compiler
  auto add_body_block = [&](int k, const PairResult& r, int first) {
    ProxyBlock& b = blocks_[k];
    if (!b.dirty) {
      b.dirty = true;
      dirty_blocks_.push_back(k);
    }
    using Row6 = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
    Eigen::Map<Eigen::Matrix<double, 6, 1>>(b.force.data()) += r.force.segment<6>(first);
    Eigen::Map<Row6>(b.stiffness.data()) += r.stiffness.block<6, 6>(first, first);
    Eigen::Map<Row6>(b.damping.data()) += r.damping.block<6, 6>(first, first);
  };
  for (int i : candidates_) {
    const PairResult& r = results_[i];
    if (!r.touching) continue;
    const ContactPair& p = pairs_[i];
    const int body_A = shapes[p.shape_A].spec.body.index, body_C = shapes[p.shape_C].spec.body.index;
    if (p.proxy_C >= 0) {
      // decoupled: each body keeps its own diagonal blocks of the pair's
      // Jacobian, the cross blocks are left out of the iteration matrix
      add_body_block(p.proxy, r, 0);
      add_body_block(p.proxy_C, r, 6);
    } else if (!p.body_body) {
      add_body_block(p.proxy, r, 0);
    } else {
      // proxy columns: its first node's six, then the second's; the pair's
      // result has A's then C's
      const bool flip = p.body_body && body_A > body_C;
      add_block(p.proxy, r, [flip](int k) { return flip ? (k + 6) % 12 : k; });
    }
    ProxyBlock& b = blocks_[p.proxy];
    b.energy += r.energy;
    for (const ContactPoint& c : r.points) {
      points_.push_back(c);
      const double w = std::max(0.0, c.normal_W.dot(c.force_W));
      for (const auto& [body, sign] : {std::pair{body_A, 1.0}, std::pair{body_C, -1.0}}) {
        ContactResultant& res = resultants_[body];
        const Vec3 F = sign * c.force_W;
        res.points += 1;
        res.depth = std::max(res.depth, c.depth);
        res.force_W += F;
        res.torque_W += (c.point_W - kin.bodies[body].p_W).cross(F);
        res.point_W += w * c.point_W;  // normalized below
      }
    }
  }
  // centre of pressure: normal-force weighted mean of the points
  std::vector<double>& sums = weight_sums_;
  sums.assign(resultants_.size(), 0.0);
  for (const ContactPoint& c : points_) {
    const double w = std::max(0.0, c.normal_W.dot(c.force_W));
    sums[shapes[c.shape_A].spec.body.index] += w;
    sums[shapes[c.shape_C].spec.body.index] += w;
  }
  for (std::size_t b = 0; b < resultants_.size(); ++b) {
    ContactResultant& res = resultants_[b];
    if (sums[b] > 0) res.point_W /= sums[b];
    else if (res.points > 0) res.point_W = Vec3::Zero();
  }
}

ContactResultant ContactStage::resultant(BodyId b) const {
  if (b.index < 0 || b.index >= static_cast<int>(resultants_.size())) return {};
  return resultants_[b.index];
}

// points: count, then shape_A, shape_C, point, normal, depth, force (12
// values each); resultants: count, then points, depth, force, torque, point
// (11 each)
void ContactStage::save_report(std::vector<double>& out) const {
  out.push_back(static_cast<double>(points_.size()));
  for (const ContactPoint& c : points_) {
    out.push_back(c.shape_A), out.push_back(c.shape_C);
    for (const Vec3* v : {&c.point_W, &c.normal_W}) out.insert(out.end(), v->data(), v->data() + 3);
    out.push_back(c.depth);
    out.insert(out.end(), c.force_W.data(), c.force_W.data() + 3);
  }
  out.push_back(static_cast<double>(resultants_.size()));
  for (const ContactResultant& r : resultants_) {
    out.push_back(r.points), out.push_back(r.depth);
    for (const Vec3* v : {&r.force_W, &r.torque_W, &r.point_W}) out.insert(out.end(), v->data(), v->data() + 3);
  }
}

long ContactStage::restore_report(const double* in, std::size_t n) {
  std::size_t k = 0;
  if (n < 1 || !(in[0] >= 0) || in[0] > static_cast<double>((n - 1) / 12)) return -1;
  const auto points = static_cast<std::size_t>(in[k++]);
  if (n < 2 + 12 * points || in[1 + 12 * points] != static_cast<double>(resultants_.size()) ||
      n < 2 + 12 * points + 11 * resultants_.size())
    return -1;
  const double shape_count = static_cast<double>(shapes.size());
  for (std::size_t p = 0; p < points; ++p)
    for (int side = 0; side < 2; ++side)
      if (const double s = in[1 + 12 * p + side]; !(s >= 0 && s < shape_count)) return -1;
  points_.resize(points);
  for (ContactPoint& c : points_) {
    c.shape_A = static_cast<int>(in[k]), c.shape_C = static_cast<int>(in[k + 1]);
    c.point_W = Vec3(in[k + 2], in[k + 3], in[k + 4]);
    c.normal_W = Vec3(in[k + 5], in[k + 6], in[k + 7]);
    c.depth = in[k + 8];
    c.force_W = Vec3(in[k + 9], in[k + 10], in[k + 11]);
    k += 12;
  }
  ++k;  // the resultants' count, checked above
  for (ContactResultant& r : resultants_) {
    r.points = static_cast<int>(in[k]), r.depth = in[k + 1];
    r.force_W = Vec3(in[k + 2], in[k + 3], in[k + 4]);
    r.torque_W = Vec3(in[k + 5], in[k + 6], in[k + 7]);
    r.point_W = Vec3(in[k + 8], in[k + 9], in[k + 10]);
    k += 11;
  }
  return static_cast<long>(k);
}

}  // namespace motive::detail
