// What the solid-axle templates (SolidAxle, and the leaf-spring and rigid
// axles after it) share beyond wishbone_common.h: a body whose inertia the
// file gives as principal moments in axes built from its hardpoints
// (Chrono's SetFromDirectionAxes), the spindle that turns on a carrier (a
// knuckle or the axle itself) with its axle shaft, and the checks of
// left-side points.
//
// Frames as in wishbone_common.h: R the suspension's reference frame (axes
// of the chassis), hardpoints of the left side in R, mirrored (y -> -y) for
// the right; S the spindle, whose y axis is the wheel's spin axis.
#pragma once

#include <string>

#include "wishbone_common.h"

namespace motive::plugins::axle {

// Chrono's "Spindle" object of an axle.  Its moments may be zero about some
// axes: the vehicle adds the wheel's (and the run the tire's) mass and
// inertia to the spindle body, as Chrono's ChWheel::Initialize and
// ChTire::GetAddedMass/Inertia do, so the body integrated is the sum, which
// the kernel requires positive definite at finalize() (Chrono's MTV axles
// give the spindle [0, 1.035, 0]).
inline constexpr motive_param kSpindleParams[] = {
    param::number("Mass", "kg", "mass of the spindle").greater_than(0),
    param::vector3("COM", "m", "spindle centre (wheel centre), left side, in the suspension frame"),
    param::vector3("Inertia", "kg m^2",
                   "principal moments about the centre, spindle axes (y: spin axis); >= 0, the wheel and tire "
                   "added to the spindle must make the sum positive definite")
        .at_least(0),
    param::number("Radius", "m", "for display only").optional(),
    param::number("Width", "m", "for display only").optional(),
};

// Chrono's "Spindle" object: mass, centre (the wheel centre), principal
// moments in spindle axes (each >= 0, see kSpindleParams).
struct SpindleParams {
  double mass = 0;              // kg
  Vec3 p_RSo_R = Vec3::Zero();  // left wheel centre, m
  Vec3 inertia = Vec3::Zero();  // kg m^2, spindle axes (y: spin axis)
};
SpindleParams read_spindle(const ConfigValue& config);

// A body with diagonal inertia (Chrono's SetInertiaXX) in the axes R_RB.
struct DiagBody {
  double mass = 0;              // kg
  Vec3 inertia = Vec3::Zero();  // kg m^2, principal, body axes
};
// "Mass" (> 0) and "Inertia" (each moment > 0) of an object.
DiagBody read_diag_body(const ConfigValue& node);

BodyId add_body(System& system, const std::string& name, const DiagBody& b, const Vec3& position_W, const Mat3& R_WB,
                BuildSummary& summary);

// Axes with z along w and y along v x w's complement: Chrono's
// SetFromDirectionAxes(u, v, w) with v = normalize(v_hint), w = normalize(w),
// u = v x w, where v_hint is normal to w (the callers make it so).
Mat3 direction_axes(const Vec3& v_hint, const Vec3& w);

// Adds the spindle (oriented by camber and toe, R_RS of wishbone_common.h),
// its revolute to `carrier` about the spin axis, the axle shaft and the
// shaft's coupling: the axle's speed is the spindle's absolute spin about
// minus its y axis (Chrono's ChShaftBodyRotation with (0, -1, 0)).
struct SpindleBodies {
  BodyId spindle;
  ShaftId axle;
};
SpindleBodies build_spindle(System& system, const std::string& name, const Eigen::Isometry3d& X_WR,
                            const SpindleParams& p, double camber_rad, double toe_rad, double axle_inertia,
                            BodyId carrier, Side s, BuildSummary& summary);

// Throws unless the build context gives no steering link: for a suspension
// that cannot be steered (Chrono's IsSteerable false), named `what`.
void require_unsteered(const BuildContext& ctx, const std::string& what);

// Throws ConfigError at the point unless it lies on the left (y > 0 m): a
// point on the centre plane would coincide with its mirror image.
void require_left(const wishbone::NamedPoint& p);

}  // namespace motive::plugins::axle
