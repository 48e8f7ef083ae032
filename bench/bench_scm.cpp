// Cost of the SCM soil (plugins/terrain/scm/scm_soil.h).
//
// BM_ScmSoilUpdate/<spacing mm>/<threads>: one soil update (footprints, ray
// casts, pressures, shears, node write-back) under four wheels of the
// HMMWV's size (radius 0.467 m, width 0.254 m, track 1.8 m, wheelbase 3.4 m)
// rolling along x at 5 m/s, 6 cm deep, over a 50 m x 50 m patch: how the
// cost grows with the grid resolution.  "nodes" is the nodes visited a step,
// "soil_rtf" the update's wall time over the 2 ms step it stands for.
// BM_ScmSoilUpdateYawed: the same wheels heading 45 degrees off the grid's
// axes (as the hmmwv_scm scenario starts), where a wheel's footprint
// covers a quarter of its world bounding box.
// BM_ScmSoilUpdateParallel: the first case with the parallel loops forced
// on whatever the domain size (the default runs small domains serially).
// The update cases also report where an update's time goes (UpdateTimings,
// wall time, us): prep_us (footprints, rows, tiles, tasks; rows_us of it
// each body's rows, parallel on 2 threads, the rest serial), tasks_us
// (the tasks' wall time; work_us their summed own times: on 2 threads
// tasks_us near work_us / 2 means they ran side by side), finish_us (serial:
// loads, the nodes left for the end).
// BM_ScmSoilPlate/<side mm>/<threads>: a square plate 2 cm deep at 5 cm
// spacing, side 0.25 to 4 m (25 to 6400 nodes in contact, all of them
// visited): how the cost grows with the number of active nodes ("per_node"
// is the wall time per visited node).
// BM_ScmReducedVehicle/<threads>: a 2400 kg box chassis on four rigid wheels
// (revolute joints), driven by 800 N m each, 2 s on 5 cm soil in a System
// (kernel step included); "rtf" is wall time over simulated time.
#include "scm_soil.h"
#include "scm_terrain.h"

#include "motive/kernel/system.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>

namespace {

using namespace motive;
using namespace motive::plugins::scm;

constexpr double kPi = std::numbers::pi;

Params soil(double spacing) {
  Params p;
  p.length = 50, p.width = 50, p.spacing = spacing;
  p.bekker_kphi = 2e6, p.bekker_kc = 0, p.bekker_n = 1.1;
  p.cohesion = 0, p.friction_angle = kPi / 6, p.janosi_k = 0.01;
  p.elastic_stiffness = 2e8, p.damping = 3e4;
  return p;
}

void run_update(benchmark::State& state, bool force_parallel, double heading = 0) {
  const double spacing = state.range(0) * 1e-3;
  SoilGrid grid(soil(spacing));
  grid.set_threads(static_cast<int>(state.range(1)));
  if (force_parallel) grid.set_parallel_min_nodes(0);
  UpdateTimings timings;
  grid.set_timings(&timings);
  const ContactShape wheel = ContactShape::cylinder(0.467, 0.127);
  const Mat3 R_heading = Eigen::AngleAxisd(heading, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 R_axle = R_heading * Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
  const double dt = 2e-3, v = 5;
  std::vector<SoilContactBody> bodies(4);
  double s = -20;  // m, along the heading
  for (auto _ : state) {
    for (int k = 0; k < 4; ++k) {
      SoilContactBody& b = bodies[k];
      b.body = BodyId{k + 1};
      b.shape = &wheel;
      b.X_WS.linear() = R_axle;
      b.X_WS.translation() = R_heading * Vec3(s + (k < 2 ? 1.7 : -1.7), k % 2 ? 0.9 : -0.9, 0.467 - 0.06);
      b.p_W = b.X_WS.translation();
      b.v_W = R_heading * Vec3(v, 0, 0);
      b.w_W = R_heading * Vec3(0, v / 0.467, 0);
    }
    benchmark::DoNotOptimize(grid.update(bodies, dt));
    s += v * dt;
    if (s > 15) s = -15;
  }
  state.counters["nodes"] = static_cast<double>(grid.last_visited());
  state.counters["stored"] = static_cast<double>(grid.num_stored_nodes());
  // the update's phases (UpdateTimings), us: serial preparation, the tasks'
  // wall time and their summed work, serial finish
  const double per = 1e6 / static_cast<double>(std::max(1L, timings.updates));
  state.counters["prep_us"] = timings.prepare * per;
  state.counters["rows_us"] = timings.rows * per;
  state.counters["tasks_us"] = timings.tasks * per;
  state.counters["work_us"] = timings.task_work * per;
  state.counters["finish_us"] = timings.finish * per;
  state.counters["soil_rtf"] = benchmark::Counter(dt, benchmark::Counter::kIsIterationInvariantRate |
                                                              benchmark::Counter::kInvert);
}

void BM_ScmSoilUpdate(benchmark::State& state) { run_update(state, false); }
void BM_ScmSoilUpdateYawed(benchmark::State& state) { run_update(state, false, kPi / 4); }
void BM_ScmSoilUpdateParallel(benchmark::State& state) { run_update(state, true); }

BENCHMARK(BM_ScmSoilUpdate)
    ->ArgsProduct({{100, 50, 25, 10}, {1, 2}})
    ->ArgNames({"spacing_mm", "threads"})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScmSoilUpdateYawed)
    ->ArgsProduct({{100, 50, 25, 10}, {1, 2}})
    ->ArgNames({"spacing_mm", "threads"})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScmSoilUpdateParallel)
    ->ArgsProduct({{50, 25, 10}, {1, 2}})
    ->ArgNames({"spacing_mm", "threads"})
    ->Unit(benchmark::kMicrosecond);

