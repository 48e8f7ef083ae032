// Rotational spring-damper about an axis between two bodies (a torsion bar,
// an anti-roll bar's joint).  The angle is that of C's marker x axis about
// A's marker z axis, measured from A's marker x axis, so the element is meant
// for bodies already joined by a revolute about that axis.
#include "elements_internal.h"

#include <array>
#include <cmath>

namespace motive::detail {

namespace {

class RotationalSpringDamper final : public ForceElement {
 public:
  RotationalSpringDamper(const RotationalSpringDamperSpec& spec, const Mat3& U_A, const Mat3& U_C)
      : ForceElement(spec.name), spec_(spec), nodes_{NodeRef::body(spec.body_A), NodeRef::body(spec.body_C)},
        U_A_(U_A), U_C_(U_C) {}

  const char* kind() const override { return "rotational spring-damper"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  bool writes_every_output() const override { return true; }

  double angle(const BodyKinematics& A, const BodyKinematics& C) const {
    const Vec3 ax = A.R_WB * U_A_.col(0), ay = A.R_WB * U_A_.col(1), cx = C.R_WB * U_C_.col(0);
    return std::atan2(cx.dot(ay), cx.dot(ax));
  }

  void evaluate(const KinematicsView& kin, ForceOutput& out) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 az_W = A.R_WB * U_A_.col(2);
    // the angle's Jacobian J = d x / d(v_A, w_A, v_C, w_C) = [0, ja, 0, jc]
    const Vec3 ja = -U_A_.col(2), jc = C.R_WB.transpose() * az_W;
    const double x = angle(A, C) - spec_.free_angle;
    const double rate = (C.w_W() - A.w_W()).dot(az_W);
    double torque = -spec_.preload, dT_dx = 0, dT_dv = 0;
    if (spec_.stiffness_curve.empty()) {
      torque += spec_.stiffness * x;
      dT_dx = spec_.stiffness;
    } else {
      torque += spec_.stiffness_curve(x);
      dT_dx = spec_.stiffness_curve.slope(x);
    }
    if (spec_.damping_curve.empty()) {
      torque += spec_.damping * rate;
      dT_dv = spec_.damping;
    } else {
      torque += spec_.damping_curve(rate);
      dT_dv = spec_.damping_curve.slope(rate);
    }
    Eigen::Map<Eigen::Matrix<double, 12, 1>> Q(out.force);
    Q.setZero();
    Q.segment<3>(3) = -ja * torque;
    Q.segment<3>(9) = -jc * torque;
    // K = J^T J dT/dx and C = J^T J dT/dx': only the rotations' blocks are
    // non-zero
    Eigen::Map<Eigen::Matrix<double, 12, 12, Eigen::RowMajor>> K(out.stiffness), Cm(out.damping);
    const Mat3 aa = ja * ja.transpose(), ac = ja * jc.transpose(), ca = jc * ja.transpose(), cc = jc * jc.transpose();
    auto fill = [&](Eigen::Map<Eigen::Matrix<double, 12, 12, Eigen::RowMajor>>& M, double slope) {
      M.setZero();
      M.block<3, 3>(3, 3) = aa * slope;
      M.block<3, 3>(3, 9) = ac * slope;
      M.block<3, 3>(9, 3) = ca * slope;
      M.block<3, 3>(9, 9) = cc * slope;
    };
    fill(K, std::max(dT_dx, 0.0));
    fill(Cm, std::max(dT_dv, 0.0));
  }

  double potential_energy(const KinematicsView& kin) const override {
    const double x = angle(kin.body(nodes_[0]), kin.body(nodes_[1])) - spec_.free_angle;
    const double e = spec_.stiffness_curve.empty() ? 0.5 * spec_.stiffness * x * x : spec_.stiffness_curve.integral_from_zero(x);
    return e - spec_.preload * x;
  }

 private:
  RotationalSpringDamperSpec spec_;
  std::array<NodeRef, 2> nodes_;
  Mat3 U_A_, U_C_;
};

}  // namespace

std::unique_ptr<ForceElement> make_rotational_spring_damper(const RotationalSpringDamperSpec& spec,
                                                            const BodyPose& pa, const BodyPose& pc) {
  if (!std::isfinite(spec.stiffness) || !std::isfinite(spec.damping) || spec.damping < 0)
    throw ModelError("rotational spring-damper '" + spec.name + "': stiffness must be finite and damping >= 0");
  return std::make_unique<RotationalSpringDamper>(spec, pa.R_WB.transpose() * spec.frame.R_WF,
                                                  pc.R_WB.transpose() * spec.frame.R_WF);
}

}  // namespace motive::detail
