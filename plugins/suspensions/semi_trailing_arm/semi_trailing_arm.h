// Suspension SemiTrailingArm: Chrono::Vehicle's semi-trailing arm
// (ChSemiTrailingArm, release 9/10), read from Chrono's JSON files as they
// are.  Per side:
//   - spindle S, revolute to the trailing arm about S's y axis (the spin
//     axis), turned by "Camber Angle (deg)" (positive: top outward) and "Toe
//     Angle (deg)" (positive: front inward); there is no upright: the arm
//     carries the spindle (upright() is the arm);
//   - trailing arm: revolute to the chassis about the axis "Location
//     Chassis Inner" -> "Outer" (or, with "Bushing Data", a 6-DOF bushing
//     in that frame); its axes: x from the inner to the outer pivot, z
//     normal to the plane of the two pivots and "Location Spindle"
//     (Chrono's (outer - spindle) x (inner - spindle)), principal "Inertia"
//     in them;
//   - spring and shock between the chassis and the arm ("Location Arm"),
//     with Chrono's TSDA laws (wishbone_common.h);
//   - axle shaft coupled to the spindle (Chrono's convention: negative when
//     rolling forward).
// The wheel turns about the pivot axis: its camber and toe over travel
// follow from that axis alone.  The anti-roll bar attaches to the arm
// (Chrono's GetAntirollBody).  Hardpoints and centres of mass are the left
// side's, in the suspension frame R; the right side mirrors them (y -> -y).
#pragma once

#include <span>

#include "../common/independent_common.h"

namespace motive::plugins {

class SemiTrailingArm final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "SemiTrailingArm";
  static constexpr const char* kMeaning = "semi-trailing arm: spindle on an arm pivoting on a skewed axis, spring, shock";
  static std::span<const motive_param> parameters();

  struct Params {
    wishbone::CommonParams carrier;  // spindle, camber, toe, axle (no upright, no hardpoints)
    wishbone::BodyParams arm;        // principal inertia in the arm's axes
    Vec3 pivot_outer = Vec3::Zero(), pivot_inner = Vec3::Zero(), arm_spindle = Vec3::Zero();  // m, left, R
    std::optional<wishbone::BushingParams> bushing;
    wishbone::TsdaParams spring, shock;  // p_other_R: the end on the arm
  };

  SemiTrailingArm(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return arm_[wishbone::index(side)]; }
  BodyId antiroll_body(Side side) const noexcept override { return arm_[wishbone::index(side)]; }
  const Params& params() const noexcept { return params_; }

 private:
  void build_side(const BuildContext& ctx, Side s);

  Params params_;
  BodyId spindle_[2], arm_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
