// The SCM soil: a grid of nodes whose heights sink under the bodies that
// press on them, after the Soil Contact Model of Krenk/Tasora as described by
// Tasora et al., "A new Soil Contact Model with ... grid" (Serban, Taves,
// Tasora, Negrut, "Real-time simulation of ground vehicles on deformable
// terrain", J. Comput. Nonlinear Dyn. 18(8), 2023), with these laws per node:
//
//   normal:  p_yield(z) = (k_c / b + k_phi) z^n            Bekker (1969), Wong,
//            "Theory of Ground Vehicles" (4th ed., 2008) sec. 2.4, eq. 2.52;
//            z the total sinkage below the undisturbed surface, b = 2 A / P of
//            the body's contact patch (area over half its perimeter, the
//            choice of Chrono's SCM; b = the width for a long strip);
//            elastic-plastic: p = K_e (z - z_p) while below p_yield, where
//            z_p is the plastic (permanent) sinkage; on yield z_p grows so
//            that p = p_yield; unloading and reloading follow K_e;
//            plus damping R * dz/dt (dz/dt the body's downward speed there),
//            p >= 0.
//   shear:   tau = (c + p tan(phi)) (1 - exp(-j / K))      Mohr-Coulomb limit,
//            Janosi & Hanamoto (1961), Wong sec. 2.5, eq. 2.56; j the shear
//            displacement accumulated while the node stays in contact
//            (integral of the body's horizontal sliding speed over the
//            soil); tau opposes the sliding.
// The normal pressure acts along world +z on the body, the shear in the
// horizontal plane, both over the node's cell area (spacing^2) at the node's
// contact point.  Optional bulldozing: the volume the plastic flow displaces
// is moved to the rim of the contact patch and eroded down to the erosion
// angle (SoilGrid::bulldoze).
//
// Storage: only nodes ever touched are stored, in a hash map keyed by grid
// index, so memory follows the touched area.  Work: only the nodes under each
// shape's footprint (its active domain: the rows of nodes under the part of
// the shape below the soil's highest level, vertical_ray.h Footprint) are
// visited, each looked up once a step into flat per-step buffers.  Their ray
// casts, patch counts and forces run in parallel with TBB, one task per body
// (large bodies cut into pieces of rows); every row is summed in node order
// and rows are combined in row order after the tasks, so results are
// bitwise identical for any number of threads and any cut.
//
// Frames: W world (the soil surface is horizontal, at height center_W.z).
#pragma once

#include "scm_params.h"

#include "motive/kernel/contact.h"
#include "motive/kernel/element.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>


namespace motive::plugins::scm {

// One collision shape over the soil, at the current state.
struct SoilContactBody {
  BodyId body;
  const ContactShape* shape = nullptr;                   // not owned
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();  // shape frame in world
  Vec3 p_W = Vec3::Zero();                               // body's centre of mass, m
  Vec3 v_W = Vec3::Zero();                               // its velocity, m/s
  Vec3 w_W = Vec3::Zero();                               // its angular velocity, world, rad/s
};

// The soil's load on one body (from one shape).
struct SoilLoad {
  BodyId body;
  Vec3 force_W = Vec3::Zero();   // N
  Vec3 torque_W = Vec3::Zero();  // N m, about the body's centre of mass
  Vec3 point_W = Vec3::Zero();   // centre of pressure: the nodes weighted by their normal force
  double stiffness_z = 0;        // N/m, -dF_z/dz of the loaded nodes (elastic Ke, or along Bekker's yield)
  double damping_z = 0;          // N s/m, -dF_z/dv_z
  int nodes = 0;                 // nodes in contact
  double area = 0;               // m^2, nodes x cell area
  double b = 0;                  // m, Bekker's b = 2 A / P used for it
  double max_sinkage = 0;        // m, largest total sinkage under it
};

// State of one stored node.
struct SoilNode {
  double plastic_sinkage = 0;     // m, permanent sinkage z_p (< 0 where bulldozing heaped soil)
  double level = 0;               // m, surface height (the body's underside while in contact)
  double shear_displacement = 0;  // m, Janosi j, reset when contact ends
  double pressure = 0;            // Pa, last normal pressure
  double shear = 0;               // Pa, last shear stress magnitude
  bool in_contact = false;
  float peak_pressure = 0;        // Pa, the largest normal pressure of the run (kept after contact)
  std::uint32_t update = 0;  // the grid's update that last found it in contact (internal)
};

class SoilGrid {
 public:
  explicit SoilGrid(const Params& params);
  ~SoilGrid();
  SoilGrid(SoilGrid&&) noexcept;

