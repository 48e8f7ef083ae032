// Suspension SingleWishbone: Chrono::Vehicle's single control arm
// suspension (ChSingleWishbone, release 9/10), read from Chrono's JSON
// files as they are.  Per side:
//   - spindle S, revolute to the upright about S's y axis (the spin axis),
//     turned by "Camber Angle (deg)" (positive: top outward) and "Toe Angle
//     (deg)" (positive: front inward);
//   - upright U (axes of R, "Moments of Inertia" and "Products of
//     Inertia");
//   - control arm: revolute to the chassis at "Location Chassis" about R's
//     x axis (or, with "Bushing Data", a bushing in that frame), revolute to
//     the upright at "Location Upright" about the arm's axis that is R's z
//     at design (the steering axis); its axes: y from the chassis joint to
//     the upright joint, x = y cross z_R, z = x cross y;
//   - tierod: a distance constraint from "Location Chassis" on the steering
//     link (or the chassis) to "Location Upright", or with the tierod's
//     "Mass" a body, spherical to the upright and universal to the anchor
//     (bushings instead with the tierod's "Bushing Data");
//   - shock: one spring-damper between the chassis and the control arm
//     ("Location Arm"), Chrono's TSDA laws (wishbone_common.h);
//   - axle shaft coupled to the spindle (Chrono's convention).
// The wheel swings about the arm's chassis axis: the camber changes with
// the arm's angle.  The anti-roll bar attaches to the control arm.
// "Vehicle-Frame Inertia" (true: the arm's and upright's inertias in R's
// axes, false: in their body axes) is read as DoubleWishbone reads it;
// Chrono's SingleWishbone reader ignores it (the corpus gives false, the
// same thing).  Hardpoints and centres of mass are the left side's, in the
// suspension frame R; the right side mirrors them (y -> -y), inertia
// products included.
#pragma once

#include <span>

#include "../common/independent_common.h"

namespace motive::plugins {

class SingleWishbone final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "SingleWishbone";
  static constexpr const char* kMeaning =
      "single control arm: spindle, upright steering on the arm, tierod, spring-damper on the arm";
  static std::span<const motive_param> parameters();

  struct Params {
    wishbone::CommonParams carrier;  // spindle, upright (R's axes), camber, toe, axle
    bool vehicle_frame_inertia = false;
    wishbone::BodyParams arm;        // inertia in the arm's axes (or R's, with the flag)
    Vec3 arm_chassis = Vec3::Zero(), arm_upright = Vec3::Zero();  // m, left, R
    std::optional<wishbone::BushingParams> arm_bushing;
    Vec3 tierod_chassis = Vec3::Zero(), tierod_upright = Vec3::Zero();
    std::optional<independent::TierodBody> tierod;
    wishbone::TsdaParams shock;  // p_other_R: the end on the arm
  };

  SingleWishbone(const ConfigValue& config, const CreateContext& context);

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
