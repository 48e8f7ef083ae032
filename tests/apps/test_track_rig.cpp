// `motive track-rig` against references that do not come from the rig: the
// whole rig's static balance (posts plus the chassis support carry the
// weight summed by hand from the M113 files), a road wheel following its
// post, the arm angle from the wheel centre's travel and the file's arm
// hardpoints, the torsion spring's torque from the file's law at that
// angle, the idler's tensioner force from the file's spring law at the
// carrier's travel, and refused input naming file and key.
//
// The rig runs Motive's M113 left track (configs/vehicles/m113) copied into
// the test's folder with its pads' and wheels' "Young Modulus" raised from
// 1e7 Pa to 1e10 Pa: with Chrono's soft pads the contact under a loaded
// road wheel gives by several centimetres (3.4 cm at 26 kN, measured), which
// would hide the geometry the checks test; the balance and the spring laws
// hold with either.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "vehicles/cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr double kG = 9.81;
constexpr int kStations = 5;

const fs::path kM113 = fs::path(MOTIVE_SOURCE_DIR) / "configs" / "vehicles" / "m113";

// The M113 files, copied under `dir`/vehicles/m113 with stiff contact.
void copy_stiff_m113(const fs::path& dir) {
  const fs::path to = dir / "vehicles" / "m113";
  fs::create_directories(to);
  const std::regex soft("Young Modulus: 10000000\\.0\\b");
  for (const auto& e : fs::directory_iterator(kM113)) {
    const std::string text = test::slurp(e.path());
    std::ofstream(to / e.path().filename()) << std::regex_replace(text, soft, "Young Modulus: 1.0e10");
  }
}

struct RigRun {
  fs::path dir;
  test::Csv csv;
  int code = -1;
  std::string log;
};

RigRun run_rig(const std::string& name, const std::string& config) {
  RigRun r;
  r.dir = fs::path(test_support::process_temp_dir()) / ("track_rig_" + name);
  fs::create_directories(r.dir);
  copy_stiff_m113(r.dir);
  std::ofstream(r.dir / "rig.yaml") << config;
  r.code = test::run_command("track-rig", r.dir / "rig.yaml", r.dir, "rig.csv",
                             "--data-root " + r.dir.string() + " --report " + (r.dir / "rig.html").string());
  r.log = test::slurp(r.dir / "rig.csv.log");
  if (r.code == 0) r.csv = test::read_csv(r.dir / "rig.csv");
  return r;
}

// Settled, then post 2 through -4, 0, +4 cm, then all posts through the same.
const char* kM113Rig = R"(Name: M113 left track, stiff pads
Track Assembly Input File: vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml
Post Travel [m]: 0.04
Posts: [2]
Step [s]: 1.0e-3
Sweeps:
  Points: 3
)";

double at(const test::Csv& c, const std::vector<double>& row, const std::string& name) { return row[c.column(name)]; }
std::string ch(const char* pattern, int k) {
  std::string s = pattern;
  const auto p = s.find("%d");
  return s.substr(0, p) + std::to_string(k) + s.substr(p + 2);
}

// The hand sums of configs/vehicles/m113: 63 shoes of 18.02 kg
// (M113_TrackShoeSinglePin), five stations of a 75.26 kg arm
// (M113_TranslationalDamperSuspension_Left) and a 35.56 kg road wheel
// (M113_DoubleRoadWheel_Left), the 27.68 kg sprocket gear, the idler's
// 10 kg carrier and 25.76 kg wheel; plus the rig's chassis (1000 kg by
// default) and posts (10 kg each, carried by their actuators, not in the
// balance of the posts' contact forces).
constexpr double kTrackMass = 63 * 18.02 + 5 * (75.26 + 35.56) + 27.68 + 10 + 25.76;  // kg
constexpr double kChassisMass = 1000;                                                // kg

// The arm of M113_TranslationalDamperSuspension_Left: Location Chassis
// [0.288, -0.12, 0.134] and Location Wheel [0, -0.12, 0]: the wheel centre
// 0.288 m behind and 0.134 m below the pivot.  Torsional Spring: Free Angle
// 0, Spring Constant 25000 N m/rad, Preload -10000 N m.
constexpr double kArmDx = -0.288, kArmDz = -0.134;
constexpr double kSpringK = 25000, kSpringPreload = -10000;
// M113_DoubleIdler_Left's tensioner: its ends 0.5 m apart along x at
// assembly (Location Carrier [0, -0.2, 0], Location Chassis [0.5, -0.2, 0]),
// Free Length 0.75 m, Spring Coefficient 1e6 N/m, Preload 20000 N.
constexpr double kTensionerLength0 = 0.5, kTensionerFree = 0.75, kTensionerK = 1e6, kTensionerPreload = 20000;

