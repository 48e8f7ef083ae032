// Suspension ThreeLinkIRS: Chrono::Vehicle's three-link independent rear
// suspension (ChThreeLinkIRS, release 9/10), read from Chrono's JSON files
// as they are.  Per side:
//   - spindle S, revolute to the trailing arm about S's y axis (the spin
//     axis), turned by "Camber Angle (deg)" (positive: top outward) and "Toe
//     Angle (deg)" (positive: front inward); there is no upright: the arm
//     carries the spindle (upright() is the arm);
//   - trailing arm: spherical joint to the chassis at "Location Chassis";
//   - upper and lower links: each a universal joint to the chassis at
//     "Location Chassis" (frame x along "Universal Joint Axis", z = x cross
//     the vertical, the link first as Chrono initializes it: x turns with
//     the link) and a spherical joint to the arm at "Location Arm"; the two
//     links hold the arm to one degree of freedom;
//   - each joint may instead be a bushing ("Bushing Data Chassis" /
//     "Bushing Data Arm", Chrono's ChJoint): stiff in the directions the
//     joint locks, the "DOF" values in those it frees;
//   - spring and shock between the chassis and the arm ("Location Arm");
//   - axle shaft coupled to the spindle (Chrono's convention: negative when
//     rolling forward).
// Body axes (ChThreeLinkIRS): the arm's x from its spindle point to its
// chassis point, a link's x from its chassis end to its arm end, y = z_R x
// x, z = x cross y; principal "Inertia" in them.  The anti-roll bar attaches
// to the arm.  Hardpoints, centres of mass and directions are the left
// side's, in the suspension frame R; the right side mirrors them (y -> -y).
#pragma once

#include <span>

#include "../common/independent_common.h"

namespace motive::plugins {

class ThreeLinkIRS final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "ThreeLinkIRS";
  static constexpr const char* kMeaning =
      "three-link independent rear suspension: spindle on a trailing arm held by two links, spring, shock";
  static std::span<const motive_param> parameters();

  struct Link {
    wishbone::BodyParams body;                         // principal inertia in the link's axes
    Vec3 chassis = Vec3::Zero(), arm = Vec3::Zero();   // m, left, R
    Vec3 axis = Vec3::UnitX();                         // universal joint axis, unit, left, R
    std::optional<wishbone::BushingParams> bushing_chassis, bushing_arm;
  };
  struct Params {
    wishbone::CommonParams carrier;  // spindle, camber, toe, axle (no upright, no hardpoints)
    wishbone::BodyParams arm;        // principal inertia in the arm's axes
    Vec3 arm_chassis = Vec3::Zero(), arm_spindle = Vec3::Zero();
    std::optional<wishbone::BushingParams> arm_bushing;
    Link upper, lower;
    wishbone::TsdaParams spring, shock;  // p_other_R: the end on the arm
  };

  ThreeLinkIRS(const ConfigValue& config, const CreateContext& context);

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
