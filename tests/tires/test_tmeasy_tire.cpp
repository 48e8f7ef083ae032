// The TMeasyTire plugin through the registry, on a wheel in a System: it
// validates and builds from a config file, carries the static load at the
// deflection its spring gives, and a wheel spun on the spot is braked by the
// tire's longitudinal force.  (The full tire test rig is issue 5's.)
#include "support/temp_dir.h"
#include "tmeasy_model.h"

#include "tire_rig_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace motive {
namespace {

namespace fs = std::filesystem;

const char* kTire = R"({
  "Name": "Rig Tire", "Type": "Tire", "Template": "TMeasyTire",
  "Design": {"Unloaded Radius [m]": 0.4699, "Mass [kg]": 37.6, "Inertia [kg.m2]": [3.84, 6.69, 3.84],
             "Width [m]": 0.3175, "Rim Radius [m]": 0.2095},
  "Coefficient of Friction": 0.8,
  "Rolling Resistance Coefficient": 0.015,
  "Vehicle Type": "Truck",
  "Load Index": 108
})";

class TMeasyTirePlugin : public tire_rig::TirePluginRig {
 protected:
  void SetUp() override {
    dir_ = fs::path(test_support::process_temp_dir()) / "tmeasy_tire_plugin";
    fs::create_directories(dir_);
    std::ofstream(dir_ / "tire.json") << kTire;
    load_tire(dir_, "tire.json");
  }

  // A carrier sliding vertically (prismatic along world z) with the wheel on
  // a revolute about world y; the wheel centre starts at height z0.
  void build(double z0, double carrier_mass, double spin) {
    BodySpec carrier;
    carrier.name = "carrier";
    carrier.mass = carrier_mass;
    carrier.inertia_B = Mat3::Identity() * 10;
    carrier.position_W = Vec3(0, 0, z0);
    carrier_ = system_.add_body(carrier);
    wheel_ = add_hmmwv_wheel(Vec3(0, 0, z0), Vec3::Zero(), spin);
    Frame slide;
    slide.origin_W = Vec3(0, 0, z0);
    system_.add_prismatic("slide", kGround, carrier_, JointFrames(slide));
    Frame axle;
    axle.origin_W = Vec3(0, 0, z0);
    axle.R_WF = Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()).toRotationMatrix();  // z_F along world y
    system_.add_revolute("axle", carrier_, wheel_, JointFrames(axle));
    BuildContext ctx{system_};
    ctx.attach_to = wheel_;
    ASSERT_TRUE(tire_->initialize(ctx).ok);
  }

  fs::path dir_;
};

TEST_F(TMeasyTirePlugin, CarriesTheStaticLoadAtItsDeflection) {
  EXPECT_STREQ(tire_->category(), "Tire");
  EXPECT_EQ(tire_->num_states(), 3);  // the two deflections, the vehicle step
  build(0.47, 400, 0);
  system_.finalize();
  run(2.0, 2e-3);
  // the spring of the estimate (payload 9810 N at 16 % of the section height)
  const double g = 9.81, m = 400 + 37.6;
  tmeasy::Vertical v;
  v.r0 = 0.4699;
  v.a1 = 9810 / (0.16 * (0.4699 - 0.2095));
  const double dz = tmeasy::static_deflection(v, m * g);
  EXPECT_NEAR(system_.body(wheel_).p_W.z(), 0.4699 - dz, 0.005 * dz);
  EXPECT_NEAR(system_.body(wheel_).v_W.z(), 0, 1e-3);
}

TEST_F(TMeasyTirePlugin, SpinOnTheSpotIsBrakedByTheTire) {
  build(0.45, 400, 5.0);
  system_.finalize();
  run(0.5, 1e-3);
  const double w = system_.body(wheel_).w_B.y();
  EXPECT_LT(std::fabs(w), 1.0);  // 5 rad/s decays to near rest against the ground
  EXPECT_TRUE(std::isfinite(w));
  // the tread deflection is the tire's state: save and restore reproduce it
  double s[3];
  tire_->save_state(s);
  EXPECT_NE(s[0], 0.0);
  const double saved[3] = {s[0], s[1], s[2]};
  tire_->restore_state(saved);
  double t[3];
  tire_->save_state(t);
  EXPECT_EQ(t[0], s[0]);
}

