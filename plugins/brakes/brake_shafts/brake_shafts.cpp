// Brake BrakeShafts: Chrono::Vehicle's shafts brake, read from Chrono's files
// as they are ("Maximum Torque", "Shaft Inertia"; Chrono::Vehicle
// ChBrakeShafts / BrakeShafts, release 9/10): a brake shaft of the given
// inertia turning with the body the caliper sits on, and a friction clutch
// between it and the spindle's spin whose torque capacity is braking input x
// "Maximum Torque".
//
// Chrono builds the brake shaft, couples it to the caliper's body about the
// spin axis (a shaft-body rotation with direction -y) and puts a shafts clutch
// between it and the suspension's axle shaft, itself coupled to the spindle
// about -y.  Both shafts are rigidly tied to their bodies' spins, so the
// clutch acts between the caliper and the spindle about the spin axis.  Motive
// builds the same: the brake shaft and its coupling to the caliper (the
// kernel's shaft-body coupling, System::add_shaft_body_coupling), and the
// clutch as the kernel's friction lock between the caliper and the spindle
// (System::add_rotational_brake, the same stick-slip law as a shaft clutch),
// so that a spindle without an axle shaft (a suspension whose axle is not
// driven, SuspensionSubsystem::axle index -1) is braked the same way and no
// massless shaft is needed on the spindle.  The lock holds the wheel at rest
// without creep while the torque stays within the capacity and slips at the
// capacity otherwise.
#include <algorithm>
#include <cmath>

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Maximum Torque", "N m", "clutch torque capacity at full braking").greater_than(0),
    number("Shaft Inertia", "kg m^2", "inertia of the brake shaft, which turns with the caliper's body")
        .greater_than(0),
};

class BrakeShafts final : public BrakeSubsystem {
 public:
  static constexpr const char* kTemplate = "BrakeShafts";
  static constexpr const char* kMeaning =
      "clutch of braking input x maximum torque between a brake shaft on the caliper's body and the spindle";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double max_torque = 1;     // N m
    double shaft_inertia = 1;  // kg m^2
  };

  BrakeShafts(const ConfigValue& config, const CreateContext&)
      : BrakeSubsystem(read_string(config, "Name", "brake_shafts")) {
    p_.max_torque = read_number(config, "Maximum Torque");
    p_.shaft_inertia = read_number(config, "Shaft Inertia");
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      System& sys = ctx.system;
      if (ctx.attach_to.index <= kGround.index || ctx.attach_to.index >= sys.num_bodies())
        throw std::runtime_error("[Brake BrakeShafts] '" + name_ + "' needs a spindle (BuildContext::attach_to)");
      // the caliper's body: the upright, else the chassis, else the ground
      // (Chrono: the suspension's brake body, else the chassis)
      BodyId caliper = ctx.reaction_body.index >= 0 ? ctx.reaction_body : ctx.chassis;
      if (caliper.index < 0) caliper = kGround;
      const Vec3 axis_W = sys.body(ctx.attach_to).R_WB.col(1);
      summary_ = {};

      // the brake shaft: its speed is the caliper's absolute spin about -y
      // (Chrono's direction (0, -1, 0)); on a fixed caliper it stands still
      ShaftSpec shaft;
      shaft.name = name_ + "_shaft";
      shaft.inertia = p_.shaft_inertia;
      shaft.fixed = caliper == kGround;
      shaft_ = sys.add_shaft(shaft);
      ++summary_.shafts;
      if (caliper != kGround) {
        sys.add_shaft_body_coupling(name_ + "_shaft_to_caliper", shaft_, caliper, kGround, -axis_W);
        ++summary_.joints;
      }

      // the clutch, opened until the first synchronize()
      system_ = &sys;
      clutch_ = sys.add_rotational_brake(name_ + "_clutch", caliper, ctx.attach_to, axis_W, p_.max_torque);
      sys.set_clutch_modulation(clutch_, 0);
      ++summary_.joints;
    });
  }
  Status synchronize(double, const DriverInputs& inputs) noexcept override {
    return guarded([&] {
      if (!system_) throw std::runtime_error("[Brake BrakeShafts] '" + name_ + "': synchronize before initialize");
      // Chrono passes the braking input to the clutch's modulation as it is;
      // Motive keeps it in [0, 1] (a NaN input brakes nothing)
      const double b = std::isfinite(inputs.braking) ? std::clamp(inputs.braking, 0.0, 1.0) : 0.0;
      system_->set_clutch_modulation(clutch_, b);
    });
  }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  // The torque the clutch transmits now (at most braking x maximum torque;
  // less when it holds).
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

MOTIVE_REGISTER_PLUGIN("motive_brake_shafts", "0.1.0", motive::plugins::BrakeShafts)
