// Joints against geometry computed independently in the test: each joint's
// permitted motion (what it holds fixed stays fixed while the body moves
// under random loads), a four-bar linkage's closure over 20 s, static
// reactions against equilibrium, prescribed motions against their functions,
// and the energy of an undamped double pendulum.
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

namespace motive {
namespace {

IntegratorSettings conservative() {
  IntegratorSettings s;
  s.rho_infinity = 1;
  s.max_iterations = 12;
  s.tolerance = 1e-12;
  return s;
}

BodySpec box(const std::string& name, const Vec3& p, double mass = 2) {
  BodySpec b;
  b.name = name;
  b.mass = mass;
  b.inertia_B = Vec3(0.05, 0.08, 0.11).asDiagonal();
  b.position_W = p;
  return b;
}

// Pushes body C around with loads that change every 0.1 s, then calls
// `check(C-kinematics, A-kinematics)` after every step.
void shake(System& sys, BodyId a, BodyId c, const std::function<void(const BodyKinematics&, const BodyKinematics&)>& check) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Vec3 F = Vec3::Zero(), T = Vec3::Zero(), Fa = Vec3::Zero();
  for (int i = 0; i < 1000; ++i) {
    if (i % 100 == 0) {
      F = Vec3(u(rng), u(rng), u(rng)) * 20;
      T = Vec3(u(rng), u(rng), u(rng)) * 2;
      Fa = Vec3(u(rng), u(rng), u(rng)) * 20;
    }
    sys.clear_external_loads();
    sys.add_external_force(c, F, sys.body(c).point_W({0.1, 0.05, -0.02}));
    sys.add_external_torque(c, T);
    if (!(a == kGround)) sys.add_external_force(a, Fa, sys.body(a).p_W);
    sys.step(1e-3);
    check(sys.body(c), sys.body(a));
  }
}

struct JointCase {
  const char* name;
  std::function<void(System&, BodyId, BodyId, const Frame&)> add;
};

TEST(Joints, EachJointKeepsWhatItShouldAndFreesTheRest) {
  System sys;
  sys.set_gravity({0, 0, -9.81});
  sys.set_integrator(conservative());
  const Vec3 origin(0.3, -0.2, 0.5);
  const Frame f = frame_from_z_axis(origin, Vec3(0.2, 0.4, 1.0));
  const BodyId A = sys.add_body(box("A", {0, 0, 0}, 5));
  const BodyId C = sys.add_body(box("C", {0.5, 0.1, 0.7}));
  sys.add_revolute("A pin", kGround, A, frame_from_z_axis({0, 0, 0}, Vec3::UnitY()));
  sys.add_revolute("C on A", A, C, f);
  sys.finalize();
  // independent geometry: the point fixed in both bodies and the axis
  const Vec3 sA = sys.body(A).R_WB.transpose() * (origin - sys.body(A).p_W);
  const Vec3 sC = sys.body(C).R_WB.transpose() * (origin - sys.body(C).p_W);
  const Vec3 zA = sys.body(A).R_WB.transpose() * f.z_W(), zC = sys.body(C).R_WB.transpose() * f.z_W();
  double max_gap = 0, max_tilt = 0, max_turn = 0;
  shake(sys, A, C, [&](const BodyKinematics& c, const BodyKinematics& a) {
    max_gap = std::max(max_gap, (c.point_W(sC) - a.point_W(sA)).norm());
    max_tilt = std::max(max_tilt, (c.R_WB * zC - a.R_WB * zA).norm());
    max_turn = std::max(max_turn, Eigen::AngleAxisd(a.R_WB.transpose() * c.R_WB).angle());
  });
  EXPECT_LT(max_gap, 1e-9);
  EXPECT_LT(max_tilt, 1e-9);
  EXPECT_GT(max_turn, 0.05);  // it did turn about its axis
}

// For each joint: a body on the ground by that joint, shaken; the quantities
// the joint holds are measured from the initial geometry.
TEST(Joints, PermittedMotionOfEveryJointType) {
  const Vec3 o(0.2, 0.1, 0.3);
  const Vec3 axis = Vec3(0.3, -0.2, 1.0).normalized();
  const Frame f = frame_from_z_axis(o, axis);
  struct Case {
    const char* name;
    std::function<void(System&, BodyId)> add;
    // residual of what the joint holds, from initial and current poses
    std::function<double(const BodyKinematics& c0, const BodyKinematics& c)> held;
    // a motion the joint permits, which must be non-zero
    std::function<double(const BodyKinematics& c0, const BodyKinematics& c)> free;
  };
  auto local = [&](const BodyKinematics& c0, const Vec3& p) { return Vec3(c0.R_WB.transpose() * (p - c0.p_W)); };
  auto rot = [](const BodyKinematics& c0, const BodyKinematics& c) { return Eigen::AngleAxisd(c.R_WB * c0.R_WB.transpose()); };
  std::vector<Case> cases{
      {"spherical", [&](System& s, BodyId c) { s.add_spherical("j", kGround, c, f); },
       [&](auto& c0, auto& c) { return (c.point_W(local(c0, o)) - o).norm(); },
       [&](auto& c0, auto& c) { return rot(c0, c).angle(); }},
      {"revolute", [&](System& s, BodyId c) { s.add_revolute("j", kGround, c, f); },
       [&](auto& c0, auto& c) {
         return (c.point_W(local(c0, o)) - o).norm() + (c.R_WB * (c0.R_WB.transpose() * axis) - axis).norm();
       },
       [&](auto& c0, auto& c) { return rot(c0, c).angle(); }},
      {"prismatic", [&](System& s, BodyId c) { s.add_prismatic("j", kGround, c, f); },
       [&](auto& c0, auto& c) {
         const Vec3 d = c.p_W - c0.p_W;
         return rot(c0, c).angle() + (d - d.dot(axis) * axis).norm();
       },
       [&](auto& c0, auto& c) { return std::abs((c.p_W - c0.p_W).dot(axis)); }},
      {"cylindrical", [&](System& s, BodyId c) { s.add_cylindrical("j", kGround, c, f); },
       [&](auto& c0, auto& c) {
         const Vec3 p = c.point_W(local(c0, o)) - o;
         return (p - p.dot(axis) * axis).norm() + (c.R_WB * (c0.R_WB.transpose() * axis) - axis).norm();
       },
       [&](auto& c0, auto& c) { return std::abs((c.point_W(local(c0, o)) - o).dot(axis)) * rot(c0, c).angle(); }},
      {"universal", [&](System& s, BodyId c) { s.add_universal("j", kGround, c, f); },
       [&](auto& c0, auto& c) {
         const Vec3 yC = c.R_WB * (c0.R_WB.transpose() * f.y_W());
         return (c.point_W(local(c0, o)) - o).norm() + std::abs(yC.dot(f.x_W()));
       },
       [&](auto& c0, auto& c) { return rot(c0, c).angle(); }},
      {"point-on-plane", [&](System& s, BodyId c) { s.add_point_on_plane("j", kGround, c, f); },
       [&](auto& c0, auto& c) { return std::abs((c.point_W(local(c0, o)) - o).dot(axis)); },
       [&](auto& c0, auto& c) { return (c.point_W(local(c0, o)) - o).norm() * rot(c0, c).angle(); }},
      {"lock", [&](System& s, BodyId c) { s.add_lock("j", kGround, c, f); },
       [&](auto& c0, auto& c) { return (c.p_W - c0.p_W).norm() + rot(c0, c).angle(); },
       [&](auto&, auto&) { return 1.0; }},
      {"distance", [&](System& s, BodyId c) { s.add_distance("j", kGround, {0, 0, 1}, c, o); },
       [&](auto& c0, auto& c) { return std::abs((c.point_W(local(c0, o)) - Vec3(0, 0, 1)).norm() - (o - Vec3(0, 0, 1)).norm()); },
       [&](auto& c0, auto& c) { return (c.p_W - c0.p_W).norm(); }},
      {"revolute-spherical", [&](System& s, BodyId c) { s.add_revolute_spherical("j", kGround, {0.2, 0.1, 0.8}, Vec3::UnitX(), c, o); },
       [&](auto& c0, auto& c) {
         const Vec3 pa(0.2, 0.1, 0.8), n = Vec3::UnitX();
         const Vec3 d = c.point_W(local(c0, o)) - pa;
         return std::abs(d.norm() - (o - pa).norm()) + std::abs(d.dot(n));
       },
       [&](auto& c0, auto& c) { return (c.p_W - c0.p_W).norm(); }},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name);
    System sys;
    sys.set_gravity({0, 0, -9.81});
    sys.set_integrator(conservative());
    const BodyId c = sys.add_body(box("C", {0.4, 0.0, 0.5}));
    k.add(sys, c);
    sys.finalize();
    const BodyKinematics c0 = sys.body(c);
    double held = 0, freed = 0;
    shake(sys, kGround, c, [&](const BodyKinematics& now, const BodyKinematics&) {
      held = std::max(held, k.held(c0, now));
      freed = std::max(freed, k.free(c0, now));
    });
    EXPECT_LT(held, 1e-8);
    EXPECT_GT(freed, 1e-3);
  }
}

