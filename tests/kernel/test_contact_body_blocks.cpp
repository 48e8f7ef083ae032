// Body-body contact kept to each body's own blocks of the iteration matrix
// (ContactMatrixCoupling::BodyBlocks, contact.h) against independent
// references: the contact force stays exact, so momentum is conserved to
// round-off and a Hooke impact restores the restitution e (the linear
// oscillator's closed form, Fleischmann TR-2015-06); a stack rests at the
// same state as with the full Jacobian (the converged equations are the
// same); and a ring of bodies that may each touch every one of a few hubs
// keeps a factor linear in the ring's length, where the full Jacobian's
// reserved coupling blocks grow it with every hub.
#include "support/contact_test_util.h"
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace motive {
namespace {

ContactMaterial material(double e) {
  ContactMaterial m;
  m.young_modulus = 1e8, m.poisson_ratio = 0.3, m.restitution = e, m.friction = 0.4;
  return m;
}

BodyId add_ball(System& sys, const std::string& name, double mass, double r, const Vec3& p, const Vec3& v,
                ContactMatrixCoupling coupling) {
  BodySpec b;
  b.name = name;
  b.mass = mass;
  b.inertia_B = Vec3::Constant(0.4 * mass * r * r).asDiagonal();
  b.position_W = p;
  b.velocity_W = v;
  const BodyId id = sys.add_body(b);
  ContactShapeSpec s;
  s.name = name;
  s.body = id;
  s.shape = ContactShape::sphere(r);
  s.material = material(0.7);
  s.matrix_coupling = coupling;
  sys.add_contact_shape(s);
  return id;
}

// The relative speed after a head-on Hooke impact at approach speed u of a
// pair of reduced mass mu: RK4 on the clamped damped spring (the law never
// pulls), f = max(0, k d + g d'), mu d'' = -f.
double hooke_separation_speed(double mu, double k, double g, double u) {
  double d = 0, v = u;  // penetration and its rate
  const double h = 1e-8;
  auto accel = [&](double dd, double vv) { return -std::max(0.0, k * dd + g * vv) / mu; };
  while (true) {
    const double a1 = accel(d, v), a2 = accel(d + 0.5 * h * v, v + 0.5 * h * a1);
    const double a3 = accel(d + 0.5 * h * (v + 0.5 * h * a1), v + 0.5 * h * a2);
    const double a4 = accel(d + h * (v + 0.5 * h * a2), v + h * a3);
    d += h * (v + h / 6 * (a1 + a2 + a3));
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    if (d < 0) return -v;
  }
}

// Two balls of unequal mass meet head-on without gravity: momentum before =
// after (equal and opposite forces), and they separate at the speed of the
// clamped Hooke oscillator (Fleischmann TR-2015-06's k and g from the pair's
// reduced mass, E* and R*, evaluated here on their own).
TEST(ContactBodyBlocks, HeadOnImpactConservesMomentumAndRestoresTheRestitution) {
  for (const bool fast : {false, true}) {
    System sys;
    sys.set_gravity(Vec3::Zero());
    ContactSettings cs;
    cs.model = ContactForceModel::Hooke;
    cs.characteristic_speed = 2.0;
    sys.set_contact_settings(cs);
    IntegratorSettings is;
    is.rho_infinity = 1.0;
    is.fast_mode = fast;
    sys.set_integrator(is);
    const double r = 0.1, m1 = 2.0, m2 = 5.0, v1 = 1.0, v2 = -0.5;
    const BodyId a = add_ball(sys, "a", m1, r, Vec3(-0.15, 0, 0), Vec3(v1, 0, 0), ContactMatrixCoupling::BodyBlocks);
    const BodyId b = add_ball(sys, "b", m2, r, Vec3(0.15, 0, 0), Vec3(v2, 0, 0), ContactMatrixCoupling::Full);
    sys.finalize();
    const double p0 = m1 * v1 + m2 * v2;
    bool touched = false;
    for (int i = 0; i < 4000; ++i) {
      sys.step(5e-5);
      if (!sys.contacts().empty()) touched = true;
      else if (touched) break;
      // Newton's iterations converge on the exact, equal and opposite
      // forces; fast mode's one linearized iteration moves each body with
      // its own block only, so its momentum drifts by the linearization's
      // error (about 1e-5 of the bodies' momenta here; the full Jacobian
      // keeps it to round-off)
      const double p = m1 * sys.body(a).v_W.x() + m2 * sys.body(b).v_W.x();
      const double scale = std::abs(m1 * v1) + std::abs(m2 * v2);
      ASSERT_NEAR(p, p0, (fast ? 5e-5 : 1e-10) * scale) << "fast " << fast << " t = " << sys.time();
    }
    ASSERT_TRUE(touched);
    const double rebound = sys.body(b).v_W.x() - sys.body(a).v_W.x();
    const double mu = m1 * m2 / (m1 + m2), R = r / 2, vc = 2.0, e = 0.7;
    const double E = 1 / (2 * (1 - 0.3 * 0.3) / 1e8);
    const double k = 16.0 / 15.0 * std::sqrt(R) * E * std::pow(15.0 * mu * vc * vc / (16.0 * std::sqrt(R) * E), 0.2);
    const double g = std::sqrt(4 * mu * k / (1 + std::pow(std::numbers::pi / std::log(e), 2)));
    const double reference = hooke_separation_speed(mu, k, g, v1 - v2);
    EXPECT_NEAR(rebound, reference, 0.01 * reference) << "fast " << fast;
  }
}

// A stack of two boxes on the ground settles to the same state with either
// coupling (Newton's iterations converge on the same equations).
TEST(ContactBodyBlocks, StackSettlesWhereTheFullJacobianPutsIt) {
  Vec3 top[2];
  for (int k = 0; k < 2; ++k) {
    const ContactMatrixCoupling coupling = k ? ContactMatrixCoupling::BodyBlocks : ContactMatrixCoupling::Full;
    System sys;
    ContactShapeSpec g;
    g.name = "ground";
    g.body = kGround;
    g.shape = ContactShape::plane();
    g.material = material(0.2);
    sys.add_contact_shape(g);
    double z = 0;
    BodyId boxes[2];
    for (int i = 0; i < 2; ++i) {
      const double a = i ? 0.3 : 0.5, mass = 8 * a * a * a * 1000;
      z += a;
      BodySpec b;
      b.name = "box" + std::to_string(i);
      b.mass = mass;
      b.inertia_B = Vec3::Constant(mass * a * a * 2 / 3).asDiagonal();
      b.position_W = Vec3(0, 0, z);
      boxes[i] = sys.add_body(b);
      ContactShapeSpec s;
      s.name = b.name;
      s.body = boxes[i];
      s.shape = ContactShape::box(Vec3::Constant(a));
      s.material = material(0.2);
      s.matrix_coupling = coupling;
      sys.add_contact_shape(s);
      z += a;
    }
    sys.finalize();
    for (int i = 0; i < 1000; ++i) sys.step(2e-3);
    top[k] = sys.body(boxes[1]).p_W;
    EXPECT_LT(sys.body(boxes[1]).v_W.norm(), 1e-4) << "coupling " << k;
  }
  EXPECT_LT((top[0] - top[1]).norm(), 1e-7);
}

// The factor's size for a chain of n links (revolute-free: each link tied to
// the next by a spring-damper) whose every link may touch each of four hubs.
long factor_nonzeros(int n, ContactMatrixCoupling coupling) {
  System sys;
  sys.set_gravity(Vec3::Zero());
  std::vector<BodyId> hubs;
  for (int h = 0; h < 4; ++h) {
    BodySpec b;
    b.name = "hub" + std::to_string(h);
    b.mass = 10;
    b.inertia_B = Mat3::Identity();
    b.position_W = Vec3(2.0 * h, 0, 5);
    hubs.push_back(sys.add_body(b));
    ContactShapeSpec s;
    s.name = b.name;
    s.body = hubs.back();
    s.shape = ContactShape::sphere(0.2);
    s.material = material(0.2);
    s.group = 2, s.mask = 4;
    s.matrix_coupling = coupling;
    sys.add_contact_shape(s);
  }
  BodyId previous = kGround;
  for (int i = 0; i < n; ++i) {
    BodySpec b;
    b.name = "link" + std::to_string(i);
    b.mass = 1;
    b.inertia_B = Mat3::Identity() * 0.01;
    b.position_W = Vec3(0.3 * i, 0, 0);
    const BodyId link = sys.add_body(b);
    ContactShapeSpec s;
    s.name = b.name;
    s.body = link;
    s.shape = ContactShape::sphere(0.1);
    s.material = material(0.2);
    s.group = 4, s.mask = 2;
    sys.add_contact_shape(s);
    if (previous != kGround) {
      SpringDamperSpec sd;
      sd.name = "spring" + std::to_string(i);
      sd.body_A = previous, sd.body_C = link;
      sd.point_A_W = b.position_W - Vec3(0.3, 0, 0), sd.point_C_W = b.position_W;
      sd.stiffness = 1e3;
      sys.add_spring_damper(sd);
    }
    previous = link;
  }
  sys.finalize();
  EXPECT_EQ(sys.num_contact_pairs(), 4 * n);
  return sys.solver_statistics().factor_nonzeros;
}

TEST(ContactBodyBlocks, AChainThatMayTouchEveryHubKeepsALinearFactor) {
  const long body_blocks_40 = factor_nonzeros(40, ContactMatrixCoupling::BodyBlocks);
  const long body_blocks_80 = factor_nonzeros(80, ContactMatrixCoupling::BodyBlocks);
  const long full_40 = factor_nonzeros(40, ContactMatrixCoupling::Full);
  // a chain alone: each link couples to the next only (6 x 12 per link), so
  // doubling the links doubles the factor within the ends' constant
  EXPECT_LT(body_blocks_80, 2 * body_blocks_40 + 200);
  EXPECT_GT(body_blocks_80, 2 * body_blocks_40 - 200);
  // the full Jacobian reserves each link's 6 x 6 coupling with each of the
  // four hubs: at least 4 x 36 more entries a link
  EXPECT_GT(full_40, body_blocks_40 + 40 * 4 * 36);
}

}  // namespace
}  // namespace motive
