// Issue 16: every wheeled vehicle of Chrono's corpus that validates, with the
// first tire, engine and transmission `motive validate` lists as fitting it
// from its own folder, through configs/scenarios/straight_line.yaml (braked
// 2 s, then half throttle and zero steering for 10 s), started 1 cm above
// where a first drop from 0.9 m, braked for 10 s, came to rest.  References:
// at rest (the drop's last 0.5 s; a vehicle started in its design
// configuration still rocks on its springs at 2 s, the Nissan SUV by +-11 %
// of its weight, and the 15 t city bus needs some 8 s) the ground carries the
// weight of every moving body (static equilibrium, 0.5 %); at constant
// throttle on flat ground without drag the speed rises (no loss over 5 cm/s
// in a second, 1 m/s gained from 3 to 12 s: a governed engine may level off)
// and an automatic gearbox never shifts down; with zero steering a vehicle
// symmetric about its centre plane keeps its line (0.1 m).  Where a corpus
// vehicle's own files make it fail a check (not Motive's model), the vehicle
// is listed below with the reason and its figures are printed
// (docs/corpus_drive.md).  bench/corpus_drive.sh prints the same figures as
// a table.
#include "apps/corpus_drive_run.h"
#include "support/chrono_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>

namespace fs = std::filesystem;
using namespace test;

