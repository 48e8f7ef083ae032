// Steering RotaryArm: every corpus file that names it (UAZ, MAN, city bus,
// Duro, G500, truck, MTV) validates with every key known, assembles and
// follows 1 s of steering input; the arm's draglink point is where the arm
// geometry puts it by hand (the point turned about "Axis of Rotation"
// through "Point of Rotation" by minus the input times "Maximum Angle
// (deg)", Rodrigues); a draglink point on the axis, an axis of no length
// and a zero maximum angle are refused naming file and key.
#include <gtest/gtest.h>

#include <fstream>

#include "steering/steering_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

constexpr const char* kFiles[] = {
    "uaz/steering/UAZBUS_RotaryArm.json",        "uaz/steering/UAZ469_RotaryArm.json",
    "MAN_Kat1/steering/MAN_10t_RotaryArm2.json", "MAN_Kat1/steering/MAN_5t_RotaryArm.json",
    "citybus/steering/CityBus_RotaryArm.json",   "duro/steering/duro_steering.json",
    "gclass/steering/G500_RotaryArm.json",       "truck/json/truck_RotaryArm.json",
    "mtv/steering/FMTV_RotaryArm.json"};

class RotaryArmCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

// Input: 0 -> +1 over 0.3 s, held, -> -1 by 0.8 s, held to 1 s.
double input_at(double t) {
  if (t < 0.3) return t / 0.3;
  if (t < 0.5) return 1;
  if (t < 0.8) return 1 - 2 * (t - 0.5) / 0.3;
  return -1;
}

TEST_F(RotaryArmCorpus, EveryFileTurnsItsArmAsTheGeometryGivesByHand) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    test::SteeringRig rig;
    // placed as a vehicle places it, the vehicle turned and moved
    rig.X_WV = test::pose(Vec3(30, -4, 0.8), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())));
    rig.X_VR = test::pose(Vec3(1.1, 0, 0.2), Quat::Identity());
    rig.build(config);
    if (HasFatalFailure()) return;
    EXPECT_EQ(rig.steering->built().bodies, 1);
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    const ConfigValue& arm = *config.value().find("Pitman Arm");
    const Vec3 c = test::vec3(config.value(), "Pitman Arm", "Point of Rotation");
    const Vec3 l = test::vec3(config.value(), "Pitman Arm", "Point to Draglink");
    const Vec3 axis = test::vec3(config.value(), "Pitman Arm", "Axis of Rotation").normalized();
    const double max_angle = arm.find("Maximum Angle (deg)")->number * test::kDeg;
    // the arm's centre halfway between its two points
    EXPECT_LT((rig.link().p_W - rig.X_WR() * (0.5 * (c + l))).norm(), 1e-12);
    const BodyKinematics link0 = rig.link();
    double worst = 0;
    for (double t_end : {0.3, 0.5, 0.65, 0.8, 1.0}) {
      rig.run(t_end, input_at);
      // the input set for the last step
      const double input = input_at(rig.system.time() - rig.step_size);
      const Vec3 by_hand = c + Eigen::AngleAxisd(-input * max_angle, axis) * (l - c);
      const Vec3 now_R = rig.X_WR().inverse() * rig.link_point_W(l, link0);
      EXPECT_LT((now_R - by_hand).norm(), 1e-6) << "t " << rig.system.time() << " input " << input;
      worst = std::max(worst, rig.system.position_violation());
    }
    EXPECT_LT(worst, 1e-8);
  }
}

// Full input on the UAZ arms, by hand: UAZBUS turns its draglink end about
// y (the arm hangs 0.2 m down from [0.6, 0.5325, 0.4]) by -12.5 deg, which
// moves it forward-up by 0.2 (sin 12.5 deg, 1 - cos 12.5 deg); UAZ469's arm
// turns about -x, moving its end sideways.
TEST_F(RotaryArmCorpus, FullInputOnTheUazArmsMovesTheDraglinkEndByHand) {
  const double s = std::sin(12.5 * test::kDeg), k = 1 - std::cos(12.5 * test::kDeg);
  struct Case {
    const char* file;
    Vec3 displacement;  // of the draglink point at input +1, m
  };
  for (const Case& c : {Case{"uaz/steering/UAZBUS_RotaryArm.json", Vec3(0.2 * s, 0, 0.2 * k)},
                        Case{"uaz/steering/UAZ469_RotaryArm.json", Vec3(0, 0.2 * s, 0.2 * k)}}) {
    SCOPED_TRACE(c.file);
    const LoadedConfig config(test::corpus_dir(), c.file);
    test::SteeringRig rig;
    rig.build(config);
    if (HasFatalFailure()) return;
    const BodyKinematics link0 = rig.link();
    const Vec3 l = test::vec3(config.value(), "Pitman Arm", "Point to Draglink");
    rig.run(0.5, test::ramp_to(1.0, 0.3));
    EXPECT_LT((rig.link_point_W(l, link0) - l - c.displacement).norm(), 1e-6)
        << (rig.link_point_W(l, link0) - l).transpose();
  }
}

std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad_arm.json", text);
  const LoadedConfig config(dir.path(), "bad_arm.json");
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  return d.to_string();
}

std::string arm(const std::string& axis, const std::string& draglink, const std::string& max_angle) {
  return R"json({"Name": "A", "Type": "Steering", "Template": "RotaryArm", "Pitman Arm": {
    "Mass": 5.0, "Inertia": [0.00638, 0.00756, 0.00150], "Inertia Products": [0, 0, 0], "Radius": 0.03,
    "Axis of Rotation": )json" +
         axis + R"json(, "Point of Rotation": [0.6, 0.5325, 0.4], "Point to Draglink": )json" + draglink +
         R"json(, "Maximum Angle (deg)": )json" + max_angle + "}}";
}

TEST(RotaryArm, BadGeometryIsRefusedNamingFileAndKey) {
  std::string m = refusal(arm("[0, 0, 1]", "[0.6, 0.5325, 0.2]", "12.5"));
  EXPECT_EQ(m.rfind("bad_arm.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Pitman Arm/Point to Draglink: lies on the arm's axis"), std::string::npos) << m;
  EXPECT_NE(m.find("[Steering RotaryArm]"), std::string::npos) << m;
  m = refusal(arm("[0, 0, 0]", "[0.6, 0.5325, 0.2]", "12.5"));
  EXPECT_NE(m.find("/Pitman Arm/Axis of Rotation: expected a direction"), std::string::npos) << m;
  m = refusal(arm("[0, 1, 0]", "[0.6, 0.5325, 0.4]", "12.5"));
  EXPECT_NE(m.find("/Pitman Arm/Point to Draglink: coincides with /Pitman Arm/Point of Rotation"), std::string::npos)
      << m;
  m = refusal(arm("[0, 1, 0]", "[0.6, 0.5325, 0.2]", "0"));
  EXPECT_NE(m.find("/Pitman Arm/Maximum Angle (deg)"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