void BM_ScmSoilPlate(benchmark::State& state) {
  const double side = state.range(0) * 1e-3, dt = 2e-3, v = 1;
  SoilGrid grid(soil(0.05));
  grid.set_threads(static_cast<int>(state.range(1)));
  // (side / 5 cm)^2 nodes, give or take a row as it slides 2 mm a step
  const ContactShape plate = ContactShape::box(Vec3(side / 2, side / 2, 0.05));
  SoilContactBody b;
  b.body = BodyId{1};
  b.shape = &plate;
  double x = -20;
  for (auto _ : state) {
    b.X_WS.translation() = Vec3(x + 0.0125, 0.0125, 0.05 - 0.02);
    b.p_W = b.X_WS.translation();
    b.v_W = Vec3(v, 0, 0);
    benchmark::DoNotOptimize(grid.update({&b, 1}, dt));
    x += v * dt;
    if (x > 20) x = -20;
  }
  state.counters["nodes"] = static_cast<double>(grid.last_visited());
  state.counters["per_node"] = benchmark::Counter(static_cast<double>(grid.last_visited()),
                                                  benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}
BENCHMARK(BM_ScmSoilPlate)
    ->ArgsProduct({{250, 500, 1000, 2000, 4000}, {1, 2}})
    ->ArgNames({"side_mm", "threads"})
    ->Unit(benchmark::kMicrosecond);

void BM_ScmReducedVehicle(benchmark::State& state) {
  const double h = 2e-3, duration = 2.0;
  for (auto _ : state) {
    Params p = soil(0.05);
    p.threads = static_cast<int>(state.range(0));
    motive::plugins::SCMTerrain terrain(p);
    System system;
    system.set_gravity(Vec3(0, 0, -9.81));
    BodySpec chassis{"chassis", 2400, Vec3(1500, 3500, 4000).asDiagonal(), Vec3(-20, 0, 0.6)};
    const BodyId c = system.add_body(chassis);
    std::vector<BodyId> wheels;
    for (int k = 0; k < 4; ++k) {
      const Vec3 at(-20 + (k < 2 ? 1.7 : -1.7), k % 2 ? 0.9 : -0.9, 0.467 + 0.01);
      BodySpec w{"wheel " + std::to_string(k), 60, Vec3(4, 7, 4).asDiagonal(), at};
      const BodyId id = system.add_body(w);
      system.add_revolute("axle " + std::to_string(k), c, id, frame_from_z_axis(at, Vec3::UnitY()));
      ContactShapeSpec s;
      s.name = "tire " + std::to_string(k);
      s.body = id;
      s.shape = ContactShape::cylinder(0.467, 0.127);
      s.shape.R_BS = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
      s.group = kContactGroupVehicle;
      s.mask = ~kContactGroupVehicle;
      system.add_contact_shape(s);
      wheels.push_back(id);
    }
    IntegratorSettings integrator;
    integrator.fast_mode = true;
    system.set_integrator(integrator);
    terrain.initialize(BuildContext(system));
    system.finalize();
    for (int k = 0; k < static_cast<int>(duration / h); ++k) {
      system.clear_external_loads();
      if (!terrain.synchronize(system.time(), {}).ok) state.SkipWithError("soil synchronize failed");
      for (BodyId w : wheels) {
        const Vec3 axis = system.body(w).R_WB.col(1);
        system.add_external_torque(w, 800 * axis);
        system.add_external_torque(c, -800 * axis);
      }
      system.step(h);
    }
    benchmark::DoNotOptimize(system.body(c).p_W);
  }
  state.counters["rtf"] = benchmark::Counter(duration, benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}
BENCHMARK(BM_ScmReducedVehicle)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
