#include "pneumatic_trail.h"

#include <cmath>

namespace motive::plugins::tire_common {

double trail_over_length(const Trail& t, double sy) {
  const double a = std::fabs(sy);
  if (!(t.sy0 > 0) || !(t.syE > t.sy0)) return t.n0_L;
  const double w = t.sy0 / t.syE;
  if (a <= t.sy0) {
    const double s = a / t.sy0;
    return t.n0_L * ((1 - w) * (1 - s) + w * (1 - (3 - 2 * s) * s * s));
  }
  if (a <= t.syE) {
    const double z = (t.syE - a) / (t.syE - t.sy0);
    return -t.n0_L * (1 - w) * (a - t.sy0) / t.sy0 * z * z;
  }
  return 0.0;
}

}  // namespace motive::plugins::tire_common
