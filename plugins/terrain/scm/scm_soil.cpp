#include "scm_soil.h"

#include "vertical_ray.h"

#include "motive/kernel/thread_team.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <time.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace motive::plugins::scm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// the calling thread's CPU time, s (not its wall time: immune to preemption on a busy machine)
double thread_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
constexpr double kInf = std::numeric_limits<double>::infinity();

// One row of nodes under one shape's footprint: nodes (i0..i1, j), their
// buffer slots offset..offset + i1 - i0 (empty when i1 < i0).
struct Row {
  int body = 0;  // index into the update's bodies
  int j = 0;
  int i0 = 0, i1 = -1;
  std::size_t offset = 0;
  int size() const { return i1 - i0 + 1; }
};

// The rows of one body: rows[first + (j - j0)] for j in [j0, j1], ending at last.
struct BodyRows {
  std::size_t first = 0, last = 0;
  int j0 = 0, j1 = -1;
  bool whole = true;          // one task for all its rows
  bool rows_in_task = false;  // its rows and tiles found in its task (else before the tasks)
  std::size_t slots0 = 0;     // its rows' first slot
  std::size_t bound = 0;      // slots set aside for it: rows x its box's width
  std::size_t visited = 0;    // nodes under its rows
};

// A parallel task: rows [begin, end) of one body, a whole body or a piece
// of a large one; a piece casts the rays of the rows next to it once more
// (into its halo), for the patch's perimeter, so that tasks need not wait
// for each other.
struct Task {
  std::size_t body = 0;
  std::size_t begin = 0, end = 0;
  std::size_t halo = 0;        // its two halo rows' first slot in Work::halo_z
  std::size_t halo_width = 0;  // slots of each halo row (the body's widest row)
  bool whole_body = true;
};

// One row's share of a body's load, summed in the row's node order.
// (on a cache line or two of its own: the rows at the ends of two bodies' runs
// are summed node by node on two threads)
struct alignas(64) RowSum {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
  Vec3 pressure_moment = Vec3::Zero();  // sum of f_z times the node's point (centre of pressure)
  double stiffness = 0, damping = 0;    // d(-f_z)/dz and d(-f_z)/dv_z summed over the loaded nodes
  int nodes = 0;
  int boundary_edges = 0;
  double max_sinkage = 0;
  double displaced = 0;  // m^3, soil the plastic flow pushed away (bulldozing)
};

}  // namespace

// Buffers of one update, kept between updates so that a step allocates
// nothing once they have grown to the footprints' size.
struct SoilGrid::Work {
  std::unique_ptr<ThreadTeam> team;  // threads > 1 only
  int threads = 1;
  std::vector<Row> rows;
  std::vector<BodyRows> body_rows;
  std::vector<Task> tasks;
  bool split = false;                   // whether a body is split into pieces
  bool disjoint = true;                 // whether no two bodies' footprints share a node
  std::vector<double> contact_z;        // per slot: the body's underside where in contact, +inf elsewhere
  std::vector<double> halo_z;           // as contact_z, for the tasks' halo rows
  std::vector<SoilNode*> stored;        // per slot in contact: the stored node, nullptr when new
  // a list of nodes on a cache line of its own: the tasks of two bodies on
  // two threads push into their lists at once (a shared line would move
  // between the cores at every push)
  struct alignas(64) RefList {
    std::vector<ContactRef> v;
  };
  std::vector<RefList> lists;     // per body: its nodes in contact, being gathered
  std::vector<RefList> deferred;  // per body: nodes that left it, inside another's box
  // nodes in contact in tiles not made yet when the body's task ran (its
  // rows found in the task: tiles are made on one thread, after the tasks)
  struct Late {
    std::size_t at;
    int i, j;
  };
  struct alignas(64) LateList {
    std::vector<Late> v;
  };
  std::vector<LateList> late;
  SoilNode zero;           // what a node of a tile not made yet reads as (never written)
  std::size_t bound_total = 0;  // slots set aside, all bodies (the size of an update)
  std::vector<char> in_task;            // per body: one task, alone on its nodes: it writes them back itself
  std::vector<std::size_t> task_new;    // per task: nodes it stored for the first time
  std::vector<double> task_seconds;     // per task: its wall time (timings on)
  std::vector<double> task_cpu;         // per task: its thread's CPU time in it (timings on)
  std::vector<char> task_on_caller;     // per task: whether the calling thread ran it (timings on)
  std::vector<std::thread::id> task_thread;  // per task: the thread that ran it (timings on)
  SoilLoad* loads = nullptr;            // the update's loads, one per body
  std::vector<SoilNode> next;           // per slot in contact: its new state
  std::vector<RowSum> sums;
  std::vector<double> b_of;             // per body: Bekker's b
  std::vector<long> edges;              // per body: its patch's boundary edges
  std::vector<PreparedMesh> meshes;     // per body, for mesh shapes
  std::vector<RowRayCaster> casters;    // per body, for the other shapes
  std::vector<Footprint> footprints;
  std::vector<std::array<int, 4>> box;  // per body: i_min, i_max, j_min, j_max bounding its rows (its footprint's box)
  // per body: the tiles under its rows, tile (ti, tj) at (tj - tj0) * ni + ti - ti0
  // (nullptr where no row is); last step's kept, to find most of them again
  struct alignas(64) Tiles {  // (a line of its own: a task swaps and fills its body's)
    int ti0 = 0, tj0 = 0, ni = 0, nj = 0;
    std::vector<NodeStore::Tile*> at;
    NodeStore::Tile* find(int ti, int tj) const {
      if (ti < ti0 || tj < tj0 || ti >= ti0 + ni || tj >= tj0 + nj) return nullptr;
      return at[static_cast<std::size_t>((tj - tj0) * ni + (ti - ti0))];
    }
  };
  std::vector<Tiles> tiles, old_tiles;
  struct MissingTile {
    std::size_t at;
    int ti, tj;
  };
  std::vector<std::vector<MissingTile>> missing;  // per body: tiles under its rows not made yet
  double tan_phi = 0;                   // of the friction angle, once

