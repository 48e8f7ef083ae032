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
//    loads while braked) equals the change of speed within 2 %;
//  - the drive's torque balance over the same 2 s, a hand calculation from
//    the files: the engine map's torque at the recorded engine speed and
//    throttle (the maps read and interpolated here), times the gear and
//    conical ratios, over the loaded radius R0 - Fz / c_z, less the change
//    of the spin momentum of the driven wheels, axles, differential box,
//    driveshaft and crankshaft (the files' inertias) and of the undriven
//    wheels, equals the tires' impulse within 1 % and the speed gained
//    times the mass within 2 %;
//  - the undriven wheels roll on the effective rolling radius
//    r_e = R0 - Fz / (3 c_z) (Rill, "Road Vehicle Dynamics" sec. 3.2.3,
//    the radius of Chrono::Vehicle's ChPac02Tire), with the slip their own
//    small spin-up force and the file's horizontal shift S_Hx ask for
//    (PAC2002 eqs. 4.E10-4.E15), within 0.2 % (the unloaded or the loaded
//    radius would be 1.3 % or 2.6 % off).
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "cli_run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <utility>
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

// The first n numbers after `key` in a JSON file.
std::vector<double> numbers_after(const fs::path& file, const std::string& key, std::size_t n) {
  const std::string text = test::slurp(file);
  const std::size_t at = text.find("\"" + key + "\"");
  std::vector<double> out;
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << file;
    return std::vector<double>(n, 0.0);
  }
  const std::regex num("-?[0-9]+(\\.[0-9]*)?([eE][-+]?[0-9]+)?");
  for (auto it = std::sregex_iterator(text.begin() + static_cast<long>(at + key.size() + 2), text.end(), num);
       it != std::sregex_iterator() && out.size() < n; ++it)
    out.push_back(std::stod(it->str()));
  if (out.size() < n) ADD_FAILURE() << "fewer than " << n << " numbers after " << key << " in " << file;
  out.resize(n, 0.0);
  return out;
}

// An engine map of the file ("Map Full Throttle": [[rpm, N m], ...]), as
// (rpm, N m) pairs, and its linear interpolation held at the end values.
using Map = std::vector<std::pair<double, double>>;
Map map_after(const fs::path& file, const std::string& key) {
  const std::string text = test::slurp(file);
  std::size_t at = text.find("\"" + key + "\"");
  Map m;
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << file;
    return m;
  }
  at = text.find('[', at);
  const std::size_t end = text.find("]]", at) == std::string::npos ? text.size() : text.find("]]", at);
  const std::string body = text.substr(at, end - at + 1);
  const std::regex pair("\\[\\s*(-?[0-9.eE+-]+)\\s*,\\s*(-?[0-9.eE+-]+)\\s*\\]");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), pair); it != std::sregex_iterator(); ++it)
    m.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return m;
}
double at_speed(const Map& m, double rpm) {
  if (m.empty()) return 0;
  if (rpm <= m.front().first) return m.front().second;
  for (std::size_t i = 1; i < m.size(); ++i)
    if (rpm <= m[i].first)
      return m[i - 1].second + (m[i].second - m[i - 1].second) * (rpm - m[i - 1].first) / (m[i].first - m[i - 1].first);
  return m.back().second;
}

// The numeric keys of a .tir file (KEY = value $ comment).
std::map<std::string, double> read_tir(const fs::path& file) {
  std::map<std::string, double> c;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos || line[0] == '$' || line[0] == '!' || line[0] == '[') continue;
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string value = line.substr(eq + 1);
    char* stop = nullptr;
    const double v = std::strtod(value.c_str(), &stop);
    if (stop != value.c_str()) c[key] = v;
  }
  return c;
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

// The static weight over g, from the normal loads in the last 0.5 s braked.
double braked_mass(const test::Csv& c) {
  const int T = c.column("t");
  double weight = 0;
  int n = 0;
  for (const auto& r : c.rows)
    if (r[T] > kThrottleAt - 0.5 && r[T] <= kThrottleAt) {
      for (const char* k : {"Fz_0L", "Fz_0R", "Fz_1L", "Fz_1R"}) weight += r[c.column(k)];
      ++n;
    }
  EXPECT_GT(n, 10);
  return n ? weight / n / 9.81 : 1;
}

