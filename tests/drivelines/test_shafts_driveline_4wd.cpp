// Driveline ShaftsDriveline4WD: Chrono's files load and build on fake axle
// shafts; axle accelerations follow an independent reduction of the
// driveline's kinetic energy to the four axle speeds; the central
// differential splits the driveshaft torque equally between the front and
// rear driveshafts; the central lock holds up to its limit; bad configs are
// refused naming file and key.
#include <gtest/gtest.h>

#include "drivelines/driveline_rig.h"

namespace motive {
namespace {

using test::DrivelineRig;
using test::LoadedConfig;
using test::TempFolder;

const std::string kInline = R"json({
  "Name": "D4",
  "Type": "Driveline",
  "Template": "ShaftsDriveline4WD",
  "Shaft Inertia": { "Driveshaft": 0.5, "Front Driveshaft": 0.4, "Rear Driveshaft": 0.3,
                     "Central Differential Box": 0.6, "Front Differential Box": 0.7, "Rear Differential Box": 0.8 },
  "Gear Ratio": { "Front Conical Gear": FRONT, "Rear Conical Gear": 0.25 },
  "Axle Differential Locking Limit": 100,
  "Central Differential Locking Limit": 100,
  "Central Differential Locked": LOCKED
})json";

std::string inline_config(const std::string& front = "0.2", const std::string& locked = "false") {
  return test::with(test::with(kInline, "FRONT", front), "LOCKED", locked);
}

struct Inline {
  TempFolder dir;
  std::unique_ptr<LoadedConfig> config;
  explicit Inline(const std::string& text) {
    dir.write("d4.json", text);
    config = std::make_unique<LoadedConfig>(dir.path(), "d4.json");
  }
};

using Vec4 = Eigen::Vector4d;

// Accelerations of the axles (FL, FR, RL, RR) under a driveshaft torque T.
// Every driveline shaft's speed is c . w in the axle speeds w (open
// differentials: box = mean of its axles; conical gears: shaft = -box / g;
// central: driveshaft = mean of the front and rear shafts), so the kinetic
// energy gives M = diag(I_axles) + sum I_k c_k c_k^T and the torque
// f = T c_driveshaft.
Vec4 reference_accelerations(const Vec4& I_axles, double I_ds, double I_fs, double I_rs, double I_fb, double I_rb,
                             double g_f, double g_r, double T) {
  const Vec4 box_f(0.5, 0.5, 0, 0), box_r(0, 0, 0.5, 0.5);
  const Vec4 shaft_f = -box_f / g_f, shaft_r = -box_r / g_r;
  const Vec4 ds = 0.5 * (shaft_f + shaft_r);
  Eigen::Matrix4d M = I_axles.asDiagonal();
  M += I_fb * box_f * box_f.transpose() + I_rb * box_r * box_r.transpose() + I_fs * shaft_f * shaft_f.transpose() +
       I_rs * shaft_r * shaft_r.transpose() + I_ds * ds * ds.transpose();
  return M.fullPivLu().solve(T * ds);
}

TEST(ShaftsDriveline4WDCorpus, EveryFileLoadsBuildsAndSteps) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const std::string& rel : test::corpus_files("ShaftsDriveline4WD")) {
    const LoadedConfig config(test::corpus_dir(), rel);
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    DrivelineRig rig;
    rig.build(config, {1.0, 1.0}, true);
    if (HasFatalFailure()) return;
    EXPECT_EQ(rig.subsystem->built().shafts, 7);  // driveshaft, 2 shafts, 2 boxes, 2 housings
    rig.run(50, 1e-3, {{rig.driveshaft(), 100}});
    for (const auto& a : rig.axles)
      for (ShaftId s : a) EXPECT_LT(rig.speed(s), 0);  // forward
    ++built;
  }
  EXPECT_GE(built, 7);
}

