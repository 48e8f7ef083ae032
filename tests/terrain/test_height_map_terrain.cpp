// RigidTerrain's mesh and height-map patches through the registry: configs
// naming OBJ and BMP files the tests write, the highest patch and its
// friction, placement, bad input naming file, key and line, Chrono's
// Rigid*.json as they are (their meshes and images are not in the corpus),
// and a solid ball rolling without slip down a height-map slope and down the
// same slope as a mesh, on the kernel contact the terrain registers:
// a = g sin(theta) / (1 + I / (m r^2)) = 5/7 g sin(theta) (rigid-body
// dynamics, e.g. Meriam & Kraige, Engineering Mechanics: Dynamics, 6/6).
#include "support/chrono_data.h"
#include "support/subsystem_loader.h"
#include "support/temp_dir.h"
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "motive/kernel/system.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

namespace motive::test {
void write_bmp(const std::string& path, const std::vector<std::vector<std::uint32_t>>& rgb, int bits, bool top_down);
void write_gray_bmp(const std::string& path, const std::vector<std::vector<int>>& levels, int bits, bool top_down);
}  // namespace motive::test

namespace motive {
namespace {

using test_loader::Loaded;
using test_loader::load;
using test_loader::registry;

namespace fs = std::filesystem;
constexpr double kG = 9.81;

fs::path dir() {
  const fs::path d = fs::path(test_support::process_temp_dir()) / "motive_rigid_shapes";
  fs::create_directories(d);
  return d;
}

Loaded load_inline(const std::string& json) {
  std::ofstream(dir() / "terrain.json") << json;
  return load(dir(), "terrain.json");
}

std::string material(double mu) {
  return R"("Contact Material": { "Coefficient of Friction": )" + std::to_string(mu) +
         R"(, "Coefficient of Restitution": 0.01, "Properties": { "Young Modulus": 2e7, "Poisson Ratio": 0.3 } })";
}
std::string place(const std::string& location, const std::string& orientation = "[1, 0, 0, 0]") {
  return R"("Location": )" + location + R"(, "Orientation": )" + orientation + ", ";
}
std::string box(const std::string& location, const std::string& dims, double mu) {
  return "{ " + place(location) + R"("Geometry": { "Dimensions": )" + dims + " }, " + material(mu) + " }";
}
std::string mesh(const std::string& location, const std::string& file, double mu,
                 const std::string& orientation = "[1, 0, 0, 0]") {
  return "{ " + place(location, orientation) + R"("Geometry": { "Mesh Filename": ")" + file + R"(" }, )" +
         material(mu) + " }";
}
std::string height_map(const std::string& location, const std::string& file, const std::string& size,
                       const std::string& range, double mu, const std::string& orientation = "[1, 0, 0, 0]") {
  return "{ " + place(location, orientation) + R"("Geometry": { "Height Map Filename": ")" + file +
         R"(", "Size": )" + size + R"(, "Height Range": )" + range + " }, " + material(mu) + " }";
}
std::string terrain(const std::string& patches) {
  return R"({ "Name": "T", "Type": "Terrain", "Template": "RigidTerrain", "Patches": [ )" + patches + " ] }";
}

// An OBJ of the plane z = slope x over [x0, x1] x [y0, y1], n x 2 cells.
void write_slope_obj(const fs::path& path, double slope, double x0, double x1, double y0, double y1, int n) {
  std::ofstream f(path);
  f << "# slope\n";
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * j / 2;
      f << "v " << x << ' ' << y << ' ' << slope * x << '\n';
    }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
      f << "f " << a << ' ' << b << ' ' << c << ' ' << d << '\n';  // quads, fanned by the reader
    }
}

// 256 columns of levels 0..255: a ramp along x.
std::vector<std::vector<int>> ramp(int rows) {
  std::vector<std::vector<int>> levels(rows, std::vector<int>(256));
  for (auto& row : levels)
    for (int c = 0; c < 256; ++c) row[c] = c;
  return levels;
}

