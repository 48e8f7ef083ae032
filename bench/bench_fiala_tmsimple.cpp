// Cost of one force evaluation of the Fiala (plugins/tires/fiala/fiala_model.h)
// and TMsimple (plugins/tires/tmsimple/tmsimple_model.h) models, as the
// plugins' evaluate() does it once per tire and vehicle step: vertical load,
// friction, the steady forces at the relaxed slips (TMsimple: and the
// aligning moment of its estimated pneumatic trail), and one relaxation step
// of the two slip states (with the slope ratio; BM_FialaSteadyEvaluate: the
// default steady-state model, no states); over a sweep of loads, slips and slip angles so
// that no branch is favoured.  HMMWV data (the corpus's files).
#include "fiala_model.h"
#include "slip_relaxation.h"
#include "tire_contact.h"
#include "tmsimple_estimate.h"
#include "tmsimple_model.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

struct Input {
  double deflection, kappa, tan_alpha, vx, vy, omega;
};

std::vector<Input> sweep() {
  std::vector<Input> k;
  for (int i = 0; i < 1024; ++i) {
    const double t = i / 1024.0;
    k.push_back({0.01 + 0.03 * t, 0.3 * std::sin(17 * t), 0.3 * std::sin(29 * t + 1), 10 + 10 * t,
                 2 * std::sin(13 * t), (10 + 10 * t) / 0.46});
  }
  return k;
}

void BM_FialaEvaluate(benchmark::State& state) {
  const motive::fiala::Coefficients c{193929.0, 50000.0, 0.5568, 0.9835};
  const motive::plugins::tire_common::VerticalLoad vertical(326332, 7500);
  const std::vector<Input> in = sweep();
  motive::plugins::tire_common::RelaxedSlip s;
  std::size_t i = 0;
  for (auto _ : state) {
    const Input& q = in[i++ & 1023];
    const double Fz = vertical.force(q.deflection, 0);
    const double mu = motive::fiala::friction(c, q.kappa, q.tan_alpha, 1.0);
    const double a = motive::fiala::half_contact_length(0.47, q.deflection);
    const motive::fiala::Forces f = motive::fiala::steady_forces(c, Fz, q.kappa, q.tan_alpha, mu, a);
    const double psi = std::hypot(193929.0 * q.kappa, 50000.0 * q.tan_alpha) / (3 * mu * Fz);
    const double g = (1 - std::min(psi, 1.0)) * (1 - std::min(psi, 1.0));
    s.u = motive::plugins::tire_common::relax(s.u, q.omega * 0.46 - q.vx, q.vx / 2.0, g, 1e-3);
    s.w = motive::plugins::tire_common::relax(s.w, q.vy, q.vx / 2.0, g, 1e-3);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FialaEvaluate);

// FialaTire's default model (Chrono's steady-state ChFialaTire): the
// kinematic slips, friction and the ADAMS-style forces; no states.
void BM_FialaSteadyEvaluate(benchmark::State& state) {
  const motive::fiala::Coefficients c{193929.0, 50000.0, 0.5568, 0.9835};
  const motive::plugins::tire_common::VerticalLoad vertical(326332, 7500);
  const std::vector<Input> in = sweep();
  std::size_t i = 0;
  for (auto _ : state) {
    const Input& q = in[i++ & 1023];
    const double Fz = vertical.force(q.deflection, 0);
    const double kappa = (q.omega * (0.47 - q.deflection) - q.vx) / q.vx;
    const double alpha = std::atan2(q.vy, q.vx);
    const double mu = motive::fiala::friction(c, kappa, std::tan(alpha), 1.0);
    const motive::fiala::Forces f = motive::fiala::adams_forces(c, Fz, kappa, alpha, mu, 0.318);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FialaSteadyEvaluate);

void BM_TMsimpleEvaluate(benchmark::State& state) {
  using namespace motive::tmsimple;
  using motive::plugins::tire_common::relax;
  using motive::plugins::tire_common::RelaxedSlip;
  EstimateInput e;
  e.family = TireFamily::Truck;
  e.max_load = *load_index_capacity(108);
  e.section_height = 0.4699 - 0.2095;
  e.tire_mass = 37.6;
  const Estimate est = estimate(e);
  const Coefficients& c = est.coefficients;
  const motive::plugins::tire_common::VerticalLoad vertical(est.stiffness, est.damping);
  const std::vector<Input> in = sweep();
  RelaxedSlip s;
  std::size_t i = 0;
  for (auto _ : state) {
    const Input& q = in[i++ & 1023];
    const double Fz = vertical.force(q.deflection, 0);
    const Shape kx = shape(curve_at(c, c.x, Fz, 0.8));
    const Shape ky = shape(curve_at(c, c.y, Fz, 0.8));
    const Forces f = combined(kx, ky, q.kappa, -q.tan_alpha);
    const double Mz = -trail_over_length(estimated_trail(c, ky, Fz), -q.tan_alpha) *
                      contact_length(0.4699, q.deflection) * f.Fy;
    benchmark::DoNotOptimize(Mz);
    const double sc = std::hypot(q.kappa, q.tan_alpha);
    const auto slope = [sc](const Shape& k) {
      const double e = std::exp(-sc / k.A);
      return e * std::cos(k.B * (1 - e));
    };
    s.u = relax(s.u, q.omega * 0.46 - q.vx, q.vx / 0.235, slope(kx), 1e-3);
    s.w = relax(s.w, q.vy, q.vx / 0.47, slope(ky), 1e-3);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TMsimpleEvaluate);

}  // namespace

BENCHMARK_MAIN();
