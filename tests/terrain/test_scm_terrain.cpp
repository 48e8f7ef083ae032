// Terrain SCMTerrain as a whole: Chrono's SCM JSON read as it is, Motive's
// own config through the registry, bad soil parameters refused with file and
// JSON pointer, a body leaving the patch stopped with a clear message, and a
// rigid wheel rolling in a System leaving a rut as deep as the static
// sinkage of Wong's rigid-wheel analysis (Theory of Ground Vehicles, 4th
// ed., sec. 2.4.1: vertical equilibrium W = b int p(z(x)) dx over the front
// half of the contact, p Bekker's pressure), evaluated here by quadrature.
#include "support/chrono_data.h"
#include "support/subsystem_loader.h"
#include "support/temp_dir.h"
#include "scm_params.h"
#include "scm_terrain.h"

#include "motive/kernel/system.h"
#include "motive/registry/config_reader.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

namespace motive {
namespace {

using test_loader::Loaded;
using test_loader::load;
using test_loader::registry;

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

Loaded load_inline(const std::string& file, const std::string& text) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "motive_scm_terrain";
  fs::create_directories(dir);
  std::ofstream(dir / file) << text;
  return load(dir, file);
}

std::string soil_json(const std::string& stiffness, const std::string& friction_deg) {
  return R"({ "Name": "soil", "Type": "Terrain", "Template": "SCMTerrain",
  "Patch dimensions": { "Length": 4, "Width": 2 },
  "Grid spacing": 0.05,
  "Soil parameters": { "Bekker Kphi": 2e6, "Bekker Kc": 0, "Bekker n exponent": 1.1,
    "Mohr cohesive limit": 0, "Mohr friction limit": )" +
         friction_deg + R"(, "Janosi shear coefficient": 0.01,
    "Elastic stiffness": )" + stiffness + R"(, "Damping": 3e4 } })";
}

TEST(ScmTerrainParams, ReadsChronosScmJsonAsItIs) {
  const fs::path file = motive_test::chrono_data_dir() / "cosim/terrain/scm_soft.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no Chrono data at " << file;
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  Diagnostics d;
  const std::optional<ConfigValue> v = parse_json(text.str(), "scm_soft.json", d);
  ASSERT_TRUE(v) << d.to_string();
  const plugins::scm::Params p = plugins::scm::read_params(*v);
  EXPECT_EQ(p.length, 4);
  EXPECT_EQ(p.width, 1);
  EXPECT_EQ(p.spacing, 0.1);
  EXPECT_EQ(p.bekker_kphi, 2e6);
  EXPECT_EQ(p.bekker_kc, 0);
  EXPECT_EQ(p.bekker_n, 1.1);
  EXPECT_EQ(p.cohesion, 0);
  EXPECT_NEAR(p.friction_angle, kPi / 6, 1e-15);
  EXPECT_EQ(p.janosi_k, 0.01);
  EXPECT_EQ(p.elastic_stiffness, 4e7);
  EXPECT_EQ(p.damping, 3e4);
}

TEST(ScmTerrainParams, MotivesConfigLoadsThroughTheRegistry) {
  const Loaded l = load(fs::path(MOTIVE_CONFIGS), "terrain/scm_50x50.yaml");
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  EXPECT_DOUBLE_EQ(l.terrain()->height(3.3, -7.1), 0.0);
  EXPECT_TRUE(std::isnan(l.terrain()->height(25.5, 0)));
  EXPECT_NEAR(l.terrain()->friction(0, 0), std::tan(kPi / 6), 1e-15);
  const auto* scm = dynamic_cast<const plugins::SCMTerrain*>(l.subsystem.get());
  // the plugin's class lives in its own library: compare through the interface only
  (void)scm;
}

