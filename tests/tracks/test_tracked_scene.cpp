// The replay's scene of a tracked vehicle (apps/motive/scene*: what
// --replay and --povray draw), built as `motive run` builds it
// (tracked_run_util.h), against the numbers of its files read by hand:
//   - Motive's M113 (configs/vehicles/m113, Chrono's M113 single-pin
//     numbers): every shoe body shows the five boxes of
//     M113_TrackShoeSinglePin.yaml's "Shoe Shapes" (full sides [0.11, 0.19,
//     0.03], [0.1, 0.18, 0.03], [0.0284, 0.0114, 0.075] and twice [0.1315,
//     0.0542, 0.02]) and its two pins, cylinders of the "Cylinder Shape"
//     radius 0.015 m at x = 0.0535 and -0.061 m along y, as long as the
//     shoe is wide (2 (0.16245 + 0.0542 / 2) = 0.3791 m); each road wheel
//     the two halves of M113_DoubleRoadWheel_Left.yaml (radius 0.305 m,
//     (Width - Gap) / 2 = 0.065 m wide at +-(Width + Gap) / 4 = +-0.058 m);
//     each sprocket gear its tooth-profile plates alone (no
//     inertia-equivalent cylinder), between the root (0.3 - 0.089 m) and
//     addendum (0.2605 m) radii, 0.225 + 0.03 m along its axis; the scene's
//     meshes within a triangle budget;
//   - Chrono's double-pin M113 (corpus; skipped without it): every
//     connector its two pin ends per side, cylinders of the "Connector"
//     radius 0.02 m and width 0.02 m at x = +-Length/2 = +-0.027 m and
//     y = +-(the shoe's Width)/2 = +-0.13905 m; the road and idler wheels'
//     "Visualization" meshes (Roller_L.obj, Idler_L.obj...) looked for;
//   - Chrono's band-bushing M113 (corpus): every tread its two teeth
//     (M113_TrackShoeBandBushing.json's "Tread"), each a prism 0.0508 m
//     wide at y = +-(Belt Width - Tooth Width)/2 = +-0.13335 m, standing
//     on the web's mid-thickness (0.019552/2 m) 0.04004 m high, 0.055016 m
//     long at its base and 0.013104 m at its tip; the band sprockets'
//     absent "Visualization" meshes named, the plates drawn instead.
#include "tracks/tracked_run_util.h"

#include "scene.h"

#include <map>

