#include "interactive_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Steering Rate [1/s]", "1/s", "fastest the steering input moves away from centre (full lock: 1)")
        .greater_than(0)
        .optional("1.5"),
    number("Steering Centring Rate [1/s]", "1/s",
           "fastest the steering input returns towards centre, as a released wheel does (self-centring)")
        .greater_than(0)
        .optional("3"),
    number("Throttle Rate [1/s]", "1/s", "fastest the throttle input moves, up or down").greater_than(0).optional("2"),
    number("Braking Rate [1/s]", "1/s", "fastest the braking input moves, up or down").greater_than(0).optional("4"),
    number("Clutch Rate [1/s]", "1/s", "fastest the clutch input moves, up or down").greater_than(0).optional("4"),
};

// value moved towards target by at most rate * dt
double approach(double value, double target, double rate, double dt) {
  return value + std::clamp(target - value, -rate * dt, rate * dt);
}

double finite_or(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

std::span<const motive_param> InteractiveDriver::parameters() { return kParams; }

InteractiveDriver::InteractiveDriver(const ConfigValue& config, const CreateContext&)
    : DriverSubsystem(read_string(config, "Name", "interactive_driver")),
      last_time_(std::numeric_limits<double>::quiet_NaN()) {
  p_.steering_rate = read_number(config, "Steering Rate [1/s]", p_.steering_rate);
  p_.centring_rate = read_number(config, "Steering Centring Rate [1/s]", p_.centring_rate);
  p_.throttle_rate = read_number(config, "Throttle Rate [1/s]", p_.throttle_rate);
  p_.braking_rate = read_number(config, "Braking Rate [1/s]", p_.braking_rate);
  p_.clutch_rate = read_number(config, "Clutch Rate [1/s]", p_.clutch_rate);
  // standing at the start: full brake until the operator releases it
  out_.braking = 1;
}

Status InteractiveDriver::synchronize(double time, const DriverInputs& command) noexcept {
  // the first call (and a time that went back) only takes the time
  const double dt = std::isfinite(last_time_) && time > last_time_ ? time - last_time_ : 0.0;
  last_time_ = time;
  const double target = std::clamp(finite_or(command.steering, 0), -1.0, 1.0);
  const double s = out_.steering;
  if (s != 0 && (target - s) * s < 0) {
    // towards centre: at the centring rate, stopping at centre for this step
    // (the next one turns away from it at the steering rate)
    out_.steering = approach(s, target, p_.centring_rate, dt);
    if (out_.steering * s < 0) out_.steering = 0;
  } else {
    out_.steering = approach(s, target, p_.steering_rate, dt);
  }
  out_.throttle = approach(out_.throttle, std::clamp(finite_or(command.throttle, 0), 0.0, 1.0), p_.throttle_rate, dt);
  out_.braking = approach(out_.braking, std::clamp(finite_or(command.braking, 1), 0.0, 1.0), p_.braking_rate, dt);
  out_.clutch = approach(out_.clutch, std::clamp(finite_or(command.clutch, 0), 0.0, 1.0), p_.clutch_rate, dt);
  if (command.gear != DriverInputs::kKeepGear) out_.gear = command.gear;
  return {};
}

void InteractiveDriver::save_state(double* out) const noexcept {
  out[0] = out_.steering, out[1] = out_.throttle, out[2] = out_.braking, out[3] = out_.clutch;
  out[4] = out_.gear == DriverInputs::kKeepGear ? std::numeric_limits<double>::quiet_NaN() : out_.gear;
  out[5] = last_time_;
}

void InteractiveDriver::restore_state(const double* in) noexcept {
  out_.steering = in[0], out_.throttle = in[1], out_.braking = in[2], out_.clutch = in[3];
  out_.gear = std::isnan(in[4]) ? DriverInputs::kKeepGear : static_cast<int>(in[4]);
  last_time_ = in[5];
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_interactive_driver", "0.1.0", motive::plugins::InteractiveDriver)
