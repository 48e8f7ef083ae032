// Terrain RigidTerrain's box patches through the registry: inline configs
// (several and rotated patches, the off-terrain NaN), Chrono's RigidPlane.json
// as it is, bad values.  Mesh and height-map patches, and the corpus files
// that name meshes and images it does not ship: test_rigid_mesh.cpp,
// test_height_map*.cpp.
#include "support/chrono_data.h"
#include "support/subsystem_loader.h"
#include "support/temp_dir.h"
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

namespace motive {
namespace {

using test_loader::Loaded;
using test_loader::load;
using test_loader::registry;

namespace fs = std::filesystem;

Loaded load_inline(const std::string& json) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "motive_rigid_terrain";
  fs::create_directories(dir);
  std::ofstream(dir / "terrain.json") << json;
  return load(dir, "terrain.json");
}

std::string patch(const std::string& location, const std::string& orientation, const std::string& dims,
                  const std::string& mu) {
  return R"({ "Location": )" + location + R"(, "Orientation": )" + orientation +
         R"(, "Geometry": { "Dimensions": )" + dims +
         R"( }, "Contact Material": { "Coefficient of Friction": )" + mu +
         R"(, "Coefficient of Restitution": 0.01 } })";
}

std::string terrain(const std::string& patches) {
  return R"({ "Name": "T", "Type": "Terrain", "Template": "RigidTerrain", "Patches": [ )" + patches + " ] }";
}

TEST(RigidTerrain, TwoPatchesHighestWinsOffTerrainIsNaN) {
  const Loaded l = load_inline(terrain(patch("[-15, 0, 0]", "[1, 0, 0, 0]", "[60, 20, 2]", "0.9") + ", " +
                                       patch("[20, 0, 0.1]", "[1, 0, 0, 0]", "[20, 30, 2]", "0.6")));
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  const TerrainSubsystem& t = *l.terrain();
  EXPECT_DOUBLE_EQ(t.height(12, 0), 0.1);
  EXPECT_DOUBLE_EQ(t.friction(12, 0), 0.6);
  EXPECT_DOUBLE_EQ(t.height(-40, 9), 0);
  EXPECT_DOUBLE_EQ(t.friction(-40, 9), 0.9);
  EXPECT_NEAR((t.normal(0, 0) - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_TRUE(std::isnan(t.height(100, 0)));
  EXPECT_TRUE(std::isnan(t.friction(100, 0)));
  EXPECT_TRUE(t.normal(100, 0).array().isNaN().all());
  EXPECT_TRUE(std::isnan(t.height(-40, 11)));
}

TEST(RigidTerrain, RotatedPatchFromQuaternion) {
  // 10 deg about y: z = -tan(10 deg) x, normal (sin 10, 0, cos 10)
  const double a = 10 * std::numbers::pi / 180;
  char q[96];
  std::snprintf(q, sizeof q, "[%.17g, 0, %.17g, 0]", std::cos(a / 2), std::sin(a / 2));
  const Loaded l = load_inline(terrain(patch("[0, 0, 1]", q, "[40, 10, 1]", "0.8")));
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  for (double x : {-15.0, 0.0, 7.5}) {
    EXPECT_NEAR(l.terrain()->height(x, 2), 1 - std::tan(a) * x, 1e-6);
    EXPECT_NEAR((l.terrain()->normal(x, 2) - Vec3(std::sin(a), 0, std::cos(a))).norm(), 0, 1e-6);
  }
  EXPECT_TRUE(std::isnan(l.terrain()->height(20 * std::cos(a) + 0.01, 0)));
}

TEST(RigidTerrain, BadValuesAreConfigErrors) {
  // turned upside down
  Loaded l = load_inline(terrain(patch("[0, 0, 0]", "[0, 1, 0, 0]", "[10, 10, 1]", "0.8")));
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("/Patches/0/Orientation"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("face up"), std::string::npos) << l.messages;
  // negative size, negative friction: the parameter description refuses them
  l = load_inline(terrain(patch("[0, 0, 0]", "[1, 0, 0, 0]", "[10, -1, 1]", "-0.8")));
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("/Patches/0/Geometry/Dimensions"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("/Patches/0/Contact Material/Coefficient of Friction"), std::string::npos) << l.messages;
  // no patches
  l = load_inline(terrain(""));
  EXPECT_EQ(l.subsystem, nullptr);
  EXPECT_NE(l.messages.find("at least one patch"), std::string::npos) << l.messages;
}

class RigidTerrainCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(motive_test::chrono_data_dir())) GTEST_SKIP() << "no Chrono vehicle data at " << motive_test::chrono_data_dir().string();
  }
};

TEST_F(RigidTerrainCorpus, RigidPlaneAsItIs) {
  const Loaded l = load(motive_test::chrono_data_dir().string(), "terrain/RigidPlane.json");
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  EXPECT_EQ(l.messages.find("warning"), std::string::npos) << l.messages;  // every key known
  EXPECT_DOUBLE_EQ(l.terrain()->height(0, 0), 0);
  EXPECT_DOUBLE_EQ(l.terrain()->height(-149.9, 149.9), 0);
  EXPECT_DOUBLE_EQ(l.terrain()->friction(10, -20), 0.9);
  EXPECT_TRUE(std::isnan(l.terrain()->height(150.1, 0)));
}

}  // namespace
}  // namespace motive