// One run (ctest runs each TEST in its own process, and the rig takes a
// minute): every check of the M113 at rest on its posts.
TEST(TrackRig, M113OnPosts) {
  const RigRun r = run_rig("m113", kM113Rig);
  ASSERT_EQ(r.code, 0) << r.log;
  // settled, 3 points of post 2, 3 of all posts
  ASSERT_EQ(r.csv.rows.size(), 7u);
  EXPECT_TRUE(fs::exists(r.dir / "rig.html"));
  EXPECT_NE(r.log.find("moving mass on the chassis [kg]: 1752.80"), std::string::npos) << r.log;
  // the posts' top under the bottom run: the stations' Location z -0.215 m
  // (M113_TrackAssemblySinglePin_Left), the road wheel's Radius 0.305 m, a
  // shoe's Height 0.06 m (its pins half of it out from the wheel, its pad's
  // face the other half)
  EXPECT_NE(r.log.find("chassis frame above the posts' top [m]: 0.5800"), std::string::npos) << r.log;
  const test::Csv& c = r.csv;

  // Newton's second law over the chassis and the assembly: the posts'
  // contact forces and the chassis lock's vertical force carry the weight
  // summed from the files plus the rate of the vertical momentum (the
  // upper run, with no return rollers, still swings on its sag; 0.5 %).
  const double weight = (kTrackMass + kChassisMass) * kG;
  for (const auto& row : c.rows) {
    const double carried = at(c, row, "post_force_total [N]") + at(c, row, "chassis_support [N]");
    EXPECT_NEAR(carried - at(c, row, "momentum_rate_z [N]"), weight, 0.005 * weight)
        << "balance, sweep " << row[0] << " point " << row[2];
  }

  // A road wheel on its post rises with it: the travel from the settled
  // row equals the post's displacement while the track lies flat on the
  // post under it, two shoes or more in both rows (geometry; the stiff
  // pads' give changes by well under 1 mm).  On one shoe the wheel rides
  // that shoe's tilt (the end stations, where the track leaves towards the
  // sprocket and the idler).
  const auto& settled = c.rows[0];
  int followed = 0;
  for (const auto& row : c.rows)
    for (int k = 0; k < kStations; ++k) {
      if (at(c, row, ch("shoes_on_post_%d", k)) < 2 || at(c, settled, ch("shoes_on_post_%d", k)) < 2) continue;
      const double post = at(c, row, ch("post_displacement_%d [m]", k));
      const double travel = at(c, row, ch("wheel_travel_%d [m]", k)) - at(c, settled, ch("wheel_travel_%d [m]", k));
      EXPECT_NEAR(travel, post, 1e-3) << "wheel on post " << k << ", sweep " << row[0] << " point " << row[2];
      ++followed;
    }
  EXPECT_GE(followed, 6);

  // The arm turns about its pivot: from the wheel centre's height change
  // and the file's hardpoints, theta = asin((dz0 + travel) / L) -
  // asin(dz0 / L) (the wheel trailing the pivot; positive lifting it).
  const double L = std::hypot(kArmDx, kArmDz);
  for (const auto& row : c.rows)
    for (int k = 0; k < kStations; ++k) {
      const double travel = at(c, row, ch("wheel_travel_%d [m]", k));
      const double hand = std::asin((kArmDz + travel) / L) - std::asin(kArmDz / L);
      EXPECT_NEAR(at(c, row, ch("arm_angle_%d [deg]", k)) * kDeg, hand, 1e-3) << "arm angle, station " << k;
    }

  // The torsion spring's law from the file, T = Preload - k (angle - Free
  // Angle), at the measured angle (at rest its damping adds nothing; 1 %).
  for (const auto& row : c.rows)
    for (int k = 0; k < kStations; ++k) {
      const double angle = at(c, row, ch("arm_angle_%d [deg]", k)) * kDeg;
      const double hand = kSpringPreload - kSpringK * angle;
      EXPECT_NEAR(at(c, row, ch("spring_torque_%d [N m]", k)), hand, 0.01 * std::abs(hand)) << "spring, station " << k;
    }

  // The tensioner's law from the file, F = Preload - k (l - Free Length),
  // at the length the carrier's slide leaves (the carrier moving forward,
  // +x, shortens it; 1 %).
  for (const auto& row : c.rows) {
    const double length = kTensionerLength0 - at(c, row, "idler_travel [m]");
    EXPECT_NEAR(at(c, row, "tensioner_length [m]"), length, 1e-6);
    const double hand = kTensionerPreload - kTensionerK * (length - kTensionerFree);
    EXPECT_NEAR(at(c, row, "idler_tension [N]"), hand, 0.01 * std::abs(hand)) << "idler, sweep " << row[0];
  }
}

