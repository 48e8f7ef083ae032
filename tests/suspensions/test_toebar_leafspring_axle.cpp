// Suspension ToeBarLeafspringAxle: every corpus file that names it
// validates with every key known, assembles and runs 1 s of wheel travel
// (its wheel centres mirror each other); on Chrono's UAZ vehicles (UAZBUS,
// UAZ469) the RotaryArm steers it through the draglink and the toe bar to
// the wheel angles the arm geometry gives by hand (the arm turned by minus
// the input times its maximum angle, the knuckle holding the draglink (the
// left one, the right one where its point has y < 0: the UAZ469) turned
// about its kingpin until the draglink has its length again, the other one
// until the toe bar has); the axle's vertical rate is the leaf spring's; a
// coincident kingpin is refused naming file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "axle_test_util.h"
#include "steering/steering_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;

constexpr const char* kFiles[] = {
    "uaz/suspension/UAZBUS_FrontLeafspringAxle.json", "uaz/suspension/UAZ469_FrontLeafspringAxle.json",
    "mtv/suspension/FMTV_ToeBarLeafSpringAxle.json", "citybus/suspension/CityBus_ToeLeafspringAxle.json"};

class ToeBarCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

TEST_F(ToeBarCorpus, EveryFileValidatesAssemblesAndRunsOneSecond) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    const auto wave = [] { return TimeFunction::table(Table1D({{0, 0}, {0.3, 0.015}, {0.7, -0.015}, {1.0, 0}})); };
    AxleRig rig;
    rig.build(config, {wave(), wave()});
    if (HasFatalFailure()) return;
    // tube, toe bar, draglink, 2 x (knuckle, spindle)
    EXPECT_EQ(rig.subsystem->built().bodies, 7);
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      rig.system.step(2.5e-3);
      worst = std::max(worst, rig.system.position_violation());
      const Vec3 l = rig.spindle(Side::Left).p_W, r = rig.spindle(Side::Right).p_W;
      ASSERT_NEAR(l.z(), r.z(), 1e-9);
    }
    EXPECT_LT(worst, 1e-8);
  }
}

// p turned by `angle` about the unit axis through `at`.
Vec3 turned(const Vec3& p, const Vec3& at, const Vec3& axis, double angle) {
  return at + Eigen::AngleAxisd(angle, axis) * (p - at);
}

// The root of f near 0 (Newton, numerical slope).
double root(const std::function<double(double)>& f) {
  double x = 0;
  for (int i = 0; i < 50 && std::abs(f(x)) > 1e-15; ++i) x -= f(x) / ((f(x + 1e-7) - f(x - 1e-7)) / 2e-7);
  EXPECT_LT(std::abs(f(x)), 1e-12);
  return x;
}

struct HandAngles {
  double left = 0, right = 0;  // steer angles, rad, positive to the left
};

// The wheels' steer angles for a steering input by hand from the two files
// (both frames at the vehicle's origin, as the UAZ vehicle files put them).
HandAngles by_hand(const ConfigValue& axle, const ConfigValue& arm, double input) {
  using test::vec3;
  const Vec3 c = vec3(arm, "Pitman Arm", "Point of Rotation");
  const Vec3 axis = vec3(arm, "Pitman Arm", "Axis of Rotation").normalized();
  const double max_angle = arm.find("Pitman Arm")->find("Maximum Angle (deg)")->number * test::kDeg;
  const Vec3 dc = vec3(axle, "Draglink", "Location Chassis");
  const Vec3 dc_now = turned(dc, c, axis, -input * max_angle);
  const Vec3 ku = vec3(axle, "Knuckle", "Location Upper"), kl = vec3(axle, "Knuckle", "Location Lower");
  const Vec3 kd = vec3(axle, "Knuckle", "Location Draglink"), tk = vec3(axle, "Tierod", "Location Knuckle");
  const Vec3 a_l = (kl - ku).normalized();
  const Vec3 ku_r = test::mirrored(ku), a_r = (test::mirrored(kl) - ku_r).normalized(), tk_r = test::mirrored(tk);
  const double draglink = (dc - kd).norm(), toe_bar = (tk - tk_r).norm();
  // the draglink turns the knuckle on its side of the centre plane (Chrono's
  // rule: y < 0 is the right knuckle, as the UAZ469's file has it), the toe
  // bar the other one
  double left = 0, right = 0;
  if (kd.y() >= 0) {
    left = root([&](double t) { return (dc_now - turned(kd, ku, a_l, t)).norm() - draglink; });
    const Vec3 tk_l_now = turned(tk, ku, a_l, left);
    right = root([&](double t) { return (tk_l_now - turned(tk_r, ku_r, a_r, t)).norm() - toe_bar; });
  } else {
    right = root([&](double t) { return (dc_now - turned(kd, ku_r, a_r, t)).norm() - draglink; });
    const Vec3 tk_r_now = turned(tk_r, ku_r, a_r, right);
    left = root([&](double t) { return (tk_r_now - turned(tk, ku, a_l, t)).norm() - toe_bar; });
  }
  HandAngles h;
  h.left = test::steer_angle(Eigen::AngleAxisd(left, a_l) * Vec3::UnitY());
  h.right = test::steer_angle(Eigen::AngleAxisd(right, a_r) * Vec3::UnitY());
  return h;
}

