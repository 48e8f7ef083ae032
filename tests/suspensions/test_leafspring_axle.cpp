// Suspension LeafspringAxle: every corpus file that names it validates with
// every key known, assembles and runs 1 s of wheel travel; the axle's
// vertical rate per wheel is the file's spring rate (the springs stand
// vertical: a motion ratio of 1), and the wheel load is k (l0 - l) by hand
// plus Chrono's stop forces (the files' minimum length exceeds their
// maximum: past both tables' ends they cancel, or, on the city bus, the bump
// stop pushes its table's last 125 kN at design); moving at constant speed the shock adds Chrono's degressive
// force c u / (1 + d u) (UT's shock stands vertical too); in opposite travel
// the camber is the axle's roll; the right wheel mirrors the left; the axle
// cannot be steered.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "axle_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;

constexpr const char* kFiles[] = {"ultra_tow/UT_LeafspringAxle.json", "uaz/suspension/UAZBUS_RearLeafspringAxle.json",
                                  "citybus/suspension/CityBus_LeafspringAxle.json"};

class LeafspringAxleCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

double number(const ConfigValue& c, const char* object, const char* key) { return c.find(object)->find(key)->number; }

TEST_F(LeafspringAxleCorpus, EveryFileValidatesAssemblesAndRunsOneSecond) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    const auto wave = [](double a) { return TimeFunction::table(Table1D({{0, 0}, {0.3, a}, {0.7, -a}, {1.0, 0}})); };
    AxleRig rig;
    rig.build(config, {wave(0.03), wave(-0.02)});
    if (HasFatalFailure()) return;
    EXPECT_EQ(rig.subsystem->built().bodies, 3);
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      rig.system.step(2.5e-3);
      worst = std::max(worst, rig.system.position_violation());
    }
    EXPECT_LT(worst, 1e-8);
  }
}

// Parallel travel of +-10 mm (inside the band where the files' stops
// cancel, and on the compression side for the city bus, whose stop pushes
// 125 kN at design and stiffens in rebound): load k (l0 - l) with l the
// spring's length, rate k.
TEST_F(LeafspringAxleCorpus, VerticalRateIsTheFilesSpringRate) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    const bool city = std::string(file).find("CityBus") != std::string::npos;
    const double lo = city ? 0.005 : -0.01, hi = city ? 0.015 : 0.01;
    const auto levels = [&] {
      return TimeFunction::table(Table1D({{0, 0}, {0.1, lo}, {0.4, lo}, {0.5, hi}, {0.8, hi}}));
    };
    AxleRig rig;
    rig.build(config, {levels(), levels()});
    if (HasFatalFailure()) return;
    const ConfigValue& v = config.value();
    const double k = number(v, "Spring", "Spring Coefficient"), l0 = number(v, "Spring", "Free Length");
    const Vec3 sc = test::vec3(v, "Spring", "Location Chassis"), sa = test::vec3(v, "Spring", "Location Axle");
    ASSERT_NEAR((sc - sa).normalized().z(), 1, 1e-12);  // vertical: the wheel's travel is the spring's
    const double l_design = (sc - sa).norm();
    double load[2];
    for (int j = 0; j < 2; ++j) {
      while (rig.system.time() < (j ? 0.78 : 0.38) - 1e-12) rig.system.step(2.5e-3);
      const double h = j ? hi : lo;
      // the stops: the city bus's bump stop is past its table's end at
      // design (0.5 m minimum, 0.3 m long) and pushes 125 kN; the others'
      // bump and rebound are both past their ends and cancel
      const double expected = k * (l0 - (l_design - h)) + (city ? 125000.0 : 0.0);
      load[j] = rig.system.reaction(*rig.plane[0]).force_W.z();
      EXPECT_NEAR(rig.system.reaction(*rig.plane[1]).force_W.z(), load[j], 1e-6 * std::abs(load[j]));
      EXPECT_NEAR(load[j], expected, 1e-6 * std::abs(expected) + 1e-3);
    }
    const double rate = (load[1] - load[0]) / (hi - lo);
    EXPECT_NEAR(rate, k, 0.02 * k);
    std::printf("%s: vertical rate %.1f N/m, spring %.1f N/m\n", file, rate, k);
  }
}

