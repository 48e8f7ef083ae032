#include "tmsimple_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motive::tmsimple {

double at_load(double X1, double X2, double Fz, double Fz_nom) {
  const double q = Fz / Fz_nom;
  return (2 * X1 - 0.5 * X2) * q + (0.5 * X2 - X1) * q * q;
}

Curve curve_at(const Coefficients& c, const Curve (&data)[2], double Fz, double mu) {
  const double load = std::clamp(Fz, 0.0, c.Fz_max);
  const double scale = mu / c.mu0;
  Curve k;
  k.dF0 = at_load(data[0].dF0, data[1].dF0, load, c.Fz_nom);
  k.FM = scale * at_load(data[0].FM, data[1].FM, load, c.Fz_nom);
  k.FS = std::min(k.FM, scale * at_load(data[0].FS, data[1].FS, load, c.Fz_nom));
  return k;
}

Shape shape(const Curve& k) {
  Shape s;
  if (!(k.FM > 0) || !(k.dF0 > 0)) return s;
  s.K = k.FM;
  s.B = std::numbers::pi - std::asin(std::clamp(k.FS / k.FM, 0.0, 1.0));
  s.A = s.K * s.B / k.dF0;
  return s;
}

double force(const Shape& k, double s) {
  if (!(k.A > 0)) return 0;
  const double F = k.K * std::sin(k.B * (1 - std::exp(-std::fabs(s) / k.A)));
  return s < 0 ? -F : F;
}

Forces combined(const Shape& x, const Shape& y, double sx, double sy) {
  Forces f;
  const double s = std::hypot(sx, sy);
  if (s == 0) return f;
  f.Fx = force(x, s) * sx / s;
  f.Fy = force(y, s) * sy / s;
  return f;
}

Trail estimated_trail(const Coefficients& c, const Shape& y, double Fz) {
  Trail t;
  const double q = std::clamp(Fz, 0.0, c.Fz_max) / c.Fz_nom;
  t.n0_L = 0.178 + (0.19 - 0.178) * (q - 1);
  if (!(y.A > 0)) return t;
  t.syE = 4.6 * y.A;
  const double ratio = std::numbers::pi / (2 * y.B);  // < 1 when the curve has a maximum
  const double sM = ratio < 1 ? -y.A * std::log(1 - ratio) : HUGE_VAL;
  t.sy0 = std::min(1.1 * sM, 0.8 * t.syE);
  return t;
}

double contact_length(double r0, double dz) { return dz > 0 ? 2 * std::sqrt(r0 * dz) : 0; }

}  // namespace motive::tmsimple