TEST_F(ToeBarCorpus, TheUazRotaryArmsSteerTheWheelsAsTheArmGeometryGivesByHand) {
  for (const auto& [suspension, steering] :
       {std::pair{"uaz/suspension/UAZBUS_FrontLeafspringAxle.json", "uaz/steering/UAZBUS_RotaryArm.json"},
        std::pair{"uaz/suspension/UAZ469_FrontLeafspringAxle.json", "uaz/steering/UAZ469_RotaryArm.json"}}) {
    for (double input : {1.0, -1.0, 0.5}) {
      SCOPED_TRACE(std::string(suspension) + ", input " + std::to_string(input));
      const LoadedConfig axle(test::corpus_dir(), suspension), arm(test::corpus_dir(), steering);
      Diagnostics d;
      const SubsystemPtr st = test::registry().instantiate(arm.node(), {}, arm.data(), d);
      const SubsystemPtr su = test::registry().instantiate(axle.node(), {}, axle.data(), d);
      ASSERT_TRUE(st && su) << d.to_string();
      System system;
      system.set_gravity(Vec3::Zero());
      BodySpec c;
      c.name = "chassis";
      c.fixed = true;
      const BodyId chassis = system.add_body(c);
      BuildContext sc{system};
      sc.attach_to = sc.chassis = chassis;
      ASSERT_TRUE(st->initialize(sc).ok);
      BuildContext ac{system};
      ac.attach_to = ac.chassis = chassis;
      ac.steering_link = static_cast<SteeringSubsystem&>(*st).steering_link();
      const Status built = su->initialize(ac);
      ASSERT_TRUE(built.ok) << built.message;
      // the axle held: its centre's height and its roll
      const BodyId tube = *system.find_body(su->name() + "_axleTube");
      int k = 0;
      for (const Vec3& p : {system.body(tube).p_W, Vec3(system.body(tube).p_W + Vec3(0, 0.5, 0))}) {
        Frame f;
        f.origin_W = p;
        system.add_point_on_plane("hold" + std::to_string(k++), chassis, tube, f);
      }
      system.finalize();
      EXPECT_LT(system.position_violation(), 1e-9);
      while (system.time() < 0.6 - 1e-12) {
        DriverInputs in;
        in.steering = input * std::min(1.0, system.time() / 0.4);
        ASSERT_TRUE(st->synchronize(system.time(), in).ok);
        system.step(1e-3);
      }
      auto& s = static_cast<SuspensionSubsystem&>(*su);
      const double left = test::steer_angle(system.body(s.spindle(Side::Left)).R_WB.col(1));
      const double right = test::steer_angle(system.body(s.spindle(Side::Right)).R_WB.col(1));
      const HandAngles h = by_hand(axle.value(), arm.value(), input);
      EXPECT_NEAR(left, h.left, 1e-6);
      EXPECT_NEAR(right, h.right, 1e-6);
      EXPECT_GT(std::abs(h.left), 0.05 * std::abs(input));
      // ISO 8855: a positive input turns both wheels left, the inner one more
      EXPECT_GT(left * input, 0);
      EXPECT_GT(right * input, 0);
      EXPECT_GT(std::abs(input > 0 ? left : right), std::abs(input > 0 ? right : left));
      std::printf("%s input %+.1f: wheels L %+.4f R %+.4f rad (by hand %+.4f %+.4f)\n", suspension, input, left, right,
                  h.left, h.right);
    }
  }
}

// Parallel travel of +-10 mm on the UAZBUS front axle (its springs stand
// vertical; the stops cancel there, see test_leafspring_axle.cpp): the
// vertical rate per wheel is the file's spring rate, the steering linkage
// adding none.
TEST_F(ToeBarCorpus, VerticalRateIsTheFilesSpringRate) {
  const LoadedConfig config(test::corpus_dir(), "uaz/suspension/UAZBUS_FrontLeafspringAxle.json");
  const auto levels = [] {
    return TimeFunction::table(Table1D({{0, 0}, {0.1, -0.01}, {0.4, -0.01}, {0.5, 0.01}, {0.8, 0.01}}));
  };
  AxleRig rig;
  rig.build(config, {levels(), levels()});
  if (HasFatalFailure()) return;
  double load[2];
  for (int j = 0; j < 2; ++j) {
    while (rig.system.time() < (j ? 0.78 : 0.38) - 1e-12) rig.system.step(2.5e-3);
    load[j] = rig.system.reaction(*rig.plane[0]).force_W.z();
  }
  const double k = config.value().find("Spring")->find("Spring Coefficient")->number;
  EXPECT_NEAR((load[1] - load[0]) / 0.02, k, 0.02 * k);
}

TEST_F(ToeBarCorpus, ACoincidentKingpinIsRefusedNamingFileAndKey) {
  std::ifstream in(test::corpus_dir() / "uaz/suspension/UAZBUS_FrontLeafspringAxle.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string lower = "[0.0, 0.672305806756909, -0.1]";
  const std::size_t at = text.find(lower);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, lower.size(), "[0.0, 0.652694193243091, 0.1]");
  test::TempFolder dir;
  dir.write("bad_toebar.json", text);
  const LoadedConfig config(dir.path(), "bad_toebar.json");
  Diagnostics d;
  EXPECT_FALSE(test::registry().instantiate(config.node(), {}, config.data(), d));
  const std::string m = d.to_string();
  EXPECT_EQ(m.rfind("bad_toebar.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Knuckle/Location Lower: coincides with /Knuckle/Location Upper"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension ToeBarLeafspringAxle]"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
