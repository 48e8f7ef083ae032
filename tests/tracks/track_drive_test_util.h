// Helpers for the track driveline and track brake tests: an inline config in
// a temporary folder, a rig of two sprocket axle shafts on a fixed chassis
// that a track driveline builds onto, and a rig of a sprocket gear on a
// revolute to a chassis that a track brake builds onto.  The registry
// helpers (refusal, corpus_files, with) are the wheeled driveline tests'.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "drivelines/driveline_rig.h"

namespace motive::test {

// An inline config written to a temporary folder and loaded.
struct InlineConfig {
  TempFolder dir;
  std::unique_ptr<LoadedConfig> config;
  explicit InlineConfig(const std::string& text, const std::string& file = "config.json") {
    dir.write(file, text);
    config = std::make_unique<LoadedConfig>(dir.path(), file);
  }
};

inline SubsystemPtr instantiate(const LoadedConfig& config, const char* category) {
  Diagnostics d;
  SubsystemPtr s = registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_TRUE(s) << d.to_string();
  EXPECT_EQ(d.num_errors(), 0) << d.to_string();
  if (s) {
    EXPECT_STREQ(s->category(), category);
  }
  return s;
}

// Two sprocket axle shafts (left, right) of given inertias and initial
// speeds on a fixed chassis, no gravity; the driveline gets them as its one
// driven axle.  Each step: clear loads, apply the given shaft torques,
// synchronize the driveline with the given inputs, step.
struct TrackDrivelineRig {
  System system;
  SubsystemPtr subsystem;
  BodyId chassis;
  std::array<ShaftId, 2> axle{ShaftId{-1}, ShaftId{-1}};
  DriverInputs inputs;

  TrackDrivelineSubsystem& driveline() const { return static_cast<TrackDrivelineSubsystem&>(*subsystem); }
  ShaftId driveshaft() const { return driveline().driveshaft(); }
  double speed(ShaftId s) const { return system.shaft(s).speed; }

  void build(const LoadedConfig& config, std::array<double, 2> inertia, std::array<double, 2> speed0 = {0, 0}) {
    subsystem = instantiate(config, "TrackDriveline");
    ASSERT_TRUE(subsystem);
    system.set_gravity(Vec3::Zero());
    BodySpec c;
    c.name = "chassis";
    c.mass = 10000;
    c.inertia_B = Vec3(5000, 20000, 22000).asDiagonal();
    c.fixed = true;
    chassis = system.add_body(c);
    for (int s = 0; s < 2; ++s) {
      ShaftSpec spec;
      spec.name = s ? "sprocket_axle_R" : "sprocket_axle_L";
      spec.inertia = inertia[s];
      spec.speed = speed0[s];
      axle[s] = system.add_shaft(spec);
    }
    BuildContext ctx{system};
    ctx.attach_to = chassis;
    ctx.chassis = chassis;
    ctx.driven_axles = {axle};
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  // Holds a shaft at a constant speed; the motor's multiplier is the torque.
  ConstraintId hold(ShaftId s, double speed = 0) {
    return system.add_shaft_speed_motor(system.shaft_name(s) + "_hold", s, std::nullopt,
                                        TimeFunction::constant(speed));
  }
  double multiplier(ConstraintId c) const { return system.multipliers(c).at(0); }
  void run(int n, double h, const std::vector<std::pair<ShaftId, double>>& torques) {
    const auto apply = [&] {
      system.clear_external_loads();
      for (const auto& [s, t] : torques) system.add_shaft_torque(s, t);
      const Status st = subsystem->synchronize(system.time(), inputs);
      EXPECT_TRUE(st.ok) << st.message;
    };
    if (!system.finalized()) {
      apply();
      system.finalize();
    }
    for (int i = 0; i < n; ++i) {
      apply();
      system.step(h);
    }
  }
};

// A sprocket gear (spin inertia kGearSpin about its y axis = world y) on a
// revolute to a chassis, fixed unless asked (then the chassis turns on a
// revolute to the ground about the gear's axis, through both centres of
// mass, inertia kChassisPitch about it).
// No gravity.  Each step: clear loads, a torque about +y on the gear (and
// its reaction on the chassis when `reacted`), synchronize the brake with
// the given braking, step.
inline constexpr double kGearSpin = 3.0;       // kg m^2
inline constexpr double kChassisPitch = 50.0;  // kg m^2
struct SprocketBrakeRig {
  System system;
  SubsystemPtr subsystem;
  BodyId chassis, gear;

  TrackBrakeSubsystem& brake() const { return static_cast<TrackBrakeSubsystem&>(*subsystem); }

  void build(const LoadedConfig& config, bool free_chassis = false) {
    subsystem = instantiate(config, "TrackBrake");
    ASSERT_TRUE(subsystem);
    system.set_gravity(Vec3::Zero());
    Frame f;  // z along world y, the spin axis
    f.origin_W = Vec3(1.2, 1.1, 0.3);
    f.R_WF << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    BodySpec c;  // its centre of mass on the gear's axis: it pitches about it
    c.name = "chassis";
    c.mass = 5000;
    c.position_W = f.origin_W;
    c.inertia_B = Vec3(40, kChassisPitch, 60).asDiagonal();
    c.fixed = !free_chassis;
    chassis = system.add_body(c);
    if (free_chassis) {
      Frame g = f;
      g.origin_W = c.position_W;
      system.add_revolute("chassis_pitch", kGround, chassis, g);
    }
    BodySpec s;
    s.name = "gear";
    s.mass = 400;
    s.inertia_B = Vec3(2.0, kGearSpin, 2.0).asDiagonal();
    s.position_W = f.origin_W;
    gear = system.add_body(s);
    system.add_revolute("gear_revolute", chassis, gear, f);
    BuildContext ctx{system};
    ctx.attach_to = gear;
    ctx.reaction_body = chassis;
    ctx.chassis = chassis;
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  // Runs for `duration` with braking b and a torque about +y on the gear;
  // returns the largest relative spin speed seen.
  double run(double duration, double h, double braking, double torque, bool reacted = true) {
    DriverInputs in;
    in.braking = braking;
    const auto load = [&] {
      system.clear_external_loads();
      system.add_external_torque(gear, Vec3(0, torque, 0));
      if (reacted) system.add_external_torque(chassis, Vec3(0, -torque, 0));
      EXPECT_TRUE(subsystem->synchronize(system.time(), in).ok);
    };
    if (!system.finalized()) {
      load();
      system.finalize();
    }
    double max_speed = 0;
    const int n = static_cast<int>(std::lround(duration / h));
    for (int i = 0; i < n; ++i) {
      load();
      system.step(h);
      max_speed = std::max(max_speed, std::abs(spin()));
    }
    return max_speed;
  }
  // Starts the gear spinning at w (rad/s) relative to a resting chassis,
  // before the first run.
  void spin_up(double w) { system.set_body_velocity(gear, Vec3::Zero(), Vec3(0, w, 0)); }
  // the gear's spin about y relative to the chassis
  double spin() const { return system.body(gear).w_W().y() - system.body(chassis).w_W().y(); }
  double chassis_spin() const { return system.body(chassis).w_W().y(); }
};

}  // namespace motive::test
