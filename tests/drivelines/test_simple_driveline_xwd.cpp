// Driveline SimpleDrivelineXWD (Chrono's ChSimpleDrivelineXWD) on fake axle
// shafts, against hand calculations:
// - the torque split: each of n axles takes T / n, each axle's slower wheel
//   b / (1 + b) of that, b Chrono's bias ramp of the wheels' speed
//   difference d (1 up to 0.25 rad/s, 4 (B - 1) d + 2 - B, B beyond 0.5);
// - the kinematics: the driveshaft turns at minus the share-weighted mean of
//   the axle shaft speeds (the plain mean when open);
// - open (bias 1), free wheels of different inertias get equal torques, the
//   driveshaft's torque reaching them through its 0.5 kg m^2 as by hand;
// - both corpus files (MAN, 6x4 truck) build on 2, 3 and 4 axles;
// - in a vehicle it drives the axles its "Suspension Indexes" name;
// - a bias below 1 and a vehicle naming an axle it does not have are
//   refused before any step, naming file and key.
#include <gtest/gtest.h>

#include <fstream>

#include "drivelines/driveline_rig.h"

namespace motive {
namespace {

using test::DrivelineRig;
using test::LoadedConfig;
using test::TempFolder;

const std::string kInline = R"json({
  "Name": "XWD",
  "Type": "Driveline",
  "Template": "SimpleDrivelineXWD",
  "Differential Max Bias": BIAS
})json";

struct Inline {
  TempFolder dir;
  std::unique_ptr<LoadedConfig> config;
  explicit Inline(const std::string& bias) {
    dir.write("xwd.json", test::with(kInline, "BIAS", bias));
    config = std::make_unique<LoadedConfig>(dir.path(), "xwd.json");
  }
};

// The axles' shafts held at the given (left, right) speeds by speed motors,
// a torque T on the driveshaft; returns the hold torques, left and right of
// each axle in turn, after the driveline has seen the held speeds.
std::vector<double> held_torques(DrivelineRig& rig, const LoadedConfig& config,
                                 const std::vector<std::array<double, 2>>& speeds, double T) {
  rig.build(config, std::vector<double>(speeds.size(), 1.0));
  if (::testing::Test::HasFatalFailure()) return {};
  rig.synchronize_each_step = true;
  std::vector<ConstraintId> holds;
  for (std::size_t i = 0; i < speeds.size(); ++i)
    for (int s = 0; s < 2; ++s)
      holds.push_back(rig.system.add_shaft_speed_motor("hold" + std::to_string(2 * i + s), rig.axles[i][s],
                                                       std::nullopt, TimeFunction::constant(speeds[i][s])));
  rig.run(200, 1e-3, {{rig.driveshaft(), T}});
  std::vector<double> out;
  for (ConstraintId h : holds) out.push_back(rig.hold_torque(h));
  return out;
}

TEST(SimpleDrivelineXWD, TorqueSplitFollowsChronosBiasRampByHand) {
  Inline in("2.0");
  DrivelineRig rig;
  const double T = 300;
  // axle 0: d = 0 (b = 1); axle 1: d = 0.6 (b = B = 2, left slower);
  // axle 2: d = 0.375 (b = 4 (2 - 1) 0.375 + 2 - 2 = 1.5, right slower)
  const std::vector<double> h = held_torques(rig, *in.config, {{-10, -10}, {-10, -10.6}, {-12.375, -12}}, T);
  if (HasFatalFailure()) return;
  const double axle = T / 3;
  const double expected[6] = {axle / 2, axle / 2, axle * 2 / 3, axle / 3, axle * 0.4, axle * 0.6};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(std::abs(h[k]), expected[k], 1e-9 * T) << "wheel " << k;
    EXPECT_EQ(std::signbit(h[k]), std::signbit(h[0])) << "wheel " << k;  // all driven the same way
  }
  // the share-weighted mean, by hand: (10 + 10.2 + 12.15) / 3
  EXPECT_NEAR(rig.speed(rig.driveshaft()), 32.35 / 3, 1e-9);
}

