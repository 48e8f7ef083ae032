// The sprocket tooth profiles (plugins/tracks/common/sprocket_profile) against
// hand calculations from the corpus files' numbers: a pin in a tooth gap, in
// a tooth space touching both flanks, on a tooth top, clear of the gear;
// the profiles close; profiles that cannot close are refused naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "sprocket_profile.h"

namespace motive::plugins::tracks {
namespace {

constexpr double kPi = std::numbers::pi;

// M113_SprocketSinglePin_Left.json: 10 teeth, addendum 0.2605 m, arc radius
// 0.089 m, arc centres 0.3 m; the M113 single-pin shoe's pin radius 0.015 m.
constexpr int kN = 10;
constexpr double kRT = 0.2605, kR = 0.089, kRC = 0.3, kPin = 0.015;

GearProfile m113_single() { return GearProfile::single_pin(kN, kRT, kR, kRC); }

TEST(SprocketProfile, EveryProfileClosesWithFeaturesJoinedEndToEnd) {
  const std::vector<GearProfile> profiles = {
      m113_single(), GearProfile::single_pin(12, 0.3, 0.07, 0.328414781),        // Marder
      GearProfile::double_pin(10, 0.2715, 0.0223, 0.2371, 0.0464),               // M113 double pin
      GearProfile::band(17, 0.24, 0.055, 0.0133, 0.0402, 0.264)};                // M113 band
  for (const GearProfile& g : profiles) {
    const auto& f = g.features();
    ASSERT_FALSE(f.empty());
    double turning = 0;  // the tangent turns once round a closed counter-clockwise curve
    for (std::size_t i = 0; i < f.size(); ++i) {
      const ProfileFeature& next = f[(i + 1) % f.size()];
      EXPECT_LT((f[i].end_point() - next.start_point()).norm(), 1e-12) << "feature " << i;
      if (f[i].kind == ProfileFeature::Kind::Arc) {
        turning += f[i].sweep;
        EXPECT_LT(std::abs(f[i].sweep), kPi) << "feature " << i;  // every arc is a minor arc
      }
      const Vec2 a = f[i].end_tangent(), b = next.start_tangent();
      turning += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    EXPECT_NEAR(turning, 2 * kPi, 1e-9);
  }
}

TEST(SprocketProfile, SinglePinGapPointsOnTheFileNumbers) {
  const GearProfile g = m113_single();
  // the gap's root, straight below the centre: RC - R
  EXPECT_NEAR(g.signed_distance(Vec2::Zero()), -(kRC - kR), 1e-12);
  // where the gap arc meets the addendum circle: y0 = (RT^2 + RC^2 - R^2) / (2 RC)
  const double y0 = (kRT * kRT + kRC * kRC - kR * kR) / (2 * kRC);
  const double x0 = std::sqrt(kRT * kRT - y0 * y0);
  EXPECT_NEAR(y0, 0.24989875, 1e-12);  // by hand: (0.06786025 + 0.09 - 0.007921) / 0.6
  const ProfileFeature& gap = g.features()[0];
  EXPECT_NEAR((gap.start_point() - Vec2(-x0, -y0)).norm(), 0, 1e-12);
  EXPECT_NEAR((gap.end_point() - Vec2(x0, -y0)).norm(), 0, 1e-12);
}

TEST(SprocketProfile, PinInTheGapAtItsCentreLine) {
  // pin centre 0.08 m from the gap arc's centre (0, -0.3): it reaches
  // 0.08 + 0.015 from the arc centre, the arc is at 0.089: depth 0.006 m,
  // pushed towards the arc centre (straight down), touching the root
  const GearProfile g = m113_single();
  for (bool full : {false, true}) {
    const auto c = g.contacts(Vec2(0, -0.22), kPin, full);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].depth, 0.08 - (kR - kPin), 1e-12);
    EXPECT_NEAR(c[0].depth, 0.006, 1e-12);
    EXPECT_NEAR((c[0].normal - Vec2(0, -1)).norm(), 0, 1e-12);
    EXPECT_NEAR((c[0].point - Vec2(0, -(kRC - kR))).norm(), 0, 1e-12);
  }
}

TEST(SprocketProfile, PinOnTheGapFlank) {
  // 0.08 m from the arc centre at 30 deg off the centre line: depth 0.006 m
  // again, normal (-sin 30, -cos 30) towards the arc centre, touching the arc
  // at the centre + 0.089 (sin 30, cos 30)
  const GearProfile g = m113_single();
  const Vec2 C(0, -kRC);
  const Vec2 u(std::sin(kPi / 6), std::cos(kPi / 6));
  const auto c = g.contacts(C + 0.08 * u, kPin, false);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.006, 1e-12);
  EXPECT_NEAR((c[0].normal + u).norm(), 0, 1e-12);
  EXPECT_NEAR((c[0].point - (C + kR * u)).norm(), 0, 1e-12);
  // the same pin in gap 3 (rotated by 3 pitches) touches the same way
  const double a = 3 * 2 * kPi / kN;
  const Eigen::Rotation2Dd rot(a);
  const auto c3 = g.contacts(rot * (C + 0.08 * u), kPin, false);
  ASSERT_EQ(c3.size(), 1u);
  EXPECT_NEAR(c3[0].depth, 0.006, 1e-12);
  EXPECT_NEAR((c3[0].normal + rot * u).norm(), 0, 1e-12);
}

