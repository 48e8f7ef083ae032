// The 1989 Magic Formula: E. Bakker, H.B. Pacejka, L. Lidner, "A New Tire
// Model with an Application in Vehicle Dynamics Studies", SAE 890087 (1989),
// as its coefficients a0..a13 (lateral), b0..b10 (longitudinal) and c0..c17
// (aligning) define it, in the paper's units: Fz in kN, longitudinal slip in
// percent, slip and camber angles in degrees, forces in N, moment in N m.
//
//   Y(X) = D sin(C atan(B X1 - E (B X1 - atan(B X1)))) + Sv,  X1 = X + Sh
//
//   lateral:      C = a0, D = a1 Fz^2 + a2 Fz, BCD = a3 sin(2 atan(Fz / a4)) (1 - a5 |g|),
//                 E = a6 Fz + a7, Sh = a8 g + a9 Fz + a10, Sv = a11 g Fz + a12 Fz + a13
//   longitudinal: C = b0, D = b1 Fz^2 + b2 Fz, BCD = (b3 Fz^2 + b4 Fz) exp(-b5 Fz),
//                 E = b6 Fz^2 + b7 Fz + b8, Sh = b9 Fz + b10, Sv = 0
//   aligning:     C = c0, D = c1 Fz^2 + c2 Fz, BCD = (c3 Fz^2 + c4 Fz) (1 - c6 |g|) exp(-c5 Fz),
//                 E = (c7 Fz^2 + c8 Fz + c9) (1 - c10 |g|), Sh = c11 g + c12 Fz + c13,
//                 Sv = (c14 Fz^2 + c15 Fz) g + c16 Fz + c17
//
// Sign: the paper's slip angle is positive when the wheel moves to the right
// of its heading (its positive BCD then gives a force to the left): the
// opposite of Motive's alpha (tire_contact.h), negated at the boundary; its
// outputs are then ISO Fy and Mz.  The paper has no combined-slip law: the
// pure-slip forces are limited to the friction ellipse (Fx/Dx)^2 + (Fy/Dy)^2
// <= 1, keeping the direction of the pure-slip resultant (Motive's choice,
// not the paper's; the friction ellipse is the classic bound on combined
// tire forces).
//
// Chrono's limits (Inputs::chrono_limits, Pac89Tire's default, "Slip
// Curve": "chrono"): Chrono::Vehicle's ChPac89Tire (release 9/10) limits
// kappa to [-1, 1] (+-100 %), the slip angle to +-(pi/2 - 0.001) and the
// camber to +-3 deg before the formula, and the shifted slip angle
// X1 = alpha + Sh of Fy and Mz to +-89.5 deg.  Off (the default of Inputs,
// "full"): the curves at the slips as they come.
#pragma once

#include <cmath>

namespace motive::pac89 {

struct Coefficients {
  double a[14] = {};
  double b[11] = {};
  double c[18] = {};
};

struct Inputs {
  double Fz = 0;     // N, > 0
  double kappa = 0;  // -
  double alpha = 0;  // rad, Motive's sign
  double gamma = 0;  // rad
  double friction_scale = 1;  // road friction over the friction of the measurement; scales D
  bool chrono_limits = false;  // Chrono's limits (see above); false: none
};

// ChPac89Tire's bounds (see above), in the paper's units where they act.
constexpr double kChronoKappaLimit = 1.0;              // -
constexpr double kChronoAlphaLimit = M_PI / 2 - 0.001;  // rad
constexpr double kChronoCamberLimit = 3.0;              // deg
constexpr double kChronoShiftedAlphaLimit = 89.5;       // deg

struct Forces {
  double Fx = 0, Fy = 0, Mz = 0;  // N, N, N m (ISO)
};

// One curve's factors at a load (the paper's B, C, D, E, Sh, Sv).
struct Curve {
  double B = 0, C = 0, D = 0, E = 0, Sh = 0, Sv = 0;
  double operator()(double x) const;  // Y(x) in the paper's units
};
Curve lateral(const Coefficients& k, double Fz_kN, double gamma_deg);
Curve longitudinal(const Coefficients& k, double Fz_kN);
Curve aligning(const Coefficients& k, double Fz_kN, double gamma_deg);

Forces evaluate(const Coefficients& k, const Inputs& in);

}  // namespace motive::pac89
