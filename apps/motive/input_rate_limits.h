// Rate limits on the driver's inputs, as a real steering system and pedals
// have: each input moves towards the driver's command by at most its rate
// times the step.  A scenario's "Driver Input Rate Limits" sets them (issue
// 17: a step change of steering or braking from any driver must reach the
// vehicle as a ramp when the scenario says so); unlimited by default, so no
// existing result changes.
#pragma once

#include "motive/plugin_api/subsystem.h"

#include <algorithm>
#include <limits>

namespace motive::cli {

struct InputRateLimits {
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  double steering = kNone;  // 1/s, of the [-1, 1] range
  double throttle = kNone;  // 1/s
  double braking = kNone;   // 1/s
  double clutch = kNone;    // 1/s
};

// The inputs applied over a step of `h` s after `last`, towards `wanted`;
// the gear command passes unchanged.
inline DriverInputs limit_rates(const DriverInputs& wanted, const DriverInputs& last, const InputRateLimits& r,
                                double h) {
  const auto towards = [h](double want, double was, double rate) {
    const double max_change = rate * h;
    return std::clamp(want, was - max_change, was + max_change);
  };
  DriverInputs u = wanted;
  u.steering = towards(wanted.steering, last.steering, r.steering);
  u.throttle = towards(wanted.throttle, last.throttle, r.throttle);
  u.braking = towards(wanted.braking, last.braking, r.braking);
  u.clutch = towards(wanted.clutch, last.clutch, r.clutch);
  return u;
}

}  // namespace motive::cli
