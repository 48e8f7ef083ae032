// Chrono's powertrain files as they are: the HMMWV's engines and
// transmissions load, build and drive a load; every EngineSimpleMap,
// EngineShafts, AutomaticTransmissionSimpleMap and
// AutomaticTransmissionShafts file of the corpus validates without a
// diagnostic and builds.  Skipped when the corpus is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "powertrain_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;

class PowertrainCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

// Engine and transmission from the corpus on a fixed chassis driving a
// load shaft (10 kg m^2 with a light drag) at full throttle for 3 s.
void drive(const std::string& engine_file, const std::string& transmission_file, int expected_gear_at_least) {
  SCOPED_TRACE(engine_file + " + " + transmission_file);
  LoadedConfig ec(test::corpus_dir(), engine_file), tc(test::corpus_dir(), transmission_file);
  ASSERT_FALSE(ec.diagnostics().has_errors()) << ec.diagnostics().to_string();
  ASSERT_FALSE(tc.diagnostics().has_errors()) << tc.diagnostics().to_string();
  SubsystemPtr e = ec.instantiate(), t = tc.instantiate();
  ASSERT_TRUE(e) << ec.diagnostics().to_string();
  ASSERT_TRUE(t) << tc.diagnostics().to_string();
  EXPECT_TRUE(ec.diagnostics().empty()) << ec.diagnostics().to_string();
  EXPECT_TRUE(tc.diagnostics().empty()) << tc.diagnostics().to_string();
  auto& engine = static_cast<EngineSubsystem&>(*e);
  auto& transmission = static_cast<TransmissionSubsystem&>(*t);
  test::Rig rig;
  test::expect_ok(engine.initialize(rig.context()));
  const ShaftId load = rig.shaft("load", 10);
  rig.system.add_shaft_torsion("drag", load, std::nullopt, 0, 0.5);
  BuildContext ctx = rig.context();
  ctx.input_shaft = engine.crankshaft();
  ctx.output_shaft = load;
  test::expect_ok(transmission.initialize(ctx));
  rig.system.finalize();
  int max_gear = 0;
  for (int i = 0; i < 3000; ++i) {
    rig.system.clear_external_loads();
    const DriverInputs full{0, 1, 0, 0};
    test::expect_ok(engine.synchronize(rig.system.time(), full));
    test::expect_ok(transmission.synchronize(rig.system.time(), full));
    rig.system.step(1e-3);
    max_gear = std::max(max_gear, transmission.current_gear());
  }
  const double w_engine = rig.system.shaft(engine.crankshaft()).speed;
  EXPECT_TRUE(std::isfinite(w_engine));
  EXPECT_GT(w_engine, 500 * test::kRpm);
  EXPECT_LT(w_engine, 4000 * test::kRpm);
  EXPECT_GT(rig.system.shaft(load).speed, 1.0);
  EXPECT_GE(max_gear, expected_gear_at_least);
}

TEST_F(PowertrainCorpus, HmmwvShaftsPowertrainDrivesALoad) {
  drive("hmmwv/powertrain/HMMWV_EngineShafts.json", "hmmwv/powertrain/HMMWV_AutomaticTransmissionShafts.json", 2);
}

TEST_F(PowertrainCorpus, HmmwvSimpleMapPowertrainDrivesALoad) {
  drive("hmmwv/powertrain/HMMWV_EngineSimpleMap.json", "hmmwv/powertrain/HMMWV_AutomaticTransmissionSimpleMap.json",
        3);
}

TEST_F(PowertrainCorpus, EveryPowertrainFileValidatesAndBuilds) {
  const std::set<std::string> templates = {"EngineSimpleMap", "EngineShafts", "AutomaticTransmissionSimpleMap",
                                           "AutomaticTransmissionShafts"};
  int built = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::corpus_dir())) {
    if (entry.path().extension() != ".json") continue;
    const std::string rel = std::filesystem::relative(entry.path(), test::corpus_dir()).generic_string();
    LoadedConfig config(test::corpus_dir(), rel);
    if (config.diagnostics().has_errors() || !config.has_node()) continue;  // not JSON we read (M113's stray brace)
    const ConfigValue* t = config.value().find("Template");
    if (!t || !t->is_string() || !templates.count(t->string())) continue;
    SCOPED_TRACE(rel);
    SubsystemPtr s = config.instantiate();
    ASSERT_TRUE(s) << config.diagnostics().to_string();
    EXPECT_TRUE(config.diagnostics().empty()) << config.diagnostics().to_string();  // no unknown keys either
    test::Rig rig;
    BuildContext ctx = rig.context();
    if (std::string(s->category()) == "Transmission") {
      ctx.input_shaft = rig.shaft("crank", 1.0);
      ctx.output_shaft = rig.shaft("load", 10.0);
    }
    test::expect_ok(s->initialize(ctx));
    rig.system.finalize();
    for (int i = 0; i < 10; ++i) {
      rig.system.clear_external_loads();
      test::expect_ok(s->synchronize(rig.system.time(), {0, 1, 0, 0}));
      rig.system.step(1e-3);
    }
    ++built;
  }
  EXPECT_GE(built, 40);
}

}  // namespace
}  // namespace motive
