// Kernel step cost: an N-link pendulum chain (N = 10, 100, 1000; the sparse
// factorization should make the cost linear in N) and the vehicle-sized
// skeleton of apps/kernel_demo (17 bodies, 98 equations, 8 stiff force
// elements, 10 shafts) in fast mode (one linearized iteration) and with
// Newton iterations; a hub carrying four chains on 1 and 2 threads.
// Run: build/release/bench/bench_kernel
#include "vehicle_skeleton.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

namespace motive {
namespace {

System make_chain(int links, bool fast) {
  System sys;
  sys.set_gravity({0, 0, -9.81});
  BodyId prev = kGround;
  const double L = 0.5;
  for (int i = 0; i < links; ++i) {
    BodySpec b;
    b.name = "link " + std::to_string(i);
    b.mass = 1;
    b.inertia_B = Vec3(0.001, 0.02, 0.02).asDiagonal();
    // the chain starts horizontal along x and falls
    b.position_W = {(i + 0.5) * L, 0, 0};
    const BodyId id = sys.add_body(b);
    sys.add_spherical("joint " + std::to_string(i), prev, id, frame_from_z_axis({i * L, 0, 0}, Vec3::UnitZ()));
    prev = id;
  }
  IntegratorSettings s;
  s.fast_mode = fast;
  s.max_iterations = 4;
  s.tolerance = 1e-9;
  sys.set_integrator(s);
  sys.finalize();
  return sys;
}

void BM_PendulumChain(benchmark::State& state) {
  System sys = make_chain(static_cast<int>(state.range(0)), state.range(1) != 0);
  for (auto _ : state) sys.step(1e-3);
  const SolverStatistics stats = sys.solver_statistics();
  state.counters["kkt_size"] = stats.kkt_size;
  state.counters["nnz_L"] = static_cast<double>(stats.factor_nonzeros);
  state.SetItemsProcessed(state.iterations() * state.range(0));  // links per second
}
BENCHMARK(BM_PendulumChain)
    ->ArgsProduct({{10, 100, 1000}, {1, 0}})
    ->ArgNames({"links", "fast"})
    ->Unit(benchmark::kMicrosecond);

void BM_VehicleSkeleton(benchmark::State& state) {
  const bool fast = state.range(0) != 0;
  demo::VehicleSkeleton v = demo::build_vehicle_skeleton(fast);
  // settle first, so the timing is of a loaded, moving vehicle
  for (int i = 0; i < 500; ++i) v.system.step(2e-3);
  int iterations = 0, steps = 0;
  for (auto _ : state) {
    v.system.clear_external_loads();
    v.system.add_shaft_torque(v.engine, 50.0);
    v.system.step(2e-3);
    iterations += v.system.last_iterations();
    ++steps;
  }
  state.counters["newton_iterations"] = static_cast<double>(iterations) / std::max(steps, 1);
  const SolverStatistics stats = v.system.solver_statistics();
  state.counters["kkt_size"] = stats.kkt_size;
  state.counters["nnz_L"] = static_cast<double>(stats.factor_nonzeros);
}
BENCHMARK(BM_VehicleSkeleton)->Arg(1)->Arg(0)->ArgName("fast")->Unit(benchmark::kMicrosecond);

// A free 50 kg hub with four chains of `links` 1 kg links on hinges (a
// tracked vehicle's size at 60 links a chain), one Newton iteration a step,
// on 1 and 2 threads: the factorization's two-group split (sparse_ldl.h).
void BM_HubWithFourChains(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  System sys;
  BodySpec hub;
  hub.name = "hub";
  hub.mass = 50;
  hub.inertia_B = Vec3(5, 5, 8).asDiagonal();
  hub.angular_velocity_B = {1.0, 0.5, 1.5};
  const BodyId h = sys.add_body(hub);
  for (int leg = 0; leg < 4; ++leg) {
    const Vec3 along(std::cos(leg * M_PI / 2), std::sin(leg * M_PI / 2), 0), hinge(-along.y(), along.x(), 0);
    BodyId previous = h;
    for (int i = 0; i < links; ++i) {
      BodySpec link;
      link.name = "link " + std::to_string(leg) + "." + std::to_string(i);
      link.mass = 1;
      link.inertia_B = Vec3(1e-3, 4e-3, 4e-3).asDiagonal();
      link.position_W = (0.5 + (i + 0.5) * 0.2) * along;
      link.velocity_W = hub.angular_velocity_B.cross(link.position_W);
      const BodyId b = sys.add_body(link);
      sys.add_revolute("hinge " + link.name, previous, b, frame_from_z_axis((0.5 + i * 0.2) * along, hinge));
      previous = b;
    }
  }
  IntegratorSettings s;
  s.fast_mode = true;
  s.threads = static_cast<int>(state.range(1));
  s.collect_timings = true;
  sys.set_integrator(s);
  sys.finalize();
  for (auto _ : state) sys.step(2e-3);
  const SolverStatistics stats = sys.solver_statistics();
  const KernelTimings t = sys.kernel_timings();
  state.counters["kkt_size"] = stats.kkt_size;
  state.counters["work_fraction"] = stats.parallel_work_fraction;
  state.counters["factor_us"] = 1e6 * t.factorization / static_cast<double>(t.steps);
  state.counters["solves_us"] = 1e6 * t.solves / static_cast<double>(t.steps);
}
BENCHMARK(BM_HubWithFourChains)
    ->ArgsProduct({{20, 60}, {1, 2}})
    ->ArgNames({"links", "threads"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace motive

BENCHMARK_MAIN();
