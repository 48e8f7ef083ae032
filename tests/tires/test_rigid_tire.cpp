// The RigidTire plugin through the registry, on a wheel in a System over a
// RigidTerrain whose patch becomes kernel contact geometry: the corpus's
// RigidTire files load as they are; a cylinder tire carries its load at the
// Hertz penetration (two rim points, Johnson 1985 eq. 4.23) and reports it;
// a driven wheel accelerates as T r / (I + m r^2) without slip; a side force
// drifts it at the speed of Chrono's viscous tangential law; Motive's mesh
// tire carries its load; bad input names the file and key.
#include "support/chrono_data.h"
#include "support/subsystem_loader.h"
#include "support/temp_dir.h"
#include "motive/kernel/system.h"
#include "motive/plugin_api/subsystem.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace motive {
namespace {

using test_loader::Loaded;
using test_loader::load;
using test_loader::registry;

namespace fs = std::filesystem;

constexpr double kG = 9.81;

Loaded load_inline(const std::string& file, const std::string& text) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "motive_rigid_tire";
  fs::create_directories(dir);
  std::ofstream(dir / file) << text;
  return load({dir, fs::path(MOTIVE_CONFIGS)}, file);
}

const char* kTerrain = R"({ "Name": "flat", "Type": "Terrain", "Template": "RigidTerrain",
  "Patches": [ { "Location": [0, 0, 0], "Geometry": { "Dimensions": [100, 20, 2] },
                 "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.2,
                                       "Properties": { "Young Modulus": 3e7, "Poisson Ratio": 0.25 } } } ] })";

std::string tire_json(const std::string& modulus, const std::string& extra = "") {
  return R"({ "Name": "rig tire", "Type": "Tire", "Template": "RigidTire",
    "Radius": 0.467, "Width": 0.254, "Mass": 37.6, "Inertia": [3.84, 6.69, 3.84],
    "Contact Material": { "Coefficient of Friction": 0.9, "Coefficient of Restitution": 0.1,
                          "Properties": { "Young Modulus": )" + modulus + R"(, "Poisson Ratio": 0.3 } } )" + extra + "}";
}

// A free wheel (tire mass and inertia) on the flat terrain, centre at z0,
// rolling forward at speed v (omega = v / r).
struct Rig {
  System system;
  SubsystemPtr terrain, tire;
  BodyId wheel;

  Rig(SubsystemPtr tire_subsystem, double z0, double v) : tire(std::move(tire_subsystem)) {
    Loaded t = load_inline("terrain.json", kTerrain);
    terrain = t.subsystem;
    EXPECT_TRUE(terrain) << t.messages;
    auto& tr = static_cast<TireSubsystem&>(*tire);
    BodySpec w;
    w.name = "wheel";
    w.mass = tr.mass();
    w.inertia_B = tr.inertia().asDiagonal();
    w.position_W = Vec3(0, 0, z0);
    w.velocity_W = Vec3(v, 0, 0);
    w.angular_velocity_B = Vec3(0, v / tr.unloaded_radius(), 0);
    wheel = system.add_body(w);
    EXPECT_TRUE(terrain->initialize(BuildContext(system)).ok);
    BuildContext ctx(system);
    ctx.attach_to = wheel;
    const Status s = tire->initialize(ctx);
    EXPECT_TRUE(s.ok) << s.message;
    tr.set_terrain(static_cast<const TerrainSubsystem*>(terrain.get()));
    system.finalize();
  }
  TireSubsystem& t() { return static_cast<TireSubsystem&>(*tire); }
  void run(double seconds, double torque = 0, double h = 2e-3) {
    const int n = static_cast<int>(std::lround(seconds / h));
    for (int i = 0; i < n; ++i) {
      system.clear_external_loads();
      if (torque != 0) system.add_external_torque(wheel, system.body(wheel).R_WB.col(1) * torque);
      ASSERT_TRUE(t().synchronize(system.time(), {}).ok);
      system.step(h);
      ASSERT_TRUE(t().advance(h).ok);
    }
    ASSERT_TRUE(t().synchronize(system.time(), {}).ok);
  }
};

double effective_modulus(double E1, double nu1, double E2, double nu2) {
  return 1 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
}

TEST(RigidTire, CorpusFilesLoadAsTheyAre) {
  const fs::path corpus = motive_test::chrono_data_dir();
  if (!fs::exists(corpus)) GTEST_SKIP() << "no Chrono vehicle data at " << corpus;
  int cylinders = 0;
  for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("\"RigidTire\"") == std::string::npos) continue;
    const Loaded l = load({corpus}, fs::relative(entry.path(), corpus).string());
    if (text.find("\"Contact Mesh\"") == std::string::npos) {
      EXPECT_TRUE(l.subsystem) << entry.path() << ": " << l.messages;
      ++cylinders;
    } else {
      // the corpus ships no OBJ meshes: refused naming the file and key
      EXPECT_FALSE(l.subsystem) << entry.path();
      EXPECT_NE(l.messages.find("cannot find the"), std::string::npos) << l.messages;
      EXPECT_NE(l.messages.find("/Contact Mesh/Mesh Filename"), std::string::npos) << l.messages;
    }
  }
  EXPECT_GE(cylinders, 10);
}

