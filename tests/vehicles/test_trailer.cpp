// `motive run` with a trailer (WheeledTrailer, "Trailer Input File") and with
// per-axle tires ("Front/Rear Tire Input File", "Axle Tire Input Files"), on
// Motive's HMMWV and Ultra Tow configs (configs/vehicles/hmmwv, ultra_tow),
// each against a reference independent of the models:
//  - parked: the hitch carries the trailer chassis's weight times its
//    centre-of-mass lever over the hitch lever (moment balance about the
//    axle, by hand from the files' numbers, 1 %), and the ground carries both
//    weights (the HMMWV's parked alone plus the trailer's by hand, 0.5 %);
//  - towing at half throttle: slower than alone, and the tires' longitudinal
//    impulse equals the total mass times the speed change (momentum, 2 %);
//  - bad input is refused before the run, naming the file and the key;
//  - per-axle tires: each axle rolls on its own file's radius at the start
//    (wheel spin = speed / that file's "Unloaded Radius").
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
constexpr double kG = 9.81;  // the kernel's default gravity, m/s^2

// Numbers of configs/vehicles/ultra_tow by hand: the chassis frame's mass, and
// what rides on the axle (axle tube 2, spindles 2 x 1, wheels 2 x 6, tires 2 x 2 kg).
constexpr double kTrailerChassisMass = 50;
constexpr double kTrailerAxleMass = 2 + 2 * 1 + 2 * 6 + 2 * 2;
constexpr double kHitchX = 1.66;  // "Front Connector Location" x, m; the axle at x = 0

// A scenario in a fresh folder: the HMMWV with its TMeasy tires, flat ground,
// a DataDriver playing `inputs`, and the extra top-level keys `keys`.
fs::path write_scenario(const std::string& name, const std::string& keys, const std::string& inputs,
                        double duration, double rate = 100, bool powertrain = true) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / ("trailer_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "inputs.txt") << inputs;
  std::ofstream(dir / "driver.json") << R"({ "Name": "open loop", "Type": "Driver", "Template": "DataDriver",
  "Data File": "inputs.txt" })";
  std::ofstream(dir / "scenario.yaml") << "Name: " << name << R"(
Vehicle Input File: vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml
)" << (powertrain ? R"(Engine Input File: vehicles/hmmwv/HMMWV_EngineShafts.yaml
Transmission Input File: vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml
)" : "") << R"(Terrain Input File: terrain/flat_1km.yaml
Driver Input File: driver.json
Initial Location [m]: [0, 0, 0.6]
Duration [s]: )" << duration << R"(
Vehicle Step [s]: 2.0e-3
Tire Step [s]: 1.0e-3
Output:
  Rate [Hz]: )" << rate << R"(
Integrator:
  Mode: fast
)" << keys;
  return dir;
}

// The Ultra Tow trailer with its chassis's centre of mass at x = `com_x` and
// its hitch at `hitch`, written next to the scenario; returns its file.
std::string write_trailer(const fs::path& dir, double com_x, const std::string& hitch = "[1.66, 0, -0.12]") {
  std::string chassis = test::slurp(kConfigs / "vehicles/ultra_tow/UT_Chassis.yaml");
  const auto at_com = chassis.find("Location: [0, 0, 0]");
  const auto at_hitch = chassis.find("Front Connector Location: [1.66, 0, -0.12]");
  EXPECT_NE(at_com, std::string::npos);
  EXPECT_NE(at_hitch, std::string::npos);
  chassis.replace(at_hitch, 42, "Front Connector Location: " + hitch);
  chassis.replace(at_com, 19, "Location: [" + std::to_string(com_x) + ", 0, 0]");
  std::ofstream(dir / "test_trailer_chassis.yaml") << chassis;
  std::string trailer = test::slurp(kConfigs / "vehicles/ultra_tow/UT_Trailer.yaml");
  const std::string from = "vehicles/ultra_tow/UT_Chassis.yaml";
  trailer.replace(trailer.find(from), from.size(), (dir / "test_trailer_chassis.yaml").string());
  std::ofstream(dir / "test_trailer.yaml") << trailer;
  return (dir / "test_trailer.yaml").string();
}