namespace {

struct Known {
  const char* vehicle;  // corpus path
  const char* check;    // "load", "rising", "gear", "line", "run"
  const char* reason;
};

// Checks that fail for a reason of the vehicle's files.
const Known kKnown[] = {
#include "corpus_drive_known.inc"
};

const Known* known(const std::string& vehicle, const std::string& check) {
  for (const Known& k : kKnown)
    if (vehicle == k.vehicle && check == k.check) return &k;
  return nullptr;
}

std::vector<std::string> wheeled_vehicles(const fs::path& corpus) {
  std::vector<std::string> out;
  const std::regex wheeled("\"Template\"\\s*:\\s*\"WheeledVehicle\"");
  for (const auto& e : fs::recursive_directory_iterator(corpus))
    if (e.is_regular_file() && e.path().extension() == ".json" && std::regex_search(slurp(e.path()), wheeled))
      out.push_back(e.path().lexically_relative(corpus).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(CorpusDrive, EveryValidatingWheeledVehicleSettlesAndDrivesStraight) {
  const fs::path corpus = motive_test::chrono_data_dir();
  if (!fs::is_directory(corpus / "hmmwv")) GTEST_SKIP() << "no Chrono vehicle data at " << corpus;
  const fs::path dir = fs::temp_directory_path() / ("motive-corpus-drive-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path scenario = fs::path(MOTIVE_SOURCE_DIR) / "configs/scenarios/straight_line.yaml";
  const std::string roots =
      " --data-root " + corpus.string() + " --data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string();
  int validated = 0, driven = 0, refused = 0;
  for (const std::string& v : wheeled_vehicles(corpus)) {
    SCOPED_TRACE(v);
    // validate: refused ones are the corpus's missing files and dual wheels
    const std::string cmd = std::string(MOTIVE_CLI) + " validate " + v + " --data-root " + corpus.string() + " > " +
                            (dir / "v.txt").string() + " 2> " + (dir / "v.err").string();
    if (std::system(cmd.c_str()) != 0) {
      const std::string err = slurp(dir / "v.err");
      std::cout << "[ refused  ] " << v << ": " << err.substr(0, err.find('\n')).substr(0, 200) << "\n";
      EXPECT_TRUE(err.find("cannot find") != std::string::npos || err.find("dual wheels") != std::string::npos)
          << "refused for another reason: " << err;
      ++refused;
      continue;
    }
    ++validated;
    const std::string listing = slurp(dir / "v.txt");
    std::vector<std::pair<std::string, std::string>> kv{{"Vehicle Input File", v}};
    for (const char* key : {"Tire Input File", "Engine Input File", "Transmission Input File"}) {
      const std::string f = first_listed(listing, key);
      ASSERT_FALSE(f.empty()) << "no " << key << " listed:\n" << listing;
      kv.emplace_back(key, f);
    }
    // where a first drop from 0.9 m, braked, comes to rest in 10 s
    auto drop = kv;
    drop.emplace_back("Duration [s]", "10");
    drop.emplace_back("Initial Location [m]", "[-480, 0, 0.9]");
    drop.emplace_back("Driver Input File", "drivers/DataDriver_Brake.json");
    ASSERT_EQ(run_scenario(scenario, dir, "drop.csv", roots + sets(drop)), 0) << slurp(dir / "drop.csv.log");
    const Csv rest = read_csv(dir / "drop.csv");
    const double z_rest = rest.rows.back()[3];
    kv.emplace_back("Initial Location [m]", "[-480, 0, " + std::to_string(z_rest + 0.01) + "]");
    if (run_scenario(scenario, dir, "run.csv", roots + sets(kv) + " --threads 1") != 0) {
      const std::string log = slurp(dir / "run.csv.log");
      if (const Known* k = known(v, "run"))
        std::cout << "[ known    ] " << v << " run fails: " << k->reason << "\n";
      else
        ADD_FAILURE() << "the run failed: " << log;
      continue;
    }
    const Csv csv = read_csv(dir / "run.csv");
    const double mass = moving_mass(slurp(dir / "run.csv.log"));
    ASSERT_GT(mass, 0);
    ++driven;

    // at rest, braked: the mean ground load over the drop's last 0.5 s
    const int t = csv.column("t"), y = csv.column("y"), gear = csv.column("gear");
    std::vector<int> fz;
    for (std::size_t c = 0; c < rest.names.size(); ++c)
      if (rest.names[c].rfind("Fz_", 0) == 0) fz.push_back(static_cast<int>(c));
    double load = 0;
    int n = 0;
    const int rest_t = rest.column("t");
    for (const auto& row : rest.rows)
      if (row[rest_t] >= 9.5 - 1e-6) {
        for (int c : fz) load += row[c];
        ++n;
      }
    const double load_error = load / n / (mass * 9.81) - 1;
    // driving: the speed each second from 3 s, downshifts, drift from the line
    const double y_start = at(csv, "y", 2.0);
    double drift = 0, previous_gear = at(csv, "gear", 2.0), rising = 1e9;
    int downshifts = 0;
    for (const auto& row : csv.rows) {
      if (row[t] <= 2.0) continue;
      drift = std::max(drift, std::abs(row[y] - y_start));
      downshifts += row[gear] < previous_gear;
      previous_gear = row[gear];
    }
    // each second from 3 s on: no loss of more than 5 cm/s (a shift), and
    // at least 1 m/s gained by the end (a governed engine may level off)
    for (double s = 4; s <= 12 + 1e-9; s += 1)
      rising = std::min(rising, at(csv, "forward_speed", s) - at(csv, "forward_speed", s - 1));
    const double gain = at(csv, "forward_speed", 12) - at(csv, "forward_speed", 3);
    std::printf("[ driven   ] %s: %.0f kg, loads/weight - 1 = %+.4f, v(5 s) %.2f, v(10 s) %.2f m/s, "
                "least gain a second %.3f m/s, %.2f m/s from 3 to 12 s, %d downshifts, drift %.3f m\n",
                v.c_str(), mass, load_error, at(csv, "forward_speed", 7), at(csv, "forward_speed", 12), rising,
                gain, downshifts, drift);
    auto check = [&](const char* name, bool ok, const std::string& what) {
      if (const Known* k = known(v, name)) {
        std::cout << "[ known    ] " << v << " " << name << (ok ? " now passes" : " fails") << ": " << k->reason
                  << "\n";
        return;
      }
      EXPECT_TRUE(ok) << name << ": " << what;
    };
    check("load", std::abs(load_error) < 0.005, "ground loads " + std::to_string(load_error) + " off the weight");
    check("rising", rising > -0.05 && gain > 1,
          "the speed fell or stalled (least gain " + std::to_string(rising) + " m/s in 1 s, " + std::to_string(gain) +
              " m/s from 3 to 12 s)");
    check("gear", downshifts == 0, std::to_string(downshifts) + " downshifts at constant throttle");
    check("line", drift <= 0.1, "drifted " + std::to_string(drift) + " m from its line");
  }
  std::cout << validated << " validated, " << driven << " driven, " << refused << " refused\n";
  // 42 of the corpus's 48 wheeled vehicle files validate (the others lack a
  // file or have dual wheels, checked above); every one builds and runs
  EXPECT_GE(validated, 42);
  std::error_code ec;
  fs::remove_all(dir, ec);
}