  // f(t) for t in [0, n) on the team, task t on thread t mod size (the
  // caller is thread 0), the same way every step while all threads run
  // (ThreadTeam keeps part p on thread p mod size), so that a body's nodes
  // stay in one core's cache.  Bodies come in axle order, left then right,
  // so on two threads one takes the left wheels and the other the right:
  // a rear wheel runs in its front wheel's rut, whose nodes that thread
  // wrote when the front wheel passed.  (On hmmwv_scm_1cm, thread clocks
  // over updates in which both threads ran their own tasks: the two
  // threads' tasks took 5.0 % more CPU than one thread's; dealt back and
  // forth, one front and one rear wheel of opposite sides each, 7.8 %; the
  // busier half 53 to 54 % of the tasks' CPU either way.)
  // The thread deal() means task t for (with at most 1024 parts).
  std::size_t thread_of(std::size_t t) const { return t % static_cast<std::size_t>(threads); }
  template <class F>
  void deal(std::size_t n, F&& f) {
    constexpr std::size_t kParts = 1024;  // ThreadTeam's limit
    const std::size_t parts = std::min(n, kParts);
    team->run(static_cast<int>(parts), [&](int p) {
      for (std::size_t t = static_cast<std::size_t>(p); t < n; t += kParts) f(t);
    });
  }

  bool hit(std::size_t k, int i, int j) const {
    const BodyRows& br = body_rows[k];
    if (j < br.j0 || j > br.j1) return false;
    const Row& row = rows[br.first + static_cast<std::size_t>(j - br.j0)];
    return i >= row.i0 && i <= row.i1 && contact_z[row.offset + static_cast<std::size_t>(i - row.i0)] < kInf;
  }
};

SoilGrid::SoilGrid(const Params& params)
    : params_(params), store_(params.center_W.z()), work_(std::make_unique<Work>()) {
  nx_ = static_cast<int>(std::floor(params_.length / params_.spacing + 1e-9));
  ny_ = static_cast<int>(std::floor(params_.width / params_.spacing + 1e-9));
  x_min_ = params_.center_W.x() - params_.length / 2;
  y_min_ = params_.center_W.y() - params_.width / 2;
  top_ = params_.center_W.z();
  work_->tan_phi = std::tan(params_.friction_angle);
  set_threads(params_.threads);
}

SoilGrid::~SoilGrid() = default;
SoilGrid::SoilGrid(SoilGrid&&) noexcept = default;

void SoilGrid::set_threads(int threads) {
  // 0: TBB's limit, which `motive run --threads N` sets (a global_control)
  if (threads <= 0)
    threads = static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  threads = std::clamp(threads, 1, 256);
  work_->team.reset();
  if (threads > 1) {
    work_->team = std::make_unique<ThreadTeam>(threads);
    // the helpers wait for the next update spinning for 250 us, then sleep:
    // a vehicle's step between two updates takes ~40 us on an idle machine,
    // and on a busy one a helper spinning for longer only takes the caller's
    // share of the cores (the team's default, 2 ms, is for a large model's step)
    work_->team->set_spin_limit_us(250);
  }
  work_->threads = threads;
}

int SoilGrid::threads() const noexcept { return work_->threads; }

void SoilGrid::forget_nodes() noexcept {
  store_.clear();
  // the bodies' tile tables point into the store: found again next update
  for (auto* tables : {&work_->tiles, &work_->old_tiles})
    for (Work::Tiles& t : *tables) t.ni = t.nj = 0, t.at.clear();
  for (auto& m : work_->missing) m.clear();
  for (auto& list : contacts_) list.clear();
}

bool SoilGrid::on_patch(double x, double y) const noexcept {
  return x >= x_min_ && x <= x_of(nx_) && y >= y_min_ && y <= y_of(ny_);
}

double SoilGrid::height(double x, double y) const noexcept {
  if (!on_patch(x, y)) return kNaN;
  const double z0 = params_.center_W.z();
  const double u = (x - x_min_) / params_.spacing, v = (y - y_min_) / params_.spacing;
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, std::max(nx_ - 1, 0));
  const int j = std::clamp(static_cast<int>(std::floor(v)), 0, std::max(ny_ - 1, 0));
  const double fu = u - i, fv = v - j;
  auto level = [&](int a, int b) {
    const SoilNode* n = node(a, b);
    return n ? n->level : z0;
  };
  return (1 - fu) * (1 - fv) * level(i, j) + fu * (1 - fv) * level(i + 1, j) + (1 - fu) * fv * level(i, j + 1) +
         fu * fv * level(i + 1, j + 1);
}

// Before the tasks, on the calling thread: each shape's footprint (the part
// of the shape below the soil's highest level), the box of nodes it spans,
// slots for its rows and whether its task finds its rows itself; the rows
// of the bodies that are cut into pieces, and their tiles; the tasks.  A
// body whose task finds its rows and tiles takes that work (about 1.5 us a
// wheel at 1 cm) off the serial part; dealt to the team before the tasks
// instead, the bodies' rows cost more than they saved (at 1 cm, 7.6 us an
// update serial, 20.4 us on two threads, a fork-join more and the rows a
// helper wrote read back by the caller).
void SoilGrid::find_rows(std::span<const SoilContactBody> bodies) {
  Work& w = *work_;
  const std::size_t nb = bodies.size();
  if (w.meshes.size() < nb) {
    w.meshes.resize(nb), w.casters.resize(nb), w.footprints.resize(nb);
    w.missing.resize(nb), w.late.resize(nb);
    w.tiles.resize(nb), w.old_tiles.resize(nb);
  }
  w.body_rows.resize(nb);
  w.box.resize(nb);
  const Clock::time_point started = timings_ ? Clock::now() : Clock::time_point{};
  // the bodies' rows in body order, their slots one after the other
  std::size_t rows = 0, slots = 0;
  for (std::size_t k = 0; k < nb; ++k) {
    prepare_body(bodies, k, rows, slots);
    rows += w.body_rows[k].last - w.body_rows[k].first;
    slots += w.body_rows[k].bound;
  }
  w.rows.resize(rows);
  w.bound_total = slots;
  // a body finds its rows in its task unless it is to be cut into pieces:
  // above half the update's slots (a thread's share on two threads, whatever
  // the threads, so that the order tiles are made in is the same for any),
  // or pieces asked for (tests)
  for (std::size_t k = 0; k < nb; ++k) {
    BodyRows& br = w.body_rows[k];
    w.late[k].v.clear();
    if (br.last == br.first) continue;  // (its table of tiles emptied already)
    br.rows_in_task = piece_nodes_ == 0 && 2 * br.bound <= slots;
    if (br.rows_in_task) continue;
    br.visited = body_rows(k);
    map_tiles(k);
    // tiles no body had made yet, in body order
    for (const auto& [at, ti, tj] : w.missing[k]) w.tiles[k].at[at] = &store_.tile(ti, tj);
  }
  if (timings_) timings_->rows += seconds_since(started);
  // footprints' bounding boxes pairwise: whether a task may write its
  // body's nodes back without meeting another body's
  w.disjoint = true;
  for (std::size_t a = 0; a < nb && w.disjoint; ++a)
    for (std::size_t c = a + 1; c < nb && w.disjoint; ++c) {
      const std::array<int, 4>&p = w.box[a], &q = w.box[c];
      if (p[1] >= p[0] && q[1] >= q[0] && p[0] <= q[1] && q[0] <= p[1] && p[2] <= q[3] && q[2] <= p[3]) w.disjoint = false;
    }
  w.contact_z.resize(slots);
  w.stored.resize(slots);
  w.next.resize(slots);
  w.sums.resize(w.rows.size());  // every field set by the tasks
  plan_tasks();
}

