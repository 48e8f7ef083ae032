// MFTire and PacejkaTire through the registry on a wheel in a System, from
// every corpus file that names them (generic/tire/MagicFormula{52,61,62}
// _Parameters.json, hmmwv/tire/HMMWV_PacejkaTire.json): each builds without
// a diagnostic, carries the rig's static load at the deflection the file's
// spring gives (a hand calculation from the file's numbers), brakes a wheel
// spun on the spot and holds back a sideways slide (the signs).  The finite
// element tires of the corpus (ANCFTire, FEATire, ReissnerTire) are refused
// with a message naming the file and the elements Motive lacks.
#include "tire_rig_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace motive {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = MOTIVE_CHRONO_DATA;

struct CorpusTire {
  const char* file;
  const char* template_name;
  double R0;          // UNLOADED_RADIUS, m
  double Cz;          // VERTICAL_STIFFNESS, N/m
  double Fz0;         // FNOMIN, N
  double Q_FZ2;       // MF 6.1 quadratic spring term (0: linear)
  // the rig's step: HMMWV_pacejka.tir's spring (2.1 MN/m, 1.6 % of critical
  // damping on the rig) gains energy from the force held over a 1 ms step
  // (explicit coupling, h omega = 0.07), so it runs at 0.25 ms
  double h = 1e-3;    // s
};

// the numbers as the files give them
const CorpusTire kTires[] = {
    {"generic/tire/MagicFormula52_Parameters.json", "MFTire", 0.4, 463000, 9416.6, 0},
    {"generic/tire/MagicFormula61_Parameters.json", "MFTire", 0.3943, 314931.2969, 6752, 20.7558},
    {"generic/tire/MagicFormula62_Parameters.json", "MFTire", 0.3943, 314931.2969, 6752, 20.7558},
    {"hmmwv/tire/HMMWV_PacejkaTire.json", "PacejkaTire", 0.461, 2.1e6, 4850, 0, 2.5e-4},
};

// The deflection at which the spring carries W: linear W / Cz, or the
// MF 6.1 quadratic Fz = Fz0 (q1 x + q2 x^2), x = rho / R0,
// q1 = sqrt((Cz R0 / Fz0)^2 - 4 q2) (MF-Tyre 6.1 vertical force at the
// nominal pressure), solved for x.
double static_deflection(const CorpusTire& t, double W) {
  if (t.Q_FZ2 == 0) return W / t.Cz;
  const double c = t.Cz * t.R0 / t.Fz0, q1 = std::sqrt(c * c - 4 * t.Q_FZ2);
  const double x = (-q1 + std::sqrt(q1 * q1 + 4 * t.Q_FZ2 * W / t.Fz0)) / (2 * t.Q_FZ2);
  return x * t.R0;
}

class CorpusTireOnRig : public tire_rig::TirePluginRig, public ::testing::WithParamInterface<CorpusTire> {
 protected:
  void SetUp() override {
    if (!fs::exists(kCorpus)) GTEST_SKIP() << "Chrono's vehicle data not at " << kCorpus;
    load_tire(kCorpus, GetParam().file);
  }
};

TEST_P(CorpusTireOnRig, CarriesTheStaticLoadAtTheFilesDeflection) {
  const CorpusTire& t = GetParam();
  EXPECT_EQ(tree_.nodes()[0].template_name, t.template_name);
  EXPECT_EQ(tire_->num_states(), 3);  // the two slips, the vehicle step
  EXPECT_DOUBLE_EQ(tire().unloaded_radius(), t.R0);
  const double W = (400 + 37.6) * 9.81;
  const double dz = static_deflection(t, W);
  build_sled_rig(t.R0 - dz + 0.0005, 400, 0);
  run(1.0, t.h);
  // mean height over 2 s: the files' damping is light, the wheel rings
  double sum = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    run(1e-3, t.h);
    sum += system_.body(wheel_).p_W.z();
  }
  EXPECT_NEAR(sum / n, t.R0 - dz, 0.02 * dz);
  EXPECT_TRUE(tire().report().in_contact);
}

