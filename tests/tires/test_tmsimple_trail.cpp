// TMsimpleTire's aligning moment (plugins/tires/tmsimple/tmsimple_model.h):
// the pneumatic trail of Rill, "Road Vehicle Dynamics", sec. 3.3.3, with
// the trail's parameters estimated from the lateral characteristic.  Against
// independent references:
//  - the trail's closed form at small slip (n0/L and its initial slope
//    -(1 - w) n0/L / sy0), its sign change at sy0 and its end at syE,
//    continuity of value and slope where its pieces meet;
//  - the estimate: sy0 at 1.1 times the slip of the force maximum located
//    numerically on the characteristic, n0/L of Rill's patterns at the two
//    loads, the contact length 2 sqrt(r0 dz);
//  - the plugin on a steadily rolling wheel: Mz = -n Fy with Fy the
//    characteristic's and n the book's trail evaluated here, restoring at
//    small slip and turned over past sy0.
#include "tmsimple_model.h"

#include "support/temp_dir.h"
#include "tire_rig_util.h"
#include "tires/tmsimple_van.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace motive {
namespace {

namespace fs = std::filesystem;
using namespace motive::tmsimple;

// the van file's lateral data (corpus VW_microbus TMsimple), as in test_tmsimple.cpp
Coefficients van() {
  Coefficients c;
  c.Fz_nom = 2599.65, c.Fz_max = 3.5 * 2599.65, c.mu0 = 0.8;
  c.x[0] = {48550.5, 2912.91, 2278.85};
  c.x[1] = {104900, 5573.65, 4286.82};
  c.y[0] = {38957.8, 2621.49, 2182.17};
  c.y[1] = {52255.6, 4679.53, 3992.13};
  return c;
}

// Rill's trail over contact length (sec. 3.3.3), written out here.
double book_trail(double n0_L, double sy0, double syE, double sy) {
  const double a = std::fabs(sy), w = sy0 / syE;
  if (a <= sy0) return n0_L * ((1 - w) * (1 - a / sy0) + w * (1 - (3 - 2 * a / sy0) * (a / sy0) * (a / sy0)));
  if (a <= syE) return -n0_L * (1 - w) * (a - sy0) / sy0 * std::pow((syE - a) / (syE - sy0), 2);
  return 0;
}

// the slip of the characteristic's maximum, by a fine sweep
double slip_of_maximum(const Shape& k) {
  double best = 0, s_best = 0;
  for (double s = 0; s < 5; s += 1e-6)
    if (const double F = force(k, s); F > best) best = F, s_best = s;
  return s_best;
}

TEST(TMsimpleTrail, SmallSlipGivesTheZeroSlipTrailAndItsInitialSlope) {
  const Trail t{0.18, 0.2, 0.8};
  const double w = t.sy0 / t.syE;
  EXPECT_DOUBLE_EQ(trail_over_length(t, 0), 0.18);
  // n/L = n0/L (1 - (1 - w) |sy| / sy0) + O(sy^2): the linear trail of the
  // book (w -> 0: n/L = n0/L (1 - |sy| / sy0)) with the cubic's share w
  for (double sy : {1e-5, -1e-5, 1e-4}) {
    const double linear = 0.18 * (1 - (1 - w) * std::fabs(sy) / t.sy0);
    EXPECT_NEAR(trail_over_length(t, sy), linear, 4 * 0.18 * w * std::pow(sy / t.sy0, 2) + 1e-15) << sy;
  }
}

TEST(TMsimpleTrail, ChangesSignAtSy0AndEndsAtSyE) {
  const Trail t{0.18, 0.2, 0.8};
  EXPECT_NEAR(trail_over_length(t, t.sy0), 0, 1e-15);
  EXPECT_GT(trail_over_length(t, 0.9 * t.sy0), 0);
  EXPECT_LT(trail_over_length(t, 1.1 * t.sy0), 0);
  EXPECT_LT(trail_over_length(t, -1.1 * t.sy0), 0);  // even in sy
  EXPECT_NEAR(trail_over_length(t, t.syE), 0, 1e-15);
  EXPECT_EQ(trail_over_length(t, 1.01 * t.syE), 0);
  // continuous, with a continuous slope where the pieces meet at sy0
  const double h = 1e-7;
  const double left = (trail_over_length(t, t.sy0) - trail_over_length(t, t.sy0 - h)) / h;
  const double right = (trail_over_length(t, t.sy0 + h) - trail_over_length(t, t.sy0)) / h;
  EXPECT_NEAR(left, right, 1e-5);
  EXPECT_NEAR(left, -(1 - t.sy0 / t.syE) * 0.18 / t.sy0, 1e-5);
  // and the book's form everywhere
  for (double sy = -1; sy <= 1; sy += 0.01) EXPECT_NEAR(trail_over_length(t, sy), book_trail(0.18, 0.2, 0.8, sy), 1e-15);
}

TEST(TMsimpleTrail, EstimatePutsTheSignChangePastTheForceMaximum) {
  const Coefficients c = van();
  for (double q : {1.0, 2.0}) {
    const Shape k = shape(curve_at(c, c.y, q * c.Fz_nom, c.mu0));
    const Trail t = estimated_trail(c, k, q * c.Fz_nom);
    EXPECT_NEAR(t.n0_L, q == 1 ? 0.178 : 0.19, 1e-12);  // Rill's patterns at Fz_nom, 2 Fz_nom
    const double sM = slip_of_maximum(k);
    EXPECT_NEAR(t.sy0, 1.1 * sM, 1e-5) << q;
    // the end: the characteristic within 1 % of its sliding value, exp(-syE / A) = 0.01
    const Curve at = curve_at(c, c.y, q * c.Fz_nom, c.mu0);
    const double B = std::numbers::pi - std::asin(at.FS / at.FM), A = at.FM * B / at.dF0;
    EXPECT_NEAR(t.syE, 4.6 * A, 1e-9);
    EXPECT_GT(t.syE, t.sy0);
  }
  // no finite maximum (FS = FM): sy0 stays short of syE
  const Shape flat = shape({30000, 2000, 2000});
  const Trail t = estimated_trail(van(), flat, 2599.65);
  EXPECT_NEAR(t.sy0, 0.8 * t.syE, 1e-12);
}

TEST(TMsimpleTrail, ContactLengthIsRills) {
  EXPECT_NEAR(contact_length(0.376, 0.02), 2 * std::sqrt(0.376 * 0.02), 1e-15);
  EXPECT_EQ(contact_length(0.376, 0), 0);
}

// ---- the plugin on a steadily rolling wheel ----

// the van file's full data, linear spring, Motive's relaxation lengths
const char* const kTMsimple = test::kTMsimpleVan;

constexpr double kR0 = 0.376, kDz = 0.019, kStiffness = 163954, kVx = 10;

// A free wheel body, never stepped, rolling freely at kVx with lateral
// speed vy, deflected by kDz: the slip states settle on these kinematics.
class RollingWheel : public tire_rig::TirePluginRig {
 public:
  void TestBody() override {}
  TireSubsystem::Report run(double vy) {
    const fs::path root = fs::path(test_support::process_temp_dir()) / "tmsimple_trail";
    fs::create_directories(root);
    std::ofstream(root / "tire.json") << kTMsimple;
    load_tire(root, "tire.json");
    BodySpec wheel;
    wheel.name = "wheel";
    wheel.mass = 19.8;
    wheel.inertia_B = Vec3(1.2369, 2.22357, 1.2369).asDiagonal();
    wheel.position_W = Vec3(0, 0, kR0 - kDz);
    wheel.velocity_W = Vec3(kVx, vy, 0);
    wheel.angular_velocity_B = Vec3(0, kVx / (kR0 - kDz / 3), 0);
    BuildContext ctx{system_};
    ctx.attach_to = system_.add_body(wheel);
    EXPECT_TRUE(tire_->initialize(ctx).ok);
    system_.finalize();
    hold(3.0, 1e-3);
    return tire().report();
  }
};

TireSubsystem::Report rolling(double vy) {
  RollingWheel w;
  return w.run(vy);
}

// the trail's parameters at the rig's load, from the characteristic: the
// maximum found numerically, Rill's n0/L linear between its two loads
struct Expected {
  double Fz, n0_L, sy0, syE;
  Shape y;
};
Expected expected() {
  const Coefficients c = van();
  Expected e;
  e.Fz = kStiffness * kDz;
  const Curve at = curve_at(c, c.y, e.Fz, c.mu0);
  e.y = shape(at);
  e.n0_L = 0.178 + 0.012 * (e.Fz / c.Fz_nom - 1);
  e.sy0 = 1.1 * slip_of_maximum(e.y);
  e.syE = 4.6 * at.FM * (std::numbers::pi - std::asin(at.FS / at.FM)) / at.dF0;
  return e;
}

TEST(TMsimpleTrailPlugin, AligningMomentIsTheTrailTimesTheLateralForce) {
  const Expected e = expected();
  const double L = 2 * std::sqrt(kR0 * kDz);
  for (double vy : {0.02, 0.1, -0.3}) {
    const TireSubsystem::Report r = rolling(vy);
    SCOPED_TRACE("vy " + std::to_string(vy));
    ASSERT_TRUE(r.in_contact);
    EXPECT_NEAR(r.force_K.z(), e.Fz, 1e-6 * e.Fz);
    const double sy = -vy / kVx;  // Pacejka's sign: -tan(alpha)
    const double Fy = force(e.y, sy);
    EXPECT_NEAR(r.force_K.y(), Fy, 1e-4 * std::fabs(Fy));
    const double Mz = -book_trail(e.n0_L, e.sy0, e.syE, sy) * L * Fy;
    EXPECT_NEAR(r.moment_K.z(), Mz, 1e-4 * std::fabs(Mz) + 1e-9);
  }
  // small slip: the restoring moment of the zero-slip trail n0 = n0/L L,
  // turning the wheel towards its motion (alpha > 0: Fy < 0, Mz > 0)
  const TireSubsystem::Report small = rolling(0.002);
  EXPECT_GT(small.moment_K.z(), 0);
  EXPECT_NEAR(small.moment_K.z(), -e.n0_L * L * small.force_K.y(), 0.01 * small.moment_K.z());
}

TEST(TMsimpleTrailPlugin, AligningMomentChangesSignAtSy0) {
  const Expected e = expected();
  ASSERT_LT(e.sy0, 0.9 * e.syE);
  // alpha > 0 (vy > 0): restoring below sy0, turned over beyond
  EXPECT_GT(rolling(0.95 * e.sy0 * kVx).moment_K.z(), 0);
  EXPECT_LT(rolling(1.05 * e.sy0 * kVx).moment_K.z(), 0);
  // and mirrored for alpha < 0
  EXPECT_LT(rolling(-0.95 * e.sy0 * kVx).moment_K.z(), 0);
  EXPECT_GT(rolling(-1.05 * e.sy0 * kVx).moment_K.z(), 0);
  // nothing once the patch slides
  EXPECT_NEAR(rolling(1.05 * e.syE * kVx).moment_K.z(), 0, 1e-12);
}

}  // namespace
}  // namespace motive
