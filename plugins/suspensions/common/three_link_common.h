// What the SolidThreeLinkAxle and SolidBellcrankThreeLinkAxle templates
// share (Chrono::Vehicle ChSolidThreeLinkAxle and
// ChSolidBellcrankThreeLinkAxle, release 9/10, build these alike): the axle
// tube located by a triangular link (an A-arm pivoting on the chassis about a
// lateral axis, its apex a ball joint on the tube) and two longitudinal links,
// with a spring and a shock per side, chassis to tube.
//
// Frames as in wishbone_common.h: R the suspension's reference frame (axes
// of the chassis), left-side hardpoints in R, mirrored (y -> -y) for the
// right.
//   - axle tube at "Axle Tube"/"COM" (not mirrored), axes of R;
//   - triangular link: a body midway between its axle point and the midpoint
//     of its two chassis points ("Location Chassis" and its mirror image),
//     revolute to the chassis at that midpoint about R's y axis, spherical
//     to the tube at the midpoint of "Location Axle" and its mirror image
//     (Chrono's files put it on the centre plane);
//   - per side a longitudinal link, a body at the midpoint of its ends,
//     spherical to the tube at "Location Axle", universal to the chassis at
//     "Location Chassis": the joint's z from the axle point to the chassis
//     point, its y along (chassis - axle) x R's y (Chrono crosses with the
//     world's Y: the same for a vehicle that starts level), its cross the
//     link's x and the chassis's y (Chrono's ChLinkUniversal);
//   - per side a spring and a shock, chassis to tube (Chrono's TSDA keys,
//     wishbone_common.h), "Location Chassis" to "Location Axle".
// Mobility: the triangle leaves the tube's apex one arc (1) and the tube its
// three rotations; each longitudinal link keeps one distance: the axle
// bounces and rolls (two motions), as in Chrono.
#pragma once

#include <string>

#include "axle_common.h"

namespace motive::plugins::three_link {

namespace param_tables {
using namespace motive::param;
inline constexpr motive_param kTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kTriangleParams[] = {
    number("Mass", "kg", "mass of the triangular link").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Chassis", "m", "one of the two chassis pivots, left side (the revolute is at their midpoint)"),
    vector3("Location Axle", "m", "ball joint on the axle tube (midpoint with its mirror image; y = 0 in Chrono's)"),
};

inline constexpr motive_param kLinkParams[] = {
    number("Mass", "kg", "mass of each longitudinal link").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Chassis", "m", "universal joint on the chassis, left side"),
    vector3("Location Axle", "m", "spherical joint on the axle tube, left side"),
};

inline constexpr motive_param kSpringParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    MOTIVE_WISHBONE_TSDA_LAWS,
};

inline constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};
}  // namespace param_tables

struct ThreeLinkParams {
  double camber_rad = 0, toe_rad = 0;
  axle::SpindleParams spindle;
  axle::DiagBody tube;
  Vec3 tube_com_R = Vec3::Zero();
  axle::DiagBody triangle;
  Vec3 triangle_chassis_R = Vec3::Zero(), triangle_axle_R = Vec3::Zero();  // left side
  axle::DiagBody link;
  Vec3 link_chassis_R = Vec3::Zero(), link_axle_R = Vec3::Zero();  // left side
  wishbone::TsdaParams spring, shock;
  double axle_inertia = 0;  // kg m^2
};

// Camber, toe, "Spindle", "Axle Tube", "Triangular Link", "Longitudinal
// Link", "Spring", "Shock", "Axle"; throws ConfigError at a link without
// length or a left-side point on the centre plane.
ThreeLinkParams read_three_link(const ConfigValue& config);

// The tube, the triangular link, the longitudinal links and the springs and
// shocks, on `chassis`; returns the tube.
BodyId build_located_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                          const ThreeLinkParams& p, BuildSummary& summary);

}  // namespace motive::plugins::three_link