TEST(Joints, RevoluteTranslationalKeepsAxisHeightAndOffset) {
  System sys;
  sys.set_gravity({0, 0, -9.81});
  sys.set_integrator(conservative());
  const BodyId A = sys.add_body(box("A", {0, 0, 0}, 4));
  const BodyId C = sys.add_body(box("C", {1, 0.2, 0.1}));
  sys.add_revolute("pin", kGround, A, frame_from_z_axis({0, 0, 0}, Vec3::UnitZ()));
  const Vec3 pa(0, 0, 0), pc(1, 0.2, 0.1), z = Vec3::UnitZ(), x = Vec3::UnitX();
  sys.add_revolute_translational("rt", A, pa, z, C, pc, x);
  sys.finalize();
  const BodyKinematics a0 = sys.body(A), c0 = sys.body(C);
  const Vec3 sa = a0.R_WB.transpose() * (pa - a0.p_W), sc = c0.R_WB.transpose() * (pc - c0.p_W);
  const Vec3 zc = c0.R_WB.transpose() * z, yc = c0.R_WB.transpose() * z.cross(x);
  double held = 0;
  shake(sys, A, C, [&](const BodyKinematics& c, const BodyKinematics& a) {
    const Vec3 d = c.point_W(sc) - a.point_W(sa);
    const Vec3 zA = a.R_WB * (a0.R_WB.transpose() * z);
    held = std::max({held, std::abs(d.dot(zA) - 0.1), std::abs(d.dot(c.R_WB * yc) - 0.2), (c.R_WB * zc - zA).norm()});
  });
  EXPECT_LT(held, 1e-8);
}

