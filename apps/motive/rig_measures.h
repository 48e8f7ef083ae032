// Kinematics and compliance (K&C) measures of a wheel on the suspension
// rig, from its spindle's pose (y_S the spin axis) in the chassis frame V,
// which the rig keeps fixed at the world frame (W = V; ISO 8855 axes: x
// forward, y left, z up).  Definitions: SAE J670 (2008) and ISO 8855:2011;
// the roll centre from the wheels' front-view instant centres (Milliken &
// Milliken, Race Car Vehicle Dynamics, 1995, ch. 17).
#pragma once

#include "motive/plugin_api/subsystem.h"

#include <optional>

namespace motive::cli::rig {

using Vec2 = Eigen::Vector2d;

struct WheelPose {
  Vec3 centre_W = Vec3::Zero();   // the wheel centre (the spindle's origin), m
  Mat3 R_WS = Mat3::Identity();   // the spindle's axes
};

// The unit spin axis pointing away from the vehicle: towards +y for the
// left wheel, -y for the right (whichever way the spindle's y points).
Vec3 outward_axis(const WheelPose& p, Side side);
// The wheel's heading about z (the road-wheel steer angle), rad, positive
// to the left (ISO 8855).
double heading(const WheelPose& p);
// Toe, rad, positive toe-in (the front of the wheel towards the centre line).
double toe(const WheelPose& p, Side side);
// Camber, rad, positive when the top of the wheel leans outward, negative
// when it leans inward (SAE J670, ISO 8855).
double camber(const WheelPose& p, Side side);

// A steering axis: a point on it and its unit direction, oriented upward.
struct Axis {
  Vec3 point_W = Vec3::Zero();
  Vec3 direction_W = Vec3::UnitZ();
};
// A small motion of the spindle: its rotation vector and the displacement of
// the point `at` (twist(): the middle of the centre's path).
struct Twist {
  Vec3 w = Vec3::Zero(), v = Vec3::Zero(), at = Vec3::Zero();
};
Twist twist(const WheelPose& a, const WheelPose& b);
// The steering axis from a small steering motion at constant wheel-centre
// height (as the rig's posts hold it) and a small wheel travel at the same
// steer: the rig's steering motion is the upright's turn about the steering
// axis plus the travel that keeps the wheel centre at its height, and the
// turn about the axis (ball joints, a kingpin, a strut's top mount and lower
// ball joint) is a pure rotation, so the axis is the zero-pitch combination
// steer - a travel (the smallest such a).  Without the travel motion: the
// steering motion's own screw axis.  Empty when the motion does not turn.
std::optional<Axis> steering_axis(const Twist& steer, const Twist* travel);
// Steering-axis angles (SAE J670): caster positive when the axis's top is
// rearward; kingpin inclination positive when its top leans inward.  rad.
double caster(const Axis& k);
double kingpin_inclination(const Axis& k, Side side);
// Scrub radius (SAE J670 "kingpin offset at ground"), m: lateral distance in
// the ground plane z = ground_z from the contact centre to where the
// steering axis meets the ground, positive when the axis meets it inboard.
double scrub_radius(const Axis& k, const Vec3& contact_W, Side side, double ground_z);

// The front-view (y-z) line through a wheel's contact centre and its instant
// centre: perpendicular to the contact centre's velocity in that view.
// `contact_before_W` / `contact_after_W`: the wheel-fixed point at the
// contact centre, at the neighbouring rows.
struct Line2 {
  Vec2 point = Vec2::Zero();      // (y, z)
  Vec2 direction = Vec2::UnitX();
};
std::optional<Line2> instant_centre_line(const Vec3& contact_W, const Vec3& contact_before_W,
                                         const Vec3& contact_after_W);
// Where two front-view lines meet (the roll centre), or empty when they are
// parallel within 1e-6 rad (coincident ground lines of a rigid axle).
std::optional<Vec2> intersect(const Line2& a, const Line2& b);

// Ackermann percentage (SAE J670): the inner-outer difference of the road
// wheel angles against that of ideal Ackermann steering for the inner angle,
// cot(outer_ideal) - cot(inner) = track / wheelbase.  Angles in rad, signed
// (positive left); NaN below 0.5 deg of inner angle.
double ackermann_percent(double left, double right, double wheelbase, double track);

}  // namespace motive::cli::rig
