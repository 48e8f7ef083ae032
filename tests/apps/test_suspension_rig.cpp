// `motive suspension-rig` against references that do not come from the
// rig: the spring force at design from the file's points and curve by hand,
// the static post load from the virtual-work balance with that spring
// force, the HMMWV's steering axis from its ball joints, a solid axle's
// camber equal to its roll, mirror symmetry, the UAZ's RotaryArm full lock
// from the arm, draglink, kingpin and toe-bar geometry solved by hand, and
// refused input naming file and key.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "vehicles/cli_run.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
using V3 = Eigen::Vector3d;

const fs::path kCorpus = motive_test::chrono_data_dir();

#define REQUIRE_CORPUS()                                                         \
  if (!fs::exists(kCorpus / "hmmwv")) GTEST_SKIP() << "no Chrono vehicle data at " << kCorpus

struct RigRun {
  fs::path dir;
  test::Csv csv;
  int code = -1;
  std::string log;
};

// `config` written as NAME/rig.yaml (or `file_name`), run over the corpus.
RigRun run_rig(const std::string& name, const std::string& config, const std::string& file_name = "rig.yaml",
            const std::string& data_root = kCorpus.string()) {
  RigRun r;
  r.dir = fs::path(test_support::process_temp_dir()) / ("suspension_rig_" + name);
  fs::create_directories(r.dir);
  std::ofstream(r.dir / file_name) << config;
  r.code = test::run_command("suspension-rig", r.dir / file_name, r.dir, "rig.csv",
                             "--data-root " + data_root + " --report " + (r.dir / "rig.html").string());
  r.log = test::slurp(r.dir / "rig.csv.log");
  if (r.code == 0) r.csv = test::read_csv(r.dir / "rig.csv");
  return r;
}

// The row of `sweep`, `point` and `axle`.
const std::vector<double>& row(const test::Csv& c, int sweep, int point, int axle = 0) {
  const int S = c.column("sweep"), P = c.column("point"), A = c.column("axle");
  for (const auto& r : c.rows)
    if (static_cast<int>(r[S]) == sweep && static_cast<int>(r[P]) == point && static_cast<int>(r[A]) == axle) return r;
  ADD_FAILURE() << "no row " << sweep << " " << point << " " << axle;
  static const std::vector<double> none(200, NAN);
  return none;
}

double at(const test::Csv& c, const std::vector<double>& r, const std::string& name) { return r[c.column(name)]; }

// The HMMWV front on the rig, gravity off, 3 points over +-1 cm: a
// central difference of the spring length at design.
const char* kHmmwvFront = R"(Name: HMMWV front, no gravity
Vehicle Input File: hmmwv/vehicle/HMMWV_Vehicle.json
Test Axle Indices: [0]
Test Steering Indices: [0]
Initial Ride Height: 0.5
Displacement Limit: 0.01
Gravity [m/s2]: 0
Sweeps:
  Points: 3
  Move Time [s]: 0.1
  Hold Time [s]: 0.1
  Roll Travel: false
  Compliance: false
)";