TEST(ScmTerrainParams, NegativeStiffnessAndFrictionAngleOutOfRangeNameFileAndPointer) {
  const Loaded l = load_inline("bad_soil.json", soil_json("-2e8", "95"));
  EXPECT_EQ(l.terrain(), nullptr);
  EXPECT_NE(l.messages.find("bad_soil.json"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("/Soil parameters/Elastic stiffness"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("/Soil parameters/Mohr friction limit"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("got -200000000"), std::string::npos) << l.messages;

  // the same checks in read_params itself (a config that bypassed the registry)
  Diagnostics d;
  const std::optional<ConfigValue> v = parse_json(soil_json("-2e8", "95"), "direct.json", d);
  ASSERT_TRUE(v);
  try {
    plugins::scm::read_params(*v);
    FAIL() << "accepted a negative stiffness";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("direct.json"), std::string::npos) << m;
    EXPECT_NE(m.find("/Soil parameters/Elastic stiffness: expected a number > 0 Pa/m, got -200000000"), std::string::npos)
        << m;
    EXPECT_NE(m.find("/Soil parameters/Mohr friction limit: expected a number in [0, 90) deg, got 95"),
              std::string::npos)
        << m;
  }
}

TEST(ScmTerrainParams, MissingKeyIsNamed) {
  Diagnostics d;
  std::string text = soil_json("2e8", "30");
  text.replace(text.find("\"Damping\": 3e4"), 14, "\"Dumping\": 3e4");
  const std::optional<ConfigValue> v = parse_json(text, "missing.json", d);
  ASSERT_TRUE(v);
  try {
    plugins::scm::read_params(*v);
    FAIL() << "accepted a missing damping";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("missing.json"), std::string::npos) << m;
    EXPECT_NE(m.find("/Soil parameters: missing required key \"Damping\""), std::string::npos) << m;
  }
}

TEST(ScmTerrainParams, BulldozingIsReadAndItsErosionAngleChecked) {
  Diagnostics d;
  std::string text = soil_json("2e8", "30");
  text.insert(text.rfind('}'), R"J(, "Bulldozing": { "Erosion Angle (deg)": 95, "Flow Factor": 0.8 })J");
  const std::optional<ConfigValue> bad = parse_json(text, "dozer.json", d);
  ASSERT_TRUE(bad) << d.to_string();
  try {
    plugins::scm::read_params(*bad);
    FAIL() << "accepted an erosion angle of 95 deg";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("dozer.json:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/Bulldozing/Erosion Angle (deg): expected a number in (0, 90) deg, got 95"),
              std::string::npos)
        << e.what();
  }
  text.replace(text.find("95"), 2, "40");
  const plugins::scm::Params p = plugins::scm::read_params(*parse_json(text, "dozer.json", d));
  EXPECT_TRUE(p.bulldozing);
  EXPECT_NEAR(p.erosion_angle, 40 * kPi / 180, 1e-15);
  EXPECT_EQ(p.flow_factor, 0.8);
  EXPECT_EQ(p.erosion_iterations, 3);
}

plugins::scm::Params wheel_soil() {
  plugins::scm::Params p;
  p.length = 6, p.width = 1, p.spacing = 0.01;
  p.bekker_kphi = 2e6, p.bekker_kc = 0, p.bekker_n = 1.1;
  p.cohesion = 0, p.friction_angle = kPi / 6, p.janosi_k = 0.01;
  p.elastic_stiffness = 2e8, p.damping = 3e4;
  return p;
}

