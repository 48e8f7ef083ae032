// What Chrono's axles on a push bar's ball joint share (ChDeDionAxle,
// ChToeBarDeDionAxle, ChPushPipeAxle, ChToeBarPushPipeAxle, release 9/10
// build these alike): the leaf-spring axles' spindle, tube, spring, shock and
// axle keys (leafspring_common.h), and the tube's guides:
//   - a spherical joint to the chassis at "Axle Tube"/"Location Connector
//     Chassis" (the push bar's or push pipe's front end: the tube pitches and
//     rolls about it);
//   - against lateral motion and yaw either a Watt linkage ("Watt
//     Mechanism", the De Dion axles): a centre link turning on the tube about
//     R's x, and two side links, each spherical to the centre link ("Location
//     Left/Right Link to Center") and to the chassis ("Location Left/Right
//     Link to Chassis"); or a Panhard rod ("Panhard Rod", the push-pipe
//     axles), spherical to the tube at "Location Connector Axle" and to the
//     chassis at "Location Connector Chassis".  These points are not
//     mirrored (the guides are one-sided); the links' spin about their own
//     axes is free, held by their inertia only, as in Chrono.
// The spring and shock of each side run from the chassis to the tube.
// And the toe-bar axles' steering: knuckles on kingpins, the toe bar, the
// draglink to either knuckle.
#pragma once

#include <optional>
#include <string>

#include "leafspring_common.h"

namespace motive::plugins::ball_axle {

namespace param_tables {
using namespace motive::param;
inline constexpr motive_param kDeDionTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Connector Chassis", "m", "spherical joint of the push bar to the chassis (not mirrored)"),
    vector3("Location Stabilizer", "m", "unused, as in Chrono (its reader ignores it)").optional(),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kPushPipeTubeParams[] = {
    number("Mass", "kg", "mass of the axle tube and its push pipe").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Connector Chassis", "m", "spherical joint of the push pipe to the chassis (not mirrored)"),
    number("Portal Offset", "m", "for display only (Chrono draws the tube that far above the wheel centres)")
        .optional(),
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

inline constexpr motive_param kPanhardParams[] = {
    number("Mass", "kg", "mass of the Panhard rod").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Connector Chassis", "m", "spherical joint to the chassis (not mirrored)"),
    vector3("Location Connector Axle", "m", "spherical joint to the axle tube (not mirrored)"),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kKnuckleParams[] = {
    number("Mass", "kg", "mass of the knuckle").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, knuckle axes (those of the spindle at design)").greater_than(0),
    vector3("Location Lower", "m", "lower kingpin point on the axle, left side"),
    vector3("Location Upper", "m", "upper kingpin point on the axle, left side"),
    vector3("Location Draglink", "m", "draglink joint on the knuckle: y > 0 the left knuckle, y < 0 the right one"),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kTierodParams[] = {
    number("Mass", "kg", "mass of the toe bar").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Knuckle", "m", "joint on the knuckle, left side (spherical left, universal right)"),
    number("Radius", "m", "for display only").optional(),
};

inline constexpr motive_param kDraglinkParams[] = {
    number("Mass", "kg", "mass of the draglink").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, draglink axes (z along the link)").greater_than(0),
    vector3("Location Chassis", "m", "spherical joint on the steering link (the chassis if not steered), not mirrored"),
    number("Radius", "m", "for display only").optional(),
};
}  // namespace param_tables

struct WattParams {
  axle::DiagBody center, side;
  Vec3 left_center_R = Vec3::Zero(), right_center_R = Vec3::Zero();
  Vec3 left_chassis_R = Vec3::Zero(), right_chassis_R = Vec3::Zero();
  Vec3 pivot_R = Vec3::Zero();  // the centre link's pivot on the tube (and its centre of mass)
};

struct PanhardParams {
  axle::DiagBody rod;
  Vec3 chassis_R = Vec3::Zero(), axle_R = Vec3::Zero();
};

struct BallAxleParams {
  leafspring::LeafParams leaf;  // camber, toe, spindle, tube, spring, shock, axle
  Vec3 push_bar_chassis_R = Vec3::Zero();
  std::optional<WattParams> watt;
  std::optional<PanhardParams> panhard;
};

// Where the centre link turns on the tube: Chrono's ChDeDionAxle puts it at
// "Left Link to Center" + "Right Link to Center" / 2 (a missing bracket in
// ChDeDionAxle.cpp, release 9/10), ChToeBarDeDionAxle at their midpoint.
enum class WattPivot { ChronoDeDion, Midpoint };

// With a Watt linkage; refuses (naming file and key) links of no length.
BallAxleParams read_dedion(const ConfigValue& config, WattPivot pivot);
// With a Panhard rod; refuses (naming file and key) a rod of no length.
BallAxleParams read_push_pipe(const ConfigValue& config);

// The tube (axes of R), its spherical joint to `chassis` and its lateral
// guide; returns the tube.
BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const BallAxleParams& p, BuildSummary& summary);

// ---- the toe-bar axles' steering ----------------------------------------

struct ToeBarParams {
  axle::DiagBody knuckle;
  Vec3 knuckle_com_R = Vec3::Zero(), kingpin_lower_R = Vec3::Zero(), kingpin_upper_R = Vec3::Zero();
  Vec3 knuckle_draglink_R = Vec3::Zero();  // on the actuated knuckle, in its side's coordinates (y > 0)
  Side actuated = Side::Left;
  axle::DiagBody tierod;
  Vec3 tierod_knuckle_R = Vec3::Zero();  // left side
  axle::DiagBody draglink;
  Vec3 draglink_chassis_R = Vec3::Zero();
};
// "Knuckle", "Tierod", "Draglink"; a negative y of "Knuckle"/"Location
// Draglink" names the right knuckle (Chrono's readers flip it).
ToeBarParams read_toe_bar(const ConfigValue& config);

// How the draglink meets its knuckle: Chrono's ChToeBarDeDionAxle uses a
// spherical joint, ChToeBarPushPipeAxle a universal joint in the draglink's
// axes.
enum class DraglinkKnuckleJoint { Spherical, Universal };

struct ToeBarBodies {
  BodyId knuckle[2], spindle[2], tierod;
  ShaftId axle[2];
};
// Per side a knuckle revolute to `tube` about the kingpin (upper to lower),
// the spindle on it; the toe bar (spherical left, universal right); the
// draglink from the steering link (spherical) to the actuated knuckle.  Its
// axes: z from the knuckle end to the steering end, y along the cross
// product of the two ends' positions in the vehicle frame V (Chrono crosses
// world positions: the same for a vehicle started at the world origin).
ToeBarBodies build_toe_bar(const BuildContext& ctx, const std::string& name, BodyId tube,
                           const leafspring::LeafParams& leaf, const ToeBarParams& p, DraglinkKnuckleJoint joint,
                           BuildSummary& summary);

}  // namespace motive::plugins::ball_axle