TEST(SuspensionRig, HmmwvFrontStaticPostLoadIsTheSpringBalanceByHand) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("hmmwv_static", kHmmwvFront);
  ASSERT_EQ(r.code, 0) << r.log;
  // HMMWV_DoubleWishboneFront.json: "Spring" from "Location Chassis" to
  // "Location Arm", "Free Length" 0.339 m, force by "Spring Curve Data"
  // (deflection m, force N), linear between its points
  const double l = (V3(0.104, 0.510, 0.197) - V3(0.097, 0.543, -0.047)).norm();
  const double x = 0.339 - l;  // compression, between the 0.08 and 0.1 m points
  ASSERT_GT(x, 0.08);
  ASSERT_LT(x, 0.1);
  const double spring = 31840.681 + (x - 0.08) / 0.02 * (52791.592 - 31840.681);
  const auto& design = row(r.csv, 0, 0);
  for (const char* s : {"L", "R"}) {
    const std::string S = s;
    EXPECT_NEAR(at(r.csv, design, "spring_length_" + S + " [m]"), l, 1e-9);
    EXPECT_NEAR(at(r.csv, design, "spring_force_" + S + " [N]"), spring, 1e-6 * spring);
    // virtual work, gravity off and the shock at rest: the post's push up
    // times the wheel's rise equals the spring force times its shortening
    const auto& down = row(r.csv, 1, 0), up = row(r.csv, 1, 2);
    const double ratio = -(at(r.csv, up, "spring_length_" + S + " [m]") - at(r.csv, down, "spring_length_" + S + " [m]")) /
                         (at(r.csv, up, "travel_" + S + " [m]") - at(r.csv, down, "travel_" + S + " [m]"));
    EXPECT_NEAR(at(r.csv, design, "post_force_" + S + " [N]"), spring * ratio, 2e-3 * spring * ratio) << S;
  }
}

TEST(SuspensionRig, HmmwvFrontSteeringAxisIsTheBallJointLine) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("hmmwv_axis", kHmmwvFront);
  ASSERT_EQ(r.code, 0) << r.log;
  // the upper and lower ball joints ("Location Upright" of the arms), left
  // side, suspension at x = 1.688965 m; the ground 0.5 m below the chassis
  // frame ("Initial Ride Height"), the contact centre below the wheel centre
  // ("Spindle" "COM", y = 0.910 m)
  const V3 upper(-0.053, 0.716, 0.215), lower(-0.036, 0.787, -0.118);
  const V3 k = (upper - lower).normalized();
  const double caster = std::atan2(-k.x(), k.z()), kpi = std::atan2(-k.y(), k.z());
  const V3 ground = lower + k * ((-0.5 - lower.z()) / k.z());
  const double scrub = 0.910 - ground.y();
  const auto& mid = row(r.csv, 3, 1);
  for (const char* s : {"L", "R"}) {
    const std::string S = s;
    EXPECT_NEAR(at(r.csv, mid, "caster_" + S + " [deg]"), caster / kDeg, 2e-3) << S;
    EXPECT_NEAR(at(r.csv, mid, "kpi_" + S + " [deg]"), kpi / kDeg, 2e-3) << S;
    EXPECT_NEAR(at(r.csv, mid, "scrub_" + S + " [m]"), scrub, 2e-5) << S;
  }
}

// With a tire radius as well as Chrono's ride height, the sweeps run about
// the ride height: the wheel centre r above the ground h below the chassis
// frame, here 0.5 - 0.47 - 0.026 = 4 mm below design (HMMWV front
// "Spindle" "COM" z = -0.026 m), where a sweep about design finds it.
TEST(SuspensionRig, RideHeightWithTireRadiusIsTheReference) {
  REQUIRE_CORPUS();
  const std::string rig = R"(
Vehicle Input File: hmmwv/vehicle/HMMWV_Vehicle.json
Test Axle Indices: [0]
Initial Ride Height: 0.5
Displacement Limit: 0.004
Sweeps:
  Points: 3
  Roll Travel: false
  Steering: false
  Compliance: false
)";
  const RigRun design = run_rig("ride_design", "Name: design" + rig);
  const RigRun ride = run_rig("ride_height", "Name: ride height\nTire Radius [m]: 0.47" + rig);
  ASSERT_EQ(design.code, 0) << design.log;
  ASSERT_EQ(ride.code, 0) << ride.log;
  const double below = at(design.csv, row(design.csv, 1, 0), "post_force_L [N]");
  EXPECT_NEAR(at(ride.csv, row(ride.csv, 0, 0), "post_force_L [N]"), below, 1e-6 * std::fabs(below));
  EXPECT_NEAR(at(ride.csv, row(ride.csv, 0, 0), "camber_L [deg]"), at(design.csv, row(design.csv, 1, 0), "camber_L [deg]"),
              1e-8);
}

