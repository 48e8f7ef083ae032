// Driver InteractiveDriver: drives with an operator's commands, as the live
// page (`motive run --live`) sends them from the keyboard or a gamepad.  The
// commands come through the driver's command port, the `inputs` argument of
// synchronize() (driver_command.h): the run loop feeds it from its command
// source, and without a connected operator the source holds zero throttle and
// full brake, so the vehicle stands until someone drives it.
//
// A key press is a step in the command (steering -1, 0 or 1); the driver
// turns it into what a person's hands and feet do:
//   - the steering moves away from centre at most at "Steering Rate [1/s]"
//     and back towards it at "Steering Centring Rate [1/s]" (a released
//     wheel returning to centre on its own, faster than it is turned);
//   - throttle, braking and clutch move at their own rates either way;
//   - the gear the command names is passed on as it is (manual
//     transmissions; automatic ones ignore it).
// Chrono::Vehicle's ChInteractiveDriver (release 9/10) has no JSON template;
// it moves each input towards its target as a first-order lag (gains, 1/s)
// and has no self-centring.  Motive's template uses rate limits instead, so a
// held key gives a ramp of known slope (tests/drivers/test_interactive_driver.cpp
// integrates it by hand).
//
//   "Type": "Driver", "Template": "InteractiveDriver",
//   "Steering Rate [1/s]": 1.5, "Steering Centring Rate [1/s]": 3,
//   "Throttle Rate [1/s]": 2, "Braking Rate [1/s]": 4, "Clutch Rate [1/s]": 4
//
// State (save_state / restore_state, so a checkpoint or the live page's
// reset restores it): the shaped steering, throttle, braking, clutch, the
// gear asked for and the time of the last synchronize().
#pragma once

#include <span>

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

class InteractiveDriver final : public DriverSubsystem {
 public:
  static constexpr const char* kTemplate = "InteractiveDriver";
  static constexpr const char* kMeaning =
      "an operator's commands (motive run --live: keyboard, gamepad) through rate limits and self-centring; "
      "zero throttle and full brake while no operator is connected";
  static std::span<const motive_param> parameters();

  struct Params {
    double steering_rate = 1.5;   // 1/s, away from centre
    double centring_rate = 3.0;   // 1/s, towards centre
    double throttle_rate = 2.0;   // 1/s
    double braking_rate = 4.0;    // 1/s
    double clutch_rate = 4.0;     // 1/s
  };

  InteractiveDriver(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext&) noexcept override { return {}; }
  // `command` is the operator's (driver_command.h), ranges as DriverInputs.
  Status synchronize(double time, const DriverInputs& command) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }

  void observe(const VehicleState&) noexcept override {}
  DriverInputs inputs() const noexcept override { return out_; }

  int num_states() const noexcept override { return 6; }
  void save_state(double* out) const noexcept override;
  void restore_state(const double* in) noexcept override;

  const Params& params() const noexcept { return p_; }

 private:
  Params p_;
  DriverInputs out_;
  double last_time_;
};

}  // namespace motive::plugins
