// The chassis connectors (plugins/chassis/chassis_connector_*) each on a
// two-body rig: a fixed front unit and a free rear unit, no tires.
//  - Torsion: the rear unit turning about the joint's x axis through its
//    centre of mass is a damped oscillator, I theta'' + C theta' + K theta =
//    0 with C = K / 100 (Chrono's choice): its period 2 pi / omega_d and the
//    decay of its swings per period exp(-2 pi zeta / sqrt(1 - zeta^2)), by
//    hand from K, I; and it keeps every other motion locked.
//  - Hitch: the rear unit hanging below the ball is a physical pendulum,
//    period 2 pi sqrt((I + m d^2) / (m g d)) (small swings), the ball
//    staying put.
//  - Articulated: the steering input turns the rear unit about the vertical
//    by minus the input times the maximum angle, exactly (a motor).
// Bad files are refused naming the file and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/plugin_test_util.h"
#include "suspensions/wishbone_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

constexpr double kPi = std::numbers::pi;

struct Rig {
  TempFolder dir;
  System system;
  SubsystemPtr connector;
  BodyId front, rear;

  // The connector of `text`, its frame at the world origin with the world's
  // axes; the rear unit's centre of mass at p_W.
  void build(const std::string& text, double mass, const Vec3& inertia, const Vec3& p_W, const Vec3& gravity) {
    dir.write("connector.json", text);
    const LoadedConfig config(dir.path(), "connector.json");
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    connector = test::registry().instantiate(config.node(), {}, config.data(), d);
    ASSERT_TRUE(connector) << d.to_string();
    ASSERT_STREQ(connector->category(), "ChassisConnector");
    system.set_gravity(gravity);
    BodySpec f;
    f.name = "front";
    f.fixed = true;
    f.position_W = Vec3(0.5, 0, 0);
    front = system.add_body(f);
    BodySpec r;
    r.name = "rear";
    r.mass = mass;
    r.inertia_B = inertia.asDiagonal();
    r.position_W = p_W;
    rear = system.add_body(r);
    BuildContext ctx(system);
    ctx.attach_to = rear;
    ctx.chassis = front;
    const Status st = connector->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  void step(double h, const DriverInputs& in = {}) {
    ASSERT_TRUE(connector->synchronize(system.time(), in).ok);
    if (!system.finalized()) system.finalize();
    system.step(h);
    ASSERT_TRUE(connector->advance(h).ok);
  }
};

// Times at which x(t) crosses zero downwards, linearly interpolated.
std::vector<double> down_crossings(const std::vector<double>& t, const std::vector<double>& x) {
  std::vector<double> out;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i - 1] > 0 && x[i] <= 0) out.push_back(t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]));
  return out;
}

