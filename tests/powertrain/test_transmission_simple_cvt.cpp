// Transmission AutomaticTransmissionSimpleCVT (Chrono's
// ChAutomaticTransmissionSimpleCVT): the ratio follows its map, interpolated
// here by hand from the file's own numbers (r_min up to the begin speed,
// linear to r_max at the end speed, held beyond); the crankshaft turns at
// the driveshaft speed over that ratio; the driveshaft receives eta T / r;
// the corpus file drives a load with the corpus engine; a map that is not
// monotone (or spans less than a decade) is refused naming file and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "powertrain_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;

// Chrono's HMMWV_AutomaticTransmissionSimpleCVT.json with an efficiency of 0.9.
const std::string kCvt = R"json({
  "Name": "CVT", "Type": "Transmission", "Template": "AutomaticTransmissionSimpleCVT",
  "Gear Box": {
    "Efficiency": 0.9,
    "Minimum Gear Ratio": 0.1708,
    "Maximum Gear Ratio": 1.5361,
    "Driveshaft Speed Begin": 23.8,
    "Driveshaft Speed End": 238.0
  }
})json";

std::string with(std::string text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
  return text;
}

// The map by hand from a "Gear Box" node as written.
double map_ratio(const ConfigValue& box, double w) {
  const double r0 = test::at(box, "Minimum Gear Ratio").number, r1 = test::at(box, "Maximum Gear Ratio").number;
  const double w0 = test::at(box, "Driveshaft Speed Begin").number, w1 = test::at(box, "Driveshaft Speed End").number;
  const double s = std::abs(w);
  if (s <= w0) return r0;
  if (s >= w1) return r1;
  return r0 + (r1 - r0) * (s - w0) / (w1 - w0);
}

TEST(AutomaticTransmissionSimpleCVT, RatioFollowsTheMapAndTheDriveshaftGetsEtaTOverR) {
  InlineConfig c(kCvt);
  const ConfigValue& box = test::at(c.config->value(), "Gear Box");
  // a hand point: 100 rad/s is (100 - 23.8) / 214.2 of the way up
  EXPECT_NEAR(map_ratio(box, 100), 0.1708 + 1.3653 * 76.2 / 214.2, 1e-12);
  const double Te = 100;
  for (double w : {0.0, 10.0, 23.8, 50.0, 100.0, 200.0, 238.0, 300.0, -100.0}) {
    SCOPED_TRACE(std::to_string(w) + " rad/s");
    SubsystemPtr s = c.config->instantiate();
    ASSERT_TRUE(s) << c.config->diagnostics().to_string();
    auto& cvt = static_cast<TransmissionSubsystem&>(*s);
    test::Rig rig;
    BuildContext ctx = rig.context();
    ctx.input_shaft = rig.shaft("crank", 0.2);
    ctx.output_shaft = rig.shaft("driveshaft", 1.0, false, w);
    test::expect_ok(cvt.initialize(ctx));
    const ConstraintId hold =
        rig.system.add_shaft_speed_motor("hold", ctx.output_shaft, std::nullopt, TimeFunction::constant(w));
    rig.system.finalize();
    for (int i = 0; i < 20; ++i) {
      rig.system.clear_external_loads();
      rig.system.add_shaft_torque(ctx.input_shaft, Te);
      test::expect_ok(cvt.synchronize(rig.system.time(), {0, 1, 0, 0}));
      rig.system.step(1e-3);
    }
    const double r = map_ratio(box, w);
    EXPECT_NEAR(cvt.current_ratio(), r, 1e-12);
    EXPECT_EQ(cvt.current_gear(), 1);
    EXPECT_NEAR(rig.system.shaft(ctx.input_shaft).speed, w / r, 1e-9 * std::max(1.0, std::abs(w / r)));
    // what holds the driveshaft is the torque it receives: eta Te / r
    EXPECT_NEAR(std::abs(rig.system.multipliers(hold).at(0)), 0.9 * Te / r, 1e-6 * Te / r);
  }
}