TEST(SprocketProfile, PinClearOfTheGear) {
  const GearProfile g = m113_single();
  for (bool full : {false, true}) {
    EXPECT_TRUE(g.contacts(Vec2(0, -0.235), kPin, full).empty());  // 0.065 m from the arc centre < 0.074
    EXPECT_TRUE(g.contacts(Vec2(0.1, -0.33), kPin, full).empty());  // outside the addendum circle
    EXPECT_TRUE(g.contacts(Vec2(0, 0.5), kPin, full).empty());
  }
}

TEST(SprocketProfile, PinOnATooth) {
  // on the tooth top half a pitch from gap 0 (angle -90 + 18 deg), its
  // centre 0.002 m less than r above the addendum circle: Chrono's test
  // leaves the tooth top out; the full profile pushes it radially out by
  // 0.002 m at the top's corner (RT, at that angle)
  const GearProfile g = m113_single();
  const double a = -kPi / 2 + kPi / kN;
  const Vec2 radial(std::cos(a), std::sin(a));
  const Vec2 c = (kRT + kPin - 0.002) * radial;
  EXPECT_TRUE(g.contacts(c, kPin, false).empty());
  const auto full = g.contacts(c, kPin, true);
  ASSERT_EQ(full.size(), 1u);
  EXPECT_NEAR(full[0].depth, 0.002, 1e-12);
  EXPECT_NEAR((full[0].normal - radial).norm(), 0, 1e-12);
  EXPECT_NEAR((full[0].point - kRT * radial).norm(), 0, 1e-12);
}

TEST(SprocketProfile, PinCentredInsideTheToothIsPushedOutByTheNearestFeature) {
  // a pin centre 0.005 m inside the gap arc (0.094 m from its centre, on the
  // centre line): depth r + 0.005 (Chrono: dist - (R - r)), towards the centre
  const GearProfile g = m113_single();
  const auto c = g.contacts(Vec2(0, -kRC + 0.094), kPin, false);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.094 - (kR - kPin), 1e-12);
  EXPECT_NEAR((c[0].normal - Vec2(0, -1)).norm(), 0, 1e-12);
}

// A double-pin gear whose tooth space is deep enough for a circle to touch
// both flanks above the root: 10 teeth (beta = 36 deg), addendum 0.3 m,
// fillet radius 0.01 m at height 0.2 m, offset 0.02 m (flanks D = 0.01 m off
// the teeth's centre lines).  Space 0 is centred straight up.
TEST(SprocketProfile, CircleInAToothSpaceTouchesBothFlanks) {
  const GearProfile g = GearProfile::double_pin(10, 0.3, 0.01, 0.2, 0.02);
  const double s = std::sin(kPi / 10), c = std::cos(kPi / 10), D = 0.01;
  const double rho = 0.26, r = 0.072;
  // each flank lies D off a tooth's centre line, which passes through the
  // gear centre at beta/2 from the space's: distance rho sin(beta/2) - D
  const double dist = rho * s - D;
  ASSERT_NEAR(dist, 0.070344, 1e-6);
  for (bool full : {false, true}) {
    auto hits = g.contacts(Vec2(0, rho), r, full);
    ASSERT_EQ(hits.size(), 2u);
    std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.point.x() < b.point.x(); });
    for (int side : {0, 1}) {
      const double x = side == 0 ? -1 : 1;  // left flank (x < 0), right flank
      EXPECT_NEAR(hits[side].depth, r - dist, 1e-12);
      // normal across the flank into the space: (-x cos, sin)(beta/2)
      EXPECT_NEAR((hits[side].normal - Vec2(-x * c, s)).norm(), 0, 1e-12);
      // the foot of the perpendicular: rho cos(beta/2) along the tooth's line, D across
      const Vec2 foot = rho * c * Vec2(x * s, c) + D * Vec2(-x * c, s);
      EXPECT_NEAR((hits[side].point - foot).norm(), 0, 1e-12);
    }
  }
  // lower by 0.02 m it also reaches the flat root (at C cos + W sin - R)
  const double root = 0.2 * c + 0.02 * s - 0.01;
  const auto deeper = g.contacts(Vec2(0, rho - 0.02), r, false);
  bool root_hit = false;
  for (const auto& h : deeper)
    if (std::abs(h.normal.x()) < 1e-12) {
      root_hit = true;
      EXPECT_NEAR(h.depth, r - (rho - 0.02 - root), 1e-12);
    }
  EXPECT_TRUE(root_hit);
}

