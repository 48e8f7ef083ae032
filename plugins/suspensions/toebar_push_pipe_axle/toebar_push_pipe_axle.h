// Suspension ToeBarPushPipeAxle: Chrono::Vehicle's steerable push-pipe
// solid axle with a toe bar (ChToeBarPushPipeAxle / ToeBarPushPipeAxle.cpp,
// release 9/10): the PushPipeAxle's tube, ball joint, Panhard rod, springs
// and shocks, and the toe-bar steering of ball_axle_common.h: knuckles on
// the kingpins ("Knuckle"), the toe bar ("Tierod"), the draglink
// ("Draglink") spherical on the steering link (or the chassis when not
// steered) and universal on the knuckle "Knuckle"/"Location Draglink" names
// (the right one when its y is negative, as Chrono's reader decides).
#pragma once

#include <span>

#include "../common/ball_axle_common.h"

namespace motive::plugins {

class ToeBarPushPipeAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "ToeBarPushPipeAxle";
  static constexpr const char* kMeaning =
      "steerable push-pipe axle with a Panhard rod: knuckles on kingpins, a toe bar, a draglink to one knuckle";
  static std::span<const motive_param> parameters();

  struct Params {
    ball_axle::BallAxleParams axle;
    ball_axle::ToeBarParams toe_bar;
  };
  ToeBarPushPipeAxle(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return knuckle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId antiroll_body(Side) const noexcept override { return tube_; }
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  BodyId tube_, tierod_;
  BodyId spindle_[2], knuckle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
