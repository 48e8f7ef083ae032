// Smooth contact (contact.h) against independent references: closed-form
// rest penetrations (Hooke: m g / k; Hertz: Johnson 1985 eq. 4.23), rolling
// without slip down a slope (a = g sin(theta) / (1 + I / (m r^2))), sliding
// beyond atan(mu) (a = g (sin - mu cos)), restitution of a bouncing ball,
// a stack of boxes at rest, mesh and convex hull vs plane, bad input.
#include "support/contact_test_util.h"
#include "support/temp_dir.h"
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

namespace motive {
namespace {

constexpr double kG = 9.81;

ContactMaterial material(double E, double nu, double e, double mu) {
  ContactMaterial m;
  m.young_modulus = E, m.poisson_ratio = nu, m.restitution = e, m.friction = mu;
  return m;
}

// E* of two materials (Johnson 1985, eq. 4.22), evaluated here on its own.
double effective_modulus(const ContactMaterial& a, const ContactMaterial& b) {
  return 1 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.young_modulus +
              (1 - b.poisson_ratio * b.poisson_ratio) / b.young_modulus);
}

// A ground plane through the origin, tilted about world y by `tilt` (its
// surface then descends towards +x).
void add_ground(System& sys, const ContactMaterial& m, double tilt = 0) {
  ContactShapeSpec g;
  g.name = "ground";
  g.body = kGround;
  g.shape = ContactShape::plane();
  g.shape.R_BS = Eigen::AngleAxisd(tilt, Vec3::UnitY()).toRotationMatrix();
  g.material = m;
  sys.add_contact_shape(g);
}

BodyId add_body(System& sys, const std::string& name, double mass, const Vec3& inertia, const Vec3& p,
                const Quat& q = Quat::Identity()) {
  BodySpec b;
  b.name = name;
  b.mass = mass;
  b.inertia_B = inertia.asDiagonal();
  b.position_W = p;
  b.orientation_WB = q;
  return sys.add_body(b);
}

using test::shape_on;

void run(System& sys, double duration, double h = 2e-3) {
  const int n = static_cast<int>(std::lround(duration / h));
  for (int i = 0; i < n; ++i) sys.step(h);
}

// Hertz: a sphere resting on a plane, f = 4/3 E* sqrt(R) d^(3/2) = m g.
TEST(Contact, HertzSphereRestsAtTheHertzPenetration) {
  System sys;
  const ContactMaterial m = material(1e7, 0.3, 0.3, 0.5);
  add_ground(sys, m);
  const double r = 0.2, mass = 10;
  const BodyId ball = add_body(sys, "ball", mass, Vec3::Constant(0.4 * mass * r * r), Vec3(0, 0, r + 0.01));
  shape_on(sys, "ball", ball, ContactShape::sphere(r), m);
  sys.finalize();
  run(sys, 3.0);
  const double E = effective_modulus(m, m);
  const double expected = std::pow(3 * mass * kG / (4 * E * std::sqrt(r)), 2.0 / 3.0);
  const double depth = r - sys.body(ball).p_W.z();
  EXPECT_NEAR(depth, expected, 1e-3 * expected);
  EXPECT_LT(sys.body(ball).v_W.norm(), 1e-6);
  ASSERT_EQ(sys.contacts().size(), 1u);
  EXPECT_NEAR(sys.contact_resultant(ball).force_W.z(), mass * kG, 1e-6 * mass * kG);
}

// Hooke: k_n = 16/15 sqrt(R) E* (15 m v_c^2 / (16 sqrt(R) E*))^(1/5)
// (Fleischmann TR-2015-06); a wheel (cylinder, axis y) touches along a line
// represented by its two end points, so the rest penetration is m g / (2 k_n).
TEST(Contact, HookeWheelRestsAtMgOverK) {
  System sys;
  ContactSettings cs;
  cs.model = ContactForceModel::Hooke;
  cs.characteristic_speed = 1.0;
  sys.set_contact_settings(cs);
  const ContactMaterial m = material(2e7, 0.3, 0.2, 0.9);
  add_ground(sys, m);
  const double r = 0.45, mass = 40, half_width = 0.12;
  const Quat q(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));  // body z -> world -y: axis along y
  const BodyId wheel = add_body(sys, "wheel", mass, Vec3(4, 4, 7), Vec3(0, 0, r), q);
  shape_on(sys, "tire", wheel, ContactShape::cylinder(r, half_width), m);
  sys.finalize();
  run(sys, 3.0);
  const double E = effective_modulus(m, m);
  const double k = 16.0 / 15.0 * std::sqrt(r) * E * std::pow(15.0 * mass / (16.0 * std::sqrt(r) * E), 0.2);
  const double expected = mass * kG / (2 * k);
  EXPECT_NEAR(r - sys.body(wheel).p_W.z(), expected, 1e-3 * expected);
  EXPECT_EQ(sys.contacts().size(), 2u);
}

