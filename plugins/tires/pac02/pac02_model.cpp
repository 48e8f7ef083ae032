#include "pac02_model.h"

#include <algorithm>
#include <cmath>

namespace motive::pac02 {

namespace {

constexpr double kEps = 1e-9;

double sgn(double x) { return x >= 0 ? 1.0 : -1.0; }

// The Magic Formula's sine (or cosine) argument, Pacejka 2006 eq. 4.6:
// C atan(B x - E (B x - atan(B x))).
// With the product B x given (Bx), for the limited argument.
double mf_angle_of(double Bx, double C, double E) { return C * std::atan(Bx - E * (Bx - std::atan(Bx))); }
double mf_angle(double B, double C, double E, double x) { return mf_angle_of(B * x, C, E); }

// The argument B x of Fx0 or Fy0, limited to +-kChronoArgumentLimit when
// Chrono's slip limits are on (pac02_model.h).
double argument(double B, double x, bool chrono) {
  const double Bx = B * x;
  return chrono ? std::clamp(Bx, -kChronoArgumentLimit, kChronoArgumentLimit) : Bx;
}

// Exact identities that save a transcendental call each in the hot path:
// cos(atan(x)) = 1 / sqrt(1 + x^2), sin(2 atan(x)) = 2 x / (1 + x^2).
double cos_atan(double x) { return 1 / std::sqrt(1 + x * x); }
double sin_2atan(double x) { return 2 * x / (1 + x * x); }

// The equations on the measured tire, inputs within the ranges.  Turn slip:
// the no-turn-slip limit, every zeta_i = 1 (pac02_model.h); the comments
// "zeta_i" mark where Pacejka 2006, sec. 4.3.3, would multiply them in.
Forces evaluate_measured(const Coefficients& c, const Inputs& in, Detail* detail) {
  Forces f;
  const double Fz = in.Fz;
  const double kappa = in.kappa, alpha = in.alpha;
  const double Fz0s = c.Fz0 * c.LFZO;  // Fz0', 4.E1
  const double dfz = (Fz - Fz0s) / Fz0s;  // 4.E2
  const double gx = in.gamma * c.LGAX, gy = in.gamma * c.LGAY, gz = in.gamma * c.LGAZ;
  const double LMUX = c.LMUX * in.friction_scale, LMUY = c.LMUY * in.friction_scale;

  // pure longitudinal slip, 4.E9-4.E18
  const double SHx = (c.PHX1 + c.PHX2 * dfz) * c.LHX;
  const double kx = kappa + SHx;
  const double Cx = c.PCX1 * c.LCX;
  const double mux = (c.PDX1 + c.PDX2 * dfz) * (1 - c.PDX3 * gx * gx) * LMUX;
  const double Dx = mux * Fz;  // zeta_1 = 1
  const double Ex = std::min(1.0, (c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1 - c.PEX4 * sgn(kx)) * c.LEX);
  const double Kx = Fz * (c.PKX1 + c.PKX2 * dfz) * std::exp(c.PKX3 * dfz) * c.LKX;
  const double Bx = std::fabs(Cx * Dx) > kEps ? Kx / (Cx * Dx) : 0;
  const double SVx = Fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * LMUX;
  const double Fx0 = Dx * std::sin(mf_angle_of(argument(Bx, kx, in.chrono_slip_limits), Cx, Ex)) + SVx;

  // pure lateral slip, 4.E19-4.E30
  const double SHy = (c.PHY1 + c.PHY2 * dfz) * c.LHY + c.PHY3 * gy;  // zeta_0 = zeta_4 = 1
  const double ay = alpha + SHy;
  const double Cy = c.PCY1 * c.LCY;
  const double muy = (c.PDY1 + c.PDY2 * dfz) * (1 - c.PDY3 * gy * gy) * LMUY;
  const double Dy = muy * Fz;
  const double Ey = std::min(1.0, (c.PEY1 + c.PEY2 * dfz) * (1 - (c.PEY3 + c.PEY4 * gy) * sgn(ay)) * c.LEY);
  const double Ky = c.PKY1 * c.Fz0 * sin_2atan(Fz / (c.PKY2 * Fz0s)) * (1 - c.PKY3 * std::fabs(gy)) * c.LFZO *
                    c.LKY;  // zeta_3 = 1; Dy: zeta_2 = 1
  const double By = std::fabs(Cy * Dy) > kEps ? Ky / (Cy * Dy) : 0;
  const double SVy = Fz * ((c.PVY1 + c.PVY2 * dfz) * c.LVY + (c.PVY3 + c.PVY4 * dfz) * gy) * LMUY;
  const double Fy0 = Dy * std::sin(mf_angle_of(argument(By, ay, in.chrono_slip_limits), Cy, Ey)) + SVy;

  // combined slip, 4.E50-4.E67: weighting functions Gxa, Gyk
  double Fx = Fx0, Fy = Fy0, SVyk = 0;
  if (in.combined) {
    const double SHxa = c.RHX1;
    const double Bxa = c.RBX1 * cos_atan(c.RBX2 * kappa) * c.LXAL;
    const double Exa = std::min(1.0, c.REX1 + c.REX2 * dfz);
    const double Gxa = std::cos(mf_angle(Bxa, c.RCX1, Exa, alpha + SHxa)) / std::cos(mf_angle(Bxa, c.RCX1, Exa, SHxa));
    Fx = Gxa * Fx0;

    const double DVyk = muy * Fz * (c.RVY1 + c.RVY2 * dfz + c.RVY3 * gy) * cos_atan(c.RVY4 * alpha);
    SVyk = DVyk * std::sin(c.RVY5 * std::atan(c.RVY6 * kappa)) * c.LVYKA;
    const double SHyk = c.RHY1 + c.RHY2 * dfz;
    const double Byk = c.RBY1 * cos_atan(c.RBY2 * (alpha - c.RBY3)) * c.LYKA;
    const double Eyk = std::min(1.0, c.REY1 + c.REY2 * dfz);
    const double Gyk = std::cos(mf_angle(Byk, c.RCY1, Eyk, kappa + SHyk)) / std::cos(mf_angle(Byk, c.RCY1, Eyk, SHyk));
    Fy = Gyk * Fy0 + SVyk;
  }

  // aligning moment: pneumatic trail and residual moment, 4.E31-4.E49 and
  // combined 4.E71-4.E78
  const double SHt = c.QHZ1 + c.QHZ2 * dfz + (c.QHZ3 + c.QHZ4 * dfz) * gz;
  const double at = alpha + SHt;
  const double Kys = Ky + (Ky >= 0 ? kEps : -kEps);
  const double SHf = SHy + SVy / Kys;
  const double ar = alpha + SHf;
  const double Bt = (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz * dfz) * (1 + c.QBZ4 * gz + c.QBZ5 * std::fabs(gz)) * c.LKY /
                    c.LMUY;
  const double Ct = c.QCZ1;
  const double Dt = Fz * (c.QDZ1 + c.QDZ2 * dfz) * (1 + c.QDZ3 * gz + c.QDZ4 * gz * gz) * (c.R0 / Fz0s) * c.LTR;
  const double Et = std::min(
      1.0, (c.QEZ1 + c.QEZ2 * dfz + c.QEZ3 * dfz * dfz) * (1 + (c.QEZ4 + c.QEZ5 * gz) * (2 / M_PI) * std::atan(Bt * Ct * at)));
  const double Br = c.QBZ9 * c.LKY / c.LMUY + c.QBZ10 * By * Cy;
  // Dr: + zeta_8 - 1 = 0
  const double Dr = Fz * ((c.QDZ6 + c.QDZ7 * dfz) * c.LRES + (c.QDZ8 + c.QDZ9 * dfz) * gz) * c.R0 * LMUY;
  double at_eq = at, ar_eq = ar;
  if (in.combined) {
    const double k2 = (Kx / Kys) * (Kx / Kys) * kappa * kappa;
    at_eq = std::atan(std::sqrt(std::tan(at) * std::tan(at) + k2)) * sgn(at);
    ar_eq = std::atan(std::sqrt(std::tan(ar) * std::tan(ar) + k2)) * sgn(ar);
  }
  const double cos_a = std::cos(alpha);
  const double t = Dt * std::cos(mf_angle(Bt, Ct, Et, at_eq)) * cos_a;  // Dt: zeta_5 = 1
  const double Mzr = Dr * cos_atan(Br * ar_eq) * cos_a;  // zeta_6 = zeta_7 = 1 (Br, Cr)
  if (in.combined) {
    const double s = c.R0 * (c.SSZ1 + c.SSZ2 * (Fy / Fz0s) + (c.SSZ3 + c.SSZ4 * dfz) * gz) * c.LS;
    f.Mz = -t * (Fy - SVyk) + Mzr + s * Fx;
  } else {
    f.Mz = -t * Fy0 + Mzr;
  }

  // overturning couple and rolling resistance moment (PAC2002 manual; 4.E69,
  // 4.E70); My opposes the rolling direction
  f.Mx = c.R0 * Fz * (c.QSX1 * c.LVMX - c.QSX2 * in.gamma + c.QSX3 * Fy / Fz0s) * c.LMX;
  const double vr = c.Vref > 0 ? in.vx / c.Vref : 0;
  const double roll_dir = std::tanh(in.vx / 0.1);  // smooth sign through stand-still
  f.My = -roll_dir * c.R0 * Fz *
         (c.QSY1 + c.QSY2 * Fx / Fz0s + c.QSY3 * std::fabs(vr) + c.QSY4 * vr * vr * vr * vr) * c.LMY;
  f.Fx = Fx;
  f.Fy = Fy;
  if (detail) *detail = {Kx, Ky, mux, muy, t};
  return f;
}

}  // namespace

Forces evaluate(const Coefficients& c, const Inputs& in, Detail* detail) {
  // the measured tire's inputs: mirrored when mounted on the other side,
  // then limited to the fit's ranges (pac02_model.h)
  Inputs m = in;
  if (in.mirrored) m.alpha = -in.alpha, m.gamma = -in.gamma;
  m.kappa = std::clamp(m.kappa, c.KPUMIN, c.KPUMAX);
  m.alpha = std::clamp(m.alpha, c.ALPMIN, c.ALPMAX);
  if (in.chrono_slip_limits) {
    // ChPac02Tire's bounds (pac02_model.h), besides the file's ranges
    m.kappa = std::clamp(m.kappa, -kChronoKappaLimit, kChronoKappaLimit);
    m.alpha = std::clamp(m.alpha, -kChronoArgumentLimit, kChronoArgumentLimit);
  }
  m.gamma = std::clamp(m.gamma, c.CAMMIN, c.CAMMAX);
  m.Fz = std::clamp(in.Fz, c.FZMIN, c.FZMAX);
  Forces f = evaluate_measured(c, m, detail);
  // below FZMIN: linear in the load down to zero
  if (in.Fz < c.FZMIN) {
    const double w = in.Fz / c.FZMIN;
    f.Fx *= w, f.Fy *= w, f.Mx *= w, f.My *= w, f.Mz *= w;
    if (detail) detail->Kx *= w, detail->Ky *= w;
  }
  if (in.mirrored) f.Fy = -f.Fy, f.Mx = -f.Mx, f.Mz = -f.Mz;
  return f;
}

Relaxation relaxation_lengths(const Coefficients& c, double Fz, double gamma) {
  const double Fz0s = c.Fz0 * c.LFZO;
  const double dfz = (Fz - Fz0s) / Fz0s;
  Relaxation r;
  r.sigma_kappa = Fz * (c.PTX1 + c.PTX2 * dfz) * std::exp(-c.PTX3 * dfz) * (c.R0 / Fz0s) * c.LSGKP;
  r.sigma_alpha = c.PTY1 * sin_2atan(Fz / (c.PTY2 * Fz0s)) * (1 - c.PKY3 * std::fabs(gamma * c.LGAY)) * c.R0 *
                  c.LFZO * c.LSGAL;
  return r;
}

}  // namespace motive::pac02