// A locked wheel pushed forward by less than friction comes to
// rest on its tread springs and stays there: no creep at standstill, which a
// steady-state slip model (force ~ slip velocity / v_N) would show.
TEST_F(TMeasyTirePlugin, LockedWheelPushedBelowFrictionDoesNotCreep) {
  // a sled sliding in the ground plane carries the vertical slide of build()
  BodySpec sled;
  sled.name = "sled";
  sled.mass = 50;
  sled.inertia_B = Mat3::Identity() * 10;
  sled.position_W = Vec3(0, 0, 0.45);
  const BodyId sled_id = system_.add_body(sled);
  Frame along_x;
  along_x.origin_W = sled.position_W;
  along_x.R_WF = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();  // z_F along world x
  system_.add_prismatic("sled x", kGround, sled_id, JointFrames(along_x));
  BodySpec carrier;
  carrier.name = "carrier";
  carrier.mass = 400;
  carrier.inertia_B = Mat3::Identity() * 10;
  carrier.position_W = sled.position_W;
  carrier_ = system_.add_body(carrier);
  Frame up;
  up.origin_W = sled.position_W;
  system_.add_prismatic("slide", sled_id, carrier_, JointFrames(up));
  wheel_ = add_hmmwv_wheel(sled.position_W, Vec3::Zero(), 0);
  system_.add_lock("braked axle", carrier_, wheel_, JointFrames(Frame{sled.position_W, Mat3::Identity()}));
  BuildContext ctx{system_};
  ctx.attach_to = wheel_;
  ASSERT_TRUE(tire_->initialize(ctx).ok);
  system_.finalize();

  const double push = 1000;  // N, a quarter of what friction holds
  const auto run_pushed = [&](double seconds) {
    const double h = 2e-3;
    for (int i = 0; i < static_cast<int>(seconds / h + 0.5); ++i) {
      system_.clear_external_loads();
      ASSERT_TRUE(tire_->synchronize(system_.time(), {}).ok);
      system_.add_external_force(sled_id, Vec3(push, 0, 0), system_.body(sled_id).p_W);
      system_.step(h);
      ASSERT_TRUE(tire_->advance(h).ok);
    }
  };
  run_pushed(3.0);
  const double x3 = system_.body(sled_id).p_W.x();
  run_pushed(7.0);
  const double x10 = system_.body(sled_id).p_W.x();
  EXPECT_GT(x3, 0);
  EXPECT_LT(x3, 0.01);                  // the tread springs' deflection, millimetres
  EXPECT_NEAR(x10, x3, 1e-5);           // and no creep after that
  EXPECT_LT(std::fabs(system_.body(sled_id).v_W.x()), 1e-5);
}

// A locked wheel sliding forward at 10 m/s (issue 14, item 5) pushes with
// TMeasy's sliding force at its load, FS(Fz) by Rill's quadratic load law
// through Chrono::Vehicle's GuessTruck80Par coefficients for load index 108
// (FS = 0.46183 pn at pn = 0.5 x 1000 kg x 9.81, 0.42349 x 2 pn at its
// double; the road's friction is the file's 0.8): not its peak (0.89965 pn
// at pn), which the tread's spring reached when it did not relax on a
// locked wheel, nor peak plus sliding.
TEST_F(TMeasyTirePlugin, LockedWheelSlidingPushesWithTheSlidingForce) {
  const Vec3 v_W(10, 0, 0);
  BodySpec carrier;
  carrier.name = "carrier";
  carrier.mass = 400;
  carrier.inertia_B = Mat3::Identity() * 10;
  carrier.position_W = Vec3(0, 0, 0.45);
  carrier.velocity_W = v_W;
  carrier.fixed = false;
  carrier_ = system_.add_body(carrier);
  wheel_ = add_hmmwv_wheel(carrier.position_W, v_W, 0);
  system_.add_lock("braked axle", carrier_, wheel_, JointFrames(Frame{carrier.position_W, Mat3::Identity()}));
  BuildContext ctx{system_};
  ctx.attach_to = wheel_;
  ASSERT_TRUE(tire_->initialize(ctx).ok);
  system_.finalize();
  hold(0.2, 1e-3);  // the kinematics held: the tread's state settles
  const TireSubsystem::Report r = tire().report();
  ASSERT_TRUE(r.in_contact);
  const double pn = 0.5 * 1000 * 9.81, q = r.force_K.z() / pn;
  const auto quadratic = [q](double y1, double y2) { return q * (2 * y1 - 0.5 * y2 - (y1 - 0.5 * y2) * q); };
  const double sliding = quadratic(0.46183 * pn, 0.42349 * 2 * pn);
  const double peak = quadratic(0.89965 * pn, 0.77751 * 2 * pn);
  EXPECT_LT(r.longitudinal_slip, -100);  // locked: -v / v_N
  EXPECT_NEAR(r.force_K.x(), -sliding, 0.005 * sliding) << "peak " << peak << " N at Fz " << r.force_K.z() << " N";
}

}  // namespace
}  // namespace motive
