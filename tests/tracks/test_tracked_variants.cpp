// The M113's other track variants from Chrono's corpus, built as `motive run`
// builds them (tracked_run_util.h), with Motive's M113 engine and
// transmission (configs/vehicles/m113, Chrono's M113 numbers) on flat rigid
// ground (configs/terrain/flat_300x20.yaml):
//   - M113/vehicle/M113_Vehicle_DoublePin.json (63 + 64 shoes, each a shoe
//     body and one connector, RSDA bending springs): parked and braked, the ground's normal
//     forces on the shoes sum to the vehicle's weight (the sum of its body
//     masses x g) within 0.5 %, once the rate of change of the still
//     heaving vehicle's vertical momentum is taken off (Newton's second
//     law for the whole vehicle), that rate under 3 % of the weight, and
//     nothing but the shoes touches the ground; braked 1 s then full throttle 4 s, the
//     forward speed rises second by second and passes 1.5 m/s (speeds
//     reported: the single-pin M113 reaches 2.31 m/s at 5 s on the same run,
//     bench/m113_variants.sh);
//   - the band-bushing M113 (M113_Vehicle_BandBushing.json, 105 + 106
//     treads, each with a bushed web segment, the teeth meeting the
//     sprocket's notches as Chrono's band contact has them) the same, at
//     the single-pin's step of 5e-4 s (Chrono's demo_VEH_M113_Band uses
//     5e-5 s).
// Skipped without the corpus (../shared/chrono-vehicle-data).
#include "tracks/tracked_run_util.h"

#include <cstdio>

namespace motive {
namespace {

using test::TrackedRun;

struct Variant {
  const char* name;
  TrackedRun::Scenario scenario;
};

Variant double_pin() {
  Variant v{"double-pin", {}};
  v.scenario.vehicle = "M113/vehicle/M113_Vehicle_DoublePin.json";
  v.scenario.x = -100;
  return v;
}

Variant marder() {
  Variant v{"Marder", {}};
  v.scenario.vehicle = "Marder/vehicle/marder_sp_joints_shafts.json";
  v.scenario.engine = "Marder/powertrain/Marder_EngineSimple.json";
  v.scenario.transmission = "Marder/powertrain/Marder_AutomaticTransmissionSimpleMap.json";
  v.scenario.x = -100;
  v.scenario.z = 0.9;  // Chrono's demo_VEH_Marder's initial height (0.6 puts its shoes 20 cm into the ground)
  return v;
}

Variant band_bushing() {
  Variant v{"band-bushing", {}};
  v.scenario.vehicle = "M113/vehicle/M113_Vehicle_BandBushing.json";
  v.scenario.x = -100;
  return v;
}

void parks_on_its_shoes(const Variant& v) {
  if (!test::track_corpus_present()) GTEST_SKIP() << "no corpus at " << test::kTrackCorpus;
  TrackedRun r;
  ASSERT_TRUE(r.load(std::string("park-") + v.name, v.scenario)) << r.d.to_string();
  r.settings.integrator.fast_mode = true;
  r.build();
  // 2 s to settle from the drop (the chassis starts a few cm off its rest
  // height), then the support averaged over 0.5 s
  const test::Parked p = test::park(r, 2.0, 0.5);
  if (::testing::Test::HasFatalFailure()) return;
  std::printf("%s: weight %.1f N, ground on the shoes %.1f N (%+.3f %%), on other bodies %.1f N; vertical "
              "momentum rate %.1f N (support - rate: %+.3f %% of the weight); chassis heave %.4f m, creep %.4f m in "
              "0.5 s; %.1f s wall for %.1f s\n",
              v.name, p.weight, p.on_shoes, 100 * (p.on_shoes / p.weight - 1), p.on_others, p.momentum_rate,
              100 * ((p.on_shoes - p.momentum_rate) / p.weight - 1), p.heave, p.creep, r.wall, r.a.system.time());
  // the shoes carry the weight, but for what the still heaving vehicle's
  // momentum took (tracked_run_util.h, Parked)
  EXPECT_NEAR(p.on_shoes - p.momentum_rate, p.weight, 0.005 * p.weight);
  // and that share stays small: the vehicle is close to rest
  EXPECT_LT(std::abs(p.momentum_rate), 0.03 * p.weight);
  EXPECT_NEAR(p.on_others, 0, 1e-9 * p.weight);
  for (int side = 0; side < 2; ++side) EXPECT_GT(r.track(side)->report().shoes_in_ground_contact, 10) << side;
}

void drives_at_full_throttle(const Variant& v) {
  if (!test::track_corpus_present()) GTEST_SKIP() << "no corpus at " << test::kTrackCorpus;
  TrackedRun r;
  ASSERT_TRUE(r.load(std::string("drive-") + v.name, v.scenario)) << r.d.to_string();
  r.settings.integrator.fast_mode = true;
  r.build();
  const test::Drive d = test::drive(r, 1.0, 5.0, 1.0);
  if (::testing::Test::HasFatalFailure()) return;
  const StepStatistics st = r.a.system.step_statistics();
  std::printf("%s: forward speed %.2f m/s at 2 s, %.2f at 3 s, %.2f at 4 s, %.2f at 5 s; %ld of %ld steps retried, "
              "%ld halved; %.1f s wall\n",
              v.name, d.at(2), d.at(3), d.at(4), d.at(5), st.fast_fallbacks, st.steps, st.halvings, r.wall);
  // under throttle the speed rises second by second
  EXPECT_GT(d.at(3), d.at(2) + 0.2);
  EXPECT_GT(d.at(4), d.at(3) + 0.2);
  EXPECT_GT(d.at(5), d.at(4) + 0.1);
  EXPECT_GT(d.at(5), 1.5);
}

TEST(TrackedVariants, DoublePinParksOnItsShoes) { parks_on_its_shoes(double_pin()); }
TEST(TrackedVariants, DoublePinDrivesAtFullThrottle) { drives_at_full_throttle(double_pin()); }
TEST(TrackedVariants, BandBushingParksOnItsShoes) { parks_on_its_shoes(band_bushing()); }
TEST(TrackedVariants, BandBushingDrivesAtFullThrottle) { drives_at_full_throttle(band_bushing()); }
TEST(TrackedVariants, MarderParksOnItsShoes) { parks_on_its_shoes(marder()); }
TEST(TrackedVariants, MarderDrivesAtFullThrottle) { drives_at_full_throttle(marder()); }

}  // namespace
}  // namespace motive