TEST(SimpleDrivelineXWD, OpenSplitIsEqualAndDriveshaftTurnsAtTheMean) {
  Inline in("1.0");
  DrivelineRig rig;
  const double T = 120;
  // speed differences far past 0.5 rad/s: a bias of 1 keeps the split equal
  const std::vector<double> h = held_torques(rig, *in.config, {{-3, -5}, {-8, -2}, {-1, -1}, {-4, -6}}, T);
  if (HasFatalFailure()) return;
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(std::abs(h[k]), T / 8, 1e-9 * T) << "wheel " << k;
  EXPECT_NEAR(rig.speed(rig.driveshaft()), (3 + 5 + 8 + 2 + 1 + 1 + 4 + 6) / 8.0, 1e-9);
}

// Open, two axles of free wheels with inertias J_k from rest, a torque T on
// the driveshaft (inertia I = 0.5 kg m^2): every wheel takes the same torque
// tau = lambda / 4, and the driveshaft's own acceleration
// (tau / 4) sum(1 / J_k) = (T - lambda) / I gives
// lambda = T / (1 + I sum(1 / J_k) / 16); then w_k = -tau t / J_k.
TEST(SimpleDrivelineXWD, FreeWheelsRunUpAsTheHandSolution) {
  Inline in("1.0");
  DrivelineRig rig;
  const std::vector<std::array<double, 2>> J = {{1.0, 2.0}, {1.5, 0.7}};
  rig.build_sides(*in.config, J);
  if (HasFatalFailure()) return;
  rig.synchronize_each_step = true;
  const double T = 80, I = 0.5, h = 1e-3;
  double inv_sum = 0;
  for (const auto& a : J) inv_sum += 1 / a[0] + 1 / a[1];
  const double lambda = T / (1 + I * inv_sum / 16), tau = lambda / 4;
  rig.run(500, h, {{rig.driveshaft(), T}});
  const double t = rig.system.time();
  for (int i = 0; i < 2; ++i)
    for (int s = 0; s < 2; ++s) EXPECT_NEAR(rig.speed(rig.axles[i][s]), -tau * t / J[i][s], 1e-6 * tau * t) << i << s;
  double mean = 0;
  for (const auto& a : rig.axles) mean -= (rig.speed(a[0]) + rig.speed(a[1])) / 4;
  EXPECT_NEAR(rig.speed(rig.driveshaft()), mean, 1e-9);
  EXPECT_GT(rig.speed(rig.driveshaft()), 0);  // a positive driveshaft drives forward
}

TEST(SimpleDrivelineXWD, EveryCorpusFileBuildsOnTwoToFourAxlesAndSplitsEvenly) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  const std::vector<std::string> files = test::corpus_files("SimpleDrivelineXWD");
  EXPECT_EQ(files.size(), 2u);
  for (const std::string& rel : files) {
    SCOPED_TRACE(rel);
    const LoadedConfig config(test::corpus_dir(), rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    for (std::size_t n : {2u, 3u, 4u}) {
      SCOPED_TRACE(std::to_string(n) + " axles");
      DrivelineRig rig;
      const std::vector<double> h = held_torques(rig, config, std::vector<std::array<double, 2>>(n, {-5, -5}), 240);
      if (HasFatalFailure()) return;
      for (double t : h) EXPECT_NEAR(std::abs(t), 240.0 / (2 * n), 1e-9 * 240);
      DrivelineRig free;
      free.build(config, std::vector<double>(n, 1.0), true);
      if (HasFatalFailure()) return;
      free.synchronize_each_step = true;
      free.run(50, 1e-3, {{free.driveshaft(), 100}});
      for (const auto& a : free.axles)
        for (ShaftId s : a) EXPECT_LT(free.speed(s), 0);  // forward
    }
  }
}

TEST(SimpleDrivelineXWD, BiasBelowOneIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_xwd.json", test::with(kInline, "BIAS", "0.5"));
  EXPECT_EQ(m.rfind("bad_xwd.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Differential Max Bias: expected a number >= 1"), std::string::npos) << m;
  EXPECT_NE(m.find("got 0.5"), std::string::npos) << m;
}

