#include "mass_components.h"

#include <Eigen/Eigenvalues>

#include <cstdio>

namespace motive::plugins {

namespace {

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Chrono's convention: products on the off-diagonal as given.
Mat3 inertia_matrix(const Vec3& moments, const Vec3& products) {
  Mat3 J;
  J << moments.x(), products.x(), products.y(),  //
      products.x(), moments.y(), products.z(),   //
      products.y(), products.z(), moments.z();
  return J;
}

}  // namespace

std::vector<MassComponent> read_mass_components(const ConfigValue& config) {
  std::vector<MassComponent> out;
  for (const ConfigValue& c : require(config, "Components").elements()) {
    const ConfigValue& frame = require(c, "Centroidal Frame");
    MassComponent k;
    k.p_RCi_R = read_vec3(frame, "Location");
    k.q_RCi = read_quat(frame, "Orientation", Quat::Identity());
    k.mass = read_number(c, "Mass");
    k.inertia_Ci = inertia_matrix(read_vec3(c, "Moments of Inertia"), read_vec3(c, "Products of Inertia", Vec3::Zero()));
    k.is_void = read_bool(c, "Void", false);
    out.push_back(k);
  }
  return out;
}

MassProperties combine(const std::vector<MassComponent>& components) {
  MassProperties out;
  Vec3 first_moment = Vec3::Zero();
  for (const MassComponent& c : components) {
    const double sign = c.is_void ? -1 : 1;
    out.mass += sign * c.mass;
    first_moment += sign * c.mass * c.p_RCi_R;
  }
  if (!(out.mass > 0)) return out;
  out.com_R = first_moment / out.mass;
  // parallel axis theorem about the composite centre, each component's
  // inertia first rotated into R axes
  for (const MassComponent& c : components) {
    const double sign = c.is_void ? -1 : 1;
    const Mat3 R = c.q_RCi.toRotationMatrix();
    const Vec3 d = c.p_RCi_R - out.com_R;
    out.inertia_B += sign * (R * c.inertia_Ci * R.transpose() +
                             c.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  }
  return out;
}

void check_rigid_body(const MassProperties& props, const SourceLocation& where) {
  if (!(props.mass > 0))
    throw ConfigError(where, "the components' total mass is " + format(props.mass) +
                                 " kg; expected > 0 (void components are subtracted)");
  const Vec3 p = Eigen::SelfAdjointEigenSolver<Mat3>(props.inertia_B).eigenvalues();  // ascending
  const std::string moments = format(p[0]) + ", " + format(p[1]) + ", " + format(p[2]) + " kg m^2";
  if (!(p[0] > 0))
    throw ConfigError(where, "the combined inertia about the centre of mass is not positive definite "
                             "(principal moments " + moments + ")");
}

BodyId add_chassis_body(System& system, const std::string& name, const MassProperties& props,
                        const Eigen::Isometry3d& X_WR) {
  BodySpec spec;
  spec.name = name;
  spec.mass = props.mass;
  spec.inertia_B = props.inertia_B;
  spec.position_W = X_WR * props.com_R;
  spec.orientation_WB = Quat(X_WR.rotation());
  return system.add_body(spec);
}

}  // namespace motive::plugins
