#include "fiala_model.h"

#include <algorithm>
#include <cmath>

namespace motive::fiala {

double friction(const Coefficients& c, double kappa, double tan_alpha, double mu_scale) {
  const double s = std::min(1.0, std::hypot(kappa, tan_alpha));
  return (c.mu_max - (c.mu_max - c.mu_min) * s) * mu_scale;
}

Forces steady_forces(const Coefficients& c, double Fz, double kappa, double tan_alpha, double mu, double a) {
  Forces f;
  const double limit = mu * Fz;
  if (!(limit > 0)) return f;
  // normalized slips; psi_y in Pacejka's sign, so that Fy has psi_y's sign
  const double psi_x = c.C_kappa * kappa / (3 * limit);
  const double psi_y = -c.C_alpha * tan_alpha / (3 * limit);
  const double psi = std::hypot(psi_x, psi_y);
  if (psi == 0) return f;
  if (psi < 1) {
    const double rest = 1 - psi;
    const double F = limit * (1 - rest * rest * rest);
    f.Fx = F * psi_x / psi;
    f.Fy = F * psi_y / psi;
    // brush-model aligning moment: the trail a/3 at zero slip shrinks to zero
    f.Mz = -limit * a * psi_y * rest * rest * rest;
  } else {
    f.Fx = limit * psi_x / psi;
    f.Fy = limit * psi_y / psi;
  }
  return f;
}

Forces adams_forces(const Coefficients& c, double Fz, double kappa, double alpha, double U, double W) {
  Forces f;
  const double limit = U * Fz;
  if (!(limit > 0)) return f;
  // longitudinal: linear up to kappa_c, then the parabola's tail towards U Fz
  // (C^1 at kappa_c)
  const double kappa_c = limit / (2 * c.C_kappa);
  if (std::fabs(kappa) < kappa_c)
    f.Fx = c.C_kappa * kappa;
  else
    f.Fx = std::copysign(limit - limit * limit / (4 * std::fabs(kappa) * c.C_kappa), kappa);
  // lateral force and aligning moment; zero at alpha = 0 (sgn(0) = 0)
  if (alpha == 0) return f;
  const double sign = alpha > 0 ? 1.0 : -1.0;
  const double H = 1 - c.C_alpha * std::fabs(std::tan(alpha)) / (3 * limit);
  if (H > 0) {
    const double H3 = H * H * H;
    f.Fy = -limit * (1 - H3) * sign;
    f.Mz = limit * W * (1 - H) * H3 * sign;
  } else {
    f.Fy = -limit * sign;  // |alpha| beyond alpha_c: full sliding, no moment
  }
  return f;
}

double half_contact_length(double r0, double deflection) {
  const double d = std::clamp(deflection, 0.0, r0);
  return std::sqrt(d * (2 * r0 - d));
}

}  // namespace motive::fiala