TEST(ShaftsDriveline4WDCorpus, HmmwvAxleSpeedsFollowTheReduction) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  const LoadedConfig config(test::corpus_dir(), "hmmwv/driveline/HMMWV_Driveline4WD.json");
  const ConfigValue& in = *config.value().find("Shaft Inertia");
  const ConfigValue& gr = *config.value().find("Gear Ratio");
  const auto n = [](const ConfigValue& o, const char* k) { return o.find(k)->number; };
  const Vec4 I(1.1, 1.7, 2.3, 0.9);
  DrivelineRig rig;
  rig.build_sides(config, {{I[0], I[1]}, {I[2], I[3]}});
  if (HasFatalFailure()) return;
  const double T = 150, h = 1e-3;
  const auto speeds = [&] {
    return Vec4(rig.speed(rig.axles[0][0]), rig.speed(rig.axles[0][1]), rig.speed(rig.axles[1][0]),
                rig.speed(rig.axles[1][1]));
  };
  // the rate over 0.2 s after a first 0.1 s: the first step leaves an
  // offset of ~3e-3 of that step's speed change (not traced yet; the
  // kernel's clutch modes at finalize are the suspect, the 2WD test with one
  // clutch shows none), the accelerations after it are exact
  rig.run(100, h, {{rig.driveshaft(), T}});
  const Vec4 w1 = speeds();
  rig.run(200, h, {{rig.driveshaft(), T}});
  const Vec4 w = speeds();
  const Vec4 a = reference_accelerations(I, n(in, "Driveshaft"), n(in, "Front Driveshaft"), n(in, "Rear Driveshaft"),
                                         n(in, "Front Differential Box"), n(in, "Rear Differential Box"),
                                         n(gr, "Front Conical Gear"), n(gr, "Rear Conical Gear"), T);
  const Vec4 rate = (w - w1) / (200 * h);
  EXPECT_LT((rate - a).norm(), 1e-9 * a.norm()) << rate.transpose() << " vs " << a.transpose();
  EXPECT_LT((w - a * 0.3).norm(), 1e-4 * (a * 0.3).norm());
  // the shafts' relations, by name
  const std::string name = config.value().find("Name")->string();
  const ShaftId fs = *rig.system.find_shaft(name + "_front_shaft"), rs = *rig.system.find_shaft(name + "_rear_shaft");
  EXPECT_NEAR(0.5 * (w[0] + w[1]), -n(gr, "Front Conical Gear") * rig.speed(fs), 1e-12);
  EXPECT_NEAR(0.5 * (w[2] + w[3]), -n(gr, "Rear Conical Gear") * rig.speed(rs), 1e-12);
  EXPECT_NEAR(rig.speed(rig.driveshaft()), 0.5 * (rig.speed(fs) + rig.speed(rs)), 1e-12);
}

// All axles held: the central differential gives each driveshaft T / 2, so
// each front axle holds T / (4 g_f) and each rear one T / (4 g_r).
TEST(ShaftsDriveline4WD, CentralDifferentialSplitsTorqueEqually) {
  Inline in(inline_config("0.2"));
  DrivelineRig rig;
  rig.build(*in.config, {1.0, 1.0});
  if (HasFatalFailure()) return;
  ConstraintId hold[4];
  for (int i = 0; i < 4; ++i) hold[i] = rig.hold(rig.axles[i / 2][i % 2]);
  const double T = 400;
  rig.run(10, 1e-3, {{rig.driveshaft(), T}});
  for (int i = 0; i < 4; ++i) {
    const double g = i < 2 ? 0.2 : 0.25;
    EXPECT_NEAR(std::abs(rig.hold_torque(hold[i])), T / (4 * g), 1e-9 * T) << "axle " << i;
  }
  // front to rear: g_r : g_f
  const double front = rig.hold_torque(hold[0]) + rig.hold_torque(hold[1]);
  const double rear = rig.hold_torque(hold[2]) + rig.hold_torque(hold[3]);
  EXPECT_NEAR(front / rear, 0.25 / 0.2, 1e-12);
}

// Rear axles held, a torque tau on each front axle, the driveshaft free and
// unloaded.  The front driveshaft then carries 2 g_f tau; open, the front
// axles turn (the driveshaft takes the motion); locked, the central lock
// holds the front driveshaft to the rear one while 2 g_f tau <= 100 N m.
TEST(ShaftsDriveline4WD, CentralLockHoldsUpToItsLimit) {
  struct Case {
    bool locked;
    double tau;
    bool moves;
  };
  for (const Case& k : {Case{true, 200, false}, Case{true, 300, true}, Case{false, 200, true}}) {
    SCOPED_TRACE(std::string(k.locked ? "locked" : "open") + ", tau " + std::to_string(k.tau));
    Inline in(inline_config("0.2", k.locked ? "true" : "false"));
    DrivelineRig rig;
    rig.build(*in.config, {1.0, 1.0});
    if (HasFatalFailure()) return;
    rig.hold(rig.axles[1][0]);
    rig.hold(rig.axles[1][1]);
    rig.run(200, 1e-3, {{rig.axles[0][0], k.tau}, {rig.axles[0][1], k.tau}});
    const double w = rig.speed(rig.axles[0][0]);
    if (k.moves)
      EXPECT_GT(w, 0.5);
    else
      EXPECT_NEAR(w, 0, 1e-9);
  }
}

TEST(ShaftsDriveline4WD, MissingConicalRatioIsRefusedNamingFileAndKey) {
  std::string text = inline_config();
  const std::string k = "\"Front Conical Gear\": 0.2, ";
  text.erase(text.find(k), k.size());
  const std::string m = test::refusal("bad_d4.json", text);
  EXPECT_EQ(m.rfind("bad_d4.json:", 0), 0u) << m;
  EXPECT_NE(m.find("Front Conical Gear"), std::string::npos) << m;
  EXPECT_NE(m.find("/Gear Ratio"), std::string::npos) << m;
}

TEST(ShaftsDriveline4WD, NegativeLockingLimitIsRefused) {
  const std::string m =
      test::refusal("bad_d4.json", test::with(inline_config(), "\"Central Differential Locking Limit\": 100",
                                              "\"Central Differential Locking Limit\": -5"));
  EXPECT_NE(m.find("/Central Differential Locking Limit: expected a number >= 0"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
