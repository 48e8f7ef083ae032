#include "pac89_model.h"

#include <algorithm>
#include <cmath>

namespace motive::pac89 {

namespace {
constexpr double kDeg = 180 / M_PI;
constexpr double kEps = 1e-9;

double b_of(double BCD, double C, double D) { return std::fabs(C * D) > kEps ? BCD / (C * D) : 0; }
}  // namespace

double Curve::operator()(double x) const {
  const double x1 = x + Sh;
  const double Bx = B * x1;
  return D * std::sin(C * std::atan(Bx - E * (Bx - std::atan(Bx)))) + Sv;
}

Curve lateral(const Coefficients& k, double Fz, double g) {
  const double* a = k.a;
  Curve y;
  y.C = a[0];
  y.D = a[1] * Fz * Fz + a[2] * Fz;
  const double BCD = a[3] * std::sin(2 * std::atan(Fz / a[4])) * (1 - a[5] * std::fabs(g));
  y.B = b_of(BCD, y.C, y.D);
  y.E = a[6] * Fz + a[7];
  y.Sh = a[8] * g + a[9] * Fz + a[10];
  y.Sv = a[11] * g * Fz + a[12] * Fz + a[13];
  return y;
}

Curve longitudinal(const Coefficients& k, double Fz) {
  const double* b = k.b;
  Curve x;
  x.C = b[0];
  x.D = b[1] * Fz * Fz + b[2] * Fz;
  const double BCD = (b[3] * Fz * Fz + b[4] * Fz) * std::exp(-b[5] * Fz);
  x.B = b_of(BCD, x.C, x.D);
  x.E = b[6] * Fz * Fz + b[7] * Fz + b[8];
  x.Sh = b[9] * Fz + b[10];
  x.Sv = 0;
  return x;
}

Curve aligning(const Coefficients& k, double Fz, double g) {
  const double* c = k.c;
  Curve z;
  z.C = c[0];
  z.D = c[1] * Fz * Fz + c[2] * Fz;
  const double BCD = (c[3] * Fz * Fz + c[4] * Fz) * (1 - c[6] * std::fabs(g)) * std::exp(-c[5] * Fz);
  z.B = b_of(BCD, z.C, z.D);
  z.E = (c[7] * Fz * Fz + c[8] * Fz + c[9]) * (1 - c[10] * std::fabs(g));
  z.Sh = c[11] * g + c[12] * Fz + c[13];
  z.Sv = (c[14] * Fz * Fz + c[15] * Fz) * g + c[16] * Fz + c[17];
  return z;
}

Forces evaluate(const Coefficients& k, const Inputs& in) {
  const double Fz = in.Fz / 1000;  // kN
  const bool chrono = in.chrono_limits;
  double g = in.gamma * kDeg, kappa = in.kappa, alpha = in.alpha;
  if (chrono) {
    // ChPac89Tire's bounds on its inputs (pac89_model.h)
    g = std::clamp(g, -kChronoCamberLimit, kChronoCamberLimit);
    kappa = std::clamp(kappa, -kChronoKappaLimit, kChronoKappaLimit);
    alpha = std::clamp(alpha, -kChronoAlphaLimit, kChronoAlphaLimit);
  }
  const double alpha_deg = -alpha * kDeg;  // the paper's sign
  Curve x = longitudinal(k, Fz), y = lateral(k, Fz, g);
  const Curve z = aligning(k, Fz, g);
  // the curve at the slip angle whose shifted value X1 = alpha + Sh is
  // limited to +-89.5 deg (ChPac89Tire, Fy and Mz) when Chrono's limits are on
  const auto at_angle = [chrono](const Curve& c, double a_deg) {
    if (!chrono) return c(a_deg);
    const double x1 = std::clamp(a_deg + c.Sh, -kChronoShiftedAlphaLimit, kChronoShiftedAlphaLimit);
    return c(x1 - c.Sh);
  };
  // road friction scales the peaks, keeping the slopes BCD
  x.B /= in.friction_scale, x.D *= in.friction_scale;
  y.B /= in.friction_scale, y.D *= in.friction_scale;
  Forces f;
  f.Fx = x(100 * kappa);
  f.Fy = at_angle(y, alpha_deg);
  f.Mz = at_angle(z, alpha_deg);
  // friction ellipse: the pure-slip resultant, limited to the peaks
  const double Dx = std::fabs(x.D), Dy = std::fabs(y.D);
  if (Dx > kEps && Dy > kEps) {
    const double r = std::hypot(f.Fx / Dx, f.Fy / Dy);
    if (r > 1) {
      f.Fx /= r, f.Fy /= r;
      f.Mz /= r;  // the trail stays, the force it acts with shrinks
    }
  }
  return f;
}

}  // namespace motive::pac89