// Chrono's own M113 track assembly file, as ChTrackTestRig takes it: it
// loads through the registry with the parts the files give (the same
// masses as Motive's copy), and the rig turns its sprocket at the speed it
// is given, forward (the axle shaft's sign, subsystem.h, against the
// gear's spin about +y relative to the chassis).
TEST(TrackRig, ChronoTrackAssemblyFileLoads) {
  const fs::path corpus = motive_test::chrono_data_dir();
  if (!fs::exists(corpus / "M113" / "track_assembly")) GTEST_SKIP() << "no Chrono vehicle data at " << corpus;
  RigRun r;
  r.dir = fs::path(test_support::process_temp_dir()) / "track_rig_corpus";
  fs::create_directories(r.dir);
  std::ofstream(r.dir / "rig.yaml") << R"(Name: Chrono's M113 left track
Track Assembly Input File: M113/track_assembly/M113_TrackAssemblySinglePin_Left.json
Post Travel [m]: 0.03
Step [s]: 1.0e-3
Sprocket Speed [rad/s]: 1.0
Sweeps:
  Points: 2
  Settle Time [s]: 0.3
  Move Time [s]: 0.1
  Hold Time [s]: 0.1
  Single Posts: false
)";
  r.code = test::run_command("track-rig", r.dir / "rig.yaml", r.dir, "rig.csv", "--data-root " + corpus.string());
  r.log = test::slurp(r.dir / "rig.csv.log");
  ASSERT_EQ(r.code, 0) << r.log;
  EXPECT_NE(r.log.find("moving mass on the chassis [kg]: 1752.80"), std::string::npos) << r.log;
  r.csv = test::read_csv(r.dir / "rig.csv");
  ASSERT_EQ(r.csv.rows.size(), 3u);
  for (const auto& row : r.csv.rows) EXPECT_NEAR(at(r.csv, row, "sprocket_speed [rad/s]"), 1.0, 1e-6);
}

// ---- refused input ----------------------------------------------------------

TEST(TrackRig, MissingTrackFileIsRefused) {
  const RigRun r = run_rig("missing", "Track Assembly Input File: vehicles/m113/NoSuchTrack.yaml\n");
  EXPECT_EQ(r.code, 1) << r.log;
  EXPECT_NE(r.log.find("NoSuchTrack.yaml"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("rig.yaml:1:"), std::string::npos) << r.log;
}

TEST(TrackRig, PostIndexOutOfRangeIsRefused) {
  const RigRun r = run_rig("post_index", std::string("Track Assembly Input File: "
                                                     "vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml\n"
                                                     "Posts: [1, 7]\n"));
  EXPECT_EQ(r.code, 1) << r.log;
  EXPECT_NE(r.log.find("rig.yaml:2:"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("\"Posts\": expected a station index from 0 to 4"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("got 7"), std::string::npos) << r.log;
}

// The arm (0.318 m, its wheel 0.134 m below the pivot) reaches 0.184 m down.
TEST(TrackRig, TravelBeyondTheArmIsRefused) {
  const RigRun r = run_rig("travel", std::string("Track Assembly Input File: "
                                                 "vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml\n"
                                                 "Post Travel [m]: 0.2\n"));
  EXPECT_EQ(r.code, 1) << r.log;
  EXPECT_NE(r.log.find("rig.yaml:2:"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("\"Post Travel [m]\": expected less than the arm of station 0 allows"), std::string::npos)
      << r.log;
  EXPECT_NE(r.log.find("M113_TranslationalDamperSuspension_Left.yaml"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("0.1836 m down"), std::string::npos) << r.log;
}

}  // namespace
