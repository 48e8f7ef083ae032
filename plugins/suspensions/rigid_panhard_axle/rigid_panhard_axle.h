// Suspension RigidPanhardAxle: Chrono::Vehicle's unsteered solid axle on a
// planar guide with a Panhard rod and an anti-roll bar (ChRigidPanhardAxle /
// RigidPanhardAxle.cpp, release 9/10: same bodies, joints and meaning of
// each key), as in Chrono's G500 rear axle.  The tube, guide, rod, bar,
// springs and shocks are rigid_panhard_common.h's; per side a spindle at
// "Spindle"/"COM" turns on the tube about its y axis, oriented by "Camber
// Angle (deg)" and "Toe Angle (deg)"; axle shafts ("Axle"/"Inertia") with
// Chrono's sign.  Not steerable (Chrono's IsSteerable is false): built with
// a steering link it refuses before anything runs.
//
// On an axle with a "Subchassis Index" the springs' chassis ends sit on the
// subchassis's beam of their side (BuildContext::subchassis_beams), as in
// Chrono.  Differences from Chrono: the display "Radius"/"Width" keys are
// optional.
#pragma once

#include <span>

#include "../common/rigid_panhard_common.h"

namespace motive::plugins {

class RigidPanhardAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "RigidPanhardAxle";
  static constexpr const char* kMeaning =
      "solid axle on a planar guide, a Panhard rod and an anti-roll bar, a spring and a shock per side";
  static std::span<const motive_param> parameters();

  using Params = rigid_panhard::PanhardParams;

  RigidPanhardAxle(const ConfigValue& config, const CreateContext& context);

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
