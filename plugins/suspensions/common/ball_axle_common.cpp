#include "ball_axle_common.h"

#include <tuple>

namespace motive::plugins::ball_axle {

using wishbone::NamedPoint;

namespace {

void require_moments(const ConfigValue& node, const char* key, const Vec3& m) {
  if (!(m.minCoeff() > 0)) throw ConfigError(require(node, key).where, "expected three moments of inertia > 0 kg m^2");
}

BallAxleParams read_common(const ConfigValue& config) {
  BallAxleParams p;
  p.leaf = leafspring::read_leaf(config);
  p.push_bar_chassis_R = read_vec3(require(config, "Axle Tube"), "Location Connector Chassis");
  return p;
}

}  // namespace

BallAxleParams read_dedion(const ConfigValue& config, WattPivot pivot) {
  BallAxleParams p = read_common(config);
  const ConfigValue& watt = require(config, "Watt Mechanism");
  WattParams w;
  w.center = {wishbone::read_positive(watt, "Center Link Mass"), read_vec3(watt, "Center Link Inertia")};
  w.side = {wishbone::read_positive(watt, "Side Link Mass"), read_vec3(watt, "Side Link Inertia")};
  require_moments(watt, "Center Link Inertia", w.center.inertia);
  require_moments(watt, "Side Link Inertia", w.side.inertia);
  const NamedPoint lc = wishbone::point(config, "Watt Mechanism", "Location Left Link to Center");
  const NamedPoint rc = wishbone::point(config, "Watt Mechanism", "Location Right Link to Center");
  const NamedPoint lch = wishbone::point(config, "Watt Mechanism", "Location Left Link to Chassis");
  const NamedPoint rch = wishbone::point(config, "Watt Mechanism", "Location Right Link to Chassis");
  // each link needs a length
  wishbone::require_distinct({{lc, lch}, {rc, rch}, {lc, rc}});
  w.left_center_R = lc.p_R, w.right_center_R = rc.p_R, w.left_chassis_R = lch.p_R, w.right_chassis_R = rch.p_R;
  w.pivot_R = pivot == WattPivot::Midpoint ? Vec3(0.5 * (lc.p_R + rc.p_R)) : Vec3(lc.p_R + 0.5 * rc.p_R);
  p.watt = w;
  return p;
}

BallAxleParams read_push_pipe(const ConfigValue& config) {
  BallAxleParams p = read_common(config);
  PanhardParams h;
  h.rod = axle::read_diag_body(require(config, "Panhard Rod"));
  const NamedPoint c = wishbone::point(config, "Panhard Rod", "Location Connector Chassis");
  const NamedPoint a = wishbone::point(config, "Panhard Rod", "Location Connector Axle");
  wishbone::require_distinct({{c, a}});
  h.chassis_R = c.p_R, h.axle_R = a.p_R;
  p.panhard = h;
  return p;
}

BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const BallAxleParams& p, BuildSummary& summary) {
  const Mat3 R_WR = X_WR.rotation();
  const BodyId tube =
      axle::add_body(system, name + "_axleTube", p.leaf.tube, X_WR * p.leaf.tube_com_R, R_WR, summary);
  system.add_spherical(name + "_sphereAxleTube", tube, chassis,
                       wishbone::make_frame(X_WR * p.push_bar_chassis_R, R_WR));
  ++summary.joints;
  if (p.watt) {
    const WattParams& w = *p.watt;
    const Vec3 pivot_W = X_WR * w.pivot_R;
    const BodyId center = axle::add_body(system, name + "_wattCenterBody", w.center, pivot_W, R_WR, summary);
    system.add_revolute(name + "_wattCenterPivot", center, tube, frame_from_z_axis(pivot_W, R_WR.col(0)));
    ++summary.joints;
    for (const auto& [tag, at_center, at_chassis] : {std::tuple{"Left", w.left_center_R, w.left_chassis_R},
                                                     std::tuple{"Right", w.right_center_R, w.right_chassis_R}}) {
      const Vec3 c_W = X_WR * at_center, ch_W = X_WR * at_chassis;
      const BodyId link =
          axle::add_body(system, name + "_watt" + tag + "Body", w.side, 0.5 * (c_W + ch_W), R_WR, summary);
      system.add_spherical(name + "_watt" + tag + "2CenterSph", link, center, wishbone::make_frame(c_W, R_WR));
      system.add_spherical(name + "_watt" + tag + "2ChassisSph", link, chassis, wishbone::make_frame(ch_W, R_WR));
      summary.joints += 2;
    }
  }
  if (p.panhard) {
    const PanhardParams& h = *p.panhard;
    const Vec3 c_W = X_WR * h.chassis_R, a_W = X_WR * h.axle_R;
    const BodyId rod = axle::add_body(system, name + "_panhardRod", h.rod, 0.5 * (c_W + a_W), R_WR, summary);
    system.add_spherical(name + "_panhardRod2Axle", rod, tube, wishbone::make_frame(a_W, R_WR));
    system.add_spherical(name + "_panhardRod2Chassis", rod, chassis, wishbone::make_frame(c_W, R_WR));
    summary.joints += 2;
  }
  return tube;
}

