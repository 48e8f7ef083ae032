// Suspension SolidThreeLinkAxle: Chrono::Vehicle's unsteered solid axle
// located by a triangular link and two longitudinal links
// (ChSolidThreeLinkAxle / SolidThreeLinkAxle.cpp, release 9/10: same bodies,
// joints and meaning of each key), as in Chrono's MAN, MTV and truck files.
// The tube, triangle, links, springs and shocks are three_link_common.h's;
// per side a spindle at "Spindle"/"COM" turns on the tube itself about its y
// axis, oriented by "Camber Angle (deg)" (positive: top outward) and "Toe
// Angle (deg)" (positive: front inward); axle shafts ("Axle"/"Inertia")
// with Chrono's sign.  Not steerable (Chrono's IsSteerable is false): built
// with a steering link it refuses before anything runs.
//
// Differences from Chrono: a subchassis (Chrono's walking-beam "scbeam" for
// the springs) does not exist in Motive: the springs act on the chassis, as
// in Chrono without one; the display "Radius"/"Width" keys are optional.
#pragma once

#include <span>

#include "../common/three_link_common.h"

namespace motive::plugins {

class SolidThreeLinkAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "SolidThreeLinkAxle";
  static constexpr const char* kMeaning =
      "solid axle on a triangular link and two longitudinal links, a spring and a shock per side";
  static std::span<const motive_param> parameters();

  using Params = three_link::ThreeLinkParams;

  SolidThreeLinkAxle(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  BodyId upright(Side) const noexcept override { return tube_; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId antiroll_body(Side) const noexcept override { return tube_; }
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  BodyId tube_;
  BodyId spindle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
