// The replay's visualization meshes (scene_meshes.h, VisualShapesPort):
// Motive's HMMWV chassis given a box OBJ written here shows that box, its
// vertices carried by the body's pose to where the chassis reference frame
// puts the file's numbers (computed by hand from the frame chosen below);
// a missing file is skipped with a warning naming it and the key; a right
// wheel's rim turned half a turn about z (Chrono's ChWheel); the decimation
// keeps a flat grid flat and under the cap.
#include "scene.h"
#include "scene_meshes.h"
#include "support/temp_dir.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace motive;
using namespace motive::cli;

namespace {

// a box of 2 x 1 x 0.5 m centred at (0.3, 0, 0.6) in its file: 8 vertices,
// 6 quads fanned into 12 triangles
const Vec3 kBox[8] = {{-0.7, -0.5, 0.35}, {1.3, -0.5, 0.35}, {1.3, 0.5, 0.35}, {-0.7, 0.5, 0.35},
                      {-0.7, -0.5, 0.85}, {1.3, -0.5, 0.85}, {1.3, 0.5, 0.85}, {-0.7, 0.5, 0.85}};

std::string box_obj() {
  std::ostringstream o;
  for (const Vec3& v : kBox) o << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  o << "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  return o.str();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ReplayMeshes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test_support::process_temp_dir()) / "replay_meshes";
    fs::create_directories(dir_ / "meshes");
    std::ofstream(dir_ / "meshes/box.obj") << box_obj();
    data_ = DataPath::standard({dir_}, false);
    Diagnostics d;
    registry_.discover(d);
    ASSERT_FALSE(d.has_errors()) << d.to_string();
  }

  // Motive's HMMWV chassis file with `visualization` appended, instantiated
  SubsystemPtr make(const std::string& file, const std::string& text) {
    std::ofstream(dir_ / file) << text;
    Diagnostics d;
    trees_.push_back(ConfigTree::load(file, data_, d, false));
    EXPECT_EQ(trees_.back().nodes().size(), 1u) << d.to_string();
    if (trees_.back().nodes().size() != 1) return nullptr;
    Diagnostics v;
    SubsystemPtr s = registry_.instantiate(trees_.back().nodes()[0], {}, data_, v);
    EXPECT_TRUE(s) << v.to_string();
    return s;
  }

  std::string hmmwv_chassis() {
    return slurp(fs::path(MOTIVE_SOURCE_DIR) / "configs/vehicles/hmmwv/HMMWV_Chassis.yaml");
  }

  // the chassis built at X_WR into a fresh assembly, as its vehicle
  void build(RunAssembly& a, const SubsystemPtr& chassis, const Eigen::Isometry3d& X_WR) {
    BuildContext ctx(a.system);
    ctx.X_WV = X_WR;
    ASSERT_TRUE(chassis->initialize(ctx).ok);
    a.chassis = static_cast<const ChassisSubsystem*>(chassis.get())->body();
    a.vehicle = chassis;
    a.system.finalize();
  }

  fs::path dir_;
  DataPath data_;
  PluginRegistry registry_{{MOTIVE_TEST_PLUGIN_DIR}};  // outlives what its plugins made
  std::vector<ConfigTree> trees_;
};

TEST_F(ReplayMeshes, ChassisMeshRidesOnTheChassisBody) {
  // Chrono's chassis meshes name their place in Chrono's data folder
  // ("vehicle/..."); the data root stands for its vehicle folder
  const SubsystemPtr chassis =
      make("chassis.yaml", hmmwv_chassis() + "\nVisualization:\n  Mesh: vehicle/meshes/box.obj\n");
  ASSERT_TRUE(chassis);
  RunAssembly a;
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  X_WR.linear() = Eigen::AngleAxisd(0.5, Vec3::UnitZ()).toRotationMatrix();
  X_WR.translation() = Vec3(10, -3, 0.7);
  build(a, chassis, X_WR);
  const Scene scene = extract_scene(a, {});
  EXPECT_TRUE(scene.warnings.empty());
  ASSERT_FALSE(scene.bodies.empty());
  const SceneBody& body = scene.bodies[0];
  ASSERT_EQ(body.body.index, a.chassis.index);
  ASSERT_EQ(body.shapes.size(), 1u);  // the mesh in place of the inertia box
  const VisualShape& m = body.shapes[0];
  EXPECT_EQ(m.kind, VisualKind::Mesh);
  EXPECT_EQ(m.role, VisualRole::Chassis);
  ASSERT_EQ(m.vertices_S.size(), 8u);
  EXPECT_EQ(m.triangles.size(), 12u);
  // each vertex, through the body's pose, where X_WR puts the file's vertex
  const BodyKinematics& k = a.system.body(a.chassis);
  for (int i = 0; i < 8; ++i) {
    const Vec3 p_W = k.p_W + k.R_WB * (m.p_BS + m.R_BS * m.vertices_S[static_cast<std::size_t>(i)]);
    const Vec3 expected = X_WR * kBox[i];
    EXPECT_NEAR((p_W - expected).norm(), 0, 1e-9) << i;
  }
}

TEST_F(ReplayMeshes, MissingMeshIsSkippedWithAWarning) {
  const SubsystemPtr chassis =
      make("chassis_missing.yaml", hmmwv_chassis() + "\nVisualization:\n  Mesh: vehicle/meshes/missing.obj\n");
  ASSERT_TRUE(chassis);
  RunAssembly a;
  build(a, chassis, Eigen::Isometry3d::Identity());
  const Scene scene = extract_scene(a, {});
  ASSERT_EQ(scene.warnings.size(), 1u);
  const std::string& w = scene.warnings[0];
  EXPECT_NE(w.find("vehicle/meshes/missing.obj"), std::string::npos) << w;
  EXPECT_NE(w.find("chassis_missing.yaml"), std::string::npos) << w;
  EXPECT_NE(w.find("/Visualization/Mesh"), std::string::npos) << w;
  ASSERT_EQ(scene.bodies.at(0).shapes.size(), 1u);
  EXPECT_EQ(scene.bodies[0].shapes[0].kind, VisualKind::Box);  // the inertia box stays
}

