// Suspensions RigidSuspension and RigidPinnedAxle: every corpus file that
// names them validates with every key known, assembles and runs 1 s on a
// rig; the rigid suspension has zero travel under load and its wheels spin
// freely with the axle shaft (closed form); the pinned axle rolls about its
// pin: prescribing the left wheel's height gives the roll, the right
// wheel's height and both cambers of the rotation about the pin (closed
// form); neither can be steered (a Steering Index on their axle is refused
// when the vehicle is built); bad hardpoints name file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "axle_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;
using test::TempFolder;

class RigidAxleCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

void expect_every_key_known(const LoadedConfig& config) {
  ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
  EXPECT_TRUE(d.empty()) << d.to_string();
}

// Loaded up and down and driven by its axle shafts for 1 s, a rigid
// suspension's spindles stay where the file puts them, and each wheel
// spins up as T t / (I_axle + I_spindle,yy).
TEST_F(RigidAxleCorpus, RigidSuspensionHasZeroTravelAndFreeWheels) {
  for (const char* file : {"generic/suspension/RigidSuspension.json", "gator/json/Gator_RigidSuspensionRear.json",
                           "articulated_chassis/ACV_RigidSuspension.json"}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    expect_every_key_known(config);
    AxleRig rig;
    rig.build(config, {std::nullopt, std::nullopt});
    if (HasFatalFailure()) return;
    EXPECT_EQ(rig.subsystem->built().bodies, 2);
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    const Vec3 wc = test::vec3(config.value(), "Spindle", "COM");
    const double torque = 10, h = 2.5e-3;
    for (int i = 0; i < 400; ++i) {
      rig.system.clear_external_loads();
      for (Side s : {Side::Left, Side::Right}) {
        const BodyId sp = rig.suspension().spindle(s);
        rig.system.add_external_force(sp, Vec3(300, -200, 5000 * std::sin(20.0 * i * h)), rig.system.body(sp).p_W);
        rig.system.add_shaft_torque(rig.suspension().axle(s), torque);
      }
      rig.system.step(h);
    }
    const double axle_inertia = config.value().find("Axle")->find("Inertia")->number;
    const double spindle_iyy = test::vec3(config.value(), "Spindle", "Inertia").y();
    for (Side s : {Side::Left, Side::Right}) {
      const Vec3 expected = s == Side::Left ? wc : test::mirrored(wc);
      EXPECT_LT((rig.spindle(s).p_W - expected).norm(), 1e-9);
      EXPECT_NEAR(rig.system.shaft(rig.suspension().axle(s)).speed,
                  torque * (1.0 - h / 2) / (axle_inertia + spindle_iyy), 1e-6 * torque / (axle_inertia + spindle_iyy));
    }
  }
}

// The pinned axle: the left wheel centre raised by h turns the axle about
// the pin (axis x through "Pin Location") by the angle t that solves
// z_pin + r_y sin t + r_z cos t = z_wheel + h, with r the wheel centre from
// the pin; the right wheel then sits at z_pin - r_y sin t + r_z cos t, and
// both wheels camber by the roll t (left top inward as it rises).
TEST_F(RigidAxleCorpus, PinnedAxleRollsAboutItsPin) {
  const LoadedConfig config(test::corpus_dir(), "generic/suspension/RigidPinnedAxle.json");
  expect_every_key_known(config);
  const Vec3 wc = test::vec3(config.value(), "Spindle", "COM");
  const Vec3 pin = test::vec3(config.value(), "Tube", "Pin Location");
  AxleRig rig;
  rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.4, 0.12}, {0.7, -0.1}, {1.0, -0.1}})), std::nullopt});
  if (HasFatalFailure()) return;
  EXPECT_EQ(rig.subsystem->built().bodies, 3);
  EXPECT_LT(rig.system.position_violation(), 1e-9);
  const Vec3 r = wc - pin;
  const double R = std::hypot(r.y(), r.z()), phi = std::atan2(r.z(), r.y());
  for (int i = 1; i <= 400; ++i) {
    rig.system.step(2.5e-3);
    if (i % 40) continue;
    const double h = rig.spindle(Side::Left).p_W.z() - wc.z();
    const double t = std::asin((wc.z() + h - pin.z()) / R) - phi;
    SCOPED_TRACE("left wheel travel " + std::to_string(h));
    EXPECT_NEAR(rig.spindle(Side::Right).p_W.z(), pin.z() - r.y() * std::sin(t) + r.z() * std::cos(t), 1e-9);
    EXPECT_NEAR(test::camber(rig.spindle(Side::Left).R_WB.col(1), Side::Left), -t, 1e-9);
    EXPECT_NEAR(test::camber(rig.spindle(Side::Right).R_WB.col(1), Side::Right), t, 1e-9);
    EXPECT_NEAR(test::toe(rig.spindle(Side::Left).R_WB.col(1), Side::Left), 0, 1e-9);
    EXPECT_NEAR(test::toe(rig.spindle(Side::Right).R_WB.col(1), Side::Right), 0, 1e-9);
    EXPECT_NEAR(test::roll(rig.body(rig.subsystem->name() + "_axleTube").R_WB), t, 1e-9);
  }
  EXPECT_LT(rig.system.position_violation(), 1e-9);
}

