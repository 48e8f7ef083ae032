// The band tooth's contact with a band sprocket's notches
// (plugins/tracks/common/band_tooth_contact) against independent references
// on the M113 band files' numbers: the deepest point of a densely sampled
// tooth flank in the gear's material (the gear profile's own signed
// distance), a tip riding on the rim by construction, a tip cut where the
// rim ends by hand trigonometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "band_tooth_contact.h"
#include "sprocket_profile.h"
#include "track_tooth.h"

namespace motive::plugins::tracks {
namespace {

constexpr double kPi = std::numbers::pi;

// M113_SprocketBand_Left.json: 17 notches, rim 0.24 m, base 0.055, tip
// 0.0133, depth 0.0402, flanks 0.264 m.
GearProfile m113_gear(double turn = 0) {
  const GearProfile g = GearProfile::band(17, 0.24, 0.055, 0.0133, 0.0402, 0.264);
  return turn == 0 ? g : g.rotated(turn);
}
constexpr double kRim = 0.24;
const double kHalf = std::asin(0.0275 / 0.24);  // a notch's half angle on the rim

// M113_TrackShoeBandBushing.json: tooth base 0.055016, tip 0.013104, height
// 0.04004, flanks 0.05616; web 0.019552 thick, tread 0.016328.
constexpr double kWeb = 0.019552, kTread = 0.016328, kHeight = 0.04004;
TrackTooth m113_tooth() {
  TrackTooth t;
  t.base_center_B = Vec3(0, 0, kWeb / 2);
  t.base_length = 0.055016;
  t.tip_length = 0.013104;
  t.height = kHeight;
  t.width = 0.0508;
  t.arc_radius = 0.05616;
  t.tip_contact_height = kHeight + (kTread - kWeb) / 2;
  return t;
}

// A tread whose origin sits at radius rho and angle theta in the gear's
// plane, its z axis (into the loop) towards the gear's centre, its x axis
// along the turning direction, then moved `along` x.
struct Placement {
  Vec2 origin, x_axis, z_axis;
  Placement(double rho, double theta, double along = 0) {
    const Vec2 radial(std::cos(theta), std::sin(theta));
    z_axis = -radial;
    x_axis = Vec2(-radial.y(), radial.x());
    origin = rho * radial + along * x_axis;
  }
  Vec2 place(const Vec3& p_B) const { return origin + p_B.x() * x_axis + p_B.z() * z_axis; }
};

// The deepest penetration into the gear of the tooth's +x (side > 0) or -x
// flank sampled at n points (track_tooth.h's outline, the gear profile's
// signed distance), and where.
double deepest(const GearProfile& g, const Placement& at, int n, double side, Vec2* where = nullptr) {
  const std::vector<Vec3> outline = tooth_outline(m113_tooth(), n);
  double best = 0;
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = at.place(outline[side > 0 ? i : n + 1 + i]);
    const double depth = -g.signed_distance(p);
    if (depth > best) {
      best = depth;
      if (where) *where = p;
    }
  }
  return best;
}

TEST(BandToothContact, AFlankPressedIntoTheNotchTouchesAsDeepAsItsDeepestPoint) {
  const GearProfile g = m113_gear();
  const BandGear2D gear = BandGear2D::from(g);
  const BandTooth2D tooth = BandTooth2D::from(m113_tooth());
  // the tip 3 mm short of the notch's bottom (the tooth's bulging flanks
  // then overlap both notch flanks), pushed 0 to 3 mm along the belt: the
  // +x flank into the notch's upper flank (v > 0), the -x flank out of the
  // lower one
  const double bottom = kRim * std::cos(kHalf) - 0.0402;
  double last_plus = -1, last_minus = 1;
  for (double push : {0.0, 0.001, 0.002, 0.003}) {
    const Placement at(bottom + 0.003 + kHeight + kWeb / 2, 0.0, push);
    ProfileContacts found;
    band_tooth_contacts(gear, tooth, at.origin, at.x_axis, at.z_axis, found);
    for (double side : {1.0, -1.0}) {
      Vec2 where;
      const double reference = deepest(g, at, 4000, side, &where);
      const ProfileContact* hit = nullptr;
      int hits = 0;
      for (const ProfileContact& c : found)
        if (c.point.y() * side > 0) hit = &c, ++hits;
      SCOPED_TRACE("push " + std::to_string(push) + " flank " + std::to_string(side));
      if (reference < 1e-9) {
        EXPECT_EQ(hits, 0);
        continue;
      }
      ASSERT_EQ(hits, 1);
      EXPECT_NEAR(hit->depth, reference, 1e-8);
      // out of the gear's material where the flank is deepest in it, back towards the notch's middle
      const auto normal = g.contacts(where, 0.0, true);
      ASSERT_EQ(normal.size(), 1u);
      EXPECT_NEAR((hit->normal - normal[0].normal).norm(), 0, 1e-4);
      EXPECT_LT(hit->normal.y() * side, 0);
    }
    // the flank pushed in goes deeper, the other one comes out
    double plus = 0, minus = 0;
    for (const ProfileContact& c : found) (c.point.y() > 0 ? plus : minus) = c.depth;
    EXPECT_GT(plus, last_plus);
    EXPECT_LT(minus, last_minus);
    last_plus = plus, last_minus = minus;
  }
}

TEST(BandToothContact, ATurnedGearEngagesAtItsOwnNotches) {
  // the same seat in notch 5 of a gear turned 0.3 rad: the same depth
  const BandTooth2D tooth = BandTooth2D::from(m113_tooth());
  const double bottom = kRim * std::cos(kHalf) - 0.0402;
  const Placement plain(bottom + 0.003 + kHeight + kWeb / 2, 0.0, 0.002);
  const double theta = 0.3 + 5 * 2 * kPi / 17;
  const Placement turned(bottom + 0.003 + kHeight + kWeb / 2, theta, 0.002);
  ProfileContacts a, b;
  band_tooth_contacts(BandGear2D::from(m113_gear()), tooth, plain.origin, plain.x_axis, plain.z_axis, a);
  band_tooth_contacts(BandGear2D::from(m113_gear(0.3)), tooth, turned.origin, turned.x_axis, turned.z_axis, b);
  ASSERT_EQ(a.size, b.size);
  ASSERT_GE(b.size, 1);
  for (int i = 0; i < a.size; ++i) EXPECT_NEAR(a.items[i].depth, b.items[i].depth, 1e-12);
  EXPECT_NEAR(deepest(m113_gear(0.3), turned, 4000, 1.0), b.items[0].depth, 1e-8);
}

TEST(BandToothContact, ATipOnTheRimIsPushedOutRadially) {
  // between notches 0 and 1, the tip (Chrono's tip height) 2 mm inside the rim
  const BandGear2D gear = BandGear2D::from(m113_gear());
  const BandTooth2D tooth = BandTooth2D::from(m113_tooth());
  const double theta = kPi / 17, tip = kWeb / 2 + m113_tooth().tip_contact_height;
  const Placement at(kRim - 0.002 + tip, theta);
  ProfileContacts found;
  band_tooth_contacts(gear, tooth, at.origin, at.x_axis, at.z_axis, found);
  ASSERT_EQ(found.size, 1);
  const Vec2 radial(std::cos(theta), std::sin(theta));
  EXPECT_NEAR(found.items[0].depth, 0.002, 1e-12);
  EXPECT_NEAR((found.items[0].normal - radial).norm(), 0, 1e-12);
  EXPECT_NEAR((found.items[0].point - kRim * radial).norm(), 0, 1e-12);
  // 1 mm outside the rim: clear
  const Placement clear(kRim + 0.001 + tip, theta);
  band_tooth_contacts(gear, tooth, clear.origin, clear.x_axis, clear.z_axis, found);
  EXPECT_EQ(found.size, 0);
}

TEST(BandToothContact, ATipOverTheNotchEdgeTouchesOnlyWhereTheRimIs) {
  // the tread's centre 0.01 rad short of where notch 0's upper corner meets
  // the rim (angle h), the tip tangential 2 mm inside the rim: its +x end
  // lies over the rim, its -x end over the notch; the part over the rim
  // starts on the ray at angle h, which is its point nearest the centre:
  // depth R - rho_tip / cos(0.01)
  const BandGear2D gear = BandGear2D::from(m113_gear());
  const BandTooth2D tooth = BandTooth2D::from(m113_tooth());
  const double rho_tip = kRim - 0.002, tip = kWeb / 2 + m113_tooth().tip_contact_height;
  const Placement at(rho_tip + tip, kHalf - 0.01);
  ProfileContacts found;
  band_tooth_contacts(gear, tooth, at.origin, at.x_axis, at.z_axis, found);
  int on_rim = 0;
  for (const ProfileContact& c : found) {
    if (std::abs(c.point.norm() - kRim) > 1e-12) continue;  // a flank's contact
    ++on_rim;
    EXPECT_NEAR(c.depth, kRim - rho_tip / std::cos(0.01), 1e-12);
    EXPECT_NEAR(std::atan2(c.point.y(), c.point.x()), kHalf, 1e-12);
  }
  EXPECT_EQ(on_rim, 1);
}

TEST(BandToothContact, TreadsBeyondReachAreNotTested) {
  // every point of the tooth lies within `reach` of the tread's origin
  const BandTooth2D tooth = BandTooth2D::from(m113_tooth());
  for (const Vec3& p_B : tooth_outline(m113_tooth(), 200))
    EXPECT_LE(std::hypot(p_B.x(), p_B.z()), tooth.reach + 1e-15);
  const BandGear2D gear = BandGear2D::from(m113_gear());
  const Placement far(kRim + tooth.reach + 0.001, 0.2);
  ProfileContacts found;
  found.push({});
  band_tooth_contacts(gear, tooth, far.origin, far.x_axis, far.z_axis, found);
  EXPECT_EQ(found.size, 0);
}

TEST(BandToothContact, OnlyABandProfileHasNotches) {
  EXPECT_THROW(BandGear2D::from(GearProfile::single_pin(10, 0.2605, 0.089, 0.3)), std::invalid_argument);
  TrackTooth t = m113_tooth();
  t.arc_radius = 0.01;  // cannot span the 0.045 m flank
  EXPECT_THROW(BandTooth2D::from(t), std::invalid_argument);
}

}  // namespace
}  // namespace motive::plugins::tracks
