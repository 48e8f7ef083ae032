#include "solid_bellcrank_three_link_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace three_link::param_tables;
using wishbone::NamedPoint;

constexpr motive_param kKnuckleParams[] = {
    number("Mass", "kg", "mass of the knuckle").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, knuckle axes (those of the spindle at design)").greater_than(0),
    vector3("Location Lower", "m", "lower kingpin point on the axle, left side"),
    vector3("Location Upper", "m", "upper kingpin point on the axle, left side"),
    vector3("Location Tierod", "m", "the tierod's spherical joint on the knuckle, left side"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kCrankParams[] = {
    number("Mass", "kg", "mass of the bell crank").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Axle", "m", "revolute joint on the axle tube, about the suspension's z axis (as given)"),
    vector3("Location Tierod", "m", "the left tierod's spherical joint on the crank (mirrored for the right)"),
};

constexpr motive_param kDraglinkParams[] = {
    number("Mass", "kg", "mass of the draglink").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Location Steering", "m", "spherical joint on the steering link (the chassis if not steered), as given"),
    vector3("Location Bellcrank", "m", "universal joint on the bell crank, as given"),
};

constexpr motive_param kTierodParams[] = {
    number("Mass", "kg", "mass of each tierod").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
};

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", axle::kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Axle Tube", kTubeParams, "the beam carrying both knuckles"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the axle about the kingpin"),
    object("Bellcrank", kCrankParams, "lever on the axle tube moving both tierods"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to the bell crank"),
    object("Triangular Link", kTriangleParams, "A-arm, chassis (lateral pivot) to the tube (ball joint)"),
    object("Longitudinal Link", kLinkParams, "per side a link, chassis (universal) to the tube (ball joint)"),
    object("Tierod", kTierodParams, "per side a rod, bell crank to knuckle (ball joints)"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> SolidBellcrankThreeLinkAxle::parameters() { return kParams; }

SolidBellcrankThreeLinkAxle::SolidBellcrankThreeLinkAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "solid_bellcrank_three_link_axle")) {
  Params& p = params_;
  p.located = three_link::read_three_link(config);
  const ConfigValue& knuckle = require(config, "Knuckle");
  p.knuckle = axle::read_diag_body(knuckle);
  p.knuckle_com_R = read_vec3(knuckle, "COM");
  p.crank = axle::read_diag_body(require(config, "Bellcrank"));
  p.draglink = axle::read_diag_body(require(config, "Draglink"));
  p.tierod = axle::read_diag_body(require(config, "Tierod"));
  const NamedPoint kl = wishbone::point(config, "Knuckle", "Location Lower");
  const NamedPoint ku = wishbone::point(config, "Knuckle", "Location Upper");
  const NamedPoint kt = wishbone::point(config, "Knuckle", "Location Tierod");
  const NamedPoint ba = wishbone::point(config, "Bellcrank", "Location Axle");
  const NamedPoint bt = wishbone::point(config, "Bellcrank", "Location Tierod");
  const NamedPoint ds = wishbone::point(config, "Draglink", "Location Steering");
  const NamedPoint db = wishbone::point(config, "Draglink", "Location Bellcrank");
  // the kingpin, the tierods and the draglink need lengths; the crank's
  // points must lie off its pivot for it to be a lever
  wishbone::require_distinct({{ku, kl}, {kt, bt}, {ds, db}, {ba, bt}, {ba, db}});
  for (const NamedPoint* q : {&kl, &ku, &kt}) axle::require_left(*q);
  p.kingpin_lower_R = kl.p_R, p.kingpin_upper_R = ku.p_R, p.knuckle_tierod_R = kt.p_R;
  p.crank_axle_R = ba.p_R, p.crank_tierod_R = bt.p_R;
  p.draglink_steering_R = ds.p_R, p.draglink_crank_R = db.p_R;
}

Status SolidBellcrankThreeLinkAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const Params& p = params_;
    const three_link::ThreeLinkParams& l = p.located;
    const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * p_R); };
    tube_ = three_link::build_located_tube(system, name_, X_WR, ctx.attach_to, l, summary_);

    // the bell crank turns on the tube about R's z
    crank_ = axle::add_body(system, name_ + "_bellcrank", p.crank, W(p.crank_axle_R), R_WR, summary_);
    system.add_revolute(name_ + "_revoluteBellcrank", tube_, crank_, wishbone::make_frame(W(p.crank_axle_R), R_WR));
    ++summary_.joints;

    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      const std::string sfx = wishbone::suffix(s);
      const auto Ws = [&](const Vec3& p_R) { return Vec3(X_WR * wishbone::on_side(p_R, s)); };
      // knuckle on the kingpin, spindle on the knuckle
      const Mat3 R_WK = R_WR * wishbone::R_RS(l.camber_rad, l.toe_rad, s);
      knuckle_[i] = axle::add_body(system, name_ + "_knuckle" + sfx, p.knuckle, Ws(p.knuckle_com_R), R_WK, summary_);
      const Vec3 ku_W = Ws(p.kingpin_upper_R), kl_W = Ws(p.kingpin_lower_R);
      system.add_revolute(name_ + "_revoluteKingpin" + sfx, tube_, knuckle_[i],
                          frame_from_z_axis(0.5 * (ku_W + kl_W), kl_W - ku_W));
      ++summary_.joints;
      const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, l.spindle, l.camber_rad, l.toe_rad,
                                                         l.axle_inertia, knuckle_[i], s, summary_);
      spindle_[i] = sb.spindle;
      axle_[i] = sb.axle;
      // tierod: crank to knuckle, ball joints at both ends
      const Vec3 kt_W = Ws(p.knuckle_tierod_R), bt_W = Ws(p.crank_tierod_R);
      const BodyId tierod =
          axle::add_body(system, name_ + "_tierodBody" + sfx, p.tierod, 0.5 * (kt_W + bt_W), R_WR, summary_);
      system.add_spherical(name_ + "_sphericalTierodKnuckle" + sfx, tierod, knuckle_[i],
                           wishbone::make_frame(kt_W, R_WR));
      system.add_spherical(name_ + "_sphericalTierodBellcrank" + sfx, tierod, crank_, wishbone::make_frame(bt_W, R_WR));
      summary_.joints += 2;
    }

    // draglink: steering link to crank; the universal's z along the link
    // towards the steering end, its y normal to the link and to R's z
    const Vec3 ds_R = p.draglink_steering_R, db_R = p.draglink_crank_R;
    Vec3 v = (ds_R - db_R).cross(Vec3::UnitZ());
    if (!(v.norm() > 1e-9)) v = Vec3::UnitY();  // a vertical draglink: any normal
    const Mat3 R_WD = R_WR * axle::direction_axes(v, ds_R - db_R);
    const BodyId draglink =
        axle::add_body(system, name_ + "_draglink", p.draglink, W(0.5 * (ds_R + db_R)), R_WR, summary_);
    system.add_spherical(name_ + "_sphericalDraglink", draglink, ctx.tierod_anchor(),
                         wishbone::make_frame(W(ds_R), R_WR));
    system.add_universal(name_ + "_universalDraglink", draglink, crank_, wishbone::make_frame(W(db_R), R_WD));
    summary_.joints += 2;
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_solid_bellcrank_three_link_axle", "0.1.0", motive::plugins::SolidBellcrankThreeLinkAxle)