// Static load: two rim points of a cylinder on a plane, each
// m g / 2 = 4/3 E* sqrt(r) d^(3/2) (kernel's Hertz law; E* of tire and terrain).
TEST(RigidTire, CylinderCarriesItsLoadAtTheHertzPenetration) {
  Loaded l = load_inline("tire.json", tire_json("2e7"));
  ASSERT_TRUE(l.subsystem) << l.messages;
  Rig rig(l.subsystem, 0.467, 0);
  rig.run(2.0);
  const double E = effective_modulus(2e7, 0.3, 3e7, 0.25);
  const double m = 37.6, r = 0.467;
  const double d = std::pow(3 * (m * kG / 2) / (4 * E * std::sqrt(r)), 2.0 / 3.0);
  EXPECT_NEAR(r - rig.system.body(rig.wheel).p_W.z(), d, 1e-3 * d);
  const TireSubsystem::Report rep = rig.t().report();
  EXPECT_TRUE(rep.in_contact);
  EXPECT_NEAR(rep.force_K.z(), m * kG, 1e-4 * m * kG);
  EXPECT_NEAR(rep.deflection, d, 0.02 * d);
  EXPECT_NEAR(rep.point_W.z(), -d / 2, 0.1 * d);  // midway between the surfaces
}

// A wheel driven by a torque T rolls without slip: a = T r / (I + m r^2).
TEST(RigidTire, DrivenWheelAcceleratesWithoutSlip) {
  Loaded l = load_inline("tire.json", tire_json("2e7"));
  ASSERT_TRUE(l.subsystem) << l.messages;
  Rig rig(l.subsystem, 0.465, 2.0);
  rig.run(0.5);
  const double T = 150, m = 37.6, r = 0.467, I = 6.69;
  const double v0 = rig.system.body(rig.wheel).v_W.x();
  rig.run(1.0, T);
  const BodyKinematics& b = rig.system.body(rig.wheel);
  const double a = b.v_W.x() - v0;
  // rolling radius: the centre height (the contact is at the rim's lowest point)
  const double r_roll = b.p_W.z();
  EXPECT_NEAR(a, T * r / (I + m * r * r), 0.01 * T * r / (I + m * r * r));
  EXPECT_NEAR(b.w_W().y() * r_roll, b.v_W.x(), 0.01 * b.v_W.x());
  EXPECT_NEAR(rig.t().report().force_K.x(), m * a, 0.05 * m * a);  // the traction drives the wheel
}

// Chrono's SMC tangential law (the RigidTire's, FrictionLaw::SmcOneStep): a
// side force F below mu m g at the ground makes the wheel drift sideways at
// F / (2 c_t), c_t = k_t h + g_t per rim point, from Fleischmann TR-2015-06's
// formulas with the rim load m g / 2 (Hertz penetration, R = r).
TEST(RigidTire, SideForceDriftsAtChronosViscousSpeed) {
  Loaded l = load_inline("tire.json", tire_json("2e7"));
  ASSERT_TRUE(l.subsystem) << l.messages;
  Rig rig(l.subsystem, 0.467, 0);
  rig.run(1.0);
  const double F = 50, m = 37.6, r = 0.467, h = 2e-3;
  for (int i = 0; i < 500; ++i) {
    rig.system.clear_external_loads();
    const Vec3 p = rig.system.body(rig.wheel).p_W;
    rig.system.add_external_force(rig.wheel, Vec3(0, F, 0), Vec3(p.x(), p.y(), 0));
    rig.system.step(h);
  }
  const double E = effective_modulus(2e7, 0.3, 3e7, 0.25);
  const double G = 1 / (2 * (2 - 0.3) * (1 + 0.3) / 2e7 + 2 * (2 - 0.25) * (1 + 0.25) / 3e7);
  const double d = std::pow(3 * (m * kG / 2) / (4 * E * std::sqrt(r)), 2.0 / 3.0);
  const double kt = 8 * G * std::sqrt(r * d);
  const double e = 0.1;  // the smaller restitution
  const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + std::numbers::pi * std::numbers::pi);
  const double gt = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * m);
  const double expected = F / (2 * (kt * h + gt));
  EXPECT_NEAR(rig.system.body(rig.wheel).v_W.y(), expected, 0.02 * expected);
}

TEST(RigidTire, MotiveMeshTireCarriesItsLoad) {
  const Loaded l = load({fs::path(MOTIVE_CONFIGS)}, "vehicles/hmmwv/HMMWV_RigidMeshTire.yaml");
  ASSERT_TRUE(l.subsystem) << l.messages;
  Rig rig(l.subsystem, 0.4699, 0);
  rig.run(2.0);
  const double m = 37.6;
  EXPECT_NEAR(rig.t().report().force_K.z(), m * kG, 1e-4 * m * kG);
  const double sink = 0.4699 - rig.system.body(rig.wheel).p_W.z();
  EXPECT_GT(sink, 0);
  EXPECT_LT(sink, 5e-3);  // a few mm of vertex penetration
  EXPECT_GT(rig.t().report().force_K.z(), 0);
}

TEST(RigidTire, BadInputNamesTheFileAndKey) {
  Loaded l = load_inline("bad_modulus.json", tire_json("-2e7"));
  EXPECT_FALSE(l.subsystem);
  EXPECT_NE(l.messages.find("bad_modulus.json"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("/Contact Material/Properties/Young Modulus"), std::string::npos) << l.messages;
  l = load_inline("bad_mesh.json", tire_json("2e7", R"(, "Contact Mesh": { "Mesh Filename": "no/such_tire.obj" })"));
  EXPECT_FALSE(l.subsystem);
  EXPECT_NE(l.messages.find("no/such_tire.obj"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("/Contact Mesh/Mesh Filename"), std::string::npos) << l.messages;
}

}  // namespace
}  // namespace motive
