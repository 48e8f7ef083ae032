#include "smooth_move.h"

#include <algorithm>

namespace motive::cli {

double SmoothMove::value(double t) const {
  const double u = std::clamp((t - t0) / duration, 0.0, 1.0);
  return from + (to - from) * u * u * (3 - 2 * u);
}

double SmoothMove::rate(double t) const {
  const double u = (t - t0) / duration;
  if (u <= 0 || u >= 1) return 0;
  return (to - from) * 6 * u * (1 - u) / duration;
}

double SmoothMove::rate2(double t) const {
  const double u = (t - t0) / duration;
  if (u <= 0 || u >= 1) return 0;
  return (to - from) * (6 - 12 * u) / (duration * duration);
}

TimeFunction SmoothMove::function() const {
  TimeFunction f;
  f.value = [this](double t) { return value(t); };
  f.rate = [this](double t) { return rate(t); };
  f.rate2 = [this](double t) { return rate2(t); };
  return f;
}

}  // namespace motive::cli
