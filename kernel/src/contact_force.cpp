// SMC force laws as collected in Fleischmann, "On the Hertzian contact",
// SBEL TR-2015-06, and used by Tasora et al. 2016 (Chrono's SMC):
//
// Hertz (point contact of two elastic bodies, Johnson 1985 eq. 4.23):
//   f_e = 4/3 E* sqrt(R*) delta^(3/2),  S_n = df_e/ddelta = 2 E* sqrt(R* delta),
// with the viscous term of Tsuji, Tanaka & Ishida (Powder Technol. 71, 1992),
//   g_n = -2 sqrt(5/6) beta sqrt(S_n m*),  beta = ln e / sqrt(ln^2 e + pi^2),
// whose coefficient of restitution does not depend on the impact speed.
//
// Hooke (linear spring-dashpot): k_n chosen so that an impact at the
// characteristic speed v_c reaches the Hertz penetration of that impact,
//   k_n = 16/15 sqrt(R*) E* (15 m* v_c^2 / (16 sqrt(R*) E*))^(1/5),
// and the damping of the linear oscillator whose rebound speed is e times
// its impact speed (the logarithmic decrement over half a period):
//   g_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)).
//
// Tangential, Chrono's SMC law (FrictionLaw::SmcOneStep; Chrono
// ChDefaultContactForceTorqueSMC, release 9/10): the Mindlin stiffness
// k_t = 8 G* sqrt(R* delta) (Hertz) or k_n (Hooke) acting on the one-step
// tangential displacement |v_t| h, plus the damping g_t of the normal law
// with k_t in place of S_n (Hertz) or g_n (Hooke), capped by Coulomb.
// Two departures, both deliberate: Chrono applies no friction below a slip
// speed of 1e-4 m/s (ChSystemSMC::SetSlipVelocityThreshold), a step in the
// force that the implicit iteration would chatter on, while the viscous law
// is already continuous through zero; and m* against a fixed body is the
// free body's mass here, where Chrono takes its fixed terrain body's
// default 1 kg into m1 m2 / (m1 + m2).
#include "contact_force.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motive::detail {

PairMaterial combine(const ContactMaterial& a, const ContactMaterial& c) {
  PairMaterial m;
  m.effective_modulus = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
                               (1 - c.poisson_ratio * c.poisson_ratio) / c.young_modulus);
  auto shear_compliance = [](const ContactMaterial& x) {
    // (2 - nu) / G with G = E / (2 (1 + nu))
    return 2 * (2 - x.poisson_ratio) * (1 + x.poisson_ratio) / x.young_modulus;
  };
  m.shear_modulus = 1.0 / (shear_compliance(a) + shear_compliance(c));
  m.friction_law = a.friction_law == FrictionLaw::SmcOneStep || c.friction_law == FrictionLaw::SmcOneStep
                       ? FrictionLaw::SmcOneStep
                       : FrictionLaw::Regularized;
  m.restitution = std::min(a.restitution, c.restitution);
  m.friction = std::min(a.friction, c.friction);
  return m;
}

NormalForce normal_force(const ContactSettings& settings, const PairMaterial& material, double radius, double mass,
                         double delta, double delta_dot) {
  NormalForce out;
  if (!(delta > 0)) return out;
  const double e = std::clamp(material.restitution, 1e-6, 1.0);
  const double log_e = std::log(e);
  const double E = material.effective_modulus;
  double k, g;
  if (settings.model == ContactForceModel::Hertz) {
    const double sqrt_Rd = std::sqrt(radius * delta);
    const double Sn = 2 * E * sqrt_Rd;
    const double beta = log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
    k = 2.0 / 3.0 * Sn;  // f_e = k delta
    g = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(Sn * mass);
    out.force = k * delta + g * delta_dot;
    out.stiffness = Sn;  // d(k delta)/d delta
    out.energy = 0.4 * k * delta * delta;  // integral of 4/3 E* sqrt(R) d^1.5
  } else {
    const double sqrt_R = std::sqrt(radius);
    const double vc = settings.characteristic_speed;
    k = 16.0 / 15.0 * sqrt_R * E * std::pow(15.0 * mass * vc * vc / (16.0 * sqrt_R * E), 0.2);
    g = e >= 1.0 ? 0.0 : std::sqrt(4 * mass * k / (1 + std::pow(std::numbers::pi / log_e, 2)));
    out.force = k * delta + g * delta_dot;
    out.stiffness = k;
    out.energy = 0.5 * k * delta * delta;
  }
  out.damping = g;
  if (!(out.force > 0)) {
    // the surfaces separate faster than the spring pushes: no pull
    out.force = out.stiffness = out.damping = 0;
  }
  return out;
}

FrictionForce friction_force(double mu, double normal_force, const Vec3& vt, const Vec3& n, double slip_speed) {
  FrictionForce out;
  if (!(normal_force > 0) || !(mu > 0)) return out;
  const double s2 = vt.squaredNorm() + slip_speed * slip_speed;
  const double s = std::sqrt(s2);
  const double c = mu * normal_force / s;
  out.force_W = -c * vt;
  const Mat3 P = Mat3::Identity() - n * n.transpose();
  out.damping = c * (P - vt * vt.transpose() / s2);
  return out;
}

double smc_tangential_coefficient(const ContactSettings& settings, const PairMaterial& material, double radius,
                                  double mass, double delta, double step) {
  if (!(delta > 0)) return 0;
  if (settings.model == ContactForceModel::Hooke) {
    // k_t = k_n, g_t = g_n: the normal law at unit penetration and zero rate
    const NormalForce unit = normal_force(settings, material, radius, mass, delta, 0);
    return unit.stiffness * step + unit.damping;
  }
  const double e = std::clamp(material.restitution, 1e-6, 1.0);
  const double log_e = std::log(e);
  const double beta = log_e / std::sqrt(log_e * log_e + std::numbers::pi * std::numbers::pi);
  const double kt = 8 * material.shear_modulus * std::sqrt(radius * delta);
  const double gt = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * mass);
  return kt * step + gt;
}

FrictionForce smc_friction_force(double mu, double normal_force, double coefficient, const Vec3& vt, const Vec3& n) {
  FrictionForce out;
  if (!(normal_force > 0) || !(mu > 0) || !(coefficient > 0)) return out;
  const Mat3 P = Mat3::Identity() - n * n.transpose();
  const double speed = vt.norm();
  const double cap = mu * normal_force;
  if (coefficient * speed <= cap) {
    out.force_W = -coefficient * vt;
    out.damping = coefficient * P;
    return out;
  }
  const double c = cap / speed;
  out.force_W = -c * vt;
  out.damping = c * (P - vt * vt.transpose() / (speed * speed));
  return out;
}

}  // namespace motive::detail
