// The automatic assembly of a segmented track: N shoes of pitch p wrapped as
// a closed chain around the running gear's circles (sprocket, idler wheel,
// road wheels, rollers), in the track assembly's x-z plane.
//
// Method (after Chrono::Vehicle ChTrackAssemblySinglePin::Assemble, release
// 9/10, which walks the shoes around the sprocket, the top run, the idler and
// the road wheels and closes the loop with an isosceles sag next to the
// sprocket; written here for any set of circles):
//   1. the belt is the convex hull of the circles: arcs joined by outer
//      tangent segments, traversed so that the bottom run goes forward (+x)
//      and the loop's inside is on the left in the (x, z) plane (the shoe
//      frame's convention of plugin_api/subsystem.h: x towards the next shoe,
//      y = y_V, z = x cross y into the loop);
//   2. the pins are walked along the hull from the end of the slack span (the
//      free span between the sprocket and its neighbouring road wheel, as
//      Chrono), each the point of the hull at chord distance p ahead of the
//      last, until the walk enters the slack span;
//   3. the remaining n shoes close the gap g to the first pin as two straight
//      legs of ceil(n/2) and floor(n/2) shoes meeting outside the hull (the
//      sag), so every chord is exactly p and the last pin is the first.
// A chain shorter than the hull's perimeter cannot close and is refused.
//
// Frames: R the track assembly's frame; points are (x, z) in R.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace motive::plugins::tracks {

using Vec2 = Eigen::Vector2d;  // (x, z) in the assembly frame R, m

enum class WheelRole { Sprocket, Idler, RoadWheel, Roller };

struct WrapCircle {
  Vec2 center = Vec2::Zero();  // m
  double radius = 0;           // m, of the pins' circle
  WheelRole role = WheelRole::RoadWheel;
};

// The belt: the convex hull of the circles as arcs and tangent segments.
struct Hull {
  struct Piece {
    bool arc = false;
    int circle = -1;                          // arc: its circle
    double angle0 = 0, angle1 = 0;            // arc: from angle0 to angle1 >= angle0, rad (ccw in x-z)
    Vec2 a = Vec2::Zero(), b = Vec2::Zero();  // segment: from a to b
    int from = -1, to = -1;                   // segment: the circles it joins
    double length = 0;                        // m
  };
  std::vector<WrapCircle> circles;
  std::vector<Piece> pieces;  // in traversal order, arcs and segments alternating
  double perimeter = 0;       // m

  // The hull point at arc length s from the start of pieces[0] (s taken
  // modulo the perimeter).
  Vec2 point(double s) const;
  // Whether p lies inside the hull by more than `tolerance` (m).
  bool inside(const Vec2& p, double tolerance) const;
};

// Throws std::invalid_argument when there are fewer than two circles or a
// radius is not > 0.
Hull belt_hull(const std::vector<WrapCircle>& circles);

struct WrapResult {
  std::vector<Vec2> pins;   // num_shoes pins; shoe i runs from pins[i] to pins[(i + 1) % n]
  double hull_perimeter = 0;  // m
  double sag_depth = 0;       // m, of the closing legs' apex outside the hull
  int slack_piece = -1;       // the hull segment the sag closes over
};

// Wraps num_shoes shoes of `pitch`.  Throws std::invalid_argument, with a
// message giving the shortfall, when num_shoes * pitch is less than the
// hull's perimeter (the chain cannot close around the wheels).
WrapResult wrap_track(const std::vector<WrapCircle>& circles, int num_shoes, double pitch);

}  // namespace motive::plugins::tracks
