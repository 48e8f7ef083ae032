// Chrono's MTV (mtv/vehicle/*.json: a front unit on a steered toe-bar leaf
// spring axle, a rear unit on a torsion connector carrying two
// SolidThreeLinkAxles whose springs hang from a walking-beam Balancer)
// through `motive run` on its TMeasy tires and shafts powertrain, parked 2 s
// then driven straight.  Parked, the tires' normal loads sum to the weight the
// files' masses give by hand (every "Mass" of every file the vehicle uses, a
// suspension's mirrored bodies twice, the balancer's beam twice, plus the
// tire file's mass per wheel) within 0.5 %; the beams pivot at their middle
// (pin at the beam's centre, the springs at its ends, 0.7 m either side: the
// file's numbers), so by the moment balance about the pin the two tandem
// axles carry equal loads, within 1 % (their unsprung parts are the same
// files); driving, the vehicle speeds up and keeps its heading.
#include "corpus_vehicle_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace motive {
namespace {

using test::kCorpus;

// the bodies each axle template builds once, on the centre line
std::set<std::string> centre_bodies(const ConfigNode& n) {
  if (n.template_name == "ToeBarLeafspringAxle") return {"Axle Tube", "Tierod", "Draglink"};
  if (n.template_name == "SolidThreeLinkAxle") return {"Axle Tube", "Triangular Link"};
  return {};
}

// a Balancer file gives one beam, Chrono builds one per side
double second_beams(const std::string& vehicle) {
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(vehicle, DataPath::standard({kCorpus}, false), d);
  double m = 0;
  for (const ConfigNode& n : tree.nodes())
    if (n.type == "Subchassis") m += test::file_masses(n.value());
  return m;
}

double axle_load(const test::Csv& csv, int axle, double t0, double t1) {
  const int t = csv.column("t"), l = csv.column("Fz_" + std::to_string(axle) + "L"),
            r = csv.column("Fz_" + std::to_string(axle) + "R");
  double sum = 0;
  int n = 0;
  for (const auto& row : csv.rows)
    if (row[t] >= t0 && row[t] <= t1) sum += row[l] + row[r], ++n;
  return n ? sum / n : 0.0;
}

TEST(MtvVehicle, ParkedItWeighsWhatItsFilesSayItsTandemAxlesShareAndItDrivesStraight) {
  const fs::path trees = kCorpus / "mtv/vehicle";
  if (!fs::is_directory(trees)) GTEST_SKIP() << "no Chrono corpus";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(trees)) {
    if (entry.path().extension() != ".json") continue;
    const std::string vehicle = "mtv/vehicle/" + entry.path().filename().string();
    SCOPED_TRACE(vehicle);
    ++count;
    test::ParkThenDrive run{vehicle.c_str(), "mtv/tire/FMTV_TMeasyTire.json", "mtv/powertrain/FMTV_EngineShafts.json",
                            "mtv/powertrain/FMTV_AutomaticTransmissionShafts.json"};
    run.initial_height_m = 0.6;
    const fs::path dir = fs::temp_directory_path() / ("motive-mtv-vehicle-" + entry.path().stem().string());
    const auto csv = test::run_park_then_drive(run, dir);
    ASSERT_TRUE(csv);
    ASSERT_GT(csv->rows.size(), 250u);

    const double tire_mass = test::tire_file_mass(run.tire);
    EXPECT_GT(tire_mass, 0);
    int wheels = 0;
    const double mass = test::vehicle_mass_by_hand(vehicle, tire_mass, centre_bodies, wheels) + second_beams(vehicle);
    const double weight = mass * 9.81;
    EXPECT_EQ(wheels, 6);
    // parked: the mean load over [1.5, 2] s
    const double load = test::mean_total_load(*csv, wheels, 1.5, 2.0);
    EXPECT_NEAR(load, weight, 5e-3 * weight);

    // the tandem axles (1 and 2, on the beams) share equally
    const double front = axle_load(*csv, 1, 1.5, 2.0), rear = axle_load(*csv, 2, 1.5, 2.0);
    EXPECT_NEAR(front, rear, 0.01 * 0.5 * (front + rear));

    // driving: faster, and straight (heading within 2 mrad per metre,
    // sideways within 3 % of the distance)
    const test::Straightness s = test::straightness_after(*csv, 2.0);
    EXPECT_GT(s.end_speed, 1.0);
    EXPECT_GT(s.distance, 1.0);
    EXPECT_LT(std::abs(s.yaw_change), 2e-3 * s.distance);
    EXPECT_LT(std::abs(s.sideways), 0.03 * s.distance);
    std::printf("%s: %d wheels, weight %.1f N, parked load %.1f N; tandem axles %.1f N and %.1f N; %.2f m "
                "straight, yaw change %.2e rad, sideways %.3f m\n",
                vehicle.c_str(), wheels, weight, load, front, rear, s.distance, s.yaw_change, s.sideways);
    fs::remove_all(dir);
  }
  EXPECT_GE(count, 1);
}