// Body k's footprint, the box of nodes it spans (with a node to spare on
// each side in i: the rows' x ranges are the hull's within round-off), its
// rows' place in Work::rows from `rows` on and its slots from `slots` on.
void SoilGrid::prepare_body(std::span<const SoilContactBody> bodies, std::size_t k, std::size_t rows,
                            std::size_t slots) {
  Work& w = *work_;
  const double dx = params_.spacing;
  w.missing[k].clear();
  BodyRows& br = w.body_rows[k];
  br = BodyRows{};
  br.first = br.last = rows;
  br.slots0 = slots;
  std::array<int, 4>& box = w.box[k];
  box = {0, -1, 0, -1};
  // grid indices clamped as doubles first: a body far off the patch must not overflow an int
  auto index = [](double u, int n) { return static_cast<int>(std::clamp(u, -1.0, n + 1.0)); };
  constexpr double kMargin = 1e-9;  // m, so that round-off in the footprint drops no node on its edge
  const SoilContactBody& b = bodies[k];
  // (no rows: the body's table of tiles emptied)
  const auto no_rows = [&] { map_tiles(k); };
  if (!ray_castable(b.shape->kind)) return no_rows();
  const Vec3 c = b.X_WS.translation();
  if (c.z() - world_half_extents(*b.shape, b.X_WS.linear()).z() > top_) return no_rows();
  Footprint& fp = w.footprints[k];
  if (b.shape->kind == ShapeKind::Mesh) {
    // a mesh: its triangles below the soil's top, binned; the footprint is their bounds
    w.meshes[k].prepare(*b.shape, b.X_WS, top_, 2 * dx);
    if (w.meshes[k].empty()) return no_rows();
    fp.set_box(w.meshes[k].lower(), w.meshes[k].upper());
  } else {
    if (!fp.prepare(*b.shape, b.X_WS, top_)) return no_rows();
    w.casters[k].prepare(*b.shape, b.X_WS);
  }
  br.j0 = std::max(0, index(std::ceil((fp.y_min() - kMargin - y_min_) / dx), ny_));
  br.j1 = std::min(ny_, index(std::floor((fp.y_max() + kMargin - y_min_) / dx), ny_));
  const int i0 = std::max(0, index(std::ceil((fp.x_min() - kMargin - x_min_) / dx), nx_) - 1);
  const int i1 = std::min(nx_, index(std::floor((fp.x_max() + kMargin - x_min_) / dx), nx_) + 1);
  if (br.j1 < br.j0 || i1 < i0) return no_rows();
  br.last = br.first + static_cast<std::size_t>(br.j1 - br.j0 + 1);
  box = {i0, i1, br.j0, br.j1};
  br.bound = (br.last - br.first) * static_cast<std::size_t>(i1 - i0 + 1);
}

// Body k's rows into its place in Work::rows, their slots from its first
// on; returns the nodes under them.
std::size_t SoilGrid::body_rows(std::size_t k) {
  Work& w = *work_;
  const double dx = params_.spacing;
  const BodyRows& br = w.body_rows[k];
  const std::array<int, 4>& box = w.box[k];
  auto index = [](double u, int n) { return static_cast<int>(std::clamp(u, -1.0, n + 1.0)); };
  constexpr double kMargin = 1e-9;  // m, as in prepare_body
  const Footprint& fp = w.footprints[k];
  std::size_t slots = br.slots0;
  for (int j = br.j0; j <= br.j1; ++j) {
    Row& row = w.rows[br.first + static_cast<std::size_t>(j - br.j0)];
    row = Row{};
    row.body = static_cast<int>(k), row.j = j, row.offset = slots;
    double lo = 0, hi = 0;
    if (fp.x_range(std::clamp(y_of(j), fp.y_min(), fp.y_max()), lo, hi)) {
      // (within the box but by round-off: clamped, so that the slots set aside hold the rows)
      row.i0 = std::max(box[0], index(std::ceil((lo - kMargin - x_min_) / dx), nx_));
      row.i1 = std::min(box[1], index(std::floor((hi + kMargin - x_min_) / dx), nx_));
    }
    if (row.i1 < row.i0) row.i0 = 0, row.i1 = -1;
    slots += static_cast<std::size_t>(std::max(0, row.size()));
  }
  return slots - br.slots0;
}

