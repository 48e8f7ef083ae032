// The contact-patch geometry that every semi-empirical (force element) tire
// shares: where the wheel's disc meets the terrain, how far it is pressed in
// and how fast, the contact frame, and the wheel's velocities in it.  Each
// force model (TMeasy, Fiala, Pacejka, TMsimple) reads a Patch and returns
// forces; none repeats this geometry.
//
// Frames: W world, S the wheel body (spin axis y_S), K the contact frame:
// z_K the terrain normal, x_K = y_S x z_K normalized (the wheel's heading on
// the terrain), y_K = z_K x x_K (TireSubsystem::Report uses the same K).
#pragma once

#include "motive/kernel/system.h"
#include "motive/plugin_api/subsystem.h"

#include <utility>
#include <vector>

namespace motive::plugins::tire_common {

// How the terrain is sampled (cf. Chrono's ChTire::CollisionType, which offers
// the same two for force element tires):
//  single point: the terrain plane below the wheel centre;
//  four point: the plane fitted through four samples at +-dx along x_K and
//  +-dy along the axle, dx = 0.1 r0 and dy = 0.3 width, which smooths steps
//  and follows a sloped or uneven ground under a wide tire.
enum class ContactMethod { SinglePoint, FourPoint };

struct Patch {
  bool in_contact = false;
  Mat3 R_WK = Mat3::Identity();  // columns x_K, y_K, z_K in W
  Vec3 p_W = Vec3::Zero();       // contact point: where the line from the centre to the disc's
                                 // deepest point crosses the terrain plane
  Vec3 spin_axis_W = Vec3::UnitY();
  double deflection = 0;         // m, radial, > 0 in contact
  double deflection_rate = 0;    // m/s, d(deflection)/dt
  double mu = 0.8;               // terrain friction at the contact point
  double vx = 0, vy = 0;         // wheel centre velocity along x_K and y_K, m/s
  double omega = 0;              // spin rate about y_S, rad/s
  double camber = 0;             // rad, asin(y_S . z_K): the wheel plane's rotation about x_K
                                 // (right-hand), so positive leans the wheel's top towards -y_K
  double r0 = 0;                 // unloaded radius, m
};

// The kinematics of the point `offset` (m) along body b's y axis, with b's
// orientation and spin: where a dual wheel sits on its spindle (Chrono's
// ChWheel offset; the wheel's state is the spindle's moved along its axis).
BodyKinematics offset_along_spin_axis(const BodyKinematics& b, double offset);

// The disc (radius r0, width for four-point sampling) of the wheel body `b`
// against `terrain` (nullptr: the plane z = 0 with friction default_mu).
// Returns a Patch with in_contact false when the disc does not touch.
Patch find_contact(const BodyKinematics& b, const TerrainSubsystem* terrain, double default_mu, double r0,
                   double width, ContactMethod method);

// Radial load from deflection: linear stiffness, or a force-over-deflection
// table (then stiffness is its last slope beyond the table), plus damping
// on the rate; never negative (the tire does not pull on the ground).
class VerticalLoad {
 public:
  VerticalLoad() = default;
  VerticalLoad(double stiffness, double damping) : stiffness_(stiffness), damping_(damping) {}
  VerticalLoad(std::vector<std::pair<double, double>> curve, double damping);
  double force(double deflection, double rate) const;
  // The deflection at which the spring alone carries Fz (static sag), m.
  double static_deflection(double Fz) const;
  double stiffness() const { return stiffness_; }
  double damping() const { return damping_; }

 private:
  double spring(double deflection) const;
  std::vector<std::pair<double, double>> curve_;  // (m, N), increasing
  double stiffness_ = 0;
  double damping_ = 0;
};

// Practical slips of the patch (Pacejka, "Tire and Vehicle Dynamics", 3rd
// ed., sec. 1.2 and 2.2): kappa = (r_e omega - vx) / |vx| and
// alpha = atan(vy / |vx|), with |vx| kept at least v_min so they stay finite
// at stand-still.  This alpha is Motive's reported slip angle: positive when
// the wheel centre moves to the left of its heading (then Fy < 0); models
// whose equations use the opposite sign (Pacejka's tan(alpha) = -vy / |vx|)
// negate it inside.  Each model may define its own regularized slips; the
// report uses these.
struct Slips {
  double kappa = 0;  // -
  double alpha = 0;  // rad
};
Slips practical_slips(double vx, double vy, double omega, double r_effective, double v_min = 0.1);

// Effective rolling radius of a radial tire from its deflection (Rill,
// "Road Vehicle Dynamics", sec. 3.2.3): r_e = 2/3 r0 + 1/3 (r0 - deflection).
inline double effective_rolling_radius(double r0, double deflection) { return r0 - deflection / 3; }

// Forces and moments on the wheel, in K about the contact point, applied to
// the wheel body as an external force at p_W and a torque.
void apply(System& system, BodyId wheel, const Patch& patch, const Vec3& force_K, const Vec3& moment_K);

}  // namespace motive::plugins::tire_common
