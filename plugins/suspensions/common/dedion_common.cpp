#include "dedion_common.h"

namespace motive::plugins::dedion {

DeDionParams read_dedion(const ConfigValue& config, WattPivot pivot) {
  using wishbone::NamedPoint;
  DeDionParams p;
  p.leaf = leafspring::read_leaf(config);
  p.push_bar_chassis_R = read_vec3(require(config, "Axle Tube"), "Location Connector Chassis");
  const ConfigValue& watt = require(config, "Watt Mechanism");
  WattParams& w = p.watt;
  w.center = {wishbone::read_positive(watt, "Center Link Mass"), read_vec3(watt, "Center Link Inertia")};
  w.side = {wishbone::read_positive(watt, "Side Link Mass"), read_vec3(watt, "Side Link Inertia")};
  const NamedPoint lc = wishbone::point(config, "Watt Mechanism", "Location Left Link to Center");
  const NamedPoint rc = wishbone::point(config, "Watt Mechanism", "Location Right Link to Center");
  const NamedPoint lch = wishbone::point(config, "Watt Mechanism", "Location Left Link to Chassis");
  const NamedPoint rch = wishbone::point(config, "Watt Mechanism", "Location Right Link to Chassis");
  // each link needs a length
  wishbone::require_distinct({{lc, lch}, {rc, rch}, {lc, rc}});
  for (const auto& [key, inertia] : {std::pair{"Center Link Inertia", &w.center.inertia},
                                     std::pair{"Side Link Inertia", &w.side.inertia}})
    if (!(inertia->minCoeff() > 0))
      throw ConfigError(require(watt, key).where, "expected three moments of inertia > 0 kg m^2");
  w.left_center_R = lc.p_R, w.right_center_R = rc.p_R, w.left_chassis_R = lch.p_R, w.right_chassis_R = rch.p_R;
  w.pivot_R = pivot == WattPivot::Midpoint ? Vec3(0.5 * (lc.p_R + rc.p_R)) : Vec3(lc.p_R + 0.5 * rc.p_R);
  return p;
}

BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const DeDionParams& p, BuildSummary& summary) {
  const Mat3 R_WR = X_WR.rotation();
  const BodyId tube = axle::add_body(system, name + "_axleTube", p.leaf.tube, X_WR * p.leaf.tube_com_R, R_WR, summary);
  system.add_spherical(name + "_sphereAxleTube", tube, chassis, wishbone::make_frame(X_WR * p.push_bar_chassis_R, R_WR));
  ++summary.joints;
  const WattParams& w = p.watt;
  const Vec3 pivot_W = X_WR * w.pivot_R;
  const BodyId center = axle::add_body(system, name + "_wattCenterBody", w.center, pivot_W, R_WR, summary);
  system.add_revolute(name + "_wattCenterPivot", center, tube, frame_from_z_axis(pivot_W, R_WR.col(0)));
  ++summary.joints;
  for (const auto& [tag, at_center, at_chassis] :
       {std::tuple{"Left", w.left_center_R, w.left_chassis_R}, std::tuple{"Right", w.right_center_R, w.right_chassis_R}}) {
    const Vec3 c_W = X_WR * at_center, ch_W = X_WR * at_chassis;
    const BodyId link =
        axle::add_body(system, name + "_watt" + tag + "Body", w.side, 0.5 * (c_W + ch_W), R_WR, summary);
    system.add_spherical(name + "_watt" + tag + "2CenterSph", link, center, wishbone::make_frame(c_W, R_WR));
    system.add_spherical(name + "_watt" + tag + "2ChassisSph", link, chassis, wishbone::make_frame(ch_W, R_WR));
    summary.joints += 2;
  }
  return tube;
}

}  // namespace motive::plugins::dedion
