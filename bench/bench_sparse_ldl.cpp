// Cost of SparseLdl's factorize() and solve2() (the integrator's two passes
// an iteration) on KKT matrices shaped like the kernel's vehicles
// (tests/kernel/vehicle_kkt_patterns.h): wheeled with 2 and 3 axles, and
// tracked with 63 shoes a side (the M113's 1693 rows), on one thread and,
// for the split matrix, on a team of two.
// Run: build/release/bench/bench_sparse_ldl
#include "sparse_ldl.h"
#include "vehicle_kkt_patterns.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

namespace motive {
namespace {

test::KktModel::Assembled make(int kind) {
  switch (kind) {
    case 0: return test::wheeled_kkt(2, 14);
    case 1: return test::wheeled_kkt(3, 16);
    default: return test::tracked_kkt(63, 12);
  }
}

void counters(benchmark::State& state, const detail::SparseLdl& ldl) {
  state.counters["n"] = ldl.size();
  state.counters["nnz_L"] = static_cast<double>(ldl.nnz_L());
  state.counters["split"] = ldl.top_rows() < ldl.size() ? 1 : 0;
}

// Args: matrix (0 two axles, 1 three axles, 2 tracked), threads
void BM_Factorize(benchmark::State& state) {
  const auto m = make(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  std::unique_ptr<ThreadTeam> team = threads > 1 ? std::make_unique<ThreadTeam>(threads) : nullptr;
  detail::SparseLdl ldl;
  ldl.analyze(m.n, m.col_ptr, m.row);
  for (auto _ : state) {
    const bool ok = ldl.factorize(m.val, team.get());
    benchmark::DoNotOptimize(ok);
  }
  counters(state, ldl);
}
BENCHMARK(BM_Factorize)
    ->Args({0, 1})->Args({1, 1})->Args({2, 1})->Args({2, 2})
    ->ArgNames({"matrix", "threads"})->Unit(benchmark::kMicrosecond);

void BM_Solve2(benchmark::State& state) {
  const auto m = make(static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(1));
  std::unique_ptr<ThreadTeam> team = threads > 1 ? std::make_unique<ThreadTeam>(threads) : nullptr;
  detail::SparseLdl ldl;
  ldl.analyze(m.n, m.col_ptr, m.row);
  if (!ldl.factorize(m.val, team.get())) state.SkipWithError("factorization failed");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> b(m.n), c(m.n), x(m.n), y(m.n);
  for (int i = 0; i < m.n; ++i) b[i] = u(rng), c[i] = u(rng);
  for (auto _ : state) {
    x = b;
    y = c;
    ldl.solve2(x, y, team.get());
    benchmark::DoNotOptimize(x.data());
  }
  counters(state, ldl);
}
BENCHMARK(BM_Solve2)
    ->Args({0, 1})->Args({1, 1})->Args({2, 1})->Args({2, 2})
    ->ArgNames({"matrix", "threads"})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace motive

BENCHMARK_MAIN();
