#include "road_wheel_arm.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace motive::plugins::tracks {

namespace {

std::string fmt(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return b;
}

}  // namespace

std::vector<std::pair<double, double>> read_curve(const ConfigValue& node, const std::string& key,
                                                  const std::string& context) {
  auto t = read_table(node, key);
  bool ok = t.size() >= 2;
  for (std::size_t i = 1; ok && i < t.size(); ++i) ok = t[i].first > t[i - 1].first;
  for (const auto& [x, y] : t) ok = ok && std::isfinite(x) && std::isfinite(y);
  if (!ok)
    throw ConfigError(require(node, key).where, "expected at least two finite [x, y] points with increasing x, got " +
                                                    require(node, key).to_json() + context);
  return t;
}

RoadWheelArmParams read_road_wheel_arm(const ConfigValue& config, bool spring_damping, const std::string& context) {
  RoadWheelArmParams p;
  const ConfigValue& arm = require(config, "Suspension Arm");
  p.arm_mass = read_number(arm, "Mass");
  p.arm_com_R = read_vec3(arm, "COM");
  p.arm_inertia = read_vec3(arm, "Inertia");
  p.pivot_R = read_vec3(arm, "Location Chassis");
  p.arm_wheel_R = read_vec3(arm, "Location Wheel");
  const Vec3 u = p.arm_wheel_R - p.pivot_R;
  if (!(u.norm() > 1e-9))
    throw ConfigError(require(arm, "Location Wheel").where, "coincides with /Suspension Arm/Location Chassis " +
                                                                fmt(p.pivot_R) + " m; the arm needs a length, got " +
                                                                fmt(p.arm_wheel_R) + context);
  if (!(u.cross(Vec3::UnitY()).norm() > 1e-9 * u.norm()))
    throw ConfigError(require(arm, "Location Wheel").where,
                      "lies on the pivot axis (y) through /Suspension Arm/Location Chassis; the arm must reach off "
                      "its axis, got " + fmt(p.arm_wheel_R) + context);

  const ConfigValue& spring = require(config, "Torsional Spring");
  p.free_angle = read_number(spring, "Free Angle");
  if (spring.find("Spring Constant")) {
    p.spring_k = read_number(spring, "Spring Constant");
  } else if (spring.find("Curve Data")) {
    p.spring_curve = read_curve(spring, "Curve Data", context);
  } else {
    throw ConfigError(spring.where, "expected \"Spring Constant\" or \"Curve Data\", got neither" + context);
  }
  if (spring_damping) p.spring_c = read_number(spring, "Damping Coefficient", 0);
  p.preload = read_number(spring, "Preload", 0);
  return p;
}

RoadWheelArm build_road_wheel_arm(const BuildContext& ctx, const std::string& name, const RoadWheelArmParams& p,
                                  const std::string& context, BuildSummary& summary) {
  System& sys = ctx.system;
  if (ctx.attach_to.index < 0 || ctx.attach_to.index >= sys.num_bodies())
    throw std::runtime_error(context.substr(1) + " '" + name +
                             "' needs the chassis to attach to (BuildContext::attach_to)");
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Vec3 y_W = X_WR.rotation().col(1);
  const Vec3 pivot_W = X_WR * p.pivot_R, arm_wheel_W = X_WR * p.arm_wheel_R;
  RoadWheelArm a;
  a.chassis = ctx.attach_to;

  // the arm's axes (ChTranslationalDamperSuspension::Construct)
  const Vec3 u = (arm_wheel_W - pivot_W).normalized();
  const Vec3 w = u.cross(y_W).normalized();
  const Vec3 v = w.cross(u);
  Mat3 R_WA;
  R_WA << u, v, w;
  BodySpec arm;
  arm.name = name + "_arm";
  arm.mass = p.arm_mass;
  arm.inertia_B = p.arm_inertia.asDiagonal();
  arm.position_W = X_WR * p.arm_com_R;
  arm.orientation_WB = Quat(R_WA);
  a.arm = sys.add_body(arm);
  ++summary.bodies;

  a.pivot = frame_from_z_axis(pivot_W, y_W);
  sys.add_revolute(name + "_pivot", a.chassis, a.arm, a.pivot);
  ++summary.joints;

  RotationalSpringDamperSpec spring;
  spring.name = name + "_spring";
  spring.body_A = a.chassis;
  spring.body_C = a.arm;
  spring.frame = a.pivot;
  spring.stiffness = p.spring_k;
  if (!p.spring_curve.empty()) spring.stiffness_curve = Table1D(p.spring_curve, spring.name + " curve");
  spring.damping = p.spring_c;
  spring.free_angle = p.free_angle;
  spring.preload = p.preload;  // the kernel's preload acts on C about +z, as Chrono's on the arm
  a.spring = sys.add_rotational_spring_damper(spring);
  ++summary.forces;

  a.U_A = sys.body(a.chassis).R_WB.transpose() * a.pivot.R_WF;
  a.U_C = sys.body(a.arm).R_WB.transpose() * a.pivot.R_WF;
  // a turn about +y moves the wheel centre (R's origin, r = -pivot from the
  // pivot) by y x r: up when its z is positive
  a.wheel_up_sign = Vec3::UnitY().cross(-p.pivot_R).z() < 0 ? -1.0 : 1.0;
  return a;
}

double RoadWheelArm::angle(const System& system) const {
  const BodyKinematics& A = system.body(chassis);
  const BodyKinematics& C = system.body(arm);
  const Vec3 ax = A.R_WB * U_A.col(0), ay = A.R_WB * U_A.col(1), cx = C.R_WB * U_C.col(0);
  return std::atan2(cx.dot(ay), cx.dot(ax));
}

double RoadWheelArm::torque_on_arm(const System& system, ForceId f) const {
  const BodyKinematics& A = system.body(chassis);
  const BodyKinematics& C = system.body(arm);
  const Eigen::VectorXd q = system.force_on_node(f, 1);
  const Vec3 axis_W = A.R_WB * U_A.col(2);
  return Vec3(q.segment<3>(3)).dot(C.R_WB.transpose() * axis_W);
}

}  // namespace motive::plugins::tracks
