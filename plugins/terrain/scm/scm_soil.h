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
// Storage: only nodes ever touched are stored, in tiles of 8 x 8 nodes found
// by a hash map keyed by tile index (node_store.h), so memory follows the
// touched area.  Work: only the nodes under each shape's footprint (its
// active domain: the rows of nodes under the part of the shape below the
// soil's highest level, vertical_ray.h Footprint) are visited; each body
// keeps its table of tiles from the last step, so the tasks rarely look a
// tile up in the map, and never make one.
// Threads: one task per body (large bodies cut into pieces of rows) on a
// spinning thread team (motive/kernel/thread_team.h), which keeps task t on
// thread t mod threads from step to step, so a body's nodes stay in one
// core's cache (on two threads the left wheels on one, the right on the
// other: a rear wheel runs in the rut its own thread wrote).  Before the
// tasks, one thread prepares each footprint and sets aside slots for its
// rows; a body not cut into pieces then finds its rows and tiles, casts its
// rays, counts its patch, computes its forces, writes its nodes back and
// releases the nodes that left it in its own task (nodes in tiles not made
// yet read as untouched and are written back after the tasks, once one
// thread has made the tiles in body order); only the body's load and a few
// lines cross cores.  Every row is summed in node order and rows are
// combined in row order after the tasks, so results are bitwise identical
// for any number of threads and any cut.
//
// Frames: W world (the soil surface is horizontal, at height center_W.z).
#pragma once

#include "node_store.h"
#include "scm_params.h"

#include "motive/kernel/contact.h"
#include "motive/kernel/element.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <span>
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

// Where an update's time goes, summed over updates (SoilGrid::set_timings).
struct UpdateTimings {
  long updates = 0, parallel_updates = 0;
  long visited = 0;      // nodes visited, summed
  long slots = 0;        // slots set aside for them (rows x footprint box width), summed
  double prepare = 0;    // s, footprints, rows, tiles, tasks (includes `rows`)
  double rows = 0;       // s, each body's footprint, rows and tiles (parallel when the last update was large)
  double tasks = 0;      // s, wall time of the tasks (rays, patch, forces, write-back; parallel or not)
  double task_work = 0;  // s, the tasks' own times summed (over threads: tasks x threads - task_work is idle or overhead)
  double finish = 0;     // s, serial: loads, the rest of the write-back, released nodes, bulldozing
  // the tasks' CPU time (thread clocks), s: on the calling thread, on the
  // helpers, and each update's larger of the two summed (with the serial
  // parts, about an update's wall time on an idle machine)
  double task_cpu_caller = 0, task_cpu_helpers = 0, task_cpu_busier = 0;
  // the same for the threads the tasks are dealt to (what the busiest of
  // them would do with every thread running, whoever ran them here)
  double task_cpu_dealt = 0;
  // the caller's CPU time in the serial parts, s (prepare, finish)
  double prepare_cpu = 0, finish_cpu = 0;
  // parallel updates in which every task ran on the thread it was dealt to
  // (on a loaded machine a preempted helper's tasks go to the caller), and
  // over those alone: the tasks' CPU summed over threads, and the busiest
  // thread's, s.  With the serial parts' CPU this is the critical path of a
  // two-thread update whatever else runs on the machine.
  long clean_updates = 0;
  double clean_task_cpu = 0, clean_task_cpu_busiest = 0;
  // when `record` is set, per update: the caller's CPU in prepare and in
  // finish (s), 1 if clean else 0, the number of tasks, then per task its
  // CPU (s), its body and the thread it is dealt to (bench/scm_cpu.sh
  // compares runs update by update)
  bool record = false;
  std::vector<double> per_update;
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
  const SoilNode* node(int i, int j) const noexcept { return store_.find(i, j); }
  std::size_t num_stored_nodes() const noexcept { return store_.num_stored(); }
  // Tiles of 8 x 8 nodes made so far (memory: each holds 64 nodes).
  std::size_t num_tiles() const noexcept { return store_.num_tiles(); }
  // Nodes visited by the last update (all active domains).
  long last_visited() const noexcept { return last_visited_; }
  const Params& params() const noexcept { return params_; }
  template <class F>
  void for_each_node(F&& f) const {
    store_.for_each(f);
  }

