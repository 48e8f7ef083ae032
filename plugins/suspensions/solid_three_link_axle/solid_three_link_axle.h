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
// On an axle with a "Subchassis Index" (Chrono's MTV walking beam), the
// springs' chassis ends sit on the subchassis's beam of their side
// (BuildContext::subchassis_beams; shocks and links stay on the chassis, as
// in Chrono).  Differences from Chrono: Chrono hangs both sides' springs on
// the left beam (it passes scbeamL twice); Motive puts each on its own
// side's beam, which loads the two beams alike; the display "Radius"/"Width"
// keys are optional; the spindle's moments may be 0 (axle_common.h).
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