// Planar crank-rocker of four revolutes (two of its 3-D equations are
// redundant); closure must hold to 1e-9 over 20 s at h = 1e-3.
TEST(Joints, FourBarLinkageStaysClosed) {
  System sys;
  sys.set_gravity({0, -9.81, 0});
  sys.set_integrator(conservative());
  const Vec3 O(0, 0, 0), D(1.0, 0, 0);
  const double crank = 0.3, coupler = 0.9, rocker = 0.7;
  const double q = 1.0;  // crank angle
  const Vec3 B = O + crank * Vec3(std::cos(q), std::sin(q), 0);
  // C on the circles |C - B| = coupler and |C - D| = rocker (upper solution)
  const Vec3 BD = D - B;
  const double d = BD.norm(), a = (coupler * coupler - rocker * rocker + d * d) / (2 * d);
  const double hh = std::sqrt(coupler * coupler - a * a);
  const Vec3 e = BD / d, n(-e.y(), e.x(), 0);
  const Vec3 Cp = B + a * e + hh * n;
  auto link = [&](const std::string& name, const Vec3& p0, const Vec3& p1) {
    BodySpec b;
    b.name = name;
    b.mass = 1.0 + (p1 - p0).norm();
    b.inertia_B = Vec3(0.01, 0.05, 0.05).asDiagonal();
    b.position_W = 0.5 * (p0 + p1);
    b.orientation_WB = Quat::FromTwoVectors(Vec3::UnitX(), p1 - p0);
    b.angular_velocity_B = Vec3::Zero();
    return sys.add_body(b);
  };
  const BodyId l1 = link("crank", O, B), l2 = link("coupler", B, Cp), l3 = link("rocker", D, Cp);
  sys.add_revolute("O", kGround, l1, frame_from_z_axis(O, Vec3::UnitZ()));
  sys.add_revolute("B", l1, l2, frame_from_z_axis(B, Vec3::UnitZ()));
  sys.add_revolute("C", l2, l3, frame_from_z_axis(Cp, Vec3::UnitZ()));
  sys.add_revolute("D", kGround, l3, frame_from_z_axis(D, Vec3::UnitZ()));
  sys.finalize();
  const double e0 = sys.total_energy();
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    sys.step(1e-3);
    if (i % 10 == 0) worst = std::max(worst, sys.position_violation());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(sys.total_energy(), e0, 1e-3 * std::abs(e0) + 1e-3);
}

