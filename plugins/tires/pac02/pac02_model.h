// The PAC2002 Magic Formula (MF-Tyre 5.2): steady-state forces and moments
// of a tire from its slips, load and camber.
//
// Equations: H.B. Pacejka, "Tire and Vehicle Dynamics", 2nd ed. (2006),
// sec. 4.3.2 (eqs. 4.E1-4.E78, the MF 5.2 / PAC2002 set), and MSC ADAMS/Tire
// "Using the PAC2002 Tire Model" (pure slip Fx0, Fy0, Mz0; combined slip
// weighting functions Gxa, Gyk; Mx, My).  Inflation pressure and the MF 6.x
// extensions are not modelled.
//
// Turn slip: Pacejka's turn-slip factors zeta_0..zeta_8 (2006, sec. 4.3.3)
// need the PDXP, PKYP, PDYP, PHYP, PECP, QDTP, QCRP, QBRP, QDRP coefficients,
// which none of the corpus's PAC2002 property files give (only Chrono's
// MF 6.1/6.2 JSON sets do, which Pac02Tire does not read).  So this is the
// no-turn-slip limit of the equations, every zeta = 1 (the book's choice for
// steady-state evaluation without path curvature): each factor is simply
// left out (pac02_model.cpp marks where they would enter).  A file that gives
// turn-slip coefficients gets a warning that they are not used.
//
// Validity ranges ([LONG_SLIP_RANGE], [SLIP_ANGLE_RANGE],
// [INCLINATION_ANGLE_RANGE], [VERTICAL_FORCE_RANGE]): the inputs are limited
// to them before the formula is evaluated, as the MF-Tyre/PAC2002 manuals
// state the ranges are used ("bounds for the effective slip / camber / wheel
// load as used in the MF 2002 equations"), so the forces beyond a range are
// those at its bound, with one exception at low load: below FZMIN the
// formula is evaluated at FZMIN and every force and moment is scaled by
// Fz / FZMIN, so that they vanish linearly with the load instead of staying
// at the value at FZMIN (I. Besselink's MF5ss_eval, TU Eindhoven 2015, does
// the same).  A slip range that does not reach past 0 on both sides (a
// braking-only fit, KPUMAX = 0, the corpus's FEDA files) would remove the
// other direction's force altogether; such a range is widened to the
// symmetric one of its larger bound (pac02_params.cpp warns).
//
// Mounting side ("TYRESIDE"): a tire measured as LEFT and mounted on the
// right is the mirror image of the measured one about the wheel's x-z plane
// (the MF-Tyre convention): Fy, Mx and Mz change sign and are evaluated at
// -alpha and -gamma, Fx and My are those at -alpha and -gamma
// (Inputs::mirrored).  The ranges are the measured tire's, applied to the
// mirrored inputs.
//
// Chrono's slip limits (Inputs::chrono_slip_limits, Pac02Tire's default,
// "Slip Curve": "chrono"): Chrono::Vehicle's ChPac02Tire (release 9/10)
// limits kappa to [-1, 1] and alpha to +-(pi/2 - 0.01) before the formula,
// and the Magic Formula's arguments X1 = Bx kx and Y1 = By ay of Fx0 and Fy0
// to +-(pi/2 - 0.01) (kChronoArgumentLimit): past the slip where B x reaches
// that bound (just past the peak on the corpus's sets), Fx0 and Fy0 stay at
// their value there instead of falling along the fitted curve.  The limited
// Fx0, Fy0 then enter the combined-slip weighting and Mz as usual; the
// trail's and the weighting functions' own arguments are not limited (nor
// are they in ChPac02Tire).  Off (the default of Inputs, "Slip Curve":
// "full"): the file's whole curve, as the PAC2002 manual evaluates it.
//
// Sign convention: ISO-W as in the TNO/ADAMS .tir files (x forward, y left,
// z up).  The slip angle is tan(alpha) = vy / |vx| (positive when the wheel
// moves to the left of its heading), the convention the files' coefficients
// are fitted in (PKY1 < 0, so Fy < 0 for alpha > 0).  This is Motive's alpha
// (tire_contact.h), so no sign change is needed at the boundary; the book's
// adapted-SAE alpha has the opposite sign and positive PKY1.
#pragma once

#include <cmath>

namespace motive::pac02 {

// Every coefficient a PAC2002 property file gives, as named there; SI.
// Defaults are those of an absent key: 0, scaling factors 1.
struct Coefficients {
  // [DIMENSION], [VERTICAL], [MODEL]
  double R0 = 0;      // UNLOADED_RADIUS, m
  double Fz0 = 0;     // FNOMIN, N
  double Vref = 16.7; // LONGVL, m/s (rolling resistance speed reference)

  // [SCALING_COEFFICIENTS]
  double LFZO = 1, LCX = 1, LMUX = 1, LEX = 1, LKX = 1, LHX = 1, LVX = 1, LGAX = 1;
  double LCY = 1, LMUY = 1, LEY = 1, LKY = 1, LHY = 1, LVY = 1, LGAY = 1;
  double LTR = 1, LRES = 1, LGAZ = 1, LXAL = 1, LYKA = 1, LVYKA = 1, LS = 1;
  double LSGKP = 1, LSGAL = 1, LMX = 1, LVMX = 1, LMY = 1;