  // Threads for the parallel tasks: the caller and threads - 1 spinning
  // helpers; 0: as many as TBB may use (all cores, or `motive run
  // --threads N`, a tbb::global_control).
  void set_threads(int threads);
  int threads() const noexcept;
  // The tasks run in parallel when the slots set aside for the active
  // domains (each body's rows times its footprint box's width: at 1 cm about
  // twice the nodes visited) number at least this many and there is more
  // than one task; the result is the same either way.  Below it a fork-join costs more than it saves: on the
  // 2-core VM this was tuned on a cache line moves between the cores in
  // ~0.25 us and a fork-join on a spinning team costs ~1 us, and the HMMWV
  // on 5 cm soil visits about 220 nodes a step, some 6 us of work.
  void set_parallel_min_nodes(long nodes) noexcept { parallel_min_nodes_ = nodes; }
  static constexpr long kDefaultParallelMinNodes = 2048;
  // A body is cut into pieces of rows only when it holds more than a
  // thread's share of the visited nodes (a piece casts its two neighbour
  // rows again, and a cut body's write-back waits for all its pieces), and
  // never below this many nodes a piece.
  static constexpr std::size_t kMinPieceNodes = 256;
  // Tests: cut every body into pieces of about this many nodes (at least a
  // row each) whatever the thread count; 0: as above.  The result is the
  // same either way.
  void set_piece_nodes(std::size_t nodes) noexcept { piece_nodes_ = nodes; }

  // Back to the untouched soil: every node forgotten, the tiles' memory kept
  // for reuse (a restore_state into a soil already driven on: the live
  // view's reset, docs/cli.md).
  void forget_nodes() noexcept;

  // Accumulate where the updates' time goes into *t (nullptr: off, the default).
  void set_timings(UpdateTimings* t) noexcept { timings_ = t; }

  static std::uint64_t key(int i, int j) noexcept {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
  }

 private:
  friend struct SoilGridState;  // checkpoints (scm_checkpoint.cpp)
  struct Work;
  void find_rows(std::span<const SoilContactBody> bodies);
  void prepare_body(std::span<const SoilContactBody> bodies, std::size_t body, std::size_t rows, std::size_t slots);
  std::size_t body_rows(std::size_t body);
  void plan_tasks();
  void cast_rays(std::span<const SoilContactBody> bodies, std::size_t row, double* z, SoilNode** stored);
  void count_patch(std::size_t row, const double* z_before, const double* z, const double* z_after);
  double bekker_b(long nodes, long edges) const noexcept;
  void run_task(std::span<const SoilContactBody> bodies, double dt, std::size_t task);
  void contact_forces(std::span<const SoilContactBody> bodies, double dt, double b, std::size_t row);
  void bulldoze(std::vector<std::uint64_t>& rim, double volume);
  void map_tiles(std::size_t body);
  void write_back(std::size_t task);
  void release(std::size_t body);
  void sum_load(std::size_t task);
  // A node found in contact, with its grid index.
  struct ContactRef {
    SoilNode* node;
    int i, j;
  };
  Params params_;
  double top_ = 0;  // highest surface level anywhere (z0 unless bulldozing heaped soil)
  int nx_ = 0, ny_ = 0;
  double x_min_ = 0, y_min_ = 0;
  NodeStore store_;
  std::vector<std::vector<ContactRef>> contacts_;  // per body: its nodes in contact after the last update
  bool contacts_disjoint_ = true;                  // whether no node is in two of those lists
  std::uint32_t update_count_ = 0;                 // updates so far
  long last_visited_ = 0;
  long parallel_min_nodes_ = kDefaultParallelMinNodes;
  std::size_t piece_nodes_ = 0;
  UpdateTimings* timings_ = nullptr;
  std::unique_ptr<Work> work_;
};

}  // namespace motive::plugins::scm
