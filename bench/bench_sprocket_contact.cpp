// Cost of the sprocket's tooth-profile contact, on the M113 single-pin
// sprocket's numbers: one circle-vs-profile query (Chrono's test and the
// full profile), and one evaluation of a shoe's contact element with its
// two pins, far from the gear (the early out most of a track's shoes take
// each step) and engaged in a gap (both plates touching).  Figures go to
// notes and docs, never into tests; the machine is shared, so repeat.
#include "sprocket_contact.h"
#include "sprocket_profile.h"

#include "motive/kernel/system.h"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace motive;
using namespace motive::plugins::tracks;

const GearProfile& m113() {
  static const GearProfile g = GearProfile::single_pin(10, 0.2605, 0.089, 0.3);
  return g;
}

void BM_ProfileQuery(benchmark::State& state) {
  const bool full = state.range(0) != 0;
  const Vec2 c(0.01, -0.2249);  // a pin 1 mm into gap 0, off its centre line
  ProfileContacts out;
  for (auto _ : state) {
    m113().contacts(c, 0.015, full, out);
    benchmark::DoNotOptimize(out.size);
  }
}
BENCHMARK(BM_ProfileQuery)->Arg(0)->Arg(1);

// a gear at the origin and a shoe with pins 0.0535 m ahead and 0.061 m
// behind its centre (the M113 shoe's cylinders), at `z` below the gear
void BM_ShoeElement(benchmark::State& state) {
  const double z = state.range(0) == 0 ? -1.0 : -0.2249;
  System sys;
  sys.set_gravity(Vec3::Zero());
  BodySpec g;
  g.name = "gear";
  g.mass = 27.68;
  const BodyId gear = sys.add_body(g);
  BodySpec s;
  s.name = "shoe";
  s.mass = 18.02;
  s.position_W = Vec3(-0.0535, 0, z);
  const BodyId shoe = sys.add_body(s);
  SprocketContactSpec spec;
  spec.name = "c";
  spec.gear = gear;
  spec.body = shoe;
  spec.pins = {{shoe, Vec3(0.0535, 0, 0), 0.015, 0.15}, {shoe, Vec3(-0.061, 0, 0), 0.015, 0.15}};
  spec.profile = std::make_shared<const GearProfile>(m113());
  spec.separation = 0.225;
  ContactMaterial m;
  m.young_modulus = 1e9;
  spec.material = detail::combine(m, m);
  spec.lateral = true;
  spec.guide_point_B = Vec3(0.045, 0, 0.0375);
  spec.backlash = 0.02;
  spec.outer_radius = 0.2605;
  spec.lateral_material = detail::combine(lateral_stop_material(), lateral_stop_material());
  spec.effective_mass = 11;
  const SprocketContact element(spec);
  sys.finalize();
  const KinematicsView kin = sys.kinematics();
  std::vector<double> f(12), K(144), C(144);
  for (auto _ : state) {
    std::fill(f.begin(), f.end(), 0.0);
    std::fill(K.begin(), K.end(), 0.0);
    std::fill(C.begin(), C.end(), 0.0);
    ForceOutput out{f.data(), K.data(), C.data(), 12};
    element.evaluate(kin, out);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_ShoeElement)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
