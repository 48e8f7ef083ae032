// The Magic Formula 6.1 (MF-Tyre 6.1 / 6.2 steady state): forces and moments
// of a tire from its slips, load, camber and inflation pressure.
//
// Equations: H.B. Pacejka, "Tire and Vehicle Dynamics", 3rd ed. (2012),
// sec. 4.3.2, eqs. 4.E1-4.E78 (pure slip Fx0, Fy0, Mz0; combined slip by the
// weighting functions Gxa, Gyk; Mx 4.E69, My 4.E70), which include the
// inflation pressure terms of I.J.M. Besselink, A.J.C. Schmeitz, H.B. Pacejka,
// "An improved Magic Formula/Swift tyre model that can handle inflation
// pressure changes", Vehicle System Dynamics 48 S1 (2010) 337-352:
//   dpi = (p - NOMPRES) / NOMPRES
// enters Kx (PPX1, PPX2), mux (PPX3, PPX4), Ky (PPY1, PPY2), muy (PPY3,
// PPY4), the camber stiffness (PPY5), the trail (PPZ1), the residual moment
// (PPZ2) and Mx (PPMX1).  MF 6.2 changes the vertical and structural model
// (Q_FCY2, Q_CAM*, Q_FYS*), not these steady-state equations, so FITTYP 61
// and 62 files are evaluated alike.  The 6.1 additions over PAC2002
// (pac02_model.h) that matter: the camber stiffness Kyg0 (PKY6, PKY7)
// through SHy instead of PHY3, PKY4 and PKY5 in Ky, PEY5, RBX3, RBY4,
// QBZ6, QDZ10, QDZ11, the Mx terms QSX4-QSX14 and My's QSY5-QSY8, and the
// degressive friction scaling lambda'mu = A lambda*mu / (1 + (A-1) lambda*mu),
// A = 10 (4.E8), on the vertical shifts.
//
// Slip angle: the MF 6.1 equations use alpha* = tan(alpha) sgn(vx) and
// gamma* = sin(gamma) (4.E3, 4.E4).  Speed: vx enters only My; LMUV
// (friction decay with slip speed) is 1.
//
// Turn slip (Pacejka 2012 sec. 4.3.3, eqs. 4.76-4.106; MF-Tyre 6.1), on
// when the file gives its coefficients ([TURNSLIP_COEFFICIENTS]), else
// every zeta_i = 1.  On, the spin
//   phi = -(psi_dot - (1 - eps_gamma) Omega sin(gamma)) / Vc,
//   eps_gamma = PECP1 (1 + PECP2 dfz)   (4.90)
// reduces Fx (zeta_1), the peak and shifts of Fy (zeta_2), Ky (zeta_3), the
// trail (zeta_5) and the residual stiffness (zeta_6), and camber acts on Fy
// through the spin force SHyphi (zeta_0 = 0, zeta_4 = 1 + SHyphi -
// SVyg / Ky'; KyRphi0 = Kyg0 / (1 - eps_gamma), 4.80-4.89), which at small
// spin gives back the camber thrust Kyg0 gamma* of the no-turn-slip form.
// The path curvature psi_dot / Vc is not an input here (the contact patch
// has no yaw rate), so phi is the camber spin alone and the turn-slip
// moment factors zeta_7 and zeta_8 (of the path curvature phi_t) are 1.
// Signs: ISO-W, Omega > 0 rolling forward (tire_contact.h's omega).
//
// An MF 5.2 file (FITTYP 5 or 6: the corpus's FEDA set) is evaluated by the
// same MF 6.1 equations, its absent 6.1 coefficients 0 except PKY4 = 2
// (the 5.2 Ky, sin(2 atan(Fz / (PKY2 Fz0')))) and NOMPRES (dpi = 0).  Its
// 5.2-only terms (PHY3, QBZ4; Mx in QSX1-QSX3 only) then differ from
// PAC2002: Pac02Tire is the 5.2 model; mf_params.cpp warns.
//
// Validity ranges, mounting side, low load: as Pac02Tire (pac02_model.h):
// kappa, alpha, gamma and the pressure are limited to the file's ranges,
// Fz to FZMAX; below FZMIN (> 0) the model is evaluated at FZMIN and every
// force and moment scaled by Fz / FZMIN.  Sign convention ISO-W (x forward,
// y left, z up), alpha positive when the wheel moves to its left (files fit
// PKY1 < 0), Motive's alpha (tire_contact.h).
#pragma once

#include <cmath>

namespace motive::mf61 {

// The coefficients an MF 6.1 / 6.2 property file gives, named as there; SI.
// Defaults: an absent key's (0, scaling factors 1, PKY4 2).
struct Coefficients {
  // [DIMENSION], [VERTICAL], [MODEL], [OPERATING_CONDITIONS]
  double R0 = 0;        // UNLOADED_RADIUS, m
  double Fz0 = 0;       // FNOMIN, N
  double Vref = 16.7;   // LONGVL, m/s
  double p0 = 0;        // NOMPRES, Pa (0: no pressure dependence)

  // [SCALING_COEFFICIENTS]
  double LFZO = 1, LCX = 1, LMUX = 1, LEX = 1, LKX = 1, LHX = 1, LVX = 1;
  double LCY = 1, LMUY = 1, LEY = 1, LKY = 1, LKYC = 1, LKZC = 1, LHY = 1, LVY = 1;
  double LTR = 1, LRES = 1, LXAL = 1, LYKA = 1, LVYKA = 1, LS = 1, LMX = 1, LVMX = 1, LMY = 1;