// The tiles under body k's rows, most of them found in the body's table of
// the last step (a wheel moves a node or two a step), the others in the
// store's map (read only: several bodies at once); those not made yet go to
// Work::missing, made after on one thread.
void SoilGrid::map_tiles(std::size_t k) {
  Work& w = *work_;
  std::swap(w.tiles[k], w.old_tiles[k]);
  Work::Tiles& t = w.tiles[k];
  const Work::Tiles& old = w.old_tiles[k];
  const std::array<int, 4>& b = w.box[k];
  if (b[1] < b[0]) {
    t.ni = t.nj = 0;
    t.at.clear();
    return;
  }
  t.ti0 = NodeStore::tile_of(b[0]), t.tj0 = NodeStore::tile_of(b[2]);
  t.ni = NodeStore::tile_of(b[1]) - t.ti0 + 1, t.nj = NodeStore::tile_of(b[3]) - t.tj0 + 1;
  t.at.assign(static_cast<std::size_t>(t.ni * t.nj), nullptr);
  // a band of rows of one tile row at a time (rows come in j order): each
  // tile under one of them looked up once, rather than once a row
  const std::vector<Row>& rows = w.rows;
  const std::size_t last = w.body_rows[k].last;
  for (std::size_t first = w.body_rows[k].first; first < last;) {
    const int tj = NodeStore::tile_of(rows[first].j);
    std::size_t end = first;
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    for (; end < last && NodeStore::tile_of(rows[end].j) == tj; ++end)
      if (rows[end].size() > 0) lo = std::min(lo, NodeStore::tile_of(rows[end].i0)), hi = std::max(hi, NodeStore::tile_of(rows[end].i1));
    for (int ti = lo; ti <= hi; ++ti) {
      // (a row's tiles are contiguous, but the band's rows need not cover every tile between lo and hi)
      bool under = false;
      for (std::size_t r = first; r < end && !under; ++r)
        under = rows[r].size() > 0 && NodeStore::tile_of(rows[r].i0) <= ti && ti <= NodeStore::tile_of(rows[r].i1);
      if (!under) continue;
      const std::size_t at = static_cast<std::size_t>((tj - t.tj0) * t.ni + (ti - t.ti0));
      NodeStore::Tile* e = old.find(ti, tj);
      if (!e) e = store_.find_tile(ti, tj);
      if (e) t.at[at] = e;
      else w.missing[k].push_back({at, ti, tj});
    }
    first = end;
  }
}

// Tasks: a body each, large bodies cut into pieces of about an equal share
// of the nodes so that the threads get comparable work; each row is summed
// alone and rows are combined in order, so the cut changes no result.
void SoilGrid::plan_tasks() {
  Work& w = *work_;
  const std::size_t nb = w.body_rows.size(), slots = w.bound_total;
  w.tasks.clear();
  w.split = false;
  const std::size_t share = (slots + static_cast<std::size_t>(w.threads) - 1) / static_cast<std::size_t>(w.threads);
  const std::size_t target = piece_nodes_ > 0 ? piece_nodes_ : std::max(kMinPieceNodes, share);
  w.in_task.assign(nb, 0);
  std::size_t halo = 0;
  for (std::size_t k = 0; k < nb; ++k) {
    const BodyRows& br = w.body_rows[k];
    if (br.last == br.first) continue;
    if (br.rows_in_task) {
      // one task (its rows are not known yet)
      Task t;
      t.body = k, t.begin = br.first, t.end = br.last, t.whole_body = true, t.halo = halo;
      w.tasks.push_back(t);
      w.body_rows[k].whole = true;
      w.in_task[k] = w.disjoint;
      continue;
    }
    std::size_t nodes = 0, widest = 0;
    for (std::size_t r = br.first; r < br.last; ++r) {
      nodes += static_cast<std::size_t>(std::max(0, w.rows[r].size()));
      widest = std::max<std::size_t>(widest, static_cast<std::size_t>(std::max(0, w.rows[r].size())));
    }
    const std::size_t pieces = std::clamp<std::size_t>((nodes + target - 1) / target, 1, br.last - br.first);
    std::size_t r = br.first, done = 0;
    for (std::size_t piece = 0; piece < pieces; ++piece) {
      Task t;
      t.body = k, t.begin = r, t.whole_body = pieces == 1, t.halo = halo;
      const std::size_t until = nodes * (piece + 1) / pieces;  // nodes done at this piece's end
      while (r < br.last && (done < until || r == t.begin) && (br.last - r) > (pieces - piece - 1)) {
        done += static_cast<std::size_t>(std::max(0, w.rows[r].size()));
        ++r;
      }
      if (piece + 1 == pieces) r = br.last;
      t.end = r;
      if (!t.whole_body) t.halo_width = widest, halo += 2 * widest;
      w.tasks.push_back(t);
    }
    w.split = w.split || pieces > 1;
    w.body_rows[k].whole = pieces == 1;
    w.in_task[k] = pieces == 1 && w.disjoint;
  }
  w.halo_z.resize(halo);
  w.task_new.assign(w.tasks.size(), 0);
}

// Vertical rays along one row: a node is in contact where the body's
// underside lies below its plastic surface z0 - z_p.
void SoilGrid::cast_rays(std::span<const SoilContactBody> bodies, std::size_t r, double* z, SoilNode** stored_out) {
  Work& w = *work_;
  const Row& row = w.rows[r];
  const int n = row.size();
  if (n <= 0) return;
  const std::size_t k = static_cast<std::size_t>(row.body);
  const double y = y_of(row.j);
  if (bodies[k].shape->kind == ShapeKind::Mesh) {
    for (int a = 0; a < n; ++a) z[a] = w.meshes[k].lowest_entry_height(x_of(row.i0 + a), y).value_or(kInf);
  } else {
    w.casters[k].cast_row(y, x_min_, params_.spacing, row.i0, n, z);
  }
  const double z0 = params_.center_W.z();
  const Work::Tiles& tiles = w.tiles[k];
  const int tj = NodeStore::tile_of(row.j);
  for (int a = 0; a < n; ++a) {
    // no surface lies above top_: only those rays read the node
    if (!(z[a] < top_)) {
      z[a] = kInf;
      continue;
    }
    const int i = row.i0 + a;
    // a tile not made yet (a body whose task found its rows) holds untouched nodes
    NodeStore::Tile* tile = tiles.find(NodeStore::tile_of(i), tj);
    SoilNode* node = tile ? &NodeStore::in_tile(*tile, i, row.j) : &w.zero;
    if (!(z[a] < z0 - node->plastic_sinkage)) {
      z[a] = kInf;
    } else if (stored_out) {
      stored_out[a] = node;
      if (!tile) w.late[k].v.push_back({row.offset + static_cast<std::size_t>(a), i, row.j});
    }
  }
}

