// Force laws of the smooth contact (contact.h): per-pair material, normal
// force with its derivatives, regularized Coulomb friction with its
// damping matrix.  Public so that a plugin's own contact element (a
// sprocket's tooth profile against track pins) uses the same laws as the
// kernel's contact stage; the kernel's src/contact_force.h forwards here.
#pragma once

#include "motive/kernel/contact.h"

namespace motive::detail {

struct PairMaterial {
  double effective_modulus = 0;  // E*, Pa
  double shear_modulus = 0;      // G*, Pa
  double restitution = 0;        // -
  double friction = 0;           // -
  FrictionLaw friction_law = FrictionLaw::Regularized;
};

// E* = 1 / ((1 - nu1^2)/E1 + (1 - nu2^2)/E2) (Johnson, "Contact Mechanics",
// 1985, eq. 4.22), G* = 1 / ((2 - nu1)/G1 + (2 - nu2)/G2) (Mindlin's
// tangential compliance, Johnson sec. 7.2); friction and restitution: the
// smaller one; SmcOneStep if either asks.
PairMaterial combine(const ContactMaterial& a, const ContactMaterial& c);

struct NormalForce {
  double force = 0;      // N, >= 0
  double stiffness = 0;  // d force / d delta, N/m
  double damping = 0;    // d force / d delta_dot, N s/m
  double energy = 0;     // elastic energy stored, J
};

// Normal force at penetration delta > 0 and penetration rate delta_dot, for
// effective radius R* (m, may be infinite for two flat surfaces: then the
// shapes' contact_radius has been used) and effective mass m* (kg).
NormalForce normal_force(const ContactSettings& settings, const PairMaterial& material, double radius, double mass,
                         double delta, double delta_dot);

// Coulomb friction regularized by the slip speed v_s:
//   F_t = -mu f_n v_t / s,  s = sqrt(|v_t|^2 + v_s^2),
// and D = -dF_t/dv_t = mu f_n (I - v_t v_t^T / s^2) / s, projected on the
// tangent plane (symmetric, positive semi-definite).
struct FrictionForce {
  Vec3 force_W = Vec3::Zero();
  Mat3 damping = Mat3::Zero();
};
FrictionForce friction_force(double mu, double normal_force, const Vec3& tangential_velocity_W, const Vec3& normal_W,
                             double slip_speed);

// The viscous coefficient c_t = k_t h + g_t of Chrono's SMC tangential law
// (FrictionLaw::SmcOneStep, contact.h) at penetration delta > 0, step h:
// Hertz k_t = 8 G* sqrt(R* delta), g_t = -2 sqrt(5/6) beta sqrt(k_t m*);
// Hooke k_t = k_n, g_t = g_n (the normal law's own coefficients).
double smc_tangential_coefficient(const ContactSettings& settings, const PairMaterial& material, double radius,
                                  double mass, double delta, double step);

// F_t = -min(c_t, mu f_n / |v_t|) v_t with its damping -dF_t/dv_t: c_t P
// while viscous, mu f_n (P - v_t v_t^T / |v_t|^2) / |v_t| once capped.
FrictionForce smc_friction_force(double mu, double normal_force, double coefficient, const Vec3& tangential_velocity_W,
                                 const Vec3& normal_W);

}  // namespace motive::detail
