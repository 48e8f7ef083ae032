// TMeasy ("tire model made easy"), the force model alone: pure functions of
// the contact kinematics, with no System, no config and no allocation, so
// that tests and benchmarks call them directly.
//
// Source: G. Rill, "Road Vehicle Dynamics: Fundamentals and Modeling", CRC
// Press 2011 (ISBN 978-1-4398-3898-3), chapter 3 ("Tire"): the generalized
// force characteristic of sec. 3.3.2, load influence by interpolation between
// the nominal load and its double, combined slip by normalized slips
// (sec. 3.3.4), the pneumatic trail (sec. 3.3.3), first-order tire dynamics
// (sec. 3.5).  Also W. Hirschberg, G. Rill, H. Weinfurter, "Tire model TMeasy",
// Vehicle System Dynamics 45 (S1), 2007.
//
// Conventions (docs/frames.md): the contact frame K has x along the wheel's
// heading in the road plane, z along the road normal, y = z x x (ISO 8855).
// Forces are those the road applies to the tire, in K.  SI units throughout.
//   kappa  longitudinal slip, TMeasy's sx = (r_D Omega - v_x) / (r_D |Omega| + v_N):
//          > 0 when driving (Fx > 0), < 0 when braking, -1 for a locked wheel
//          rolling forward;
//   alpha  slip angle, tan(alpha) = v_y / (r_D |Omega| + v_N), v_y the lateral
//          velocity of the contact point in K: TMeasy's lateral slip is
//          sy = -tan(alpha), and Fy has the sign opposite to alpha;
//   gamma  inclination (camber) angle, rad, positive when the wheel's top
//          leans to -y (ISO 8855).
#pragma once

#include "pneumatic_trail.h"

#include <cmath>

