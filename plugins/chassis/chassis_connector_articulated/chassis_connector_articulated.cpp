// ChassisConnector ChassisConnectorArticulated: the steered articulation
// joint of an articulated vehicle.  A revolute joint about the rear unit's
// vertical axis at its front connector, whose angle a motor imposes from the
// driver's steering: the rear unit turns relative to the front unit by minus
// the input times "Maximum Steering Angle (deg)", so that a positive input
// (left, ISO 8855) yaws the front unit left of the rear one.  Meaning of the
// key and the sign: Chrono::Vehicle ChChassisConnectorArticulated (release 9),
// whose ChLinkMotorRotationAngle turns its first body (the rear chassis)
// relative to its second (the front chassis).
//
// Frames: R the connector frame (origin at the rear unit's front connector,
// axes of the rear unit), placed by the vehicle; A the front unit, C the rear.
#include "motive/plugin_api/plugin_api.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr double kDegree = std::numbers::pi / 180;

constexpr motive_param kParams[] = {
    number("Maximum Steering Angle (deg)", "deg", "articulation angle at full steering input")
        .greater_than(0)
        .less_than(90),
};

// The commanded angle held between synchronize() calls (zero-order hold),
// with the rate of its last change as the velocity-level target, so that a
// steering ramp moves the joint at the ramp's speed.  Its numbers are the
// connector's state outside the kernel (checkpoints).
struct HeldAngle {
  double value = 0, rate = 0, time = 0, interval = 0, set = 0;  // rad, rad/s, s, s, flag

  void update(double t, double v) {
    if (set != 0 && t > time) {
      rate = (v - value) / (t - time);
      interval = t - time;
    }
    value = v, time = t, set = 1;
  }
  // the rate holds for about one update interval, then the angle is held
  double rate_at(double t) const { return t - time <= 1.5 * interval ? rate : 0.0; }
};

class ChassisConnectorArticulated final : public ChassisConnectorSubsystem {
 public:
  static constexpr const char* kTemplate = "ChassisConnectorArticulated";
  static constexpr const char* kMeaning = "steered articulation joint: a motor turns the rear unit about the vertical";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double max_angle = 0;  // rad
  };

  ChassisConnectorArticulated(const ConfigValue& config, const CreateContext&)
      : ChassisConnectorSubsystem(read_string(config, "Name", "articulation")) {
    params_.max_angle = read_number(config, "Maximum Steering Angle (deg)") * kDegree;
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.chassis.index < 0 || ctx.attach_to.index < 0)
        throw std::runtime_error("the vehicle gave no front (chassis) or rear (attach_to) unit");
      if (ctx.chassis.index == ctx.attach_to.index)
        throw std::runtime_error("the front (chassis) and rear (attach_to) units are the same body");
      const Eigen::Isometry3d X_WR = ctx.X_WR();
      Frame f;
      f.origin_W = X_WR.translation();
      f.R_WF = X_WR.linear();
      const HeldAngle* held = &held_;
      TimeFunction angle;
      angle.value = [held](double) { return held->value; };
      angle.rate = [held](double t) { return held->rate_at(t); };
      angle.rate2 = [](double) { return 0.0; };
      // A the front unit, C the rear: the kernel's angle is C's x from A's x
      motor_ = ctx.system.add_rotation_actuator(name_ + "_motor", ctx.chassis, ctx.attach_to, f, angle);
      built_ = true;
    });
  }
  Status synchronize(double time, const DriverInputs& inputs) noexcept override {
    if (!std::isfinite(inputs.steering))
      return Status::error("the steering input is not finite at t = " + std::to_string(time) + " s");
    held_.update(time, -inputs.steering * params_.max_angle);
    return {};
  }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {0, 0, built_ ? 1 : 0, 0}; }

  int num_states() const noexcept override { return 5; }
  void save_state(double* out) const noexcept override {
    out[0] = held_.value, out[1] = held_.rate, out[2] = held_.time, out[3] = held_.interval, out[4] = held_.set;
  }
  void restore_state(const double* in) noexcept override {
    held_.value = in[0], held_.rate = in[1], held_.time = in[2], held_.interval = in[3], held_.set = in[4];
  }

 private:
  Params params_;
  HeldAngle held_;
  ConstraintId motor_{-1};
  bool built_ = false;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_chassis_connector_articulated", "0.1.0",
                       motive::plugins::ChassisConnectorArticulated)
