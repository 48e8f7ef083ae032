// The contact stage of a System: its shapes, the fixed list of candidate
// pairs, and per step the detection and force evaluation over those pairs.
//
// How contact enters the fixed KKT pattern.  finalize() turns the stage into
// ordinary force elements ("contact proxies") before the pattern is built:
//   - one proxy per body that carries shapes, over that body alone, holding
//     its contacts with static shapes (ground, terrain): their Jacobian only
//     touches the body's own diagonal block and is exact;
//   - one proxy per pair of free bodies that have at least one pair of shapes
//     whose filters allow contact, over both bodies: the pattern reserves
//     their coupling blocks, so body-body contact also enters the iteration
//     matrix with its full Jacobian.  The cost is those reserved 12 x 12
//     blocks (fill-in of the factorization) for every such pair, touching or
//     not; filters (group/mask) keep the list short.
// Each Newton iteration, evaluate_forces() calls update() once, which fills
// every proxy's blocks; the proxies then only copy them out.
//
// The broad phase of update(): every shape of a pair is placed in the world
// once (not once per pair), then the pairs whose bounds overlap
// (bounds_overlap) are this update's candidates, in pair order; only they
// reach the narrow phase and the reduction.  A tracked vehicle lists
// thousands of shoe-wheel pairs of which a few hundred are near: the broad
// phase keeps a neighbour list (contact_broad_phase.h) that finds exactly
// the pairs the test of every pair finds, testing only those near.
//
// Determinism: the pair list is fixed at finalize (shape order); the
// candidates keep that order; each pair writes only its own result slot,
// serially or on TBB; the reduction into the proxies and the body resultants
// runs serially in pair order.  So the
// serial and parallel loops give bitwise-identical forces.
#pragma once

#include "contact_broad_phase.h"
#include "contact_geometry.h"
#include "contact_force.h"
#include "motive/kernel/contact.h"
#include "motive/kernel/element.h"

#include <memory>
#include <span>
#include <vector>

namespace motive {

class SystemImpl;

namespace detail {

struct ContactShapeRecord {
  ContactShapeSpec spec;
  double bound = 0;  // bounding radius about the shape origin
  bool is_static = false;
  // FCL collision geometry, built at finalize for shapes in pairs that need
  // it (contact_fcl.h); null otherwise
  std::shared_ptr<const FclGeometry> fcl;
};

struct ContactPair {
  int shape_A = -1, shape_C = -1;  // A on a free body; C static or on another free body
  int proxy = -1;
  // A decoupled body-body pair (ContactShapeSpec::matrix_coupling) gives its
  // blocks to two single-body proxies: A's to `proxy`, C's to `proxy_C`
  int proxy_C = -1;
  bool body_body = false;          // C on a free body: proxy columns 6..11 are C's
  PairMaterial material;
  double mass = 0;                 // effective mass, kg
};

struct PairResult {
  std::vector<ContactPoint> points;  // keeps its capacity: no allocation once warm
  Eigen::Matrix<double, 12, 1> force = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Matrix<double, 12, 12> stiffness = Eigen::Matrix<double, 12, 12>::Zero();
  Eigen::Matrix<double, 12, 12> damping = Eigen::Matrix<double, 12, 12>::Zero();
  double energy = 0;
  bool touching = false;
};

struct ProxyBlock {
  int cols = 0;
  std::vector<double> force, stiffness, damping;
  double energy = 0;
  bool dirty = false;  // written since the last zeroing
};

class ContactStage {
 public:
  ContactSettings settings;
  std::vector<ContactShapeRecord> shapes;
  // s, the step being taken (SystemImpl::step sets it; 0 before the first):
  // FrictionLaw::SmcOneStep's tangential displacement is |v_t| times it
  double step = 0;

  int add_shape(const SystemImpl& system, const ContactShapeSpec& spec);
  // Builds the pair list and adds the proxies to the system's force
  // elements; called by finalize() before the KKT pattern is built.
  void build(SystemImpl& system);
  // Detection and forces at the given state.
  void update(const KinematicsView& kin);
  // Same, forcing the serial or the parallel loop (tests, bench).
  void update(const KinematicsView& kin, bool parallel);

  const ProxyBlock& block(int proxy) const { return blocks_[proxy]; }
  std::span<const ContactPoint> contacts() const { return points_; }
  ContactResultant resultant(BodyId b) const;
  // The last update's points and resultants as doubles, for a checkpoint
  // (System::save_state): what the tires read back before the next step.
  void save_report(std::vector<double>& out) const;
  // Restores them from in[0, n); the values read, or -1 when they do not
  // fit (another system's checkpoint).
  long restore_report(const double* in, std::size_t n);
  int num_pairs() const { return static_cast<int>(pairs_.size()); }

 private:
  void place_shapes(const KinematicsView& kin);
  void place_axes(const KinematicsView& kin, int shape);
  void evaluate_pair(const KinematicsView& kin, int index);

  std::vector<ContactPair> pairs_;
  std::vector<PairResult> results_;
  std::vector<ProxyBlock> blocks_;
  std::vector<ContactPoint> points_;
  std::vector<ContactResultant> resultants_;  // per body
  std::vector<std::vector<RawContact>> scratch_;  // per pair
  std::vector<double> weight_sums_;               // per body
  std::vector<int> dirty_blocks_;  // blocks written by the last update, zeroed by the next
  std::vector<int> placed_shapes_;    // the shapes of some pair, in shape order
  std::vector<PlacedShape> placed_;   // per shape, as of the last update (those of placed_shapes_;
                                      // the axes of surfaces and of the candidates' shapes only)
  std::vector<char> axes_placed_;     // per shape: placed_'s axes are this update's
  std::vector<int> placed_surfaces_;  // the planes and height fields of placed_shapes_
  std::vector<int> candidates_;       // pairs whose bounds overlap at the last update, in pair order
  ContactBroadPhase broad_phase_;     // finds them (contact_broad_phase.h)
};

}  // namespace detail
}  // namespace motive