namespace motive::tmeasy {

// One direction's force characteristic at one load: F(s) starts with slope
// dF0, reaches its maximum FM at sM and falls to FS at sS, constant beyond.
struct Curve {
  double dF0 = 0;  // initial slope dF/ds at s = 0, N
  double sM = 0;   // slip at the maximum
  double FM = 0;   // maximum force, N
  double sS = 0;   // slip where sliding begins
  double FS = 0;   // sliding force, N
};

// Pneumatic trail n(sy) = (n0/L) L at one load (Rill sec. 3.3.3; pneumatic_trail.h).
using Trail = plugins::tire_common::Trail;

// TMeasy's coefficients at the two reference loads: index 0 at the nominal
// load Fz_nom, index 1 at 2 Fz_nom, measured on a road of friction mu0.
struct Coefficients {
  double Fz_nom = 0;       // nominal load, N
  double Fz_max = 0;       // load beyond which the characteristics stay as at Fz_max, N
  double mu0 = 0.8;        // road friction the characteristics belong to
  Curve x[2];              // longitudinal
  Curve y[2];              // lateral
  Trail trail[2];
  double rolling_resistance = 0.015;  // rolling resistance coefficient fr, My = fr Fz r
};

// The characteristics at the current load and road friction.
struct LoadedCurves {
  Curve x, y;
  Trail trail;
};

// Vertical tire: Fz = a1 dz + a2 dz^2 + d dz_dot for deflection dz > 0, plus a
// bottoming spring once the radius r0 - dz falls below the bottoming radius.
struct Vertical {
  double r0 = 0;               // unloaded radius, m
  double a1 = 0;               // linear radial stiffness, N/m
  double a2 = 0;               // quadratic radial stiffness, N/m^2
  double damping = 0;          // radial damping, N s/m
  double r_bottom = 0;         // bottoming radius, m (0: none)
  double k_bottom = 0;         // bottoming stiffness, N/m
};

// Contact kinematics at one instant.
struct Kinematics {
  double Fz = 0;       // normal load, N (>= 0)
  double kappa = 0;    // longitudinal slip (see above)
  double alpha = 0;    // slip angle, rad
  double gamma = 0;    // inclination angle, rad
  double omega = 0;    // wheel spin rate about its axle, rad/s (> 0 rolling forward);
                       // with r_D it gives the rolling speed, hence the forward
                       // speed the slips refer to
  double r0 = 0;       // unloaded radius, m: sets the contact length and rolling radius
};

// Forces and moments the road applies, in K, at the contact point.
struct Forces {
  double Fx = 0, Fy = 0, Fz = 0;  // N
  double My = 0;                   // rolling resistance about the axle, N m, opposing Omega
  double Mz = 0;                   // self-aligning torque, N m
};

// Rill's load interpolation (sec. 3.3.2): quadratic through (0, 0),
// (Fz_nom, y1) and (2 Fz_nom, y2), for forces and slopes.
inline double interpolate_quadratic(double Fz, double Fz_nom, double y1, double y2) {
  const double q = Fz / Fz_nom;
  return q * (2 * y1 - 0.5 * y2 - (y1 - 0.5 * y2) * q);
}
// Linear through (Fz_nom, y1) and (2 Fz_nom, y2), for slips and the trail.
inline double interpolate_linear(double Fz, double Fz_nom, double y1, double y2) {
  return y1 + (y2 - y1) * (Fz / Fz_nom - 1);
}

// The characteristics at load Fz (clamped to [0, Fz_max]) on a road of
// friction mu: the forces FM and FS scale with mu / mu0.
LoadedCurves at_load(const Coefficients& c, double Fz, double mu);

// Rill's generalized characteristic F(s) for s >= 0 and F(s)/s (the limit
// dF0 at s = 0), which the combined-slip split needs without dividing by 0.
struct CurveValue {
  double F = 0;
  double F_over_s = 0;
};
CurveValue characteristic(const Curve& c, double s);

// Combined slip (Rill sec. 3.3.4): the slips normalized by
// sx_hat = sMx/(sMx+sMy) + (FMx/dF0x)/(FMx/dF0x + FMy/dF0y) (and y alike)
// give the generalized slip s = |(sx/sx_hat, sy/sy_hat)|, the generalized
// curve (dF0, sM, FM, sS, FS as the ellipse of the x and y values along
// the direction of the normalized slip) gives F(s), and Fx, Fy = F times the
// direction's cosines.  `sy` is TMeasy's lateral slip (-tan(alpha) plus the
// camber slip).  The curves must be those of a load > 0 (at_load(Fz > 0)).
struct Combined {
  double Fx = 0, Fy = 0;
  double s = 0;         // generalized slip
  double F_over_s = 0;  // F(s)/s of the generalized curve, N
  double sx_hat = 1, sy_hat = 1;  // the normalizing slips
  Curve generalized;    // the curve along the current slip direction
};
Combined combined_forces(const LoadedCurves& curves, double sx, double sy);

// Pneumatic trail over contact length at lateral slip sy (Rill sec. 3.3.3):
// n0/L at 0, a sign change at sy0, zero from syE on, smooth in between.
using plugins::tire_common::trail_over_length;

// Contact length L = 2 sqrt(r0 dz) of a tire deflected by dz (Rill sec. 3.2).
inline double contact_length(double r0, double dz) { return dz > 0 ? 2 * std::sqrt(r0 * dz) : 0.0; }

// Normal force from the radial deflection dz (m, > 0 compressed) and its
// rate (m/s); never pulls.  The deflection at load Fz (static, no damping) is
// static_deflection().
double vertical_force(const Vertical& v, double dz, double dz_rate);
double static_deflection(const Vertical& v, double Fz);

// Dynamic rolling radius r_D = 2/3 r0 + 1/3 r_S, r_S = r0 - dz the loaded
// radius (Rill sec. 3.2.3, the approximation for radial tires).
inline double dynamic_radius(double r0, double dz) { return r0 - dz / 3; }

// Lateral slip from camber: the spin Omega sin(gamma) about the contact
// normal deflects the tread across the patch.  For a brush-type patch the
// mean lateral deflection is that of a lateral slip L/6 * Omega sin(gamma) /
// v (derived for Motive from the deflection profile (L^2/4 - xi^2)/2 of a pure
// spin against s (L/2 - xi) of a pure slip; cf. Rill sec. 3.3.5 on camber
// and bore slip).  `v_ref` is r_D |Omega| + v_N.
inline double camber_slip(double L, double omega, double gamma, double v_ref) {
  return -(L / 6) * omega * std::sin(gamma) / v_ref;
}

// Steady-state forces at the given kinematics, load and road friction mu:
// Fx, Fy from the combined characteristic of (kappa, -tan(alpha) + camber
// slip), Mz = -n Fy with the trail n = (n/L)(sy) L, My the rolling resistance
// fr Fz r opposing the spin (smoothed over |r Omega| < 0.1 m/s), Fz passed
// through.  `dz` is the tire deflection (for L and r_D).
// `detail`, when given, receives what the tire dynamics need.
struct Detail {
  Combined combined;
  double trail = 0;       // pneumatic trail n, m
  double v_ref = 0;       // r_D |Omega| + v_N, m/s
  double camber_slip = 0; // lateral slip from camber
};
Forces evaluate(const Coefficients& c, const Kinematics& k, double dz, double mu, Detail* detail = nullptr);

// TMeasy's slips from velocities in K (Rill sec. 3.3.1), regularized by the
// small velocity v_N so that they stay finite at standstill.
struct Slips {
  double kappa = 0;
  double alpha = 0;
  double v_ref = 0;  // r_D |Omega| + v_N, m/s
};
inline Slips slips(double vx, double vy, double omega, double r_dyn, double v_N = 0.01) {
  const double v_ref = r_dyn * std::fabs(omega) + v_N;
  return {(r_dyn * omega - vx) / v_ref, std::atan(vy / v_ref), v_ref};
}

// First-order tire dynamics (Rill sec. 3.5): the tread's deflection e
// (xe or ye) behind a spring c and damper d in series with the steady
// characteristic, linearized as F = -K (v + e_dot) / v_ref with K = F(s)/s
// (N) along the direction, v (m/s) the slip velocity of the contact point
// (vx - r_D Omega, or vy), v_ref = r_D |Omega| + v_N.  Rill's
//   (d + K / v_ref) e_dot = -(K / v_ref) v - c e
// lets the spring relax at the rate c v_ref / K, i.e. over the relaxation
// length K / c travelled at v_ref, which includes the fictitious v_N: a
// standing tire held by a force then creeps at F v_N / K.  Motive
// relaxes over the distance actually rolled instead (v_roll = r_D |Omega|
// in the spring term), so that a standing tire sticks:
//   (d v_ref + K) e_dot = -K v - c e v_roll,
// identical to Rill's once r_D |Omega| >> v_N.  (Rill's TMeasy 5 has a
// dedicated stand-still model; this is a simpler stand-in.)  The dynamic
// force is c e + d e_dot.
// A locked wheel that slides (Omega = 0, the patch sliding at v_s) must
// relax too: there the tread runs through the patch at the sliding speed,
// and with v_roll = 0 the spring would never relax, its force would climb to
// the clamp at the maximum FM and the damper would add about FS: a locked
// wheel braking with FM + FS instead of FS (issue 14, item 5).  So v_roll
// below is relaxation_speed(), which is r_D |Omega| when rolling and tends to
// v_ref when sliding; the steady force is then F(s) (1 + v_N / (r_D |Omega| +
// v_s)), F(s) to within v_N over the speed, and a standing tire (both speeds
// below v_N) still sticks.
// The speed at which the tread relaxes, m/s: v_ref (r_D |Omega| + v_s) /
// (v_ref + v_s), with v_roll = r_D |Omega| and v_s the patch's sliding speed.
inline double relaxation_speed(double v_roll, double v_slide, double v_ref) {
  return v_ref * (v_roll + v_slide) / (v_ref + v_slide);
}
inline double deflection_rate(double e, double v, double c, double d, double K, double v_ref, double v_roll) {
  return -(K * v + c * e * v_roll) / (d * v_ref + K);
}
// One implicit Euler step of the same equation, stable for any h.
inline double deflection_step(double e, double v, double c, double d, double K, double v_ref, double v_roll,
                              double h) {
  const double den = d * v_ref + K;
  return (e - h * K * v / den) / (1 + h * c * v_roll / den);
}

}  // namespace motive::tmeasy