// Contact nodes of one row and the edges between them and free nodes (the
// contact patch's perimeter, for Bekker's b = 2 A / P); z_* are the contact
// heights of the row and of the rows before and after it (nullptr: none).
void SoilGrid::count_patch(std::size_t r, const double* z_before, const double* z, const double* z_after) {
  Work& w = *work_;
  const Row& row = w.rows[r];
  const auto hit = [](const Row* q, const double* zq, int i) {
    return zq && i >= q->i0 && i <= q->i1 && zq[i - q->i0] < kInf;
  };
  const Row* before = z_before ? &w.rows[r - 1] : nullptr;
  const Row* after = z_after ? &w.rows[r + 1] : nullptr;
  RowSum& s = w.sums[r];
  s.nodes = s.boundary_edges = 0;
  for (int i = row.i0; i <= row.i1; ++i) {
    if (!(z[i - row.i0] < kInf)) continue;
    ++s.nodes;
    s.boundary_edges += !hit(&row, z, i - 1) + !hit(&row, z, i + 1) + !hit(before, z_before, i) + !hit(after, z_after, i);
  }
}

// Bekker's b = 2 A / P of a patch of `nodes` nodes and `edges` boundary edges
// (0 for no patch).
double SoilGrid::bekker_b(long nodes, long edges) const noexcept {
  const double dx = params_.spacing, area = static_cast<double>(nodes) * dx * dx;
  const double perimeter = static_cast<double>(edges) * dx;
  return perimeter > 0 ? 2 * area / perimeter : 0;
}

// One task's rays, patch counts and (unless the body is cut into pieces and
// b depends on the whole patch) forces.
void SoilGrid::run_task(std::span<const SoilContactBody> bodies, double dt, std::size_t t) {
  Work& w = *work_;
  const Task& task = w.tasks[t];
  BodyRows& br = w.body_rows[task.body];
  if (br.rows_in_task) {
    br.visited = body_rows(task.body);
    map_tiles(task.body);
  }
  for (std::size_t r = task.begin; r < task.end; ++r)
    cast_rays(bodies, r, w.contact_z.data() + w.rows[r].offset, w.stored.data() + w.rows[r].offset);
  double* halo_before = nullptr;
  double* halo_after = nullptr;
  if (task.begin > br.first) {
    halo_before = w.halo_z.data() + task.halo;
    cast_rays(bodies, task.begin - 1, halo_before, nullptr);
  }
  if (task.end < br.last) {
    halo_after = w.halo_z.data() + task.halo + task.halo_width;
    cast_rays(bodies, task.end, halo_after, nullptr);
  }
  const auto z_of = [&](std::size_t q) -> const double* {
    if (q < br.first || q >= br.last) return nullptr;
    if (q >= task.begin && q < task.end) return w.contact_z.data() + w.rows[q].offset;
    return q < task.begin ? halo_before : halo_after;
  };
  for (std::size_t r = task.begin; r < task.end; ++r)
    count_patch(r, r > br.first ? z_of(r - 1) : nullptr, z_of(r), z_of(r + 1));
  if (params_.bekker_kc == 0) {
    // b leaves the pressure alone
    for (std::size_t r = task.begin; r < task.end; ++r) contact_forces(bodies, dt, 0.0, r);
  } else if (task.whole_body) {
    long nodes = 0, edges = 0;
    for (std::size_t r = task.begin; r < task.end; ++r) nodes += w.sums[r].nodes, edges += w.sums[r].boundary_edges;
    const double b = bekker_b(nodes, edges);
    for (std::size_t r = task.begin; r < task.end; ++r) contact_forces(bodies, dt, b, r);
  }
  // a whole body alone on its nodes writes their new states back here, on
  // the thread that has them in cache (a piece may not: the next piece's
  // halo reads its edge row), and lets go of the nodes that left it
  if (w.in_task[task.body]) {
    w.lists[task.body].v.clear();
    write_back(t);
    release(task.body);
  }
  if (task.whole_body) sum_load(t);
}

// A whole body's load from its rows' sums, in row order as the serial sum
// of pieces does (the point is divided by the normal force at the end), so
// that only the load crosses to the caller's core.
void SoilGrid::sum_load(std::size_t t) {
  Work& w = *work_;
  const Task& task = w.tasks[t];
  SoilLoad& l = w.loads[task.body];
  long edges = 0;
  for (std::size_t r = task.begin; r < task.end; ++r) {
    const RowSum& s = w.sums[r];
    l.nodes += s.nodes;
    edges += s.boundary_edges;
    l.force_W += s.force;
    l.torque_W += s.torque;
    l.point_W += s.pressure_moment;
    l.stiffness_z += s.stiffness;
    l.damping_z += s.damping;
    l.max_sinkage = std::max(l.max_sinkage, s.max_sinkage);
  }
  l.area = l.nodes * params_.spacing * params_.spacing;
  l.b = bekker_b(l.nodes, edges);
}

// Task t's new node states into the store, and its nodes in contact into
// its body's list.
void SoilGrid::write_back(std::size_t t) {
  Work& w = *work_;
  const Task& task = w.tasks[t];
  std::vector<ContactRef>& list = w.lists[task.body].v;
  std::size_t made = 0;
  for (std::size_t r = task.begin; r < task.end; ++r) {
    const Row& row = w.rows[r];
    for (int i = row.i0; i <= row.i1; ++i) {
      const std::size_t at = row.offset + static_cast<std::size_t>(i - row.i0);
      if (!(w.contact_z[at] < kInf)) continue;
      SoilNode* n = w.stored[at];
      if (n == &w.zero) continue;  // its tile is made after the tasks
      made += !n->stored;
      *n = w.next[at];
      list.push_back({n, i, row.j});
    }
  }
  w.task_new[t] += made;
}