// Roll stiffness from parallel travel by hand: in opposite travel +-u each
// wheel's load changes by its wheel rate k times u, and its lateral
// position by s u (s = dy/dz from parallel travel), so the posts' moment
// about x changes by (k t + 2 F0 s) u for the roll 2 u / t: K = k t^2 / 2 +
// F0 s t (t the track, F0 the static load; the HMMWV front has no
// anti-roll bar).
TEST(SuspensionRig, RollStiffnessIsTheWheelRateAcrossTheTrack) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("hmmwv_roll", R"(Name: HMMWV front roll
Vehicle Input File: hmmwv/vehicle/HMMWV_Vehicle.json
Test Axle Indices: [0]
Initial Ride Height: 0.5
Displacement Limit: 0.002
Sweeps:
  Points: 3
  Steering: false
  Compliance: false
)");
  ASSERT_EQ(r.code, 0) << r.log;
  const auto& mid = row(r.csv, 1, 1);
  const double k = at(r.csv, mid, "wheel_rate_L [N/m]");
  const double s = (at(r.csv, row(r.csv, 1, 2), "y_L [m]") - at(r.csv, row(r.csv, 1, 0), "y_L [m]")) /
                   (at(r.csv, row(r.csv, 1, 2), "travel_L [m]") - at(r.csv, row(r.csv, 1, 0), "travel_L [m]"));
  const double f0 = at(r.csv, row(r.csv, 0, 0), "post_force_L [N]");
  const double t = 2 * 0.910;  // "Spindle" "COM" y
  const double per_rad = k * t * t / 2 + f0 * s * t;
  EXPECT_NEAR(at(r.csv, row(r.csv, 2, 1), "roll_stiffness [N m/deg]"), per_rad * kDeg, 2e-3 * per_rad * kDeg);
}

TEST(SuspensionRig, ParallelTravelIsMirrorSymmetric) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("hmmwv_mirror", R"(Name: HMMWV front and rear
Vehicle Input File: hmmwv/vehicle/HMMWV_Vehicle.json
Test Axle Indices: [0, 1]
Initial Ride Height: 0.5
Displacement Limit: 0.12
Sweeps:
  Points: 5
  Move Time [s]: 0.1
  Hold Time [s]: 0.1
  Roll Travel: false
  Compliance: false
)");
  ASSERT_EQ(r.code, 0) << r.log;
  int rows = 0;
  for (int axle : {0, 1})
    for (int p = 0; p < 5; ++p) {
      const auto& x = row(r.csv, 1, p, axle);
      EXPECT_NEAR(at(r.csv, x, "toe_L [deg]"), at(r.csv, x, "toe_R [deg]"), 1e-6 / kDeg) << axle << " " << p;
      EXPECT_NEAR(at(r.csv, x, "camber_L [deg]"), at(r.csv, x, "camber_R [deg]"), 1e-6 / kDeg) << axle << " " << p;
      EXPECT_NEAR(at(r.csv, x, "y_L [m]"), -at(r.csv, x, "y_R [m]"), 1e-7);
      EXPECT_NEAR(at(r.csv, x, "post_force_L [N]"), at(r.csv, x, "post_force_R [N]"),
                  1e-6 * std::fabs(at(r.csv, x, "post_force_L [N]")) + 1e-3);
      ++rows;
    }
  EXPECT_EQ(rows, 10);
  // something moves: the double wishbones camber in bump
  EXPECT_GT(std::fabs(at(r.csv, row(r.csv, 1, 4, 0), "camber_L [deg]")), 1.0);
}

