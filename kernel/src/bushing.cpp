// Linear 6-DOF bushing: force and torque proportional to the displacement and
// small rotation of C's marker relative to A's marker, in A's marker frame,
// with both acting at C's marker point (so the pair is in equilibrium).  The
// rotation is the rotation vector of R_AM^T R_CM.
#include "elements_internal.h"

#include <array>
#include <cmath>

namespace motive::detail {

namespace {

class Bushing final : public ForceElement {
 public:
  Bushing(const BushingSpec& spec, const Vec3& sA, const Mat3& UA, const Vec3& sC, const Mat3& UC)
      : ForceElement(spec.name), nodes_{NodeRef::body(spec.body_A), NodeRef::body(spec.body_C)},
        k_(spec.stiffness), c_(spec.damping), sA_(sA), UA_(UA), sC_(sC), UC_(UC) {}

  const char* kind() const override { return "bushing"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  bool writes_every_output() const override { return true; }

  Vec6 deflection(const BodyKinematics& A, const BodyKinematics& C) const {
    const Mat3 R_AM = A.R_WB * UA_;
    Vec6 x;
    x.head<3>() = R_AM.transpose() * (C.point_W(sC_) - A.point_W(sA_));
    const Eigen::AngleAxisd rel(Mat3(R_AM.transpose() * C.R_WB * UC_));
    x.tail<3>() = rel.axis() * rel.angle();
    return x;
  }

  void evaluate(const KinematicsView& kin, ForceOutput& out) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Mat3 R_AM = A.R_WB * UA_;
    const Vec3 pC = C.point_W(sC_);
    const Vec3 sA_at_C = A.R_WB.transpose() * (pC - A.p_W);  // A's material point under C's marker
    // G = d(deflection)/d(v_A, w_A, v_C, w_C).  Its rows are marker axes m_t
    // (columns of R_AM) times the points' and rotations' Jacobians, written
    // in the bodies' frames, m^T [I, -R [s]x] = [m^T, (s x R^T m)^T]
    // (kinematics.cpp), with R_A^T m_t = UA's column t
    const Mat3 RC_m = C.R_WB.transpose() * R_AM;  // R_C^T m_t, by columns
    using Rows = Eigen::Matrix<double, 6, 12, Eigen::RowMajor>;  // rows contiguous, for the products below
    Rows G = Rows::Zero();
    for (int t = 0; t < 3; ++t) {
      G.block<1, 3>(t, 0) = -R_AM.col(t).transpose();
      G.block<1, 3>(t, 3) = -sA_at_C.cross(UA_.col(t)).transpose();
      G.block<1, 3>(t, 6) = R_AM.col(t).transpose();
      G.block<1, 3>(t, 9) = sC_.cross(RC_m.col(t)).transpose();
      G.block<1, 3>(3 + t, 3) = -UA_.col(t).transpose();
      G.block<1, 3>(3 + t, 9) = RC_m.col(t).transpose();
    }
    Eigen::Matrix<double, 12, 1> v;
    v << A.v_W, A.w_B, C.v_W, C.w_B;
    const Vec6 f = -(k_.cwiseProduct(deflection(A, C)) + c_.cwiseProduct(G * v));
    Eigen::Map<Eigen::Matrix<double, 12, 1>> Q(out.force);
    Q = G.transpose() * f;
    // K = G^T diag(k) G and C = G^T diag(c) G row by row, each row a sum of
    // scaled rows of G (vectorized); the rotation rows of G vanish in the
    // translation columns
    const Rows kG = k_.asDiagonal() * G, cG = c_.asDiagonal() * G;
    for (int i = 0; i < 12; ++i) {
      const int rows = (i % 6) < 3 ? 3 : 6;
      Eigen::Matrix<double, 1, 12> kr = G(0, i) * kG.row(0), cr = G(0, i) * cG.row(0);
      for (int r = 1; r < rows; ++r) {
        kr += G(r, i) * kG.row(r);
        cr += G(r, i) * cG.row(r);
      }
      Eigen::Map<Eigen::Matrix<double, 1, 12>>(out.stiffness + 12 * i) = kr;
      Eigen::Map<Eigen::Matrix<double, 1, 12>>(out.damping + 12 * i) = cr;
    }
  }

  double potential_energy(const KinematicsView& kin) const override {
    const Vec6 x = deflection(kin.body(nodes_[0]), kin.body(nodes_[1]));
    return 0.5 * x.dot(k_.cwiseProduct(x));
  }

 private:
  std::array<NodeRef, 2> nodes_;
  Vec6 k_, c_;
  Vec3 sA_;
  Mat3 UA_;
  Vec3 sC_;
  Mat3 UC_;
};

}  // namespace

std::unique_ptr<ForceElement> make_bushing(const BushingSpec& spec, const BodyPose& pa, const BodyPose& pc) {
  if (!spec.stiffness.allFinite() || !spec.damping.allFinite() || (spec.stiffness.array() < 0).any() ||
      (spec.damping.array() < 0).any())
    throw ModelError("bushing '" + spec.name + "': stiffness and damping must be finite and >= 0");
  return std::make_unique<Bushing>(spec, pa.R_WB.transpose() * (spec.frame.origin_W - pa.p_W),
                                   pa.R_WB.transpose() * spec.frame.R_WF,
                                   pc.R_WB.transpose() * (spec.frame.origin_W - pc.p_W),
                                   pc.R_WB.transpose() * spec.frame.R_WF);
}

}  // namespace motive::detail