// The nodes that were in contact with body k at the last update and are
// not now spring back to their plastic surface; those inside another body's
// box of rows wait for the end of the update (that body may be writing
// them).  Runs in k's task, after its write-back.
void SoilGrid::release(std::size_t k) {
  Work& w = *work_;
  std::vector<ContactRef>& later = w.deferred[k].v;
  later.clear();
  if (k >= contacts_.size() || !contacts_disjoint_) return;  // all at the end
  const double z0 = params_.center_W.z();
  const std::size_t nb = w.box.size();
  for (const ContactRef& c : contacts_[k]) {
    bool elsewhere = false;
    for (std::size_t o = 0; o < nb && !elsewhere; ++o) {
      const std::array<int, 4>& b = w.box[o];
      elsewhere = o != k && c.i >= b[0] && c.i <= b[1] && c.j >= b[2] && c.j <= b[3];
    }
    if (elsewhere) {
      later.push_back(c);
      continue;
    }
    SoilNode& n = *c.node;
    if (n.update == update_count_) continue;  // in contact again
    n.in_contact = false;
    n.level = z0 - n.plastic_sinkage;
    n.shear_displacement = n.pressure = 0;
    n.shear = 0;
  }
}

// Pressure and shear of each contact node of one row, and the row's load.
void SoilGrid::contact_forces(std::span<const SoilContactBody> bodies, double dt, double b, std::size_t r) {
  Work& w = *work_;
  const Row& row = w.rows[r];
  const SoilContactBody& body = bodies[static_cast<std::size_t>(row.body)];
  const double dx = params_.spacing, cell = dx * dx, z0 = params_.center_W.z();
  const double tan_phi = w.tan_phi;
  const double k_bekker = (b > 0 ? params_.bekker_kc / b : 0.0) + params_.bekker_kphi;
  RowSum& s = w.sums[r];
  s.force.setZero(), s.torque.setZero(), s.pressure_moment.setZero(), s.max_sinkage = 0, s.displaced = 0;
  s.stiffness = s.damping = 0;
  const double y = y_of(row.j);
  for (int i = row.i0; i <= row.i1; ++i) {
    const std::size_t at = row.offset + static_cast<std::size_t>(i - row.i0);
    const double z = w.contact_z[at];
    if (!(z < kInf)) continue;
    SoilNode n = *w.stored[at];
    // elastic-plastic normal pressure
    // (soil heaped above z0 by bulldozing yields without resistance)
    const double sinkage = z0 - z;
    const double p_yield = k_bekker * std::pow(std::max(0.0, sinkage), params_.bekker_n);
    double p = params_.elastic_stiffness * (sinkage - n.plastic_sinkage);
    // the pressure's slope in the sinkage: elastic, or Bekker's along the yield
    double dp_dz = params_.elastic_stiffness;
    if (p > p_yield) {
      dp_dz = sinkage > 0 ? params_.bekker_n * p_yield / sinkage : 0.0;
      const double before = n.plastic_sinkage;
      n.plastic_sinkage = sinkage - p_yield / params_.elastic_stiffness;
      p = p_yield;
      s.displaced += (n.plastic_sinkage - before) * cell;
    }
    const Vec3 point(x_of(i), y, z);
    const Vec3 lever = point - body.p_W;
    const Vec3 v = body.v_W + body.w_W.cross(lever);
    p = std::max(0.0, p - params_.damping * v.z());
    if (p > 0) s.stiffness += dp_dz * cell, s.damping += params_.damping * cell;
    // Janosi-Hanamoto shear on the accumulated sliding
    const double v_slide = std::sqrt(v.x() * v.x() + v.y() * v.y());
    n.shear_displacement = (n.in_contact ? n.shear_displacement : 0.0) + v_slide * dt;
    const double tau = (params_.cohesion + p * tan_phi) * (1 - std::exp(-n.shear_displacement / params_.janosi_k));
    Vec3 f(0, 0, p * cell);
    if (v_slide > 1e-12) f.head<2>() = -(tau * cell / v_slide) * v.head<2>();
    n.pressure = p, n.shear = static_cast<float>(tau), n.level = z, n.in_contact = true, n.stored = true, n.update = update_count_;
    n.peak_pressure = std::max(n.peak_pressure, static_cast<float>(p));
    w.next[at] = n;
    s.force += f;
    s.torque += lever.cross(f);
    s.pressure_moment += f.z() * point;
    s.max_sinkage = std::max(s.max_sinkage, sinkage);
  }
}

std::vector<SoilLoad> SoilGrid::update(std::span<const SoilContactBody> bodies, double dt) {
  std::vector<SoilLoad> loads;
  update(bodies, dt, loads);
  return loads;
}

