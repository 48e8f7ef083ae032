// Issue 16: vehicle bundles (apps/motive/vehicle_bundle.h) and the validate
// listing of fitting files (validate_listing.h).  References: the corpus's
// wrapper files as they are (which files each names and which of them the
// corpus lacks, read by hand); a bundle runs exactly as the files it names
// set in the scenario (bitwise equal CSV); the listing against the folder's
// files by hand, in the documented order.
#include "apps/corpus_drive_run.h"
#include "support/chrono_data.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace test;

namespace {

class Bundle : public ::testing::Test {
 protected:
  void SetUp() override {
    corpus_ = motive_test::chrono_data_dir();
    if (!fs::is_directory(corpus_ / "audi")) GTEST_SKIP() << "no Chrono vehicle data at " << corpus_;
    dir_ = fs::temp_directory_path() / ("motive-bundle-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  std::string roots() const {
    return " --data-root " + corpus_.string() + " --data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string();
  }
  // straight_line.yaml with `kv`; the exit code, the log in `log`
  int run(const std::vector<std::pair<std::string, std::string>>& kv, const std::string& out, std::string& log) {
    const int rc =
        run_scenario(fs::path(MOTIVE_SOURCE_DIR) / "configs/scenarios/straight_line.yaml", dir_, out, roots() + sets(kv));
    log = slurp(dir_ / (out + ".log"));
    return rc;
  }
  int validate(const std::string& file, std::string& out, std::string& err) {
    const std::string cmd = std::string(MOTIVE_CLI) + " validate " + file + " --data-root " + corpus_.string() +
                            " > " + (dir_ / "v.out").string() + " 2> " + (dir_ / "v.err").string();
    const int status = std::system(cmd.c_str());
    out = slurp(dir_ / "v.out");
    err = slurp(dir_ / "v.err");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path corpus_, dir_;
};

}  // namespace

// Every wrapper of the corpus names a powertrain file the corpus lacks (the
// combined powertrains of Chrono < 8), four also a vehicle file it lacks:
// exit 1 with the key, its place and the missing name, and nothing else.
TEST_F(Bundle, CorpusWrappersKeepTheirMissingFileErrors) {
  struct Wrapper {
    const char* file;
    const char* missing;  // as each file names it, by hand
    const char* where;    // file:line:col of its "Input File" value
  };
  const Wrapper wrappers[] = {
      {"sedan/Sedan.json", "sedan/powertrain/Sedan_SimpleMapPowertrain.json", "sedan/Sedan.json:15:19 /Powertrain/Input File"},
      {"citybus/CityBus.json", "citybus/powertrain/CityBus_SimpleMapPowertrain.json",
       "citybus/CityBus.json:15:19 /Powertrain/Input File"},
      {"truck/json/truck.json", "truck/truck_Vehicle.json", "truck/json/truck.json:7:19 /Vehicle/Input File"},
      {"truck/json/truck.json", "truck/json/truck_SimpleCVTPowertrain.json",
       "truck/json/truck.json:15:19 /Powertrain/Input File"},
      {"audi/json/audi.json", "audi/audi_Vehicle.json", "audi/json/audi.json:7:19 /Vehicle/Input File"},
      {"Nissan_Patrol/json/suv.json", "Nissan_Patrol/suv_Vehicle.json",
       "Nissan_Patrol/json/suv.json:7:19 /Vehicle/Input File"},
      {"VW_microbus/json/van.json", "VW_microbus/json/van_SimpleMapPowertrain.json",
       "VW_microbus/json/van.json:15:19 /Powertrain/Input File"},
  };
  for (const Wrapper& w : wrappers) {
    SCOPED_TRACE(w.file);
    ASSERT_FALSE(fs::exists(corpus_ / w.missing));
    std::string log;
    EXPECT_EQ(run({{"Vehicle Input File", w.file}, {"Duration [s]", "0.1"}}, "w.csv", log), 1);
    EXPECT_NE(log.find(std::string(w.where) + ": cannot find \"" + w.missing + "\""), std::string::npos) << log;
    EXPECT_EQ(log.find("not supported"), std::string::npos) << log;
    std::string out, err;
    EXPECT_EQ(validate(w.file, out, err), 1);
    EXPECT_NE(err.find(std::string(w.where) + ": cannot find \"" + w.missing + "\""), std::string::npos) << err;
  }
}

// A complete bundle (the Audi's files, Chrono 9's two-file powertrain) runs
// bitwise as the same files set in the scenario, replacing the scenario's
// own tire, engine and transmission with a warning naming the bundle.
TEST_F(Bundle, RunsExactlyAsTheFilesItNames) {
  std::ofstream(dir_ / "audi_bundle.json") << R"({
    "Name": "Audi bundle", "Type": "Vehicle", "Template": "WheeledVehicle",
    "Vehicle": {"Input File": "audi/json/audi_Vehicle.json"},
    "Powertrain": {"Engine Input File": "audi/json/audi_EngineSimpleMap.json",
                   "Transmission Input File": "audi/json/audi_AutomaticTransmissionSimpleMap.json"},
    "Tire": {"Input File": "audi/json/audi_TMeasyTire.json"}
  })";
  const std::vector<std::pair<std::string, std::string>> common{
      {"Duration [s]", "4"}, {"Initial Location [m]", "[-480, 0, 0.2]"}};
  auto bundle = common;
  bundle.emplace_back("Vehicle Input File", (dir_ / "audi_bundle.json").string());
  auto files = common;
  files.emplace_back("Vehicle Input File", "audi/json/audi_Vehicle.json");
  files.emplace_back("Tire Input File", "audi/json/audi_TMeasyTire.json");
  files.emplace_back("Engine Input File", "audi/json/audi_EngineSimpleMap.json");
  files.emplace_back("Transmission Input File", "audi/json/audi_AutomaticTransmissionSimpleMap.json");
  std::string log_b, log_f;
  ASSERT_EQ(run(bundle, "bundle.csv", log_b), 0) << log_b;
  ASSERT_EQ(run(files, "files.csv", log_f), 0) << log_f;
  for (const char* key : {"Tire Input File", "Engine Input File", "Transmission Input File"})
    EXPECT_NE(log_b.find(std::string("\"") + key + "\" is replaced by the one the vehicle bundle"), std::string::npos)
        << log_b;
  EXPECT_EQ(slurp(dir_ / "bundle.csv"), slurp(dir_ / "files.csv"));
  // and it is the Audi that ran: it moved off on its own powertrain
  EXPECT_GT(at(read_csv(dir_ / "bundle.csv"), "forward_speed", 4.0), 0.5);
  EXPECT_EQ(moving_mass(log_b), moving_mass(log_f));
}

