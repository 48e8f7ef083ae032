// Joints and prescribed-motion actuators between two rigid bodies, built from
// four primitive equations on markers (points and unit axes fixed in the
// bodies): coincidence of a point component, perpendicularity of two axes
// ("dot-1"), a point offset along an axis ("dot-2"), and a distance.  This is
// the decomposition of E. J. Haug, "Computer Aided Kinematics and Dynamics of
// Mechanical Systems" (1989), ch. 9, in Cartesian coordinates; the Jacobians
// use the body-frame angular velocity, d(R u) = -R [u]x dtheta.
#include "elements_internal.h"

#include <array>
#include <cmath>

namespace motive::detail {

namespace {

struct Marker {
  Vec3 s_B;  // point in body frame
  Mat3 U_B;  // axes in body frame (columns x, y, z)
};

Marker to_body(const BodyPose& pose, const Frame& f) {
  return {pose.R_WB.transpose() * (f.origin_W - pose.p_W), pose.R_WB.transpose() * f.R_WF};
}

enum class Prim { Point, Dot1, Dot2A, Dot2C, Distance, Angle, Displacement, Spin };

struct Equation {
  Prim prim;
  int i = 0, j = 0;    // point component / axis indices
  double offset = 0;   // value of the primitive when the joint is at rest
};

class TwoBodyJoint final : public Constraint {
 public:
  TwoBodyJoint(std::string name, const char* kind, BodyId a, BodyId c, Marker ma, Marker mc,
               std::vector<Equation> eqs, std::optional<TimeFunction> fn = std::nullopt)
      : Constraint(std::move(name)), kind_(kind), nodes_{NodeRef::body(a), NodeRef::body(c)},
        ma_(ma), mc_(mc), eqs_(std::move(eqs)), fn_(std::move(fn)) {}

  const char* kind() const override { return kind_; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  int num_equations() const override { return static_cast<int>(eqs_.size()); }
  bool writes_every_output() const override { return true; }
  Level level(int eq) const override { return eqs_[eq].prim == Prim::Spin ? Level::Velocity : Level::Position; }
  Vec3 marker_point_W(const KinematicsView& kin) const { return kin.body(nodes_[1]).point_W(mc_.s_B); }

  void evaluate(const KinematicsView& kin, ConstraintOutput& out) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 pA = A.point_W(ma_.s_B), pC = C.point_W(mc_.s_B);
    const Vec3 d = pC - pA;
    const auto JpA = point_jacobian(A, ma_.s_B);
    const auto JpC = point_jacobian(C, mc_.s_B);
    auto axis_A = [&](int i) { return Vec3(A.R_WB * ma_.U_B.col(i)); };
    auto axis_C = [&](int j) { return Vec3(C.R_WB * mc_.U_B.col(j)); };
    for (int r = 0; r < num_equations(); ++r) {
      const Equation& e = eqs_[r];
      Eigen::Map<Eigen::Matrix<double, 1, 12>> row(out.jacobian + r * out.cols);
      double value = 0, rhs = 0;
      switch (e.prim) {
        case Prim::Point:
          value = d[e.i];
          row.head<6>() = -JpA.row(e.i);
          row.tail<6>() = JpC.row(e.i);
          break;
        case Prim::Dot1: {
          const Vec3 a = axis_A(e.i), c = axis_C(e.j);
          value = a.dot(c);
          row.head<6>() = c.transpose() * direction_jacobian(A, ma_.U_B.col(e.i));
          row.tail<6>() = a.transpose() * direction_jacobian(C, mc_.U_B.col(e.j));
          break;
        }
        case Prim::Dot2A:
        case Prim::Displacement: {
          const Vec3 a = axis_A(e.i);
          value = d.dot(a);
          row.head<6>() = -a.transpose() * JpA + d.transpose() * direction_jacobian(A, ma_.U_B.col(e.i));
          row.tail<6>() = a.transpose() * JpC;
          if (e.prim == Prim::Displacement) {
            value -= fn_->value(kin.time);
            rhs = fn_->rate(kin.time);
          }
          break;
        }
        case Prim::Dot2C: {
          const Vec3 c = axis_C(e.j);
          value = d.dot(c);
          row.head<6>() = -c.transpose() * JpA;
          row.tail<6>() = c.transpose() * JpC + d.transpose() * direction_jacobian(C, mc_.U_B.col(e.j));
          break;
        }
        case Prim::Distance: {
          const double l = d.norm();
          const Vec3 n = l > 0 ? Vec3(d / l) : Vec3::UnitX();
          value = l;
          row.head<6>() = -n.transpose() * JpA;
          row.tail<6>() = n.transpose() * JpC;
          break;
        }
        case Prim::Angle: {
          // C's x axis at angle f(t) from A's x about A's z:  c_x . (cos f a_y - sin f a_x) = 0
          const double f = fn_->value(kin.time), fdot = fn_->rate(kin.time);
          const Vec3 ax = axis_A(0), ay = axis_A(1), cx = axis_C(0);
          const Vec3 target = std::cos(f) * ay - std::sin(f) * ax;
          value = cx.dot(target);
          row.head<6>() = cx.transpose() * (std::cos(f) * direction_jacobian(A, ma_.U_B.col(1)) -
                                            std::sin(f) * direction_jacobian(A, ma_.U_B.col(0)));
          row.tail<6>() = target.transpose() * direction_jacobian(C, mc_.U_B.col(0));
          rhs = -cx.dot(-std::sin(f) * ay - std::cos(f) * ax) * fdot;
          break;
        }
        case Prim::Spin: {
          // (w_C - w_A) . a_z = w(t), angular velocities in world
          const Vec3 az = axis_A(2);
          row.head<3>().setZero();
          row.segment<3>(3) = -ma_.U_B.col(2).transpose();
          row.segment<3>(6).setZero();
          row.tail<3>() = (C.R_WB.transpose() * az).transpose();
          rhs = fn_->value(kin.time);
          break;
        }
      }
      out.value[r] = value - e.offset;
      out.rhs[r] = rhs;
    }
  }

