// Drivers PathFollower and DataDriver through the registry: the examples in
// configs/drivers/, commands from observed states, checkpoints, and bad
// configs and data files refused naming the file (and line) at fault.
#include "support/chrono_data.h"
#include "support/subsystem_loader.h"
#include "support/temp_dir.h"
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

namespace motive {
namespace {

using test_loader::Loaded;
using test_loader::load;
using test_loader::registry;

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "motive_driver_plugins";
  fs::create_directories(dir);
  return dir;
}

Loaded load_inline(const std::string& json, const std::string& data_name = "", const std::string& data_text = "") {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "driver.json") << json;
  if (!data_name.empty()) std::ofstream(dir / data_name) << data_text;
  return load({dir}, "driver.json");
}

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs" / "drivers";

VehicleState at(double t, double x, double y, double yaw, double speed) {
  VehicleState s;
  s.time = t;
  s.X_WV.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  s.X_WV.translation() = Vec3(x, y, 0.7);
  s.forward_speed = speed;
  return s;
}

DriverInputs drive(DriverSubsystem& d, const VehicleState& s) {
  d.observe(s);
  const Status st = d.synchronize(s.time, {});
  EXPECT_TRUE(st.ok) << st.message;
  return d.inputs();
}

TEST(PathFollowerPlugin, DlcExampleSteersBackAndHoldsSpeed) {
  const Loaded l = load({kConfigs}, "PathFollower_DLC.json");
  ASSERT_NE(l.driver(), nullptr) << l.messages;
  EXPECT_EQ(l.messages.find("warning"), std::string::npos) << l.messages;
  DriverSubsystem& d = *l.driver();
  // on the run-in, 1 m left of the line, slow: steer right, full throttle
  DriverInputs u = drive(d, at(0, -120, 1, 0, 5));
  EXPECT_NEAR(u.steering, -0.8, 1e-9);
  EXPECT_DOUBLE_EQ(u.throttle, 1);
  EXPECT_DOUBLE_EQ(u.braking, 0);
  // right of it and too fast: steer left, brake
  u = drive(d, at(0.01, -120, -0.5, 0, 14));
  EXPECT_NEAR(u.steering, 0.4, 1e-9);
  EXPECT_DOUBLE_EQ(u.throttle, 0);
  EXPECT_NEAR(u.braking, 0.8, 1e-12);
  // far off: clamped
  u = drive(d, at(0.02, -120, -30, 0, 12));
  EXPECT_DOUBLE_EQ(u.steering, 1);
  EXPECT_EQ(d.num_states(), 9);
}

TEST(PathFollowerPlugin, CheckpointRestoresTheControllers) {
  const Loaded a = load_inline(R"({ "Type": "Driver", "Template": "PathFollower",
    "Double Lane Change": { "Start [m]": [0, 0, 0], "Run-in Length [m]": 10, "Ramp Length [m]": 20,
                            "Lateral Width [m]": 3, "Lane Length [m]": 10, "Direction": "Right" },
    "Target Speed [m/s]": 10, "Look Ahead Distance [m]": 4,
    "Steering Gains": { "Kp": 0.5, "Ki": 0.3, "Kd": 0.1 }, "Speed Gains": { "Kp": 0.3, "Ki": 0.2 } })");
  ASSERT_NE(a.driver(), nullptr) << a.messages;
  for (int i = 0; i < 50; ++i) drive(*a.driver(), at(0.01 * i, 0.1 * i, 0.2, 0.01, 5 + 0.01 * i));
  std::vector<double> state(a.driver()->num_states());
  a.driver()->save_state(state.data());
  const DriverInputs next = drive(*a.driver(), at(0.5, 18, -1, 0, 6));
  a.driver()->restore_state(state.data());
  const DriverInputs again = drive(*a.driver(), at(0.5, 18, -1, 0, 6));
  EXPECT_EQ(next.steering, again.steering);
  EXPECT_EQ(next.throttle, again.throttle);
  EXPECT_LT(next.steering, 0);  // in the right-hand ramp the path lies to the right of the sentinel
}

