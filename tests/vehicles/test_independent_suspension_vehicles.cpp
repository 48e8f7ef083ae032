// Chrono's vehicles on the independent suspensions of plugins/suspensions
// (MacPhersonStrut, SemiTrailingArm, MultiLink, ThreeLinkIRS) through
// `motive run`: each one, braked on flat ground, settles with the tires'
// normal loads summing to its weight (statics; the weight from the masses
// the system holds, 0.5 %), then drives straight under throttle with the
// wheel centred (no drift, no yaw); and a run is the same on one kernel
// thread and on two.
#include "support/plugin_test_util.h"
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

namespace fs = std::filesystem;

namespace motive {
namespace {

struct Case {
  const char* name;
  const char* vehicle;
  const char* tire;
  const char* engine;
  const char* transmission;
  double drop_height;  // m, the vehicle frame's initial height
};

// gtest prints a case by its name
inline void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// Chrono's generic vehicles carry no TMeasy file in generic/tire; its
// RigidTire has the HMMWV's radius (0.4699 m), so they run on the HMMWV's
// TMeasy tire; the microbus on its own.
const Case kCases[] = {
    {"macpherson", "generic/vehicle/Vehicle_MacPhersonStruts.json", "hmmwv/tire/HMMWV_TMeasyTire.json",
     "generic/powertrain/EngineShafts.json", "generic/powertrain/AutomaticTransmissionShafts.json", 0.75},
    {"three_axles", "generic/vehicle/Vehicle_ThreeAxles.json", "hmmwv/tire/HMMWV_TMeasyTire.json",
     "generic/powertrain/EngineShafts.json", "generic/powertrain/AutomaticTransmissionShafts.json", 0.75},
    // Chrono's generic semi-trailing arm spring is 0.400 m long at design
    // and 0.356 m free (the generic MacPherson's 0.340 and 0.306): it pulls
    // the wheel into bump, and on the front's double wishbones the vehicle
    // settles 0.44 rad nose up; it still must carry its weight and run true
    {"semi_trailing_arm", "generic/vehicle/Vehicle_SemiTrailingArm.json", "hmmwv/tire/HMMWV_TMeasyTire.json",
     "generic/powertrain/EngineShafts.json", "generic/powertrain/AutomaticTransmissionShafts.json", 0.75},
    {"multi_link", "generic/vehicle/Vehicle_MultiLinks.json", "hmmwv/tire/HMMWV_TMeasyTire.json",
     "generic/powertrain/EngineShafts.json", "generic/powertrain/AutomaticTransmissionShafts.json", 0.75},
    // rear suspension at z = 0 under a front at -0.21 and a spring at its
    // free length at design: it settles 0.17 rad nose up
    {"three_link_irs", "generic/vehicle/Vehicle_ThreeLinkIRS.json", "hmmwv/tire/HMMWV_TMeasyTire.json",
     "generic/powertrain/EngineShafts.json", "generic/powertrain/AutomaticTransmissionShafts.json", 0.75},
    {"vw_microbus", "VW_microbus/json/van_Vehicle.json", "VW_microbus/json/van_TMeasyTire.json",
     "VW_microbus/json/van_EngineSimpleMap.json", "VW_microbus/json/van_AutomaticTransmissionSimpleMap.json", 0.45},
};

// The mass of the vehicle's bodies (body 0 is the ground; the wheels ride
// on the spindles) plus its tires': what the ground must carry.
double vehicle_mass(const Case& c, int* num_wheels) {
  const DataPath data = DataPath::standard({test::corpus_dir()}, false);
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(c.vehicle, data, d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  SubsystemPtr vehicle = test::registry().instantiate(tree.nodes().at(0), {}, data, d, &tree);
  EXPECT_TRUE(vehicle) << d.to_string();
  if (!vehicle) return 0;
  System system;
  BuildContext ctx(system);
  ctx.X_VR.translation() = Vec3(0, 0, 0.5);
  const Status st = vehicle->initialize(ctx);
  EXPECT_TRUE(st.ok) << st.message;
  double mass = 0;
  for (int b = 1; b < system.num_bodies(); ++b) mass += system.body_mass(BodyId{b});
  int wheels = 0;
  auto* car = dynamic_cast<VehicleSubsystem*>(vehicle.get());
  for (int i = 0; car && i < car->num_children(); ++i)
    if (std::string(car->child(i)->category()) == "Suspension") wheels += 2;
  const ConfigTree tire_tree = ConfigTree::load(c.tire, data, d);
  SubsystemPtr tire = test::registry().instantiate(tire_tree.nodes().at(0), {}, data, d, &tire_tree);
  EXPECT_TRUE(tire) << d.to_string();
  if (tire) mass += wheels * static_cast<TireSubsystem&>(*tire).mass();
  *num_wheels = wheels;
  return mass;
}

// Braked for 5 s (settling), then 40 % throttle from 5.5 s, wheel centred.
// `inputs`: DataDriver lines "time steering throttle braking".
fs::path write_scenario(const Case& c, const std::string& tag = "",
                        const std::string& inputs = "0.0 0 0 1\n5.0 0 0 1\n5.5 0 0.4 0\n20 0 0.4 0\n") {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / (c.name + tag);
  fs::create_directories(dir);
  std::ofstream(dir / "inputs.txt") << inputs;
  std::ofstream(dir / "driver.json") << R"({ "Name": "straight", "Type": "Driver", "Template": "DataDriver",
  "Data File": "inputs.txt" })";
  std::ofstream(dir / "terrain.json") << R"({ "Name": "flat", "Type": "Terrain", "Template": "RigidTerrain",
  "Patches": [ { "Location": [0, 0, 0], "Orientation": [1, 0, 0, 0], "Geometry": { "Dimensions": [400, 40, 1] },
                 "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.01 } } ] })";
  std::ofstream(dir / "scenario.yaml") << "Name: " << c.name << "\nVehicle Input File: " << c.vehicle
                                       << "\nTire Input File: " << c.tire << "\nEngine Input File: " << c.engine
                                       << "\nTransmission Input File: " << c.transmission << R"(
Terrain Input File: terrain.json
Driver Input File: driver.json
Initial Location [m]: [0, 0, )" << c.drop_height << R"(]
Duration [s]: 11
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3
Output:
  Rate [Hz]: 50
)";
  return dir;
}

class IndependentSuspensionVehicle : public ::testing::TestWithParam<Case> {};

TEST_P(IndependentSuspensionVehicle, SettlesOnItsWeightAndDrivesStraight) {
  const Case& c = GetParam();
  if (!fs::exists(test::corpus_dir() / c.vehicle)) GTEST_SKIP() << "no Chrono corpus";
  int wheels = 0;
  const double mass = vehicle_mass(c, &wheels);
  ASSERT_GT(mass, 0);
  const fs::path dir = write_scenario(c);
  const int rc = ::test::run_scenario(dir / "scenario.yaml", dir, "run.csv",
                                    "--data-root " + test::corpus_dir().string());
  ASSERT_EQ(rc, 0) << ::test::slurp(dir / "run.csv.log");
  const ::test::Csv csv = ::test::read_csv(dir / "run.csv");
  ASSERT_GT(csv.rows.size(), 400u);
  const int t = csv.column("t"), y = csv.column("y"), yaw = csv.column("yaw"), v = csv.column("forward_speed");
  std::vector<int> fz;
  for (int k = 0; k < wheels; ++k)
    fz.push_back(csv.column("Fz_" + std::to_string(k / 2) + (k % 2 ? "R" : "L")));

  // settled: the loads at 4 .. 5 s, averaged, carry the weight
  const double weight = 9.81 * mass;
  const int x = csv.column("x");
  double sum = 0;
  int n = 0;
  for (const auto& row : csv.rows) {
    if (row[t] < 4.0 || row[t] > 5.0) continue;
    for (int k : fz) sum += row[k];
    ++n;
  }
  ASSERT_GT(n, 10);
  sum /= n;
  EXPECT_NEAR(sum, weight, 5e-3 * weight) << "mass " << mass << " kg";
  // left and right equal on each axle
  const auto& settled = csv.rows[static_cast<std::size_t>(5.0 * 50)];
  for (int k = 0; k + 1 < wheels; k += 2)
    EXPECT_NEAR(settled[fz[k]], settled[fz[k + 1]], 1e-2 * settled[fz[k]]) << "axle " << k / 2;

  // drives straight: it gains speed and keeps the heading and the line it
  // settled on (the drop may leave it turned by a fraction of a degree);
  // the heading within 0.02 rad and the line within 2 % of the distance (or
  // 5 cm), as the HMMWV's full-throttle test allows:
  // since the engine runs up at Chrono's rate (issue 14), a launch on open
  // differentials lets a wheel spin for a moment and turns the vehicle (the
  // three-axle vehicle on its two driven MacPherson axles: 17 mrad)
  const auto& last = csv.rows.back();
  EXPECT_GT(last[v], 3.0);
  EXPECT_GT(last[x] - settled[x], 8.0);
  const double heading = settled[yaw];
  double off_line = 0;
  for (const auto& row : csv.rows) {
    if (row[t] < 5.0) continue;
    EXPECT_LT(std::abs(row[yaw] - heading), 0.02) << "t " << row[t];
    off_line = -(row[x] - settled[x]) * std::sin(heading) + (row[y] - settled[y]) * std::cos(heading);
    EXPECT_LT(std::abs(off_line), std::max(0.05, 0.02 * (row[x] - settled[x]))) << "t " << row[t];
    if (HasFailure()) break;
  }
  std::printf("%s: mass %.1f kg, settled loads %.1f N (weight %.1f N), pitch %.3f rad, final speed %.2f m/s, "
              "off its line by %.2e m\n",
              c.name, mass, sum, weight, settled[csv.column("pitch")], last[v], off_line);
}

// The front suspension's tierods hang on the steering mechanism's link:
// steered left the vehicle turns left, steered right it turns right, on
// circles of about the same radius (the linkage is nearly symmetric), which
// is of the order the geometry allows (wheelbase / tan of the mean wheel
// angle, half the "Maximum Steering Angle (deg)" of 25 deg at half input:
// 2.5 m / tan 12.5 deg = 11 m).
class SteeredIndependentFront : public ::testing::TestWithParam<Case> {};

TEST_P(SteeredIndependentFront, TurnsBothWays) {
  const Case& c = GetParam();
  if (!fs::exists(test::corpus_dir() / c.vehicle)) GTEST_SKIP() << "no Chrono corpus";
  double radius[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const double steer = k == 0 ? 0.5 : -0.5;
    const std::string inputs = "0.0 0 0 1\n2.0 0 0 1\n2.5 0 0.2 0\n4.0 0 0.2 0\n5.0 " + std::to_string(steer) +
                               " 0.2 0\n20 " + std::to_string(steer) + " 0.2 0\n";
    const fs::path dir = write_scenario(c, k == 0 ? "_left" : "_right", inputs);
    ASSERT_EQ(::test::run_scenario(dir / "scenario.yaml", dir, "run.csv", "--data-root " + test::corpus_dir().string()),
              0)
        << ::test::slurp(dir / "run.csv.log");
    const ::test::Csv csv = ::test::read_csv(dir / "run.csv");
    const int t = csv.column("t"), yaw = csv.column("yaw"), v = csv.column("forward_speed");
    // radius from the last 3 s: speed over yaw rate
    const auto& a = csv.rows[csv.rows.size() - 151];
    const auto& b = csv.rows.back();
    const double yaw_rate = (b[yaw] - a[yaw]) / (b[t] - a[t]);
    EXPECT_GT(steer * yaw_rate, 0.01) << "steering " << steer;  // turns the way it is steered
    radius[k] = 0.5 * (a[v] + b[v]) / std::abs(yaw_rate);
    EXPECT_GT(b[v], 1.0);
  }
  std::printf("%s: turning radius %.2f m left, %.2f m right\n", c.name, radius[0], radius[1]);
  EXPECT_NEAR(radius[0], radius[1], 0.15 * radius[0]);
  EXPECT_GT(radius[0], 11.0 / 2);
  EXPECT_LT(radius[0], 11.0 * 2);
}

// Same inputs, same outputs, whatever the thread count: the MacPherson
// vehicle's CSV on one kernel thread and on two is the same, byte for byte.
TEST(IndependentSuspensionVehicles, MacPhersonRunIsTheSameOnOneAndTwoThreads) {
  const Case& c = kCases[0];
  if (!fs::exists(test::corpus_dir() / c.vehicle)) GTEST_SKIP() << "no Chrono corpus";
  const fs::path dir = write_scenario(c);
  const std::string root = "--data-root " + test::corpus_dir().string();
  ASSERT_EQ(::test::run_scenario(dir / "scenario.yaml", dir, "one.csv", root + " --threads 1"), 0)
      << ::test::slurp(dir / "one.csv.log");
  ASSERT_EQ(::test::run_scenario(dir / "scenario.yaml", dir, "two.csv", root + " --threads 2"), 0)
      << ::test::slurp(dir / "two.csv.log");
  const std::string one = ::test::slurp(dir / "one.csv"), two = ::test::slurp(dir / "two.csv");
  EXPECT_GT(one.size(), 10000u);
  EXPECT_TRUE(one == two) << "the runs differ";
}

INSTANTIATE_TEST_SUITE_P(Chrono, IndependentSuspensionVehicle, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });
// the vehicles whose steered front axle is one of these suspensions
INSTANTIATE_TEST_SUITE_P(Chrono, SteeredIndependentFront, ::testing::Values(kCases[0], kCases[3]),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace motive
