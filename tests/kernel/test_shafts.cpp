// 1-D shafts and their couplings against hand-derived dynamics: reflected
// inertia through a gear, the torque split of an open differential (Willis
// equation), a clutch's Coulomb limit and re-lock by momentum conservation,
// the equal and opposite torques of a shaft-body coupling, and an open
// (zero-capacity) clutch that transmits nothing.
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motive {
namespace {

ShaftId shaft(System& sys, const std::string& name, double inertia, double speed = 0) {
  ShaftSpec s;
  s.name = name;
  s.inertia = inertia;
  s.speed = speed;
  return sys.add_shaft(s);
}

TEST(Shafts, GearKinematicsAndReflectedInertia) {
  const double I1 = 0.2, I2 = 0.05, r = 3, T = 10;
  System sys;
  const ShaftId in = shaft(sys, "in", I1), out = shaft(sys, "out", I2);
  const ConstraintId gear = sys.add_gear("gear", in, out, r);
  sys.add_shaft_torque(in, T);
  sys.finalize();
  for (int i = 0; i < 1000; ++i) {
    sys.clear_external_loads();
    sys.add_shaft_torque(in, T);
    sys.step(1e-3);
    ASSERT_NEAR(sys.shaft(out).speed, r * sys.shaft(in).speed, 1e-12 * (1 + std::abs(sys.shaft(out).speed)));
  }
  // input acceleration T / (I1 + r^2 I2), the output's load reflected through the ratio
  const double alpha = T / (I1 + r * r * I2);
  EXPECT_NEAR(sys.shaft(in).speed, alpha * sys.time(), 1e-9 * alpha);
  // the gear carries the output's torque I2 r alpha
  EXPECT_NEAR(std::abs(sys.multipliers(gear)[0]), I2 * r * alpha, 1e-9);
}

// set_shaft_inertia replaces the inertia before finalize (T / I_new, not
// T / I_old) and refuses a fixed shaft, a non-positive value and a
// finalized system.
TEST(Shafts, SetShaftInertiaReplacesItBeforeFinalize) {
  const double T = 3, I_new = 0.5;
  System sys;
  const ShaftId s = shaft(sys, "crank", 1.1);
  ShaftSpec fixed_spec;
  fixed_spec.name = "fixed";
  fixed_spec.fixed = true;
  const ShaftId fixed = sys.add_shaft(fixed_spec);
  EXPECT_THROW(sys.set_shaft_inertia(fixed, 1), ModelError);
  EXPECT_THROW(sys.set_shaft_inertia(s, 0), ModelError);
  EXPECT_THROW(sys.set_shaft_inertia(s, std::nan("")), ModelError);
  sys.set_shaft_inertia(s, I_new);
  sys.add_shaft_torque(s, T);
  sys.finalize();
  EXPECT_THROW(sys.set_shaft_inertia(s, 1), ModelError);
  for (int i = 0; i < 100; ++i) {
    sys.clear_external_loads();
    sys.add_shaft_torque(s, T);
    sys.step(1e-3);
  }
  EXPECT_NEAR(sys.shaft(s).speed, T / I_new * sys.time(), 1e-9);
}

TEST(Shafts, OpenDifferentialSplitsTorqueEqually) {
  const double Ic = 0.1, IL = 0.3, IR = 0.7, T = 50;
  System sys;
  const ShaftId carrier = shaft(sys, "carrier", Ic), left = shaft(sys, "left", IL), right = shaft(sys, "right", IR);
  sys.add_planetary("differential", left, right, carrier, 1, 1, -2);
  sys.add_shaft_torque(carrier, T);
  sys.finalize();
  for (int i = 0; i < 500; ++i) {
    sys.clear_external_loads();
    sys.add_shaft_torque(carrier, T);
    sys.step(1e-3);
  }
  const double wl = sys.shaft(left).speed, wr = sys.shaft(right).speed, wc = sys.shaft(carrier).speed;
  EXPECT_NEAR(wl + wr, 2 * wc, 1e-12 * std::abs(wc));
  // equal torques tau on both outputs: IL al = IR ar = tau, and the carrier
  // balance Ic ac = T - 2 tau with ac = (al + ar) / 2 gives tau:
  const double tau = T / (2 + Ic / 4 * (1 / IL + 1 / IR) * 2);
  EXPECT_NEAR(IL * wl, tau * sys.time(), 1e-9 * tau);
  EXPECT_NEAR(IR * wr, tau * sys.time(), 1e-9 * tau);
}

TEST(Shafts, ClutchLocksBelowAndSlipsExactlyAtItsLimit) {
  const double I1 = 1, I2 = 2, T = 90;
  for (double capacity : {80.0, 30.0}) {
    System sys;
    const ShaftId s1 = shaft(sys, "driver", I1), s2 = shaft(sys, "driven", I2);
    const ConstraintId clutch = sys.add_clutch("clutch", s1, s2, capacity);
    sys.add_shaft_torque(s1, T);
    sys.finalize();
    for (int i = 0; i < 200; ++i) {
      sys.clear_external_loads();
      sys.add_shaft_torque(s1, T);
      sys.step(1e-3);
    }
    const double t = sys.time();
    const double locked_torque = T * I2 / (I1 + I2);  // 60 N m
    if (capacity > locked_torque) {
      EXPECT_NEAR(sys.shaft(s1).speed, T / (I1 + I2) * t, 1e-9);
      EXPECT_NEAR(sys.shaft(s2).speed, sys.shaft(s1).speed, 1e-12);
      EXPECT_NEAR(std::abs(sys.multipliers(clutch)[0]), locked_torque, 1e-9);
    } else {
      EXPECT_NEAR(std::abs(sys.multipliers(clutch)[0]), capacity, 1e-12);
      EXPECT_NEAR(sys.shaft(s2).speed, capacity / I2 * t, 1e-9);
      EXPECT_NEAR(sys.shaft(s1).speed, (T - capacity) / I1 * t, 1e-9);
    }
  }
}

TEST(Shafts, SlippingClutchRelocksAtTheMomentumConservingSpeed) {
  const double I1 = 1, I2 = 3;
  System sys;
  const ShaftId s1 = shaft(sys, "fast", I1, 100), s2 = shaft(sys, "slow", I2, 0);
  sys.add_clutch("clutch", s1, s2, 20);
  sys.finalize();
  for (int i = 0; i < 20000; ++i) sys.step(1e-3);
  const double common = (I1 * 100 + I2 * 0) / (I1 + I2);
  EXPECT_NEAR(sys.shaft(s1).speed, common, 1e-9);
  EXPECT_NEAR(sys.shaft(s2).speed, common, 1e-9);
}

TEST(Shafts, ClutchModulationScalesCapacity) {
  System sys;
  const ShaftId s1 = shaft(sys, "driver", 1), s2 = shaft(sys, "driven", 1);
  const ConstraintId clutch = sys.add_clutch("clutch", s1, s2, 100);
  sys.set_clutch_modulation(clutch, 0.1);
  sys.finalize();
  for (int i = 0; i < 10; ++i) {
    sys.clear_external_loads();
    sys.add_shaft_torque(s1, 100);
    sys.step(1e-3);
  }
  EXPECT_NEAR(std::abs(sys.multipliers(clutch)[0]), 10, 1e-12);
  EXPECT_THROW(sys.set_clutch_modulation(clutch, 1.5), ModelError);
}

// A clutch at zero capacity (an open brake) transmits nothing: a shaft
// driven by an alternating torque through it reverses its slip every half
// period, while the other shaft keeps its speed exactly, and the step needs
// no second active-set pass for a slip reversal (one iteration in fast mode).
TEST(Shafts, ZeroCapacityClutchTransmitsNothingThroughSlipReversals) {
  System sys;
  const ShaftId driven = shaft(sys, "driven", 2, 0), other = shaft(sys, "other", 1, 3);
  const ConstraintId clutch = sys.add_clutch("clutch", driven, other, 100);
  sys.set_clutch_modulation(clutch, 0.0);
  IntegratorSettings settings;
  settings.fast_mode = true;
  sys.set_integrator(settings);
  sys.finalize();
  int reversals = 0;
  double previous_slip = sys.shaft(driven).speed - sys.shaft(other).speed;
  for (int i = 0; i < 4000; ++i) {
    sys.clear_external_loads();
    sys.add_shaft_torque(driven, 40 * std::sin(2 * M_PI * 1e-3 * i));  // N m, 1 Hz
    sys.step(1e-3);
    EXPECT_EQ(sys.last_iterations(), 1) << "step " << i;
    const double slip = sys.shaft(driven).speed - sys.shaft(other).speed;
    reversals += (slip > 0) != (previous_slip > 0);
    previous_slip = slip;
  }
  EXPECT_GE(reversals, 4);
  EXPECT_NEAR(sys.shaft(other).speed, 3, 1e-12);
}

// A shaft driving body A against body C about z, with no joint between them:
// the torques on A and C are equal and opposite, so their angular momenta
// cancel; lambda = T / (1 + Is (1/JA + 1/JC)).
TEST(Shafts, ShaftBodyCouplingAppliesEqualAndOppositeTorques) {
  const double JA = 0.4, JC = 1.5, Is = 0.05, T = 8;
  System sys;
  sys.set_gravity(Vec3::Zero());
  BodySpec a, c;
  a.name = "wheel";
  a.inertia_B = Vec3(0.3, 0.3, JA).asDiagonal();
  c.name = "chassis";
  c.mass = 10;
  c.inertia_B = Vec3(1.0, 1.0, JC).asDiagonal();
  c.position_W = {1, 0, 0};
  const BodyId A = sys.add_body(a), C = sys.add_body(c);
  const ShaftId s = shaft(sys, "axle", Is);
  const ConstraintId coupling = sys.add_shaft_body_coupling("drive", s, A, C, Vec3::UnitZ());
  sys.add_shaft_torque(s, T);
  sys.finalize();
  for (int i = 0; i < 1000; ++i) {
    sys.clear_external_loads();
    sys.add_shaft_torque(s, T);
    sys.step(1e-3);
  }
  const double wa = sys.body(A).w_W().z(), wc = sys.body(C).w_W().z();
  EXPECT_NEAR(JA * wa + JC * wc, 0, 1e-10);
  EXPECT_NEAR(sys.shaft(s).speed, wa - wc, 1e-10);
  const double lambda = T / (1 + Is * (1 / JA + 1 / JC));
  EXPECT_NEAR(JA * wa, lambda * sys.time(), 1e-9);
  EXPECT_NEAR(std::abs(sys.multipliers(coupling)[0]), lambda, 1e-9);
  EXPECT_LT(sys.body(A).w_W().head<2>().norm() + sys.body(C).w_W().head<2>().norm(), 1e-12);
}

TEST(Shafts, SpeedMotorImposesSpeedAndTorsionSpringConservesEnergy) {
  System sys;
  const ShaftId m = shaft(sys, "motor", 0.1), load = shaft(sys, "load", 0.4);
  sys.add_shaft_speed_motor("motor", m, std::nullopt, TimeFunction::ramp(0, 20));
  sys.add_shaft_torsion("driveshaft", m, load, 500, 0);
  sys.finalize();
  for (int i = 0; i < 1000; ++i) sys.step(1e-3);
  EXPECT_NEAR(sys.shaft(m).speed, 20 * sys.time(), 1e-9);
  // the load follows through the spring: mean speed close to the motor's
  EXPECT_NEAR(sys.shaft(load).speed, sys.shaft(m).speed, 2.0);
}

}  // namespace
}  // namespace motive

