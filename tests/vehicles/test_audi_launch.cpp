// `motive run` on configs/scenarios/audi_half_throttle.yaml: Chrono's Audi
// (../shared/chrono-vehicle-data/audi/json: EngineSimpleMap,
// AutomaticTransmissionSimpleMap, ShaftsDriveline2WD on axle 0, Pac02
// tires), braked 2 s, then half throttle in a straight line.  Skipped
// without the corpus.  References independent of the models:
//  - in first gear, the crankshaft's speed over the driven wheels' mean spin
//    equals 1 / (first gear ratio x conical gear ratio), both read here from
//    the files, within 1 % (a simple-map gearbox and shaft driveline are
//    kinematic: any slip or reflected radius would show);
//  - Newton's second law over the first 2 s of the launch: the tires'
//    longitudinal impulse over the mass (from the static sum of normal
//    loads while braked) equals the change of speed within 2 %.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
const fs::path kCorpus = motive_test::chrono_data_dir();
constexpr double kThrottleAt = 2.0;  // s, drivers/DataDriver_HalfThrottle.txt

// The first number after `key` in a JSON file, as written.
double first_number_after(const fs::path& file, const std::string& key) {
  const std::string text = test::slurp(file);
  std::smatch m;
  const std::regex re("\"" + key + "\"[^0-9-]*(-?[0-9.]+)");
  if (!std::regex_search(text, m, re)) ADD_FAILURE() << "no " << key << " in " << file;
  return m.empty() ? 0 : std::stod(m[1]);
}

class AudiLaunch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(kCorpus / "audi/json/audi_Vehicle.json")) return;
    const fs::path dir = fs::path(test_support::process_temp_dir()) / "audi_half_throttle";
    fs::create_directories(dir);
    const int code = test::run_scenario(kConfigs / "scenarios/audi_half_throttle.yaml", dir, "out.csv",
                                        "--data-root " + kCorpus.string());
    EXPECT_EQ(code, 0) << test::slurp(dir / "out.csv.log");
    csv_ = new test::Csv(test::read_csv(dir / "out.csv"));
  }
  static void TearDownTestSuite() { delete csv_; }
  void SetUp() override {
    if (!csv_) GTEST_SKIP() << "no Chrono corpus at " << kCorpus;
  }
  static inline test::Csv* csv_ = nullptr;
};

TEST_F(AudiLaunch, FirstGearEngineToWheelSpeedIsTheProductOfTheRatios) {
  const test::Csv& c = *csv_;
  const double first = first_number_after(kCorpus / "audi/json/audi_AutomaticTransmissionSimpleMap.json",
                                          "Forward Gear Ratios");
  const double conical = first_number_after(kCorpus / "audi/json/audi_Driveline2WD.json", "Conical Gear");
  const double expected = 1 / (first * conical);
  const int T = c.column("t"), V = c.column("forward_speed"), G = c.column("gear"),
            RPM = c.column("engine_speed_rpm"), L = c.column("spin_0L"), R = c.column("spin_0R");
  int n = 0;
  for (const auto& r : c.rows) {
    if (r[T] < kThrottleAt || r[G] != 1 || r[V] < 1) continue;  // steady first-gear driving
    const double engine = r[RPM] * M_PI / 30, wheels = 0.5 * (std::abs(r[L]) + std::abs(r[R]));
    ASSERT_NEAR(engine / wheels, expected, 0.01 * expected) << "t = " << r[T];
    ++n;
  }
  EXPECT_GT(n, 100);
}

TEST_F(AudiLaunch, MomentumBalanceOverTheFirstTwoSeconds) {
  const test::Csv& c = *csv_;
  const int T = c.column("t"), V = c.column("forward_speed");
  std::vector<int> fz, fx;
  for (std::size_t k = 0; k < c.names.size(); ++k) {
    if (c.names[k].rfind("Fz_", 0) == 0) fz.push_back(static_cast<int>(k));
    if (c.names[k].rfind("Fx_", 0) == 0) fx.push_back(static_cast<int>(k));
  }
  ASSERT_EQ(fx.size(), 4u);
  auto sum = [](const std::vector<double>& r, const std::vector<int>& cols) {
    double s = 0;
    for (int k : cols) s += r[k];
    return s;
  };
  double weight = 0;
  int n = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    const double t = c.rows[i][T];
    if (t > kThrottleAt - 0.5 && t <= kThrottleAt) weight += sum(c.rows[i], fz), ++n;
    if (t <= kThrottleAt) start = i;
  }
  ASSERT_GT(n, 10);
  const double mass = weight / n / 9.81;
  double impulse = 0;
  std::size_t i = start;
  for (; i + 1 < c.rows.size() && c.rows[i + 1][T] <= kThrottleAt + 2 + 1e-9; ++i)
    impulse += 0.5 * (sum(c.rows[i], fx) + sum(c.rows[i + 1], fx)) * (c.rows[i + 1][T] - c.rows[i][T]);
  const double dv = c.rows[i][V] - c.rows[start][V];
  ASSERT_GT(dv, 0.5);
  EXPECT_NEAR(impulse / mass, dv, 0.02 * dv) << "mass " << mass << " kg, impulse " << impulse << " N s";
}

}  // namespace