// Compliance: the HMMWV front with rigid joints is a mechanism with no
// freedom once the post holds the wheel centre, so loads at the contact
// centre turn nothing; with its bushings file the arms give, mirror-
// symmetrically (the same lateral force on both wheels steers them the same
// way: toe of opposite signs; a braking force toes both alike).
TEST(SuspensionRig, ComplianceIsZeroForRigidJointsAndMirroredForBushings) {
  REQUIRE_CORPUS();
  const std::string sweeps = R"(
Test Axle Indices: [0]
Initial Ride Height: 0.5
Displacement Limit: 0.05
Sweeps:
  Points: 5
  Hold Time [s]: 0.4
  Parallel Travel: false
  Roll Travel: false
)";
  const RigRun rigid = run_rig("compliance_rigid", "Name: rigid\nVehicle Input File: hmmwv/vehicle/HMMWV_Vehicle.json" + sweeps);
  ASSERT_EQ(rigid.code, 0) << rigid.log;
  for (int sweep : {4, 5, 6})
    for (const char* c : {"compliance_steer_L [deg/kN]", "compliance_camber_L [deg/kN]", "compliance_steer_R [deg/kN]"})
      EXPECT_NEAR(at(rigid.csv, row(rigid.csv, sweep, 2), c), 0, 1e-6) << sweep << " " << c;

  const fs::path dir = fs::path(test_support::process_temp_dir()) / "suspension_rig_compliance_bushings";
  fs::create_directories(dir);
  std::string vehicle = test::slurp(kCorpus / "hmmwv/vehicle/HMMWV_Vehicle.json");
  const std::string front = "HMMWV_DoubleWishboneFront.json";
  vehicle.replace(vehicle.find(front), front.size(), "HMMWV_DoubleWishboneFront_bushings.json");
  std::ofstream(dir / "vehicle.json") << vehicle;
  const RigRun b = run_rig("compliance_bushings", "Name: bushings\nVehicle Input File: " + (dir / "vehicle.json").string() + sweeps);
  ASSERT_EQ(b.code, 0) << b.log;
  const auto& lateral = row(b.csv, 4, 2), longitudinal = row(b.csv, 5, 2), aligning = row(b.csv, 6, 2);
  const double steer_y = at(b.csv, lateral, "compliance_steer_L [deg/kN]");
  EXPECT_GT(std::fabs(steer_y), 1e-3);  // the bushings give
  EXPECT_NEAR(at(b.csv, lateral, "compliance_steer_R [deg/kN]"), -steer_y, 1e-3 * std::fabs(steer_y));
  EXPECT_NEAR(at(b.csv, lateral, "compliance_camber_R [deg/kN]"), -at(b.csv, lateral, "compliance_camber_L [deg/kN]"),
              1e-3 * std::fabs(at(b.csv, lateral, "compliance_camber_L [deg/kN]")));
  EXPECT_NEAR(at(b.csv, longitudinal, "compliance_steer_R [deg/kN]"),
              at(b.csv, longitudinal, "compliance_steer_L [deg/kN]"),
              1e-3 * std::fabs(at(b.csv, longitudinal, "compliance_steer_L [deg/kN]")));
  EXPECT_NEAR(at(b.csv, aligning, "compliance_steer_R [deg/kN]"), -at(b.csv, aligning, "compliance_steer_L [deg/kN]"),
              1e-3 * std::fabs(at(b.csv, aligning, "compliance_steer_L [deg/kN]")));
}

// UAZ with the axles Motive has (ToeBarLeafspringAxle in front, steered
// by a RotaryArm; LeafspringAxle behind).
const char* kUaz = R"(Name: UAZ
Vehicle Input File: uaz/vehicle/UAZBUS_Vehicle.json
Test Axle Indices: [0, 1]
Test Steering Indices: [0]
Initial Ride Height: 0.35
Displacement Limit: 0.1
Sweeps:
  Points: 5
  Move Time [s]: 0.1
  Hold Time [s]: 0.1
  Compliance: false
)";

