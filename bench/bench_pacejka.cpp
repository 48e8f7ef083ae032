// Cost of one Magic Formula force evaluation: PAC2002 (plugins/tires/pac02,
// combined and pure slip) and the 1989 formula (plugins/tires/pac89), at the
// HMMWV coefficient sets of Motive's configs, over a sweep of loads, slips,
// slip angles and camber so that no branch is favoured (Pac02: every other
// call mirrored, as for a tire on the other side than its data; some loads
// beyond the file's FZMIN).  Target: under 1 us per tire per call.
#include "pac02_model.h"
#include "pac02_params.h"
#include "pac89_model.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using namespace motive;

struct Sample {
  double Fz, kappa, alpha, gamma;
};

std::vector<Sample> sweep() {
  std::vector<Sample> s;
  for (int i = 0; i < 1024; ++i) {
    const double t = i / 1024.0;
    s.push_back({1000 + 8000 * t, 0.6 * std::sin(17 * t), 0.4 * std::sin(29 * t + 1), 0.02 * std::cos(7 * t)});
  }
  return s;
}

pac02::Coefficients hmmwv02() {
  return plugins::pac02_tire::read_tir(MOTIVE_SOURCE_DIR "/configs/vehicles/hmmwv/HMMWV_Pac02Tire.tir").coefficients;
}

void BM_Pac02Evaluate(benchmark::State& state) {
  const pac02::Coefficients c = hmmwv02();
  const std::vector<Sample> k = sweep();
  const bool combined = state.range(0) != 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const Sample& q = k[i++ & 1023];
    pac02::Inputs in;
    in.Fz = q.Fz, in.kappa = q.kappa, in.alpha = q.alpha, in.gamma = q.gamma, in.vx = 12;
    in.combined = combined;
    in.mirrored = (i & 1) != 0;
    const pac02::Forces f = pac02::evaluate(c, in);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Pac02Evaluate)->Arg(1)->Arg(0)->ArgName("combined");

// the HMMWV Pac89 set (configs/vehicles/hmmwv/HMMWV_Pac89Tire.yaml)
pac89::Coefficients hmmwv89() {
  pac89::Coefficients k;
  const double a[14] = {1.49975356208205, -4.84987524731462, 812.449795340733, 2613.92367840654, 48.857910109076, 0,
                        -0.00879541881020228, 0.376999015041155, 0, 0, 0, 0, 0, 0};
  const double b[11] = {1.50018802672136, -15.7761466722458, 1022.11238546683, -2.55317715303733, 208.777316195246,
                        0.0073134908964823, -0.00376410345674027, 0.156330736057758, -1.15310023217878, 0, 0};
  const double c[18] = {2.34, 0.990427, 2.96848, -0.277098, -0.944859, 0, 0.0027699, -0.0001151, 0.10, -1.3329,
                        0, 0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 14; ++i) k.a[i] = a[i];
  for (int i = 0; i < 11; ++i) k.b[i] = b[i];
  for (int i = 0; i < 18; ++i) k.c[i] = c[i];
  return k;
}

void BM_Pac89Evaluate(benchmark::State& state) {
  const pac89::Coefficients c = hmmwv89();
  const std::vector<Sample> k = sweep();
  std::size_t i = 0;
  for (auto _ : state) {
    const Sample& q = k[i++ & 1023];
    pac89::Inputs in;
    in.Fz = q.Fz, in.kappa = q.kappa, in.alpha = q.alpha, in.gamma = q.gamma;
    const pac89::Forces f = pac89::evaluate(c, in);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Pac89Evaluate);

}  // namespace

BENCHMARK_MAIN();
