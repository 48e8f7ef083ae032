#include "sae_leafspring_common.h"

#include <cstdio>
#include <numbers>

namespace motive::plugins::sae_leaf {

namespace {

using wishbone::NamedPoint;

std::optional<wishbone::BushingParams> bushing(const ConfigValue& leaf, const char* key) {
  if (const ConfigValue* b = leaf.find(key)) return wishbone::read_bushing(*b);
  return std::nullopt;
}

// R's axes turned a quarter about x: z along -y (Chrono's
// QuatFromAngleX(pi/2) on the chassis rotation), the leaves' pitch axis.
Mat3 pitch_axes() {
  Mat3 R;
  R << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
  return R;
}

// A revolute about the frame's z, or Chrono's vehicle bushing in that frame
// (stiff in the five locked directions, the "DOF" values about z).
void add_revolute_or_bushing(System& system, const std::string& name, BodyId a, BodyId c, const Frame& f,
                             const std::optional<wishbone::BushingParams>& b, BuildSummary& summary) {
  if (!b) {
    system.add_revolute(name, a, c, f);
    ++summary.joints;
    return;
  }
  BushingSpec spec;
  spec.name = name;
  spec.body_A = a;
  spec.body_C = c;
  spec.frame = f;
  spec.stiffness << b->k_lin, b->k_lin, b->k_lin, b->k_rot, b->k_rot, b->k_rot_dof;
  spec.damping << b->c_lin, b->c_lin, b->c_lin, b->c_rot, b->c_rot, b->c_rot_dof;
  system.add_bushing(spec);
  ++summary.forces;
}

void add_rsda(System& system, const std::string& name, BodyId a, BodyId c, const Frame& f, double k, double preload,
              double rest_angle, BuildSummary& summary) {
  RotationalSpringDamperSpec spec;
  spec.name = name;
  spec.body_A = a;
  spec.body_C = c;
  spec.frame = f;
  spec.stiffness = k;
  spec.damping = LeafChainParams::kDampingFactor * k;
  spec.preload = preload;  // kernel and Chrono alike: torque on C = preload - k (angle - rest) - c rate
  spec.free_angle = rest_angle;
  system.add_rotational_spring_damper(spec);
  ++summary.forces;
}

LeafChainParams read_chain(const ConfigValue& config) {
  const ConfigValue& leaf = require(config, "Leafspring");
  LeafChainParams p;
  const NamedPoint fh = wishbone::point(config, "Leafspring", "Location Front Hanger");
  const NamedPoint ca = wishbone::point(config, "Leafspring", "Location Clamp A");
  const NamedPoint cb = wishbone::point(config, "Leafspring", "Location Clamp B");
  const NamedPoint sh = wishbone::point(config, "Leafspring", "Location Shackle");
  const NamedPoint rh = wishbone::point(config, "Leafspring", "Location Rear Hanger");
  // the two leaf segments and the shackle need lengths (the rates divide by
  // them); every point is a left-side one, apart from its mirror image
  wishbone::require_distinct({{fh, ca}, {sh, cb}, {rh, sh}});
  for (const NamedPoint* q : {&fh, &ca, &cb, &sh, &rh}) axle::require_left(*q);
  p.front_hanger = fh.p_R, p.clamp_a = ca.p_R, p.clamp_b = cb.p_R, p.shackle = sh.p_R, p.rear_hanger = rh.p_R;
  p.front_leaf = axle::read_diag_body(require(leaf, "Frontleaf"));
  p.rear_leaf = axle::read_diag_body(require(leaf, "Rearleaf"));
  p.half_clamp = axle::read_diag_body(require(leaf, "Half Clamp"));
  p.shackle_body = axle::read_diag_body(require(leaf, "Shackle"));
  p.shackle_bushing = bushing(leaf, "Shackle Bushing Data");
  p.clamp_bushing = bushing(leaf, "Clamp Bushing Data");
  p.leaf_bushing = bushing(leaf, "Leafspring Bushing Data");

  const double vertical = wishbone::read_positive(leaf, "Vertical Stiffness");
  const double bias = wishbone::read_positive(leaf, "Stiffness Bias");
  const double lateral = read_number(leaf, "Lateral Stiffness");
  if (!(lateral >= 0)) {
    char got[32];
    std::snprintf(got, sizeof got, "%g", lateral);
    throw ConfigError(require(leaf, "Lateral Stiffness").where, std::string("expected a number >= 0 N/m, got ") + got);
  }
  const double preload_force = read_number(leaf, "Vertical Preload Force");
  // Chrono's SAELeafspringAxle::Create (release 9/10): a point rate at the
  // segment's end as a rotational rate about the clamp, and its preload
  const Vec3 ra = p.clamp_a - p.front_hanger, rb = p.clamp_b - p.shackle;
  const double ka = vertical / (1 + bias), kb = bias * ka;
  const double la = lateral / (1 + bias), lb = bias * la;
  p.k_vert_a = ka * ra.squaredNorm(), p.k_vert_b = kb * rb.squaredNorm();
  p.k_lat_a = la * ra.squaredNorm(), p.k_lat_b = lb * rb.squaredNorm();
  const Vec3 f(0, 0, preload_force / 2);
  p.preload_a = f.cross(ra).y() / p.k_vert_a;
  p.preload_b = f.cross(rb).y() / p.k_vert_b;
  if (read_bool(leaf, "Hold Preload At Design", false)) {
    // the springs' axis is -y: a moment M_y about +y is -M_y about it, and
    // the rest angle -(-M_y) / k_rot makes the spring's torque on the leaf
    // at design -M_y about -y, the one that presses the clamp (and the axle)
    // down, away from the chassis
    p.rest_angle_a = -p.preload_a, p.rest_angle_b = -p.preload_b;
    p.preload_a = p.preload_b = 0;
  }
  return p;
}

}  // namespace

Params read(const ConfigValue& config) {
  constexpr double kDegree = std::numbers::pi / 180;
  Params p;
  leafspring::LeafParams& a = p.axle;
  a.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  a.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  a.spindle = axle::read_spindle(config);
  axle::require_left(wishbone::point(config, "Spindle", "COM"));
  const ConfigValue& tube = require(config, "Axle Tube");
  a.tube = axle::read_diag_body(tube);
  a.tube_com_R = read_vec3(tube, "COM");
  a.spring = axle::read_chrono_tsda(require(config, "Auxiliary Spring"), "Location Axle", true, false);
  a.shock = axle::read_chrono_tsda(require(config, "Shock"), "Location Axle", false, true);
  a.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");
  p.leaf = read_chain(config);
  return p;
}

BodyId add_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, const Params& p,
                BuildSummary& summary) {
  return axle::add_body(system, name + "_axleTube", p.axle.tube, X_WR * p.axle.tube_com_R, X_WR.rotation(), summary);
}

