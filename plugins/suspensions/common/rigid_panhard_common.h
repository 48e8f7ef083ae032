// What the RigidPanhardAxle and ToeBarRigidPanhardAxle templates share
// (Chrono::Vehicle ChRigidPanhardAxle and ChToeBarRigidPanhardAxle, release
// 9/10, build these alike): the axle tube on a planar guide, located
// sideways by a Panhard rod, with an anti-roll bar, a spring and a shock per
// side.  Frames as in wishbone_common.h (R the suspension's frame, left-side
// points, mirrored y -> -y for the right).
//   - axle tube at "Axle Tube"/"COM" (not mirrored), axes of R, guided on the
//     chassis by Chrono's planar joint (ChLinkLockPlanar, its frame the
//     chassis's turned a quarter about y): it moves in the plane normal to
//     R's x and rolls about R's x.  Built as three point-in-plane
//     conditions on tube points off one line (the centre, one metre along
//     R's y and along R's z from it), which hold the tube's x and its
//     rotations about y and z exactly as the planar joint does;
//   - Panhard rod: a body at the midpoint of its ends, spherical to the tube
//     at "Panhard Rod"/"Location Axle" and to the chassis at "Location
//     Chassis", both as given (the rod crosses the vehicle; not mirrored);
//   - anti-roll bar: per side a body midway between "Anti Roll Bar"/
//     "Location Chassis" and the bar's centre (the midpoint of that point and
//     its mirror image); the left one revolute to the chassis about R's y at
//     the centre, the right one revolute to the left about the same axis
//     with a torsion spring "Rotational Stiffness" (N m/rad) and damper
//     "Rotational Damping" (N m s/rad) (Chrono's ForceRz on that revolute);
//     each bar's "Location Axle" point stays in the tube's plane normal to
//     R's z through it (Chrono's point-plane joint);
//   - per side a spring and a shock, chassis to tube, "Location Chassis" to
//     "Location Axle", Chrono's TSDA laws for these files (chrono_tsda.h:
//     linear spring with Chrono's stops, degressive damper).
// Mobility: the guide leaves the tube three motions, the Panhard rod keeps
// one distance: the axle bounces and rolls.
#pragma once

#include <array>
#include <string>

#include "axle_common.h"
#include "chrono_tsda.h"

namespace motive::plugins::rigid_panhard {

namespace param_tables {
using namespace motive::param;
inline constexpr motive_param kTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored); the planar guide's centre"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kPanhardParams[] = {
    number("Mass", "kg", "mass of the Panhard rod").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Axle", "m", "spherical joint on the axle tube (as given, not mirrored)"),
    vector3("Location Chassis", "m", "spherical joint on the chassis (as given, not mirrored)"),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kArbParams[] = {
    number("Mass", "kg", "mass of each half of the bar").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of each half, suspension axes").greater_than(0),
    vector3("Location Chassis", "m", "end of the bar's torsion part, left side (the pivot is at the centre)"),
    vector3("Location Axle", "m", "arm end held in the tube's horizontal plane, left side"),
    number("Rotational Stiffness", "N m/rad", "torsion stiffness between the halves").at_least(0),
    number("Rotational Damping", "N m s/rad", "torsion damping between the halves").at_least(0),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kSpringParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Spring Coefficient", "N/m", "spring rate").at_least(0),
    number("Free Length", "m", "length at which the spring force is zero").greater_than(0),
    number("Preload", "N", "force pushing the ends apart").optional("0"),
    number("Minimum Length", "m", "with Maximum Length: Chrono's bump stop engages below").at_least(0).optional(),
    number("Maximum Length", "m", "with Minimum Length: Chrono's rebound stop engages above").at_least(0).optional(),
};

inline constexpr motive_param kShockParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle", "m", "end on the axle tube, left side"),
    number("Damping Coefficient", "N s/m", "damping at low speed").at_least(0),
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

struct PanhardParams {
  double camber_rad = 0, toe_rad = 0;
  axle::SpindleParams spindle;
  axle::DiagBody tube;
  Vec3 tube_com_R = Vec3::Zero();
  axle::DiagBody rod;
  Vec3 rod_axle_R = Vec3::Zero(), rod_chassis_R = Vec3::Zero();  // as given
  axle::DiagBody arb;
  Vec3 arb_chassis_R = Vec3::Zero(), arb_axle_R = Vec3::Zero();  // left side
  double arb_stiffness = 0, arb_damping = 0;                     // N m/rad, N m s/rad
  axle::ChronoTsdaParams spring, shock;
  double axle_inertia = 0;  // kg m^2
};

// Camber, toe, "Spindle", "Axle Tube", "Panhard Rod", "Anti Roll Bar",
// "Spring", "Shock", "Axle"; throws ConfigError at a rod or bar without
// length or a left-side point on the centre plane.
PanhardParams read_panhard(const ConfigValue& config);

// The guided tube, the Panhard rod, the anti-roll bar and the springs and
// shocks, on `chassis`; returns the tube.  The springs' chassis ends sit on
// spring_bodies (left, right) where given (index >= 0): a subchassis's
// beams (Chrono's ChRigidPanhardAxle puts only the springs there).
BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const PanhardParams& p, BuildSummary& summary,
                         const std::array<BodyId, 2>& spring_bodies = {BodyId{-1}, BodyId{-1}});

}  // namespace motive::plugins::rigid_panhard