  // [LONGITUDINAL_COEFFICIENTS]
  double PCX1 = 0, PDX1 = 0, PDX2 = 0, PDX3 = 0, PEX1 = 0, PEX2 = 0, PEX3 = 0, PEX4 = 0;
  double PKX1 = 0, PKX2 = 0, PKX3 = 0, PHX1 = 0, PHX2 = 0, PVX1 = 0, PVX2 = 0;
  double PPX1 = 0, PPX2 = 0, PPX3 = 0, PPX4 = 0;
  double RBX1 = 0, RBX2 = 0, RBX3 = 0, RCX1 = 0, REX1 = 0, REX2 = 0, RHX1 = 0;

  // [LATERAL_COEFFICIENTS]
  double PCY1 = 0, PDY1 = 0, PDY2 = 0, PDY3 = 0, PEY1 = 0, PEY2 = 0, PEY3 = 0, PEY4 = 0, PEY5 = 0;
  double PKY1 = 0, PKY2 = 0, PKY3 = 0, PKY4 = 2, PKY5 = 0, PKY6 = 0, PKY7 = 0;
  double PHY1 = 0, PHY2 = 0, PVY1 = 0, PVY2 = 0, PVY3 = 0, PVY4 = 0;
  double PPY1 = 0, PPY2 = 0, PPY3 = 0, PPY4 = 0, PPY5 = 0;
  double RBY1 = 0, RBY2 = 0, RBY3 = 0, RBY4 = 0, RCY1 = 0, REY1 = 0, REY2 = 0, RHY1 = 0, RHY2 = 0;
  double RVY1 = 0, RVY2 = 0, RVY3 = 0, RVY4 = 0, RVY5 = 0, RVY6 = 0;

  // [ALIGNING_COEFFICIENTS]
  double QBZ1 = 0, QBZ2 = 0, QBZ3 = 0, QBZ5 = 0, QBZ6 = 0, QBZ9 = 0, QBZ10 = 0;
  double QCZ1 = 0, QDZ1 = 0, QDZ2 = 0, QDZ3 = 0, QDZ4 = 0, QDZ6 = 0, QDZ7 = 0, QDZ8 = 0, QDZ9 = 0;
  double QDZ10 = 0, QDZ11 = 0;
  double QEZ1 = 0, QEZ2 = 0, QEZ3 = 0, QEZ4 = 0, QEZ5 = 0, QHZ1 = 0, QHZ2 = 0, QHZ3 = 0, QHZ4 = 0;
  double PPZ1 = 0, PPZ2 = 0;
  double SSZ1 = 0, SSZ2 = 0, SSZ3 = 0, SSZ4 = 0;

  // [OVERTURNING_COEFFICIENTS], [ROLLING_COEFFICIENTS]
  double QSX1 = 0, QSX2 = 0, QSX3 = 0, QSX4 = 0, QSX5 = 0, QSX6 = 0, QSX7 = 0, QSX8 = 0, QSX9 = 0;
  double QSX10 = 0, QSX11 = 0, QSX12 = 0, QSX13 = 0, QSX14 = 0, PPMX1 = 0;
  double QSY1 = 0, QSY2 = 0, QSY3 = 0, QSY4 = 0, QSY5 = 0, QSY6 = 0, QSY7 = 0, QSY8 = 0;

  // [TURNSLIP_COEFFICIENTS]; turn_slip: the file gives them (see above)
  bool turn_slip = false;
  double PDXP1 = 0, PDXP2 = 0, PDXP3 = 0, PKYP1 = 0, PDYP1 = 0, PDYP2 = 0, PDYP3 = 0, PDYP4 = 0;
  double PHYP1 = 0, PHYP2 = 0, PHYP3 = 0, PHYP4 = 0, PECP1 = 0, PECP2 = 0, QDTP1 = 0, QBRP1 = 0;

  // validity ranges the inputs are limited to; absent: no limit
  double KPUMIN = -HUGE_VAL, KPUMAX = HUGE_VAL;  // -
  double ALPMIN = -HUGE_VAL, ALPMAX = HUGE_VAL;  // rad
  double CAMMIN = -HUGE_VAL, CAMMAX = HUGE_VAL;  // rad
  double FZMIN = 0, FZMAX = HUGE_VAL;            // N
  double PRESMIN = 0, PRESMAX = HUGE_VAL;        // Pa
};

struct Inputs {
  double Fz = 0;      // N, > 0
  double kappa = 0;   // -
  double alpha = 0;   // rad, ISO-W sign
  double gamma = 0;   // rad
  double p = 0;       // inflation pressure, Pa (with p0 = 0: ignored)
  double vx = 0;      // wheel centre speed along x, m/s (My)
  double omega = 0;   // wheel spin, rad/s, > 0 rolling forward (turn slip)
  double vc = 0;      // contact speed Vc' > 0, m/s (turn slip; <= 0: no spin)
  double friction_scale = 1;  // road friction / measured friction: multiplies LMUX, LMUY
  bool combined = true;       // false: pure slip (USE_MODE 3)
  bool mirrored = false;      // mounted on the other side than measured
};

struct Forces {
  double Fx = 0, Fy = 0;          // N
  double Mx = 0, My = 0, Mz = 0;  // N m
};

// Quantities at the limited inputs the plugin uses (and the tests).
struct Detail {
  double Kx = 0;  // dFx0/dkappa at zero slip, N
  double Ky = 0;  // dFy0/dalpha at zero slip, N/rad (ISO-W: < 0)
  double mux = 0, muy = 0;  // peak friction coefficients
};

// Steady-state forces at the contact point (sec. 4.3.2).
Forces evaluate(const Coefficients& c, const Inputs& in, Detail* detail = nullptr);

}  // namespace motive::mf61