// The same wheel on a static box (an obstacle block) instead of the plane:
// its top face carries the wheel at the same penetration.
TEST(Contact, WheelRestsOnTopOfABox) {
  System sys;
  ContactSettings cs;
  cs.model = ContactForceModel::Hooke;
  sys.set_contact_settings(cs);
  const ContactMaterial m = material(2e7, 0.3, 0.2, 0.9);
  ContactShapeSpec block;
  block.name = "block";
  block.shape = ContactShape::box(Vec3(1.0, 1.0, 0.1));
  block.shape.p_BS = Vec3(0, 0, 0.1);  // top face at z = 0.2
  block.material = m;
  sys.add_contact_shape(block);
  const double r = 0.45, mass = 40, half_width = 0.12;
  const Quat q(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
  const BodyId wheel = add_body(sys, "wheel", mass, Vec3(4, 4, 7), Vec3(0.3, 0, 0.2 + r), q);
  shape_on(sys, "tire", wheel, ContactShape::cylinder(r, half_width), m);
  sys.finalize();
  run(sys, 3.0);
  const double E = effective_modulus(m, m);
  const double k = 16.0 / 15.0 * std::sqrt(r) * E * std::pow(15.0 * mass / (16.0 * std::sqrt(r) * E), 0.2);
  EXPECT_NEAR(0.2 + r - sys.body(wheel).p_W.z(), mass * kG / (2 * k), 1e-3 * mass * kG / (2 * k));
  EXPECT_EQ(sys.contacts().size(), 2u);
  EXPECT_NEAR(sys.body(wheel).p_W.x(), 0.3, 1e-6);
}

struct SlopeRun {
  double v0 = 0, v1 = 0;     // speed along the slope at t = 1 s and t = 2 s
  double omega_r = 0;        // rolling speed omega r at t = 2 s
};

// A solid cylinder (I = m r^2 / 2) released on a plane tilted by theta.
// On a plane, or on a height field sampling that plane (bilinear: exact).
SlopeRun roll_on_slope(double theta, double mu, bool height_field = false) {
  System sys;
  const ContactMaterial m = material(2e8, 0.3, 0.3, mu);
  if (!height_field) {
    add_ground(sys, m, theta);
  } else {
    // 40 m x 4 m, 0.5 m cells: z = -tan(theta) x
    const int rows = 9, columns = 81;
    std::vector<double> h;
    for (int iy = 0; iy < rows; ++iy)
      for (int ix = 0; ix < columns; ++ix) h.push_back(-std::tan(theta) * (-20.0 + 0.5 * ix));
    ContactShapeSpec g;
    g.name = "ground";
    g.shape = ContactShape::height_field(rows, columns, 20, 2, h);
    g.material = m;
    sys.add_contact_shape(g);
  }
  const double r = 0.3, mass = 20, half_width = 0.1;
  const double I = 0.5 * mass * r * r;
  const Vec3 n(std::sin(theta), 0, std::cos(theta));
  const Quat q(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
  const BodyId wheel = add_body(sys, "wheel", mass, Vec3(I, I, I), r * n, q);
  shape_on(sys, "tire", wheel, ContactShape::cylinder(r, half_width), m);
  sys.finalize();
  const Vec3 down(std::cos(theta), 0, -std::sin(theta));
  SlopeRun out;
  run(sys, 1.0);
  out.v0 = sys.body(wheel).v_W.dot(down);
  run(sys, 1.0);
  out.v1 = sys.body(wheel).v_W.dot(down);
  out.omega_r = std::abs(sys.body(wheel).w_W().y()) * r;
  return out;
}

TEST(Contact, WheelRollsDownASlopeWithoutSlip) {
  const double theta = 10 * std::numbers::pi / 180;
  const SlopeRun s = roll_on_slope(theta, 0.8);
  const double a_expected = kG * std::sin(theta) / (1 + 0.5);
  EXPECT_NEAR(s.v1 - s.v0, a_expected, 0.01 * a_expected);
  EXPECT_NEAR(s.omega_r, s.v1, 0.01 * s.v1);
}

TEST(Contact, WheelRollsDownAHeightFieldSlopeWithoutSlip) {
  const double theta = 10 * std::numbers::pi / 180;
  const SlopeRun s = roll_on_slope(theta, 0.8, true);
  const double a_expected = kG * std::sin(theta) / (1 + 0.5);
  EXPECT_NEAR(s.v1 - s.v0, a_expected, 0.01 * a_expected);
  EXPECT_NEAR(s.omega_r, s.v1, 0.01 * s.v1);
}

// A ball on a flat height field 0.3 m up rests at the Hertz penetration.
TEST(Contact, BallRestsOnAHeightField) {
  System sys;
  const ContactMaterial m = material(1e7, 0.3, 0.3, 0.5);
  ContactShapeSpec g;
  g.name = "ground";
  g.shape = ContactShape::height_field(3, 3, 1, 1, std::vector<double>(9, 0.3));
  g.material = m;
  sys.add_contact_shape(g);
  const double r = 0.2, mass = 10;
  const BodyId ball = add_body(sys, "ball", mass, Vec3::Constant(0.4 * mass * r * r), Vec3(0.37, -0.2, 0.3 + r));
  shape_on(sys, "ball", ball, ContactShape::sphere(r), m);
  sys.finalize();
  run(sys, 3.0);
  const double E = effective_modulus(m, m);
  const double expected = std::pow(3 * mass * kG / (4 * E * std::sqrt(r)), 2.0 / 3.0);
  EXPECT_NEAR(0.3 + r - sys.body(ball).p_W.z(), expected, 1e-3 * expected);
}

// A box on a slope: held below atan(mu) (a slow creep of the regularized
// friction), sliding with a = g (sin - mu cos) above it.
double box_speed_on_slope(double theta, double mu, double t_end, double* accel) {
  System sys;
  const ContactMaterial m = material(2e8, 0.3, 0.3, mu);
  add_ground(sys, m, theta);
  const Vec3 h(0.2, 0.2, 0.1);
  const double mass = 10;
  const Vec3 n(std::sin(theta), 0, std::cos(theta));
  const Quat q(Eigen::AngleAxisd(theta, Vec3::UnitY()));
  const BodyId box = add_body(sys, "box", mass, Vec3(0.13, 0.13, 0.27), h.z() * n, q);
  ContactShape shape = ContactShape::box(h);
  shape_on(sys, "box", box, shape, m);
  sys.finalize();
  const Vec3 down(std::cos(theta), 0, -std::sin(theta));
  run(sys, t_end - 1.0);
  const double v0 = sys.body(box).v_W.dot(down);
  run(sys, 1.0);
  const double v1 = sys.body(box).v_W.dot(down);
  if (accel) *accel = v1 - v0;
  return v1;
}

TEST(Contact, BoxHoldsBelowAtanMuAndSlidesAbove) {
  const double mu = 0.4;
  const double below = std::atan(mu) - 5 * std::numbers::pi / 180;
  const double above = std::atan(mu) + 5 * std::numbers::pi / 180;
  EXPECT_LT(std::abs(box_speed_on_slope(below, mu, 2.0, nullptr)), 0.02);  // creep < 2 v_s
  double a = 0;
  box_speed_on_slope(above, mu, 2.0, &a);
  const double a_expected = kG * (std::sin(above) - mu * std::cos(above));
  EXPECT_NEAR(a, a_expected, 0.02 * a_expected);
}

// Apex of the rebound of a ball dropped from `drop` onto the Hooke
// spring-dashpot f = max(0, k d + g d'), by RK4 with a tiny step on the
// one-dimensional equation: the reference for the bounce test.  Without the
// max() (a contact that may pull) the rebound speed would be exactly e times
// the impact speed; the no-pull clamp ends the contact early and returns a
// little more (apex ratio 0.155 instead of e^2 = 0.09 at e = 0.3).
double hooke_rebound_apex(double mass, double k, double g, double drop) {
  // state: height of the lowest point above the plane (negative: penetration), velocity
  double x = 0, v = -std::sqrt(2 * kG * drop);
  const double h = 1e-7;
  auto accel = [&](double xx, double vv) {
    const double f = xx < 0 ? std::max(0.0, k * -xx + g * -vv) : 0.0;
    return f / mass - kG;
  };
  while (x <= 0 || v < 0) {
    if (x > 0 && v < 0) break;
    const double a1 = accel(x, v), a2 = accel(x + 0.5 * h * v, v + 0.5 * h * a1);
    const double a3 = accel(x + 0.5 * h * (v + 0.5 * h * a1), v + 0.5 * h * a2);
    const double a4 = accel(x + h * (v + 0.5 * h * a2), v + h * a3);
    x += h * (v + h / 6 * (a1 + a2 + a3));
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    if (x > 0 && v > 0) return x + v * v / (2 * kG);  // left the plane: ballistic apex
  }
  return x;
}

// The rebound follows the configured restitution: exactly e for the
// unclamped oscillator, and the clamped law's rebound as the reference.
TEST(Contact, BallReboundsWithItsRestitution) {
  for (const double e : {0.3, 0.6, 0.9}) {
    System sys;
    ContactSettings cs;
    cs.model = ContactForceModel::Hooke;
    cs.characteristic_speed = 4.0;
    sys.set_contact_settings(cs);
    const ContactMaterial m = material(1e8, 0.3, e, 0.3);
    add_ground(sys, m);
    const double r = 0.1, drop = 0.8, mass = 1;
    const BodyId ball = add_body(sys, "ball", mass, Vec3::Constant(0.4 * mass * r * r), Vec3(0, 0, r + drop));
    shape_on(sys, "ball", ball, ContactShape::sphere(r), m);
    IntegratorSettings is;
    is.rho_infinity = 1.0;  // no numerical damping in the impact
    sys.set_integrator(is);
    sys.finalize();
    const double h = 1e-4;
    bool bounced = false;
    double apex = 0;
    for (int i = 0; i < 20000; ++i) {
      sys.step(h);
      const double vz = sys.body(ball).v_W.z();
      if (!bounced && vz > 0 && sys.contacts().empty()) bounced = true;
      if (bounced) {
        apex = std::max(apex, sys.body(ball).p_W.z() - r);
        if (vz < 0) break;
      }
    }
    // Hooke's k and g (Fleischmann TR-2015-06), evaluated here on their own
    const double E = effective_modulus(m, m), vc = 4.0;
    const double k = 16.0 / 15.0 * std::sqrt(r) * E * std::pow(15.0 * mass * vc * vc / (16.0 * std::sqrt(r) * E), 0.2);
    const double g = std::sqrt(4 * mass * k / (1 + std::pow(std::numbers::pi / std::log(e), 2)));
    const double reference = hooke_rebound_apex(mass, k, g, drop);
    EXPECT_NEAR(apex, reference, 0.01 * reference) << "e = " << e;
    EXPECT_GT(apex / drop, e * e) << "e = " << e;  // the clamp only adds
  }
}

// Three boxes of decreasing size stacked on the ground: 10 s at rest.
TEST(Contact, StackOfThreeBoxesStaysPut) {
  System sys;
  const ContactMaterial m = material(1e8, 0.3, 0.2, 0.6);
  add_ground(sys, m);
  const double half[3] = {0.5, 0.4, 0.3};
  double z = 0;
  BodyId boxes[3];
  Vec3 start[3];
  for (int i = 0; i < 3; ++i) {
    const double a = half[i], mass = 8 * a * a * a * 1000;
    z += a;
    start[i] = Vec3(0, 0, z);
    boxes[i] = add_body(sys, "box" + std::to_string(i), mass, Vec3::Constant(mass * a * a * 2 / 3), start[i]);
    shape_on(sys, "box" + std::to_string(i), boxes[i], ContactShape::box(Vec3::Constant(a)), m);
    z += a;
  }
  sys.finalize();
  EXPECT_EQ(sys.num_contact_pairs(), 6);  // 3 with the ground, 3 box pairs
  run(sys, 1.0);  // settle onto the contact compressions
  Vec3 settled[3];
  for (int i = 0; i < 3; ++i) settled[i] = sys.body(boxes[i]).p_W;
  for (int k = 1; k < 10; ++k) {
    run(sys, 1.0);
    for (int i = 0; i < 3; ++i) {
      const Vec3 d = sys.body(boxes[i]).p_W - start[i];
      EXPECT_LT(std::hypot(d.x(), d.y()), 1e-6) << "box " << i << " at t = " << sys.time();
      // compressions of the Hertz vertex contacts below it: a few mm
      EXPECT_LT(std::abs(d.z()), 1e-2) << "box " << i << " at t = " << sys.time();
      EXPECT_LT((sys.body(boxes[i]).p_W - settled[i]).norm(), 1e-6) << "box " << i << " drifted";
      EXPECT_LT(sys.body(boxes[i]).v_W.norm(), 1e-4);
    }
  }
  EXPECT_LT(sys.kinetic_energy(), 1e-6);
}

std::string write_cube_obj(double a) {
  const std::string path = test_support::process_temp_dir() + "motive_cube.obj";
  std::ofstream f(path);
  for (int i = 0; i < 8; ++i)
    f << "v " << ((i & 1) ? a : -a) << ' ' << ((i & 2) ? a : -a) << ' ' << ((i & 4) ? a : -a) << '\n';
  // six quads (fanned into twelve triangles by the reader)
  f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return path;
}

// A cube as a mesh (read from OBJ) and as a convex hull resting on a plane:
// four vertices carry m g / 4 each by the Hertz law with the shape's contact radius.
TEST(Contact, MeshAndConvexHullRestOnAPlane) {
  const ContactShape cube = read_obj_mesh(write_cube_obj(0.25));
  ASSERT_EQ(cube.triangles.size(), 12u);
  for (bool as_mesh : {true, false}) {
    System sys;
    const ContactMaterial m = material(1e8, 0.3, 0.2, 0.6);
    add_ground(sys, m);
    const double mass = 20;
    const BodyId b = add_body(sys, "cube", mass, Vec3::Constant(mass * 0.25 * 0.25 * 2 / 3), Vec3(0, 0, 0.26));
    ContactShape s = as_mesh ? cube : ContactShape::convex_hull(cube.vertices_S);
    s.contact_radius = 0.05;
    shape_on(sys, "cube", b, s, m);
    sys.finalize();
    run(sys, 2.0);
    const double E = effective_modulus(m, m);
    const double expected = std::pow(3 * mass * kG / 4 / (4 * E * std::sqrt(0.05)), 2.0 / 3.0);
    EXPECT_NEAR(0.25 - sys.body(b).p_W.z(), expected, 1e-3 * expected) << (as_mesh ? "mesh" : "hull");
    EXPECT_EQ(sys.contacts().size(), 4u);
  }
}

// The same many-body scene with the serial and the TBB pair loop.
std::vector<double> pile_state(bool parallel, int steps) {
  System sys;
  ContactSettings cs;
  cs.parallel = parallel;
  cs.parallel_min_pairs = 1;
  sys.set_contact_settings(cs);
  const ContactMaterial m = material(1e7, 0.3, 0.3, 0.5);
  add_ground(sys, m);
  int k = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j, ++k) {
      const Vec3 p(0.19 * i + 0.01 * j, 0.19 * j, 0.1 + 0.05 * ((i + j) % 3));
      const BodyId b = add_body(sys, "ball" + std::to_string(k), 1, Vec3::Constant(0.004), p);
      ContactShape s = (k % 4 == 3) ? ContactShape::box(Vec3::Constant(0.09)) : ContactShape::sphere(0.1);
      shape_on(sys, "ball" + std::to_string(k), b, s, m);
    }
  sys.finalize();
  for (int i = 0; i < steps; ++i) sys.step(2e-3);
  return test::state_and_contact_forces(sys);
}

TEST(Contact, SerialAndParallelLoopsAreBitwiseIdentical) {
  test::expect_bitwise_equal(pile_state(false, 300), pile_state(true, 300));
}

TEST(Contact, BadInputIsRefusedNamingTheShapeOrFile) {
  System sys;
  const BodyId b = add_body(sys, "ball", 1, Vec3::Constant(0.01), Vec3::Zero());
  ContactShapeSpec s;
  s.name = "soft ball";
  s.body = b;
  s.shape = ContactShape::sphere(0.1);
  s.material.young_modulus = -5;
  try {
    sys.add_contact_shape(s);
    FAIL() << "a negative modulus was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("contact shape 'soft ball': Young's modulus"), std::string::npos) << e.what();
  }
  s.material = ContactMaterial{};
  s.shape.radius = 0;
  EXPECT_THROW(sys.add_contact_shape(s), ModelError);
  try {
    read_obj_mesh("/nonexistent/tire.obj");
    FAIL() << "a missing OBJ file was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/tire.obj"), std::string::npos) << e.what();
  }
  // a plane must be static
  s.shape = ContactShape::plane();
  EXPECT_THROW(sys.add_contact_shape(s), ModelError);
  // (every pair of body shapes has a path now, FCL's for those without a
  // closed form: test_contact_fcl.cpp; what it still refuses is tested there)
}

}  // namespace
}  // namespace motive