// At its static deflection, a wheel spun at 5 rad/s on the spot is braked
// below 1 rad/s within a second by the tire's Fx.
TEST_P(CorpusTireOnRig, SpinOnTheSpotIsBrakedByTheTire) {
  const CorpusTire& t = GetParam();
  build_sled_rig(t.R0 - static_deflection(t, (400 + 37.6) * 9.81), 400, 5.0);
  run(1.0, t.h);
  EXPECT_LT(std::fabs(system_.body(wheel_).w_B.y()), 1.0);
}

// At its static deflection, moving to the left of its heading at 1 m/s
// (vy > 0): Fy < 0 stops the slide after the sled slid some way; what is
// left after 2 s is the sled ringing on the lightly damped tread spring of
// the slip state (pac02_tire.h), below a fifth of the initial speed (4 % of
// its kinetic energy).
TEST_P(CorpusTireOnRig, SidewaysSlideIsHeldBackByFy) {
  const CorpusTire& t = GetParam();
  build_sled_rig(t.R0 - static_deflection(t, (400 + 37.6) * 9.81), 400, 0, 1.0);
  run(0.05, t.h);
  EXPECT_LT(tire().report().force_K.y(), 0);
  double y_max = 0;
  for (int i = 0; i < 500; ++i) {
    run(1e-3, t.h);
    y_max = std::max(y_max, system_.body(sled_).p_W.y());
  }
  EXPECT_GT(y_max, 0.02);  // it slid some way first
  run(1.5, t.h);
  double vy_max = 0;
  for (int i = 0; i < 500; ++i) {
    run(1e-3, t.h);
    vy_max = std::max(vy_max, std::fabs(system_.body(sled_).v_W.y()));
  }
  EXPECT_LT(vy_max, 0.2);
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusTireOnRig, ::testing::ValuesIn(kTires), [](const auto& info) {
  std::string n = fs::path(info.param.file).stem().string();
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

// The finite element tires: instantiating one is an error that names the
// template, the file and the missing elements.
class FiniteElementTire : public ::testing::TestWithParam<const char*> {};

TEST_P(FiniteElementTire, IsRefusedNamingTheFileAndTheElementsNeeded) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << "Chrono's vehicle data not at " << kCorpus;
  const DataPath data = DataPath::standard({kCorpus}, false);
  PluginRegistry registry{{MOTIVE_TEST_PLUGIN_DIR}};
  Diagnostics d;
  registry.discover(d);
  ASSERT_FALSE(d.has_errors()) << d.to_string();
  ConfigTree tree = ConfigTree::load(GetParam(), data, d, false);
  ASSERT_EQ(tree.nodes().size(), 1u) << d.to_string();
  Diagnostics v;
  SubsystemPtr tire = registry.instantiate(tree.nodes()[0], {}, data, v);
  EXPECT_FALSE(tire);
  ASSERT_TRUE(v.has_errors());
  const std::string message = v.to_string();
  EXPECT_NE(message.find("is a finite element tire"), std::string::npos) << message;
  EXPECT_NE(message.find("finite elements"), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam()), std::string::npos) << message;
  EXPECT_NE(message.find(tree.nodes()[0].template_name), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Corpus, FiniteElementTire,
                         ::testing::Values("Polaris/Polaris_ANCF4Tire_Lumped.json",
                                           "Polaris/Polaris_ANCF8Tire_Lumped.json", "hmmwv/tire/HMMWV_ANCF4Tire.json",
                                           "hmmwv/tire/HMMWV_ANCF4Tire_Lumped.json", "hmmwv/tire/HMMWV_ANCF8Tire.json",
                                           "hmmwv/tire/HMMWV_ANCF8Tire_Lumped.json", "hmmwv/tire/HMMWV_FEATire.json",
                                           "hmmwv/tire/HMMWV_ReissnerTire.json", "cosim/tire/ReissnerTire.json",
                                           "cosim/tire/ReissnerTire_lugs.json"));

}  // namespace
}  // namespace motive
