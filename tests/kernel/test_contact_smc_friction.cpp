// FrictionLaw::SmcOneStep (contact.h), Chrono's SMC tangential law, against
// hand calculations from its published formulas (Fleischmann, "On the
// Hertzian contact", SBEL TR-2015-06; Chrono ChDefaultContactForceTorqueSMC):
// a box on a plane pushed below mu m g creeps at the speed where the viscous
// force (k_t h + g_t) v of its four corner contacts balances the push, and
// pushed above it slides with a = F/m - mu g; the pair takes the law when
// either material asks for it.
#include "support/contact_test_util.h"
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace motive {
namespace {

constexpr double kG = 9.81;
constexpr double kStep = 2e-3;

ContactMaterial smc_material(double mu, FrictionLaw law) {
  ContactMaterial m;
  m.young_modulus = 2e8, m.poisson_ratio = 0.3, m.restitution = 0.3, m.friction = mu;
  m.friction_law = law;
  return m;
}

struct Push {
  double speed = 0;  // m/s along x at the end
  double accel = 0;  // m/s^2 along x over the last second
};

// A 10 kg box (0.4 x 0.4 x 0.2 m) on a plane, at rest for 1 s, then pushed
// along x by `force` at its bottom face's centre (no tipping moment) for 2 s.
Push push_box(const ContactSettings& settings, double force, FrictionLaw ground_law, FrictionLaw box_law) {
  System sys;
  sys.set_contact_settings(settings);
  ContactShapeSpec g;
  g.name = "ground";
  g.shape = ContactShape::plane();
  g.material = smc_material(0.5, ground_law);
  sys.add_contact_shape(g);
  BodySpec b;
  b.name = "box";
  b.mass = 10;
  b.inertia_B = Vec3(0.13, 0.13, 0.27).asDiagonal();
  b.position_W = Vec3(0, 0, 0.1);
  const BodyId box = sys.add_body(b);
  test::shape_on(sys, "box", box, ContactShape::box(Vec3(0.2, 0.2, 0.1)), smc_material(0.5, box_law));
  sys.finalize();
  auto run = [&](double t, bool push) {
    for (int i = 0; i < std::lround(t / kStep); ++i) {
      sys.clear_external_loads();
      const Vec3 p = sys.body(box).p_W - Vec3(0, 0, 0.1);
      if (push) sys.add_external_force(box, Vec3(force, 0, 0), p);
      sys.step(kStep);
    }
  };
  run(1.0, false);
  run(1.0, true);
  const double v0 = sys.body(box).v_W.x();
  run(1.0, true);
  return {sys.body(box).v_W.x(), sys.body(box).v_W.x() - v0};
}

// The viscous coefficient of one corner (Hertz, R* = the box's contact
// radius 0.1 m, load m g / 4), from the formulas alone.
double corner_coefficient(double mass) {
  const double E = 2e8, nu = 0.3, e = 0.3, R = 0.1;
  const double E_star = 1 / (2 * (1 - nu * nu) / E);
  const double G = E / (2 * (1 + nu));
  const double G_star = 1 / (2 * (2 - nu) / G);
  const double delta = std::pow(3 * (mass * kG / 4) / (4 * E_star * std::sqrt(R)), 2.0 / 3.0);
  const double kt = 8 * G_star * std::sqrt(R * delta);
  const double beta = std::log(e) / std::sqrt(std::pow(std::log(e), 2) + std::pow(std::numbers::pi, 2));
  const double gt = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * mass);
  return kt * kStep + gt;
}

TEST(ContactSmcFriction, BoxCreepsAtTheViscousSpeedBelowMuMg) {
  const double push = 20;  // N, 0.4 of mu m g
  const Push p = push_box(ContactSettings{}, push, FrictionLaw::Regularized, FrictionLaw::SmcOneStep);
  const double expected = push / (4 * corner_coefficient(10));
  EXPECT_NEAR(p.speed, expected, 0.01 * expected);
  EXPECT_LT(std::abs(p.accel), 1e-3 * expected);  // steady
}

TEST(ContactSmcFriction, EitherMaterialAsksForTheLaw) {
  const double push = 20;
  const Push a = push_box(ContactSettings{}, push, FrictionLaw::SmcOneStep, FrictionLaw::Regularized);
  const Push b = push_box(ContactSettings{}, push, FrictionLaw::Regularized, FrictionLaw::SmcOneStep);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_NEAR(a.speed, push / (4 * corner_coefficient(10)), 0.01 * a.speed);
  // neither: the regularized law, whose creep balances mu m g v / sqrt(v^2 + v_s^2)
  // against the push (v_s = 0.01 m/s)
  const Push r = push_box(ContactSettings{}, push, FrictionLaw::Regularized, FrictionLaw::Regularized);
  const double creep = 0.01 * push / std::sqrt(std::pow(0.5 * 10 * kG, 2) - push * push);
  EXPECT_NEAR(r.speed, creep, 0.01 * creep);
}

TEST(ContactSmcFriction, BoxSlidesWithCoulombFrictionAboveMuMg) {
  const double push = 80;  // N, above mu m g = 49 N
  const Push p = push_box(ContactSettings{}, push, FrictionLaw::Regularized, FrictionLaw::SmcOneStep);
  const double expected = push / 10 - 0.5 * kG;
  EXPECT_NEAR(p.accel, expected, 0.005 * expected);
}

// Hooke: k_t = k_n, g_t = g_n of Fleischmann's linear law.
TEST(ContactSmcFriction, HookeUsesTheNormalCoefficients) {
  ContactSettings cs;
  cs.model = ContactForceModel::Hooke;
  const double push = 20;
  const Push p = push_box(cs, push, FrictionLaw::Regularized, FrictionLaw::SmcOneStep);
  const double E = 2e8, nu = 0.3, e = 0.3, R = 0.1, m = 10, vc = 1;
  const double E_star = 1 / (2 * (1 - nu * nu) / E);
  const double k = 16.0 / 15.0 * std::sqrt(R) * E_star * std::pow(15.0 * m * vc * vc / (16.0 * std::sqrt(R) * E_star), 0.2);
  const double g = std::sqrt(4 * m * k / (1 + std::pow(std::numbers::pi / std::log(e), 2)));
  const double expected = push / (4 * (k * kStep + g));
  EXPECT_NEAR(p.speed, expected, 0.01 * expected);
}

}  // namespace
}  // namespace motive
