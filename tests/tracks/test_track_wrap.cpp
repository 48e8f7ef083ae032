// The automatic wrap of a segmented track (plugins/tracks/common/track_wrap):
// checked against hand-computable geometry (the stadium loop of two equal
// circles, perimeter 2 L + 2 pi r) and against the chain's own invariants
// (every chord exactly one pitch, the last pin closing on the first, no pin
// inside a wheel or the belt).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "../../plugins/tracks/common/track_wrap.h"

namespace motive::plugins::tracks {
namespace {

constexpr double kPi = std::numbers::pi;

// distance from p to the segment [a, b]
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

std::vector<WrapCircle> stadium(double L, double r) {
  return {{Vec2(0, 0), r, WheelRole::Sprocket}, {Vec2(-L, 0), r, WheelRole::Idler}};
}

void expect_closed_chain(const WrapResult& w, int n, double pitch) {
  ASSERT_EQ(static_cast<int>(w.pins.size()), n);
  for (int i = 0; i < n; ++i) {
    const double chord = (w.pins[(i + 1) % n] - w.pins[i]).norm();
    EXPECT_NEAR(chord, pitch, 1e-9) << "shoe " << i;
  }
  // closure: the last shoe's front pin is the first pin
  EXPECT_NEAR((w.pins[n - 1] - w.pins[0]).norm(), pitch, 1e-9);
}

TEST(TrackWrap, StadiumPerimeterIsTwoLengthsPlusACircle) {
  const double L = 3.0, r = 0.3;
  const Hull h = belt_hull(stadium(L, r));
  EXPECT_NEAR(h.perimeter, 2 * L + 2 * kPi * r, 1e-12);
  // the bottom run starts under the rear circle and runs forward
  EXPECT_NEAR(h.point(h.pieces[0].length).x(), -L, 1e-12);
  EXPECT_NEAR(h.point(h.pieces[0].length).y(), -r, 1e-12);
  EXPECT_NEAR(h.point(h.pieces[0].length + 1.0).x(), -L + 1.0, 1e-12);
}

TEST(TrackWrap, StadiumChainClosesWithExactPitchOutsideTheBelt) {
  const double L = 3.0, r = 0.3, pitch = 0.15;
  const double P = 2 * L + 2 * kPi * r;  // 7.885 m
  const int n = static_cast<int>(std::ceil(P / pitch)) + 2;  // 55
  const WrapResult w = wrap_track(stadium(L, r), n, pitch);
  expect_closed_chain(w, n, pitch);
  int on_belt = 0;
  for (const Vec2& p : w.pins) {
    // the stadium is the set of points within r of the segment joining the centres
    const double d = distance_to_segment(p, Vec2(-L, 0), Vec2(0, 0));
    EXPECT_GE(d, r - 1e-9);
    on_belt += std::abs(d - r) < 1e-9;
  }
  // all but the pins of the slack span (the bottom run, L / pitch = 20 shoes) lie on the belt
  EXPECT_GE(on_belt, n - 21);
}

TEST(TrackWrap, SagMatchesTheSlackOfTheChain) {
  // Hand calculation: the chain's slack delta = N p - (what the chords use
  // of the belt).  A chord of pitch p on a circle of radius r spans the arc
  // 2 r asin(p / 2r), so the two half circles (turning pi r / (r asin(p/2r))
  // chords each) lose (arc - p) per chord:
  //   delta = N p - P + (2 pi r / arc) (arc - p).
  // The two straight legs of total length g + delta over the gap g (the
  // bottom run less the part of a pitch the walk entered it by: g in
  // (L - p, L]) rise by h = sqrt(delta (2 g + delta)) / 2.
  const double L = 3.0, r = 0.3, pitch = 0.15;
  const int n = 55;
  const double P = 2 * L + 2 * kPi * r;
  const double arc = 2 * r * std::asin(pitch / (2 * r));
  const double delta = n * pitch - P + (2 * kPi * r / arc) * (arc - pitch);
  const double h_long = std::sqrt(delta * (2 * L + delta)) / 2;
  const double h_short = std::sqrt(delta * (2 * (L - pitch) + delta)) / 2;
  const WrapResult w = wrap_track(stadium(L, r), n, pitch);
  // the walk's whole chords on the arcs make the turning count discrete:
  // allow one chord's shortfall (arc - p) either way in delta
  const double slop = std::sqrt((delta + (arc - pitch)) * (2 * L + delta)) / 2 - h_long;
  EXPECT_GE(w.sag_depth, h_short - slop);
  EXPECT_LE(w.sag_depth, h_long + slop);
  // the stadium's slack span is its bottom run: the sag's apex hangs below it
  double lowest = 0;
  for (const Vec2& p : w.pins) lowest = std::min(lowest, p.y());
  EXPECT_NEAR(-r - lowest, w.sag_depth, 1e-9);
}

TEST(TrackWrap, ShortChainIsRefusedWithTheShoesNeeded) {
  const double L = 3.0, r = 0.3, pitch = 0.15;
  const double P = 2 * L + 2 * kPi * r;
  const int needed = static_cast<int>(std::ceil(P / pitch));  // 53
  ASSERT_EQ(needed, 53);
  try {
    wrap_track(stadium(L, r), needed - 1, pitch);
    FAIL() << "a chain shorter than the belt was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 53 shoes"), std::string::npos) << e.what();
  }
  // the shortest chain that is long enough closes
  const WrapResult w = wrap_track(stadium(L, r), needed, pitch);
  expect_closed_chain(w, needed, pitch);
}

