// The toe-bar steering that Chrono's ToeBar axles share
// (ChToeBarLeafspringAxle, ChToeBarRigidPanhardAxle): on each side a knuckle
// turning on the axle tube about its kingpin and carrying the spindle; the
// toe bar (Chrono's "Tierod") joining the knuckles, spherical on the left
// and universal on the right; and the draglink from the steering link (the
// chassis when not steered) to the left knuckle, or to the right one where
// the file's "Location Draglink" has y < 0 (the rule of every Chrono ToeBar
// reader: ToeBarLeafspringAxle, ToeBarRigidPanhardAxle,
// SAEToeBarLeafspringAxle, release 9/10).  Each template builds its
// own tube, guide and springs, then this on its tube.
//
// Frames as in wishbone_common.h and axle_common.h.
#pragma once

#include <string>

#include "axle_common.h"

namespace motive::plugins::toebar {

namespace param_tables {
using namespace motive::param;
inline constexpr motive_param kKnuckleParams[] = {
    number("Mass", "kg", "mass of the knuckle").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, knuckle axes (those of the spindle at design)").greater_than(0),
    vector3("Location Lower", "m", "lower kingpin point on the axle, left side"),
    vector3("Location Upper", "m", "upper kingpin point on the axle, left side"),
    vector3("Location Draglink", "m", "the draglink's universal joint: on the left knuckle, on the right one if y < 0"),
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
    vector3("Location Chassis", "m", "spherical joint on the steering link (the chassis if not steered)"),
    number("Radius", "m", "for display only").optional(),
};
}  // namespace param_tables

struct Params {
  axle::DiagBody knuckle;
  Vec3 knuckle_com_R = Vec3::Zero(), kingpin_lower_R = Vec3::Zero(), kingpin_upper_R = Vec3::Zero();
  Vec3 knuckle_draglink_R = Vec3::Zero();  // on the knuckle that steers, as the file gives it
  axle::DiagBody tierod;
  Vec3 tierod_knuckle_R = Vec3::Zero();  // left side
  axle::DiagBody draglink;
  Vec3 draglink_chassis_R = Vec3::Zero();
  // Chrono's SAEToeBarLeafspringAxle's knuckles take the chassis' axes (not
  // the spindle's), which its reader sets.
  bool knuckle_axes_of_chassis = false;
  // "Location Draglink" with y < 0: the draglink joins the right knuckle at
  // that point (Chrono's readers: isLeftKnuckleActuated false), set by read().
  bool right_knuckle_steers = false;
};

// "Knuckle", "Tierod" and "Draglink" of a file; throws ConfigError naming
// the key for a kingpin or draglink of no length or a right-side point.
Params read(const ConfigValue& config);

// What the wheels need from each side: the spindle, its axle shaft and the
// wheel carrier (the knuckle).
struct SideBodies {
  BodyId knuckle[2];
  BodyId spindle[2];
  ShaftId axle[2];
};

// Builds the knuckles on `tube`, the spindles on them (`spindle`, camber,
// toe and axle inertia from the template's own file), the toe bar and the
// draglink to ctx.tierod_anchor().
SideBodies build(System& system, const std::string& name, const BuildContext& ctx, BodyId tube, const Params& p,
                 const axle::SpindleParams& spindle, double camber_rad, double toe_rad, double axle_inertia,
                 BuildSummary& summary);

}  // namespace motive::plugins::toebar