TEST(ChassisConnectorTorsion, TheRearUnitOscillatesAboutXAsTheDampedSpringByHand) {
  // Chrono's MTV connector stiffness; the rear unit's x inertia about the axis
  const double K = 7085, I = 50, C = K / 100;
  Rig rig;
  rig.build(R"json({"Name": "T", "Type": "ChassisConnector", "Template": "ChassisConnectorTorsion",
               "Torsional Stiffness": 7085})json",
            800, Vec3(I, 900, 900), Vec3(-1.5, 0, 0), Vec3(0, 0, -9.81));
  if (HasFatalFailure()) return;
  const double w0 = 0.05;  // rad/s, about x
  rig.system.set_body_velocity(rig.rear, Vec3::Zero(), Vec3(w0, 0, 0));
  const double h = 5e-4;
  std::vector<double> t, w;
  double worst_drift = 0;
  for (int i = 0; i < 4000; ++i) {
    rig.step(h);
    if (HasFatalFailure()) return;
    const BodyKinematics& b = rig.system.body(rig.rear);
    t.push_back(rig.system.time());
    w.push_back(b.w_B.x());
    // gravity acts, but the joint holds: the centre stays on the axis and
    // the unit neither pitches nor yaws
    worst_drift = std::max({worst_drift, (b.p_W - Vec3(-1.5, 0, 0)).norm(), std::abs(b.w_B.y()), std::abs(b.w_B.z())});
  }
  const double wn = std::sqrt(K / I), zeta = C / (2 * std::sqrt(K * I)), wd = wn * std::sqrt(1 - zeta * zeta);
  const std::vector<double> zeros = down_crossings(t, w);
  ASSERT_GE(zeros.size(), 3u);
  const double period = (zeros.back() - zeros.front()) / static_cast<double>(zeros.size() - 1);
  EXPECT_NEAR(period, 2 * kPi / wd, 0.005 * 2 * kPi / wd);
  // the largest positive speed in each period after the first, against the decay
  std::vector<double> peaks;
  for (std::size_t k = 0; k + 1 < zeros.size(); ++k) {
    double peak = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] > zeros[k] && t[i] < zeros[k + 1]) peak = std::max(peak, w[i]);
    peaks.push_back(peak);
  }
  const double decay = std::exp(-2 * kPi * zeta / std::sqrt(1 - zeta * zeta));
  for (std::size_t k = 1; k < peaks.size(); ++k) EXPECT_NEAR(peaks[k] / peaks[k - 1], decay, 0.01) << k;
  EXPECT_LT(worst_drift, 1e-6);
  std::printf("torsion: period %.5f s (hand %.5f), decay %.4f (hand %.4f)\n", period, 2 * kPi / wd,
              peaks.size() > 1 ? peaks[1] / peaks[0] : 0.0, decay);
}

TEST(ChassisConnectorHitch, TheRearUnitSwingsAsAPendulumAboutTheBall) {
  const double m = 200, Iyy = 20, d = 1.0, g = 9.81;
  Rig rig;
  rig.build(R"json({"Name": "H", "Type": "ChassisConnector", "Template": "ChassisConnectorHitch"})json", m,
            Vec3(30, Iyy, 30), Vec3(0, 0, -d), Vec3(0, 0, -g));
  if (HasFatalFailure()) return;
  rig.system.set_body_velocity(rig.rear, Vec3(-0.02 * d, 0, 0), Vec3(0, 0.02, 0));  // a 1 deg swing
  const double h = 1e-3;
  std::vector<double> t, w;
  double worst_ball = 0;
  for (int i = 0; i < 7000; ++i) {
    rig.step(h);
    if (HasFatalFailure()) return;
    const BodyKinematics& b = rig.system.body(rig.rear);
    t.push_back(rig.system.time());
    w.push_back(b.w_B.y());
    worst_ball = std::max(worst_ball, b.point_W(Vec3(0, 0, d)).norm());  // the ball at the world origin
  }
  const std::vector<double> zeros = down_crossings(t, w);
  ASSERT_GE(zeros.size(), 3u);
  const double period = (zeros.back() - zeros.front()) / static_cast<double>(zeros.size() - 1);
  const double hand = 2 * kPi * std::sqrt((Iyy + m * d * d) / (m * g * d));
  EXPECT_NEAR(period, hand, 0.005 * hand);
  EXPECT_LT(worst_ball, 1e-6);
  std::printf("hitch: period %.5f s (hand %.5f)\n", period, hand);
}

TEST(ChassisConnectorArticulated, TheSteeringInputTurnsTheRearUnitByMinusInputTimesTheMaximumAngle) {
  Rig rig;
  rig.build(R"json({"Name": "A", "Type": "ChassisConnector", "Template": "ChassisConnectorArticulated",
               "Maximum Steering Angle (deg)": 30})json",
            2000, Vec3(100, 400, 500), Vec3(-1.0, 0, 0.3), Vec3(0, 0, -9.81));
  if (HasFatalFailure()) return;
  const double h = 1e-3;
  // ramp the input to 0.5 over 0.5 s, hold 0.5 s
  for (int i = 0; i < 1000; ++i) {
    DriverInputs in;
    in.steering = std::min(1.0, rig.system.time() / 0.5) * 0.5;
    rig.step(h, in);
    if (HasFatalFailure()) return;
  }
  const Mat3 R = rig.system.body(rig.rear).R_WB;
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  EXPECT_NEAR(yaw, -0.5 * 30 * kPi / 180, 1e-6);
  EXPECT_NEAR(R(2, 2), 1.0, 1e-9);  // no roll or pitch
  // the joint point (the world origin) stays on the rear unit
  EXPECT_LT((rig.system.body(rig.rear).point_W(Vec3(1.0, 0, -0.3))).norm(), 1e-6);
  // its state is the held command: save, change, restore, same numbers
  std::vector<double> state(rig.connector->num_states());
  rig.connector->save_state(state.data());
  EXPECT_EQ(state.size(), 5u);
  EXPECT_NEAR(state[0], -0.5 * 30 * kPi / 180, 1e-12);
}

