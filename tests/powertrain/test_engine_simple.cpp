// Engine EngineSimple against the closed form of its three keys (Chrono's
// ChEngineSimple): with T_max, P_max and w_max as written in the file,
//   T(w) = u T_max (w <= P_max / T_max), u P_max / w (below w_max), 0 above;
// a free crankshaft then runs up as T_max t / I and, beyond the corner,
// along I w dw/dt = P_max, w^2 = w_c^2 + 2 P_max (t - t_c) / I.  Every corpus
// file of the template builds and steps; bad keys are refused by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "powertrain_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;

// Chrono's HMMWV_EngineSimple.json with a maximal speed the curve reaches
// (the file's own 10000 rad/s is never reached by a vehicle).
const std::string kEngine = R"json({
  "Name": "ES", "Type": "Engine", "Template": "EngineSimple",
  "Maximum Engine Torque": 330,
  "Maximum Engine Power": 110000,
  "Maximum Engine Speed": 600,
  "Motorshaft Inertia": 0.5
})json";

double number_at(const ConfigValue& v, const std::string& key) { return test::at(v, key).number; }

// The closed form from the file's numbers.
double closed_form(const ConfigValue& v, double w, double throttle) {
  const double T = number_at(v, "Maximum Engine Torque"), P = number_at(v, "Maximum Engine Power"),
               w_max = number_at(v, "Maximum Engine Speed");
  if (w >= w_max) return 0;
  return throttle * std::min(T, P / std::max(w, 1e-300));
}

TEST(EngineSimple, HeldSpeedDeliversTheClosedFormCurve) {
  InlineConfig c(kEngine);
  const ConfigValue& v = c.config->value();
  const double corner = 110000.0 / 330.0;  // 333.3 rad/s by hand
  for (double w : {-20.0, 0.0, 100.0, 333.0, 334.0, 450.0, 599.0, 600.0, 700.0}) {
    for (double throttle : {1.0, 0.4, 0.0}) {
      SCOPED_TRACE(std::to_string(w) + " rad/s, throttle " + std::to_string(throttle));
      SubsystemPtr s = c.config->instantiate();
      ASSERT_TRUE(s) << c.config->diagnostics().to_string();
      auto& engine = static_cast<EngineSubsystem&>(*s);
      test::Rig rig;
      test::expect_ok(engine.initialize(rig.context()));
      const ConstraintId motor =
          rig.system.add_shaft_speed_motor("hold", engine.crankshaft(), std::nullopt, TimeFunction::constant(w));
      rig.system.finalize();
      for (int i = 0; i < 3; ++i) {
        rig.system.clear_external_loads();
        test::expect_ok(engine.synchronize(rig.system.time(), {0, throttle, 0, 0}));
        rig.system.step(1e-3);
      }
      const double expected = closed_form(v, w, throttle);
      EXPECT_NEAR(engine.output_torque(), expected, 1e-9 * std::max(1.0, expected));
      EXPECT_NEAR(std::abs(rig.system.multipliers(motor).at(0)), expected, 1e-6 * std::max(1.0, expected));
      // beyond the corner the power is the file's maximum power, scaled by throttle
      if (w > corner && w < 600) {
        EXPECT_NEAR(engine.output_torque() * w, throttle * 110000, 1e-6);
      }
      if (w >= 0 && w <= corner) {
        EXPECT_NEAR(engine.output_torque(), throttle * 330, 1e-9);
      }
    }
  }
}