// Box floor at z = 0 (20 x 20, mu 0.9); a mesh table 1 m up over x in
// [0, 4] (mu 0.5); a height-map ramp from z = -1 to 0.55 over x in
// [-8, -2] (mu 0.7), above the floor where its height is positive.
TEST(RigidShapes, HighestPatchAnswersWithItsFriction) {
  {
    std::ofstream f(dir() / "table.obj");
    f << "v 0 -1 1\nv 4 -1 1\nv 4 1 1\nv 0 1 1\nf 1 2 3 4\n";
  }
  test::write_gray_bmp((dir() / "ramp.bmp").string(), ramp(3), 8, false);
  const Loaded l = load_inline(terrain(box("[0, 0, 0]", "[20, 20, 1]", 0.9) + ", " +
                                       mesh("[0, 0, 0]", "table.obj", 0.5) + ", " +
                                       height_map("[-5, 0, 0]", "ramp.bmp", "[6, 2]", "[-1, 0.55]", 0.7)));
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  EXPECT_EQ(l.messages.find("warning"), std::string::npos) << l.messages;
  const TerrainSubsystem& t = *l.terrain();
  EXPECT_DOUBLE_EQ(t.height(2, 0), 1);
  EXPECT_DOUBLE_EQ(t.friction(2, 0), 0.5);
  EXPECT_DOUBLE_EQ(t.height(6, 0), 0);
  EXPECT_DOUBLE_EQ(t.friction(6, 0), 0.9);
  // ramp: h = -1 + 1.55 (x + 8) / 6, above 0 for x > -8 + 6 / 1.55
  EXPECT_NEAR(t.height(-2.5, 0.5), -1 + 1.55 * 5.5 / 6, 1e-12);
  EXPECT_DOUBLE_EQ(t.friction(-2.5, 0.5), 0.7);
  EXPECT_NEAR((t.normal(-2.5, 0.5) - Vec3(-1.55 / 6, 0, 1).normalized()).norm(), 0, 1e-12);
  EXPECT_DOUBLE_EQ(t.height(-7, 0), 0);  // the ramp is below the floor there
  EXPECT_DOUBLE_EQ(t.friction(-7, 0), 0.9);
  EXPECT_TRUE(std::isnan(t.height(11, 0)));
  EXPECT_TRUE(std::isnan(t.friction(11, 0)));
}

// A mesh placed at (10, 5, 2) and turned 90 deg about z: its vertex (1, 0, 0)
// in T lands at (10, 6, 2) in world.
TEST(RigidShapes, MeshPatchIsPlacedAndRotated) {
  {
    std::ofstream f(dir() / "wedge.obj");
    f << "v 0 0 0\nv 2 0 1\nv 2 1 1\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";  // z_T = x_T / 2 over [0, 2] x [0, 1]
  }
  const double s = std::sqrt(0.5);
  const Loaded l =
      load_inline(terrain(mesh("[10, 5, 2]", "wedge.obj", 0.8, "[" + std::to_string(s) + ", 0, 0, " +
                                                                  std::to_string(s) + "]")));
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  // world (10 - v, 5 + u) is T (u, v); height 2 + u / 2
  EXPECT_NEAR(l.terrain()->height(10 - 0.5, 5 + 1.5), 2.75, 1e-9);
  EXPECT_NEAR(l.terrain()->height(10 - 0.2, 5 + 0.4), 2.2, 1e-9);
  EXPECT_TRUE(std::isnan(l.terrain()->height(10 + 0.2, 5 + 0.4)));
}

void expect_problem(const Loaded& l, const std::vector<std::string>& parts) {
  EXPECT_EQ(l.subsystem, nullptr);
  for (const std::string& p : parts) EXPECT_NE(l.messages.find(p), std::string::npos) << p << "\n" << l.messages;
}

TEST(RigidShapes, BrokenObjFacesNameFileAndLine) {
  std::ofstream(dir() / "bad_index.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
  expect_problem(load_inline(terrain(mesh("[0, 0, 0]", "bad_index.obj", 0.8))),
                 {"terrain.json", "/Patches/0/Geometry/Mesh Filename", "bad_index.obj:4: face index 9 refers to no vertex"});
  std::ofstream(dir() / "two.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2\n";
  expect_problem(load_inline(terrain(mesh("[0, 0, 0]", "two.obj", 0.8))),
                 {"/Patches/0/Geometry/Mesh Filename", "two.obj:5: a face needs at least 3 vertices"});
  expect_problem(load_inline(terrain(box("[0, 0, 0]", "[1, 1, 1]", 1) + ", " + mesh("[0, 0, 0]", "nowhere.obj", 0.8))),
                 {"/Patches/1/Geometry/Mesh Filename", "cannot find the file \"nowhere.obj\""});
}

TEST(RigidShapes, BadHeightMapsNameFileAndKey) {
  test::write_bmp((dir() / "colour.bmp").string(), {{0x000000, 0x102030}, {0xffffff, 0x808080}}, 24, false);
  std::ofstream(dir() / "text.bmp") << "not an image";
  test::write_gray_bmp((dir() / "ok.bmp").string(), {{0, 255}, {255, 0}}, 8, true);
  expect_problem(load_inline(terrain(height_map("[0, 0, 0]", "colour.bmp", "[4, 4]", "[0, 1]", 0.8))),
                 {"terrain.json", "/Patches/0/Geometry/Height Map Filename", "colour.bmp: not a gray-scale image"});
  // both problems of two patches in one report
  expect_problem(load_inline(terrain(height_map("[0, 0, 0]", "text.bmp", "[4, 4]", "[0, 1]", 0.8) + ", " +
                                     height_map("[0, 0, 0]", "ok.bmp", "[4, -4]", "[0, 1]", 0.8))),
                 {"/Patches/0/Geometry/Height Map Filename", "text.bmp: not a BMP image",
                  "/Patches/1/Geometry/Size: expected a length and width > 0 m"});
  expect_problem(load_inline(terrain(height_map("[0, 0, 0]", "ok.bmp", "[4, 4]", "[1, 0]", 0.8))),
                 {"/Patches/0/Geometry/Height Range: expected [lowest, highest]"});
  expect_problem(load_inline(terrain(height_map("[0, 0, 0]", "ok.bmp", "[4, 4, 3]", "[0, 1]", 0.8))),
                 {"/Patches/0/Geometry/Size: expected two numbers"});
  expect_problem(load_inline(terrain(height_map("[0, 0, 0]", "ok.bmp", "[4, 4]", "[0, 1]", 0.8, "[0, 1, 0, 0]"))),
                 {"/Patches/0/Orientation: expected the patch to face up"});
}

// Chrono's files as they are: the meshes and images they name are not in the
// corpus, so those patches are refused with "cannot find the file" naming the
// key; box-only files load; RigidSlope20.json has a syntax error.
class RigidShapesCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(motive_test::chrono_data_dir())) GTEST_SKIP() << "no Chrono vehicle data at " << motive_test::chrono_data_dir().string();
  }
};

