// Translational spring-damper-actuator between two body points (a coil-over
// or a shock absorber), with optional nonlinear curves and bump/rebound
// stops.  The iteration matrix gets the axial stiffness and damping,
// K = J^T (dF/dl) J and C = J^T (dF/dl') J with J = dl/dq: the geometric term
// (F/l)(I - n n^T) is left out because it makes the matrix indefinite in
// compression; the Newton iterations absorb it.
#include "elements_internal.h"

#include "motive/kernel/line_force.h"

#include <array>
#include <cmath>

namespace motive::detail {

namespace {

class SpringDamper final : public ForceElement, public LineForce {
 public:
  SpringDamper(const SpringDamperSpec& spec, const Vec3& sA, const Vec3& sC, double free_length)
      : ForceElement(spec.name), spec_(spec), nodes_{NodeRef::body(spec.body_A), NodeRef::body(spec.body_C)},
        sA_(sA), sC_(sC), free_length_(free_length) {}

  const char* kind() const override { return "spring-damper"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  bool writes_every_output() const override { return true; }

  // Tension (N) and its derivatives with respect to length and length rate.
  struct Law {
    double force, dF_dl, dF_dv;
  };
  Law law(double l, double v, double t) const {
    const double x = l - free_length_;
    Law r{0, 0, 0};
    if (spec_.stiffness_curve.empty()) {
      r.force += spec_.stiffness * x;
      r.dF_dl += spec_.stiffness;
    } else {
      r.force += spec_.stiffness_curve(x);
      r.dF_dl += spec_.stiffness_curve.slope(x);
    }
    if (spec_.damping_curve.empty()) {
      r.force += spec_.damping * v;
      r.dF_dv += spec_.damping;
    } else {
      r.force += spec_.damping_curve(v);
      r.dF_dv += spec_.damping_curve.slope(v);
    }
    r.force -= spec_.preload;
    if (spec_.min_length && l < *spec_.min_length) {
      r.force += spec_.stop_stiffness * (l - *spec_.min_length);
      r.dF_dl += spec_.stop_stiffness;
    }
    if (spec_.max_length && l > *spec_.max_length) {
      r.force += spec_.stop_stiffness * (l - *spec_.max_length);
      r.dF_dl += spec_.stop_stiffness;
    }
    if (spec_.actuator_force) r.force += spec_.actuator_force->value(t);
    return r;
  }

  void evaluate(const KinematicsView& kin, ForceOutput& out) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 d = C.point_W(sC_) - A.point_W(sA_);
    const double l = d.norm();
    const Vec3 n = l > 0 ? Vec3(d / l) : Vec3::UnitZ();
    // J = dl/d(v_A, w_A, v_C, w_C): n^T times the points' Jacobians,
    // n^T [I, -R [s]x] = [n^T, (s x R^T n)^T] (kinematics.cpp)
    const Vec3 nA = A.R_WB.transpose() * n, nC = C.R_WB.transpose() * n;
    Eigen::Matrix<double, 1, 12> J;
    J << -n.transpose(), -sA_.cross(nA).transpose(), n.transpose(), sC_.cross(nC).transpose();
    // dl/dt = J v, the bodies' angular velocities being in their own frames
    const double v = n.dot(C.v_W - A.v_W) + nC.dot(C.w_B.cross(sC_)) - nA.dot(A.w_B.cross(sA_));
    const Law f = law(l, v, kin.time);
    // tension pulls the points together: Q = -J^T F
    Eigen::Map<Eigen::Matrix<double, 12, 1>> Q(out.force);
    Q = -J.transpose() * f.force;
    // K = J^T J dF/dl and C = J^T J dF/dl', row by row (each row one
    // vectorized scaling of J, where Eigen's lazy outer product is not)
    const double k = std::max(f.dF_dl, 0.0), c = std::max(f.dF_dv, 0.0);
    for (int i = 0; i < 12; ++i) {
      Eigen::Map<Eigen::Matrix<double, 1, 12>>(out.stiffness + 12 * i) = (J[i] * k) * J;
      Eigen::Map<Eigen::Matrix<double, 1, 12>>(out.damping + 12 * i) = (J[i] * c) * J;
    }
  }

  std::array<Vec3, 2> line_points_W(const KinematicsView& kin) const override {
    return {kin.body(nodes_[0]).point_W(sA_), kin.body(nodes_[1]).point_W(sC_)};
  }
  double line_tension(const KinematicsView& kin) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 d = C.point_W(sC_) - A.point_W(sA_);
    const double l = d.norm();
    const Vec3 n = l > 0 ? Vec3(d / l) : Vec3::UnitZ();
    return law(l, n.dot(C.point_velocity_W(sC_) - A.point_velocity_W(sA_)), kin.time).force;
  }

  double potential_energy(const KinematicsView& kin) const override {
    const double l = (kin.body(nodes_[1]).point_W(sC_) - kin.body(nodes_[0]).point_W(sA_)).norm();
    const double x = l - free_length_;
    double e = spec_.stiffness_curve.empty() ? 0.5 * spec_.stiffness * x * x : spec_.stiffness_curve.integral_from_zero(x);
    e -= spec_.preload * x;
    if (spec_.min_length && l < *spec_.min_length) e += 0.5 * spec_.stop_stiffness * std::pow(l - *spec_.min_length, 2);
    if (spec_.max_length && l > *spec_.max_length) e += 0.5 * spec_.stop_stiffness * std::pow(l - *spec_.max_length, 2);
    return e;
  }

 private:
  SpringDamperSpec spec_;
  std::array<NodeRef, 2> nodes_;
  Vec3 sA_, sC_;
  double free_length_;
};

void require(bool ok, const std::string& name, const std::string& what) {
  if (!ok) throw ModelError("spring-damper '" + name + "': " + what);
}

}  // namespace

std::unique_ptr<ForceElement> make_spring_damper(const SpringDamperSpec& spec, const BodyPose& pa,
                                                 const BodyPose& pc) {
  require(spec.point_A_W.allFinite() && spec.point_C_W.allFinite(), spec.name, "attachment points must be finite");
  require(std::isfinite(spec.stiffness) && std::isfinite(spec.damping) && std::isfinite(spec.preload), spec.name,
          "stiffness, damping and preload must be finite");
  require(spec.damping >= 0, spec.name, "damping must be >= 0 N s/m, got " + std::to_string(spec.damping));
  require(spec.stop_stiffness >= 0, spec.name, "stop stiffness must be >= 0 N/m");
  const double length = (spec.point_C_W - spec.point_A_W).norm();
  const double free_length = spec.free_length.value_or(length);
  require(std::isfinite(free_length) && free_length >= 0, spec.name, "free length must be >= 0 m");
  if (spec.min_length && spec.max_length)
    require(*spec.min_length < *spec.max_length, spec.name, "minimum length must be below maximum length");
  return std::make_unique<SpringDamper>(spec, pa.R_WB.transpose() * (spec.point_A_W - pa.p_W),
                                        pc.R_WB.transpose() * (spec.point_C_W - pc.p_W), free_length);
}

}  // namespace motive::detail

namespace motive {
LineForce::~LineForce() = default;  // the key function: one type_info, in the kernel
}  // namespace motive