void SoilGrid::update(std::span<const SoilContactBody> bodies, double dt, std::vector<SoilLoad>& loads) {
  Work& w = *work_;
  const double z0 = params_.center_W.z();
  const std::size_t nb = bodies.size();
  ++update_count_;
  const bool timed = timings_ != nullptr;
  const Clock::time_point started = timed ? Clock::now() : Clock::time_point{};
  const double cpu_started = timed ? thread_cpu_seconds() : 0.0;
  find_rows(bodies);
  loads.assign(nb, SoilLoad{});
  for (std::size_t k = 0; k < nb; ++k) loads[k].body = bodies[k].body;
  w.loads = loads.data();
  if (w.lists.size() < nb) w.lists.resize(nb), w.deferred.resize(nb);

  // Bekker's b of each body's patch from its rows' counts
  w.b_of.assign(nb, 0.0);
  const auto patch_sizes = [&] {
    std::vector<long>& edges = w.edges;
    edges.assign(nb, 0);
    // (whole bodies: in their task, sum_load)
    for (std::size_t r = 0; r < w.rows.size(); ++r) {
      const std::size_t k = static_cast<std::size_t>(w.rows[r].body);
      if (w.body_rows[k].whole) continue;
      loads[k].nodes += w.sums[r].nodes;
      edges[k] += w.sums[r].boundary_edges;
    }
    for (std::size_t k = 0; k < nb; ++k) {
      if (w.body_rows[k].whole) continue;
      loads[k].area = loads[k].nodes * params_.spacing * params_.spacing;
      w.b_of[k] = loads[k].b = bekker_b(loads[k].nodes, edges[k]);
    }
  };
  // with k_c > 0 the rows of a body cut into pieces wait for its whole
  // patch's b before their forces
  const bool second_pass = params_.bekker_kc != 0 && w.split;
  const auto pieces_forces = [&](std::size_t t) {
    const Task& task = w.tasks[t];
    if (task.whole_body) return;
    for (std::size_t r = task.begin; r < task.end; ++r) contact_forces(bodies, dt, w.b_of[task.body], r);
  };
  const std::size_t num_tasks = w.tasks.size();
  const bool parallel = w.team && static_cast<long>(w.bound_total) >= parallel_min_nodes_ && num_tasks > 1;
  // (Work::deal: a task on the same thread from step to step)
  const auto each_task = [&](auto&& per_task) {
    if (!parallel) {
      for (std::size_t t = 0; t < num_tasks; ++t) per_task(t);
      return;
    }
    w.deal(num_tasks, per_task);
  };
  Clock::time_point tasks_start{};
  double cpu_tasks_start = 0;
  if (timed) {
    tasks_start = Clock::now();
    cpu_tasks_start = thread_cpu_seconds();
    w.task_seconds.assign(num_tasks, 0.0);
    w.task_cpu.assign(num_tasks, 0.0);
    w.task_on_caller.assign(num_tasks, 1);
    w.task_thread.assign(num_tasks, std::thread::id{});
  }
  const std::thread::id caller = std::this_thread::get_id();
  each_task([&](std::size_t t) {
    if (!timed) return run_task(bodies, dt, t);
    const Clock::time_point t0 = Clock::now();
    const double cpu0 = thread_cpu_seconds();
    run_task(bodies, dt, t);
    w.task_seconds[t] += seconds_since(t0);
    w.task_cpu[t] = thread_cpu_seconds() - cpu0;
    w.task_on_caller[t] = std::this_thread::get_id() == caller;
    w.task_thread[t] = std::this_thread::get_id();
  });
  // the tiles the tasks found missing, made in body order, and the nodes in
  // contact in them: written back here for the bodies whose tasks write
  // theirs, by the loop below for the others
  std::size_t made = 0;
  last_visited_ = 0;
  for (std::size_t k = 0; k < nb; ++k) {
    const BodyRows& br = w.body_rows[k];
    last_visited_ += static_cast<long>(br.visited);
    if (!br.rows_in_task) continue;
    for (const auto& [at, ti, tj] : w.missing[k]) w.tiles[k].at[at] = &store_.tile(ti, tj);
    for (const Work::Late& late : w.late[k].v) {
      SoilNode* n = &NodeStore::in_tile(*w.tiles[k].find(NodeStore::tile_of(late.i), NodeStore::tile_of(late.j)), late.i, late.j);
      w.stored[late.at] = n;
      if (!w.in_task[k]) continue;
      made += !n->stored;
      *n = w.next[late.at];
      w.lists[k].v.push_back({n, late.i, late.j});
    }
  }
  patch_sizes();
  if (second_pass) each_task(pieces_forces);
  Clock::time_point tasks_end{};
  double cpu_tasks_end = 0;
  if (timed) tasks_end = Clock::now(), cpu_tasks_end = thread_cpu_seconds();

  // in order: loads per body, then the node states the tasks did not write
  // back (pieces of a body, and bodies whose rows' boxes meet; where
  // footprints overlap, the later body's state wins)
  for (std::size_t k = 0; k < nb; ++k)
    if (!w.in_task[k]) w.lists[k].v.clear();
  for (std::size_t t = 0; t < num_tasks; ++t) made += w.task_new[t];
  for (std::size_t r = 0; r < w.rows.size(); ++r) {
    const Row& row = w.rows[r];
    const std::size_t k = static_cast<std::size_t>(row.body);
    if (!w.body_rows[k].whole) {
      SoilLoad& l = loads[k];
      l.force_W += w.sums[r].force;
      l.torque_W += w.sums[r].torque;
      l.point_W += w.sums[r].pressure_moment;  // divided by the normal force below
      l.stiffness_z += w.sums[r].stiffness;
      l.damping_z += w.sums[r].damping;
      l.max_sinkage = std::max(l.max_sinkage, w.sums[r].max_sinkage);
    }
    if (w.in_task[k]) continue;
    for (int i = row.i0; i <= row.i1; ++i) {
      const std::size_t at = row.offset + static_cast<std::size_t>(i - row.i0);
      if (!(w.contact_z[at] < kInf)) continue;
      SoilNode* n = w.stored[at];
      made += !n->stored;
      *n = w.next[at];
      w.lists[k].v.push_back({n, i, row.j});
    }
  }
  store_.add_stored(made);
  for (SoilLoad& l : loads) l.point_W = l.force_W.z() > 0 ? Vec3(l.point_W / l.force_W.z()) : Vec3::Zero();
  // the nodes that left contact and were not let go in a task spring back
  // to their plastic surface
  const auto let_go = [&](const std::vector<ContactRef>& list) {
    for (const ContactRef& c : list) {
      SoilNode& n = *c.node;
      if (n.update == update_count_) continue;  // in contact again
      n.in_contact = false;
      n.level = z0 - n.plastic_sinkage;
      n.shear_displacement = n.pressure = 0;
      n.shear = 0;
    }
  };
  for (std::size_t k = 0; k < contacts_.size(); ++k)
    if (!(k < nb && w.in_task[k] && contacts_disjoint_)) let_go(contacts_[k]);
  for (std::size_t k = 0; k < nb; ++k)
    if (w.in_task[k]) let_go(w.deferred[k].v);
  // this update's lists are the next one's
  contacts_.resize(std::max(contacts_.size(), nb));
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    if (k < nb) contacts_[k].swap(w.lists[k].v);
    else contacts_[k].clear();
  }
  contacts_disjoint_ = w.disjoint;
  if (timed) {
    UpdateTimings& u = *timings_;
    ++u.updates;
    u.parallel_updates += parallel;
    u.visited += last_visited_;
    u.slots += static_cast<long>(w.bound_total);
    u.prepare += std::chrono::duration<double>(tasks_start - started).count();
    u.tasks += std::chrono::duration<double>(tasks_end - tasks_start).count();
    u.finish += seconds_since(tasks_end);
    for (double t : w.task_seconds) u.task_work += t;
    double on_caller = 0, on_helpers = 0;
    for (std::size_t t = 0; t < w.task_cpu.size(); ++t) (w.task_on_caller[t] ? on_caller : on_helpers) += w.task_cpu[t];
    u.task_cpu_caller += on_caller;
    u.task_cpu_helpers += on_helpers;
    u.task_cpu_busier += std::max(on_caller, on_helpers);
    // as the deal means them to run (every thread running): the busiest thread's share
    std::array<double, 256> dealt{};
    for (std::size_t t = 0; t < w.task_cpu.size(); ++t) dealt[w.thread_of(t)] += w.task_cpu[t];
    const double busiest = *std::max_element(dealt.begin(), dealt.begin() + w.threads);
    u.task_cpu_dealt += busiest;
    u.prepare_cpu += cpu_tasks_start - cpu_started;
    u.finish_cpu += thread_cpu_seconds() - cpu_tasks_end;
    // clean: each dealt thread's tasks ran on one thread of their own
    bool clean = parallel;
    std::array<std::thread::id, 256> ran{};
    for (std::size_t t = 0; t < num_tasks && clean; ++t) {
      std::thread::id& id = ran[w.thread_of(t)];
      if (id == std::thread::id{}) id = w.task_thread[t];
      clean = id == w.task_thread[t];
    }
    for (int p = 0; p < w.threads && clean; ++p)
      for (int q = p + 1; q < w.threads && clean; ++q)
        clean = ran[static_cast<std::size_t>(p)] == std::thread::id{} || ran[static_cast<std::size_t>(p)] != ran[static_cast<std::size_t>(q)];
    if (u.record) {
      u.per_update.insert(u.per_update.end(), {cpu_tasks_start - cpu_started, thread_cpu_seconds() - cpu_tasks_end,
                                               clean ? 1.0 : 0.0, static_cast<double>(num_tasks)});
      for (std::size_t t = 0; t < num_tasks; ++t)
        u.per_update.insert(u.per_update.end(), {w.task_cpu[t], static_cast<double>(w.tasks[t].body),
                                                 static_cast<double>(w.thread_of(t))});
    }
    if (clean) {
      ++u.clean_updates;
      u.clean_task_cpu_busiest += busiest;
      for (double c : w.task_cpu) u.clean_task_cpu += c;
    }
  }
  if (params_.bulldozing) {
    std::vector<double> displaced(nb, 0);
    for (std::size_t r = 0; r < w.rows.size(); ++r) displaced[static_cast<std::size_t>(w.rows[r].body)] += w.sums[r].displaced;
    for (std::size_t k = 0; k < nb; ++k) {
      if (loads[k].nodes == 0 || !(displaced[k] > 0)) continue;
      // the rim: free nodes next to the body's contact patch
      std::vector<std::uint64_t> rim;
      const BodyRows& br = w.body_rows[k];
      for (int j = br.j0; j <= br.j1; ++j) {
        const Row& row = w.rows[br.first + static_cast<std::size_t>(j - br.j0)];
        for (int i = row.i0; i <= row.i1; ++i) {
          if (!w.hit(k, i, j)) continue;
          const int next_to[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
          for (const auto& [a, b] : next_to)
            if (a >= 0 && a <= nx_ && b >= 0 && b <= ny_ && !w.hit(k, a, b)) rim.push_back(key(a, b));
        }
      }
      bulldoze(rim, params_.flow_factor * displaced[k]);
    }
  }
}

