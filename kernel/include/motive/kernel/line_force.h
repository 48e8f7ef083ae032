// Force elements that act along the line between a point on each of two
// bodies (a coil spring, a shock absorber, a linear actuator) can say where
// those points are and what they pull with, so that test rigs and outputs
// can report lengths and forces without knowing the element's law.
#pragma once

#include "motive/kernel/element.h"

#include <array>
#include <optional>

namespace motive {

class LineForce {
 public:
  virtual ~LineForce();
  // The attachment points on the element's first and second body, world, m,
  // at the state `kin`.
  virtual std::array<Vec3, 2> line_points_W(const KinematicsView& kin) const = 0;
  // The force along the line at `kin`, N, positive in tension (pulling the
  // points together).
  virtual double line_tension(const KinematicsView& kin) const = 0;
};

// `f` seen as a LineForce, or nullptr when it acts otherwise.
inline const LineForce* as_line_force(const ForceElement& f) { return dynamic_cast<const LineForce*>(&f); }

}  // namespace motive
