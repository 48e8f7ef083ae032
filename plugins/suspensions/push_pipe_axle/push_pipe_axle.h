// Suspension PushPipeAxle: Chrono::Vehicle's push-pipe solid axle
// (ChPushPipeAxle / PushPipeAxle.cpp, release 9/10): a rigid axle tube whose
// push pipe ends in a spherical joint on the chassis at "Axle
// Tube"/"Location Connector Chassis", held sideways by a Panhard rod
// ("Panhard Rod", spherical at both ends; ball_axle_common.h), a spring and
// a shock per side from the chassis to the tube (Chrono's laws,
// chrono_tsda.h), and per side a spindle at "Spindle"/"COM" turning on the
// tube about its y axis (oriented by "Camber Angle (deg)" and "Toe Angle
// (deg)"), with its axle shaft ("Axle"/"Inertia", Chrono's sign).
// "Portal Offset" only moves Chrono's drawing of the tube: the spindles turn
// at "Spindle"/"COM" whatever it is.
// Not steerable (Chrono's IsSteerable is false): built with a steering link
// it refuses before anything runs.
#pragma once

#include <span>

#include "../common/ball_axle_common.h"

namespace motive::plugins {

class PushPipeAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "PushPipeAxle";
  static constexpr const char* kMeaning =
      "solid axle on a push pipe's ball joint and a Panhard rod, a spring and a shock per side";
  static std::span<const motive_param> parameters();

  using Params = ball_axle::BallAxleParams;

  PushPipeAxle(const ConfigValue& config, const CreateContext& context);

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