// The HMMWV's chassis and double-wishbone axles with the XWD driveline on
// the axles `indexes` names.
const std::string kVehicle = R"({
  "Name": "two axles", "Type": "Vehicle", "Template": "WheeledVehicle",
  "Chassis": { "Input File": "hmmwv/chassis/HMMWV_Chassis.json" },
  "Axles": [
    { "Suspension Input File": "hmmwv/suspension/HMMWV_DoubleWishboneFront.json",
      "Suspension Location": [ 1.688965, 0, 0 ] },
    { "Suspension Input File": "hmmwv/suspension/HMMWV_DoubleWishboneRear.json",
      "Suspension Location": [ -1.688965, 0, 0 ] } ],
  "Driveline": { "Input File": "xwd.json", "Suspension Indexes": INDEXES },
  "Wheelbase": 3.378
})";

// In a vehicle: the driveline gets the axles the vehicle's "Suspension
// Indexes" name, and a driveshaft torque turns all four spindles forward,
// left and right alike, the driveshaft at minus the mean of the axle speeds.
TEST(SimpleDrivelineXWD, DrivesTheAxlesOfAVehicle) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  TempFolder dir;
  dir.write("xwd.json", test::with(kInline, "BIAS", "2.0"));
  dir.write("vehicle.json", test::with(kVehicle, "INDEXES", "[ 0, 1 ]"));
  const DataPath data = DataPath::standard({dir.path(), test::corpus_dir()}, false);
  Diagnostics d;
  ConfigTree tree = ConfigTree::load("vehicle.json", data, d);
  ASSERT_FALSE(d.has_errors()) << d.to_string();
  SubsystemPtr vehicle = test::registry().instantiate(tree.nodes().at(0), {}, data, d, &tree);
  ASSERT_TRUE(vehicle) << d.to_string();
  System system;
  system.set_gravity(Vec3::Zero());
  ASSERT_TRUE(vehicle->initialize(BuildContext{system}).ok);
  auto& composite = static_cast<VehicleSubsystem&>(*vehicle);
  DrivelineSubsystem* driveline = nullptr;
  std::vector<ShaftId> axles;
  for (int i = 0; i < composite.num_children(); ++i) {
    Subsystem* c = composite.child(i);
    if (std::string(c->category()) == "Driveline") driveline = static_cast<DrivelineSubsystem*>(c);
    if (std::string(c->category()) == "Suspension")
      for (Side s : {Side::Left, Side::Right}) axles.push_back(static_cast<SuspensionSubsystem*>(c)->axle(s));
  }
  ASSERT_TRUE(driveline);
  ASSERT_EQ(axles.size(), 4u);
  system.finalize();
  for (int i = 0; i < 200; ++i) {
    system.clear_external_loads();
    system.add_shaft_torque(driveline->driveshaft(), 50);
    ASSERT_TRUE(vehicle->synchronize(system.time(), DriverInputs{}).ok);
    system.step(1e-3);
  }
  double mean = 0;
  for (ShaftId a : axles) {
    EXPECT_LT(system.shaft(a).speed, -0.1);
    mean -= system.shaft(a).speed / 4;
  }
  EXPECT_NEAR(system.shaft(axles[0]).speed, system.shaft(axles[1]).speed, 1e-9);
  EXPECT_NEAR(system.shaft(axles[2]).speed, system.shaft(axles[3]).speed, 1e-9);
  EXPECT_NEAR(system.shaft(driveline->driveshaft()).speed, mean, 1e-9);
}

// A vehicle whose driveline names axle 2 of its two axles: refused when the
// vehicle file is read, at the offending index.
TEST(SimpleDrivelineXWD, VehicleNamingAnAxlePastItsAxlesIsRefused) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  TempFolder dir;
  dir.write("xwd.json", test::with(kInline, "BIAS", "2.0"));
  dir.write("vehicle.json", test::with(kVehicle, "INDEXES", "[ 0, 1, 2 ]"));
  const DataPath data = DataPath::standard({dir.path(), test::corpus_dir()}, false);
  Diagnostics d;
  ConfigTree tree = ConfigTree::load("vehicle.json", data, d);
  ASSERT_FALSE(d.has_errors()) << d.to_string();
  Diagnostics v;
  EXPECT_FALSE(test::registry().instantiate(tree.nodes().at(0), {}, data, v, &tree));
  EXPECT_TRUE(v.contains("vehicle.json:")) << v.to_string();
  EXPECT_TRUE(v.contains("/Driveline/Suspension Indexes/2")) << v.to_string();
  EXPECT_TRUE(v.contains("does not exist (the vehicle has 2 axle(s))")) << v.to_string();
}

}  // namespace
}  // namespace motive
