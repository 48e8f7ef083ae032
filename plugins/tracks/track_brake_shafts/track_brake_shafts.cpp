// TrackBrake TrackBrakeShafts: Chrono::Vehicle's shafts track brake
// (ChTrackBrakeShafts / TrackBrakeShafts, release 9/10), read from Chrono's
// files as they are ("Maximum Torque", "Shaft Inertia"): a brake shaft of the
// given inertia turning with the chassis, and a friction clutch between it
// and the sprocket's axle whose torque capacity is braking x "Maximum
// Torque".
//
// Both of Chrono's shafts are rigidly tied to their bodies' spins (the brake
// shaft to the chassis, the sprocket axle to the gear), so the clutch acts
// between the chassis and the gear about the spin axis.  Motive builds the
// brake shaft and its coupling to the chassis (System::add_shaft_body_coupling,
// so its inertia adds to the chassis' about the spin axis) and the clutch as
// the kernel's friction lock between the chassis (reaction_body) and the gear
// (attach_to) about the gear's y axis (System::add_rotational_brake, the same
// stick-slip law as a shaft clutch): a braked track holds at rest without
// creep and slips at the capacity otherwise.  Chrono couples the brake shaft
// to the chassis about +y while the sprocket axle turns with the gear about
// -y, so its clutch sees the sum of the two spins and a pitching chassis
// turns a locked sprocket; Motive couples both about -y (the axle sign of
// subsystem.h), so the brake acts on the relative spin only.  The braking
// input is kept in [0, 1], as Chrono's ChShaftsClutch::SetModulation does.
#include <algorithm>
#include <cmath>

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Maximum Torque", "N m", "clutch torque capacity at full braking").greater_than(0),
    number("Shaft Inertia", "kg m^2", "inertia of the brake shaft, which turns with the chassis").greater_than(0),
};

class TrackBrakeShafts final : public TrackBrakeSubsystem {
 public:
  static constexpr const char* kTemplate = "TrackBrakeShafts";
  static constexpr const char* kMeaning =
      "clutch of braking input x maximum torque between a brake shaft on the chassis and the sprocket";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double max_torque = 1;     // N m
    double shaft_inertia = 1;  // kg m^2
  };

  TrackBrakeShafts(const ConfigValue& config, const CreateContext&)
      : TrackBrakeSubsystem(read_string(config, "Name", "track_brake_shafts")) {
    p_.max_torque = read_number(config, "Maximum Torque");
    p_.shaft_inertia = read_number(config, "Shaft Inertia");
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      System& sys = ctx.system;
      if (ctx.attach_to.index <= kGround.index || ctx.attach_to.index >= sys.num_bodies())
        throw std::runtime_error("[TrackBrake TrackBrakeShafts] '" + name_ +
                                 "' needs a sprocket gear (BuildContext::attach_to)");
      BodyId caliper = ctx.reaction_body.index >= 0 ? ctx.reaction_body : ctx.chassis;
      if (caliper.index < 0) caliper = kGround;
      const Vec3 axis_W = sys.body(ctx.attach_to).R_WB.col(1);
      summary_ = {};

      // the brake shaft: the chassis' absolute spin about -y (still on a
      // fixed chassis)
      ShaftSpec shaft;
      shaft.name = name_ + "_shaft";
      shaft.inertia = p_.shaft_inertia;
      shaft.fixed = caliper == kGround || sys.body_fixed(caliper);
      shaft_ = sys.add_shaft(shaft);
      ++summary_.shafts;
      if (!shaft.fixed) {
        sys.add_shaft_body_coupling(name_ + "_shaft_to_chassis", shaft_, caliper, kGround, -axis_W);
        ++summary_.joints;
      }

      // the clutch, open until the first synchronize()
      system_ = &sys;
      clutch_ = sys.add_rotational_brake(name_ + "_clutch", caliper, ctx.attach_to, axis_W, p_.max_torque);
      sys.set_clutch_modulation(clutch_, 0);
      ++summary_.joints;
    });
  }
  Status synchronize(double, const DriverInputs& inputs) noexcept override {
    return guarded([&] {
      if (!system_)
        throw std::runtime_error("[TrackBrake TrackBrakeShafts] '" + name_ + "': synchronize before initialize");
      const double b = std::isfinite(inputs.braking) ? std::clamp(inputs.braking, 0.0, 1.0) : 0.0;
      system_->set_clutch_modulation(clutch_, b);
    });
  }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  // The torque the clutch transmits now (at most braking x maximum).
  double torque() const noexcept override {
    if (!system_) return 0;
    try {
      const std::vector<double> m = system_->multipliers(clutch_);
      return m.empty() ? 0.0 : std::abs(m[0]);
    } catch (...) {
      return 0;
    }
  }

 private:
  Params p_;
  System* system_ = nullptr;  // outlives the brake (plugin_api.h)
  ShaftId shaft_;
  ConstraintId clutch_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_brake_shafts", "0.1.0", motive::plugins::TrackBrakeShafts)
