#include "tmeasy_model.h"

#include <algorithm>

namespace motive::tmeasy {

namespace {

Curve curve_at(const Curve (&c)[2], double Fz, double Fz_nom, double friction_scale) {
  Curve r;
  // forces and slopes: quadratic in the load; slips: linear (Rill sec. 3.3.2)
  r.dF0 = interpolate_quadratic(Fz, Fz_nom, c[0].dF0, c[1].dF0);
  r.FM = friction_scale * interpolate_quadratic(Fz, Fz_nom, c[0].FM, c[1].FM);
  r.FS = friction_scale * interpolate_quadratic(Fz, Fz_nom, c[0].FS, c[1].FS);
  r.sM = interpolate_linear(Fz, Fz_nom, c[0].sM, c[1].sM);
  r.sS = interpolate_linear(Fz, Fz_nom, c[0].sS, c[1].sS);
  // the slips of a light load can extrapolate below zero; keep sM < sS
  r.sM = std::max(r.sM, 1e-3);
  r.sS = std::max(r.sS, r.sM * 1.001);
  return r;
}

// |(a, b)| without std::hypot's overflow guard, which costs more than the
// whole characteristic; the values here are forces and slips, far from overflow.
inline double norm2(double a, double b) { return std::sqrt(a * a + b * b); }

}  // namespace

LoadedCurves at_load(const Coefficients& c, double Fz, double mu) {
  const double f = std::clamp(Fz, 0.0, c.Fz_max);
  const double scale = mu / c.mu0;
  LoadedCurves r;
  r.x = curve_at(c.x, f, c.Fz_nom, scale);
  r.y = curve_at(c.y, f, c.Fz_nom, scale);
  r.trail.n0_L = interpolate_linear(f, c.Fz_nom, c.trail[0].n0_L, c.trail[1].n0_L);
  r.trail.sy0 = std::max(interpolate_linear(f, c.Fz_nom, c.trail[0].sy0, c.trail[1].sy0), 1e-3);
  r.trail.syE = std::max(interpolate_linear(f, c.Fz_nom, c.trail[0].syE, c.trail[1].syE),
                         r.trail.sy0 * 1.001);
  return r;
}

CurveValue characteristic(const Curve& c, double s) {
  if (s <= c.sM) {
    // rational rise: slope dF0 at 0, maximum FM with zero slope at sM
    const double sigma = s / c.sM;
    const double den = 1 + sigma * (sigma + c.dF0 * c.sM / c.FM - 2);
    const double fos = c.dF0 / den;
    return {fos * s, fos};
  }
  if (s <= c.sS) {
    // cubic blend from FM down to FS with zero slope at both ends
    const double sigma = (s - c.sM) / (c.sS - c.sM);
    const double F = c.FM - (c.FM - c.FS) * sigma * sigma * (3 - 2 * sigma);
    return {F, F / s};
  }
  return {c.FS, c.FS / s};
}

Combined combined_forces(const LoadedCurves& k, double sx, double sy) {
  Combined r;
  // normalizing slips: the x and y curves reach their maxima at comparable
  // generalized slips (Rill sec. 3.3.4)
  const double sm_sum = k.x.sM + k.y.sM;
  const double ratio_x = k.x.FM / k.x.dF0, ratio_y = k.y.FM / k.y.dF0;
  r.sx_hat = k.x.sM / sm_sum + ratio_x / (ratio_x + ratio_y);
  r.sy_hat = k.y.sM / sm_sum + ratio_y / (ratio_x + ratio_y);
  const double sxn = sx / r.sx_hat, syn = sy / r.sy_hat;
  r.s = norm2(sxn, syn);
  // direction of the normalized slip; pure longitudinal at s = 0
  const double c = r.s > 0 ? sxn / r.s : 1.0;
  const double sn = r.s > 0 ? syn / r.s : 0.0;
  Curve& g = r.generalized;
  g.dF0 = norm2(k.x.dF0 * r.sx_hat * c, k.y.dF0 * r.sy_hat * sn);
  g.sM = norm2(k.x.sM / r.sx_hat * c, k.y.sM / r.sy_hat * sn);
  g.FM = norm2(k.x.FM * c, k.y.FM * sn);
  g.sS = norm2(k.x.sS / r.sx_hat * c, k.y.sS / r.sy_hat * sn);
  g.FS = norm2(k.x.FS * c, k.y.FS * sn);
  const CurveValue v = characteristic(g, r.s);
  r.F_over_s = v.F_over_s;
  // F cos(phi) = (F/s) sx/sx_hat: finite at s = 0
  r.Fx = v.F_over_s * sxn;
  r.Fy = v.F_over_s * syn;
  return r;
}

double vertical_force(const Vertical& v, double dz, double dz_rate) {
  if (dz <= 0) return 0.0;
  double F = v.a1 * dz + v.a2 * dz * dz + v.damping * dz_rate;
  const double r = v.r0 - dz;
  if (v.k_bottom > 0 && r < v.r_bottom) F += v.k_bottom * (v.r_bottom - r);
  return std::max(F, 0.0);
}

double static_deflection(const Vertical& v, double Fz) {
  if (Fz <= 0) return 0.0;
  if (v.a2 == 0) return Fz / v.a1;
  return (-v.a1 + std::sqrt(v.a1 * v.a1 + 4 * v.a2 * Fz)) / (2 * v.a2);
}

Forces evaluate(const Coefficients& c, const Kinematics& k, double dz, double mu, Detail* detail) {
  Forces f;
  f.Fz = k.Fz;
  if (k.Fz <= 0) return f;
  const LoadedCurves curves = at_load(c, k.Fz, mu);
  const double L = contact_length(k.r0, dz);
  const double r_dyn = dynamic_radius(k.r0, dz);
  const double v_ref = r_dyn * std::fabs(k.omega) + 0.01;
  const double sy_slip = -std::tan(k.alpha);
  const double sy_camber = camber_slip(L, k.omega, k.gamma, v_ref);
  const Combined fc = combined_forces(curves, k.kappa, sy_slip + sy_camber);
  f.Fx = fc.Fx;
  f.Fy = fc.Fy;
  // the trail follows the slip angle's lateral slip (Rill sec. 3.3.3)
  const double n = trail_over_length(curves.trail, sy_slip) * L;
  f.Mz = -n * f.Fy;
  if (detail) *detail = {fc, n, v_ref, sy_camber};
  // rolling resistance opposes the spin, faded in below 0.1 m/s of rolling speed
  const double roll = std::clamp(r_dyn * k.omega / 0.1, -1.0, 1.0);
  f.My = -c.rolling_resistance * k.Fz * r_dyn * roll;
  return f;
}

}  // namespace motive::tmeasy
