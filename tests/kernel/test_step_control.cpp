// The kernel's step control (System::step, issue 17): a step whose Newton
// iteration does not converge is taken again as two halves, and fast mode
// retries a step whose one linearized iteration corrected too much.  The
// test motion: a rod on an actuator whose prescribed angle jumps by 1 rad
// within one step, carrying a second rod on a free revolute (a driven
// double pendulum).  References: the actuator's constraint (the angle it
// prescribes, exactly, from the step on) and conservation of energy (after
// the jump the first rod is held still, so the second one swings with
// constant kinetic plus potential energy, within the integrator's numerical
// damping: 0.2 % over 1.85 s); on a smooth motion the control never engages.
// Fast mode's check ignores a cyclic shaft's angle: a gear whose ratio
// switches makes its input shaft's speed jump; the reference is the
// momentum the gear's reaction cannot change, J_in w_in + r J_out w_out
// (for w_out = r w_in), conserved by the discrete scheme as well.
#include "motive/kernel/element.h"
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

namespace motive {
namespace {

constexpr double kG = 9.81;

struct DrivenDoublePendulum {
  System sys;
  BodyId rod1, rod2;
  double jump_time;

  DrivenDoublePendulum(bool fast, double jump_time_s, double jump_rad) : jump_time(jump_time_s) {
    sys.set_gravity({0, 0, -kG});
    // rods of 1 kg and 1 m along body x, hanging along -z at assembly
    auto rod = [&](const char* name, double z_centre) {
      BodySpec r;
      r.name = name;
      r.mass = 1;
      r.inertia_B = Vec3(1e-3, 1.0 / 12, 1.0 / 12).asDiagonal();
      r.position_W = {0, 0, z_centre};
      r.orientation_WB = Quat(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()));  // x_B along -z_W
      return sys.add_body(r);
    };
    rod1 = rod("rod1", -0.5);
    rod2 = rod("rod2", -1.5);
    TimeFunction angle;
    angle.value = [=](double t) { return t < jump_time_s ? 0.0 : jump_rad; };
    angle.rate = [](double) { return 0.0; };
    angle.rate2 = [](double) { return 0.0; };
    sys.add_rotation_actuator("drive", kGround, rod1, frame_from_z_axis(Vec3::Zero(), Vec3::UnitY()), angle);
    sys.add_revolute("knee", rod1, rod2, frame_from_z_axis(Vec3(0, 0, -1), Vec3::UnitY()));
    // the second rod swinging at 3 rad/s about the knee
    sys.set_body_velocity(rod2, Vec3(-1.5, 0, 0), Vec3(0, 3, 0));
    IntegratorSettings s;
    // the vehicles' default: with rho = 1 (no numerical damping) a jump of a
    // prescribed position leaves an undamped oscillation of the index-3
    // solution's velocities (2 % of the energy back and forth, seen)
    s.rho_infinity = 0.8;
    s.fast_mode = fast;
    sys.set_integrator(s);
    sys.finalize();
  }
  // rod2's kinetic plus potential energy, J
  double energy2() const {
    const BodyKinematics& b = sys.body(rod2);
    return 0.5 * b.v_W.squaredNorm() + 0.5 * b.w_B.dot(Vec3(1e-3, 1.0 / 12, 1.0 / 12).cwiseProduct(b.w_B)) +
           kG * b.p_W.z();
  }
  // rod1's angle about +y from hanging, rad
  double angle1() const {
    const Vec3 x = sys.body(rod1).R_WB.col(0);  // from the pivot to the knee
    return std::atan2(-x.x(), -x.z());
  }
};

class StepControl : public testing::TestWithParam<bool> {};

TEST_P(StepControl, AJumpOfAPrescribedAngleIsFollowedWithoutDiverging) {
  DrivenDoublePendulum p(GetParam(), 0.1, 1.0);
  const double h = 2e-3;
  double e_after = 0;
  for (int i = 0; i < 1000; ++i) {
    ASSERT_NO_THROW(p.sys.step(h)) << "t = " << p.sys.time();
    if (p.sys.time() >= p.jump_time + 0.05) {
      // the actuator holds its new angle...
      EXPECT_NEAR(std::fmod(p.angle1() + 2 * M_PI, 2 * M_PI), 1.0, 1e-8) << p.sys.time();
      // ...and the second rod swings on it with constant energy
      if (e_after == 0) e_after = p.energy2();
      EXPECT_NEAR(p.energy2(), e_after, 2e-3 * std::max(1.0, std::abs(e_after))) << p.sys.time();
    }
  }
  // fast mode's one iteration cannot follow the jump: it retries with Newton's
  // (Newton's iterations themselves converge here, so nothing is halved)
  if (GetParam()) EXPECT_GT(p.sys.step_statistics().fast_fallbacks, 0);
}

TEST_P(StepControl, NeverEngagesOnASmoothMotion) {
  DrivenDoublePendulum p(GetParam(), 1e9, 0.0);  // the angle never jumps
  for (int i = 0; i < 300; ++i) p.sys.step(1e-2);
  const StepStatistics s = p.sys.step_statistics();
  EXPECT_EQ(s.steps, 300);
  EXPECT_EQ(s.halvings, 0);
  EXPECT_EQ(s.fast_fallbacks, 0);
  EXPECT_EQ(s.unconverged_steps, 0);
}

// w_out = ratio w_in, at velocity level, with a ratio switched between steps
// (an automatic gearbox's shift)
class SwitchableGear final : public Constraint {
 public:
  SwitchableGear(ShaftId in, ShaftId out, double ratio)
      : Constraint("gear"), nodes_{NodeRef::shaft(in), NodeRef::shaft(out)}, ratio_(ratio) {}
  const char* kind() const override { return "switchable gear"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  int num_equations() const override { return 1; }
  Level level(int) const override { return Level::Velocity; }
  bool writes_every_output() const override { return true; }
  void evaluate(const KinematicsView&, ConstraintOutput& out) const override {
    out.value[0] = 0;
    out.rhs[0] = 0;
    out.J(0, 0) = -ratio_;
    out.J(0, 1) = 1;
  }

 private:
  std::array<NodeRef, 2> nodes_;

 public:
  double ratio_;
};

struct ShiftingGearbox {
  static constexpr double kInertiaIn = 1e-3, kInertiaOut = 1;  // kg m^2: a crankshaft, a driveline
  System sys;
  ShaftId in, out;
  SwitchableGear* gear = nullptr;

