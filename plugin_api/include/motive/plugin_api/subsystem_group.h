// A vehicle (or trailer) as a group of subsystems in their update order,
// `order_`, each call passed on in that order: synchronize and advance to
// every child, stopping at the first error (named by the child); the
// children's build summaries added up; their states laid end to end (the
// layout of the group's checkpoint); the children listed.  For composite
// templates (WheeledVehicle, WheeledTrailer, TrackedVehicle), which fill
// order_ as they build; one that synchronizes its children with other inputs
// (TrackedVehicle's per-side braking) overrides synchronize().
#pragma once

#include "motive/plugin_api/plugin_api.h"

#include <vector>

namespace motive {

template <class Interface>
class SubsystemGroup : public Interface {
 public:
  using Interface::Interface;

  Status synchronize(double time, const DriverInputs& inputs) noexcept override {
    for (Subsystem* s : order_)
      if (Status st = s->synchronize(time, inputs); !st.ok) return Status::error(s->name() + ": " + st.message);
    return {};
  }
  Status advance(double step) noexcept override {
    for (Subsystem* s : order_)
      if (Status st = s->advance(step); !st.ok) return Status::error(s->name() + ": " + st.message);
    return {};
  }
  BuildSummary built() const noexcept override {
    BuildSummary total;
    for (const Subsystem* s : order_) {
      const BuildSummary b = s->built();
      total.bodies += b.bodies, total.shafts += b.shafts, total.joints += b.joints, total.forces += b.forces;
    }
    return total;
  }
  int num_states() const noexcept override {
    int n = 0;
    for (const Subsystem* s : order_) n += s->num_states();
    return n;
  }
  void save_state(double* out) const noexcept override {
    for (const Subsystem* s : order_) {
      s->save_state(out);
      out += s->num_states();
    }
  }
  void restore_state(const double* in) noexcept override {
    for (Subsystem* s : order_) {
      s->restore_state(in);
      in += s->num_states();
    }
  }
  int num_children() const noexcept override { return static_cast<int>(order_.size()); }
  Subsystem* child(int index) const noexcept override {
    return index >= 0 && index < num_children() ? order_[index] : nullptr;
  }

 protected:
  std::vector<Subsystem*> order_;  // the children in update (and build) order
};

}  // namespace motive