TEST_F(RigidShapesCorpus, EveryRigidFileLoadsOrCannotFindItsFiles) {
  int loaded = 0, missing = 0;
  for (const auto& e : fs::directory_iterator(motive_test::chrono_data_dir() / "terrain")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("Rigid", 0) != 0 || e.path().extension() != ".json") continue;
    SCOPED_TRACE(name);
    const Loaded l = load(motive_test::chrono_data_dir().string(), "terrain/" + name);
    if (l.terrain()) {
      ++loaded;
      EXPECT_FALSE(std::isnan(l.terrain()->height(0, 0)));
    } else if (name == "RigidSlope20.json") {
      EXPECT_NE(l.messages.find("RigidSlope20.json:"), std::string::npos) << l.messages;
    } else {
      ++missing;
      EXPECT_NE(l.messages.find("Filename: cannot find the file \"terrain/"), std::string::npos) << l.messages;
    }
  }
  EXPECT_EQ(loaded, 1);  // RigidPlane.json
  EXPECT_GE(missing, 12);
  const Loaded patches = load(motive_test::chrono_data_dir().string(), "terrain/RigidPatches.json");
  EXPECT_NE(patches.messages.find("/Patches/2/Geometry/Height Map Filename: cannot find the file "
                                  "\"terrain/height_maps/bump64.bmp\""),
            std::string::npos)
      << patches.messages;
  EXPECT_NE(patches.messages.find("/Patches/3/Geometry/Mesh Filename: cannot find the file \"terrain/meshes/bump.obj\""),
            std::string::npos)
      << patches.messages;
}

// The same file with a BMP and an OBJ of our own in a data folder searched
// first: RigidHeightMap.json's "Size" [100, 64] and "Height Range" [0, 4].
TEST_F(RigidShapesCorpus, RigidHeightMapWithOurImage) {
  const fs::path data = dir() / "data";
  fs::create_directories(data / "terrain" / "height_maps");
  fs::copy_file(motive_test::chrono_data_dir() / "terrain" / "RigidHeightMap.json", data / "terrain" / "hm.json",
                fs::copy_options::overwrite_existing);
  test::write_gray_bmp((data / "terrain" / "height_maps" / "bump64.bmp").string(), ramp(4), 24, false);
  const Loaded l = load(data, "terrain/hm.json");
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  // x in [-50, 50] maps levels 0..255 to heights 0..4
  EXPECT_NEAR(l.terrain()->height(0, 0), 2, 1e-12);
  EXPECT_NEAR(l.terrain()->height(50, 31), 4, 1e-12);
  EXPECT_DOUBLE_EQ(l.terrain()->friction(0, 0), 0.9);
  EXPECT_TRUE(std::isnan(l.terrain()->height(0, 33)));
  fs::remove_all(data);
}

// A solid ball (I = 2/5 m r^2) released on the terrain's slope of angle theta
// rising along +x: it rolls towards -x without slipping, a = 5/7 g sin(theta).
struct Roll {
  double a = 0;        // m/s^2, along the slope, from the speeds at 1 s and 2 s
  double slip = 0;     // |v - omega r| / v at 2 s
};

