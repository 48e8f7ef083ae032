#include "toebar_steering.h"

namespace motive::plugins::toebar {

Params read(const ConfigValue& config) {
  using wishbone::NamedPoint;
  Params p;
  const ConfigValue& knuckle = require(config, "Knuckle");
  p.knuckle = axle::read_diag_body(knuckle);
  p.knuckle_com_R = read_vec3(knuckle, "COM");
  p.tierod = axle::read_diag_body(require(config, "Tierod"));
  p.draglink = axle::read_diag_body(require(config, "Draglink"));
  const NamedPoint kl = wishbone::point(config, "Knuckle", "Location Lower");
  const NamedPoint ku = wishbone::point(config, "Knuckle", "Location Upper");
  const NamedPoint kd = wishbone::point(config, "Knuckle", "Location Draglink");
  const NamedPoint tk = wishbone::point(config, "Tierod", "Location Knuckle");
  const NamedPoint dc = wishbone::point(config, "Draglink", "Location Chassis");
  // the kingpin and the draglink need lengths; the toe bar's ends must be
  // apart (off the centre plane)
  wishbone::require_distinct({{ku, kl}, {kd, dc}});
  for (const NamedPoint* q : {&kl, &ku, &tk}) axle::require_left(*q);
  p.kingpin_lower_R = kl.p_R, p.kingpin_upper_R = ku.p_R, p.knuckle_draglink_R = kd.p_R;
  p.tierod_knuckle_R = tk.p_R, p.draglink_chassis_R = dc.p_R;
  // a draglink point right of the centre plane is on the right knuckle
  // (Chrono's ToeBar readers; the UAZ469's front axle is such a file)
  p.right_knuckle_steers = kd.p_R.y() < 0;
  return p;
}

SideBodies build(System& system, const std::string& name, const BuildContext& ctx, BodyId tube, const Params& p,
                 const axle::SpindleParams& spindle, double camber_rad, double toe_rad, double axle_inertia,
                 BuildSummary& summary) {
  SideBodies out;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const Vec3 tk_L = X_WR * p.tierod_knuckle_R, tk_R = X_WR * wishbone::on_side(p.tierod_knuckle_R, Side::Right);
  const BodyId tierod = axle::add_body(system, name + "_tierodBody", p.tierod, 0.5 * (tk_L + tk_R), R_WR, summary);
  for (Side s : wishbone::kSides) {
    const int i = wishbone::index(s);
    const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * wishbone::on_side(p_R, s)); };
    // knuckle on the kingpin, spindle on the knuckle
    const Mat3 R_WK = p.knuckle_axes_of_chassis ? R_WR : Mat3(R_WR * wishbone::R_RS(camber_rad, toe_rad, s));
    out.knuckle[i] = axle::add_body(system, name + "_knuckle" + wishbone::suffix(s), p.knuckle, W(p.knuckle_com_R),
                                    R_WK, summary);
    const Vec3 ku_W = W(p.kingpin_upper_R), kl_W = W(p.kingpin_lower_R);
    system.add_revolute(name + "_revoluteKingpin" + wishbone::suffix(s), tube, out.knuckle[i],
                        frame_from_z_axis(0.5 * (ku_W + kl_W), kl_W - ku_W));
    ++summary.joints;
    const axle::SpindleBodies sb =
        axle::build_spindle(system, name, X_WR, spindle, camber_rad, toe_rad, axle_inertia, out.knuckle[i], s, summary);
    out.spindle[i] = sb.spindle;
    out.axle[i] = sb.axle;
    // toe bar: spherical on the left knuckle, universal on the right one
    if (s == Side::Left) {
      system.add_spherical(name + "_sphericalTierod_L", tierod, out.knuckle[i], wishbone::make_frame(tk_L, R_WR));
    } else {
      Mat3 R_RX;  // Chrono's chassis rotation times a quarter turn about x
      R_RX << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
      system.add_universal(name + "_universalTierod_R", tierod, out.knuckle[i], wishbone::make_frame(tk_R, R_WR * R_RX));
    }
    ++summary.joints;
  }
  // draglink: from the steering link to the left (or right) knuckle; its axes from
  // the cross product of the two ends' positions in V (Chrono's, in W)
  const Eigen::Isometry3d X_VR = ctx.X_VR;
  const Vec3 dc_V = X_VR * p.draglink_chassis_R, kd_V = X_VR * p.knuckle_draglink_R;
  Vec3 v = kd_V.cross(dc_V);
  if (!(v.norm() > 1e-9 * kd_V.norm() * dc_V.norm()))
    v = (dc_V - kd_V).cross(Vec3::UnitX());  // ends in line with V's origin
  const Mat3 R_WD = ctx.X_WV.rotation() * axle::direction_axes(v, dc_V - kd_V);
  const Vec3 dc_W = X_WR * p.draglink_chassis_R, kd_W = X_WR * p.knuckle_draglink_R;
  const BodyId draglink = axle::add_body(system, name + "_draglink", p.draglink, 0.5 * (dc_W + kd_W), R_WD, summary);
  system.add_spherical(name + "_sphericalDraglink", draglink, ctx.tierod_anchor(), wishbone::make_frame(dc_W, R_WR));
  system.add_universal(name + "_universalDraglink", draglink, out.knuckle[p.right_knuckle_steers ? 1 : 0],
                       wishbone::make_frame(kd_W, R_WD));
  summary.joints += 2;
  return out;
}

}  // namespace motive::plugins::toebar
