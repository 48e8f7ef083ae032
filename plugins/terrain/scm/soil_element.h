// The soil's vertical stiffness and damping under one body, as a kernel force
// element, so that the implicit integrator sees them.
//
// The soil loads of a step are computed once, from the state at the step's
// start, and applied as external loads (scm_terrain.cpp); alone they are an
// explicit spring: under a resting HMMWV wheel the elastic stiffness Ke times
// the contact area is about 1e7 N/m on 100 kg, h omega = 0.6 at 2 ms, and
// since the soil cannot pull, the wheels hopped (loads 0 to 30 kN each).  This
// element adds the load's first-order change over the step in the body's
// height, dF_z = -(k dz + c dv_z) with k = sum of dp/dz x cell area of the
// loaded nodes (Ke, or Bekker's slope along the yield) and c = damping x
// area, with its Jacobian; at the step's start it is zero, so the soil's own
// loads are unchanged and the next step starts from them again.  It acts at
// the centre of mass along z only: a point fixed on a rolling wheel would
// move down with the spin though the wheel's shape does not (a first try at
// the centre of pressure lifted a rolling wheel's rut by 4 %), and the
// vertical bounce is the stiff mode.
// (Linearly implicit coupling of an explicitly evaluated load: Hairer &
// Wanner, Solving ODEs II, sec. IV.7, the Rosenbrock idea.)
#pragma once

#include "motive/kernel/element.h"

#include <array>

namespace motive::plugins::scm {

class SoilElement final : public ForceElement {
 public:
  SoilElement(std::string name, BodyId body) : ForceElement(std::move(name)), nodes_{NodeRef::body(body)} {}

  const char* kind() const override { return "SCM soil"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  void evaluate(const KinematicsView& kin, ForceOutput& out) const override;

  // The step's linearization: stiffness k (N/m) and damping c (N s/m) along
  // world z, about the body's state `b` at the step's start.
  void set(const BodyKinematics& b, double k, double c);
  // No soil under the body this step.
  void clear() { k_ = c_ = 0; }

 private:
  std::array<NodeRef, 1> nodes_;
  double z0_ = 0, vz0_ = 0;  // the centre of mass's height and vertical speed at the step's start
  double k_ = 0, c_ = 0;
};

}  // namespace motive::plugins::scm