TEST(ScmTerrain, BodyLeavingThePatchGetsAClearMessage) {
  plugins::SCMTerrain terrain(wheel_soil());
  System system;
  BodySpec ball;
  ball.name = "ball";
  ball.position_W = Vec3(3.2, 0, 0.2);  // past the patch's end at x = 3 m, down at the soil
  const BodyId id = system.add_body(ball);
  ContactShapeSpec s;
  s.name = "ball shape";
  s.body = id;
  s.shape = ContactShape::sphere(0.25);
  system.add_contact_shape(s);
  ASSERT_TRUE(terrain.initialize(BuildContext(system)).ok);
  system.finalize();
  const Status st = terrain.synchronize(0, {});
  ASSERT_FALSE(st.ok);
  EXPECT_NE(st.message.find("left the soil patch"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("'ball'"), std::string::npos) << st.message;
  EXPECT_TRUE(std::isnan(terrain.height(3.2, 0)));
}

// The sinkage z0 under a rigid wheel (radius R, width b, load W, speed v)
// from vertical equilibrium, after Wong sec. 2.4.1: W = b int p dx over the
// contact, in front of the lowest point Bekker's k z(x)^n (the soil yields),
// z(x) = z0 - (R - sqrt(R^2 - x^2)); behind it the soil springs back along the
// elastic stiffness Ke from p0 = k z0^n, p = p0 - Ke (R - sqrt(R^2 - x^2)),
// until it leaves the wheel (Wong's analysis takes Ke infinite: no rear
// contact); both plus damping c times the rim's vertical speed v x/sqrt(R^2 - x^2).
// The rut left behind is z0 - p0 / Ke.
struct WheelSinkage {
  double z0, rut;
};
WheelSinkage wheel_sinkage(double W, double R, double b, double v, const plugins::scm::Params& s) {
  const double k = s.bekker_kphi, n = s.bekker_n, Ke = s.elastic_stiffness, c = s.damping;
  auto simpson = [](auto&& f, double a, double e) {
    const int m = 4000;
    double sum = 0;
    for (int i = 0; i <= m; ++i) sum += (i == 0 || i == m ? 1 : (i % 2 ? 4 : 2)) * f(a + (e - a) * i / m);
    return sum * (e - a) / m / 3;
  };
  auto drop = [&](double x) { return R - std::sqrt(R * R - x * x); };
  auto rate = [&](double x) { return v * x / std::sqrt(R * R - x * x); };
  auto load = [&](double z0) {
    const double x0 = std::sqrt(2 * R * z0 - z0 * z0);
    const double p0 = k * std::pow(z0, n);
    const double front = simpson([&](double x) { return k * std::pow(std::max(0.0, z0 - drop(x)), n) + c * rate(x); },
                                 0, x0);
    const double x_rear = std::sqrt(2 * R * p0 / Ke);
    const double rear =
        simpson([&](double x) { return std::max(0.0, p0 - Ke * drop(x) - c * rate(x)); }, 0, x_rear);
    return b * (front + rear);
  };
  double lo = 1e-6, hi = 0.3;
  for (int it = 0; it < 100; ++it) (load(0.5 * (lo + hi)) > W ? hi : lo) = 0.5 * (lo + hi);
  const double z0 = 0.5 * (lo + hi);
  return {z0, z0 - k * std::pow(z0, n) / Ke};
}

// A wheel's cylinder (radius R, width) on body w, its axis along the body's y.
void add_wheel_shape(System& system, BodyId w, double R, double width) {
  ContactShapeSpec tire;
  tire.name = "tire";
  tire.body = w;
  tire.shape = ContactShape::cylinder(R, width / 2);
  tire.shape.R_BS = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
  system.add_contact_shape(tire);
}

TEST(ScmTerrain, RollingRigidWheelLeavesARutOfTheStaticSinkage) {
  const plugins::scm::Params soil = wheel_soil();
  plugins::SCMTerrain terrain(soil);
  System system;
  system.set_gravity(Vec3(0, 0, -9.81));
  const double R = 0.5, width = 0.2, v = 1.0, m_slider = 20, m_wheel = 80;
  const double W = (m_slider + m_wheel) * 9.81;
  // the wheel's edges lie midway between node lines: 20 nodes across its 0.2 m
  const Vec3 start(-2.5, 0.005, R + 0.002);
  BodySpec carriage{"carriage", 1, Mat3::Identity(), start};
  BodySpec slider{"slider", m_slider, Mat3::Identity(), start};
  BodySpec wheel{"wheel", m_wheel, Vec3(5, 10, 5).asDiagonal(), start};
  const BodyId c = system.add_body(carriage), s = system.add_body(slider), w = system.add_body(wheel);
  system.add_linear_actuator("tow", kGround, c, frame_from_z_axis(start, Vec3::UnitX()), TimeFunction::ramp(0, v));
  system.add_prismatic("vertical", c, s, frame_from_z_axis(start, Vec3::UnitZ()));
  system.add_revolute("axle", s, w, frame_from_z_axis(start, Vec3::UnitY()));
  for (BodyId b : {c, s}) system.set_body_velocity(b, Vec3(v, 0, 0), Vec3::Zero());
  system.set_body_velocity(w, Vec3(v, 0, 0), Vec3(0, v / R, 0));
  add_wheel_shape(system, w, R, width);
  ASSERT_TRUE(terrain.initialize(BuildContext(system)).ok);
  system.finalize();
  const double h = 1e-3;
  for (int k = 0; k < 4000; ++k) {
    system.clear_external_loads();
    const Status st = terrain.synchronize(system.time(), {});
    ASSERT_TRUE(st.ok) << st.message;
    system.step(h);
  }
  // the rut left behind, on the centre nodes of the track, away from the drop at the start
  double sum = 0;
  int count = 0;
  const auto& g = terrain.soil();
  for (int i = 0; i <= g.nx(); ++i) {
    if (g.x_of(i) < -0.5 || g.x_of(i) > 0.5) continue;
    for (int j = 0; j <= g.ny(); ++j) {
      if (std::abs(g.y_of(j) - 0.005) > 0.05) continue;
      const plugins::scm::SoilNode* n = g.node(i, j);
      ASSERT_NE(n, nullptr);
      sum += n->plastic_sinkage, ++count;
    }
  }
  const double rut = sum / count;
  const double expected = wheel_sinkage(W, R, width, v, soil).rut;
  std::cout << "rut " << rut << " m, hand calculation " << expected << " m, wheel at x = "
            << system.body(w).p_W.x() << " m\n";
  EXPECT_NEAR(rut, expected, 0.03 * expected);
  // the soil carries the wheel
  EXPECT_NEAR(terrain.last_loads()[0].force_W.z(), W, 0.05 * W);
}

// A wheel at rest on the soil at the vehicle step (2 ms): the soil's
// elastic stiffness under it (Ke x contact area, 1e7 N/m for 100 kg) would
// make an explicit load ring (h omega = 0.6, unilateral: hopping), so the soil
// enters the iteration matrix; statics then holds each step: the soil
// carries the weight (2 %) and the load stays on the wheel.
TEST(ScmTerrain, WheelAtRestOnTheSoilIsCarriedEveryStepAtTheVehicleStep) {
  const plugins::scm::Params soil = wheel_soil();
  plugins::SCMTerrain terrain(soil);
  System system;
  system.set_gravity(Vec3(0, 0, -9.81));
  const double R = 0.5, width = 0.2, m_wheel = 100;
  const double W = m_wheel * 9.81;
  const Vec3 start(0, 0.005, R + 0.002);
  BodySpec wheel{"wheel", m_wheel, Vec3(5, 10, 5).asDiagonal(), start};
  const BodyId w = system.add_body(wheel);
  system.add_prismatic("vertical", kGround, w, frame_from_z_axis(start, Vec3::UnitZ()));
  add_wheel_shape(system, w, R, width);
  ASSERT_TRUE(terrain.initialize(BuildContext(system)).ok);
  system.finalize();
  double lowest = INFINITY, highest = 0;
  for (int k = 0; k < 1000; ++k) {
    system.clear_external_loads();
    ASSERT_TRUE(terrain.synchronize(system.time(), {}).ok);
    system.step(2e-3);
    if (k < 500) continue;  // settled after 1 s
    const double Fz = terrain.last_loads()[0].force_W.z();
    lowest = std::min(lowest, Fz), highest = std::max(highest, Fz);
  }
  std::cout << "wheel at rest: soil load " << lowest << " .. " << highest << " N, weight " << W << " N\n";
  EXPECT_NEAR(lowest, W, 0.02 * W);
  EXPECT_NEAR(highest, W, 0.02 * W);
}

}  // namespace
}  // namespace motive
