// Force elements against closed-form solutions: a damped oscillator on a
// prismatic joint, a stiff spring's static deflection, a bushing's static
// deflection, a torsion spring's period, bump stops.
#include "motive/kernel/element.h"
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>
#include <numbers>

namespace motive {
namespace {

IntegratorSettings no_damping() {
  IntegratorSettings s;
  s.rho_infinity = 1;
  s.max_iterations = 10;
  return s;
}

// Mass m on a prismatic joint along x, spring k and damper c to the ground:
// x(t) = e^(-zeta w t) (x0 cos wd t + zeta w x0 / wd sin wd t)
// (any vibrations text, e.g. Rao, "Mechanical Vibrations", sec. 2.6).
TEST(SpringDamper, MassOnPrismaticMatchesAnalyticDampedResponse) {
  const double m = 2, k = 200, c = 4, x0 = 0.1;
  System sys;
  sys.set_gravity({0, 0, -9.81});  // normal to the slide: must not matter
  BodySpec spec;
  spec.name = "slider";
  spec.mass = m;
  spec.position_W = {1 + x0, 0, 0};
  const BodyId b = sys.add_body(spec);
  sys.add_prismatic("slide", kGround, b, frame_from_z_axis({1 + x0, 0, 0}, Vec3::UnitX()));
  SpringDamperSpec sd;
  sd.name = "spring";
  sd.body_A = kGround;
  sd.body_C = b;
  sd.point_A_W = {0, 0, 0};
  sd.point_C_W = {1 + x0, 0, 0};
  sd.stiffness = k;
  sd.damping = c;
  sd.free_length = 1.0;
  sys.add_spring_damper(sd);
  sys.set_integrator(no_damping());
  sys.finalize();

  const double w = std::sqrt(k / m), zeta = c / (2 * std::sqrt(k * m)), wd = w * std::sqrt(1 - zeta * zeta);
  const double h = 1e-4;
  double worst = 0;
  for (int i = 1; i <= 30000; ++i) {
    sys.step(h);
    const double t = sys.time();
    const double exact = std::exp(-zeta * w * t) * (x0 * std::cos(wd * t) + zeta * w * x0 / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(sys.body(b).p_W.x() - 1 - exact));
  }
  EXPECT_LT(worst / x0, 1e-4);
  EXPECT_LT(std::abs(sys.body(b).p_W.z()), 1e-12);
}

// A 1e7 N/m spring holding 10 kg against gravity: stable at h = 2e-3 s and
// settling at the static deflection m g / k.
TEST(SpringDamper, StiffSpringIsStableAndGivesStaticDeflection) {
  const double m = 10, k = 1e7, g = 9.81;
  System sys;
  sys.set_gravity({0, 0, -g});
  BodySpec spec;
  spec.name = "mass";
  spec.mass = m;
  spec.position_W = {0, 0, -1};
  const BodyId b = sys.add_body(spec);
  sys.add_prismatic("guide", kGround, b, frame_from_z_axis({0, 0, -1}, Vec3::UnitZ()));
  SpringDamperSpec sd;
  sd.name = "stiff";
  sd.body_A = kGround;
  sd.body_C = b;
  sd.point_A_W = {0, 0, 0};
  sd.point_C_W = {0, 0, -1};
  sd.stiffness = k;
  sd.damping = 0;
  sys.add_spring_damper(sd);
  IntegratorSettings s;
  s.rho_infinity = 0.5;  // numerical damping removes the unresolved 160 Hz mode
  sys.set_integrator(s);
  sys.finalize();
  for (int i = 0; i < 1000; ++i) sys.step(2e-3);
  EXPECT_NEAR(sys.body(b).p_W.z(), -1 - m * g / k, 1e-3 * m * g / k);
  EXPECT_LT(sys.kinetic_energy(), 1e-12);

  // without numerical damping the unresolved mode stays, bounded (the
  // trapezoidal rule is A-stable): energy neither grows nor drifts
  System undamped;
  undamped.set_gravity({0, 0, -g});
  const BodyId c = undamped.add_body(spec);
  undamped.add_prismatic("guide", kGround, c, frame_from_z_axis({0, 0, -1}, Vec3::UnitZ()));
  sd.body_C = c;
  undamped.add_spring_damper(sd);
  IntegratorSettings s1;
  s1.rho_infinity = 1;
  undamped.set_integrator(s1);
  undamped.finalize();
  const double e0 = undamped.total_energy();
  double amplitude = 0;
  for (int i = 0; i < 5000; ++i) {
    undamped.step(2e-3);
    amplitude = std::max(amplitude, std::abs(undamped.body(c).p_W.z() + 1 + m * g / k));
  }
  EXPECT_NEAR(undamped.total_energy(), e0, 1e-6 * std::abs(e0) + 1e-9);
  EXPECT_LE(amplitude, 1.0001 * m * g / k);  // released from the free length: amplitude m g / k
}

TEST(SpringDamper, BumpStopEngagesBelowMinimumLength) {
  System sys;
  sys.set_gravity({0, 0, -9.81});
  BodySpec spec;
  spec.name = "mass";
  spec.mass = 1;
  spec.position_W = {0, 0, -1};
  const BodyId b = sys.add_body(spec);
  sys.add_prismatic("guide", kGround, b, frame_from_z_axis({0, 0, -1}, Vec3::UnitZ()));
  SpringDamperSpec sd;
  sd.name = "stop only";
  sd.body_A = kGround;
  sd.body_C = b;
  sd.point_A_W = {0, 0, -2};  // below the mass: the mass falls onto the stop
  sd.point_C_W = {0, 0, -1};
  sd.damping = 50;
  sd.min_length = 0.5;
  sd.stop_stiffness = 1e5;
  sys.add_spring_damper(sd);
  sys.set_integrator(no_damping());
  sys.finalize();
  for (int i = 0; i < 5000; ++i) sys.step(1e-3);
  // resting on the stop: length 0.5 - m g / k_stop
  EXPECT_NEAR(sys.body(b).p_W.z(), -2 + 0.5 - 9.81 / 1e5, 1e-6);
}

TEST(SpringDamper, NonlinearCurveMatchesItsStaticDeflection) {
  // force = 1000 x + 1e5 x^3 as a table; static load 50 N: solve for x
  std::vector<std::pair<double, double>> pts;
  for (int i = -20; i <= 20; ++i) {
    const double x = 0.01 * i;
    pts.emplace_back(x, 1000 * x + 1e5 * x * x * x);
  }
  System sys;
  sys.set_gravity({0, 0, -10});
  BodySpec spec;
  spec.name = "mass";
  spec.mass = 5;
  spec.position_W = {0, 0, -1};
  const BodyId b = sys.add_body(spec);
  sys.add_prismatic("guide", kGround, b, frame_from_z_axis({0, 0, -1}, Vec3::UnitZ()));
  SpringDamperSpec sd;
  sd.name = "curve";
  sd.body_A = kGround;
  sd.body_C = b;
  sd.point_A_W = {0, 0, 0};
  sd.point_C_W = {0, 0, -1};
  sd.stiffness_curve = Table1D(pts, "curve");
  sd.damping = 100;
  sys.add_spring_damper(sd);
  sys.finalize();
  for (int i = 0; i < 5000; ++i) sys.step(1e-3);
  const double x = -(sys.body(b).p_W.z() + 1);
  // the table interpolates linearly between its points; evaluate it the same way
  const int seg = static_cast<int>(std::floor(x / 0.01));
  const double x0 = 0.01 * seg, x1 = x0 + 0.01;
  auto f = [](double u) { return 1000 * u + 1e5 * u * u * u; };
  const double force = f(x0) + (f(x1) - f(x0)) * (x - x0) / 0.01;
  EXPECT_NEAR(force, 50, 1e-6);
}

// A bushing holding a block against gravity deflects by m g / k_z and keeps
// the block level; a torque about x tilts it by T / k_rx.
TEST(Bushing, StaticDeflectionAndRotation) {
  const double m = 4, g = 9.81, kz = 2e5, krx = 3e3, T = 15;
  System sys;
  sys.set_gravity({0, 0, -g});
  BodySpec spec;
  spec.name = "block";
  spec.mass = m;
  spec.inertia_B = Mat3::Identity() * 0.1;
  const BodyId b = sys.add_body(spec);
  BushingSpec bs;
  bs.name = "mount";
  bs.body_A = kGround;
  bs.body_C = b;
  bs.frame.origin_W = {0, 0, 0};
  bs.stiffness << 1e5, 1e5, kz, krx, 3e3, 3e3;
  bs.damping << 500, 500, 500, 20, 20, 20;
  sys.add_bushing(bs);
  sys.finalize();
  for (int i = 0; i < 3000; ++i) {
    sys.clear_external_loads();
    sys.add_external_torque(b, {T, 0, 0});
    sys.step(1e-3);
  }
  EXPECT_NEAR(sys.body(b).p_W.z(), -m * g / kz, 1e-4 * m * g / kz);
  const Eigen::AngleAxisd rot(sys.body(b).R_WB);
  EXPECT_NEAR(rot.angle() * rot.axis().x(), T / krx, 1e-4 * T / krx);
}

// Torsion pendulum: a disc on a revolute with a rotational spring has the
// period 2 pi sqrt(J / k); energy is conserved without damping.
TEST(RotationalSpringDamper, TorsionPendulumPeriodAndEnergy) {
  const double J = 0.5, k = 20;
  System sys;
  sys.set_gravity({0, 0, 0});
  BodySpec spec;
  spec.name = "disc";
  spec.mass = 3;
  spec.inertia_B = Vec3(0.3, 0.3, J).asDiagonal();
  spec.angular_velocity_B = {0, 0, 1.0};
  const BodyId b = sys.add_body(spec);
  const Frame f = frame_from_z_axis({0, 0, 0}, Vec3::UnitZ());
  sys.add_revolute("axle", kGround, b, f);
  RotationalSpringDamperSpec rs;
  rs.name = "torsion";
  rs.body_A = kGround;
  rs.body_C = b;
  rs.frame = f;
  rs.stiffness = k;
  sys.add_rotational_spring_damper(rs);
  sys.set_integrator(no_damping());
  sys.finalize();
  const double e0 = sys.total_energy();
  double prev = sys.body(b).w_B.z(), t_prev = 0;
  std::vector<double> crossings;
  const double h = 1e-4;
  while (sys.time() < 5) {
    sys.step(h);
    const double w = sys.body(b).w_B.z();
    if (prev > 0 && w <= 0) crossings.push_back(t_prev + h * prev / (prev - w));
    prev = w;
    t_prev = sys.time();
  }
  ASSERT_GE(crossings.size(), 2u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(period, 2 * std::numbers::pi * std::sqrt(J / k), 1e-5);
  EXPECT_NEAR(sys.total_energy(), e0, 1e-6 * e0);
}

}  // namespace
}  // namespace motive

namespace motive {
namespace {

// A line spring-damper's and a rotational spring-damper's matrices, K =
// J^T J dF/dx and C = J^T J dF/dx' (their files' comments), against J
// taken independently: central differences of the length between the
// attachment points, and of the angle of C's marker x axis about A's z axis
// from A's x axis, computed here from the assembly frames.
Quat turn(const Vec3& theta) {
  const double a = theta.norm();
  return a == 0 ? Quat::Identity() : Quat(Eigen::AngleAxisd(a, theta / a));
}

struct TwoBodies {
  System sys;
  BodyId a, c;
  std::vector<BodyKinematics> bodies;  // a pose away from assembly, the ground first
  TwoBodies() {
    BodySpec s;
    s.mass = 1;
    s.name = "A";
    s.position_W = {0, 0, 0};
    a = sys.add_body(s);
    s.name = "C";
    s.position_W = {0.3, 0.2, 0.6};
    c = sys.add_body(s);
  }
  void move_away() {
    bodies.assign(sys.num_bodies(), BodyKinematics{});
    const Vec3 dp[2] = {{0.05, -0.1, 0.02}, {-0.03, 0.08, 0.1}};
    const Vec3 dr[2] = {{0.1, 0.2, -0.3}, {-0.2, 0.1, 0.25}};
    for (int k = 0; k < 2; ++k) {
      BodyKinematics& b = bodies[(k == 0 ? a : c).index];
      b.p_W = sys.body(k == 0 ? a : c).p_W + dp[k];
      b.q_WB = turn(dr[k]);
      b.R_WB = b.q_WB.toRotationMatrix();
      b.v_W = Vec3(0.3, -0.2, 0.1) * (k + 1);
      b.w_B = Vec3(-0.5, 0.4, 0.7) * (k + 1);
    }
  }
  // d(measure)/d(v_A, w_A, v_C, w_C) by central differences
  Eigen::Matrix<double, 12, 1> gradient(const std::function<double(const std::vector<BodyKinematics>&)>& measure) const {
    Eigen::Matrix<double, 12, 1> g;
    const double tau = 1e-6;
    for (int k = 0; k < 12; ++k) {
      double side[2];
      for (int s = 0; s < 2; ++s) {
        std::vector<BodyKinematics> b = bodies;
        BodyKinematics& bk = b[(k < 6 ? a : c).index];
        const double step = (s == 0 ? tau : -tau);
        if (k % 6 < 3) bk.p_W[k % 3] += step;
        else {
          bk.q_WB = (bk.q_WB * turn(Vec3::Unit(k % 3) * step)).normalized();
          bk.R_WB = bk.q_WB.toRotationMatrix();
        }
        side[s] = measure(b);
      }
      g[k] = (side[0] - side[1]) / (2 * tau);
    }
    return g;
  }
  void evaluate(const ForceElement& f, std::vector<double>& block) const {
    block.assign(12 * 25, 0.0);
    ForceOutput out{block.data(), block.data() + 12, block.data() + 12 + 144, 12};
    f.evaluate(KinematicsView{bodies, {}, 0.0}, out);
  }
};

void expect_matrices(const std::vector<double>& block, const Eigen::Matrix<double, 12, 1>& J, double k, double c) {
  for (int r = 0; r < 12; ++r)
    for (int col = 0; col < 12; ++col) {
      EXPECT_NEAR(block[12 + 12 * r + col], k * J[r] * J[col], 1e-6 * k) << r << ", " << col;
      EXPECT_NEAR(block[12 + 144 + 12 * r + col], c * J[r] * J[col], 1e-6 * c) << r << ", " << col;
    }
}

TEST(SpringDamper, MatricesAreTheLengthsJacobianSquaredTimesTheRates) {
  TwoBodies t;
  SpringDamperSpec sd;
  sd.name = "sd";
  sd.body_A = t.a;
  sd.body_C = t.c;
  sd.point_A_W = {0.1, 0.05, 0.2};
  sd.point_C_W = {0.25, 0.3, 0.5};
  sd.stiffness = 3e4;
  sd.damping = 2e3;
  const ForceId id = t.sys.add_spring_damper(sd);
  t.move_away();
  const Vec3 sA = sd.point_A_W - t.sys.body(t.a).p_W, sC = sd.point_C_W - t.sys.body(t.c).p_W;  // both start unturned
  const Eigen::Matrix<double, 12, 1> J = t.gradient([&](const std::vector<BodyKinematics>& b) {
    return (b[t.c.index].point_W(sC) - b[t.a.index].point_W(sA)).norm();
  });
  std::vector<double> block;
  t.evaluate(t.sys.force_element(id), block);
  expect_matrices(block, J, sd.stiffness, sd.damping);
}

TEST(RotationalSpringDamper, MatricesAreTheAnglesJacobianSquaredTimesTheRates) {
  TwoBodies t;
  RotationalSpringDamperSpec rs;
  rs.name = "rs";
  rs.body_A = t.a;
  rs.body_C = t.c;
  rs.frame = frame_from_z_axis(Vec3(0.1, 0.1, 0.3), Vec3(0.3, 0.2, 1).normalized());
  rs.stiffness = 5e3;
  rs.damping = 40;
  const ForceId id = t.sys.add_rotational_spring_damper(rs);
  t.move_away();
  // the element is meant for bodies joined by a revolute about its axis: C
  // turned from A about that axis only (both start unturned, so the markers'
  // axes in their bodies' frames are the frame's)
  const Mat3 U = rs.frame.R_WF;
  BodyKinematics& C = t.bodies[t.c.index];
  C.q_WB = t.bodies[t.a.index].q_WB * Quat(Eigen::AngleAxisd(0.4, U.col(2)));
  C.R_WB = C.q_WB.toRotationMatrix();
  const Eigen::Matrix<double, 12, 1> J = t.gradient([&](const std::vector<BodyKinematics>& b) {
    const Mat3 RA = b[t.a.index].R_WB * U, RC = b[t.c.index].R_WB * U;
    return std::atan2(RC.col(0).dot(RA.col(1)), RC.col(0).dot(RA.col(0)));
  });
  std::vector<double> block;
  t.evaluate(t.sys.force_element(id), block);
  expect_matrices(block, J, rs.stiffness, rs.damping);
}

// A bushing's matrices, K = G^T diag(k) G and C = G^T diag(c) G, against G
// from central differences of its deflection (C's marker displacement and
// rotation vector from A's marker, in A's marker frame), at a pose where the
// two markers are displaced but not turned against each other (where the
// rotation vector's derivative is the relative angular velocity exactly).
TEST(Bushing, MatricesAreTheDeflectionsJacobianWeightedByTheRates) {
  TwoBodies t;
  BushingSpec bs;
  bs.name = "b";
  bs.body_A = t.a;
  bs.body_C = t.c;
  bs.frame = frame_from_z_axis(Vec3(0.2, 0.1, 0.4), Vec3(0.1, -0.3, 1).normalized());
  bs.stiffness << 1e5, 2e5, 3e5, 4e3, 5e3, 6e3;
  bs.damping << 1e3, 2e3, 3e3, 40, 50, 60;
  const ForceId id = t.sys.add_bushing(bs);
  t.move_away();
  t.bodies[t.c.index].q_WB = t.bodies[t.a.index].q_WB;  // markers parallel (both start unturned)
  t.bodies[t.c.index].R_WB = t.bodies[t.a.index].R_WB;
  const Mat3 U = bs.frame.R_WF;
  const Vec3 sA = bs.frame.origin_W - t.sys.body(t.a).p_W, sC = bs.frame.origin_W - t.sys.body(t.c).p_W;
  Eigen::Matrix<double, 6, 12> G;
  for (int row = 0; row < 6; ++row)
    G.row(row) = t.gradient([&](const std::vector<BodyKinematics>& b) {
      const Mat3 MA = b[t.a.index].R_WB * U, MC = b[t.c.index].R_WB * U;
      if (row < 3) return (MA.transpose() * (b[t.c.index].point_W(sC) - b[t.a.index].point_W(sA)))[row];
      const Eigen::AngleAxisd rel(Mat3(MA.transpose() * MC));
      return (rel.axis() * rel.angle())[row - 3];
    }).transpose();
  std::vector<double> block;
  t.evaluate(t.sys.force_element(id), block);
  const Eigen::Matrix<double, 12, 12> K = G.transpose() * bs.stiffness.asDiagonal() * G;
  const Eigen::Matrix<double, 12, 12> C = G.transpose() * bs.damping.asDiagonal() * G;
  for (int r = 0; r < 12; ++r)
    for (int col = 0; col < 12; ++col) {
      EXPECT_NEAR(block[12 + 12 * r + col], K(r, col), 1e-5 * 3e5) << r << ", " << col;
      EXPECT_NEAR(block[12 + 144 + 12 * r + col], C(r, col), 1e-5 * 3e3) << r << ", " << col;
    }
}

}  // namespace
}  // namespace motive