TEST(SuspensionRig, SolidAxleCamberIsItsRollInOppositeTravel) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("uaz_roll", kUaz);
  ASSERT_EQ(r.code, 0) << r.log;
  // a rigid tube with the spindles on it, no design camber or toe: each
  // wheel's camber is the tube's roll, with the sign of its side (the left
  // wheel's top leans inward when the left end rises)
  for (int p = 0; p < 5; ++p) {
    const auto& x = row(r.csv, 2, p, 1);
    const double roll = at(r.csv, x, "roll_angle [deg]");
    EXPECT_NEAR(at(r.csv, x, "camber_L [deg]"), -roll, 1e-6) << p;
    EXPECT_NEAR(at(r.csv, x, "camber_R [deg]"), roll, 1e-6) << p;
    // and the rigid tube's roll is set by the posts' opposite travel: its
    // sine is their height difference over the track (1.465 m between the
    // spindles, "Spindle" "COM" y = 0.7325 m)
    EXPECT_NEAR(roll, std::asin(2 * at(r.csv, x, "input") / 1.465) / kDeg, 1e-6) << p;
  }
}

TEST(SuspensionRig, RollCentres) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("uaz_rc", kUaz);
  ASSERT_EQ(r.code, 0) << r.log;
  // UAZ rear (LeafspringAxle): the tube turns about x at its centre of mass
  // ("Axle Tube" "COM" [0, 0, 0] at the axle's location), which slides
  // vertically on the chassis: in roll the axle turns about that point,
  // 0.35 m ("Initial Ride Height") above the ground; in parallel travel the
  // wheels' lines are parallel and give none
  EXPECT_NEAR(at(r.csv, row(r.csv, 2, 2, 1), "roll_centre_height [m]"), 0.35, 1e-6);
  EXPECT_TRUE(std::isnan(at(r.csv, row(r.csv, 1, 2, 1), "roll_centre_height [m]")));
  // an independent suspension's wheels each have one degree of freedom, so
  // their instant centres, and the roll centre, are the same whichever way
  // they move: the HMMWV front's from parallel and from roll travel
  const RigRun h = run_rig("hmmwv_rc", R"(Name: HMMWV front
Vehicle Input File: hmmwv/vehicle/HMMWV_Vehicle.json
Test Axle Indices: [0]
Initial Ride Height: 0.5
Displacement Limit: 0.002
Sweeps:
  Points: 3
  Move Time [s]: 0.1
  Hold Time [s]: 0.1
  Compliance: false
)");
  ASSERT_EQ(h.code, 0) << h.log;
  const double parallel = at(h.csv, row(h.csv, 1, 1), "roll_centre_height [m]");
  EXPECT_GT(parallel, 0.1);
  EXPECT_NEAR(at(h.csv, row(h.csv, 2, 1), "roll_centre_height [m]"), parallel, 1e-3);
}

// A rotation of `v` about the unit axis `k` by `a`.
V3 turn(const V3& v, const V3& k, double a) { return Eigen::AngleAxisd(a, k.normalized()) * v; }
// The root of f near x by Newton's method with central differences.
template <class F>
double solve(F f, double x = 0) {
  for (int i = 0; i < 50; ++i) {
    const double h = 1e-7, d = (f(x + h) - f(x - h)) / (2 * h);
    x -= f(x) / d;
  }
  return x;
}
// The heading of a spin axis (the wheel's forward direction y x z).
double heading(const V3& spin) {
  const V3 h = spin.cross(V3::UnitZ());
  return std::atan2(h.y(), h.x());
}

