#include "rigid_panhard_common.h"

#include <numbers>

namespace motive::plugins::rigid_panhard {

using wishbone::NamedPoint;

PanhardParams read_panhard(const ConfigValue& config) {
  constexpr double kDegree = std::numbers::pi / 180;
  PanhardParams p;
  p.camber_rad = read_number(config, "Camber Angle (deg)", 0) * kDegree;
  p.toe_rad = read_number(config, "Toe Angle (deg)", 0) * kDegree;
  p.spindle = axle::read_spindle(config);
  const ConfigValue& tube = require(config, "Axle Tube");
  p.tube = axle::read_diag_body(tube);
  p.tube_com_R = read_vec3(tube, "COM");
  p.rod = axle::read_diag_body(require(config, "Panhard Rod"));
  const ConfigValue& arb = require(config, "Anti Roll Bar");
  p.arb = axle::read_diag_body(arb);
  p.arb_stiffness = read_number(arb, "Rotational Stiffness");
  p.arb_damping = read_number(arb, "Rotational Damping");
  p.spring = axle::read_chrono_tsda(require(config, "Spring"), "Location Axle", true, false);
  p.shock = axle::read_chrono_tsda(require(config, "Shock"), "Location Axle", false, true);
  p.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");

  const NamedPoint sc = wishbone::point(config, "Spindle", "COM");
  const NamedPoint ra = wishbone::point(config, "Panhard Rod", "Location Axle");
  const NamedPoint rc = wishbone::point(config, "Panhard Rod", "Location Chassis");
  const NamedPoint ac = wishbone::point(config, "Anti Roll Bar", "Location Chassis");
  const NamedPoint aa = wishbone::point(config, "Anti Roll Bar", "Location Axle");
  // the rod needs a length; the bar's arm too (its axle end off the pivot);
  // the bar's ends, the wheel centres and the springs must be off the centre
  // plane
  wishbone::require_distinct(
      {{ra, rc},
       {aa, ac},
       {wishbone::point(config, "Spring", "Location Chassis"), wishbone::point(config, "Spring", "Location Axle")},
       {wishbone::point(config, "Shock", "Location Chassis"), wishbone::point(config, "Shock", "Location Axle")}});
  for (const NamedPoint* q : {&sc, &ac, &aa}) axle::require_left(*q);
  p.rod_axle_R = ra.p_R, p.rod_chassis_R = rc.p_R;
  p.arb_chassis_R = ac.p_R, p.arb_axle_R = aa.p_R;
  return p;
}

BodyId build_guided_tube(System& system, const std::string& name, const Eigen::Isometry3d& X_WR, BodyId chassis,
                         const PanhardParams& p, BuildSummary& summary,
                         const std::array<BodyId, 2>& spring_bodies) {
  using wishbone::on_side;
  const Mat3 R_WR = X_WR.rotation();
  const auto W = [&](const Vec3& p_R) { return Vec3(X_WR * p_R); };
  const BodyId tube = axle::add_body(system, name + "_axleTube", p.tube, W(p.tube_com_R), R_WR, summary);

  // the planar guide: three tube points held in planes normal to R's x
  const char* guide[] = {"_axleTubeGuide", "_axleTubeGuideY", "_axleTubeGuideZ"};
  const Vec3 offsets[] = {Vec3::Zero(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int k = 0; k < 3; ++k)
    system.add_point_on_plane(name + guide[k], chassis, tube,
                              frame_from_z_axis(W(p.tube_com_R + offsets[k]), R_WR.col(0)));
  summary.joints += 3;

  // Panhard rod
  const Vec3 ra_W = W(p.rod_axle_R), rc_W = W(p.rod_chassis_R);
  const BodyId rod = axle::add_body(system, name + "_panhardRod", p.rod, 0.5 * (ra_W + rc_W), R_WR, summary);
  system.add_spherical(name + "_sphericalPanhardChassis", chassis, rod, wishbone::make_frame(rc_W, R_WR));
  system.add_spherical(name + "_sphericalPanhardAxle", tube, rod, wishbone::make_frame(ra_W, R_WR));
  summary.joints += 2;

  // anti-roll bar: two halves on a lateral axis through the centre, a
  // torsion spring between them
  const Vec3 centre_R = 0.5 * (p.arb_chassis_R + on_side(p.arb_chassis_R, Side::Right));
  const Frame pivot = frame_from_z_axis(W(centre_R), R_WR.col(1));
  BodyId arb[2];
  for (Side s : wishbone::kSides) {
    const int i = wishbone::index(s);
    arb[i] = axle::add_body(system, name + "_arb" + wishbone::suffix(s), p.arb,
                            W(0.5 * (on_side(p.arb_chassis_R, s) + centre_R)), R_WR, summary);
    // the arm's end stays in the tube's plane normal to z through it
    system.add_point_on_plane(name + "_revARBslide" + wishbone::suffix(s), tube, arb[i],
                              wishbone::make_frame(W(on_side(p.arb_axle_R, s)), R_WR));
    ++summary.joints;
  }
  system.add_revolute(name + "_revARBchassis", chassis, arb[0], pivot);
  system.add_revolute(name + "_revARBleftRight", arb[0], arb[1], pivot);
  summary.joints += 2;
  RotationalSpringDamperSpec torsion;
  torsion.name = name + "_arbTorsion";
  torsion.body_A = arb[0];
  torsion.body_C = arb[1];
  torsion.frame = pivot;
  torsion.stiffness = p.arb_stiffness;
  torsion.damping = p.arb_damping;
  system.add_rotational_spring_damper(torsion);
  ++summary.forces;

  for (Side s : wishbone::kSides)
    for (const auto& [tag, t] : {std::pair{"_spring", &p.spring}, std::pair{"_shock", &p.shock}}) {
      const BodyId beam = spring_bodies[wishbone::index(s)];
      const BodyId top = t == &p.spring && beam.index >= 0 ? beam : chassis;
      system.add_force_element(axle::make_chrono_tsda(system, name + tag + wishbone::suffix(s), top,
                                                      X_WR * on_side(t->p_chassis_R, s), tube,
                                                      X_WR * on_side(t->p_other_R, s), *t));
      ++summary.forces;
    }
  return tube;
}

}  // namespace motive::plugins::rigid_panhard
