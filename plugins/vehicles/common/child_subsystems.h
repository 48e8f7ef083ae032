// A vehicle's (or trailer's) subsystems in their update order, as the
// composite passes each call on: synchronize and advance to every child,
// stopping at the first error (named by the child); the children's build
// summaries added up; their states laid end to end, in that order (the
// layout of the composite's checkpoint).  Shared by WheeledVehicle and
// WheeledTrailer.
#pragma once

#include "motive/plugin_api/plugin_api.h"

#include <vector>

namespace motive::plugins::vehicle_common {

inline Status synchronize_all(const std::vector<Subsystem*>& order, double time, const DriverInputs& inputs) {
  for (Subsystem* s : order)
    if (Status st = s->synchronize(time, inputs); !st.ok) return Status::error(s->name() + ": " + st.message);
  return {};
}

inline Status advance_all(const std::vector<Subsystem*>& order, double step) {
  for (Subsystem* s : order)
    if (Status st = s->advance(step); !st.ok) return Status::error(s->name() + ": " + st.message);
  return {};
}

inline BuildSummary total_built(const std::vector<Subsystem*>& order) {
  BuildSummary total;
  for (const Subsystem* s : order) {
    const BuildSummary b = s->built();
    total.bodies += b.bodies, total.shafts += b.shafts, total.joints += b.joints, total.forces += b.forces;
  }
  return total;
}

inline int total_states(const std::vector<Subsystem*>& order) {
  int n = 0;
  for (const Subsystem* s : order) n += s->num_states();
  return n;
}

inline void save_states(const std::vector<Subsystem*>& order, double* out) {
  for (const Subsystem* s : order) {
    s->save_state(out);
    out += s->num_states();
  }
}

inline void restore_states(const std::vector<Subsystem*>& order, const double* in) {
  for (Subsystem* s : order) {
    s->restore_state(in);
    in += s->num_states();
  }
}

}  // namespace motive::plugins::vehicle_common
