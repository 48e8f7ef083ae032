// Suspension MacPhersonStrut: Chrono::Vehicle's MacPherson strut
// (ChMacPhersonStrut, release 9/10), read from Chrono's JSON files as they
// are.  Per side:
//   - spindle S, revolute to the upright about S's y axis (the spin axis),
//     turned by "Camber Angle (deg)" (positive: top outward) and "Toe Angle
//     (deg)" (positive: front inward);
//   - upright U (axes of R, principal "Inertia" in them);
//   - strut: a body at the middle of the spring's two ends (axes of R),
//     universal joint to the chassis at "Spring"/"Location Chassis" and
//     cylindrical joint to the upright at "Spring"/"Location Upright", both
//     with z along the strut (upright end -> chassis end) and y normal to
//     the plane of the strut and "Control Arm"/"Location Chassis Back": the
//     upright slides along and turns about the strut, the strut swings on
//     the chassis but does not spin about itself;
//   - control arm (the lower arm): revolute to the chassis about the axis
//     "Location Chassis Back" -> "Front" (or, with "Bushing Data", a 6-DOF
//     bushing in that frame), spherical to the upright at "Location
//     Upright"; its axes as a double wishbone arm's (x back to front, z
//     normal to the plane of its three points), principal "Inertia" in them;
//   - tierod: a distance constraint from "Location Chassis" on the steering
//     link (or the chassis) to "Location Upright" on the upright, or with
//     the tierod's "Mass" a body, spherical to the upright and universal to
//     the steering link (bushings instead with the tierod's "Bushing Data");
//   - spring and shock between the chassis and the upright (their
//     "Location Upright"), with Chrono's TSDA laws (wishbone_common.h);
//   - axle shaft coupled to the spindle as in every suspension of this
//     library (Chrono's convention: negative when rolling forward).
// The anti-roll bar attaches to the control arm (Chrono's GetAntirollBody).
// Hardpoints and centres of mass are the left side's, in the suspension
// frame R; the right side mirrors them (y -> -y).
#pragma once

#include <span>

#include "../common/independent_common.h"

namespace motive::plugins {

class MacPhersonStrut final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "MacPhersonStrut";
  static constexpr const char* kMeaning =
      "MacPherson strut: spindle, upright sliding on a strut, lower control arm, tierod, spring, shock";
  static std::span<const motive_param> parameters();

  struct Params {
    wishbone::CommonParams carrier;  // spindle, upright, camber, toe, axle (no hardpoints)
    wishbone::BodyParams arm;        // principal inertia in the arm's axes
    Vec3 arm_front = Vec3::Zero(), arm_back = Vec3::Zero(), arm_upright = Vec3::Zero();  // m, left, R
    std::optional<wishbone::BushingParams> arm_bushing;
    double strut_mass = 0;           // kg
    Mat3 strut_inertia = Mat3::Zero();  // kg m^2, principal, R's axes
    Vec3 tierod_chassis = Vec3::Zero(), tierod_upright = Vec3::Zero();
    std::optional<independent::TierodBody> tierod;  // a body when the file gives its mass
    wishbone::TsdaParams spring, shock;          // p_other_R: the end on the upright
  };

  MacPhersonStrut(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return upright_[wishbone::index(side)]; }
  BodyId antiroll_body(Side side) const noexcept override { return arm_[wishbone::index(side)]; }
  const Params& params() const noexcept { return params_; }

 private:
  void build_side(const BuildContext& ctx, Side s);

  Params params_;
  BodyId spindle_[2], upright_[2], arm_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