// A body hanging at rest from a revolute: the joint carries its weight; a
// cantilever on a lock carries weight and moment m g L.
TEST(Joints, StaticReactionsBalanceGravity) {
  const double m = 3, g = 9.81, L = 0.8;
  System sys;
  sys.set_gravity({0, 0, -g});
  const BodyId c = sys.add_body(box("beam", {L, 0, 0}, m));
  const ConstraintId lock = sys.add_lock("weld", kGround, c, Frame{});
  sys.finalize();
  sys.step(1e-3);
  const Reaction r = sys.reaction(lock);
  EXPECT_NEAR(r.force_W.z(), m * g, 1e-9);
  EXPECT_NEAR(r.force_W.head<2>().norm(), 0, 1e-9);
  // the weld cancels the weight's moment about the weld point, (L x) x (-m g z) = m g L y
  EXPECT_NEAR(r.torque_W.y(), -m * g * L, 1e-9);
}

TEST(Joints, RotationActuatorFollowsItsAngleWithInertialTorque) {
  const double J = 0.11, alpha = 4;
  System sys;
  sys.set_gravity({0, 0, 0});
  const BodyId c = sys.add_body(box("rotor", {0, 0, 0}));
  const Frame f = frame_from_z_axis({0, 0, 0}, Vec3::UnitZ());
  TimeFunction angle{[=](double t) { return 0.5 * alpha * t * t; }, [=](double t) { return alpha * t; },
                     [=](double) { return alpha; }};
  const ConstraintId act = sys.add_rotation_actuator("motor", kGround, c, f, angle);
  sys.set_integrator(conservative());
  sys.finalize();
  for (int i = 0; i < 1000; ++i) sys.step(1e-3);
  const Eigen::AngleAxisd r(sys.body(c).R_WB);
  const double expected = std::remainder(0.5 * alpha * sys.time() * sys.time(), 2 * std::numbers::pi);
  EXPECT_NEAR(r.angle() * r.axis().z(), expected, 1e-9);
  EXPECT_NEAR(sys.body(c).w_B.z(), alpha * sys.time(), 1e-9);
  EXPECT_NEAR(sys.reaction(act).torque_W.z(), J * alpha, 1e-8);
}

TEST(Joints, SpeedAndLinearActuatorsFollowTheirFunctions) {
  System sys;
  sys.set_gravity({0, 0, -9.81});
  const BodyId spinner = sys.add_body(box("spinner", {0, 0, 0}));
  const BodyId slider = sys.add_body(box("slider", {1, 0, 0}, 4));
  sys.add_rotation_speed_actuator("spin", kGround, spinner, frame_from_z_axis({0, 0, 0}, Vec3::UnitX()),
                                  TimeFunction::ramp(1, 3));
  const ConstraintId lin = sys.add_linear_actuator("lift", kGround, slider, frame_from_z_axis({1, 0, 0}, Vec3::UnitZ()),
                                                   TimeFunction::sine(0.05, 2));
  sys.set_integrator(conservative());
  sys.finalize();
  for (int i = 0; i < 700; ++i) sys.step(1e-3);
  const double t = sys.time(), w = 2 * std::numbers::pi * 2;
  EXPECT_NEAR(sys.body(spinner).w_W().x(), 1 + 3 * t, 1e-9);
  EXPECT_NEAR(sys.body(slider).p_W.z(), 0.05 * std::sin(w * t), 1e-9);
  // force = m (g + a), a = -0.05 w^2 sin(w t)
  EXPECT_NEAR(sys.reaction(lin).force_W.z(), 4 * (9.81 - 0.05 * w * w * std::sin(w * t)), 1e-3);
}

