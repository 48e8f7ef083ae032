// Suspension DeDionAxle: Chrono::Vehicle's De Dion axle (ChDeDionAxle /
// DeDionAxle.cpp, release 9/10): a rigid axle tube guided by a push bar's
// spherical joint and a Watt linkage (ball_axle_common.h), a spring and a shock
// per side from the chassis to the tube (Chrono's laws, chrono_tsda.h), and
// per side a spindle at "Spindle"/"COM" turning on the tube about its y axis
// (oriented by "Camber Angle (deg)" and "Toe Angle (deg)"), with its axle
// shaft ("Axle"/"Inertia", Chrono's sign).
// The Watt centre link turns at "Left Link to Center" + "Right Link to
// Center" / 2, as Chrono's ChDeDionAxle computes it (not their midpoint, as
// ChToeBarDeDionAxle does): a pivot on the axis along x through that point.
// "Watt Pivot At Midpoint": true (Motive's opt-in) turns it at the midpoint,
// where a Watt linkage's pivot belongs.
// Not steerable (Chrono's IsSteerable is false): built with a steering link
// it refuses before anything runs.
#pragma once

#include <span>

#include "../common/ball_axle_common.h"

namespace motive::plugins {

class DeDionAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "DeDionAxle";
  static constexpr const char* kMeaning =
      "De Dion axle: a tube on a push bar's spherical joint and a Watt linkage, a spring and a shock per side";
  static std::span<const motive_param> parameters();

  using Params = ball_axle::BallAxleParams;

  DeDionAxle(const ConfigValue& config, const CreateContext& context);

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