std::string trailer_keys(const std::string& trailer_file) {
  return "Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\nTrailer Input File: " + trailer_file +
         "\nTrailer Tire Input File: vehicles/ultra_tow/UT_TMeasyTire.yaml\n";
}

int run(const fs::path& dir, test::Csv* out = nullptr) {
  const int code = test::run_scenario(dir / "scenario.yaml", dir, "out.csv", "--data-root " + kConfigs.string());
  if (out && code == 0) *out = test::read_csv(dir / "out.csv");
  return code;
}

std::string log_of(const fs::path& dir) { return test::slurp(dir / "out.csv.log"); }

// The mean over from <= t <= to of the sum of the columns whose names start with `prefix`.
double mean_sum(const test::Csv& c, const std::string& prefix, double from, double to = 1e9) {
  const int T = c.column("t");
  double sum = 0;
  int n = 0;
  for (const auto& r : c.rows) {
    if (r[T] < from - 1e-9 || r[T] > to + 1e-9) continue;
    for (std::size_t i = 0; i < c.names.size(); ++i)
      if (c.names[i].rfind(prefix, 0) == 0) sum += r[i];
    ++n;
  }
  return n ? sum / n : 0;
}

const std::string kBraked = "0 0 0 1\n100 0 0 1\n";

TEST(Trailer, ParkedTheHitchCarriesTheDrawbarLoadAndTheGroundBothWeights) {
  // m ahead of the axle; the longer the lever, the less the trailer's small
  // pitch at rest (its axle 0.25 m below its frame) moves the hand figure
  const double com_x = 1.0;
  const fs::path alone = write_scenario("parked_alone", "Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n",
                                        kBraked, 3);
  const fs::path towed = write_scenario("parked_towed", "", kBraked, 3);
  std::ofstream(towed / "scenario.yaml", std::ios::app) << trailer_keys(write_trailer(towed, com_x));
  test::Csv a, t;
  ASSERT_EQ(run(alone, &a), 0) << log_of(alone);
  ASSERT_EQ(run(towed, &t), 0) << log_of(towed);
  // moment balance about the trailer's axle: only the chassis has a lever
  const double hitch_hand = kTrailerChassisMass * kG * com_x / kHitchX;
  const double hitch = mean_sum(t, "hitch_Fz", 2);
  EXPECT_NEAR(hitch, hitch_hand, 0.01 * hitch_hand) << "hitch vertical load " << hitch << " N, by hand " << hitch_hand;
  const double hmmwv = mean_sum(a, "Fz_", 2), both = mean_sum(t, "Fz_", 2);
  const double trailer_weight = (kTrailerChassisMass + kTrailerAxleMass) * kG;
  EXPECT_NEAR(both, hmmwv + trailer_weight, 0.005 * (hmmwv + trailer_weight))
      << "ground loads " << both << " N; the HMMWV alone " << hmmwv << " N + the trailer " << trailer_weight;
  // the trailer's tires carry its weight less the hitch's share
  const double trailer_tires = mean_sum(t, "Fz_T", 2);
  EXPECT_NEAR(trailer_tires, trailer_weight - hitch_hand, 0.01 * trailer_weight);
  std::printf("hitch %.2f N (hand %.2f), ground %.1f N (hand %.1f), trailer tires %.2f N\n", hitch, hitch_hand, both,
              hmmwv + trailer_weight, trailer_tires);
}