TEST(SprocketProfile, DoublePinToothTipOnlyInTheFullProfile) {
  // M113 double pin: a circle on a tooth's centre line (108 deg, between
  // spaces 0 and 1) 0.003 m into the addendum circle: Chrono's test skips
  // the rounded tips; the full profile pushes it radially, once
  const GearProfile g = GearProfile::double_pin(10, 0.2715, 0.0223, 0.2371, 0.0464);
  const double a = kPi / 2 + kPi / 10;
  const Vec2 radial(std::cos(a), std::sin(a));
  const double r = 0.02;
  const Vec2 c = (0.2715 + r - 0.003) * radial;
  EXPECT_TRUE(g.contacts(c, r, false).empty());
  const auto full = g.contacts(c, r, true);
  ASSERT_EQ(full.size(), 1u);
  EXPECT_NEAR(full[0].depth, 0.003, 1e-12);
  EXPECT_NEAR((full[0].normal - radial).norm(), 0, 1e-12);
}

TEST(SprocketProfile, BandNotchAndRim) {
  // M113 band: 17 notches, rim 0.24 m; notch 0 centred on +x.  A point
  // 0.001 m inside the rim half a pitch from the notch is pushed out
  // radially by 0.001 m; a point in the notch's middle, clear of its bottom
  // (at 0.24 cos h - 0.0402), touches nothing
  const GearProfile g = GearProfile::band(17, 0.24, 0.055, 0.0133, 0.0402, 0.264);
  const double a = kPi / 17;
  const auto rim = g.contacts(0.239 * Vec2(std::cos(a), std::sin(a)), 0.0, true);
  ASSERT_EQ(rim.size(), 1u);
  EXPECT_NEAR(rim[0].depth, 0.001, 1e-12);
  EXPECT_NEAR((rim[0].normal - Vec2(std::cos(a), std::sin(a))).norm(), 0, 1e-12);
  const double h = std::asin(0.0275 / 0.24);
  const double bottom = 0.24 * std::cos(h) - 0.0402;
  EXPECT_TRUE(g.contacts(Vec2(bottom + 0.01, 0), 0.0, true).empty());
  // 0.002 m below the notch's flat bottom: pushed out along +x by 0.002 m
  const auto b = g.contacts(Vec2(bottom - 0.002, 0), 0.0, true);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].depth, 0.002, 1e-12);
  EXPECT_NEAR((b[0].normal - Vec2(1, 0)).norm(), 0, 1e-12);
}

TEST(SprocketProfile, ProfilesThatCannotCloseNameTheirKey) {
  auto key_of = [](auto&& make) {
    try {
      make();
    } catch (const ProfileError& e) {
      return e.key();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(key_of([] { GearProfile::single_pin(0, kRT, kR, kRC); }), "Number Teeth");
  // gaps of 0.2 m arcs open 82 deg of a 36 deg pitch
  EXPECT_EQ(key_of([] { GearProfile::single_pin(kN, kRT, 0.2, kRC); }), "Profile/Arc Radius");
  // 20 teeth of the M113's gap: 32.8 deg gaps in 18 deg pitches
  EXPECT_EQ(key_of([] { GearProfile::single_pin(20, kRT, kR, kRC); }), "Profile/Arc Radius");
  // the addendum beyond the arcs' reach (RC + R = 0.389 m): no gap is cut
  EXPECT_EQ(key_of([] { GearProfile::single_pin(kN, 0.4, kR, kRC); }), "Profile/Addendum Radius");
  // the addendum inside the root circle (RC - R = 0.211 m)
  EXPECT_EQ(key_of([] { GearProfile::single_pin(kN, 0.2, kR, kRC); }), "Profile/Addendum Radius");
  EXPECT_EQ(key_of([] { GearProfile::double_pin(10, 0.2715, 0.05, 0.2371, 0.0464); }), "Profile/Arc Center Offset");
  EXPECT_EQ(key_of([] { GearProfile::double_pin(10, 0.2715, 0.0223, 0.26, 0.0464); }), "Profile/Arc Center Height");
  // 30 teeth (6 deg half pitch): fillets offset 0.04 m cross over above the root (0.2371 tan 6 deg = 0.0249 m)
  EXPECT_EQ(key_of([] { GearProfile::double_pin(30, 0.2715, 0.0223, 0.2371, 0.04); }), "Profile/Arc Center Offset");
  EXPECT_EQ(key_of([] { GearProfile::double_pin(30, 0.2715, 0.0223, 0.2371, 0.024); }), "(accepted)");
  EXPECT_EQ(key_of([] { GearProfile::band(17, 0.24, 0.1, 0.0133, 0.0402, 0.264); }), "Profile/Base Width");
  EXPECT_EQ(key_of([] { GearProfile::band(17, 0.24, 0.055, 0.0133, 0.0402, 0.01); }), "Profile/Arc Radius");
  EXPECT_EQ(key_of([] { GearProfile::single_pin(kN, kRT, kR, kRC); }), "(accepted)");
}

}  // namespace
}  // namespace motive::plugins::tracks
