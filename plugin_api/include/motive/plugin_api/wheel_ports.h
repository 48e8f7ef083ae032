// Wheel ports and towed units: interfaces a template opts into, beside the
// categories of subsystem.h (which every plugin includes; these are for the
// few that offer or use them).
//
//   - WheelPorts: a vehicle (or trailer) says where its tires go, one port a
//     wheel: two on a single-wheel axle, four on a dual-wheel axle (Chrono's
//     ChAxle with "Wheel Separation").  The run gives each port its own tire.
//   - OffsetWheelTire: a tire that can sit off its body's origin along the
//     spin axis (a dual wheel's inner or outer tire on the spindle).
//   - TrailerSubsystem: a towed unit, category "Trailer".
#pragma once

#include "motive/plugin_api/subsystem.h"

#include <string>
#include <vector>

namespace motive {

struct WheelMount {
  int axle = 0;          // index in the vehicle's axles, front first
  std::string label;     // "0L", "1R", dual "1LI", "1RO": names the wheel's output channels
  BodyId spindle{-1};    // the body the tire acts on (BuildContext::attach_to); -1 before initialize()
  Side side = Side::Left;
  double offset = 0;     // m along the spindle's y axis from its origin (Chrono's ChWheel offset)
};

class WheelPorts {
 public:
  virtual ~WheelPorts() = default;
  // In the order the run gives them tires: axle by axle from the front; on an
  // axle left then right, dual wheels inner left, inner right, outer left,
  // outer right (Chrono's ChAxle order).  `axle` and `label` are known from
  // the file; `spindle` after initialize().
  virtual std::vector<WheelMount> wheel_mounts() const = 0;
};

// A vehicle's wheel ports: its own (WheelPorts) or, for a vehicle without
// them, two single wheels on each child Suspension.
inline std::vector<WheelMount> wheel_mounts_of(const VehicleSubsystem& v) {
  if (const auto* p = dynamic_cast<const WheelPorts*>(&v)) return p->wheel_mounts();
  std::vector<WheelMount> mounts;
  int axle = 0;
  for (int i = 0; i < v.num_children(); ++i) {
    const Subsystem* c = v.child(i);
    if (!c || std::string(c->category()) != SuspensionSubsystem::kCategory) continue;
    const auto* s = static_cast<const SuspensionSubsystem*>(c);
    mounts.push_back({axle, std::to_string(axle) + "L", s->spindle(Side::Left), Side::Left, 0});
    mounts.push_back({axle, std::to_string(axle) + "R", s->spindle(Side::Right), Side::Right, 0});
    ++axle;
  }
  return mounts;
}

class OffsetWheelTire {
 public:
  virtual ~OffsetWheelTire() = default;
  // Before initialize(): the wheel's centre is `offset` m along the body's
  // y axis from its origin.
  virtual void set_wheel_offset(double offset) noexcept = 0;
};

// A towed unit (Chrono's ChWheeledTrailer): its chassis, axles and the
// connector that joins it to the towing vehicle.  The run builds it after
// the towing vehicle with attach_to = chassis = the towing chassis, X_WV =
// the towing vehicle's frame and X_VR = a frame at the towing chassis's rear
// connector with the towing vehicle's axes (Chrono's ChChassisRear::
// Initialize: the trailer's front connector lands there).  Its children,
// chassis and channels are a vehicle's; wheel ports through WheelPorts.
class TrailerSubsystem : public VehicleSubsystem {
 public:
  static constexpr const char* kCategory = "Trailer";
  const char* category() const noexcept override { return kCategory; }

 protected:
  using VehicleSubsystem::VehicleSubsystem;
};

}  // namespace motive