TEST(Trailer, TowingItAcceleratesSlowerAndTheTireImpulseBalancesTheMomentum) {
  const std::string inputs = "0 0 0 1\n2.0 0 0 1\n2.001 0 0.5 0\n100 0 0.5 0\n";
  const fs::path alone = write_scenario("towing_alone", "Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n",
                                        inputs, 6, 500);
  const fs::path towed = write_scenario("towing_towed", "", inputs, 6, 500);
  // the trailer with its numbers as they are (configs/vehicles/ultra_tow)
  std::ofstream(towed / "scenario.yaml", std::ios::app)
      << trailer_keys((kConfigs / "vehicles/ultra_tow/UT_Trailer.yaml").string());
  test::Csv a, t;
  ASSERT_EQ(run(alone, &a), 0) << log_of(alone);
  ASSERT_EQ(run(towed, &t), 0) << log_of(towed);
  const int V = t.column("forward_speed");
  EXPECT_LT(t.rows.back()[V], a.rows.back()[a.column("forward_speed")]);
  EXPECT_GT(t.rows.back()[V], 1.0);
  EXPECT_NEAR(t.rows.back()[t.column("trailer_speed [m/s]")], t.rows.back()[V], 0.05);
  // momentum of the whole train from 2.5 s (released, settled) to the end:
  // the ground's longitudinal forces on all tires are its only horizontal
  // external loads; the mass from the parked weights (statics)
  const double mass = mean_sum(t, "Fz_", 1.5, 2.0) / kG;
  const int T = t.column("t");
  double impulse = 0, v0 = 0, t0 = 2.5;
  std::size_t first = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.rows[i][T] >= t0 - 1e-9) {
      first = i;
      break;
    }
  v0 = t.rows[first][V];
  auto fx = [&](const std::vector<double>& r) {
    double s = 0;
    for (std::size_t i = 0; i < t.names.size(); ++i)
      if (t.names[i].rfind("Fx_", 0) == 0) s += r[i];
    return s;
  };
  for (std::size_t i = first + 1; i < t.rows.size(); ++i)
    impulse += 0.5 * (fx(t.rows[i]) + fx(t.rows[i - 1])) * (t.rows[i][T] - t.rows[i - 1][T]);
  const double dv = t.rows.back()[V] - v0;
  EXPECT_NEAR(impulse, mass * dv, 0.02 * mass * dv) << "impulse " << impulse << " N s, m dv " << mass * dv;
  std::printf("towing: %.3f m/s after 6 s (alone %.3f); impulse %.1f N s, m dv %.1f N s (m %.1f kg)\n",
              t.rows.back()[V], a.rows.back()[a.column("forward_speed")], impulse, mass * dv, mass);
}

TEST(Trailer, BadInputIsRefusedBeforeTheRunNamingTheFileAndTheKey) {
  {  // the hitch behind the axle: off the trailer's drawbar
    const fs::path dir = write_scenario("bad_hitch", "", kBraked, 1);
    std::ofstream(dir / "scenario.yaml", std::ios::app) << trailer_keys(write_trailer(dir, 0, "[-0.4, 0, -0.12]"));
    EXPECT_EQ(run(dir), 1);
    const std::string log = log_of(dir);
    EXPECT_NE(log.find("test_trailer_chassis.yaml"), std::string::npos) << log;
    EXPECT_NE(log.find("Front Connector Location"), std::string::npos) << log;
    EXPECT_NE(log.find("not ahead of axle 0 (\"Suspension Location\" x = 0 m): a trailer's hitch must lie on its "
                       "chassis ahead of its axles [Trailer WheeledTrailer]\n"), std::string::npos) << log;
    EXPECT_EQ(log.find("simulated"), std::string::npos) << log;
  }
  {  // a tire file as the trailer
    const fs::path dir = write_scenario("bad_type", "Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n"
                                        "Trailer Input File: vehicles/ultra_tow/UT_TMeasyTire.yaml\n"
                                        "Trailer Tire Input File: vehicles/ultra_tow/UT_TMeasyTire.yaml\n", kBraked, 1);
    EXPECT_EQ(run(dir), 1);
    const std::string log = log_of(dir);
    EXPECT_NE(log.find("scenario.yaml:"), std::string::npos) << log;
    EXPECT_NE(log.find("\"Trailer Input File\" names vehicles/ultra_tow/UT_TMeasyTire.yaml"), std::string::npos)
        << log;
    EXPECT_NE(log.find("expected \"Trailer\""), std::string::npos) << log;
  }
  {  // no trailer tires
    const fs::path dir = write_scenario("no_trailer_tires", "Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n"
                                        "Trailer Input File: vehicles/ultra_tow/UT_Trailer.yaml\n", kBraked, 1);
    EXPECT_EQ(run(dir), 1);
    const std::string log = log_of(dir);
    EXPECT_NE(log.find("scenario.yaml:"), std::string::npos) << log;
    EXPECT_NE(log.find("\"Trailer Tire Input File\" is missing"), std::string::npos) << log;
  }
}

