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

std::shared_ptr<TrackWheelSubsystem> create_idler_wheel(const ConfigValue& config, const CreateContext& context,
                                                        const std::string& template_context) {
  if (!context.factory) return nullptr;
  std::shared_ptr<Subsystem> w = context.factory->create(config, "Idler Wheel Input File");
  if (!w) throw std::runtime_error("");  // the factory reported why
  if (std::string(w->category()) != TrackWheelSubsystem::kCategory)
    throw ConfigError(require(config, "Idler Wheel Input File").where,
                      "expected a TrackWheel file, got a " + std::string(w->category()) + template_context);
  return std::static_pointer_cast<TrackWheelSubsystem>(w);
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

void build_idler_wheel(TrackWheelSubsystem& wheel, const BuildContext& ctx, BodyId carrier, BuildSummary& summary) {
  BuildContext wc = ctx;
  wc.attach_to = carrier;
  const Status s = wheel.initialize(wc);
  if (!s.ok) throw std::runtime_error(s.message);
  const BuildSummary b = wheel.built();
  summary.bodies += b.bodies, summary.shafts += b.shafts, summary.joints += b.joints, summary.forces += b.forces;
}

double line_force(const System& system, ForceId f, BodyId a, const Vec3& a_B, BodyId c, const Vec3& c_B) {
  const BodyKinematics& A = system.body(a);
  const BodyKinematics& C = system.body(c);
  const Vec3 line = (C.point_W(c_B) - A.point_W(a_B)).normalized();
  const Eigen::VectorXd q = system.force_on_node(f, 1);
  return Vec3(q.segment<3>(0)).dot(line);
}

}  // namespace motive::plugins::tracks