TEST(EngineSimple, FreeCrankshaftFollowsConstantTorqueThenConstantPower) {
  InlineConfig c(kEngine);
  SubsystemPtr s = c.config->instantiate();
  ASSERT_TRUE(s) << c.config->diagnostics().to_string();
  auto& engine = static_cast<EngineSubsystem&>(*s);
  test::Rig rig;
  test::expect_ok(engine.initialize(rig.context()));
  rig.system.finalize();
  const double I = 0.5, T = 330, P = 110000, w_c = P / T, t_c = I * w_c / T;  // t_c = 0.505 s
  const double h = 1e-4;
  double max_w = 0;
  for (int i = 0; i < 15000; ++i) {
    rig.system.clear_external_loads();
    test::expect_ok(engine.synchronize(rig.system.time(), {0, 1, 0, 0}));
    rig.system.step(h);
    const double t = rig.system.time(), w = rig.system.shaft(engine.crankshaft()).speed;
    max_w = std::max(max_w, w);
    if (t < t_c - 2 * h) {
      // the kernel's integrator lags a step-start torque by up to one step's gain
      EXPECT_NEAR(w, T * t / I, h * T / I) << "t = " << t;
    }
    const double w_power = std::sqrt(w_c * w_c + 2 * P * (t - t_c) / I);
    if (t > t_c + 2 * h && w_power < 590) {
      EXPECT_NEAR(w, w_power, 0.2) << "t = " << t;  // explicit torque: O(h)
    }
  }
  // the cut at the maximal speed: it never gets more than one step's gain past 600 rad/s
  EXPECT_GT(max_w, 600);
  EXPECT_LT(max_w, 600 + h * P / 600 / I * 1.01);
}

TEST(EngineSimple, NonPositiveKeysAreRefusedWithFileAndKey) {
  for (const char* key : {"\"Maximum Engine Torque\": 330", "\"Maximum Engine Power\": 110000",
                          "\"Maximum Engine Speed\": 600", "\"Motorshaft Inertia\": 0.5"}) {
    SCOPED_TRACE(key);
    std::string text = kEngine;
    const std::string k(key);
    const std::string name = k.substr(0, k.find(':'));
    text.replace(text.find(k), k.size(), name + ": -1");
    InlineConfig c(text);
    EXPECT_FALSE(c.config->instantiate());
    const Diagnostics& d = c.config->diagnostics();
    EXPECT_TRUE(d.contains("powertrain.json")) << d.to_string();
    EXPECT_TRUE(d.contains("/" + name.substr(1, name.size() - 2))) << d.to_string();
    EXPECT_TRUE(d.contains("got -1")) << d.to_string();
  }
  std::string text = kEngine;
  text.replace(text.find("\"Maximum Engine Power\": 110000,"), 31, "");
  InlineConfig c(text);
  EXPECT_FALSE(c.config->instantiate());
  EXPECT_TRUE(c.config->diagnostics().contains("Maximum Engine Power")) << c.config->diagnostics().to_string();
}

// Every corpus file naming EngineSimple validates without a diagnostic,
// builds and runs up a crankshaft at full throttle; the torque it reports
// is its file's closed form.
TEST(EngineSimple, EveryCorpusFileBuildsAndSteps) {
  if (!std::filesystem::is_directory(test::corpus_dir())) GTEST_SKIP() << "no Chrono vehicle data";
  int built = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::corpus_dir())) {
    if (entry.path().extension() != ".json") continue;
    const std::string rel = std::filesystem::relative(entry.path(), test::corpus_dir()).generic_string();
    test::LoadedConfig config(test::corpus_dir(), rel);
    if (config.diagnostics().has_errors() || !config.has_node()) continue;
    const ConfigValue* t = config.value().find("Template");
    if (!t || !t->is_string() || t->string() != "EngineSimple") continue;
    SCOPED_TRACE(rel);
    SubsystemPtr s = config.instantiate();
    ASSERT_TRUE(s) << config.diagnostics().to_string();
    EXPECT_TRUE(config.diagnostics().empty()) << config.diagnostics().to_string();
    auto& engine = static_cast<EngineSubsystem&>(*s);
    test::Rig rig;
    test::expect_ok(engine.initialize(rig.context()));
    const ShaftId load = rig.shaft("load", 10);
    rig.system.add_gear("couple", engine.crankshaft(), load, 1);
    rig.system.finalize();
    for (int i = 0; i < 100; ++i) {
      rig.system.clear_external_loads();
      test::expect_ok(engine.synchronize(rig.system.time(), {0, 1, 0, 0}));
      const double w = rig.system.shaft(engine.crankshaft()).speed;
      EXPECT_NEAR(engine.output_torque(), closed_form(config.value(), w, 1), 1e-9 * engine.output_torque());
      rig.system.step(1e-3);
    }
    EXPECT_GT(rig.system.shaft(load).speed, 0);
    ++built;
  }
  EXPECT_EQ(built, 8);
}

}  // namespace
}  // namespace motive
