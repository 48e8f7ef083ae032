#include "run_divergence.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motive::cli {

std::size_t last_good_row(const std::vector<double>& kinetic_energy, double energy_floor) {
  const std::size_t n = kinetic_energy.size();
  if (n < 2) return 0;
  // a non-finite energy counts as infinitely large
  auto energy = [&](std::size_t k) {
    const double e = kinetic_energy[k];
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
  };
  // suffix minima: the least energy from row k to the end
  std::vector<double> later(n);
  later[n - 1] = energy(n - 1);
  for (std::size_t k = n - 1; k-- > 0;) later[k] = std::min(energy(k), later[k + 1]);
  double most = energy(0);  // the most before row s
  for (std::size_t s = 1; s < n; ++s) {
    if (later[s] > 2 * most + energy_floor) return s - 1;
    most = std::max(most, energy(s));
  }
  return n - 1;
}

}  // namespace motive::cli