 private:
  const char* kind_;
  std::array<NodeRef, 2> nodes_;
  Marker ma_, mc_;
  std::vector<Equation> eqs_;
  std::optional<TimeFunction> fn_;
};

std::vector<Equation> point_equations() {
  return {{Prim::Point, 0}, {Prim::Point, 1}, {Prim::Point, 2}};
}

// the relative rotation is about the common z axis only
void append_revolute_axes(std::vector<Equation>& eqs) {
  eqs.push_back({Prim::Dot1, 0, 2});
  eqs.push_back({Prim::Dot1, 1, 2});
}

}  // namespace

std::unique_ptr<Constraint> make_joint(JointType type, const std::string& name, BodyId a, const BodyPose& pa,
                                       BodyId c, const BodyPose& pc, const JointFrames& f) {
  const Marker ma = to_body(pa, f.on_A), mc = to_body(pc, f.on_C);
  std::vector<Equation> eqs;
  const char* kind = "";
  switch (type) {
    case JointType::Lock:
      kind = "lock";
      eqs = point_equations();
      append_revolute_axes(eqs);
      eqs.push_back({Prim::Dot1, 0, 1});
      break;
    case JointType::Spherical:
      kind = "spherical";
      eqs = point_equations();
      break;
    case JointType::Revolute:
      kind = "revolute";
      eqs = point_equations();
      append_revolute_axes(eqs);
      break;
    case JointType::Prismatic:
      kind = "prismatic";
      eqs = {{Prim::Dot2A, 0}, {Prim::Dot2A, 1}};
      append_revolute_axes(eqs);
      eqs.push_back({Prim::Dot1, 0, 1});
      break;
    case JointType::Cylindrical:
      kind = "cylindrical";
      eqs = {{Prim::Dot2A, 0}, {Prim::Dot2A, 1}};
      append_revolute_axes(eqs);
      break;
    case JointType::Universal:
      kind = "universal";
      eqs = point_equations();
      eqs.push_back({Prim::Dot1, 0, 1});
      break;
    case JointType::PointOnPlane:
      kind = "point-on-plane";
      eqs = {{Prim::Dot2A, 2}};
      break;
  }
  return std::make_unique<TwoBodyJoint>(name, kind, a, c, ma, mc, std::move(eqs));
}

std::unique_ptr<Constraint> make_distance(const std::string& name, BodyId a, const BodyPose& pa,
                                          const Vec3& point_A_W, BodyId c, const BodyPose& pc,
                                          const Vec3& point_C_W, double distance) {
  Frame fa, fc;
  fa.origin_W = point_A_W;
  fc.origin_W = point_C_W;
  std::vector<Equation> eqs{{Prim::Distance, 0, 0, distance}};
  return std::make_unique<TwoBodyJoint>(name, "distance", a, c, to_body(pa, fa), to_body(pc, fc), std::move(eqs));
}

std::unique_ptr<Constraint> make_revolute_spherical(const std::string& name, BodyId a, const BodyPose& pa,
                                                    const Vec3& point_A_W, const Vec3& axis_A_W, BodyId c,
                                                    const BodyPose& pc, const Vec3& point_C_W) {
  Frame fa = frame_from_z_axis(point_A_W, axis_A_W);
  Frame fc;
  fc.origin_W = point_C_W;
  const double length = (point_C_W - point_A_W).norm();
  std::vector<Equation> eqs{{Prim::Dot2A, 2}, {Prim::Distance, 0, 0, length}};
  return std::make_unique<TwoBodyJoint>(name, "revolute-spherical", a, c, to_body(pa, fa), to_body(pc, fc),
                                        std::move(eqs));
}

std::unique_ptr<Constraint> make_revolute_translational(const std::string& name, BodyId a, const BodyPose& pa,
                                                        const Vec3& point_A_W, const Vec3& axis_A_W, BodyId c,
                                                        const BodyPose& pc, const Vec3& point_C_W,
                                                        const Vec3& slide_C_W) {
  const Vec3 z = axis_A_W.normalized(), x = slide_C_W.normalized();
  if (std::abs(z.dot(x)) > 1e-9)
    throw ModelError("revolute-translational joint '" + name + "': the slide direction must be perpendicular to the revolute axis");
  Frame fa = frame_from_z_axis(point_A_W, z);
  Frame fc;
  fc.origin_W = point_C_W;
  fc.R_WF.col(0) = x;
  fc.R_WF.col(1) = z.cross(x);
  fc.R_WF.col(2) = z;
  const Vec3 d = point_C_W - point_A_W;
  // C's orientation follows A's rotation about z; the slide line keeps its
  // height along the axis and its distance from it
  std::vector<Equation> eqs{{Prim::Dot2A, 2, 0, d.dot(z)}, {Prim::Dot2C, 0, 1, d.dot(fc.y_W())}};
  eqs.push_back({Prim::Dot1, 2, 0});
  eqs.push_back({Prim::Dot1, 2, 1});
  return std::make_unique<TwoBodyJoint>(name, "revolute-translational", a, c, to_body(pa, fa), to_body(pc, fc),
                                        std::move(eqs));
}

std::unique_ptr<Constraint> make_actuator(ActuatorType type, const std::string& name, BodyId a, const BodyPose& pa,
                                          BodyId c, const BodyPose& pc, const Frame& f, TimeFunction fn) {
  const Marker ma = to_body(pa, f), mc = to_body(pc, f);
  std::vector<Equation> eqs;
  const char* kind = "";
  switch (type) {
    case ActuatorType::RotationAngle:
      kind = "rotation actuator";
      eqs = point_equations();
      append_revolute_axes(eqs);
      eqs.push_back({Prim::Angle});
      break;
    case ActuatorType::RotationSpeed:
      kind = "rotation speed actuator";
      eqs = point_equations();
      append_revolute_axes(eqs);
      eqs.push_back({Prim::Spin});
      break;
    case ActuatorType::LinearDisplacement:
      kind = "linear actuator";
      eqs = {{Prim::Dot2A, 0}, {Prim::Dot2A, 1}};
      append_revolute_axes(eqs);
      eqs.push_back({Prim::Dot1, 0, 1});
      eqs.push_back({Prim::Displacement, 2});
      break;
  }
  return std::make_unique<TwoBodyJoint>(name, kind, a, c, ma, mc, std::move(eqs), std::move(fn));
}

Vec3 reaction_point_W(const Constraint& c, const KinematicsView& kin) {
  if (auto* j = dynamic_cast<const TwoBodyJoint*>(&c)) return j->marker_point_W(kin);
  const auto nodes = c.nodes();
  for (auto it = nodes.rbegin(); it != nodes.rend(); ++it)
    if (it->kind == NodeRef::Kind::Body) return kin.body(*it).p_W;
  return Vec3::Zero();
}

}  // namespace motive::detail
