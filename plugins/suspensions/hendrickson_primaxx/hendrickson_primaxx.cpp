#include "hendrickson_primaxx.h"

#include <cmath>
#include <cstdio>

namespace motive::plugins {

namespace {

using namespace motive::param;
using wishbone::NamedPoint;

constexpr motive_param kHousingParams[] = {
    number("Mass", "kg", "mass of the axle housing").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kTransverseBeamParams[] = {
    number("Mass", "kg", "mass of the transverse beam").greater_than(0),
    vector3("COM", "m", "centre of mass (not mirrored)"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kLowerBeamParams[] = {
    number("Mass", "kg", "mass of the lower beam").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, beam axes (z from the housing point to the chassis point)")
        .greater_than(0),
    vector3("Chassis Attachment Point", "m", "revolute joint on the chassis about the suspension's y, left side"),
    vector3("Axle Housing Attachment Point", "m", "spherical joint on the axle housing, left side"),
    vector3("Transverse Beam Attachment Point", "m", "where the transverse beam is carried, left side"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kTorqueRodParams[] = {
    number("Mass", "kg", "mass of the torque rod").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, rod axes (z from the housing point to the chassis point)")
        .greater_than(0),
    vector3("Chassis Attachment Point", "m", "revolute joint on the chassis about the suspension's y, left side"),
    vector3("Axle Housing Attachment Point", "m", "spherical joint on the axle housing, left side"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kKnuckleParams[] = {
    number("Mass", "kg", "mass of the knuckle").greater_than(0),
    vector3("COM", "m", "centre of mass, left side"),
    vector3("Inertia", "kg m^2", "principal moments, suspension axes").greater_than(0),
    vector3("Lower Attachment Point", "m", "lower kingpin point on the axle housing, left side"),
    vector3("Upper Attachment Point", "m", "upper kingpin point on the axle housing, left side"),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kTierodParams[] = {
    vector3("Location Chassis", "m", "inner end, on the steering link (the chassis if not steered), left side"),
    vector3("Location Knuckle", "m", "outer end, on the knuckle, left side"),
    number("Mass", "kg", "given: the tierod is a body; absent: a distance constraint").greater_than(0).optional(),
    vector3("Inertia", "kg m^2", "principal moments, tierod axes (z along the rod); needed with Mass")
        .greater_than(0)
        .optional(),
    number("Radius", "m", "for display only").optional(),
};

// Chrono's ReadTSDAFunctorJSON keys, as chrono_tsda.h reads them.
#define MOTIVE_PRIMAXX_TSDA_LAWS                                                                                     \
  number("Free Length", "m",                                                                                         \
         "needed with a spring law, as in Chrono, but unused: the rest length is the length "                        \
         "at design (Chrono's PRIMAXX never sets it)")                                                               \
      .greater_than(0)                                                                                               \
      .optional(),                                                                                                   \
      number("Spring Coefficient", "N/m", "spring rate (or Spring Curve Data)").at_least(0).optional(),              \
      table("Spring Curve Data", "m -> N", "tension vs extension from the design length").optional(),                \
      number("Preload", "N", "force pushing the ends apart").optional("0"),                                          \
      number("Minimum Length", "m", "with Maximum Length: Chrono's bump stop engages below").at_least(0).optional(), \
      number("Maximum Length", "m", "with Minimum Length: Chrono's rebound stop engages above")                      \
          .at_least(0)                                                                                               \
          .optional(),                                                                                               \
      number("Damping Coefficient", "N s/m", "damping at low speed (or Damping Curve Data)").at_least(0).optional(), \
      table("Damping Curve Data", "m/s -> N", "tension vs extension rate (or a coefficient)").optional(),            \
      number("Degressivity Compression", "s/m", "with Degressivity Expansion: force c v / (1 - d v) compressing")    \
          .at_least(0)                                                                                               \
          .optional("0"),                                                                                            \
      number("Degressivity Expansion", "s/m", "with Degressivity Compression: force c v / (1 + d v) extending")      \
          .at_least(0)                                                                                               \
          .optional("0")

constexpr motive_param kShockHousingParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Axle Housing", "m", "end on the axle housing, left side"),
    MOTIVE_PRIMAXX_TSDA_LAWS,
};

constexpr motive_param kShockBeamParams[] = {
    vector3("Location Chassis", "m", "end on the chassis, left side"),
    vector3("Location Lower Beam", "m", "end moving with the axle housing (Chrono attaches it there), left side"),
    MOTIVE_PRIMAXX_TSDA_LAWS,
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    object("Axle Housing", kHousingParams, "the beam axle carrying both knuckles"),
    object("Transverse Beam", kTransverseBeamParams,
           "cross beam carried by the lower beams (Chrono leaves it unjointed, falling freely)"),
    object("Spindle", wishbone::kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Lower Beam", kLowerBeamParams, "lower trailing beam, chassis to axle housing"),
    object("Torque Rod", kTorqueRodParams, "upper torque rod, chassis to axle housing"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the housing about the kingpin"),
    object("Tierod", kTierodParams, "the link setting the knuckle's steer angle"),
    object("Shock Axle Housing", kShockHousingParams, "spring-damper between chassis and axle housing"),
    object("Shock Lower Beam", kShockBeamParams, "air spring between chassis and (in Chrono) the axle housing"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

// A link turning about R's y needs its two ends apart in the x-z plane.
void require_planar_length(const NamedPoint& a, const NamedPoint& b) {
  const Vec3 d = b.p_R - a.p_R;
  if (std::hypot(d.x(), d.z()) < 1e-6)
    throw ConfigError(b.where->where, "lies level with " + a.label + " " + format(a.p_R) +
                                          " in the x-z plane; the link turns about y and needs a length there");
}

HendricksonPrimaxx::Link read_link(const ConfigValue& config, const std::string& key) {
  const ConfigValue& node = require(config, key);
  HendricksonPrimaxx::Link l;
  l.body = axle::read_diag_body(node);
  l.com_R = read_vec3(node, "COM");
  return l;
}

// A spring-damper with Chrono's law, resting at its design length.
axle::ChronoTsdaParams read_shock(const ConfigValue& config, const std::string& key, const std::string& other_key) {
  const ConfigValue& node = require(config, key);
  axle::ChronoTsdaParams t = axle::read_chrono_tsda(node, other_key, false, false);
  const bool spring = node.find("Spring Coefficient") || node.find("Spring Curve Data");
  const bool damper = node.find("Damping Coefficient") || node.find("Damping Curve Data");
  if (!spring && !damper)
    throw ConfigError(node.where,
                      "expected a spring (\"Spring Coefficient\" or \"Spring Curve Data\") or a damper "
                      "(\"Damping Coefficient\" or \"Damping Curve Data\"), found neither");
  // ChLinkTSDA's rest length is its length at initialization unless set;
  // Chrono's PRIMAXX reads "Free Length" but never sets it
  t.free_length = (t.p_chassis_R - t.p_other_R).norm();
  return t;
}

}  // namespace

std::span<const motive_param> HendricksonPrimaxx::parameters() { return kParams; }

HendricksonPrimaxx::HendricksonPrimaxx(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "hendrickson_primaxx")) {
  Params& p = params_;
  p.spindle = axle::read_spindle(config);
  const ConfigValue& housing = require(config, "Axle Housing");
  p.housing = axle::read_diag_body(housing);
  p.housing_com_R = read_vec3(housing, "COM");
  const ConfigValue& tb = require(config, "Transverse Beam");
  p.transverse_beam = axle::read_diag_body(tb);
  p.transverse_beam_com_R = read_vec3(tb, "COM");
  p.lower_beam = read_link(config, "Lower Beam");
  p.torque_rod = read_link(config, "Torque Rod");
  const ConfigValue& knuckle = require(config, "Knuckle");
  p.knuckle = axle::read_diag_body(knuckle);
  p.knuckle_com_R = read_vec3(knuckle, "COM");
  const ConfigValue& tierod = require(config, "Tierod");
  // Chrono's tierod bushings (ChJoint with bushing data) are not built yet:
  // refused rather than silently made rigid
  if (const ConfigValue* b = tierod.find("Bushing Data"))
    throw ConfigError(b->where, "a tierod bushing is not supported by this template yet");
  if (tierod.find("Mass")) {
    if (!tierod.find("Inertia"))
      throw ConfigError(require(tierod, "Mass").where, "a tierod body needs its \"Inertia\" too");
    p.tierod = axle::read_diag_body(tierod);
  }
  p.shock_housing = read_shock(config, "Shock Axle Housing", "Location Axle Housing");
  p.shock_beam = read_shock(config, "Shock Lower Beam", "Location Lower Beam");
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");

  // the hardpoints, checked: every link has a length (in the x-z plane for
  // the links turning about y), every body's axes a plane to come from,
  // every left-side point is off the centre plane
  const NamedPoint sc = wishbone::point(config, "Spindle", "COM");
  const NamedPoint kl = wishbone::point(config, "Knuckle", "Lower Attachment Point");
  const NamedPoint ku = wishbone::point(config, "Knuckle", "Upper Attachment Point");
  const NamedPoint trc = wishbone::point(config, "Torque Rod", "Chassis Attachment Point");
  const NamedPoint tra = wishbone::point(config, "Torque Rod", "Axle Housing Attachment Point");
  const NamedPoint lbc = wishbone::point(config, "Lower Beam", "Chassis Attachment Point");
  const NamedPoint lba = wishbone::point(config, "Lower Beam", "Axle Housing Attachment Point");
  const NamedPoint lbt = wishbone::point(config, "Lower Beam", "Transverse Beam Attachment Point");
  const NamedPoint tc = wishbone::point(config, "Tierod", "Location Chassis");
  const NamedPoint tk = wishbone::point(config, "Tierod", "Location Knuckle");
  wishbone::require_distinct({{ku, kl}, {trc, tra}, {lbc, lba}, {tc, tk}});
  require_planar_length(trc, tra);
  require_planar_length(lbc, lba);
  // the housing's two points on a side must differ in x-z, or nothing
  // holds its roll and sideways motion
  require_planar_length(tra, lba);
  wishbone::require_not_collinear(lba, tra, trc, "the torque rod and the lower beam's housing point");
  wishbone::require_not_collinear(tra, lba, lbc, "the lower beam and the torque rod's housing point");
  for (const NamedPoint* q : {&sc, &kl, &ku, &trc, &tra, &lbc, &lba, &lbt, &tk}) axle::require_left(*q);
  p.kingpin_lower_R = kl.p_R, p.kingpin_upper_R = ku.p_R;
  p.torque_rod.chassis_R = trc.p_R, p.torque_rod.housing_R = tra.p_R;
  p.lower_beam.chassis_R = lbc.p_R, p.lower_beam.housing_R = lba.p_R;
  p.lower_beam_tb_R = lbt.p_R;
  p.tierod_chassis_R = tc.p_R, p.tierod_knuckle_R = tk.p_R;
}

Status HendricksonPrimaxx::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const Params& p = params_;
    const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * p_R); };

    housing_ = axle::add_body(system, name_ + "_axlehousing", p.housing, W(p.housing_com_R), R_WR, summary_);
    transverse_beam_ = axle::add_body(system, name_ + "_transversebeam", p.transverse_beam, W(p.transverse_beam_com_R),
                                      R_WR, summary_);
    for (Side s : wishbone::kSides) build_side(ctx, s);

    // the transverse beam rides on the lower beams (Chrono leaves it
    // floating): a universal on the left beam, crossing R's x (beam side)
    // and R's z (transverse beam side), so it pitches with the beam, and the
    // right beam's point held on the transverse beam's y axis (two
    // point-in-plane conditions); 6 equations for its 6 coordinates, none
    // on the beams, whose ends mirror each other in the axle's only motion
    Mat3 R_RX;
    R_RX << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
    const Vec3 tb_L = W(p.lower_beam_tb_R), tb_R = W(wishbone::on_side(p.lower_beam_tb_R, Side::Right));
    system.add_universal(name_ + "_universalTB_L", lower_beam_[0], transverse_beam_,
                         wishbone::make_frame(tb_L, R_WR * R_RX));
    system.add_point_on_plane(name_ + "_lineTBx_R", transverse_beam_, lower_beam_[1],
                              frame_from_z_axis(tb_R, R_WR.col(0)));
    system.add_point_on_plane(name_ + "_lineTBz_R", transverse_beam_, lower_beam_[1],
                              frame_from_z_axis(tb_R, R_WR.col(2)));
    summary_.joints += 3;
  });
}

void HendricksonPrimaxx::build_side(const BuildContext& ctx, Side s) {
  using wishbone::on_side;
  System& system = ctx.system;
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const BodyId chassis = ctx.attach_to;
  const Params& p = params_;
  const std::string sfx = wishbone::suffix(s);
  const int i = wishbone::index(s);
  const auto R = [&](const Vec3& p_R) { return on_side(p_R, s); };
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * on_side(p_R, s)); };
  const auto W_side = [&](const Vec3& p_side_R) { return Vec3(X_WR * p_side_R); };  // already on this side

  // knuckle and spindle in the chassis's axes (Chrono's file has no camber
  // or toe keys)
  knuckle_[i] = axle::add_body(system, name_ + "_knuckle" + sfx, p.knuckle, W(p.knuckle_com_R), R_WR, summary_);
  const axle::SpindleBodies sb =
      axle::build_spindle(system, name_, X_WR, p.spindle, 0, 0, p.axle_inertia, knuckle_[i], s, summary_);
  spindle_[i] = sb.spindle;
  axle_[i] = sb.axle;
  const Vec3 ku_W = W(p.kingpin_upper_R), kl_W = W(p.kingpin_lower_R);
  system.add_revolute(name_ + "_revoluteKingpin" + sfx, housing_, knuckle_[i],
                      frame_from_z_axis(0.5 * (ku_W + kl_W), ku_W - kl_W));
  ++summary_.joints;

  // torque rod and lower beam: z from the housing point to the chassis
  // point, y normal to the plane of the link and the other link's housing
  // point (Chrono's SetFromDirectionAxes); each revolute to the chassis about
  // R's y (Chrono's frame: the chassis turned a quarter about x)
  const Vec3 trc = R(p.torque_rod.chassis_R), tra = R(p.torque_rod.housing_R);
  const Vec3 lbc = R(p.lower_beam.chassis_R), lba = R(p.lower_beam.housing_R);
  const Mat3 R_RT = axle::direction_axes((tra - lba).cross(trc - lba), trc - tra);
  const Mat3 R_RL = axle::direction_axes((lbc - tra).cross(lba - tra), lbc - lba);
  const BodyId rod = axle::add_body(system, name_ + "_torquerod" + sfx, p.torque_rod.body, W(p.torque_rod.com_R),
                                    R_WR * R_RT, summary_);
  const BodyId beam = axle::add_body(system, name_ + "_lowerLink" + sfx, p.lower_beam.body, W(p.lower_beam.com_R),
                                     R_WR * R_RL, summary_);
  lower_beam_[i] = beam;
  system.add_revolute(name_ + "_revoluteTorquerod" + sfx, chassis, rod, frame_from_z_axis(W_side(trc), R_WR.col(1)));
  system.add_revolute(name_ + "_revoluteLowerbeam" + sfx, chassis, beam, frame_from_z_axis(W_side(lbc), R_WR.col(1)));
  summary_.joints += 2;
  if (s == Side::Left) {
    system.add_spherical(name_ + "_sphericalTorquerod" + sfx, housing_, rod, wishbone::make_frame(W_side(tra), R_WR));
    system.add_spherical(name_ + "_sphericalLowerbeam" + sfx, housing_, beam, wishbone::make_frame(W_side(lba), R_WR));
    summary_.joints += 2;
  } else {
    // Chrono's right sphericals repeat three of the left side's equations
    // (the header's Gruebler count): keep the rest.  The rod's end stays on
    // the housing's line along y through its point (conditions along R's x
    // and z); the beam's end stays in the housing's plane normal to the
    // end's path about the beam's pivot
    system.add_point_on_plane(name_ + "_lineTorquerodX" + sfx, housing_, rod,
                              frame_from_z_axis(W_side(tra), R_WR.col(0)));
    system.add_point_on_plane(name_ + "_lineTorquerodZ" + sfx, housing_, rod,
                              frame_from_z_axis(W_side(tra), R_WR.col(2)));
    const Vec3 path_R = Vec3::UnitY().cross(lba - lbc);
    system.add_point_on_plane(name_ + "_planeLowerbeam" + sfx, housing_, beam,
                              frame_from_z_axis(W_side(lba), R_WR * path_R));
    summary_.joints += 3;
  }

  // tierod: a distance, or a body spherical on the knuckle and universal on
  // the steering link (cross of the link's x and the rod's y: no spin)
  const BodyId anchor = ctx.tierod_anchor();
  const Vec3 tc_W = W(p.tierod_chassis_R), tk_W = W(p.tierod_knuckle_R);
  if (p.tierod) {
    const Mat3 R_RD = wishbone::tierod_axes(R(p.tierod_chassis_R), R(p.tierod_knuckle_R));
    const BodyId t =
        axle::add_body(system, name_ + "_tierodBody" + sfx, *p.tierod, 0.5 * (tc_W + tk_W), R_WR * R_RD, summary_);
    system.add_spherical(name_ + "_sphericalTierod" + sfx, knuckle_[i], t, wishbone::make_frame(tk_W, R_WR));
    system.add_universal(name_ + "_universalTierod" + sfx, anchor, t, wishbone::make_frame(tc_W, R_WR * R_RD));
    summary_.joints += 2;
  } else {
    system.add_distance(name_ + "_distTierod" + sfx, anchor, tc_W, knuckle_[i], tk_W);
    ++summary_.joints;
  }

  // both spring-dampers act between the chassis and the housing (Chrono's
  // shockLB too)
  const auto add_tsda = [&](const axle::ChronoTsdaParams& t, const char* tag) {
    system.add_force_element(
        axle::make_chrono_tsda(system, name_ + tag + sfx, chassis, W(t.p_chassis_R), housing_, W(t.p_other_R), t));
    ++summary_.forces;
  };
  add_tsda(p.shock_housing, "_shockAH");
  add_tsda(p.shock_beam, "_shockLB");
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_hendrickson_primaxx", "0.1.0", motive::plugins::HendricksonPrimaxx)
