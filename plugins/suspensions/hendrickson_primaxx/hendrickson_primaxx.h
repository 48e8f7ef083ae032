// Suspension HendricksonPRIMAXX: Chrono::Vehicle's Hendrickson PRIMAXX EX
// truck axle (ChHendricksonPRIMAXX / HendricksonPRIMAXX.cpp, release 9/10:
// same bodies, joints, spring-dampers and meaning of each key), read from
// Chrono's JSON file as it is.  Frames as in wishbone_common.h (R the
// suspension's frame, left-side points, mirrored y -> -y for the right).
//   - axle housing at "Axle Housing"/"COM" (not mirrored), axes of R;
//   - per side a torque rod (upper) and a lower beam, each revolute to the
//     chassis about R's y at its "Chassis Attachment Point" and jointed to
//     the housing at its "Axle Housing Attachment Point"; body axes as
//     Chrono's: z from the housing point to the chassis point, y normal to
//     the plane of the link and the other link's housing point; "Inertia"
//     are principal moments in those axes;
//   - per side a knuckle (axes of R) revolute to the housing about the
//     kingpin through "Lower/Upper Attachment Point", a spindle (axes of R:
//     Chrono's file has no camber or toe) revolute to it about y, and a
//     tierod from "Location Chassis" on the steering link (the chassis when
//     the axle is not steered) to "Location Knuckle": a distance constraint,
//     or, when the file gives its "Mass", a body spherical to the knuckle and
//     universal to the steering link (Chrono's UseTierodBodies);
//   - transverse beam at "Transverse Beam"/"COM", axes of R;
//   - per side "Shock Axle Housing" and "Shock Lower Beam", chassis to axle
//     housing: Chrono attaches both to the housing (its shockLB's second
//     body is m_axlehousing), the "Location Lower Beam" point moving with
//     the housing; Chrono's TSDA laws (chrono_tsda.h), their rest length the
//     length at design: Chrono never hands the "Free Length" it reads to the
//     TSDA, whose rest length is then the initial distance (ChLinkTSDA's
//     automatic rest length);
//   - axle shafts ("Axle"/"Inertia"), Chrono's sign.
//
// Joints Motive builds differently (the motion is Chrono's):
//   Redundancy.  Both chassis pivots of each side turn about R's y, so each
//   side is a planar four-bar (chassis, rod, housing, beam) and the housing
//   can only heave (pitching as the four-bar gives): Gruebler with Chrono's
//   joints counts 9 bodies x 6 = 54 coordinates against 54 equations (per
//   side kingpin 5, two spherical 3 + 3, two revolute 5 + 5, spindle 5,
//   tierod 1), 0 motions, while the mechanism has 3 (heave, two spins).  The
//   3 surplus equations, by hand at design (v, w the housing's velocity and
//   angular velocity, p a housing point): the sideways (y) condition of a
//   housing point is v_y + w_z p_x - w_x p_z, the same on both sides (the
//   mirror flips only p_y), so the right rod's and the right beam's
//   y-conditions repeat the left ones; and with w_x = 0 the four radial
//   conditions (along each link, normal to y) hold 3 independent numbers
//   (rod and beam symmetric, w_z = 0), so the right beam's radial one
//   repeats.  Chrono's solver tolerates the redundant multipliers; in Motive
//   they make the KKT matrix singular.  So on the right side the rod's spherical
//   is a point-on-line along the housing's y (two point-in-plane conditions,
//   normals x and z) and the beam's spherical is a point-in-plane whose
//   normal is the beam end's path (y x (housing point - chassis point)):
//   each keeps exactly the non-redundant equations, and as the housing's
//   motion is Chrono's exact solution, in which the right ends coincide with
//   their housing points, the right links take the same angles as with the
//   spherical joints.  (The kernel's regularized KKT solve also runs
//   Chrono's literal joints, consistent as they are, to the same motion
//   within 1e-10 m; but then the split of the reactions among the repeated
//   equations is the regularization's, not the mechanism's.)  A file whose
//   torque rod runs vertical in x-z (no radial x component) would need the
//   beam's radial equation instead.
//   Floating body.  Chrono builds the transverse beam and never joints it
//   (its m_sphericalTB joints are declared and removed but never created;
//   the source's TODO asks for a universal joint): in Chrono it falls freely
//   and carries nothing while the suspension's reported mass includes it.
//   Motive carries it on the lower beams at their "Transverse Beam
//   Attachment Point"s, with the joints that add no equation on the beams:
//   a universal on the left beam (cross R's x on the beam, R's z on the
//   transverse beam: it pitches with the beam) and a point-on-line on the
//   right beam (the beam's point stays on the transverse beam's y axis).  So
//   its weight reaches the wheels and its state stays bounded.
// Mobility: the housing heaves (with the four-bars' pitch); it cannot roll
// or move sideways, in Chrono as here.  Not yet: the tierod's "Bushing
// Data" (refused naming the key).  Other differences, at files Chrono
// cannot read: the display "Radius"/"Width" keys are optional.
#pragma once

#include <optional>
#include <span>

#include "../common/axle_common.h"
#include "../common/chrono_tsda.h"

namespace motive::plugins {

class HendricksonPrimaxx final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "HendricksonPRIMAXX";
  static constexpr const char* kMeaning =
      "Hendrickson PRIMAXX truck axle: axle housing on torque rods and lower beams, transverse beam, "
      "steerable knuckles, two spring-dampers per side";
  static std::span<const motive_param> parameters();

  struct Link {
    axle::DiagBody body;
    Vec3 com_R = Vec3::Zero();                                // left side, m
    Vec3 chassis_R = Vec3::Zero(), housing_R = Vec3::Zero();  // left side, m
  };
  struct Params {
    axle::SpindleParams spindle;
    axle::DiagBody housing, transverse_beam, knuckle;
    Vec3 housing_com_R = Vec3::Zero(), transverse_beam_com_R = Vec3::Zero();  // not mirrored
    Link torque_rod, lower_beam;
    Vec3 lower_beam_tb_R = Vec3::Zero();  // transverse beam attachment, left side
    Vec3 knuckle_com_R = Vec3::Zero(), kingpin_lower_R = Vec3::Zero(), kingpin_upper_R = Vec3::Zero();
    Vec3 tierod_chassis_R = Vec3::Zero(), tierod_knuckle_R = Vec3::Zero();
    std::optional<axle::DiagBody> tierod;              // a body when the file gives its mass
    axle::ChronoTsdaParams shock_housing, shock_beam;  // rest lengths: at design
    double axle_inertia = 0;                           // kg m^2
  };

  HendricksonPrimaxx(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return knuckle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  // An anti-roll bar would act on the housing (the body that carries the wheels).
  BodyId antiroll_body(Side) const noexcept override { return housing_; }
  const Params& params() const noexcept { return params_; }

 private:
  void build_side(const BuildContext& ctx, Side s);

  Params params_;
  BodyId housing_, transverse_beam_;
  BodyId spindle_[2], knuckle_[2], lower_beam_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