  // Ray casts and forces at the bodies' current state; dt is the time since
  // the last update (0 on the first), over which shear displacement
  // accumulates.  Updates the nodes' plastic sinkage and returns one load per
  // body given, in the order given.
  std::vector<SoilLoad> update(std::span<const SoilContactBody> bodies, double dt);
  // The same into `loads` (resized), which keeps its storage from step to step.
  void update(std::span<const SoilContactBody> bodies, double dt, std::vector<SoilLoad>& loads);

  // Surface height at world (x, y), bilinear between nodes; NaN off the patch.
  double height(double x, double y) const noexcept;
  bool on_patch(double x, double y) const noexcept;

  // Grid: node (i, j) at x_min + i spacing, y_min + j spacing, i in [0, nx], j in [0, ny].
  int nx() const noexcept { return nx_; }
  int ny() const noexcept { return ny_; }
  double x_of(int i) const noexcept { return x_min_ + i * params_.spacing; }
  double y_of(int j) const noexcept { return y_min_ + j * params_.spacing; }
  // The stored node, or nullptr when never touched.
  const SoilNode* node(int i, int j) const noexcept;
  std::size_t num_stored_nodes() const noexcept { return nodes_.size(); }
  // Nodes visited by the last update (all active domains).
  long last_visited() const noexcept { return last_visited_; }
  const Params& params() const noexcept { return params_; }
  template <class F>
  void for_each_node(F&& f) const {
    for (const auto& [key, n] : nodes_) f(static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu), n);
  }

  // Worker threads for the parallel loops (0: TBB's default), in one
  // task arena kept for the grid's life.
  void set_threads(int threads);
  // The loops run in parallel when the active domains hold at least this
  // many nodes and more than one task; the result is the same either way.
  // Below it, waking a TBB worker (measured 5 to 7 us on the 2-core VM this
  // was tuned on) costs more than half the work: the HMMWV on 5 cm soil
  // visits about 220 nodes a step, some 6 us of work.
  void set_parallel_min_nodes(long nodes) noexcept { parallel_min_nodes_ = nodes; }
  static constexpr long kDefaultParallelMinNodes = 2048;
  // Parallel tasks hold a whole body, or a piece of a large one of at least
  // this many nodes (1: a row each; a piece casts its two neighbour rows
  // again, so small pieces cost more than they balance); the result is the
  // same either way.
  static constexpr std::size_t kMinTaskNodes = 256;
  void set_min_task_nodes(std::size_t nodes) noexcept { min_task_nodes_ = std::max<std::size_t>(1, nodes); }

  static std::uint64_t key(int i, int j) noexcept {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
  }

 private:
  struct Work;
  void find_rows(std::span<const SoilContactBody> bodies);
  void plan_tasks();
  void cast_rays(std::span<const SoilContactBody> bodies, std::size_t row, double* z, SoilNode** stored);
  void count_patch(std::size_t row, const double* z_before, const double* z, const double* z_after);
  double bekker_b(long nodes, long edges) const noexcept;
  void run_task(std::span<const SoilContactBody> bodies, double dt, std::size_t task);
  void contact_forces(std::span<const SoilContactBody> bodies, double dt, double b, std::size_t row);
  void bulldoze(std::vector<std::uint64_t>& rim, double volume);
  Params params_;
  double top_ = 0;  // highest surface level anywhere (z0 unless bulldozing heaped soil)
  int nx_ = 0, ny_ = 0;
  double x_min_ = 0, y_min_ = 0;
  std::unordered_map<std::uint64_t, SoilNode> nodes_;
  std::vector<SoilNode*> in_contact_;  // the nodes in contact after the last update (in nodes_)
  std::uint32_t update_count_ = 0;     // updates so far
  long last_visited_ = 0;
  long parallel_min_nodes_ = kDefaultParallelMinNodes;
  std::size_t min_task_nodes_ = kMinTaskNodes;
  std::unique_ptr<Work> work_;
};

}  // namespace motive::plugins::scm