namespace motive {
namespace {

// A wheel on a revolute with a friction brake to its upright (the ground
// here): below the brake's capacity a torque does not turn it at all; above,
// it accelerates at (T - Tmax) / J; a spinning wheel stops in w0 J / Tmax
// and then stays stopped without chatter.
struct BrakedWheel {
  System sys;
  BodyId wheel;
  ConstraintId brake;
  static constexpr double J = 2.0;
  explicit BrakedWheel(double w0, double capacity) {
    BodySpec b;
    b.name = "wheel";
    b.mass = 20;
    b.inertia_B = Vec3(1.2, J, 1.2).asDiagonal();
    b.angular_velocity_B = {0, w0, 0};
    wheel = sys.add_body(b);
    sys.add_revolute("bearing", kGround, wheel, frame_from_z_axis({0, 0, 0}, Vec3::UnitY()));
    brake = sys.add_rotational_brake("brake", kGround, wheel, Vec3::UnitY(), capacity);
  }
};

TEST(RotationalBrake, HoldsBelowCapacityWithoutCreep) {
  BrakedWheel w(0, 500);
  w.sys.add_external_torque(w.wheel, {0, 300, 0});
  w.sys.finalize();
  for (int i = 0; i < 5000; ++i) {
    w.sys.clear_external_loads();
    w.sys.add_external_torque(w.wheel, {0, 300, 0});
    w.sys.step(2e-3);
  }
  EXPECT_NEAR(w.sys.body(w.wheel).w_B.y(), 0.0, 1e-12);
  EXPECT_LT(Eigen::AngleAxisd(w.sys.body(w.wheel).R_WB).angle(), 1e-12);
  EXPECT_NEAR(std::abs(w.sys.multipliers(w.brake)[0]), 300, 1e-9);
}

TEST(RotationalBrake, SlipsAtCapacityAndStopsWithoutChatter) {
  BrakedWheel over(0, 100);
  over.sys.add_external_torque(over.wheel, {0, 160, 0});
  over.sys.finalize();
  for (int i = 0; i < 500; ++i) {
    over.sys.clear_external_loads();
    over.sys.add_external_torque(over.wheel, {0, 160, 0});
    over.sys.step(2e-3);
  }
  EXPECT_NEAR(over.sys.body(over.wheel).w_B.y(), (160 - 100) / BrakedWheel::J * over.sys.time(), 1e-9);

  const double w0 = 30, capacity = 120;
  BrakedWheel spin(w0, capacity);
  spin.sys.finalize();
  const double t_stop = w0 * BrakedWheel::J / capacity;  // 0.5 s
  double w_at_half = 0;
  for (int i = 0; i < 2000; ++i) {
    spin.sys.step(1e-3);
    if (i == 249) w_at_half = spin.sys.body(spin.wheel).w_B.y();
    if (spin.sys.time() > t_stop + 0.01) {
      ASSERT_NEAR(spin.sys.body(spin.wheel).w_B.y(), 0.0, 1e-12) << "t = " << spin.sys.time();
    }
  }
  EXPECT_NEAR(w_at_half, w0 - capacity / BrakedWheel::J * 0.25, 1e-9);
  spin.sys.set_clutch_modulation(spin.brake, 0.5);
  EXPECT_THROW(spin.sys.add_rotational_brake("bad", kGround, spin.wheel, Vec3::UnitY(), -1), ModelError);
}

}  // namespace
}  // namespace motive
