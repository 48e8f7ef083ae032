// Brake BrakeShafts: a spindle on a revolute joint to an upright, braked by a
// clutch of braking x "Maximum Torque" between it and a brake shaft that
// turns with the upright (Chrono::Vehicle's ChBrakeShafts).  References:
//  - statics: below its capacity the brake holds the spindle 10 s without
//    creep (zero speed, zero angle) and transmits exactly the applied torque;
//  - a rigid body under a constant torque: a wheel spinning at w0 stops in
//    w0 J / (braking x Tmax), slows linearly on the way, and stays stopped;
//    above the capacity it slips with (T - Tmax b) / J of acceleration;
//  - the brake shaft's inertia rides on the upright (Chrono couples it to the
//    brake body): a free upright spun by a torque T accelerates at
//    T / (J_upright + "Shaft Inertia") with the brake open, and with the
//    spindle at T / (J_upright + J_spindle + "Shaft Inertia") with it closed;
//  - every corpus file naming it loads, validates, builds and holds;
//  - bad values are refused naming file, key and template;
//  - Chrono's HMMWV with its BrakeShafts files in place of the BrakeSimple
//    ones stays put, fully braked, on flat ground (the tires do not creep).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "drivelines/driveline_rig.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

const std::string kInline = R"json({
  "Name": "B",
  "Type": "Brake",
  "Template": "BrakeShafts",
  "Maximum Torque": MAX,
  "Shaft Inertia": INERTIA
})json";

constexpr double kSpin = 2.0;     // kg m^2, the spindle's inertia about y
constexpr double kUpright = 0.6;  // kg m^2, the free upright's inertia about y

struct BrakeRig {
  System system;
  SubsystemPtr subsystem;
  BodyId upright, spindle;

  BrakeSubsystem& brake() const { return static_cast<BrakeSubsystem&>(*subsystem); }

  // The upright is fixed, or free to turn about y on a revolute to the ground.
  void build(const LoadedConfig& config, bool free_upright = false) {
    Diagnostics d;
    subsystem = test::registry().instantiate(config.node(), {}, config.data(), d);
    ASSERT_TRUE(subsystem) << d.to_string();
    ASSERT_STREQ(subsystem->category(), "Brake");
    system.set_gravity(Vec3::Zero());
    Frame f;  // z along world y, the spin axis
    f.R_WF << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    BodySpec u;
    u.name = "upright";
    u.fixed = !free_upright;
    u.mass = 20;
    u.inertia_B = Vec3(0.3, kUpright, 0.3).asDiagonal();
    u.position_W = Vec3(0, 0.7, 0);
    upright = system.add_body(u);
    if (free_upright) {
      f.origin_W = u.position_W;
      system.add_revolute("upright_revolute", kGround, upright, f);
    }
    BodySpec s;
    s.name = "spindle";
    s.mass = 15;
    s.inertia_B = Vec3(0.5, kSpin, 0.5).asDiagonal();
    s.position_W = Vec3(0, 0.9, 0);
    spindle = system.add_body(s);
    f.origin_W = s.position_W;
    system.add_revolute("spindle_revolute", upright, spindle, f);
    BuildContext ctx{system};
    ctx.attach_to = spindle;
    ctx.reaction_body = upright;
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }

  // Runs for `duration` at step h with braking b and a torque about +y on
  // `body`; returns the largest spin speed of the spindle seen.
  double run(double duration, double h, double braking, double torque, BodyId body = BodyId{-1}) {
    if (body.index < 0) body = spindle;
    DriverInputs in;
    in.braking = braking;
    const auto load = [&] {
      system.clear_external_loads();
      system.add_external_torque(body, Vec3(0, torque, 0));
      EXPECT_TRUE(subsystem->synchronize(system.time(), in).ok);
    };
    load();
    if (!system.finalized()) system.finalize();
    double max_speed = 0;
    const int n = static_cast<int>(std::lround(duration / h));
    for (int i = 0; i < n; ++i) {
      system.step(h);
      load();
      max_speed = std::max(max_speed, std::abs(spin()));
    }
    return max_speed;
  }
  double spin() const { return system.body(spindle).w_B.y(); }
  double upright_spin() const { return system.body(upright).w_B.y(); }
  double angle() const {
    const Mat3& R = system.body(spindle).R_WB;
    return std::atan2(R(0, 2), R(0, 0));
  }
};

struct Inline {
  TempFolder dir;
  std::unique_ptr<LoadedConfig> config;
  explicit Inline(const std::string& max = "4000", const std::string& inertia = "0.4") {
    dir.write("brake.json", test::with(test::with(kInline, "MAX", max), "INERTIA", inertia));
    config = std::make_unique<LoadedConfig>(dir.path(), "brake.json");
  }
};

TEST(BrakeShafts, HoldsBelowItsTorqueForTenSecondsWithoutCreep) {
  Inline in;
  BrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  const double max_speed = rig.run(10.0, 1e-2, 0.5, 1999.0);  // capacity 2000 N m
  EXPECT_LT(max_speed, 1e-9);
  EXPECT_LT(std::abs(rig.angle()), 1e-9);
  EXPECT_NEAR(rig.brake().torque(), 1999.0, 1e-6);
}

