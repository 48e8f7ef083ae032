// A smooth move of one prescribed input (a rig's post, steering, a load)
// from `from` to `to` over [t0, t0 + duration]: the smoothstep
// 3u^2 - 2u^3, whose velocity is continuous, so the index-3 integrator sees
// no jump; used by the suspension and track rigs.
#pragma once

#include "motive/kernel/table.h"

namespace motive::cli {

struct SmoothMove {
  double from = 0, to = 0, t0 = 0, duration = 1;
  double value(double t) const;
  double rate(double t) const;
  double rate2(double t) const;
  TimeFunction function() const;  // reads this object, which must outlive the System
};

}  // namespace motive::cli
