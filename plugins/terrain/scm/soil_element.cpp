#include "soil_element.h"

namespace motive::plugins::scm {

void SoilElement::set(const BodyKinematics& b, double k, double c) {
  z0_ = b.p_W.z();
  vz0_ = b.v_W.z();
  k_ = k, c_ = c;
}

void SoilElement::evaluate(const KinematicsView& kin, ForceOutput& out) const {
  if (!(k_ > 0) && !(c_ > 0)) return;  // outputs zeroed by the caller
  const BodyKinematics& b = kin.body(nodes_[0]);
  out.force[2] = -(k_ * (b.p_W.z() - z0_) + c_ * (b.v_W.z() - vz0_));
  out.K(2, 2) = k_;
  out.C(2, 2) = c_;
}

}  // namespace motive::plugins::scm
