// TMsimple, W. Hirschberg's (TU Graz) reduction of the TMeasy handling tire
// to three numbers per direction (TMeasy: W. Hirschberg, G. Rill,
// H. Weinfurter, "Tire model TMeasy", Vehicle System Dynamics 45 suppl. 1,
// 2007; G. Rill, "Road Vehicle Dynamics", CRC 2011, sec. 3.3).
//
// Each direction's force over its slip s is
//   F(s) = K sin(B (1 - exp(-|s| / A))) sign(s)
// with K, B, A fixed by the initial slope dF0, the maximum FM and the sliding
// force FS (FS <= FM):
//   K = FM                      (the sine's peak, reached where B (1 - e) = pi/2)
//   B = pi - asin(FS / FM)      (K sin(B) = FS as s -> infinity; B >= pi/2)
//   A = K B / dF0               (dF/ds at 0 = K B / A)
// Each number depends on the load through Rill's quadratic through the data
// at the nominal load and at its double (as TMeasy's, Road Vehicle Dynamics, sec. 3.3):
//   X(Fz) = (2 X1 - X2/2) q + (X2/2 - X1) q^2,  q = Fz / Fz_nom,
// the load being capped at Fz_max.  FM and FS scale with the road's friction
// over the data's mu0.
//
// Combined slip: both characteristics are evaluated at the magnitude of the
// slip vector s = |(sx, sy)| and share it by direction, Fx = Fx(s) sx / s,
// Fy = Fy(s) sy / s (cf. Rill's generalized slip, sec. 3.3, here with equal
// normalizations in x and y), so (Fx / FMx)^2 + (Fy / FMy)^2 <= 1: the force stays in
// the friction ellipse of the two maxima.
//
// Slips here: sx = kappa (> 0 drives), sy in Pacejka's sign (sy > 0 gives
// Fy > 0, i.e. sy = -tan(alpha) with Motive's alpha).
//
// Aligning moment: TMsimple has none of its own (nor have Chrono's TMsimple
// files data for one).  Motive gives it TMeasy's pneumatic trail, Mz = -n Fy
// (Rill, "Road Vehicle Dynamics", sec. 3.3.3), n = (n/L)(sy) L with the
// contact length L = 2 sqrt(r0 dz) (Rill sec. 3.2) and
//   n/L = n0/L [(1 - w)(1 - s) + w (1 - (3 - 2 s) s^2)]        |sy| <= sy0,
//   n/L = -n0/L (1 - w) (|sy| - sy0) / sy0 z^2                  sy0 < |sy| <= syE,
//   n/L = 0                                                      |sy| > syE,
// s = |sy| / sy0, w = sy0 / syE, z = (syE - |sy|) / (syE - sy0): n0/L at zero
// slip, falling to 0 at sy0, negative beyond (the moment turns over), 0 once
// the patch slides.  The three numbers are estimated (estimated_trail()).
#pragma once

#include "pneumatic_trail.h"

namespace motive::tmsimple {

// One direction's data at one load.
struct Curve {
  double dF0 = 0;  // initial slope dF/ds, N
  double FM = 0;   // maximum force, N
  double FS = 0;   // sliding force, N
};

struct Shape {
  double K = 0, B = 0, A = 0;
};

struct Coefficients {
  double Fz_nom = 0;   // N
  double Fz_max = 0;   // N
  double mu0 = 0.8;    // friction the data were measured on
  Curve x[2], y[2];    // at [Fz_nom, 2 Fz_nom]
  double rolling_resistance = 0.015;  // -, My = fr Fz r_e
};

// The quadratic of two values X1 at Fz_nom and X2 at 2 Fz_nom, at load Fz.
double at_load(double X1, double X2, double Fz, double Fz_nom);
// The direction's curve at load Fz (capped at Fz_max), FM and FS times mu / mu0.
Curve curve_at(const Coefficients& c, const Curve (&data)[2], double Fz, double mu);
Shape shape(const Curve& curve);
// F(s) of the shape.
double force(const Shape& k, double s);

struct Forces {
  double Fx = 0, Fy = 0;  // N
};
// Combined forces at slips sx, sy (Pacejka's sign).
Forces combined(const Shape& x, const Shape& y, double sx, double sy);

// The pneumatic trail's parameters at one load (see above; pneumatic_trail.h).
using Trail = plugins::tire_common::Trail;

// Estimate from the lateral characteristic y at load Fz (no data in the
// files).  From Rill's "engineer's guess" TMeasy patterns (tmsimple_estimate.h
// cites it), which give for car and truck tires alike n0/L = 0.178 at the
// nominal load and 0.19 at its double (linear in the load, capped at Fz_max;
// 1/6 at zero load, the brush model's trail a/3 of the half length a,
// Pacejka 2006, sec. 3.2), and place the sign change at 1.1 times the slip
// of the lateral force's maximum and the end where the force is the sliding
// force:
//   sy0 = 1.1 sM, sM = -A ln(1 - pi / (2 B))   (where B (1 - exp(-s/A)) = pi/2)
//   syE = 4.6 A                                 (exp(-s/A) = 1 %: within 1 % of FS)
// with sy0 at most 0.8 syE (FS -> FM has no finite maximum).
Trail estimated_trail(const Coefficients& c, const Shape& y, double Fz);
// n/L at lateral slip sy.
using plugins::tire_common::trail_over_length;
// Contact length of a tire of radius r0 deflected by dz, m.
double contact_length(double r0, double dz);

}  // namespace motive::tmsimple