// The first row (t = 0) has the wheels spinning at the initial speed over
// their tire's unloaded radius (the run's initial condition), so it shows
// which tire file each axle got: the rear axle's spin over the front's is the
// front tire's radius over the rear's.  (On the HMMWV without its driveline,
// whose constraints would tie the spins to shafts at rest; the axle shafts,
// at rest too, still take the same share of each wheel's spin, so the check
// is on the ratio.)
TEST(PerAxleTires, EachAxleGetsItsOwnTireFile) {
  // a second TMeasy file with a larger radius for the rear axle
  std::string big = test::slurp(kConfigs / "vehicles/hmmwv/HMMWV_TMeasyTire.yaml");
  const std::string r0 = "Unloaded Radius [m]: 0.4699";
  ASSERT_NE(big.find(r0), std::string::npos);
  big.replace(big.find(r0), r0.size(), "Unloaded Radius [m]: 0.55");
  const fs::path tires = fs::path(test_support::process_temp_dir()) / "per_axle_big_tire.yaml";
  std::ofstream(tires) << big;
  std::string vehicle = test::slurp(kConfigs / "vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml");
  const auto at_driveline = vehicle.find("Driveline:");
  ASSERT_NE(at_driveline, std::string::npos);
  vehicle.erase(at_driveline);
  const fs::path no_driveline = fs::path(test_support::process_temp_dir()) / "per_axle_hmmwv_no_driveline.yaml";
  std::ofstream(no_driveline) << vehicle;
  const std::string keys = "Initial Forward Speed [m/s]: 5\n";
  auto spins = [&](const std::string& name, const std::string& tire_keys) {
    const fs::path dir = write_scenario(name, keys + tire_keys, "0 0 0 0\n1 0 0 0\n", 0.004, 500, false);
    std::string text = test::slurp(dir / "scenario.yaml");
    const std::string from = "vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml";
    text.replace(text.find(from), from.size(), no_driveline.string());
    std::ofstream(dir / "scenario.yaml") << text;
    test::Csv c;
    EXPECT_EQ(run(dir, &c), 0) << log_of(dir);
    std::map<std::string, double> s;
    if (c.rows.empty()) return s;
    for (const char* w : {"0L", "0R", "1L", "1R"}) s[w] = c.rows.front()[c.column(std::string("spin_") + w)];
    return s;
  };
  for (const auto& s : {spins("front_rear", "Front Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n"
                                            "Rear Tire Input File: " + tires.string() + "\n"),
                        spins("axle_list", "Axle Tire Input Files: [vehicles/hmmwv/HMMWV_TMeasyTire.yaml, " +
                                           tires.string() + "]\n")}) {
    ASSERT_EQ(s.size(), 4u);
    EXPECT_GT(s.at("0L"), 0.8 * 5 / 0.4699);
    EXPECT_NEAR(s.at("0L"), s.at("0R"), 1e-9);
    EXPECT_NEAR(s.at("1L"), s.at("1R"), 1e-9);
    EXPECT_NEAR(s.at("1L") / s.at("0L"), 0.4699 / 0.55, 1e-6);
  }
  {  // only the rear given: the front takes "Tire Input File"
    const auto s = spins("rear_only", "Tire Input File: " + tires.string() +
                                          "\nRear Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n");
    ASSERT_EQ(s.size(), 4u);
    EXPECT_NEAR(s.at("1R") / s.at("0L"), 0.55 / 0.4699, 1e-6);
  }
  {  // one file for two axles
    const fs::path dir = write_scenario("axle_list_short", "Axle Tire Input Files: [vehicles/hmmwv/HMMWV_TMeasyTire.yaml]\n",
                                        kBraked, 0.004);
    EXPECT_EQ(run(dir), 1);
    const std::string log = log_of(dir);
    EXPECT_NE(log.find("scenario.yaml:"), std::string::npos) << log;
    EXPECT_NE(log.find("/Axle Tire Input Files"), std::string::npos) << log;
    EXPECT_NE(log.find("the vehicle has 2 axle(s), got 1 file(s)"), std::string::npos) << log;
  }
  {  // a rear tire and nothing for the front
    const fs::path dir = write_scenario("no_front", "Rear Tire Input File: vehicles/hmmwv/HMMWV_TMeasyTire.yaml\n",
                                        kBraked, 0.004);
    EXPECT_EQ(run(dir), 1);
    EXPECT_NE(log_of(dir).find("axle 0 has no tire"), std::string::npos) << log_of(dir);
  }
}

}  // namespace
