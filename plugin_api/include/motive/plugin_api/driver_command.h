// The driver's command port: what an operator asks for (the live page's
// keyboard or gamepad, `motive run --live`), which the run loop passes to
// the driver's synchronize(time, inputs) as `inputs` every step.  A driver
// that follows its own law (a path follower, a data table) ignores it; an
// interactive one shapes it into its inputs (rate limits, self-centring).
// The ranges are DriverInputs'; `gear` is the gear asked for, or kKeepGear.
//
// The run loop's command source gives no_operator() while no operator is
// connected (and in a run without --live): zero throttle and full brake,
// so a vehicle left alone stands.
#pragma once

#include "motive/plugin_api/subsystem.h"

namespace motive::driver_command {

inline DriverInputs no_operator() {
  DriverInputs c;
  c.braking = 1;
  return c;
}

}  // namespace motive::driver_command
