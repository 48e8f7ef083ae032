#include "leafspring_common.h"

#include <numbers>

namespace motive::plugins::leafspring {

LeafParams read_leaf(const ConfigValue& config) {
  constexpr double kDegree = std::numbers::pi / 180;
  LeafParams p;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  p.spindle = axle::read_spindle(config);
  axle::require_left(wishbone::point(config, "Spindle", "COM"));
  const ConfigValue& tube = require(config, "Axle Tube");
  p.tube = axle::read_diag_body(tube);
  p.tube_com_R = read_vec3(tube, "COM");
  p.spring = axle::read_chrono_tsda(require(config, "Spring"), "Location Axle", true, false);
  p.shock = axle::read_chrono_tsda(require(config, "Shock"), "Location Axle", false, true);
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");
  return p;
}

BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const LeafParams& p, BuildSummary& summary) {
  const Mat3 R_WR = X_WR.rotation();
  const Vec3 com_W = X_WR * p.tube_com_R;
  const BodyId tube = axle::add_body(system, name + "_axleTube", p.tube, com_W, R_WR, summary);
  system.add_revolute_translational(name + "_axleTubeGuide", tube, com_W, R_WR.col(0), chassis, com_W, R_WR.col(2));
  ++summary.joints;
  return tube;
}

void add_spring_and_shock(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                          BodyId tube, const LeafParams& p, Side s, BuildSummary& summary, BodyId spring_body) {
  for (const auto& [tag, t] : {std::pair{"_spring", &p.spring}, std::pair{"_shock", &p.shock}}) {
    const BodyId top = t == &p.spring && spring_body.index >= 0 ? spring_body : chassis;
    system.add_force_element(axle::make_chrono_tsda(system, name + tag + wishbone::suffix(s), top,
                                                    X_WR * wishbone::on_side(t->p_chassis_R, s), tube,
                                                    X_WR * wishbone::on_side(t->p_other_R, s), *t));
    ++summary.forces;
  }
}

}  // namespace motive::plugins::leafspring
