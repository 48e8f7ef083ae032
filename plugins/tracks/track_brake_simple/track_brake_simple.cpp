// TrackBrake TrackBrakeSimple: Chrono::Vehicle's simple track brake
// (ChTrackBrakeSimple / TrackBrakeSimple, release 9/10), read from Chrono's
// files as they are: a friction torque of braking input x "Maximum Torque"
// opposing the sprocket gear's spin relative to the chassis.
//
// Chrono puts a ChLinkLockBrake on the sprocket's gear-chassis revolute and
// sets its torque to braking x maximum each step.  Motive builds the
// kernel's friction brake (System::add_rotational_brake) between
// BuildContext::reaction_body (the chassis; the chassis port, then ground,
// when the assembly gives none) and the gear (attach_to) about the gear's y
// axis, the sprocket's spin axis (subsystem.h): it locks the relative spin
// while the torque stays within the capacity and slips at the capacity
// otherwise, so a braked track holds the vehicle at rest without creep.
// The braking input is the side's share that the track driveline computed
// (TrackDrivelineSubsystem::brake_inputs), kept in [0, 1]; Chrono passes
// braking + steering unclamped to this brake, up to twice the maximum with
// a BDS driveline at full braking and full steering (see the report).
#include <algorithm>
#include <cmath>

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Maximum Torque", "N m", "brake torque at full braking, between the sprocket gear and the chassis")
        .greater_than(0),
};

class TrackBrakeSimple final : public TrackBrakeSubsystem {
 public:
  static constexpr const char* kTemplate = "TrackBrakeSimple";
  static constexpr const char* kMeaning =
      "friction torque of braking input x maximum torque between the sprocket gear and the chassis";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double max_torque = 1;  // N m
  };

  TrackBrakeSimple(const ConfigValue& config, const CreateContext&)
      : TrackBrakeSubsystem(read_string(config, "Name", "track_brake_simple")) {
    p_.max_torque = read_number(config, "Maximum Torque");
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      System& sys = ctx.system;
      if (ctx.attach_to.index <= kGround.index || ctx.attach_to.index >= sys.num_bodies())
        throw std::runtime_error("[TrackBrake TrackBrakeSimple] '" + name_ +
                                 "' needs a sprocket gear (BuildContext::attach_to)");
      BodyId caliper = ctx.reaction_body.index >= 0 ? ctx.reaction_body : ctx.chassis;
      if (caliper.index < 0) caliper = kGround;
      const Vec3 axis_W = sys.body(ctx.attach_to).R_WB.col(1);
      system_ = &sys;
      brake_ = sys.add_rotational_brake(name_ + "_brake", caliper, ctx.attach_to, axis_W, p_.max_torque);
      sys.set_clutch_modulation(brake_, 0);
      summary_ = {};
      summary_.joints = 1;
    });
  }
  Status synchronize(double, const DriverInputs& inputs) noexcept override {
    return guarded([&] {
      if (!system_)
        throw std::runtime_error("[TrackBrake TrackBrakeSimple] '" + name_ + "': synchronize before initialize");
      const double b = std::isfinite(inputs.braking) ? std::clamp(inputs.braking, 0.0, 1.0) : 0.0;
      system_->set_clutch_modulation(brake_, b);
    });
  }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  // The torque the brake transmits now (braking x maximum when slipping,
  // less when it holds).
  double torque() const noexcept override {
    if (!system_) return 0;
    try {
      const std::vector<double> m = system_->multipliers(brake_);
      return m.empty() ? 0.0 : std::abs(m[0]);
    } catch (...) {
      return 0;
    }
  }

 private:
  Params p_;
  System* system_ = nullptr;  // outlives the brake (plugin_api.h)
  ConstraintId brake_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_brake_simple", "0.1.0", motive::plugins::TrackBrakeSimple)