Roll roll_ball(TerrainSubsystem& terrain, double theta, double x0) {
  System sys;
  const Status st = terrain.initialize(BuildContext(sys));
  EXPECT_TRUE(st.ok) << st.message;
  const double r = 0.25, mass = 5, I = 0.4 * mass * r * r;
  const Vec3 n(-std::sin(theta), 0, std::cos(theta));
  const Vec3 p0 = Vec3(x0, 0, terrain.height(x0, 0)) + r * n;
  BodySpec b;
  b.name = "ball";
  b.mass = mass;
  b.inertia_B = Vec3::Constant(I).asDiagonal();
  b.position_W = p0;
  const BodyId ball = sys.add_body(b);
  ContactShapeSpec s;
  s.name = "ball";
  s.body = ball;
  s.shape = ContactShape::sphere(r);
  s.material.young_modulus = 2e8, s.material.poisson_ratio = 0.3, s.material.restitution = 0.3;
  s.material.friction = 0.9;
  sys.add_contact_shape(s);
  sys.finalize();
  const Vec3 down(-std::cos(theta), 0, -std::sin(theta));
  auto run = [&](double duration) {
    for (int i = 0; i < static_cast<int>(std::lround(duration / 1e-3)); ++i) sys.step(1e-3);
  };
  run(1.0);
  const double v0 = sys.body(ball).v_W.dot(down);
  run(1.0);
  const double v1 = sys.body(ball).v_W.dot(down);
  Roll out;
  out.a = v1 - v0;
  out.slip = std::abs(v1 - std::abs(sys.body(ball).w_W().y()) * r) / v1;
  // the ball is still on the surface, a radius above it
  const Vec3 p = sys.body(ball).p_W;
  EXPECT_NEAR((p.z() - terrain.height(p.x(), p.y())) * std::cos(theta), r, 1e-3);
  EXPECT_LT(p.x(), x0 - 1);
  std::printf("ball: a = %.6f m/s^2 (5/7 g sin = %.6f), slip %.2e, x %.3f -> %.3f\n", out.a,
              5.0 / 7.0 * kG * std::sin(theta), out.slip, x0, p.x());
  return out;
}

TEST(RigidShapes, BallRollsDownAHeightMapSlopeAtFiveSeventhsGSinTheta) {
  // 256 columns over 40 m rising 40 tan(theta): the plane z = tan(theta) (x + 20)
  const double theta = 10 * std::numbers::pi / 180, rise = 40 * std::tan(theta);
  test::write_gray_bmp((dir() / "slope.bmp").string(), ramp(5), 8, false);
  const Loaded l = load_inline(terrain(height_map("[0, 0, 0]", "slope.bmp", "[40, 4]",
                                                  "[0, " + std::to_string(rise) + "]", 0.9)));
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  const double rise_used = std::stod(std::to_string(rise)), theta_used = std::atan(rise_used / 40);
  const Roll r = roll_ball(*l.terrain(), theta_used, 8);
  const double expected = 5.0 / 7.0 * kG * std::sin(theta_used);
  EXPECT_NEAR(r.a, expected, 0.01 * expected);
  EXPECT_LT(r.slip, 0.01);
}

// On the mesh's own triangles (the default "Mesh Contact") and on the height
// field resampled from them.
TEST(RigidShapes, BallRollsDownAMeshSlopeAtFiveSeventhsGSinTheta) {
  const double theta = 10 * std::numbers::pi / 180;
  write_slope_obj(dir() / "slope.obj", std::tan(theta), -20, 20, -2, 2, 20);
  for (const std::string contact : {"", R"(, "Mesh Contact": "mesh")", R"(, "Mesh Contact": "height field")"}) {
    SCOPED_TRACE(contact);
    std::string json = terrain(mesh("[0, 0, 0]", "slope.obj", 0.9));
    json.insert(json.rfind('}'), contact);
    const Loaded l = load_inline(json);
    ASSERT_NE(l.terrain(), nullptr) << l.messages;
    const Roll r = roll_ball(*l.terrain(), theta, 8);
    const double expected = 5.0 / 7.0 * kG * std::sin(theta);
    EXPECT_NEAR(r.a, expected, 0.01 * expected);
    EXPECT_LT(r.slip, 0.01);
  }
}

TEST(RigidShapes, UnknownMeshContactIsRefusedNamingTheKey) {
  write_slope_obj(dir() / "flat.obj", 0, -2, 2, -2, 2, 2);
  std::string json = terrain(mesh("[0, 0, 0]", "flat.obj", 0.9));
  json.insert(json.rfind('}'), R"(, "Mesh Contact": "voxels")");
  const Loaded l = load_inline(json);
  EXPECT_EQ(l.terrain(), nullptr);
  EXPECT_NE(l.messages.find("/Mesh Contact"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("height field"), std::string::npos) << l.messages;
}

}  // namespace
}  // namespace motive