  // [LONGITUDINAL_COEFFICIENTS]
  double PCX1 = 0, PDX1 = 0, PDX2 = 0, PDX3 = 0, PEX1 = 0, PEX2 = 0, PEX3 = 0, PEX4 = 0;
  double PKX1 = 0, PKX2 = 0, PKX3 = 0, PHX1 = 0, PHX2 = 0, PVX1 = 0, PVX2 = 0;
  double RBX1 = 0, RBX2 = 0, RCX1 = 0, REX1 = 0, REX2 = 0, RHX1 = 0;
  double PTX1 = 0, PTX2 = 0, PTX3 = 0;

  // [LATERAL_COEFFICIENTS]
  double PCY1 = 0, PDY1 = 0, PDY2 = 0, PDY3 = 0, PEY1 = 0, PEY2 = 0, PEY3 = 0, PEY4 = 0;
  double PKY1 = 0, PKY2 = 0, PKY3 = 0, PHY1 = 0, PHY2 = 0, PHY3 = 0;
  double PVY1 = 0, PVY2 = 0, PVY3 = 0, PVY4 = 0;
  double RBY1 = 0, RBY2 = 0, RBY3 = 0, RCY1 = 0, REY1 = 0, REY2 = 0, RHY1 = 0, RHY2 = 0;
  double RVY1 = 0, RVY2 = 0, RVY3 = 0, RVY4 = 0, RVY5 = 0, RVY6 = 0;
  double PTY1 = 0, PTY2 = 0;

  // [ALIGNING_COEFFICIENTS]
  double QBZ1 = 0, QBZ2 = 0, QBZ3 = 0, QBZ4 = 0, QBZ5 = 0, QBZ9 = 0, QBZ10 = 0;
  double QCZ1 = 0, QDZ1 = 0, QDZ2 = 0, QDZ3 = 0, QDZ4 = 0, QDZ6 = 0, QDZ7 = 0, QDZ8 = 0, QDZ9 = 0;
  double QEZ1 = 0, QEZ2 = 0, QEZ3 = 0, QEZ4 = 0, QEZ5 = 0, QHZ1 = 0, QHZ2 = 0, QHZ3 = 0, QHZ4 = 0;
  double SSZ1 = 0, SSZ2 = 0, SSZ3 = 0, SSZ4 = 0;

  // [OVERTURNING_COEFFICIENTS], [ROLLING_COEFFICIENTS]
  double QSX1 = 0, QSX2 = 0, QSX3 = 0;
  double QSY1 = 0, QSY2 = 0, QSY3 = 0, QSY4 = 0;

  // validity ranges, the inputs are limited to (see above); absent: no limit
  double KPUMIN = -HUGE_VAL, KPUMAX = HUGE_VAL;  // [LONG_SLIP_RANGE], -
  double ALPMIN = -HUGE_VAL, ALPMAX = HUGE_VAL;  // [SLIP_ANGLE_RANGE], rad
  double CAMMIN = -HUGE_VAL, CAMMAX = HUGE_VAL;  // [INCLINATION_ANGLE_RANGE], rad
  double FZMIN = 0, FZMAX = HUGE_VAL;            // [VERTICAL_FORCE_RANGE], N
};

struct Inputs {
  double Fz = 0;     // N, > 0
  double kappa = 0;  // longitudinal slip, -
  double alpha = 0;  // rad, ISO-W sign (see above)
  double gamma = 0;  // camber (inclination), rad
  double vx = 0;     // wheel centre speed along x, m/s (rolling resistance)
  // road friction over the friction the file was measured on: multiplies LMUX, LMUY
  double friction_scale = 1;
  bool combined = true;  // false: pure-slip forces only (USE_MODE 3)
  // mounted on the other side than the data were measured on: the mirror
  // image of the measured tire (see above)
  bool mirrored = false;
  // Chrono's slip limits (see above); false: the full curve
  bool chrono_slip_limits = false;
};

// The bound of kappa and of the arguments B x with chrono_slip_limits.
constexpr double kChronoKappaLimit = 1.0;
constexpr double kChronoArgumentLimit = M_PI / 2 - 0.01;

struct Forces {
  double Fx = 0, Fy = 0;       // N
  double Mx = 0, My = 0, Mz = 0;  // N m
};

// Quantities of the evaluation the tire plugin and the tests use, at the
// limited inputs (below FZMIN the stiffnesses scale with Fz / FZMIN as the
// forces do; mirroring leaves them unchanged).
struct Detail {
  double Kx = 0;  // longitudinal slip stiffness dFx0/dkappa at zero slip, N
  double Ky = 0;  // cornering stiffness dFy0/dalpha at zero slip, N/rad (ISO-W: < 0)
  double mux = 0, muy = 0;  // peak friction coefficients
  double trail = 0;         // pneumatic trail t, m
};

// Steady-state forces at the wheel's contact point (sec. 4.3.2).
Forces evaluate(const Coefficients& c, const Inputs& in, Detail* detail = nullptr);

// Relaxation lengths of the contact-patch slip states (MSC ADAMS/Tire
// PAC2002 manual, "transient behaviour"; Pacejka 2006, sec. 7.2 for the
// first-order slip model they enter):
//   sigma_kappa = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) R0 / Fz0' LSGKP
//   sigma_alpha = PTY1 sin(2 atan(Fz / (PTY2 Fz0'))) (1 - PKY3 |gamma|) R0 LFZO LSGAL
// Both 0 when the file gives no PTX/PTY.
struct Relaxation {
  double sigma_kappa = 0, sigma_alpha = 0;  // m
};
Relaxation relaxation_lengths(const Coefficients& c, double Fz, double gamma);

}  // namespace motive::pac02
