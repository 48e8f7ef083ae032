#include "idler_common.h"

#include <cstdio>
#include <stdexcept>

namespace motive::plugins::tracks {

std::string format_vec3(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return b;
}

CarrierParams read_carrier(const ConfigValue& c) {
  CarrierParams p;
  p.mass = read_number(c, "Mass");
  p.com_R = read_vec3(c, "COM");
  p.inertia = read_vec3(c, "Inertia");
  p.wheel_R = read_vec3(c, "Location Wheel");
  p.chassis_R = read_vec3(c, "Location Chassis");
  p.pitch_angle = read_number(c, "Pitch Angle", 0);
  return p;
}

BodyId add_carrier(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, const CarrierParams& p) {
  BodySpec b;
  b.name = name + "_carrier";
  b.mass = p.mass;
  b.inertia_B = p.inertia.asDiagonal();
  b.position_W = X_WR * p.com_R;
  b.orientation_WB = Quat(X_WR.rotation());
  return system.add_body(b);
}

double line_force(const System& system, ForceId f, BodyId a, const Vec3& a_B, BodyId c, const Vec3& c_B) {
  const BodyKinematics& A = system.body(a);
  const BodyKinematics& C = system.body(c);
  const Vec3 line = (C.point_W(c_B) - A.point_W(a_B)).normalized();
  const Eigen::VectorXd q = system.force_on_node(f, 1);
  return Vec3(q.segment<3>(0)).dot(line);
}

}  // namespace motive::plugins::tracks