// A part of the wrong kind is refused at the key naming it.
TEST_F(Bundle, PartsOfTheWrongKindAreRefusedAtTheirKey) {
  std::ofstream(dir_ / "bad.json") << R"({
    "Name": "bad bundle", "Type": "Vehicle", "Template": "WheeledVehicle",
    "Vehicle": {"Input File": "audi/json/audi_Vehicle.json"},
    "Powertrain": {"Input File": "audi/json/audi_Pac02Tire.json"},
    "Tire": {"Input File": "audi/json/audi_EngineSimpleMap.json"}
  })";
  std::string log;
  EXPECT_EQ(run({{"Vehicle Input File", (dir_ / "bad.json").string()}, {"Duration [s]", "0.1"}}, "bad.csv", log), 1);
  EXPECT_NE(log.find("bad.json:4:34 /Powertrain/Input File: \"audi/json/audi_Pac02Tire.json\" is a \"Tire\" file"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("bad.json:5:28 /Tire/Input File: expected a file of \"Type\": \"Tire\", got \"Engine\""),
            std::string::npos)
      << log;
}

// The sedan's folder by hand (sedan/tire: Pac02, Rigid, TMeasy;
// sedan/powertrain: EngineShafts, EngineSimpleMap, AutomaticTransmission-
// SimpleMap, ManualTransmissionShafts), best first (validate_listing.h); through its bundle the
// same, with the bundle's tire built and its missing powertrain an error.
TEST_F(Bundle, ValidateListsTheFilesOfTheVehiclesFolderThatFitIt) {
  const std::string expected =
      "files in sedan/ that fit it, best first (a scenario names them; --set \"KEY=FILE\"):\n"
      "  Tire Input File: sedan/tire/Sedan_TMeasyTire.json (TMeasyTire)\n"
      "  Tire Input File: sedan/tire/Sedan_Pac02Tire.json (Pac02Tire)\n"
      "  Tire Input File: sedan/tire/Sedan_RigidTire.json (RigidTire)\n"
      "  Engine Input File: sedan/powertrain/Sedan_EngineShafts.json (EngineShafts)\n"
      "  Engine Input File: sedan/powertrain/Sedan_EngineSimpleMap.json (EngineSimpleMap)\n"
      "  Transmission Input File: sedan/powertrain/Sedan_AutomaticTransmissionSimpleMap.json "
      "(AutomaticTransmissionSimpleMap)\n"
      "  Transmission Input File: sedan/powertrain/Sedan_ManualTransmissionShafts.json (ManualTransmissionShafts)\n";
  std::string out, err;
  EXPECT_EQ(validate("sedan/vehicle/Sedan_Vehicle.json", out, err), 0) << err;
  EXPECT_NE(out.find(expected), std::string::npos) << out;
  EXPECT_EQ(validate("sedan/Sedan.json", out, err), 1);
  EXPECT_NE(out.find(expected), std::string::npos) << out;
  EXPECT_NE(out.find("Tire TMeasyTire 'Sedan TMeasy Tire' (sedan/tire/Sedan_TMeasyTire.json): valid"),
            std::string::npos)
      << out;
  // a vehicle whose folder has no tire: the nearest folder above that has one
  // (fmi/wheeled_vehicle_ptrain/ and fmi/handling_tire/, by hand)
  EXPECT_EQ(validate("fmi/wheeled_vehicle_ptrain/Vehicle.json", out, err), 0) << err;
  EXPECT_NE(out.find("  Tire Input File: fmi/handling_tire/TMeasyTire.json (TMeasyTire)\n"
                     "  Engine Input File: fmi/wheeled_vehicle_ptrain/EngineShafts.json (EngineShafts)\n"),
            std::string::npos)
      << out;
}