TEST(PathFollowerPlugin, ChronoPathFileExample) {
  if (!fs::is_directory(motive_test::chrono_data_dir())) GTEST_SKIP() << "no Chrono vehicle data";
  const Loaded l = load({motive_test::chrono_data_dir().string(), kConfigs}, "PathFollower_ISO_file.json");
  ASSERT_NE(l.driver(), nullptr) << l.messages;
  // on the path's start line (y = -125) heading +x: no steering
  EXPECT_NEAR(drive(*l.driver(), at(0, -110, -125, 0, 10)).steering, 0, 1e-9);
}

TEST(PathFollowerPlugin, BadConfigsNameFileAndKey) {
  const std::string tail = R"("Target Speed [m/s]": 10, "Look Ahead Distance [m]": 5,
    "Steering Gains": { "Kp": 0.5 }, "Speed Gains": { "Kp": 0.3 } })";
  Loaded l = load_inline(R"({ "Type": "Driver", "Template": "PathFollower", )" + tail);
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("driver.json"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("missing the path: give \"Path File\" or \"Double Lane Change\""), std::string::npos)
      << l.messages;
  // a path file with a short line: the JSON key and the text file's line
  l = load_inline(R"({ "Type": "Driver", "Template": "PathFollower", "Path File": "bad_path.txt", )" + tail,
                  "bad_path.txt", "2 9\n0 0 0 0 0 0 1 0 0\n10 0 0 9 0 0 11 0\n");
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("/Path File"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("bad_path.txt:3: expected 9 numbers, got 8"), std::string::npos) << l.messages;
  // a missing path file: the registry's file check names it
  l = load_inline(R"({ "Type": "Driver", "Template": "PathFollower", "Path File": "nowhere.txt", )" + tail);
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("nowhere.txt"), std::string::npos) << l.messages;
  // bad direction, negative look-ahead
  l = load_inline(R"({ "Type": "Driver", "Template": "PathFollower",
    "Double Lane Change": { "Start [m]": [0, 0, 0], "Run-in Length [m]": 10, "Ramp Length [m]": 20,
                            "Lateral Width [m]": 3, "Lane Length [m]": 10, "Direction": "Up" },
    "Target Speed [m/s]": 10, "Look Ahead Distance [m]": 5,
    "Steering Gains": { "Kp": 0.5 }, "Speed Gains": { "Kp": 0.3 } })");
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("/Double Lane Change/Direction: expected \"Left\" or \"Right\", got \"Up\""),
            std::string::npos)
      << l.messages;
  l = load_inline(R"({ "Type": "Driver", "Template": "PathFollower", "Path File": "p.txt",
    "Target Speed [m/s]": 10, "Look Ahead Distance [m]": -5,
    "Steering Gains": { "Kp": 0.5 }, "Speed Gains": { "Kp": 0.3 } })",
                  "p.txt", "2 3\n0 0 0\n1 0 0\n");
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("/Look Ahead Distance [m]"), std::string::npos) << l.messages;
}

TEST(DataDriverPlugin, ExamplePlaysBackItsFile) {
  const Loaded l = load({kConfigs}, "DataDriver_Accelerate_Turn.json");
  ASSERT_NE(l.driver(), nullptr) << l.messages;
  DriverSubsystem& d = *l.driver();
  EXPECT_DOUBLE_EQ(drive(d, at(1, 0, 0, 0, 0)).throttle, 0.6);
  EXPECT_DOUBLE_EQ(drive(d, at(7, 0, 0, 0, 0)).steering, 0.15);
  EXPECT_DOUBLE_EQ(drive(d, at(7, 0, 0, 0, 0)).throttle, 0.45);
  EXPECT_DOUBLE_EQ(drive(d, at(13, 0, 0, 0, 0)).braking, 0.4);
  EXPECT_DOUBLE_EQ(drive(d, at(30, 0, 0, 0, 0)).braking, 0.8);
}

TEST(DataDriverPlugin, BadFileRefusedNamingFileAndLine) {
  const std::string json = R"({ "Type": "Driver", "Template": "DataDriver", "Data File": "d.txt" })";
  Loaded l = load_inline(json, "d.txt", "0 0 0 0\n1 0 0.5 0\n0.5 0 0.5 0\n");
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("/Data File"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("d.txt:3: time 0.500000 s is not after"), std::string::npos) << l.messages;
  l = load_inline(json, "d.txt", "0 0 0\n");
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("d.txt:1: expected 4 to 6 numbers"), std::string::npos) << l.messages;
}

}  // namespace
}  // namespace motive
