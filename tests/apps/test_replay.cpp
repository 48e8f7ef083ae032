// --replay and --povray: the scene's generic shapes against hand
// calculations (the inertia of a box and of a solid cylinder, Meriam &
// Kraige, Engineering Mechanics: Dynamics, table D/4), base64 against the
// test vectors of RFC 4648 section 10, and `motive run` on the 20 s HMMWV
// double lane change: the page stays under 10 MB (issue 15), holds one frame
// per CSV row with the chassis where the CSV puts the vehicle, and bad
// paths are exit code 4.
#include "replay_html.h"
#include "scene.h"
#include "scene_recorder.h"
#include "support/temp_dir.h"
#include "vehicles/cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace motive;
using namespace motive::cli;

namespace {

TEST(Replay, Base64MatchesRfc4648Vectors) {
  const std::pair<const char*, const char*> v[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                   {"foo", "Zm9v"},   {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="},
                                                   {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : v) EXPECT_EQ(base64(in, std::strlen(in)), out) << in;
}

// A box of sides a, b, c and mass m: I_x = m (b^2 + c^2) / 12, ...
TEST(Replay, InertiaBoxRecoversTheSides) {
  const double m = 12, a = 4, b = 2, c = 1;
  const Vec3 I(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12);  // 5, 17, 20
  const Vec3 h = inertia_box_half_extents(m, I);
  EXPECT_NEAR(h.x(), a / 2, 1e-12);
  EXPECT_NEAR(h.y(), b / 2, 1e-12);
  EXPECT_NEAR(h.z(), c / 2, 1e-12);
}

TEST(Replay, SceneShapesFromContactShapesInertiaAndTerrain) {
  RunAssembly a;
  System& s = a.system;
  // a chassis-like box (the sides above), a wheel-like solid cylinder about
  // y (r = 0.3 m, L = 0.2 m, m = 10 kg: I_y = m r^2 / 2 = 0.45,
  // I_x = I_z = m (3 r^2 + L^2) / 12 = 0.258333) and a body with a sphere
  BodySpec box{"box", 12, Vec3(5, 17, 20).asDiagonal(), Vec3(0, 0, 1)};
  a.chassis = s.add_body(box);
  const double r = 0.3, L = 0.2, m = 10;
  const double Ia = m * r * r / 2, It = m * (3 * r * r + L * L) / 12;
  BodySpec wheel{"wheel", m, Vec3(It, Ia, It).asDiagonal(), Vec3(2, 0, 1)};
  s.add_body(wheel);
  const BodyId ball = s.add_body(BodySpec{"ball", 1, Mat3::Identity() * 0.1, Vec3(4, 0, 1)});
  ContactShapeSpec sphere{"ball", ball, ContactShape::sphere(0.25)};
  s.add_contact_shape(sphere);
  s.finalize();

  const Scene scene = extract_scene(a, {Vec3(0, 0, 0), Vec3(30, 4, 0)});
  ASSERT_EQ(scene.bodies.size(), 3u);
  const VisualShape& b = scene.bodies[0].shapes.at(0);
  EXPECT_EQ(b.kind, VisualKind::Box);
  EXPECT_EQ(b.role, VisualRole::Chassis);
  // the box's sides in some order of its principal axes: compare in B
  const Vec3 hB = (b.R_BS * b.half_extents.asDiagonal() * b.R_BS.transpose()).diagonal().cwiseAbs();
  EXPECT_NEAR(std::abs(hB.x()), 2, 1e-9);
  EXPECT_NEAR(std::abs(hB.y()), 1, 1e-9);
  EXPECT_NEAR(std::abs(hB.z()), 0.5, 1e-9);
  const VisualShape& w = scene.bodies[1].shapes.at(0);
  EXPECT_EQ(w.kind, VisualKind::Cylinder);
  EXPECT_NEAR(w.radius, r, 1e-9);
  EXPECT_NEAR(2 * w.half_length, L, 1e-9);
  EXPECT_NEAR(std::abs(w.R_BS.col(2).y()), 1, 1e-9);  // its axis along y_B
  const VisualShape& sp = scene.bodies[2].shapes.at(0);
  EXPECT_EQ(sp.kind, VisualKind::Sphere);
  EXPECT_DOUBLE_EQ(sp.radius, 0.25);
  // the terrain grid covers the path with the 10 m margin
  const HeightGrid& g = scene.terrain;
  EXPECT_LE(g.x0, -10 + 1e-9);
  EXPECT_LE(g.y0, -10 + 1e-9);
  EXPECT_GE(g.x0 + (g.nx - 1) * g.dx, 40 - 1e-9);
  EXPECT_GE(g.y0 + (g.ny - 1) * g.dy, 14 - 1e-9);
}

// A terrain flat at z = 0 whose disc of 1 m around (5, 0) sinks by 5 cm
// once the time passes 0.5 s: a soil's rut, known exactly.
class SinkingTerrain final : public TerrainSubsystem {
 public:
  SinkingTerrain() : TerrainSubsystem("sinking") {}
  Status initialize(const BuildContext&) noexcept override { return {}; }
  Status synchronize(double t, const DriverInputs&) noexcept override { return time = t, Status{}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }
  double height(double x, double y) const noexcept override {
    return time > 0.5 && std::hypot(x - 5, y) < 1 ? -0.05 : 0.0;
  }
  Vec3 normal(double, double) const noexcept override { return Vec3::UnitZ(); }
  double friction(double, double) const noexcept override { return 0.8; }
  double time = 0;
};

// The recorder writes the nodes that moved, and only those: the nodes of
// the grid inside the disc, within its radius of the chassis, once.
TEST(Replay, RecorderWritesTheSoilsChangedNodesOnly) {
  RunAssembly a;
  a.chassis = a.system.add_body(BodySpec{"chassis", 100, Mat3::Identity() * 10, Vec3(4, 0, 1)});
  auto terrain = std::make_shared<SinkingTerrain>();
  a.terrain = terrain;
  a.system.finalize();
  const Scene scene = extract_scene(a, {Vec3(0, 0, 0), Vec3(10, 0, 0)});
  const HeightGrid& g = scene.terrain;
  RecorderOptions options;  // every 10th frame, 6 m around the chassis, 1 mm
  SceneRecorder recorder(scene, options);
  for (int f = 0; f < 40; ++f) {
    terrain->time = 0.02 * f;
    recorder.add_frame(a);
  }
  // the nodes strictly inside the disc, counted from the grid's numbers
  std::vector<std::uint32_t> expected;
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      if (std::hypot(g.x0 + ix * g.dx - 5, g.y0 + iy * g.dy) < 1)
        expected.push_back(static_cast<std::uint32_t>(iy * g.nx + ix));
  ASSERT_GT(expected.size(), 20u);
  const SceneRecording& rec = recorder.recording();
  ASSERT_EQ(rec.terrain.size(), 1u);  // t = 0.6 s (frame 30) is the first sample after the change
  EXPECT_EQ(rec.terrain[0].frame, 30);
  EXPECT_EQ(rec.terrain[0].nodes, expected);
  for (const float h : rec.terrain[0].heights) EXPECT_FLOAT_EQ(h, -0.05f);
  EXPECT_EQ(rec.times.size(), 40u);
  EXPECT_EQ(rec.poses.size(), 40u * 7);
}

// base64 back to bytes, for reading the page
std::vector<unsigned char> unbase64(const std::string& s) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<unsigned char> out;
  unsigned buffer = 0;
  int bits = 0;
  for (const char c : s) {
    const int v = value(c);
    if (v < 0) break;
    buffer = buffer << 6 | static_cast<unsigned>(v), bits += 6;
    if (bits >= 8) bits -= 8, out.push_back(static_cast<unsigned char>((buffer >> bits) & 0xff));
  }
  return out;
}

std::string field(const std::string& page, const std::string& key) {
  const std::size_t at = page.find("\"" + key + "\":");
  if (at == std::string::npos) return {};
  std::size_t from = at + key.size() + 3;
  if (page[from] == '"') ++from;
  const std::size_t to = page.find_first_of("\",}", from);
  return page.substr(from, to - from);
}

TEST(Replay, DlcReplayIsSmallAndFollowsTheCsv) {
  const fs::path scenario = fs::path(MOTIVE_SOURCE_DIR) / "configs/scenarios/hmmwv_dlc.yaml";
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "replay";
  fs::create_directories(dir);
  const fs::path page = dir / "dlc.html";
  ASSERT_EQ(test::run_scenario(scenario, dir, "dlc.csv",
                               "--data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string() + " --replay " +
                                   page.string()),
            0)
      << test::slurp(dir / "dlc.csv.log");
  const auto size = fs::file_size(page);
  std::printf("the 20 s DLC replay: %.2f MB\n", size / 1e6);
  EXPECT_LT(size, 10u * 1000 * 1000);
  const std::string html = test::slurp(page);
  EXPECT_NE(html.find("<script type=\"text/plain\" id=\"three-src\">"), std::string::npos);
  EXPECT_EQ(html.find("<script src="), std::string::npos);  // nothing fetched
  const test::Csv csv = test::read_csv(dir / "dlc.csv");
  const int frames = std::stoi(field(html, "frames"));
  ASSERT_EQ(static_cast<std::size_t>(frames), csv.rows.size());
  ASSERT_EQ(frames, 1001);  // 20 s at 50 Hz and t = 0
  // the chassis (the first body) against the CSV's vehicle origin: a fixed
  // offset in the chassis (its centre of mass), so the horizontal distance
  // stays the same within what roll and pitch change (centimetres)
  const std::vector<unsigned char> bytes = unbase64(field(html, "poses"));
  const std::size_t nb = bytes.size() / (7 * 4 * static_cast<std::size_t>(frames));
  ASSERT_GT(nb, 10u);
  auto pose = [&](int f, int k) {
    float v;
    std::memcpy(&v, &bytes[(static_cast<std::size_t>(f) * nb * 7 + k) * 4], 4);
    return v;
  };
  const int cx = csv.column("x"), cy = csv.column("y");
  auto distance = [&](int f) {
    return std::hypot(pose(f, 0) - csv.rows[f][cx], pose(f, 1) - csv.rows[f][cy]);
  };
  const double d0 = distance(0);
  double travelled = 0;
  for (int f = 0; f < frames; f += 50) {
    EXPECT_NEAR(distance(f), d0, 0.05) << "frame " << f;
    travelled = std::max(travelled, static_cast<double>(pose(f, 0) - pose(0, 0)));
  }
  EXPECT_GT(travelled, 100);  // the DLC drives some 200 m
}

TEST(Replay, PathsThatCannotBeWrittenAreExitCode4) {
  const fs::path scenario = fs::path(MOTIVE_SOURCE_DIR) / "configs/scenarios/hmmwv_dlc.yaml";
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "replay_bad";
  fs::create_directories(dir);
  const std::string common =
      "--data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string() + " --set \"Duration [s]=0.1\"";
  EXPECT_EQ(test::run_scenario(scenario, dir, "a.csv", common + " --replay " + (dir / "no/such/dir/r.html").string()), 4);
  EXPECT_NE(test::slurp(dir / "a.csv.log").find("cannot write the replay"), std::string::npos)
      << test::slurp(dir / "a.csv.log");
  std::ofstream(dir / "a_file") << "x";
  EXPECT_EQ(test::run_scenario(scenario, dir, "b.csv", common + " --povray " + (dir / "a_file").string()), 4);
  EXPECT_NE(test::slurp(dir / "b.csv.log").find("is a file, not a directory"), std::string::npos)
      << test::slurp(dir / "b.csv.log");
}

}  // namespace