  // torsion_stiffness > 0 ties the input shaft to the ground by a (weak)
  // torsion spring, so that an element reads its angle
  explicit ShiftingGearbox(double torsion_stiffness) {
    ShaftSpec a;
    a.name = "crankshaft";
    a.inertia = kInertiaIn;
    a.speed = 100;
    in = sys.add_shaft(a);
    ShaftSpec b;
    b.name = "driveshaft";
    b.inertia = kInertiaOut;
    b.speed = 50;
    out = sys.add_shaft(b);
    auto g = std::make_unique<SwitchableGear>(in, out, 0.5);
    gear = g.get();
    sys.add_constraint(std::move(g));
    if (torsion_stiffness > 0) sys.add_shaft_torsion("spring", in, std::nullopt, torsion_stiffness, 0);
    IntegratorSettings s;
    s.rho_infinity = 0.7;  // the vehicles' run setting
    s.fast_mode = true;
    sys.set_integrator(s);
    sys.finalize();
  }
  double momentum() const {
    return kInertiaIn * sys.shaft(in).speed + gear->ratio_ * kInertiaOut * sys.shaft(out).speed;
  }
};

TEST(FastModeCheck, ACyclicShaftsSpeedJumpIsTakenInOneIteration) {
  ShiftingGearbox box(0);
  const double h = 2e-3;
  for (int i = 0; i < 10; ++i) box.sys.step(h);
  EXPECT_NEAR(box.sys.shaft(box.in).speed, 100, 1e-9);
  // shift down: the crankshaft must speed up to the new ratio at once
  box.gear->ratio_ = 0.25;
  const double p = box.momentum();
  const double w_in = p / (ShiftingGearbox::kInertiaIn + 0.25 * 0.25 * ShiftingGearbox::kInertiaOut);
  box.sys.step(h);
  // one iteration solves the (linear) step: the speeds are on the new ratio,
  // up to the equation's relative regularization (1e-8), at the momentum's value
  EXPECT_NEAR(box.sys.shaft(box.in).speed, w_in, 1e-6 * w_in);
  EXPECT_NEAR(box.sys.shaft(box.out).speed, 0.25 * w_in, 1e-6 * w_in);
  EXPECT_GT(w_in - 100, 90);  // a jump of ~98 rad/s within one 2 ms step
  for (int i = 0; i < 20; ++i) {
    box.sys.step(h);
    EXPECT_NEAR(box.momentum(), p, 1e-9 * p);
    // the regularization's error (relative 1e-8) decays step by step
    EXPECT_NEAR(box.sys.shaft(box.in).speed, w_in, 2e-8 * w_in);
  }
  // the crankshaft's angle is cyclic: its large correction (~0.1 rad) made
  // no step fall back on Newton's iterations
  EXPECT_EQ(box.sys.step_statistics().fast_fallbacks, 0);
}

TEST(FastModeCheck, AShaftWhoseAngleAnElementReadsStillFallsBack) {
  // the same gearbox, the crankshaft's angle read by a torsion spring too
  // weak to matter (1e-6 N m/rad): the check measures its correction again
  ShiftingGearbox box(1e-6);
  const double h = 2e-3;
  for (int i = 0; i < 10; ++i) box.sys.step(h);
  EXPECT_EQ(box.sys.step_statistics().fast_fallbacks, 0);
  box.gear->ratio_ = 0.25;
  const double p = box.momentum();
  const double w_in = p / (ShiftingGearbox::kInertiaIn + 0.25 * 0.25 * ShiftingGearbox::kInertiaOut);
  box.sys.step(h);
  EXPECT_GE(box.sys.step_statistics().fast_fallbacks, 1);
  EXPECT_NEAR(box.sys.shaft(box.in).speed, w_in, 1e-6 * w_in);
}

INSTANTIATE_TEST_SUITE_P(Modes, StepControl, testing::Values(false, true),
                         [](const testing::TestParamInfo<bool>& i) { return i.param ? "fast" : "newton"; });

}  // namespace
}  // namespace motive
