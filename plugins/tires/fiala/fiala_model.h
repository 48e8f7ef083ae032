// The Fiala tire (E. Fiala, "Seitenkraefte am rollenden Luftreifen", VDI-Z 96,
// 1954): the brush model with a parabolic pressure distribution, as written in
// Pacejka, "Tire and Vehicle Dynamics", 3rd ed., sec. 3.2 (brush model, pure
// and combined slip) and in the MSC ADAMS/Tire "Fiala tire model" manual
// (cornering stiffness CALPHA, longitudinal slip stiffness CSLIP, friction
// falling from UMAX at zero slip to UMIN at full slip).
//
// With the normalized slips (the brush model's theta sigma, Pacejka sec. 3.2)
//   psi_x = CSLIP kappa / (3 mu Fz),  psi_y = CALPHA tan(alpha_P) / (3 mu Fz),
//   psi = |(psi_x, psi_y)|,
// the resultant force is mu Fz (1 - (1 - psi)^3) below full sliding (psi < 1)
// and mu Fz beyond, directed along (psi_x, psi_y); in pure cornering this is
// ADAMS's Fy = mu Fz (1 - H^3), H = 1 - CALPHA |tan alpha| / (3 mu Fz), with
// full sliding from alpha_sl = atan(3 mu Fz / CALPHA).  The aligning moment
// is the brush model's mu Fz a psi_y (1 - psi)^3 (trail a / 3 at zero slip,
// zero at full sliding), a the half contact length.  The friction
// mu = UMAX - (UMAX - UMIN) min(1, sqrt(kappa^2 + tan^2 alpha)) follows the
// ADAMS manual ("comprehensive slip").
//
// Slips here carry Motive's sign (tire_contact.h): kappa > 0 drives, alpha > 0
// when the wheel moves to its left (then Fy < 0); alpha_P = -alpha inside.
//
// adams_forces() is the other form, the one Chrono's Fiala files were fitted
// for (Chrono::Vehicle ChFialaTire, release 9/10, after the MSC ADAMS/Tire
// Fiala manual): no combination of the slips, each force from its own,
//   Fx = C_kappa kappa                                 for |kappa| < kappa_c = U Fz / (2 C_kappa),
//   Fx = sgn(kappa) (U Fz - (U Fz)^2 / (4 |kappa| C_kappa))  beyond;
//   H  = 1 - C_alpha |tan alpha| / (3 U Fz),
//   Fy = -U Fz (1 - H^3) sgn(alpha),  Mz = U Fz W (1 - H) H^3 sgn(alpha)
//                                                     for |alpha| <= alpha_c = atan(3 U Fz / C_alpha),
//   Fy = -U Fz sgn(alpha),            Mz = 0          beyond,
// with U the friction at the comprehensive slip (friction()) and W the
// file's "Width": in Mz a length fitted to the moment (the trail at zero
// slip is W / 3), not the section width.
#pragma once

namespace motive::fiala {

struct Coefficients {
  double C_kappa = 0;  // CSLIP, dFx/dkappa at zero slip, N
  double C_alpha = 0;  // CALPHA, dFy/dtan(alpha) at zero slip, N/rad
  double mu_min = 0;   // UMIN, friction at full slip
  double mu_max = 0;   // UMAX, friction at zero slip
};

struct Forces {
  double Fx = 0, Fy = 0, Mz = 0;  // N, N, N m, in the contact frame K
};

// Friction at the comprehensive slip sqrt(kappa^2 + tan^2 alpha), scaled by
// `mu_scale` (terrain friction over the file's).
double friction(const Coefficients& c, double kappa, double tan_alpha, double mu_scale);

// Steady forces at load Fz > 0, slips kappa and tan(alpha) (Motive's sign),
// friction mu and half contact length a.
Forces steady_forces(const Coefficients& c, double Fz, double kappa, double tan_alpha, double mu, double a);

// The ADAMS-style Fiala forces (above) at load Fz > 0, slip ratio kappa,
// slip angle alpha (rad, Motive's sign), friction U and Mz length W.
Forces adams_forces(const Coefficients& c, double Fz, double kappa, double alpha, double U, double W);

// Half contact length of the deflected circle, m: half the chord the ground
// cuts from the unloaded circle of radius r0 pressed in by `deflection`.
double half_contact_length(double r0, double deflection);

}  // namespace motive::fiala
