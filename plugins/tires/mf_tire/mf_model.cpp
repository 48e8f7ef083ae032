#include "mf_model.h"

#include <algorithm>
#include <cmath>

namespace motive::mf61 {

namespace {

// the book's epsilon against a zero denominator (4.E6a)
constexpr double kEps = 1e-9;
// A_mu of the degressive friction scaling (4.E8)
constexpr double kAmu = 10;

double sgn(double x) { return x >= 0 ? 1.0 : -1.0; }
double with_eps(double x) { return x + sgn(x) * kEps; }

// C atan(B x - E (B x - atan(B x))), the Magic Formula's angle (4.6)
double mf_angle(double B, double C, double E, double x) {
  const double Bx = B * x;
  return C * std::atan(Bx - E * (Bx - std::atan(Bx)));
}

// cos(atan(x)) without the two transcendental calls
double cos_atan(double x) { return 1 / std::sqrt(1 + x * x); }

// The equations on the measured tire, inputs within the ranges; the
// turn-slip factors zeta_i multiply in where the book has them (all 1 with
// turn slip off; mf_model.h).
Forces evaluate_measured(const Coefficients& c, const Inputs& in, Detail* detail) {
  const double Fz = in.Fz;
  const double kappa = in.kappa;
  const double a = std::tan(in.alpha);   // alpha*, 4.E3
  const double gs = std::sin(in.gamma);  // gamma*, 4.E4
  const double Fz0s = c.Fz0 * c.LFZO;    // Fz0', 4.E1
  const double dfz = (Fz - Fz0s) / Fz0s;  // 4.E2a
  const double dpi = c.p0 > 0 ? (in.p - c.p0) / c.p0 : 0;  // 4.E2b
  // friction scaling: lambda*mu (4.E7, no slip-speed decay) and the
  // degressive lambda'mu of the vertical shifts (4.E8)
  const double lmux = c.LMUX * in.friction_scale, lmuy = c.LMUY * in.friction_scale;
  const double lmux_p = kAmu * lmux / (1 + (kAmu - 1) * lmux);
  const double lmuy_p = kAmu * lmuy / (1 + (kAmu - 1) * lmuy);

  // turn slip factors (4.76-4.106); all 1 with turn slip off.  The camber
  // spin phi; the path curvature term is not an input (mf_model.h).
  double z0 = 1, z1 = 1, z2 = 1, z3 = 1, z5 = 1, z6 = 1, phi = 0, eps_g = 0;
  if (c.turn_slip) {
    eps_g = c.PECP1 * (1 + c.PECP2 * dfz);
    phi = in.vc > 0 ? (1 - eps_g) * in.omega * gs / in.vc : 0;
    const double Rphi = c.R0 * phi;
    z0 = 0;
    z1 = cos_atan(c.PDXP1 * (1 + c.PDXP2 * dfz) * cos_atan(c.PDXP3 * kappa) * Rphi);
    const double Byphi = c.PDYP1 * (1 + c.PDYP2 * dfz) * cos_atan(c.PDYP3 * a);
    z2 = cos_atan(Byphi * (std::fabs(Rphi) + c.PDYP4 * std::sqrt(std::fabs(Rphi))));
    z3 = cos_atan(c.PKYP1 * Rphi * Rphi);
    z5 = cos_atan(c.QDTP1 * Rphi);
    z6 = cos_atan(c.QBRP1 * Rphi);
  }

  // pure longitudinal slip, 4.E9-4.E18
  const double SHx = (c.PHX1 + c.PHX2 * dfz) * c.LHX;
  const double kx = kappa + SHx;
  const double Cx = c.PCX1 * c.LCX;
  const double mux = (c.PDX1 + c.PDX2 * dfz) * (1 + c.PPX3 * dpi + c.PPX4 * dpi * dpi) *
                     (1 - c.PDX3 * in.gamma * in.gamma) * lmux;
  const double Dx = mux * Fz * z1;
  const double Ex = std::min(1.0, (c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1 - c.PEX4 * sgn(kx)) * c.LEX);
  const double Kx = Fz * (c.PKX1 + c.PKX2 * dfz) * std::exp(c.PKX3 * dfz) * (1 + c.PPX1 * dpi + c.PPX2 * dpi * dpi) *
                    c.LKX;
  const double Bx = Kx / with_eps(Cx * Dx);
  const double SVx = Fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * lmux_p * z1;
  const double Fx0 = Dx * std::sin(mf_angle(Bx, Cx, Ex, kx)) + SVx;

  // pure lateral slip, 4.E19-4.E30, with the camber stiffness Kyg0
  const double Cy = c.PCY1 * c.LCY;
  const double muy = (c.PDY1 + c.PDY2 * dfz) * (1 + c.PPY3 * dpi + c.PPY4 * dpi * dpi) * (1 - c.PDY3 * gs * gs) * lmuy;
  const double Dy = muy * Fz * z2;
  const double Ky = c.PKY1 * Fz0s * (1 + c.PPY1 * dpi) * (1 - c.PKY3 * std::fabs(gs)) *
                    std::sin(c.PKY4 * std::atan(Fz / ((c.PKY2 + c.PKY5 * gs * gs) * (1 + c.PPY2 * dpi) * Fz0s))) *
                    z3 * c.LKY;
  const double Kys = with_eps(Ky);  // Ky', 4.E39
  const double By = Ky / with_eps(Cy * Dy);
  const double SVyg = Fz * (c.PVY3 + c.PVY4 * dfz) * gs * c.LKYC * lmuy_p * z2;
  const double SVy = Fz * (c.PVY1 + c.PVY2 * dfz) * c.LVY * lmuy_p * z2 + SVyg;
  const double Kyg0 = Fz * (c.PKY6 + c.PKY7 * dfz) * (1 + c.PPY5 * dpi) * c.LKYC;
  // zeta_4: the spin force SHyphi (4.80-4.89) against the cornering
  // stiffness at zero camber
  double z4 = 1;
  if (c.turn_slip) {
    const double Ky0 = c.PKY1 * Fz0s * (1 + c.PPY1 * dpi) *
                       std::sin(c.PKY4 * std::atan(Fz / (c.PKY2 * (1 + c.PPY2 * dpi) * Fz0s))) * z3 * c.LKY;
    const double Chp = c.PHYP1, Dhp = c.PHYP2 + c.PHYP3 * dfz, Ehp = std::min(1.0, c.PHYP4);
    const double Bhp = Chp * Dhp != 0 ? Kyg0 / (1 - eps_g) / (Chp * Dhp * with_eps(Ky0)) : 0;
    const double SHyphi = Dhp * std::sin(mf_angle(Bhp, Chp, Ehp, c.R0 * phi));
    z4 = 1 + SHyphi - SVyg / Kys;
  }
  const double SHy = (c.PHY1 + c.PHY2 * dfz) * c.LHY + (Kyg0 * gs - SVyg) / Kys * z0 + z4 - 1;
  const double ay = a + SHy;
  const double Ey = std::min(1.0, (c.PEY1 + c.PEY2 * dfz) * (1 + c.PEY5 * gs * gs - (c.PEY3 + c.PEY4 * gs) * sgn(ay)) *
                                      c.LEY);
  const double Fy0 = Dy * std::sin(mf_angle(By, Cy, Ey, ay)) + SVy;

  // combined slip, 4.E50-4.E67
  double Fx = Fx0, Fy = Fy0, SVyk = 0;
  if (in.combined) {
    const double Bxa = (c.RBX1 + c.RBX3 * gs * gs) * cos_atan(c.RBX2 * kappa) * c.LXAL;
    const double Exa = std::min(1.0, c.REX1 + c.REX2 * dfz);
    const double Gxa = std::cos(mf_angle(Bxa, c.RCX1, Exa, a + c.RHX1)) / std::cos(mf_angle(Bxa, c.RCX1, Exa, c.RHX1));
    Fx = Gxa * Fx0;

    const double DVyk = muy * Fz * (c.RVY1 + c.RVY2 * dfz + c.RVY3 * gs) * cos_atan(c.RVY4 * a) * z2;
    SVyk = DVyk * std::sin(c.RVY5 * std::atan(c.RVY6 * kappa)) * c.LVYKA;
    const double SHyk = c.RHY1 + c.RHY2 * dfz;
    const double Byk = (c.RBY1 + c.RBY4 * gs * gs) * cos_atan(c.RBY2 * (a - c.RBY3)) * c.LYKA;
    const double Eyk = std::min(1.0, c.REY1 + c.REY2 * dfz);
    const double Gyk = std::cos(mf_angle(Byk, c.RCY1, Eyk, kappa + SHyk)) / std::cos(mf_angle(Byk, c.RCY1, Eyk, SHyk));
    Fy = Gyk * Fy0 + SVyk;
  }

  // aligning moment: trail t and residual moment Mzr, 4.E31-4.E49, combined
  // by the equivalent slips 4.E71-4.E78; cos'(alpha) = cos(alpha) in the
  // steady state; the book's sgn(vx) on Dt and Dr is +1 (forward rolling,
  // the fits' domain: Motive's alpha is already taken against |vx|)
  const double SHt = c.QHZ1 + c.QHZ2 * dfz + (c.QHZ3 + c.QHZ4 * dfz) * gs;
  const double at = a + SHt;
  const double SHf = SHy + SVy / Kys;
  const double ar = a + SHf;
  const double Bt = (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz * dfz) * (1 + c.QBZ5 * std::fabs(gs) + c.QBZ6 * gs * gs) *
                    c.LKY / lmuy;
  const double Ct = c.QCZ1;
  const double Dt = Fz * (c.R0 / Fz0s) * (c.QDZ1 + c.QDZ2 * dfz) * (1 - c.PPZ1 * dpi) * c.LTR *
                    (1 + c.QDZ3 * std::fabs(gs) + c.QDZ4 * gs * gs) * z5;
  const double Et = std::min(1.0, (c.QEZ1 + c.QEZ2 * dfz + c.QEZ3 * dfz * dfz) *
                                      (1 + (c.QEZ4 + c.QEZ5 * gs) * (2 / M_PI) * std::atan(Bt * Ct * at)));
  const double Br = (c.QBZ9 * c.LKY / lmuy + c.QBZ10 * By * Cy) * z6;
  const double cos_a = std::cos(in.alpha);
  const double Dr = Fz * c.R0 *
                    ((c.QDZ6 + c.QDZ7 * dfz) * c.LRES * z2 +
                     ((c.QDZ8 + c.QDZ9 * dfz) * (1 + c.PPZ2 * dpi) + (c.QDZ10 + c.QDZ11 * dfz) * std::fabs(gs)) * gs *
                         c.LKZC * z0) *
                    lmuy * cos_a;
  double at_eq = at, ar_eq = ar;
  if (in.combined) {
    const double k2 = (Kx / Kys) * (Kx / Kys) * kappa * kappa;
    at_eq = std::sqrt(at * at + k2) * sgn(at);
    ar_eq = std::sqrt(ar * ar + k2) * sgn(ar);
  }
  const double t = Dt * std::cos(mf_angle(Bt, Ct, Et, at_eq)) * cos_a;
  const double Mzr = Dr * cos_atan(Br * ar_eq);  // Cr = zeta_7 = 1, + zeta_8 - 1 = 0 (phi_t = 0)
  Forces f;
  if (in.combined) {
    const double s = c.R0 * (c.SSZ1 + c.SSZ2 * (Fy / Fz0s) + (c.SSZ3 + c.SSZ4 * dfz) * gs) * c.LS;
    f.Mz = -t * (Fy - SVyk) + Mzr + s * Fx;
  } else {
    f.Mz = -t * Fy0 + Mzr;
  }

  // overturning couple (4.E69 with MF-Tyre 6.1.2's QSX12-QSX14 terms) and
  // rolling resistance moment (4.E70), which opposes the rolling direction
  const double fz = Fz / c.Fz0, fy = Fy / c.Fz0;
  f.Mx = c.R0 * Fz * c.LMX *
             (c.QSX1 * c.LVMX - c.QSX2 * in.gamma * (1 + c.PPMX1 * dpi) + c.QSX3 * fy +
              c.QSX4 * std::cos(c.QSX5 * std::atan((c.QSX6 * fz) * (c.QSX6 * fz))) *
                  std::sin(c.QSX7 * in.gamma + c.QSX8 * std::atan(c.QSX9 * fy)) +
              c.QSX10 * std::atan(c.QSX11 * fz) * in.gamma) +
         c.R0 * c.LMX * (Fy * (c.QSX13 + c.QSX14 * std::fabs(in.gamma)) - Fz * c.QSX12 * in.gamma * std::fabs(in.gamma));
  const double vr = c.Vref > 0 ? in.vx / c.Vref : 0;
  const double pressure = c.p0 > 0 && c.QSY8 != 0 ? std::pow(in.p / c.p0, c.QSY8) : 1.0;
  const double load = c.QSY7 != 0 ? std::pow(fz, c.QSY7) : 1.0;
  const double roll_dir = std::tanh(in.vx / 0.1);  // smooth sign through stand-still, as Pac02Tire
  f.My = -roll_dir * Fz * c.R0 *
         (c.QSY1 + c.QSY2 * Fx / c.Fz0 + c.QSY3 * std::fabs(vr) + c.QSY4 * vr * vr * vr * vr +
          (c.QSY5 + c.QSY6 * fz) * in.gamma * in.gamma) *
         load * pressure * c.LMY;
  f.Fx = Fx;
  f.Fy = Fy;
  if (detail) *detail = {Kx, Ky, mux, muy};
  return f;
}

}  // namespace

Forces evaluate(const Coefficients& c, const Inputs& in, Detail* detail) {
  // the measured tire's inputs: mirrored when mounted on the other side,
  // then limited to the fit's ranges (mf_model.h)
  Inputs m = in;
  if (in.mirrored) m.alpha = -in.alpha, m.gamma = -in.gamma;
  m.kappa = std::clamp(m.kappa, c.KPUMIN, c.KPUMAX);
  m.alpha = std::clamp(m.alpha, c.ALPMIN, c.ALPMAX);
  m.gamma = std::clamp(m.gamma, c.CAMMIN, c.CAMMAX);
  m.p = std::clamp(m.p, c.PRESMIN, c.PRESMAX);
  m.Fz = std::clamp(in.Fz, c.FZMIN, c.FZMAX);
  Forces f = evaluate_measured(c, m, detail);
  if (in.Fz < c.FZMIN) {
    const double w = in.Fz / c.FZMIN;
    f.Fx *= w, f.Fy *= w, f.Mx *= w, f.My *= w, f.Mz *= w;
    if (detail) detail->Kx *= w, detail->Ky *= w;
  }
  if (in.mirrored) f.Fy = -f.Fy, f.Mx = -f.Mx, f.Mz = -f.Mz;
  return f;
}

}  // namespace motive::mf61