TEST(SuspensionRig, UazRotaryArmFullLockIsTheArmGeometryByHand) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("uaz_steer", kUaz);
  ASSERT_EQ(r.code, 0) << r.log;
  // UAZBUS_RotaryArm.json: the arm turns about y through (0.6, 0.5325,
  // 0.4) by -input x 12.5 deg; its end (0.6, 0.5325, 0.2) pulls the
  // draglink (a rod of fixed length) to the left knuckle's "Location
  // Draglink" (0, 0.5325, 0.2); each knuckle turns about its kingpin
  // ("Location Lower" to "Location Upper"); the toe bar (fixed length)
  // joins the knuckles' "Location Knuckle" points (UAZBUS_FrontLeafspringAxle.json;
  // the right side mirrored in y).  The axle tube held at design.
  const V3 pivot(0.6, 0.5325, 0.4), arm_end(0.6, 0.5325, 0.2), drag(0, 0.5325, 0.2);
  const V3 lower(0, 0.672305806756909, -0.1), upper(0, 0.652694193243091, 0.1);
  const V3 bar(-0.190568826619798, 0.601807971522173, 0.1);
  const V3 mirror(1, -1, 1);
  const V3 lower_R = lower.cwiseProduct(mirror), upper_R = upper.cwiseProduct(mirror);
  const V3 bar_R = bar.cwiseProduct(mirror);
  const double drag_length = (arm_end - drag).norm(), bar_length = (bar - bar_R).norm();
  for (int input : {1, -1}) {
    const V3 end = pivot + turn(arm_end - pivot, V3::UnitY(), -input * 12.5 * kDeg);
    const double left = solve([&](double a) {
      return (end - (lower + turn(drag - lower, upper - lower, a))).norm() - drag_length;
    });
    const V3 bar_L = lower + turn(bar - lower, upper - lower, left);
    const double right = solve([&](double a) {
      return (bar_L - (lower_R + turn(bar_R - lower_R, upper_R - lower_R, a))).norm() - bar_length;
    });
    const double steer_L = heading(turn(V3::UnitY(), upper - lower, left));
    const double steer_R = heading(turn(V3::UnitY(), upper_R - lower_R, right));
    const auto& lock = row(r.csv, 3, input > 0 ? 4 : 0, 0);
    // the wheel centres held at their height while the knuckles turn on
    // inclined kingpins move the tube a little: 0.002 deg here
    EXPECT_NEAR(at(r.csv, lock, "steer_L [deg]"), steer_L / kDeg, 0.01) << input;
    EXPECT_NEAR(at(r.csv, lock, "steer_R [deg]"), steer_R / kDeg, 0.01) << input;
    EXPECT_GT(std::fabs(steer_L), 15 * kDeg);  // a real turn
  }
}