TEST(BrakeShafts, StopsASpinningWheelInW0TimesJOverItsTorque) {
  Inline in("400");
  BrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  const double h = 1e-3;
  rig.run(0.5, h, 0.0, 40.0);  // spin up to 10 rad/s
  const double w0 = rig.spin();
  ASSERT_NEAR(w0, 10.0, 1e-9);
  const double t_stop = w0 * kSpin / 400.0;  // 0.05 s
  // the load steps act from the end of the step they are set for, so the
  // stop comes within a step of t_stop; on the way the spin falls at exactly
  // Tmax / J
  rig.run(0.01, h, 1.0, 0.0);
  const double s1 = rig.spin();
  rig.run(0.02, h, 1.0, 0.0);
  EXPECT_NEAR((s1 - rig.spin()) / 0.02, 400.0 / kSpin, 1e-5 * 400.0 / kSpin) << "the spin falls at Tmax / J";
  EXPECT_NEAR(rig.brake().torque(), 400.0, 1e-6);
  double t = 0.03;
  while (std::abs(rig.spin()) > 1e-9 && t < 1) {
    rig.run(h, h, 1.0, 0.0);
    t += h;
  }
  EXPECT_NEAR(t, t_stop, 1.5 * h) << "stopped in w0 J / Tmax";
  EXPECT_LT(rig.run(2.0, h, 1.0, 0.0), 1e-9) << "and stays stopped";
}

TEST(BrakeShafts, SlipsAboveAtExactlyItsTorque) {
  Inline in;
  BrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  const double h = 1e-3, t = 0.5;
  rig.run(t, h, 0.5, 2500.0);
  EXPECT_NEAR(rig.spin(), (2500.0 - 2000.0) / kSpin * t, 1e-6);
  EXPECT_NEAR(rig.brake().torque(), 2000.0, 1e-6);
}

TEST(BrakeShafts, NoTorqueAtZeroBraking) {
  Inline in;
  BrakeRig rig;
  rig.build(*in.config);
  if (HasFatalFailure()) return;
  const double h = 1e-3, t = 0.5;
  rig.run(t, h, 0.0, 10.0);
  EXPECT_NEAR(rig.spin(), 10.0 / kSpin * t, 1e-9);
  EXPECT_NEAR(rig.brake().torque(), 0.0, 1e-9);
}

TEST(BrakeShafts, TheShaftInertiaTurnsWithTheUpright) {
  const double J = 0.4, T = 12.0, t = 0.5, h = 1e-3;
  {
    Inline in("4000", "0.4");
    BrakeRig rig;
    rig.build(*in.config, true);
    if (HasFatalFailure()) return;
    rig.run(t, h, 0.0, T, rig.upright);  // brake open: the spindle keeps its (zero) spin
    EXPECT_NEAR(rig.upright_spin(), T / (kUpright + J) * t, 1e-6);
    EXPECT_LT(std::abs(rig.spin()), 1e-9);
  }
  {
    Inline in("4000", "0.4");
    BrakeRig rig;
    rig.build(*in.config, true);
    if (HasFatalFailure()) return;
    rig.run(t, h, 1.0, T, rig.upright);  // brake closed: the spindle turns along
    EXPECT_NEAR(rig.upright_spin(), T / (kUpright + kSpin + J) * t, 1e-6);
    EXPECT_NEAR(rig.spin(), rig.upright_spin(), 1e-9);
  }
}

TEST(BrakeShaftsCorpus, EveryFileLoadsAndBuilds) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const std::string& rel : test::corpus_files("BrakeShafts")) {
    const LoadedConfig config(test::corpus_dir(), rel);
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    BrakeRig rig;
    rig.build(config);
    if (HasFatalFailure()) return;
    const double max = config.value().find("Maximum Torque")->number;
    EXPECT_LT(rig.run(0.05, 1e-3, 1.0, 0.9 * max), 1e-9);  // holds just below the maximum
    rig.run(0.01, 1e-3, 1.0, 1.1 * max);                   // slips just above it,
    const double s1 = rig.spin();
    rig.run(0.02, 1e-3, 1.0, 1.1 * max);                   // at (1.1 - 1) max / J
    EXPECT_NEAR((rig.spin() - s1) / 0.02, 0.1 * max / kSpin, 1e-6 * max);
    ++built;
  }
  EXPECT_EQ(built, 17);
}

TEST(BrakeShafts, BadValuesAreRefusedNamingFileKeyAndTemplate) {
  const auto refused = [](const std::string& max, const std::string& inertia) {
    return test::refusal("bad_brake.json", test::with(test::with(kInline, "MAX", max), "INERTIA", inertia));
  };
  std::string m = refused("-10", "0.4");
  EXPECT_EQ(m.rfind("bad_brake.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Maximum Torque: expected a number > 0 N m, got -10"), std::string::npos) << m;
  EXPECT_NE(m.find("[Brake BrakeShafts]"), std::string::npos) << m;
  m = refused("4000", "0");
  EXPECT_NE(m.find("/Shaft Inertia: expected a number > 0 kg m^2, got 0"), std::string::npos) << m;
  m = refused("\"a lot\"", "0.4");
  EXPECT_NE(m.find("/Maximum Torque"), std::string::npos) << m;
  // a missing key
  m = test::refusal("bad_brake.json", R"json({ "Name": "B", "Type": "Brake", "Template": "BrakeShafts",
    "Maximum Torque": 100 })json");
  EXPECT_NE(m.find("Shaft Inertia"), std::string::npos) << m;
}

TEST(BrakeShafts, NeedsASpindle) {
  Inline in;
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(in.config->node(), {}, in.config->data(), d);
  ASSERT_TRUE(s);
  System sys;
  const Status st = s->initialize(BuildContext{sys});
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("needs a spindle"), std::string::npos) << st.message;
}

}  // namespace
}  // namespace motive
