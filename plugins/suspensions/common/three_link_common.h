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
//   - per side a spring and a shock, chassis to tube, "Location Chassis" to
//     "Location Axle", with the laws Chrono's ReadTSDAFunctorJSON builds for
//     these keys (chrono_tsda.h: a rate or a curve, Chrono's stops when both
//     lengths are given; a coefficient, degressive or a curve).
// Mobility: the triangle leaves the tube's apex one arc (1) and the tube its
// three rotations; each longitudinal link keeps one distance: the axle
// bounces and rolls (two motions), as in Chrono.
#pragma once

#include <array>
#include <string>

#include "axle_common.h"
#include "chrono_tsda.h"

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
    number("Free Length", "m", "length at which the spring force is zero").greater_than(0),
    number("Spring Coefficient", "N/m", "spring rate (or Spring Curve Data)").at_least(0).optional(),
    table("Spring Curve Data", "m -> N", "tension vs extension from the free length (or a rate)").optional(),
    number("Preload", "N", "force pushing the ends apart").optional("0"),
    number("Minimum Length", "m", "with Maximum Length: Chrono's bump stop engages below").at_least(0).optional(),
    number("Maximum Length", "m", "with Minimum Length: Chrono's rebound stop engages above").at_least(0).optional(),
};

inline constexpr motive_param kShockParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Damping Coefficient", "N s/m", "damping at low speed (or Damping Curve Data)").at_least(0).optional(),
    table("Damping Curve Data", "m/s -> N", "tension vs extension rate (or a coefficient)").optional(),
    number("Degressivity Compression", "s/m", "with Degressivity Expansion: force c v / (1 - d v) compressing")
        .at_least(0)
        .optional("0"),
    number("Degressivity Expansion", "s/m", "with Degressivity Compression: force c v / (1 + d v) extending")
        .at_least(0)
        .optional("0"),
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
  axle::ChronoTsdaParams spring, shock;
  double axle_inertia = 0;  // kg m^2
};

// Camber, toe, "Spindle", "Axle Tube", "Triangular Link", "Longitudinal
// Link", "Spring", "Shock", "Axle"; throws ConfigError at a link without
// length or a left-side point on the centre plane.
ThreeLinkParams read_three_link(const ConfigValue& config);

// The tube, the triangular link, the longitudinal links and the springs and
// shocks, on `chassis`; returns the tube.  The springs' chassis ends sit on
// spring_bodies (left, right) where given (index >= 0): a subchassis's beams
// (Chrono's ChSolidThreeLinkAxle puts only the springs on the subchassis).
BodyId build_located_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                          const ThreeLinkParams& p, BuildSummary& summary,
                          const std::array<BodyId, 2>& spring_bodies = {BodyId{-1}, BodyId{-1}});

}  // namespace motive::plugins::three_link