namespace motive {
namespace {

using test::TrackedRun;

std::map<int, const cli::SceneBody*> by_body(const cli::Scene& s) {
  std::map<int, const cli::SceneBody*> out;
  for (const cli::SceneBody& b : s.bodies) out[b.body.index] = &b;
  return out;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The cylinders of a body: (x, y of the centre, radius, length), axis along y_B checked.
std::vector<std::array<double, 4>> cylinders_along_y(const cli::SceneBody& b) {
  std::vector<std::array<double, 4>> out;
  for (const cli::VisualShape& s : b.shapes)
    if (s.kind == cli::VisualKind::Cylinder) {
      EXPECT_NEAR(std::abs(s.R_BS.col(2).y()), 1, 1e-12) << b.name;
      out.push_back({s.p_BS.x(), s.p_BS.y(), s.radius, 2 * s.half_length});
    }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(TrackedScene, M113ShowsItsShoesPinsWheelsAndToothProfiles) {
  TrackedRun r;
  TrackedRun::Scenario s;
  s.vehicle = "vehicles/m113/M113_Vehicle_SinglePin.yaml";
  s.corpus = false;
  s.x = -100;
  ASSERT_TRUE(r.load("scene-m113", s)) << r.d.to_string();
  r.build();
  const cli::Scene scene = cli::extract_scene(r.a, {});
  const auto bodies = by_body(scene);

  // the shoes
  std::vector<std::array<double, 3>> boxes_expected = {
      {0.0284, 0.0114, 0.075}, {0.1, 0.18, 0.03}, {0.11, 0.19, 0.03}, {0.1315, 0.0542, 0.02}, {0.1315, 0.0542, 0.02}};
  std::sort(boxes_expected.begin(), boxes_expected.end());
  int shoes = 0;
  for (int side = 0; side < 2; ++side)
    for (int b : r.shoes[side]) {
      ASSERT_TRUE(bodies.count(b)) << "shoe body " << b << " is not in the scene";
      const cli::SceneBody& body = *bodies.at(b);
      SCOPED_TRACE(body.name);
      std::vector<std::array<double, 3>> boxes;
      for (const cli::VisualShape& v : body.shapes)
        if (v.kind == cli::VisualKind::Box) {
          EXPECT_NEAR((v.R_BS - Mat3::Identity()).norm(), 0, 1e-12);
          boxes.push_back({2 * v.half_extents.x(), 2 * v.half_extents.y(), 2 * v.half_extents.z()});
        }
      std::sort(boxes.begin(), boxes.end());
      ASSERT_EQ(boxes.size(), boxes_expected.size());
      for (std::size_t k = 0; k < boxes.size(); ++k)
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(boxes[k][i], boxes_expected[k][i], 1e-12);
      const auto pins = cylinders_along_y(body);
      ASSERT_EQ(pins.size(), 2u);
      const double x[2] = {-0.061, 0.0535};
      for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(pins[k][0], x[k], 1e-12);
        EXPECT_NEAR(pins[k][1], 0, 1e-12);
        EXPECT_NEAR(pins[k][2], 0.015, 1e-12);
        EXPECT_NEAR(pins[k][3], 2 * (0.16245 + 0.0542 / 2), 1e-12);
      }
      ++shoes;
    }
  EXPECT_GT(shoes, 100);

  int gears = 0, road_wheels = 0, triangles = 0;
  for (const cli::SceneBody& b : scene.bodies) {
    for (const cli::VisualShape& v : b.shapes) triangles += static_cast<int>(v.triangles.size());
    if (b.name.find("RoadWheel") != std::string::npos && ends_with(b.name, "_wheel")) {
      SCOPED_TRACE(b.name);
      const auto halves = cylinders_along_y(b);
      ASSERT_EQ(halves.size(), 2u);
      const double y[2] = {-(0.181 + 0.051) / 4, (0.181 + 0.051) / 4};
      for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(halves[k][0], 0, 1e-12);
        EXPECT_NEAR(halves[k][1], y[k], 1e-12);
        EXPECT_NEAR(halves[k][2], 0.305, 1e-12);
        EXPECT_NEAR(halves[k][3], (0.181 - 0.051) / 2, 1e-12);
      }
      ++road_wheels;
    }
    if (b.name.find("Sprocket") != std::string::npos && ends_with(b.name, "_gear")) {
      SCOPED_TRACE(b.name);
      ASSERT_EQ(b.shapes.size(), 1u);  // the plates, no inertia cylinder beside them
      const cli::VisualShape& m = b.shapes[0];
      ASSERT_EQ(m.kind, cli::VisualKind::Mesh);
      ASSERT_FALSE(m.vertices_S.empty());
      double y_lo = 1e9, y_hi = -1e9, r_max = 0, rim_min = 1e9;
      for (const Vec3& p : m.vertices_S) {
        const Vec3 q = m.p_BS + m.R_BS * p;
        const double rad = std::hypot(q.x(), q.z());
        y_lo = std::min(y_lo, q.y()), y_hi = std::max(y_hi, q.y());
        r_max = std::max(r_max, rad);
        if (rad > 0.2) rim_min = std::min(rim_min, rad);  // the rim, not the hub
      }
      EXPECT_LE(r_max, 0.2605 + 1e-9);
      EXPECT_GT(r_max, 0.2605 - 2e-3);
      EXPECT_GE(rim_min, 0.3 - 0.089 - 1e-9);
      EXPECT_NEAR(y_hi - y_lo, 0.225 + 0.03, 1e-9);
      ++gears;
    }
  }
  EXPECT_EQ(gears, 2);
  EXPECT_EQ(road_wheels, 10);
  // what the page carries for the gears: some 1.5k triangles each
  std::printf("the M113 scene's meshes: %d triangles\n", triangles);
  EXPECT_LT(triangles, 10000);
}

TEST(TrackedScene, DoublePinConnectorsShowTheirPinEnds) {
  if (!test::track_corpus_present()) GTEST_SKIP() << "no corpus at " << test::kTrackCorpus;
  TrackedRun r;
  TrackedRun::Scenario s;
  s.vehicle = "M113/vehicle/M113_Vehicle_DoublePin.json";
  s.x = -100;
  ASSERT_TRUE(r.load("scene-double-pin", s)) << r.d.to_string();
  r.build();
  const cli::Scene scene = cli::extract_scene(r.a, {});
  int connectors = 0, gears = 0;
  for (const cli::SceneBody& b : scene.bodies) {
    if (ends_with(b.name, "_connector")) {
      SCOPED_TRACE(b.name);
      const auto ends = cylinders_along_y(b);
      ASSERT_EQ(ends.size(), 4u);  // each end, each side (one connector body for both)
      for (const auto& e : ends) {
        EXPECT_NEAR(std::abs(e[0]), 0.054 / 2, 1e-12);
        EXPECT_NEAR(std::abs(e[1]), 0.2781 / 2, 1e-12);  // the shoe's "Width" apart
        EXPECT_NEAR(e[2], 0.02, 1e-12);
        EXPECT_NEAR(e[3], 0.02, 1e-12);
      }
      ++connectors;
    }
    if (ends_with(b.name, "_gear")) {
      ASSERT_EQ(b.shapes.size(), 1u);
      EXPECT_EQ(b.shapes[0].kind, cli::VisualKind::Mesh);
      ++gears;
    }
  }
  EXPECT_GT(connectors, 100);
  EXPECT_EQ(gears, 2);
  // the wheels the suspensions and idlers own are walked for their files'
  // meshes (absent from the corpus: named in a warning each)
  for (const char* mesh : {"Roller_L.obj", "Roller_R.obj", "Idler_L.obj", "Idler_R.obj"}) {
    const bool named = std::any_of(scene.warnings.begin(), scene.warnings.end(),
                                   [&](const std::string& w) { return w.find(mesh) != std::string::npos; });
    EXPECT_TRUE(named) << mesh;
  }
}

TEST(TrackedScene, BandTreadsShowTheirTeeth) {
  if (!test::track_corpus_present()) GTEST_SKIP() << "no corpus at " << test::kTrackCorpus;
  TrackedRun r;
  TrackedRun::Scenario s;
  s.vehicle = "M113/vehicle/M113_Vehicle_BandBushing.json";
  s.x = -100;
  ASSERT_TRUE(r.load("scene-band", s)) << r.d.to_string();
  r.build();
  const cli::Scene scene = cli::extract_scene(r.a, {});
  const double base = 0.055016, tip = 0.013104, width = 0.0508, height = 0.04004, z0 = 0.019552 / 2;
  const double y0 = (0.3175 - 0.0508) / 2;
  int treads = 0;
  for (const cli::SceneBody& b : scene.bodies) {
    if (!ends_with(b.name, "_tread")) continue;
    SCOPED_TRACE(b.name);
    std::vector<double> centres;
    for (const cli::VisualShape& v : b.shapes) {
      if (v.kind != cli::VisualKind::Mesh) continue;
      Vec3 lo = Vec3::Constant(1e9), hi = -lo;
      for (const Vec3& p : v.vertices_S) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      EXPECT_NEAR(hi.x() - lo.x(), base, 1e-12);
      EXPECT_NEAR(hi.y() - lo.y(), width, 1e-12);
      EXPECT_NEAR(lo.z(), z0, 1e-12);
      EXPECT_NEAR(hi.z(), z0 + height, 1e-12);
      for (const Vec3& p : v.vertices_S)
        if (p.z() > z0 + height - 1e-12) EXPECT_LE(std::abs(p.x()), tip / 2 + 1e-12);
      centres.push_back(0.5 * (lo.y() + hi.y()));
    }
    std::sort(centres.begin(), centres.end());
    ASSERT_EQ(centres.size(), 2u);
    EXPECT_NEAR(centres[0], -y0, 1e-12);
    EXPECT_NEAR(centres[1], y0, 1e-12);
    ++treads;
  }
  EXPECT_GT(treads, 200);
  // the band sprockets name meshes the corpus lacks: their plates drawn instead, and said so
  for (const char* mesh : {"SprocketBand_L.obj", "SprocketBand_R.obj"}) {
    const auto w = std::find_if(scene.warnings.begin(), scene.warnings.end(),
                                [&](const std::string& x) { return x.find(mesh) != std::string::npos; });
    ASSERT_NE(w, scene.warnings.end()) << mesh;
    EXPECT_NE(w->find("its tooth profile drawn instead"), std::string::npos) << *w;
  }
}

}  // namespace
}  // namespace motive
