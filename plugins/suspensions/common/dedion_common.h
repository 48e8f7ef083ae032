// What the DeDionAxle and ToeBarDeDionAxle templates share (Chrono's
// ChDeDionAxle and ChToeBarDeDionAxle build these alike, release 9/10): the
// leaf-spring axles' spindle, tube, spring, shock and axle keys
// (leafspring_common.h), and the tube's guides:
//   - a spherical joint to the chassis at "Axle Tube"/"Location Connector
//     Chassis" (the push bar's front end: the tube pitches and rolls about
//     it);
//   - a Watt linkage ("Watt Mechanism") against lateral motion and yaw: a
//     centre link turning on the tube about R's x, and two side links, each
//     spherical to the centre link ("Location Left/Right Link to Center")
//     and to the chassis ("Location Left/Right Link to Chassis").  These
//     points are not mirrored (the linkage is one-sided).
// The spring and shock of each side run from the chassis to the tube.
#pragma once

#include <string>

#include "leafspring_common.h"

namespace motive::plugins::dedion {

namespace param_tables {
using namespace motive::param;
inline constexpr motive_param kTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Connector Chassis", "m", "spherical joint of the push bar to the chassis (not mirrored)"),
    vector3("Location Stabilizer", "m", "unused, as in Chrono (its reader ignores it)").optional(),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kWattParams[] = {
    number("Center Link Mass", "kg", "mass of the centre link").greater_than(0),
    number("Side Link Mass", "kg", "mass of each side link").greater_than(0),
    vector3("Center Link Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Side Link Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Left Link to Center", "m", "spherical joint, left link to centre link (not mirrored)"),
    vector3("Location Right Link to Center", "m", "spherical joint, right link to centre link (not mirrored)"),
    vector3("Location Left Link to Chassis", "m", "spherical joint, left link to chassis (not mirrored)"),
    vector3("Location Right Link to Chassis", "m", "spherical joint, right link to chassis (not mirrored)"),
    number("Link Radius", "m", "for display only").optional(),
};
}  // namespace param_tables

struct WattParams {
  axle::DiagBody center, side;
  Vec3 left_center_R = Vec3::Zero(), right_center_R = Vec3::Zero();
  Vec3 left_chassis_R = Vec3::Zero(), right_chassis_R = Vec3::Zero();
  Vec3 pivot_R = Vec3::Zero();  // the centre link's pivot on the tube (and its centre of mass)
};

struct DeDionParams {
  leafspring::LeafParams leaf;  // camber, toe, spindle, tube, spring, shock, axle
  Vec3 push_bar_chassis_R = Vec3::Zero();
  WattParams watt;
};

// Where the centre link turns on the tube: Chrono's ChDeDionAxle puts it at
// "Left Link to Center" + "Right Link to Center" / 2 (a missing bracket in
// ChDeDionAxle.cpp, release 9/10), ChToeBarDeDionAxle at their midpoint.
enum class WattPivot { ChronoDeDion, Midpoint };

// Reads the keys above; refuses (naming file and key) side links and a
// centre link of no length.
DeDionParams read_dedion(const ConfigValue& config, WattPivot pivot);

// The tube (axes of R), its spherical joint to `chassis` and the Watt
// linkage; returns the tube.
BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const DeDionParams& p, BuildSummary& summary);

}  // namespace motive::plugins::dedion