TEST(SuspensionRig, SteeringThatSteersNoTestedAxleIsRefusedNamingFileAndKey) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("bad_steering", R"({
  "Name": "HMMWV rear, steered?",
  "Type": "SuspensionTestRig",
  "Vehicle Input File": "hmmwv/vehicle/HMMWV_Vehicle.json",
  "Test Axle Indices": [ 1 ],
  "Test Steering Indices": [ 0 ],
  "Initial Ride Height": 0.5,
  "Displacement Limit": 0.15
})", "rig.json");
  EXPECT_EQ(r.code, 1) << r.log;
  EXPECT_NE(r.log.find("rig.json:6:30 /Test Steering Indices/0"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("steers none of the tested axles"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("1 (not steerable)"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(r.dir / "rig.csv"));  // refused before anything ran
}

TEST(SuspensionRig, MalformedRigFileNamesLineAndColumn) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("malformed", "{\n  \"Name\": \"broken\",\n  \"Type\": \"SuspensionTestRig\"\n"
                                     "  \"Test Axle Indices\": [ 0 ]\n}\n", "rig.json");
  EXPECT_EQ(r.code, 1) << r.log;
  EXPECT_NE(r.log.find("rig.json:4:"), std::string::npos) << r.log;
}

TEST(SuspensionRig, AxleThatDoesNotExistIsRefused) {
  REQUIRE_CORPUS();
  const RigRun r = run_rig("bad_axle", R"(Name: no axle 5
Vehicle Input File: hmmwv/vehicle/HMMWV_Vehicle.json
Test Axle Indices: [5]
Initial Ride Height: 0.5
Displacement Limit: 0.1
)");
  EXPECT_EQ(r.code, 1) << r.log;
  EXPECT_NE(r.log.find("rig.yaml:3:"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("axle 5 does not exist"), std::string::npos) << r.log;
}

// Every corpus rig file whose vehicle Motive can build runs; the others
// (SAE leaf springs, the MTV's subchassis) are refused naming the file.
TEST(SuspensionRig, EveryCorpusRigFileRunsOrIsRefusedClearly) {
  REQUIRE_CORPUS();
  int ran = 0;
  for (const char* file : {"generic/suspensionTest/STR_example.json", "hmmwv/suspensionTest/HMMWV_ST_front.json",
                           "hmmwv/suspensionTest/HMMWV_ST_rear.json",
                           "hmmwv/suspensionTest/HMMWV_ST_front_replica.json", "uaz/suspensionTest/UAZ_ST_front.json",
                           "uaz/suspensionTest/UAZ_ST_front_replica.json", "uaz/suspensionTest/UAZ_ST_rear.json",
                           "mtv/suspensionTest/MTV_ST_rear.json"}) {
    const std::string name = fs::path(file).stem().string();
    const RigRun r = run_rig("corpus_" + name, std::string("Name: ") + name + "\nRig Input File: " + file +
                                                "\nSweeps:\n  Points: 3\n  Move Time [s]: 0.05\n  Hold Time [s]: 0.05\n");
    if (r.code == 0) {
      ++ran;
      const std::size_t one_axle = 1u + (r.log.find("caster") != std::string::npos ? 18u : 15u);
      if (std::string(file).find("MTV") == std::string::npos) {
        EXPECT_EQ(r.csv.rows.size(), one_axle) << file;
      } else {
        // two tested axles on the Balancer (runs since the subchassis landed):
        // more rows than one axle's; the exact count is not derived yet
        EXPECT_GT(r.csv.rows.size(), one_axle) << file;
      }
      EXPECT_TRUE(fs::exists(r.dir / "rig.html"));
    } else {
      EXPECT_EQ(r.code, 1) << file << "\n" << r.log;
      EXPECT_NE(r.log.find(".json:"), std::string::npos) << file << "\n" << r.log;  // names the file it refuses
    }
  }
  EXPECT_GE(ran, 4);  // generic, HMMWV front, rear and replica
}

// `motive validate` checks a rig file through the vehicle it names.
TEST(SuspensionRig, ValidateChecksARigFilesVehicle) {
  REQUIRE_CORPUS();
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "suspension_rig_validate";
  fs::create_directories(dir);
  const int code = test::run_command("validate", kCorpus / "hmmwv/suspensionTest/HMMWV_ST_front.json", dir, "out",
                                     "--data-root " + kCorpus.string());
  const std::string log = test::slurp(dir / "out.log");
  EXPECT_EQ(code, 0) << log;
  EXPECT_NE(log.find("Vehicle WheeledVehicle"), std::string::npos) << log;
}

TEST(SuspensionRig, MotivesOwnHmmwvFrontConfigRunsWithoutTheCorpus) {
  const fs::path configs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
  RigRun r;
  r.dir = fs::path(test_support::process_temp_dir()) / "suspension_rig_own";
  fs::create_directories(r.dir);
  r.code = test::run_command("suspension-rig", configs / "rigs" / "hmmwv_front_kc.yaml", r.dir, "rig.csv",
                             "--data-root " + configs.string() + " --report " + (r.dir / "rig.html").string());
  r.log = test::slurp(r.dir / "rig.csv.log");
  ASSERT_EQ(r.code, 0) << r.log;
  r.csv = test::read_csv(r.dir / "rig.csv");
  EXPECT_GT(r.csv.rows.size(), 50u);
  const std::string page = test::slurp(r.dir / "rig.html");
  for (const char* plot : {"Toe vs wheel travel", "Camber vs wheel travel", "Roll moment vs axle roll angle",
                           "Road-wheel steer angle vs steering input", "Toe vs lateral force"})
    EXPECT_NE(page.find(plot), std::string::npos) << plot;
}

}  // namespace