std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad.json", text);
  const LoadedConfig config(dir.path(), "bad.json");
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  return d.to_string();
}

TEST(RigidAxles, AWheelOnTheCentrePlaneIsRefused) {
  const std::string spindle = R"("Spindle": { "Mass": 1.1, "COM": [0, 0, 0], "Inertia": [0.0005, 0.0005, 0.0005] },)";
  std::string m = refusal(R"({"Name": "R", "Type": "Suspension", "Template": "RigidSuspension", )" + spindle +
                          R"( "Axle": { "Inertia": 0.4 } })");
  EXPECT_EQ(m.rfind("bad.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Spindle/COM: expected a left-side point (y > 0 m)"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension RigidSuspension]"), std::string::npos) << m;
  m = refusal(
      R"({"Name": "P", "Type": "Suspension", "Template": "RigidPinnedAxle", )" + spindle +
      R"( "Tube": { "Mass": 10, "COM": [0, 0, 0], "Inertia": [0.006, 0.003, 0.006], "Pin Location": [0, 0, 0.15] },
                  "Axle": { "Inertia": 0.4 } })");
  EXPECT_NE(m.find("/Spindle/COM: expected a left-side point (y > 0 m)"), std::string::npos) << m;
}

// Chrono's vehicle with the rigid rear axle given a Steering Index: refused
// when the vehicle is built (before anything runs), naming the suspension.
TEST_F(RigidAxleCorpus, ASteeringIndexOnARigidAxleIsRefused) {
  for (const char* vehicle :
       {"generic/vehicle/Vehicle_RigidSuspension.json", "generic/vehicle/Vehicle_RigidPinnedAxle.json"}) {
    SCOPED_TRACE(vehicle);
    std::ifstream in(test::corpus_dir() / vehicle);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::size_t rear = text.find("\"Suspension Location\": [ -1.25, 0, -0.21 ],");
    ASSERT_NE(rear, std::string::npos);
    text.insert(rear, "\"Steering Index\": 0, ");
    TempFolder dir;
    dir.write("steered_rear.json", text);
    const DataPath data = DataPath::standard({dir.path(), test::corpus_dir()}, false);
    Diagnostics d;
    const ConfigTree tree = ConfigTree::load("steered_rear.json", data, d);
    ASSERT_FALSE(d.has_errors()) << d.to_string();
    const SubsystemPtr s = test::registry().instantiate(tree.nodes().at(0), {}, data, d, &tree);
    ASSERT_TRUE(s) << d.to_string();
    System system;
    const Status st = s->initialize(BuildContext(system));
    EXPECT_FALSE(st.ok);
    EXPECT_NE(st.message.find("Generic Rigid"), std::string::npos) << st.message;
    EXPECT_NE(st.message.find("cannot be steered: its axle must not have a \"Steering Index\""), std::string::npos)
        << st.message;
  }
}

}  // namespace
}  // namespace motive