// Bulldozing after Chrono's SCM (Tasora et al. 2021, sec. on bulldozing):
// the volume the plastic flow pushed out from under a body is spread evenly
// over the rim of its contact patch, then erosion lets every slope steeper
// than the erosion angle slide down: each pass moves a fifth of a pair's
// excess height difference from the higher node to the lower (a node has at
// most four neighbours, so a pass never overshoots), volume for volume, and
// the nodes that received soil join the next pass.  Serial, in key order:
// deterministic.
void SoilGrid::bulldoze(std::vector<std::uint64_t>& rim, double volume) {
  const double dx = params_.spacing, cell = dx * dx, z0 = params_.center_W.z();
  const auto find = [&](std::uint64_t k) {
    return store_.find(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu));
  };
  std::sort(rim.begin(), rim.end());
  rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
  // nodes under another body stay as they are
  std::erase_if(rim, [&](std::uint64_t k) {
    const SoilNode* n = find(k);
    return n && n->in_contact;
  });
  if (rim.empty()) return;
  auto raise = [&](std::uint64_t k, double dh) {
    SoilNode& n = store_.store(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu));
    n.plastic_sinkage -= dh;
    n.level = z0 - n.plastic_sinkage;
    top_ = std::max(top_, n.level);
  };
  const double dh = volume / (static_cast<double>(rim.size()) * cell);
  for (std::uint64_t k : rim) raise(k, dh);

  const double max_rise = dx * std::tan(params_.erosion_angle);
  std::vector<std::uint64_t> active = rim, next;
  for (int pass = 0; pass < params_.erosion_iterations; ++pass) {
    next = active;
    for (std::uint64_t ka : active) {
      const int i = static_cast<int>(ka >> 32), j = static_cast<int>(ka & 0xffffffffu);
      const int next_to[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& [a, b] : next_to) {
        if (a < 0 || a > nx_ || b < 0 || b > ny_) continue;
        const std::uint64_t kb = key(a, b);
        const SoilNode& na = *find(ka);  // raised: stored
        if (na.in_contact) break;
        const SoilNode* nb = find(kb);
        if (nb && nb->in_contact) continue;
        const double hb = nb ? nb->level : z0;
        const double excess = na.level - hb - max_rise;
        if (!(excess > 0)) continue;
        raise(ka, -excess / 5);
        raise(kb, excess / 5);
        next.push_back(kb);
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    active.swap(next);
  }
}

}  // namespace motive::plugins::scm
