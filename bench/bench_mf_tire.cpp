// Cost of one MF 6.1 force evaluation (plugins/tires/mf_tire, combined and
// pure slip) on the FEDA property file of Chrono's corpus, and PAC2002 on the
// same file for comparison, and MF 6.1 with turn slip on Chrono's
// MagicFormula61 set, over a sweep of loads, slips, slip angles,
// camber and (MF 6.1) pressures, every other call mirrored.  The machine is
// shared: figures are noisy; run with --benchmark_repetitions.  Needs the
// corpus at ../shared/chrono-vehicle-data.
#include "mf_model.h"
#include "mf_params.h"
#include "pac02_model.h"
#include "pac02_params.h"

#include "motive/registry/config_reader.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

using namespace motive;

const char* kFeda = MOTIVE_CHRONO_DATA "/feda/tires/335_65R22_5_G275MSA_60psi.tir";

struct Sample {
  double Fz, kappa, alpha, gamma, p;
};

std::vector<Sample> sweep() {
  std::vector<Sample> s;
  for (int i = 0; i < 1024; ++i) {
    const double t = i / 1024.0;
    s.push_back({6000 + 18000 * t, 0.6 * std::sin(17 * t), 0.4 * std::sin(29 * t + 1), 0.02 * std::cos(7 * t),
                 2.0e5 + 1.0e5 * std::sin(11 * t)});
  }
  return s;
}

void BM_MF61Evaluate(benchmark::State& state) {
  const mf61::Coefficients c = plugins::mf_tire::read_tir(kFeda).coefficients;
  const std::vector<Sample> k = sweep();
  const bool combined = state.range(0) != 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const Sample& q = k[i++ & 1023];
    mf61::Inputs in;
    in.Fz = q.Fz, in.kappa = q.kappa, in.alpha = q.alpha, in.gamma = q.gamma, in.p = q.p, in.vx = 12;
    in.combined = combined;
    in.mirrored = (i & 1) != 0;
    const mf61::Forces f = mf61::evaluate(c, in);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MF61Evaluate)->Arg(1)->Arg(0)->ArgName("combined");

// Chrono's MF 6.1 set (inline JSON form): pressure terms and turn slip on
void BM_MF61EvaluateTurnSlip(benchmark::State& state) {
  std::ifstream f(MOTIVE_CHRONO_DATA "/generic/tire/MagicFormula61_Parameters.json");
  std::stringstream text;
  text << f.rdbuf();
  Diagnostics d;
  const std::optional<ConfigValue> node = parse_json(text.str(), "MagicFormula61_Parameters.json", d);
  if (!node) {
    state.SkipWithError("cannot read MagicFormula61_Parameters.json");
    return;
  }
  const mf61::Coefficients c = plugins::mf_tire::read_params(*node, {MOTIVE_CHRONO_DATA}).coefficients;
  const std::vector<Sample> k = sweep();
  std::size_t i = 0;
  for (auto _ : state) {
    const Sample& q = k[i++ & 1023];
    mf61::Inputs in;
    in.Fz = 0.4 * q.Fz, in.kappa = q.kappa, in.alpha = q.alpha, in.gamma = q.gamma, in.p = 1.3 * q.p, in.vx = 12;
    in.omega = 12 / 0.38, in.vc = 12;
    in.mirrored = (i & 1) != 0;
    const mf61::Forces out = mf61::evaluate(c, in);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MF61EvaluateTurnSlip);

void BM_Pac02EvaluateFeda(benchmark::State& state) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(kFeda).coefficients;
  const std::vector<Sample> k = sweep();
  std::size_t i = 0;
  for (auto _ : state) {
    const Sample& q = k[i++ & 1023];
    pac02::Inputs in;
    in.Fz = q.Fz, in.kappa = q.kappa, in.alpha = q.alpha, in.gamma = q.gamma, in.vx = 12;
    in.mirrored = (i & 1) != 0;
    const pac02::Forces f = pac02::evaluate(c, in);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Pac02EvaluateFeda);

}  // namespace

BENCHMARK_MAIN();