// Double pendulum, revolute then spherical, released from a general
// position: with rho_inf = 1 the energy drift stays under 0.1 % over 10 s.
TEST(Joints, DoublePendulumConservesEnergy) {
  System sys;
  sys.set_gravity({0, 0, -9.81});
  sys.set_integrator(conservative());
  BodySpec l1 = box("upper", {0.5, 0, 0}, 1.0), l2 = box("lower", {1.0, 0.5, 0}, 1.0);
  l1.inertia_B = Vec3(0.002, 0.085, 0.085).asDiagonal();
  l2.inertia_B = Vec3(0.085, 0.002, 0.085).asDiagonal();
  l2.angular_velocity_B = {0.3, 0.0, 0.0};
  const BodyId b1 = sys.add_body(l1), b2 = sys.add_body(l2);
  sys.add_revolute("shoulder", kGround, b1, frame_from_z_axis({0, 0, 0}, Vec3::UnitY()));
  sys.add_spherical("elbow", b1, b2, frame_from_z_axis({1.0, 0, 0}, Vec3::UnitZ()));
  sys.finalize();
  const double e0 = sys.total_energy();
  double worst = 0, scale = 0;
  for (int i = 0; i < 10000; ++i) {
    sys.step(1e-3);
    worst = std::max(worst, std::abs(sys.total_energy() - e0));
    scale = std::max(scale, sys.kinetic_energy());
  }
  EXPECT_GT(scale, 5.0);  // it really swings
  EXPECT_LT(worst / scale, 1e-3);
}

}  // namespace
}  // namespace motive