ToeBarParams read_toe_bar(const ConfigValue& config) {
  ToeBarParams p;
  const ConfigValue& knuckle = require(config, "Knuckle");
  p.knuckle = axle::read_diag_body(knuckle);
  p.knuckle_com_R = read_vec3(knuckle, "COM");
  p.tierod = axle::read_diag_body(require(config, "Tierod"));
  p.draglink = axle::read_diag_body(require(config, "Draglink"));
  const NamedPoint kl = wishbone::point(config, "Knuckle", "Location Lower");
  const NamedPoint ku = wishbone::point(config, "Knuckle", "Location Upper");
  NamedPoint kd = wishbone::point(config, "Knuckle", "Location Draglink");
  const NamedPoint tk = wishbone::point(config, "Tierod", "Location Knuckle");
  const NamedPoint dc = wishbone::point(config, "Draglink", "Location Chassis");
  // the kingpin and the draglink need lengths (the file's draglink point is
  // where it is, on whichever side); the toe bar's ends must be apart (off
  // the centre plane)
  wishbone::require_distinct({{ku, kl}, {kd, dc}});
  if (kd.p_R.y() < 0) {
    p.actuated = Side::Right;
    kd.p_R.y() = -kd.p_R.y();
  }
  for (const NamedPoint* q : {&kl, &ku, &tk}) axle::require_left(*q);
  p.kingpin_lower_R = kl.p_R, p.kingpin_upper_R = ku.p_R, p.knuckle_draglink_R = kd.p_R;
  p.tierod_knuckle_R = tk.p_R, p.draglink_chassis_R = dc.p_R;
  return p;
}

ToeBarBodies build_toe_bar(const BuildContext& ctx, const std::string& name, BodyId tube,
                           const leafspring::LeafParams& leaf, const ToeBarParams& p, DraglinkKnuckleJoint joint,
                           BuildSummary& summary) {
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  ToeBarBodies out;
  const Vec3 tk_L = X_WR * p.tierod_knuckle_R, tk_R = X_WR * wishbone::on_side(p.tierod_knuckle_R, Side::Right);
  out.tierod = axle::add_body(system, name + "_tierodBody", p.tierod, 0.5 * (tk_L + tk_R), R_WR, summary);
  for (Side s : wishbone::kSides) {
    const int i = wishbone::index(s);
    const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * wishbone::on_side(p_R, s)); };
    const Mat3 R_WK = R_WR * wishbone::R_RS(leaf.camber_rad, leaf.toe_rad, s);
    out.knuckle[i] =
        axle::add_body(system, name + "_knuckle" + wishbone::suffix(s), p.knuckle, W(p.knuckle_com_R), R_WK, summary);
    const Vec3 ku_W = W(p.kingpin_upper_R), kl_W = W(p.kingpin_lower_R);
    system.add_revolute(name + "_revoluteKingpin" + wishbone::suffix(s), tube, out.knuckle[i],
                        frame_from_z_axis(0.5 * (ku_W + kl_W), kl_W - ku_W));
    ++summary.joints;
    const axle::SpindleBodies sb = axle::build_spindle(system, name, X_WR, leaf.spindle, leaf.camber_rad, leaf.toe_rad,
                                                       leaf.axle_inertia, out.knuckle[i], s, summary);
    out.spindle[i] = sb.spindle;
    out.axle[i] = sb.axle;
    if (s == Side::Left) {
      system.add_spherical(name + "_sphericalTierod_L", out.tierod, out.knuckle[i], wishbone::make_frame(tk_L, R_WR));
    } else {
      Mat3 R_RX;  // Chrono's chassis rotation times a quarter turn about x
      R_RX << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
      system.add_universal(name + "_universalTierod_R", out.tierod, out.knuckle[i],
                           wishbone::make_frame(tk_R, R_WR * R_RX));
    }
    ++summary.joints;
  }
  const Vec3 kd_R = wishbone::on_side(p.knuckle_draglink_R, p.actuated);
  const Vec3 dc_V = ctx.X_VR * p.draglink_chassis_R, kd_V = ctx.X_VR * kd_R;
  Vec3 v = kd_V.cross(dc_V);
  if (!(v.norm() > 1e-9 * kd_V.norm() * dc_V.norm()))
    v = (dc_V - kd_V).cross(Vec3::UnitX());  // ends in line with V's origin
  if (!(v.norm() > 0)) v = (dc_V - kd_V).cross(Vec3::UnitZ());
  const Mat3 R_WD = ctx.X_WV.rotation() * axle::direction_axes(v, dc_V - kd_V);
  const Vec3 dc_W = X_WR * p.draglink_chassis_R, kd_W = X_WR * kd_R;
  const BodyId draglink = axle::add_body(system, name + "_draglink", p.draglink, 0.5 * (dc_W + kd_W), R_WD, summary);
  system.add_spherical(name + "_sphericalDraglink", draglink, ctx.tierod_anchor(), wishbone::make_frame(dc_W, R_WR));
  const BodyId knuckle = out.knuckle[wishbone::index(p.actuated)];
  if (joint == DraglinkKnuckleJoint::Spherical)
    system.add_spherical(name + "_sphericalDraglinkKnuckle", draglink, knuckle, wishbone::make_frame(kd_W, R_WR));
  else
    system.add_universal(name + "_universalDraglink", draglink, knuckle, wishbone::make_frame(kd_W, R_WD));
  summary.joints += 2;
  return out;
}

}  // namespace motive::plugins::ball_axle