// Chrono's ChWheel turns a right wheel's mesh by pi about z: x and y negated
TEST_F(ReplayMeshes, RightWheelRimIsTurnedHalfATurn) {
  const SubsystemPtr wheel = make("wheel.json", R"({"Name": "w", "Type": "Wheel", "Template": "Wheel",
    "Mass": 18.8, "Inertia": [0.113, 0.113, 0.113],
    "Visualization": {"Mesh Filename": "meshes/box.obj", "Radius": 0.27, "Width": 0.2}})");
  ASSERT_TRUE(wheel);
  RunAssembly a;
  const BodyId left = a.system.add_body(BodySpec{"left", 10, Mat3::Identity(), Vec3(1, 0.9, 0.5)});
  const BodyId right = a.system.add_body(BodySpec{"right", 10, Mat3::Identity(), Vec3(1, -0.9, 0.5)});
  for (const BodyId s : {left, right}) {
    BuildContext ctx(a.system);
    ctx.attach_to = s;
    ASSERT_TRUE(wheel->initialize(ctx).ok);
  }
  a.system.finalize();
  a.chassis = left;  // the grid starts there
  a.vehicle = wheel;
  const Scene scene = extract_scene(a, {});
  ASSERT_EQ(scene.bodies.size(), 2u);
  for (int side = 0; side < 2; ++side) {
    const VisualShape& m = scene.bodies[static_cast<std::size_t>(side)].shapes.back();
    ASSERT_EQ(m.kind, VisualKind::Mesh);
    const Vec3 p_B = m.p_BS + m.R_BS * m.vertices_S[1];
    const Vec3 expected = side == 0 ? kBox[1] : Vec3(-kBox[1].x(), -kBox[1].y(), kBox[1].z());
    EXPECT_NEAR((p_B - expected).norm(), 0, 1e-12) << side;
  }
}

// A shoe-like mesh used 260 times (a tracked vehicle's shoes, each a copy
// in the page): the uses share the scene's budget, 200000 / 260 = 769
// triangles each at most, so the page stays within some 5 MB
TEST_F(ReplayMeshes, ManyUsesOfOneMeshShareTheScenesBudget) {
  std::ostringstream grid;  // 41 x 41 vertices, 3200 triangles
  for (int j = 0; j <= 40; ++j)
    for (int i = 0; i <= 40; ++i) grid << "v " << 0.01 * i << " " << 0.01 * j << " " << 0.001 * ((i * j) % 7) << "\n";
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      const int v = j * 41 + i + 1;
      grid << "f " << v << " " << v + 1 << " " << v + 42 << "\nf " << v << " " << v + 42 << " " << v + 41 << "\n";
    }
  std::ofstream(dir_ / "meshes/shoe.obj") << grid.str();
  const SubsystemPtr wheel = make("shoe_like.json", R"({"Name": "w", "Type": "Wheel", "Template": "Wheel",
    "Mass": 18, "Inertia": [0.2, 0.04, 0.2], "Visualization": {"Mesh Filename": "meshes/shoe.obj"}})");
  ASSERT_TRUE(wheel);
  RunAssembly a;
  const int uses = 260;
  for (int k = 0; k < uses; ++k) {
    const BodyId b = a.system.add_body(BodySpec{"b" + std::to_string(k), 18, Mat3::Identity() * 0.1, Vec3(0.2 * k, 1, 0.5)});
    BuildContext ctx(a.system);
    ctx.attach_to = b;
    ASSERT_TRUE(wheel->initialize(ctx).ok);
    if (k == 0) a.chassis = b;
  }
  a.system.finalize();
  a.vehicle = wheel;
  const Scene scene = extract_scene(a, {});
  std::size_t total = 0;
  for (const SceneBody& b : scene.bodies)
    for (const VisualShape& v : b.shapes)
      if (v.kind == VisualKind::Mesh) {
        EXPECT_LE(v.triangles.size(), static_cast<std::size_t>(kMaxSceneMeshTriangles / uses));
        total += v.triangles.size();
      }
  EXPECT_GT(total, 0u);
  EXPECT_LE(total, static_cast<std::size_t>(kMaxSceneMeshTriangles));
}

// A flat 101 x 101 grid (20000 triangles) capped at 2000: at most 2000
// remain, enough to keep the grid's outline, and every vertex (a mean of
// merged ones) stays on the plane z = 0.3 within the grid's square
TEST(ReplayMeshDecimation, FlatGridStaysFlatUnderTheCap) {
  VisualShape g;
  g.kind = VisualKind::Mesh;
  const int n = 101;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g.vertices_S.emplace_back(0.01 * i, 0.01 * j, 0.3);
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int v = j * n + i;
      g.triangles.push_back({v, v + 1, v + n + 1});
      g.triangles.push_back({v, v + n + 1, v + n});
    }
  decimate_mesh(g, 2000);
  EXPECT_LE(g.triangles.size(), 2000u);
  EXPECT_GE(g.triangles.size(), 200u);
  for (const Vec3& p : g.vertices_S) {
    EXPECT_NEAR(p.z(), 0.3, 1e-12);
    EXPECT_GE(p.x(), -1e-12);
    EXPECT_LE(p.x(), 1 + 1e-12);
  }
  for (const auto& t : g.triangles)
    for (const int v : t) ASSERT_LT(static_cast<std::size_t>(v), g.vertices_S.size());
}

}  // namespace