// The UT axle moved up and then down at 0.1 m/s: the shock (vertical,
// "Damping Coefficient" c, degressivities d_c = 3, d_e = 1 s/m) adds
// c u / (1 + d_c u) resisting compression and c u / (1 + d_e u) resisting
// extension (Chrono's DegressiveDamperForce).
TEST_F(LeafspringAxleCorpus, TheShockIsDegressiveAsChronosLaw) {
  const LoadedConfig config(test::corpus_dir(), "ultra_tow/UT_LeafspringAxle.json");
  const double u = 0.1;
  const auto path = [&] {
    return TimeFunction::table(Table1D({{0, 0}, {0.1, 0}, {0.3, 0.2 * u}, {0.4, 0.2 * u}, {0.6, 0}}));
  };
  AxleRig rig;
  rig.build(config, {path(), path()});
  if (HasFatalFailure()) return;
  const ConfigValue& v = config.value();
  const double k = number(v, "Spring", "Spring Coefficient"), l0 = number(v, "Spring", "Free Length");
  const double c = number(v, "Shock", "Damping Coefficient");
  const double dc = number(v, "Shock", "Degressivity Compression"), de = number(v, "Shock", "Degressivity Expansion");
  const double l_design =
      (test::vec3(v, "Spring", "Location Chassis") - test::vec3(v, "Spring", "Location Axle")).norm();
  for (const auto& [t, damper] : {std::pair{0.25, c * u / (1 + dc * u)}, std::pair{0.55, -c * u / (1 + de * u)}}) {
    while (rig.system.time() < t - 1e-12) rig.system.step(1e-3);
    const double h = rig.spindle(Side::Left).p_W.z() - test::vec3(v, "Spindle", "COM").z();
    const double expected = k * (l0 - (l_design - h)) + damper;
    EXPECT_NEAR(rig.system.reaction(*rig.plane[0]).force_W.z(), expected, 1e-3 * std::abs(damper)) << "t " << t;
  }
}

// Opposite travel: the wheels ride on the tube, so each camber is the roll
// from the wheel centres exactly; the right wheel mirrors the left.
TEST_F(LeafspringAxleCorpus, OppositeTravelCambersByTheRollAndTheSidesMirror) {
  const LoadedConfig config(test::corpus_dir(), "uaz/suspension/UAZBUS_RearLeafspringAxle.json");
  AxleRig rig;
  rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.2, 0.015}, {0.4, 0.015}})),
                     TimeFunction::table(Table1D({{0, 0}, {0.2, -0.015}, {0.4, -0.015}}))});
  if (HasFatalFailure()) return;
  for (int i = 0; i < 160; ++i) {
    rig.system.step(2.5e-3);
    const BodyKinematics &l = rig.spindle(Side::Left), &r = rig.spindle(Side::Right);
    const double roll = std::atan2(l.p_W.z() - r.p_W.z(), l.p_W.y() - r.p_W.y());
    EXPECT_NEAR(test::camber(l.R_WB.col(1), Side::Left), -roll, 1e-9);
    EXPECT_NEAR(test::camber(r.R_WB.col(1), Side::Right), roll, 1e-9);
    EXPECT_NEAR(test::toe(l.R_WB.col(1), Side::Left), test::toe(r.R_WB.col(1), Side::Right), 1e-9);
    EXPECT_NEAR(l.p_W.x(), r.p_W.x(), 1e-9);
  }
  EXPECT_GT(std::abs(test::camber(rig.spindle(Side::Left).R_WB.col(1), Side::Left)), 0.02);
}

TEST_F(LeafspringAxleCorpus, ItCannotBeSteered) {
  const LoadedConfig config(test::corpus_dir(), "uaz/suspension/UAZBUS_RearLeafspringAxle.json");
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(s) << d.to_string();
  System system;
  BodySpec c;
  c.name = "chassis";
  c.fixed = true;
  BuildContext ctx{system};
  ctx.attach_to = system.add_body(c);
  ctx.steering_link = ctx.attach_to;
  const Status st = s->initialize(ctx);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("a LeafspringAxle cannot be steered"), std::string::npos) << st.message;
}

std::string refusal_of(const std::string& from, const std::string& to) {
  std::ifstream in(test::corpus_dir() / "ultra_tow/UT_LeafspringAxle.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  test::TempFolder dir;
  dir.write("bad_leaf.json", text);
  const LoadedConfig config(dir.path(), "bad_leaf.json");
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  return d.to_string();
}

TEST_F(LeafspringAxleCorpus, BadSpringsAreRefusedNamingFileAndKey) {
  std::string m = refusal_of("\"Spring Coefficient\"", "\"Spring Coefficient Typo\"");
  EXPECT_EQ(m.rfind("bad_leaf.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Spring: missing required key \"Spring Coefficient\""), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension LeafspringAxle]"), std::string::npos) << m;
  // the shock's two ends at one point
  std::ifstream in(test::corpus_dir() / "ultra_tow/UT_LeafspringAxle.json");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t shock = text.find("\"Shock\"");
  ASSERT_NE(shock, std::string::npos);
  const std::string axle_end = "\"Location Axle\":";
  const std::size_t at = text.find(axle_end, shock);
  const std::size_t end = text.find(']', at);
  text.replace(at, end - at + 1, axle_end + " [0.0, 0.5, 0.2]");
  test::TempFolder dir;
  dir.write("bad_leaf.json", text);
  const LoadedConfig config(dir.path(), "bad_leaf.json");
  Diagnostics d;
  EXPECT_FALSE(test::registry().instantiate(config.node(), {}, config.data(), d));
  EXPECT_NE(d.to_string().find("/Shock/Location Axle: coincides with \"Location Chassis\""), std::string::npos)
      << d.to_string();
}

}  // namespace
}  // namespace motive
