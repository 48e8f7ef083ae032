// Chrono's articulated vehicle (articulated_chassis/ACV_Vehicle.json: a
// front and a rear unit on a ChassisConnectorArticulated, one rigid axle on
// each) built as `motive run` builds it, on its rigid tires and flat ground,
// driven slowly at full steering.  Reference, by hand from the files: with
// the joint J a = 1.5 m behind the front axle (ACV_FrontChassis "Rear
// Connector Location" x -1.0, front axle at x 0.5) and b = 1.5 m ahead of the
// rear axle (ACV_RearChassis "Front Connector Location" x 1.0, rear axle at
// x -0.5), and the articulation angle gamma = 30 deg (ACV_Connector
// "Maximum Steering Angle (deg)" at input 1), the two axles' lines meet at
// the turn centre O, and rolling without side slip puts the front axle's
// centre on a circle of radius R_f = (a cos gamma + b) / sin gamma, the rear
// axle's on R_r = (b cos gamma + a) / sin gamma (the right triangles
// O-front axle-J and O-rear axle-J share the side OJ).  Check (issue 16): the
// radius within 10 %.  Bad rear-unit and axle chassis indexes are refused
// naming file and key.
#include "support/chrono_data.h"
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "run_assembly.h"
#include "session.h"

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kCorpus = motive_test::chrono_data_dir();
constexpr double kPi = std::numbers::pi;

// Least-squares circle through points (Kasa's algebraic fit): x^2 + y^2 +
// D x + E y + F = 0; returns the radius, and the centre in `centre`.
double fit_radius(const std::vector<Eigen::Vector2d>& p, Eigen::Vector2d* centre = nullptr) {
  Eigen::MatrixXd A(p.size(), 3);
  Eigen::VectorXd b(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    A.row(i) << p[i].x(), p[i].y(), 1.0;
    b(i) = -p[i].squaredNorm();
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  if (centre) *centre = Eigen::Vector2d(-0.5 * s(0), -0.5 * s(1));
  return std::sqrt(0.25 * (s(0) * s(0) + s(1) * s(1)) - s(2));
}

struct Loaded {
  fs::path dir;
  DataPath data = DataPath::standard({kCorpus}, false);
  Diagnostics d;
  ConfigTree tree;
};

// The scenario around `vehicle` (a corpus name or a path), in a fresh folder.
void load(Loaded& l, const std::string& name, const std::string& vehicle) {
  l.dir = fs::temp_directory_path() / ("motive-articulated-" + name);
  fs::create_directories(l.dir);
  std::ofstream(l.dir / "ground.yaml") << R"(Name: Flat 100 x 100
Type: Terrain
Template: RigidTerrain
Patches:
  - Location: [0, 0, 0]
    Orientation: [1, 0, 0, 0]
    Geometry:
      Dimensions: [100, 100, 2]
    Contact Material:
      Coefficient of Friction: 0.9
      Coefficient of Restitution: 0.01
)";
  std::ofstream(l.dir / "drive.txt") << "0 0 0 0\n100 0 0 0\n";
  std::ofstream(l.dir / "drive.json")
      << R"({"Name": "D", "Type": "Driver", "Template": "DataDriver", "Data File": "drive.txt"})";
  std::ofstream(l.dir / "scenario.yaml") << "Name: articulated circle\n"
                                         << "Vehicle Input File: " << vehicle << "\n"
                                         << "Tire Input File: articulated_chassis/ACV_RigidTire.json\n"
                                         << "Engine Input File: articulated_chassis/ACV_EngineSimpleMap.json\n"
                                         << "Transmission Input File: "
                                            "articulated_chassis/ACV_AutomaticTransmissionSimpleMap.json\n"
                                         << "Terrain Input File: " << (l.dir / "ground.yaml").string() << "\n"
                                         << "Driver Input File: " << (l.dir / "drive.json").string() << "\n"
                                         << "Initial Location [m]: [-5, -5, 0.5]\n"
                                         << "Duration [s]: 40\n"
                                         << "Vehicle Step [s]: 2.0e-3\n";
  l.tree = ConfigTree::load((l.dir / "scenario.yaml").string(), l.data, l.d);
}

