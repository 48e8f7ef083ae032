#include "three_link_common.h"

#include <cstdio>
#include <numbers>

namespace motive::plugins::three_link {

using wishbone::NamedPoint;

ThreeLinkParams read_three_link(const ConfigValue& config) {
  constexpr double kDegree = std::numbers::pi / 180;
  ThreeLinkParams p;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  p.spindle = axle::read_spindle(config);
  const ConfigValue& tube = require(config, "Axle Tube");
  p.tube = axle::read_diag_body(tube);
  p.tube_com_R = read_vec3(tube, "COM");
  p.triangle = axle::read_diag_body(require(config, "Triangular Link"));
  p.link = axle::read_diag_body(require(config, "Longitudinal Link"));
  p.spring = axle::read_chrono_tsda(require(config, "Spring"), "Location Axle", true, false);
  p.shock = axle::read_chrono_tsda(require(config, "Shock"), "Location Axle", false, true);
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");

  const NamedPoint sc = wishbone::point(config, "Spindle", "COM");
  const NamedPoint tc = wishbone::point(config, "Triangular Link", "Location Chassis");
  const NamedPoint ta = wishbone::point(config, "Triangular Link", "Location Axle");
  const NamedPoint lc = wishbone::point(config, "Longitudinal Link", "Location Chassis");
  const NamedPoint la = wishbone::point(config, "Longitudinal Link", "Location Axle");
  wishbone::require_distinct(
      {{la, lc},
       {wishbone::point(config, "Spring", "Location Chassis"), wishbone::point(config, "Spring", "Location Axle")},
       {wishbone::point(config, "Shock", "Location Chassis"), wishbone::point(config, "Shock", "Location Axle")}});
  // the triangle's apex must lie off its pivot axis (R's y through the
  // chassis points' midpoint), or it would not hold the tube fore and aft
  const Vec3 arm = ta.p_R - tc.p_R;
  if (!(std::hypot(arm.x(), arm.z()) > 1e-6)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "lies on the triangular link's pivot axis (along y through /Triangular Link/Location Chassis, "
                  "x %g m, z %g m): the link needs a length",
                  tc.p_R.x(), tc.p_R.z());
    throw ConfigError(ta.where->where, buf);
  }
  for (const NamedPoint* q : {&sc, &la}) axle::require_left(*q);
  p.triangle_chassis_R = tc.p_R, p.triangle_axle_R = ta.p_R;
  p.link_chassis_R = lc.p_R, p.link_axle_R = la.p_R;
  return p;
}

BodyId build_located_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                          const ThreeLinkParams& p, BuildSummary& summary,
                          const std::array<BodyId, 2>& spring_bodies) {
  using wishbone::on_side;
  const Mat3 R_WR = X_WR.rotation();
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * p_R); };
  const BodyId tube = axle::add_body(system, name + "_axleTube", p.tube, W(p.tube_com_R), R_WR, summary);

  // the triangle: pivot at the chassis points' midpoint, apex at the axle
  // points' midpoint (Chrono's averages of left and right)
  const Vec3 apex_R = 0.5 * (p.triangle_axle_R + on_side(p.triangle_axle_R, Side::Right));
  const Vec3 pivot_R = 0.5 * (p.triangle_chassis_R + on_side(p.triangle_chassis_R, Side::Right));
  const BodyId triangle =
      axle::add_body(system, name + "_triangleGuide", p.triangle, W(0.5 * (apex_R + pivot_R)), R_WR, summary);
  system.add_revolute(name + "_revoluteTriangle", triangle, chassis, frame_from_z_axis(W(pivot_R), R_WR.col(1)));
  system.add_spherical(name + "_sphericalTriangle", triangle, tube, wishbone::make_frame(W(apex_R), R_WR));
  summary.joints += 2;

  for (Side s : wishbone::kSides) {
    const std::string sfx = wishbone::suffix(s);
    const Vec3 a_R = on_side(p.link_axle_R, s), c_R = on_side(p.link_chassis_R, s);
    const BodyId link = axle::add_body(system, name + "_linkBody" + sfx, p.link, W(0.5 * (a_R + c_R)), R_WR, summary);
    system.add_spherical(name + "_sphericalLinkToAxle" + sfx, link, tube, wishbone::make_frame(W(a_R), R_WR));
    // universal: z along the link, y normal to it and to R's y
    const Mat3 R_RJ = axle::direction_axes((c_R - a_R).cross(Vec3::UnitY()), c_R - a_R);
    system.add_universal(name + "_universalLinkToChassis" + sfx, link, chassis,
                         wishbone::make_frame(W(c_R), R_WR * R_RJ));
    summary.joints += 2;
    const BodyId spring_body = spring_bodies[wishbone::index(s)].index >= 0 ? spring_bodies[wishbone::index(s)] : chassis;
    for (const auto& [tag, t] : {std::pair{"_spring", &p.spring}, std::pair{"_shock", &p.shock}}) {
      system.add_force_element(axle::make_chrono_tsda(system, name + tag + sfx, t == &p.spring ? spring_body : chassis,
                                                      X_WR * on_side(t->p_chassis_R, s), tube,
                                                      X_WR * on_side(t->p_other_R, s), *t));
      ++summary.forces;
    }
  }
  return tube;
}

}  // namespace motive::plugins::three_link