TEST(TrackWrap, M113RunningGearClosesWithSixtyThreeShoes) {
  // Chrono's M113 single-pin files: sprocket assembly radius 0.245 m at the
  // origin, idler wheel 0.255 m at (-3.95, -0.12), road wheels 0.305 m at
  // z = -0.215; the pins wrap the wheels at half the 0.06 m shoe height
  // (the pad's top face on the wheel)
  std::vector<WrapCircle> c{{Vec2(0, 0), 0.245, WheelRole::Sprocket},
                            {Vec2(-3.95, -0.12), 0.255 + 0.03, WheelRole::Idler}};
  for (double x : {-0.655, -1.322, -1.989, -2.656, -3.322}) c.push_back({Vec2(x, -0.215), 0.305 + 0.03, WheelRole::RoadWheel});
  const WrapResult w = wrap_track(c, 63, 0.154);
  expect_closed_chain(w, 63, 0.154);
  const Hull h = belt_hull(c);
  EXPECT_LT(h.perimeter, 63 * 0.154);
  for (const Vec2& p : w.pins) {
    EXPECT_FALSE(h.inside(p, 1e-9));
    for (const WrapCircle& k : c) EXPECT_GE((p - k.center).norm(), k.radius - 1e-9);
  }
  // the sag closes the span between the front road wheel and the sprocket
  const Hull::Piece& slack = h.pieces[w.slack_piece];
  EXPECT_FALSE(slack.arc);
  EXPECT_EQ(c[slack.from].role, WheelRole::RoadWheel);
  EXPECT_EQ(c[slack.to].role, WheelRole::Sprocket);
}

TEST(TrackWrap, WheelInsideTheBeltIsLeftOut) {
  // a small roller inside the stadium changes nothing
  auto c = stadium(3.0, 0.3);
  c.push_back({Vec2(-1.5, 0.0), 0.1, WheelRole::Roller});
  EXPECT_NEAR(belt_hull(c).perimeter, 6.0 + 2 * kPi * 0.3, 1e-12);
  // a roller above the top run lifts it: the belt gains two tangent spans
  c.back() = {Vec2(-1.5, 0.2), 0.3, WheelRole::Roller};
  EXPECT_GT(belt_hull(c).perimeter, 6.0 + 2 * kPi * 0.3);
}

TEST(TrackWrap, BadCirclesAreRefused) {
  EXPECT_THROW(belt_hull({{Vec2(0, 0), 0.3, WheelRole::Sprocket}}), std::invalid_argument);
  EXPECT_THROW(belt_hull({{Vec2(0, 0), 0.3, WheelRole::Sprocket}, {Vec2(-1, 0), 0, WheelRole::Idler}}),
               std::invalid_argument);
  EXPECT_THROW(wrap_track(stadium(3.0, 0.3), 60, 0), std::invalid_argument);
}

}  // namespace
}  // namespace motive::plugins::tracks
