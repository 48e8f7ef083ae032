// What the independent suspensions without a double wishbone (MacPhersonStrut,
// SemiTrailingArm, ...) share, on top of wishbone_common.h: reading the
// wheel carrier (spindle, upright with its "Inertia" moments in the
// suspension's axes, camber, toe, axle), an arm body with principal moments
// in its own axes, and a tierod that is either a distance constraint or a
// body.
//
// Frames as in wishbone_common.h: R the suspension's reference frame
// (x forward, y left, z up), hardpoints given for the left side and
// mirrored (y -> -y) for the right; S the spindle.
#pragma once

#include <optional>
#include <string>

#include "wishbone_common.h"

namespace motive::plugins::independent {

using wishbone::BodyParams;
using wishbone::NamedPoint;

// Spindle, camber, toe and axle, and, when `upright` is not empty, the
// upright object (its principal "Inertia" in R's axes) into the fields of
// CommonParams that wishbone::build_spindle_upright uses; the hardpoints of
// CommonParams stay zero.
wishbone::CommonParams read_wheel_carrier(const ConfigValue& config, const std::string& upright);

// "Mass", "COM" and principal "Inertia" (a diagonal matrix) of an object.
BodyParams read_principal_body(const ConfigValue& node);

// Chrono's optional tierod body: "Mass" and principal "Inertia" (tierod axes,
// z along the rod) given together, and its optional "Bushing Data" (both
// of its joints become bushings); none when the file has no "Mass".
struct TierodBody {
  BodyParams body;
  std::optional<wishbone::BushingParams> bushing;
};
std::optional<TierodBody> read_tierod_body(const ConfigValue& tierod, const Vec3& chassis_R, const Vec3& upright_R);

// A spindle turning on `carrier` (an upright or an arm) about its own y
// axis, with the axle shaft coupled to it as wishbone::build_spindle_upright
// does (Chrono's convention); the spindle oriented by camber and toe.
wishbone::SideBodies build_spindle_on(System& system, const std::string& name, const Eigen::Isometry3d& X_WR,
                                      const wishbone::CommonParams& p, BodyId carrier, Side s,
                                      BuildSummary& summary);

// Chrono's vehicle joints that may be bushings (ChJoint): a spherical or a
// universal joint (free about the frame's x and y) between bodies A and C,
// or, with bushing data, a 6-DOF bushing in that frame, stiff in the
// directions the joint locks and with the "DOF" values in those it frees.
enum class JointKind { Spherical, Universal };
void add_joint(System& system, const std::string& name, JointKind kind, BodyId a, BodyId c, const Frame& f,
               const std::optional<wishbone::BushingParams>& bushing, BuildSummary& summary);

// Throws ConfigError unless the point is on the left side (y > 0 m): a
// mirrored right side would overlap the left.
void require_left(const NamedPoint& p);

// A tierod from `chassis_R` on `anchor` to `upright_R` on `upright`: a
// distance constraint, or with a body a rod with a spherical joint to the
// upright and a universal joint to the anchor (the anchor's x across the
// rod's y: the rod cannot spin about itself), or bushings in their place,
// as in Chrono's UseTierodBodies.  Returns the rod body when there is one.
std::optional<BodyId> add_tierod(System& system, const std::string& name, BodyId anchor, BodyId upright,
                                 const Eigen::Isometry3d& X_WR, const Vec3& chassis_R, const Vec3& upright_R,
                                 const std::optional<TierodBody>& body, Side s, BuildSummary& summary);

}  // namespace motive::plugins::independent