TEST_F(AudiLaunch, DriveTorqueFromTheEngineMapAccountsForTheLaunch) {
  const test::Csv& c = *csv_;
  const fs::path json = kCorpus / "audi/json";
  const Map full = map_after(json / "audi_EngineSimpleMap.json", "Map Full Throttle");
  const Map zero = map_after(json / "audi_EngineSimpleMap.json", "Map Zero Throttle");
  const double max_rpm = first_number_after(json / "audi_EngineSimpleMap.json", "Maximal Engine Speed RPM");
  ASSERT_GT(full.size(), 5u);
  ASSERT_GT(zero.size(), 5u);
  const double first = first_number_after(json / "audi_AutomaticTransmissionSimpleMap.json", "Forward Gear Ratios");
  const double conical = first_number_after(json / "audi_Driveline2WD.json", "Conical Gear");
  const double G = 1 / (first * conical);
  const std::map<std::string, double> tir = read_tir(json / "audi_Pac02Tire.tir");
  const double R0 = tir.at("UNLOADED_RADIUS"), cz = tir.at("VERTICAL_STIFFNESS");
  // spin inertias: rim and tire about their axle (the files' y), the
  // suspension's axle shaft, each wheel; the driveshaft turns 1 / conical
  // times faster than the differential box and the wheels' mean; the
  // crankshaft G times (EngineSimpleMap's default 1e-3 kg m^2, docs/powertrain.md)
  const double wheel = numbers_after(json / "audi_Wheel.json", "Inertia", 2)[1] +
                       numbers_after(json / "audi_Pac02Tire.json", "Inertia", 2)[1] +
                       first_number_after(json / "audi_DoubleWishbone.json", "Axle");
  const double driveshaft = first_number_after(json / "audi_Driveline2WD.json", "Driveshaft");
  const double box = first_number_after(json / "audi_Driveline2WD.json", "Differential Box");
  const double J_driven = 2 * wheel + box + driveshaft / (conical * conical) + 1e-3 * G * G;
  const double J_free = 2 * wheel;

  const int T = c.column("t"), V = c.column("forward_speed"), RPM = c.column("engine_speed_rpm"),
            U = c.column("throttle"), G1 = c.column("gear");
  const int Fz[4] = {c.column("Fz_0L"), c.column("Fz_0R"), c.column("Fz_1L"), c.column("Fz_1R")};
  const int Fx[4] = {c.column("Fx_0L"), c.column("Fx_0R"), c.column("Fx_1L"), c.column("Fx_1R")};
  const int W[4] = {c.column("spin_0L"), c.column("spin_0R"), c.column("spin_1L"), c.column("spin_1R")};
  auto radius = [&](const std::vector<double>& r, int axle) {  // loaded, the ground force's arm
    return R0 - 0.5 * (r[Fz[2 * axle]] + r[Fz[2 * axle + 1]]) / cz;
  };
  auto spin = [&](const std::vector<double>& r, int axle) {
    return 0.5 * (std::abs(r[W[2 * axle]]) + std::abs(r[W[2 * axle + 1]]));
  };
  auto drive_force = [&](const std::vector<double>& r) {  // axle 0 is driven (audi_Vehicle.json)
    const double rpm = std::clamp(r[RPM], 0.0, max_rpm), u = r[U];
    return G * ((1 - u) * at_speed(zero, rpm) + u * at_speed(full, rpm)) / radius(r, 0);
  };
  auto tires = [&](const std::vector<double>& r) { return r[Fx[0]] + r[Fx[1]] + r[Fx[2]] + r[Fx[3]]; };

  std::size_t start = 0;
  while (start + 1 < c.rows.size() && c.rows[start + 1][T] <= kThrottleAt) ++start;
  double drive = 0, tire = 0;
  std::size_t i = start;
  for (; i + 1 < c.rows.size() && c.rows[i + 1][T] <= kThrottleAt + 2 + 1e-9; ++i) {
    const auto &a = c.rows[i], &b = c.rows[i + 1];
    ASSERT_EQ(b[G1], 1) << "t = " << b[T] << ": the balance is written for first gear";
    drive += 0.5 * (drive_force(a) + drive_force(b)) * (b[T] - a[T]);
    tire += 0.5 * (tires(a) + tires(b)) * (b[T] - a[T]);
  }
  const auto &a = c.rows[start], &b = c.rows[i];
  const double spin_up = J_driven * (spin(b, 0) - spin(a, 0)) / radius(b, 0) +
                         J_free * (spin(b, 1) - spin(a, 1)) / radius(b, 1);
  const double hand = drive - spin_up;  // N s
  const double mass = braked_mass(c), dv = b[V] - a[V];
  ASSERT_GT(dv, 0.5);
  EXPECT_NEAR(hand, tire, 0.01 * tire) << "map impulse " << drive << " N s, spin-up " << spin_up << " N s";
  EXPECT_NEAR(hand / mass, dv, 0.02 * dv) << "mass " << mass << " kg";
}

TEST_F(AudiLaunch, UndrivenWheelsRollOnTheEffectiveRollingRadius) {
  const test::Csv& c = *csv_;
  const std::map<std::string, double> p = read_tir(kCorpus / "audi/json/audi_Pac02Tire.tir");
  auto q = [&](const char* k) { return p.count(k) ? p.at(k) : (k[0] == 'L' ? 1.0 : 0.0); };
  const double R0 = q("UNLOADED_RADIUS"), cz = q("VERTICAL_STIFFNESS"), Fz0 = q("FNOMIN") * q("LFZO");
  const int T = c.column("t"), V = c.column("forward_speed");
  int n = 0;
  for (const char* side : {"1L", "1R"}) {
    const int FZ = c.column(std::string("Fz_") + side), FX = c.column(std::string("Fx_") + side),
              W = c.column(std::string("spin_") + side);
    for (const auto& r : c.rows) {
      if (r[T] < kThrottleAt + 1 || r[V] < 1) continue;
      const double Fz = r[FZ], dfz = (Fz - Fz0) / Fz0;
      // the slip of the wheel's small force, linear about the shifted origin
      const double Kx = Fz * (q("PKX1") + q("PKX2") * dfz) * std::exp(q("PKX3") * dfz) * q("LKX");
      const double kappa = r[FX] / Kx - (q("PHX1") + q("PHX2") * dfz) * q("LHX");
      const double r_e = R0 - Fz / (3 * cz);
      ASSERT_NEAR(std::abs(r[W]) * r_e / r[V], 1 + kappa, 0.002) << side << " at t = " << r[T];
      ++n;
    }
  }
  EXPECT_GT(n, 1000);
}

}  // namespace
