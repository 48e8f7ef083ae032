// Where a failed run's output stops being trustworthy (issue 17): a run the
// kernel stops (a non-finite state, the kinetic energy limit) has usually
// been running away for a few rows already, and those rows are garbage that
// a plot or a post-processor would take at face value.  `motive run` drops
// them and says where the last good state was.
#pragma once

#include <cstddef>
#include <vector>

namespace motive::cli {

// The index of the last good row of a run whose kinetic energy at its output
// rows was `kinetic_energy` (J), or the last row when nothing ran away.  The
// run-away is the trailing rows from the first row s whose energy and every
// later row's stay above twice the most the run had before s plus
// `energy_floor` (J; cmd_run passes the energy of the whole mass at 1 m/s, so
// that starting from rest is no run-away).  A vehicle's energy cannot double
// from one output row to the next (20 ms at 50 Hz) short of a crash, while a
// diverging integration grows it geometrically, by orders of magnitude over
// the last rows (tests/apps/test_output_hdf5_divergence.cpp).
std::size_t last_good_row(const std::vector<double>& kinetic_energy, double energy_floor);

}  // namespace motive::cli