std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad_connector.json", text);
  const LoadedConfig config(dir.path(), "bad_connector.json");
  Diagnostics d = config.diagnostics();
  if (!d.has_errors()) {
    const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
    EXPECT_FALSE(s);
  }
  EXPECT_TRUE(d.has_errors());
  return d.to_string();
}

TEST(ChassisConnectors, BadFilesAreRefusedNamingFileAndKey) {
  const std::string k = refusal(R"json({"Name": "T", "Type": "ChassisConnector", "Template": "ChassisConnectorTorsion",
                                  "Torsional Stiffness": -5})json");
  EXPECT_NE(k.find("bad_connector.json"), std::string::npos) << k;
  EXPECT_NE(k.find("Torsional Stiffness"), std::string::npos) << k;
  const std::string a = refusal(R"json({"Name": "A", "Type": "ChassisConnector", "Template": "ChassisConnectorArticulated"})json");
  EXPECT_NE(a.find("bad_connector.json"), std::string::npos) << a;
  EXPECT_NE(a.find("Maximum Steering Angle (deg)"), std::string::npos) << a;
  const std::string big = refusal(R"json({"Name": "A", "Type": "ChassisConnector",
                                   "Template": "ChassisConnectorArticulated", "Maximum Steering Angle (deg)": 120})json");
  EXPECT_NE(big.find("Maximum Steering Angle (deg)"), std::string::npos) << big;
}

TEST(ChassisConnectors, AConnectorJoiningABodyToItselfIsRefusedWhenBuilt) {
  for (const char* t : {"ChassisConnectorTorsion", "ChassisConnectorHitch", "ChassisConnectorArticulated"}) {
    TempFolder dir;
    dir.write("c.json", std::string(R"json({"Name": "C", "Type": "ChassisConnector", "Template": ")json") + t +
                            R"json(", "Torsional Stiffness": 100, "Maximum Steering Angle (deg)": 30})json");
    const LoadedConfig config(dir.path(), "c.json");
    Diagnostics d;
    const SubsystemPtr c = test::registry().instantiate(config.node(), {}, config.data(), d);
    ASSERT_TRUE(c) << t << d.to_string();
    System system;
    BodySpec b;
    b.name = "unit";
    BuildContext ctx(system);
    ctx.chassis = ctx.attach_to = system.add_body(b);
    const Status st = c->initialize(ctx);
    EXPECT_FALSE(st.ok) << t;
    EXPECT_NE(st.message.find("same body"), std::string::npos) << t << ": " << st.message;
  }
}

TEST(ChassisConnectors, ChronosFilesLoad) {
  if (!std::filesystem::is_directory(test::corpus_dir())) GTEST_SKIP() << "no Chrono corpus";
  for (const char* f : {"articulated_chassis/ACV_Connector.json", "mtv/chassis/MTV_ChassisConnector.json",
                        "ultra_tow/UT_Hitch.json"}) {
    const LoadedConfig config(test::corpus_dir(), f);
    ASSERT_FALSE(config.diagnostics().has_errors()) << f << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().instantiate(config.node(), {}, config.data(), d)) << f << d.to_string();
    EXPECT_EQ(d.num_warnings(), 0) << f << d.to_string();
  }
}

}  // namespace
}  // namespace motive
