// A tire plugin through the registry on a wheel in a System: the rig the
// plugin tests of Pac02Tire, Pac89Tire and TMeasyTire share.  A test
// fixture derives from TirePluginRig, calls load_tire() in its SetUp(),
// builds its bodies (build_sled_rig() or its own, with add_hmmwv_wheel()),
// and runs the loop of the vehicle (run()).  Needs MOTIVE_TEST_PLUGIN_DIR.
#pragma once

#include "motive/kernel/system.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace motive::tire_rig {

class TirePluginRig : public ::testing::Test {
 protected:
  // Discovers the plugins, loads `file` (one node) from the data root `root`
  // and instantiates it without errors or warnings; a fatal failure otherwise.
  void load_tire(const std::filesystem::path& root, const std::string& file) {
    data_ = DataPath::standard({root}, false);
    Diagnostics d;
    registry_.discover(d);
    ASSERT_FALSE(d.has_errors()) << d.to_string();
    tree_ = ConfigTree::load(file, data_, d, false);
    ASSERT_EQ(tree_.nodes().size(), 1u) << d.to_string();
    Diagnostics v;
    tire_ = registry_.instantiate(tree_.nodes()[0], {}, data_, v);
    ASSERT_TRUE(tire_) << v.to_string();
    EXPECT_EQ(v.num_errors() + v.num_warnings(), 0) << v.to_string();
  }

  // The HMMWV's wheel body (37.6 kg, Chrono's HMMWV wheel inertia) at p_W.
  BodyId add_hmmwv_wheel(const Vec3& p_W, const Vec3& v_W, double spin) {
    BodySpec wheel;
    wheel.name = "wheel";
    wheel.mass = 37.6;
    wheel.inertia_B = Vec3(3.84, 6.69, 3.84).asDiagonal();
    wheel.position_W = p_W;
    wheel.velocity_W = v_W;
    wheel.angular_velocity_B = Vec3(0, spin, 0);
    return system_.add_body(wheel);
  }

  // ground -> sled (prismatic along world y, starting at lateral speed vy)
  // -> carrier (prismatic along z) -> wheel (revolute about y, spin rate),
  // the wheel centre at height z0; attaches the tire and finalizes.
  void build_sled_rig(double z0, double carrier_mass, double spin, double vy = 0) {
    BodySpec sled;
    sled.name = "sled";
    sled.mass = 50;
    sled.inertia_B = Mat3::Identity() * 10;
    sled.position_W = Vec3(0, 0, z0);
    sled.velocity_W = Vec3(0, vy, 0);
    sled_ = system_.add_body(sled);
    Frame along_y;
    along_y.origin_W = sled.position_W;
    along_y.R_WF = Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()).toRotationMatrix();  // z_F along world y
    system_.add_prismatic("sled y", kGround, sled_, JointFrames(along_y));
    BodySpec carrier;
    carrier.name = "carrier";
    carrier.mass = carrier_mass;
    carrier.inertia_B = Mat3::Identity() * 10;
    carrier.position_W = sled.position_W;
    carrier.velocity_W = sled.velocity_W;
    carrier_ = system_.add_body(carrier);
    Frame up;
    up.origin_W = sled.position_W;
    system_.add_prismatic("slide", sled_, carrier_, JointFrames(up));
    wheel_ = add_hmmwv_wheel(sled.position_W, sled.velocity_W, spin);
    system_.add_revolute("axle", carrier_, wheel_, JointFrames(along_y));
    BuildContext ctx{system_};
    ctx.attach_to = wheel_;
    ASSERT_TRUE(tire_->initialize(ctx).ok);
    system_.finalize();
  }

  // The vehicle's loop for the tire over `seconds` in steps h: clear the
  // loads, synchronize the tire, step the system, advance the tire.
  void run(double seconds, double h) {
    const int n = static_cast<int>(seconds / h + 0.5);
    for (int i = 0; i < n; ++i) {
      system_.clear_external_loads();
      const Status s = tire_->synchronize(system_.time(), {});
      ASSERT_TRUE(s.ok) << s.message;
      system_.step(h);
      ASSERT_TRUE(tire_->advance(h).ok);
    }
  }

  // The tire's own loop with the wheel's kinematics held (no system step):
  // its slip states settle to the steady state of that motion.
  void hold(double seconds, double h) {
    const int n = static_cast<int>(seconds / h + 0.5);
    for (int i = 0; i < n; ++i) {
      system_.clear_external_loads();
      ASSERT_TRUE(tire_->synchronize(0, {}).ok);
      ASSERT_TRUE(tire_->advance(h).ok);
    }
  }

  TireSubsystem& tire() { return *static_cast<TireSubsystem*>(tire_.get()); }

  // On the sled rig at height z0 (the tire deflected), a wheel spun at
  // 5 rad/s is braked below 1 rad/s within a second by the tire's Fx; then
  // the two slip states save and restore.
  void expect_spin_on_the_spot_braked(double z0) {
    build_sled_rig(z0, 400, 5.0);
    run(1.0, 1e-3);
    const double w = system_.body(wheel_).w_B.y();
    EXPECT_LT(std::fabs(w), 1.0);
    double s[2];
    tire_->save_state(s);
    const double saved[2] = {0.25, -0.125};
    tire_->restore_state(saved);
    double t[2];
    tire_->save_state(t);
    EXPECT_EQ(t[0], 0.25);
    EXPECT_EQ(t[1], -0.125);
  }

  // On the sled rig at height z0, moving to the left of the heading at
  // 1 m/s (vy > 0): Fy < 0 brings it to rest after sliding some way.
  void expect_sideways_slide_held_back(double z0) {
    build_sled_rig(z0, 400, 0, 1.0);
    run(0.05, 1e-3);
    EXPECT_LT(tire().report().force_K.y(), 0);
    run(2.0, 1e-3);
    EXPECT_LT(std::fabs(system_.body(sled_).v_W.y()), 0.05);
    EXPECT_GT(system_.body(sled_).p_W.y(), 0);  // it slid some way first
  }

  DataPath data_;
  PluginRegistry registry_{{MOTIVE_TEST_PLUGIN_DIR}};
  ConfigTree tree_;
  SubsystemPtr tire_;
  System system_;
  BodyId sled_, carrier_, wheel_;
};

}  // namespace motive::tire_rig