// `motive validate` on a copy of the MTV tree with one fault: exit code 1
// and the message naming the file and key, before anything runs.
std::string validate_fault(const std::string& file, const std::string& key, const std::string& replacement,
                           const std::string& copy_name, int& rc) {
  std::ifstream in(kCorpus / file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  if (at != std::string::npos) text.replace(at, key.size(), replacement);
  const fs::path dir = fs::temp_directory_path() / "motive-mtv-faults";
  fs::create_directories(dir / "mtv/vehicle");
  fs::create_directories(dir / "mtv/chassis");
  std::ofstream(dir / copy_name) << text;
  // the vehicle file: the corpus tree, with the faulty copy first on the data path
  const fs::path vehicle = copy_name.rfind("mtv/vehicle/", 0) == 0 ? dir / copy_name
                                                                   : kCorpus / "mtv/vehicle/MTV_Vehicle_WalkingBeam.json";
  const std::string cmd = std::string(MOTIVE_CLI) + " validate " + vehicle.string() + " --data-root " + dir.string() +
                          " --data-root " + kCorpus.string() + " > " + (dir / "log.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::string log = test::slurp(dir / "log.txt");
  fs::remove_all(dir);
  return log;
}

TEST(MtvVehicle, ASubchassisIndexNamingNoSubchassisIsRefusedAtTheKey) {
  if (!fs::exists(kCorpus / "mtv/vehicle/MTV_Vehicle_WalkingBeam.json")) GTEST_SKIP() << "no Chrono corpus";
  int rc = 0;
  const std::string log = validate_fault("mtv/vehicle/MTV_Vehicle_WalkingBeam.json", "\"Subchassis Index\": 0",
                                         "\"Subchassis Index\": 1", "mtv/vehicle/MTV_Vehicle_WalkingBeam.json", rc);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("MTV_Vehicle_WalkingBeam.json:"), std::string::npos) << log;
  EXPECT_NE(log.find("/Axles/1/Subchassis Index: subchassis index 1 names no subchassis (the vehicle has 1"),
            std::string::npos)
      << log;
}

TEST(MtvVehicle, ABalancerPivotOutsideItsBeamIsRefusedAtTheKey) {
  if (!fs::exists(kCorpus / "mtv/vehicle/MTV_Vehicle_WalkingBeam.json")) GTEST_SKIP() << "no Chrono corpus";
  int rc = 0;
  const std::string log = validate_fault("mtv/chassis/MTV_Balancer.json", "\"Pin Location\": [ 0.0, 0.529, 0.0 ]",
                                         "\"Pin Location\": [ 0.9, 0.529, 0.0 ]", "mtv/chassis/MTV_Balancer.json", rc);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("MTV_Balancer.json:"), std::string::npos) << log;
  EXPECT_NE(log.find("/Beam/Pin Location: the pivot [0.9, 0.529, 0] m lies outside its beam"), std::string::npos)
      << log;
  EXPECT_NE(log.find("[Subchassis Balancer]"), std::string::npos) << log;
}

}  // namespace
}  // namespace motive