TEST(ArticulatedVehicle, AtFullArticulationItTurnsOnTheCircleOfItsGeometry) {
  if (!fs::exists(kCorpus / "articulated_chassis/ACV_Vehicle.json")) GTEST_SKIP() << "no Chrono corpus";
  Loaded l;
  load(l, "circle", "articulated_chassis/ACV_Vehicle.json");
  ASSERT_FALSE(l.d.has_errors()) << l.d.to_string();
  PluginRegistry registry({MOTIVE_TEST_PLUGIN_DIR});
  registry.discover(l.d);
  const cli::RunSettings settings = cli::read_run_settings(l.tree.files()[0]->root, "", l.d);
  cli::RunAssembly a;
  ASSERT_TRUE(cli::instantiate_subsystems(a, l.tree, registry, l.data, l.d)) << l.d.to_string();
  cli::build_system(a, settings);
  System& system = a.system;
  ASSERT_EQ(a.spindles.size(), 4u);
  // the rear unit's body: the one the articulation turns (the vehicle's ChassisRear child)
  BodyId rear{-1};
  for (int i = 0; i < a.vehicle_sub->num_children(); ++i)
    if (std::string(a.vehicle_sub->child(i)->category()) == "ChassisRear")
      rear = static_cast<ChassisRearSubsystem*>(a.vehicle_sub->child(i))->body();
  ASSERT_GE(rear.index, 0);

  std::vector<Subsystem*> loop{a.vehicle.get()};
  for (auto& t : a.tires) loop.push_back(t.get());
  loop.push_back(a.engine.get());
  loop.push_back(a.transmission.get());
  loop.push_back(a.terrain.get());
  const double h = settings.step, target_speed = 1.0;  // m/s: slow, so that the tires barely slip sideways
  std::vector<Eigen::Vector2d> front_path, rear_path;
  double articulation = 0;
  Eigen::Vector2d last_heading = Eigen::Vector2d::UnitX();
  while (system.time() < settings.duration - 1e-9) {
    const double t = system.time();
    const BodyKinematics& c = system.body(a.chassis);
    const double speed = c.v_W.dot(c.R_WB.col(0));
    DriverInputs in;
    in.steering = std::clamp((t - 1.0) / 2.0, 0.0, 1.0);  // full left from 3 s
    in.throttle = std::clamp(0.3 * (target_speed - speed), 0.0, 1.0);
    in.braking = std::clamp(0.3 * (speed - target_speed - 0.2), 0.0, 1.0);
    system.clear_external_loads();
    for (Subsystem* s : loop) ASSERT_TRUE(s->synchronize(t, in).ok) << s->name();
    system.step(h);
    for (Subsystem* s : loop) ASSERT_TRUE(s->advance(h).ok) << s->name();
    if (system.time() > 15) {  // settled on the circle
      const auto mid = [&](int k) {
        const Vec3 p = 0.5 * (system.body(a.spindles[k]).p_W + system.body(a.spindles[k + 1]).p_W);
        return Eigen::Vector2d(p.x(), p.y());
      };
      front_path.push_back(mid(0));
      rear_path.push_back(mid(2));
      const Mat3 R_fr = system.body(a.chassis).R_WB.transpose() * system.body(rear).R_WB;
      articulation = std::atan2(-R_fr(1, 0), R_fr(0, 0));  // front yaw minus rear yaw
      last_heading = system.body(a.chassis).R_WB.col(0).head<2>();
    }
  }
  ASSERT_GT(front_path.size(), 1000u);
  const double travelled = (front_path.back() - front_path.front()).norm();
  EXPECT_GT(travelled, 3.0) << "the vehicle did not drive";
  const double a_m = 1.5, b_m = 1.5, gamma = 30 * kPi / 180;
  const double hand_front = (a_m * std::cos(gamma) + b_m) / std::sin(gamma);
  const double hand_rear = (b_m * std::cos(gamma) + a_m) / std::sin(gamma);
  Eigen::Vector2d centre;
  const double front = fit_radius(front_path, &centre), rear_radius = fit_radius(rear_path);
  // a positive input turns left (ISO 8855): the centre lies to the left of the heading
  const Eigen::Vector2d to_centre = centre - front_path.back();
  EXPECT_GT(last_heading.x() * to_centre.y() - last_heading.y() * to_centre.x(), 0.0);
  EXPECT_NEAR(articulation, gamma, 1e-3);
  EXPECT_NEAR(front, hand_front, 0.10 * hand_front);
  EXPECT_NEAR(rear_radius, hand_rear, 0.10 * hand_rear);
  std::printf("articulation %.4f rad (%.4f); front axle radius %.3f m (hand %.3f), rear %.3f m (hand %.3f)\n",
              articulation, gamma, front, hand_front, rear_radius, hand_rear);
  fs::remove_all(l.dir);
}

