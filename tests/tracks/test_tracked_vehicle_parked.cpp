// The M113 parked (configs/vehicles/m113): the tensioner as assembled and
// the symmetric variant's load on its two tracks.
//   - as wrapped, each idler's tensioner is |"Location Chassis" - "Location
//     Carrier"| = 0.5 m long against its "Free Length" of 0.75 m, so
//     Chrono's law F = Preload - k (l - l0) (Chrono::Vehicle
//     ChTranslationalIdler with utils::LinearSpringDamperForce, release
//     9/10) gives 20 kN + 1e6 N/m x 0.25 m = 270 kN before the first step,
//     a hand calculation from the file's numbers.  The files' "Preload" is
//     the force at the free length, not the static track tension: the
//     carrier can only move out by the chain's slack (centimetres), so the
//     settled force stays far above 20 kN (printed; about 160 kN);
//   - the symmetric variant (M113_Vehicle_SinglePin_Symmetric.yaml, the
//     right track the left one mirrored) parked and braked: the ground's
//     normal forces on all shoes sum to the weight within 0.5 % and the two
//     sides carry the same within 1 %, averaged over 3 s from 4 s (two
//     periods of the rocking below; the sum against the weight plus the
//     vertical momentum's mean rate of change); the chassis travel over
//     those 3 s is printed;
//   - the M113 parked and braked stays put: once the transient of the
//     wrapped chain snapping taut has died out, the chassis moves less than
//     1 mm in 10 s (issue 12).  That transient is a pitch-surge rocking of
//     ~1.3 s period about a fixed mean (means of 2-s windows within 0.4 mm
//     from 2 s on) whose range decays with a time constant of ~3.5 s: 9.6 mm
//     over 2-4 s, 1.0 over 10-12 s, 0.2 over 18-20 s; so the 10 s are taken
//     from 12 s on (measured 0.74 mm over 12-22 s, largest excursion 1.1 mm;
//     4.8 mm over 2-12 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tracks/tracked_run_util.h"

namespace motive {
namespace {

using m113::M113;

TEST(TrackedVehicleParked, TensionerStartsAtTheFilesSpringLaw) {
  M113 m;
  ASSERT_TRUE(m.load("tensioner")) << m.d.to_string();
  m.build();
  // M113_DoubleIdler_{Left,Right}.yaml: Preload 20000 N, Free Length 0.75 m,
  // Spring Coefficient 1e6 N/m, ends at x 0 and 0.5 m of the idler frame
  const double preload = 20000, k = 1e6, free_length = 0.75, length = 0.5;
  const double expected = preload - k * (length - free_length);
  for (int side = 0; side < 2; ++side)
    EXPECT_NEAR(m.track(side)->report().idler_tension, expected, 1e-6 * expected) << "side " << side;
}

TEST(TrackedVehicleParked, SymmetricVariantLoadsBothTracksEqually) {
  M113 m;
  ASSERT_TRUE(m.load("parked-symmetric", "vehicles/m113/M113_Vehicle_SinglePin_Symmetric.yaml")) << m.d.to_string();
  m.settings.integrator.fast_mode = true;
  m.build();
  ASSERT_EQ(m.track(0)->num_shoes(), m.track(1)->num_shoes());
  // averaged over two periods of the rocking that follows the drop, against
  // the weight plus the vertical momentum's mean rate of change (as
  // TrackedVehicle.ParkedItsShoesCarryItsWeight)
  const test::Parked p = test::park(m, 4.0, 3.0);
  if (HasFatalFailure()) return;
  p.print();
  const double left = p.on_side[0], right = p.on_side[1], W = p.weight;
  EXPECT_NEAR(left + right, W + p.momentum_rate, 0.005 * W);
  EXPECT_NEAR(left, right, 0.01 * 0.5 * W);
  for (int side = 0; side < 2; ++side)
    std::printf("side %d: tensioner %.1f N (file preload 20000 N at its free length)\n", side,
                m.track(side)->report().idler_tension);
}

TEST(TrackedVehicleParked, BrakedStaysWithinAMillimetreOverTenSecondsOnceSettled) {
  M113 m;
  ASSERT_TRUE(m.load("parked-braked")) << m.d.to_string();
  m.build();
  DriverInputs braked;
  braked.braking = 1;
  const double settle = 12.0, window = 10.0;
  Vec3 start = Vec3::Zero();
  double largest = 0;
  while (m.a.system.time() < settle + window - 1e-9) {
    m.step(braked);
    if (HasFatalFailure()) return;
    const Vec3 p = m.a.system.body(m.a.chassis).p_W;
    if (std::abs(m.a.system.time() - settle) < 0.5 * m.settings.step) start = p;
    if (m.a.system.time() > settle) largest = std::max(largest, (p - start).head<2>().norm());
  }
  const double travel = (m.a.system.body(m.a.chassis).p_W - start).head<2>().norm();
  std::printf("braked, %.0f-%.0f s: chassis travel %.3f mm, largest excursion %.3f mm\n", settle, settle + window,
              1e3 * travel, 1e3 * largest);
  // the measure is the travel; the excursion (the rocking's last
  // millimetre, still decaying) is printed
  EXPECT_LT(travel, 1e-3);
}

}  // namespace
}  // namespace motive