void build_side(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis, BodyId tube,
                const Params& p, Side s, BuildSummary& summary) {
  const LeafChainParams& q = p.leaf;
  const std::string sfx = wishbone::suffix(s);
  const Mat3 R_WR = X_WR.rotation(), R_WP = R_WR * pitch_axes();
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * wishbone::on_side(p_R, s)); };
  const Vec3 fh = W(q.front_hanger), ca = W(q.clamp_a), cb = W(q.clamp_b), sh = W(q.shackle), rh = W(q.rear_hanger);
  const Vec3 mid = 0.5 * (ca + cb);
  const auto body = [&](const char* tag, const axle::DiagBody& b, const Vec3& at) {
    return axle::add_body(system, name + tag + sfx, b, at, R_WR, summary);
  };
  const BodyId shackle = body("_shackle", q.shackle_body, 0.5 * (rh + sh));
  const BodyId front = body("_frontleaf", q.front_leaf, 0.5 * (fh + ca));
  const BodyId rear = body("_rearleaf", q.rear_leaf, 0.5 * (sh + cb));
  const BodyId clamp_a = body("_clampA", q.half_clamp, 0.5 * (ca + mid));
  const BodyId clamp_b = body("_clampB", q.half_clamp, 0.5 * (cb + mid));

  // the chain's joints, in Chrono's body order
  add_revolute_or_bushing(system, name + "_shackleRev" + sfx, shackle, chassis, wishbone::make_frame(rh, R_WP),
                          q.shackle_bushing, summary);
  system.add_spherical(name + "_frontleafSpherical" + sfx, front, chassis, wishbone::make_frame(fh, R_WR));
  system.add_spherical(name + "_rearleafSpherical" + sfx, rear, shackle, wishbone::make_frame(sh, R_WR));
  summary.joints += 2;
  // clamp halves on the tube about z, with the lateral rates
  const Frame fa_z = wishbone::make_frame(ca, R_WR), fb_z = wishbone::make_frame(cb, R_WR);
  add_revolute_or_bushing(system, name + "_clampARev" + sfx, clamp_a, tube, fa_z, q.clamp_bushing, summary);
  add_rsda(system, name + "_latRotSpringA" + sfx, clamp_a, tube, fa_z, q.k_lat_a, 0, 0, summary);
  add_revolute_or_bushing(system, name + "_clampBRev" + sfx, clamp_b, tube, fb_z, q.clamp_bushing, summary);
  add_rsda(system, name + "_latRotSpringB" + sfx, clamp_b, tube, fb_z, q.k_lat_b, 0, 0, summary);
  // leaves on the clamp halves about -y, with the vertical rates
  const Frame fa_y = wishbone::make_frame(ca, R_WP), fb_y = wishbone::make_frame(cb, R_WP);
  add_revolute_or_bushing(system, name + "_rearleafRev" + sfx, clamp_b, rear, fb_y, q.leaf_bushing, summary);
  add_rsda(system, name + "_vertRotSpringB" + sfx, clamp_b, rear, fb_y, q.k_vert_b, q.preload_b, q.rest_angle_b,
           summary);
  add_revolute_or_bushing(system, name + "_frontleafRev" + sfx, clamp_a, front, fa_y, q.leaf_bushing, summary);
  add_rsda(system, name + "_vertRotSpringA" + sfx, clamp_a, front, fa_y, q.k_vert_a, q.preload_a, q.rest_angle_a,
           summary);

  leafspring::add_spring_and_shock(system, name, X_WR, chassis, tube, p.axle, s, summary);
}

}  // namespace motive::plugins::sae_leaf