namespace motive {
namespace {

// Each joint's Jacobian rows against central differences of its own
// equations (Phi at q +- tau delta, positions moved by delta_p in world and
// rotations by exp(tau delta_theta) in the body frame, as the integrator
// moves them), at poses far from assembly, so that every term of the rows
// (the lever arms, the axes' turned directions) is exercised.
Quat exp_map_test(const Vec3& theta) {
  const double a = theta.norm();
  if (a == 0) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(a, theta / a));
}

TEST(Joints, JacobianRowsAreTheDerivativesOfTheirEquations) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  auto rvec = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  Frame f = frame_from_z_axis(Vec3(0.3, -0.2, 0.5), Vec3(0.2, 1, 0.4).normalized());
  // a universal's frame: A's x and C's y are its cross axes
  TimeFunction angle = TimeFunction::ramp(0.2, 0.7), shift = TimeFunction::ramp(0.05, 0.3);
  using Add = std::function<ConstraintId(System&, BodyId, BodyId)>;
  const std::vector<std::pair<const char*, Add>> cases = {
      {"lock", [&](System& s, BodyId a, BodyId c) { return s.add_lock("j", a, c, f); }},
      {"spherical", [&](System& s, BodyId a, BodyId c) { return s.add_spherical("j", a, c, f); }},
      {"revolute", [&](System& s, BodyId a, BodyId c) { return s.add_revolute("j", a, c, f); }},
      {"prismatic", [&](System& s, BodyId a, BodyId c) { return s.add_prismatic("j", a, c, f); }},
      {"cylindrical", [&](System& s, BodyId a, BodyId c) { return s.add_cylindrical("j", a, c, f); }},
      {"universal", [&](System& s, BodyId a, BodyId c) { return s.add_universal("j", a, c, f); }},
      {"point-on-plane", [&](System& s, BodyId a, BodyId c) { return s.add_point_on_plane("j", a, c, f); }},
      {"distance",
       [&](System& s, BodyId a, BodyId c) { return s.add_distance("j", a, Vec3(0.1, 0.2, 0.3), c, Vec3(-0.4, 0.5, 0.9)); }},
      {"revolute-spherical",
       [&](System& s, BodyId a, BodyId c) {
         return s.add_revolute_spherical("j", a, Vec3(0.1, 0.2, 0.3), Vec3(0, 0, 1), c, Vec3(0.6, 0.2, 0.3));
       }},
      {"revolute-translational",
       [&](System& s, BodyId a, BodyId c) {
         return s.add_revolute_translational("j", a, Vec3(0.1, 0.2, 0.3), Vec3(0, 0, 1), c, Vec3(0.5, 0.6, 0.3),
                                             Vec3(1, 0, 0));
       }},
      {"rotation actuator", [&](System& s, BodyId a, BodyId c) { return s.add_rotation_actuator("j", a, c, f, angle); }},
      {"linear actuator", [&](System& s, BodyId a, BodyId c) { return s.add_linear_actuator("j", a, c, f, shift); }},
  };
  for (const auto& [name, add] : cases) {
    System sys;
    const BodyId a = sys.add_body(box("A", Vec3(0, 0, 0)));
    const BodyId c = sys.add_body(box("C", Vec3(0.4, 0.3, 0.8)));
    const ConstraintId id = add(sys, a, c);
    const Constraint& con = sys.constraint(id);
    const int rows = con.num_equations(), cols = 12;
    for (int trial = 0; trial < 5; ++trial) {
      // a pose away from assembly: both bodies moved and turned
      std::vector<BodyKinematics> bodies(sys.num_bodies());  // the ground too
      const int index[2] = {a.index, c.index};
      for (int k : index) {
        bodies[k].p_W = sys.body(BodyId{k}).p_W + 0.2 * rvec();
        bodies[k].q_WB = exp_map_test(0.5 * rvec());
        bodies[k].R_WB = bodies[k].q_WB.toRotationMatrix();
      }
      const double t = 0.4;
      std::vector<double> block(static_cast<std::size_t>(rows) * (cols + 2));
      auto evaluate = [&](const std::vector<BodyKinematics>& b, double time) {
        ConstraintOutput out{block.data(), block.data() + rows, block.data() + rows + rows * cols, cols};
        con.evaluate(KinematicsView{b, {}, time}, out);
        return std::vector<double>(block.begin(), block.end());
      };
      const std::vector<double> at = evaluate(bodies, t);
      Eigen::Matrix<double, 12, 1> delta;
      for (int k = 0; k < 12; ++k) delta[k] = u(rng);
      const double tau = 1e-6;
      auto moved = [&](double sgn) {
        std::vector<BodyKinematics> b = bodies;
        for (int k = 0; k < 2; ++k) {
          BodyKinematics& bk = b[index[k]];
          bk.p_W += sgn * tau * delta.segment<3>(6 * k);
          bk.q_WB = (bk.q_WB * exp_map_test(sgn * tau * delta.segment<3>(6 * k + 3))).normalized();
          bk.R_WB = bk.q_WB.toRotationMatrix();
        }
        return b;
      };
      const std::vector<double> plus = evaluate(moved(1), t), minus = evaluate(moved(-1), t);
      const std::vector<double> later = evaluate(bodies, t + tau), earlier = evaluate(bodies, t - tau);
      for (int r = 0; r < rows; ++r) {
        double jd = 0;
        for (int k = 0; k < cols; ++k) jd += at[rows + r * cols + k] * delta[k];
        EXPECT_NEAR(jd, (plus[r] - minus[r]) / (2 * tau), 1e-7) << name << " equation " << r;
        // rhs = -dPhi/dt of a prescribed motion
        EXPECT_NEAR(at[rows + rows * cols + r], -(later[r] - earlier[r]) / (2 * tau), 1e-7) << name << " equation " << r;
      }
    }
  }
}

}  // namespace
}  // namespace motive