// The vehicle file with `from` replaced by `to`, loaded and instantiated:
// the diagnostics.
std::string refusal(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(kCorpus / "articulated_chassis/ACV_Vehicle.json");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  Loaded l;
  const fs::path dir = fs::temp_directory_path() / ("motive-articulated-" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "bad_acv.json") << text;
  load(l, name, (dir / "bad_acv.json").string());
  PluginRegistry registry({MOTIVE_TEST_PLUGIN_DIR});
  registry.discover(l.d);
  cli::RunAssembly a;
  if (!l.d.has_errors()) {
    EXPECT_FALSE(cli::instantiate_subsystems(a, l.tree, registry, l.data, l.d));
  }
  fs::remove_all(dir);
  return l.d.to_string();
}

TEST(ArticulatedVehicle, BadChassisIndexesAreRefusedNamingFileAndKey) {
  if (!fs::exists(kCorpus / "articulated_chassis/ACV_Vehicle.json")) GTEST_SKIP() << "no Chrono corpus";
  // a rear unit in front of itself
  const std::string self = refusal("self", "\"Chassis Index\": -1 // attached to main chassis\n        }",
                                   "\"Chassis Index\": 0\n        }");
  EXPECT_NE(self.find("bad_acv.json"), std::string::npos) << self;
  EXPECT_NE(self.find("Chassis Index"), std::string::npos) << self;
  EXPECT_NE(self.find("earlier rear unit"), std::string::npos) << self;
  // an axle on a rear unit the vehicle does not have
  const std::string axle =
      refusal("axle", "\"Chassis Index\": 0, // attached to 1st rear chassis", "\"Chassis Index\": 1,");
  EXPECT_NE(axle.find("bad_acv.json"), std::string::npos) << axle;
  EXPECT_NE(axle.find("Chassis Index"), std::string::npos) << axle;
  EXPECT_NE(axle.find("names no unit"), std::string::npos) << axle;
  std::printf("%s%s", self.c_str(), axle.c_str());
}

// Chrono's dual wheels (the city bus' rear axle) build (tests/vehicles/
// test_dual_wheels.cpp); an axle with "Wheel Separation" that lacks one of
// its four wheel files is refused before the run, naming the file and key.
TEST(WheeledVehicleAxles, ADualWheelAxleWithoutItsFourWheelFilesIsRefused) {
  if (!fs::exists(kCorpus / "citybus/vehicle/CityBus_Vehicle.json")) GTEST_SKIP() << "no Chrono corpus";
  std::ifstream in(kCorpus / "citybus/vehicle/CityBus_Vehicle.json");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const std::string outer = "\"Right Outside Wheel Input File\": \"citybus/wheel/CityBus_Wheel.json\",";
  ASSERT_NE(text.find(outer), std::string::npos);
  text.erase(text.find(outer), outer.size());
  const fs::path dir = fs::temp_directory_path() / "motive-articulated-bad-bus";
  fs::create_directories(dir);
  std::ofstream(dir / "bad_bus.json") << text;
  Loaded l;
  load(l, "citybus", (dir / "bad_bus.json").string());
  PluginRegistry registry({MOTIVE_TEST_PLUGIN_DIR});
  registry.discover(l.d);
  cli::RunAssembly a;
  EXPECT_FALSE(cli::instantiate_subsystems(a, l.tree, registry, l.data, l.d));
  const std::string m = l.d.to_string();
  EXPECT_NE(m.find("bad_bus.json:24:27 /Axles/1/Wheel Separation"), std::string::npos) << m;
  EXPECT_NE(m.find("needs \"Right Outside Wheel Input File\""), std::string::npos) << m;
  fs::remove_all(l.dir);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace motive