// Chrono's HMMWV CVT and simple engine drive a 10 kg m^2 load from rest
// at full throttle: at every step the ratio is the map's at the driveshaft
// speed the step started from, the crankshaft turns at the driveshaft speed
// over that ratio, and the ratio climbs the whole map as the load speeds up.
TEST(AutomaticTransmissionSimpleCVT, CorpusCvtAndEngineDriveALoadAlongTheMap) {
  if (!std::filesystem::is_directory(test::corpus_dir())) GTEST_SKIP() << "no Chrono vehicle data";
  test::LoadedConfig ec(test::corpus_dir(), "hmmwv/powertrain/HMMWV_EngineSimple.json");
  test::LoadedConfig tc(test::corpus_dir(), "hmmwv/powertrain/HMMWV_AutomaticTransmissionSimpleCVT.json");
  SubsystemPtr e = ec.instantiate(), t = tc.instantiate();
  ASSERT_TRUE(e) << ec.diagnostics().to_string();
  ASSERT_TRUE(t) << tc.diagnostics().to_string();
  EXPECT_TRUE(tc.diagnostics().empty()) << tc.diagnostics().to_string();
  auto& engine = static_cast<EngineSubsystem&>(*e);
  auto& cvt = static_cast<TransmissionSubsystem&>(*t);
  const ConfigValue& box = test::at(tc.value(), "Gear Box");
  test::Rig rig;
  test::expect_ok(engine.initialize(rig.context()));
  const ShaftId load = rig.shaft("load", 10);
  rig.system.add_shaft_torsion("drag", load, std::nullopt, 0, 0.5);
  BuildContext ctx = rig.context();
  ctx.input_shaft = engine.crankshaft();
  ctx.output_shaft = load;
  test::expect_ok(cvt.initialize(ctx));
  rig.system.finalize();
  double last_ratio = 0;
  for (int i = 0; i < 20000; ++i) {
    rig.system.clear_external_loads();
    const double w_start = rig.system.shaft(load).speed;
    test::expect_ok(engine.synchronize(rig.system.time(), {0, 1, 0, 0}));
    test::expect_ok(cvt.synchronize(rig.system.time(), {0, 1, 0, 0}));
    ASSERT_NEAR(cvt.current_ratio(), map_ratio(box, w_start), 1e-12) << "step " << i;
    ASSERT_GE(cvt.current_ratio(), last_ratio - 1e-12) << "step " << i;
    last_ratio = cvt.current_ratio();
    rig.system.step(1e-3);
    ASSERT_NEAR(rig.system.shaft(engine.crankshaft()).speed * cvt.current_ratio(), rig.system.shaft(load).speed,
                1e-9 * std::max(1.0, rig.system.shaft(load).speed))
        << "step " << i;
  }
  EXPECT_GT(rig.system.shaft(load).speed, 238);  // past the end of the map
  EXPECT_NEAR(cvt.current_ratio(), 1.5361, 1e-12);
}

TEST(AutomaticTransmissionSimpleCVT, MapThatIsNotMonotoneIsRefusedNamingFileAndKey) {
  InlineConfig c(with(kCvt, "\"Maximum Gear Ratio\": 1.5361", "\"Maximum Gear Ratio\": 0.15"));
  EXPECT_FALSE(c.config->instantiate());
  const Diagnostics& d = c.config->diagnostics();
  EXPECT_TRUE(d.contains("powertrain.json:")) << d.to_string();
  EXPECT_TRUE(d.contains("/Gear Box/Maximum Gear Ratio")) << d.to_string();
  EXPECT_TRUE(d.contains("must not fall with speed")) << d.to_string();
  EXPECT_TRUE(d.contains("got 0.15")) << d.to_string();
}

TEST(AutomaticTransmissionSimpleCVT, ShortSpeedRangeAndBadEfficiencyAreRefused) {
  InlineConfig c(with(kCvt, "238.0", "100"));
  EXPECT_FALSE(c.config->instantiate());
  EXPECT_TRUE(c.config->diagnostics().contains("/Gear Box/Driveshaft Speed End")) << c.config->diagnostics().to_string();
  EXPECT_TRUE(c.config->diagnostics().contains("238 rad/s")) << c.config->diagnostics().to_string();

  for (const char* eta : {"0.5", "1.2"}) {
    InlineConfig e(with(kCvt, "0.9", eta));
    EXPECT_FALSE(e.config->instantiate());
    EXPECT_TRUE(e.config->diagnostics().contains("/Gear Box/Efficiency")) << e.config->diagnostics().to_string();
  }
  InlineConfig b(with(kCvt, "23.8", "0"));
  EXPECT_FALSE(b.config->instantiate());
  EXPECT_TRUE(b.config->diagnostics().contains("/Gear Box/Driveshaft Speed Begin")) << b.config->diagnostics().to_string();
}

}  // namespace
}  // namespace motive
