// The form of a subsystem's own state (Subsystem::num_states/save_state/
// restore_state) whose size changes over a run, such as deformable soil's
// touched nodes: its block starts with kGrowingStateMark and then its own
// length (these two values included), so that whoever restores it (`motive
// run --restart`) can check a saved block against the buffer before
// restore_state reads it, though the fresh subsystem's num_states() is
// smaller.  A fixed-size state never starts with the mark.
#pragma once

#include <cstddef>

namespace motive {

// -0x1.d07a5eb1c0a7fp+1021: a finite value no physical state takes.
inline constexpr double kGrowingStateMark = -0x1.d07a5eb1c0a7fp+1021;

// Whether `state[0, n)` is in the growing form and whole.
inline bool is_growing_state(const double* state, std::size_t n) noexcept {
  return n >= 2 && state[0] == kGrowingStateMark && state[1] == static_cast<double>(n);
}

}  // namespace motive
