// The sprockets' drawing (VisualShapesPort: the gear plates of the tooth
// profile, plugins/tracks/common/sprocket_visual) against the gear
// geometry computed by hand from each file's numbers (the M113's three
// gears, Chrono's M113/sprocket files, inline):
//   - every vertex lies on the rim between the root circle and the
//     addendum (outer) circle, or on one hub circle inside the root:
//     single pin, root = Arc Centers Radius - Arc Radius; double pin, the
//     flat root at C cos(pi/n) + W sin(pi/n) - R; band, the notch bottom at
//     OR cos(asin(BW / 2 OR)) - Tooth Depth;
//   - going round, the rim rises through the middle radius once a tooth:
//     Number Teeth times;
//   - along the axis it spans Gear Separation plus one plate's width
//     (0.03 m, Chrono's M113 double-pin gear plates), in two plates;
//   - closed and facing out: every edge shared by two faces in opposite
//     directions, and the divergence-theorem volume positive, within the
//     rings' bounds (plates x width x pi (r_outer^2 - r_hub^2) and with
//     r_root);
//   - engaged against a pin off the file's phase, the drawn gap turns to the
//     pin (the profile's alignment, which the contact uses);
//   - a "Visualization" mesh whose file exists replaces the plates; one that
//     does not is named (for the replay's warning) and the plates drawn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <tuple>

#include "drivelines/driveline_rig.h"
#include "motive/plugin_api/visual_ports.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

constexpr double kPi = std::numbers::pi;
constexpr double kPlateWidth = 0.03;  // Chrono's M113 double-pin gear plates (CreateVisualizationMesh)

const char* kMaterial = R"json("Contact Material": {
    "Coefficient of Friction": 0.4, "Coefficient of Restitution": 0.75,
    "Properties": { "Young Modulus": 1e9, "Poisson Ratio": 0.3 } })json";

std::string gear(const std::string& tmpl, int teeth, double separation, const std::string& profile,
                 const std::string& visualization = "") {
  return "{\"Name\": \"S\", \"Type\": \"Sprocket\", \"Template\": \"" + tmpl + "\", \"Number Teeth\": " +
         std::to_string(teeth) + ", \"Gear Mass\": 27.68, \"Gear Inertia\": [0.646, 0.883, 0.646], " +
         "\"Axle Inertia\": 0.4, \"Gear Separation\": " + std::to_string(separation) +
         ", \"Lateral Backlash\": 0.02, \"Profile\": {" + profile + "}, " + kMaterial + visualization + "}";
}

// M113_SprocketSinglePin_Left.json, M113_SprocketDoublePin_Left.json and
// M113_SprocketBand_Left.json's gears
std::string single_pin(const std::string& visualization = "") {
  return gear("SprocketSinglePin", 10, 0.225,
              "\"Addendum Radius\": 0.2605, \"Arc Radius\": 0.089, \"Arc Centers Radius\": 0.3, "
              "\"Assembly Radius\": 0.245",
              visualization);
}
std::string double_pin() {
  return gear("SprocketDoublePin", 10, 0.278,
              "\"Addendum Radius\": 0.2715, \"Arc Radius\": 0.0223, \"Assembly Radius\": 0.242, "
              "\"Arc Center Height\": 0.2371, \"Arc Center Offset\": 0.0464");
}
std::string band() {
  return gear("SprocketBand", 17, 0.278,
              "\"Outer Radius\": 0.24, \"Base Width\": 0.055, \"Tip Width\": 0.0133, \"Tooth Depth\": 0.0402, "
              "\"Arc Radius\": 0.264, \"Assembly Radius\": 0.24, \"Addendum Radius\": 0.22");
}

// A sprocket built on a fixed chassis at the origin, its meshes read back.
struct Gear {
  TempFolder dir;
  std::unique_ptr<LoadedConfig> config;
  System system;
  SubsystemPtr subsystem;
  BodyId chassis;

  void build(const std::string& text) {
    dir.write("sprocket.json", text);
    config = std::make_unique<LoadedConfig>(dir.path(), "sprocket.json");
    Diagnostics d;
    subsystem = test::registry().instantiate(config->node(), {}, config->data(), d);
    ASSERT_TRUE(subsystem) << d.to_string();
    system.set_gravity(Vec3::Zero());
    BodySpec ch;
    ch.name = "chassis";
    ch.fixed = true;
    chassis = system.add_body(ch);
    BuildContext ctx{system};
    ctx.attach_to = chassis;
    ctx.chassis = chassis;
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  SprocketSubsystem& sprocket() const { return static_cast<SprocketSubsystem&>(*subsystem); }
  std::vector<VisualMesh> meshes() const {
    const auto* port = dynamic_cast<const VisualShapesPort*>(subsystem.get());
    EXPECT_TRUE(port) << "a sprocket offers VisualShapesPort";
    return port ? port->visual_meshes() : std::vector<VisualMesh>{};
  }
};

double radius(const Vec3& p) { return std::hypot(p.x(), p.z()); }

// The rim's vertices (radius at least `root`) on the face at the largest y,
// by angle.
std::vector<std::pair<double, double>> rim_by_angle(const VisualMesh& m, double root) {
  double y_max = -1e9;
  for (const Vec3& p : m.vertices_M) y_max = std::max(y_max, p.y());
  std::vector<std::pair<double, double>> out;
  for (const Vec3& p : m.vertices_M)
    if (std::abs(p.y() - y_max) < 1e-12 && radius(p) >= root - 1e-9)
      out.emplace_back(std::atan2(p.z(), p.x()), radius(p));
  std::sort(out.begin(), out.end());
  return out;
}

// Times the rim rises through `level` going once round.
int rises_through(const std::vector<std::pair<double, double>>& rim, double level) {
  int n = 0;
  for (std::size_t i = 0; i < rim.size(); ++i)
    n += rim[i].second < level && rim[(i + 1) % rim.size()].second >= level;
  return n;
}

struct Expected {
  const char* name;
  std::string config;
  int teeth;
  double separation, root, outer;
};

std::vector<Expected> corpus_gears() {
  const double b2 = kPi / 10, h = std::asin(0.055 / 2 / 0.24);
  return {
      {"SprocketSinglePin", single_pin(), 10, 0.225, 0.3 - 0.089, 0.2605},
      {"SprocketDoublePin", double_pin(), 10, 0.278, 0.2371 * std::cos(b2) + 0.0464 * std::sin(b2) - 0.0223, 0.2715},
      {"SprocketBand", band(), 17, 0.278, 0.24 * std::cos(h) - 0.0402, 0.24},
  };
}

TEST(SprocketVisual, GearPlatesFollowTheFilesToothGeometry) {
  for (const Expected& e : corpus_gears()) {
    SCOPED_TRACE(e.name);
    Gear g;
    g.build(e.config);
    if (HasFatalFailure()) return;
    const std::vector<VisualMesh> meshes = g.meshes();
    ASSERT_EQ(meshes.size(), 1u);
    const VisualMesh& m = meshes[0];
    EXPECT_EQ(m.body.index, g.sprocket().gear().index);
    EXPECT_TRUE(m.path.empty());
    ASSERT_FALSE(m.vertices_M.empty());
    ASSERT_FALSE(m.triangles_M.empty());
    // radii: the rim between root and outer circle, else one hub circle
    double hub = -1;
    for (const Vec3& p : m.vertices_M) {
      const double r = radius(p);
      EXPECT_LE(r, e.outer + 1e-9);
      if (r >= e.root - 1e-9) continue;
      if (hub < 0) hub = r;
      EXPECT_NEAR(r, hub, 1e-9) << "a vertex inside the root circle off the hub circle";
    }
    EXPECT_GT(hub, 0.3 * e.root);
    // the teeth: rises through the middle radius going round
    const std::vector<std::pair<double, double>> rim = rim_by_angle(m, e.root);
    // a face's cap and rim copies of 7 to 16 points a tooth
    EXPECT_GE(rim.size(), static_cast<std::size_t>(2 * 7 * e.teeth));
    EXPECT_LE(rim.size(), static_cast<std::size_t>(2 * 16 * e.teeth));
    EXPECT_EQ(rises_through(rim, 0.5 * (e.root + e.outer)), e.teeth);
    double r_min = 1e9, r_max = 0;
    for (const auto& [a, r] : rim) r_min = std::min(r_min, r), r_max = std::max(r_max, r);
    EXPECT_NEAR(r_max, e.outer, 2e-3);  // sampled: a tooth's top within a few mm
    EXPECT_NEAR(r_min, e.root, 2e-3);
    // along the axis: two plates of 0.03 m, their mid-planes at +-separation/2
    std::map<long, int> ys;
    for (const Vec3& p : m.vertices_M) ++ys[std::lround(p.y() * 1e9)];
    ASSERT_EQ(ys.size(), 4u);
    const double s = e.separation / 2, w = kPlateWidth / 2;
    const double expect[4] = {-s - w, -s + w, s - w, s + w};
    int k = 0;
    for (const auto& [y, count] : ys) EXPECT_NEAR(y * 1e-9, expect[k++], 1e-9);
    // closed, facing out: each directed edge once, its reverse once (by position)
    std::map<std::tuple<long, long, long>, int> id;
    auto key = [&](int v) {
      const Vec3& p = m.vertices_M[v];
      return id.emplace(std::make_tuple(std::lround(p.x() * 1e9), std::lround(p.y() * 1e9), std::lround(p.z() * 1e9)),
                        static_cast<int>(id.size()))
          .first->second;
    };
    std::map<std::pair<int, int>, int> edges;
    double volume = 0;
    for (const auto& t : m.triangles_M) {
      const int a = key(t[0]), b = key(t[1]), c = key(t[2]);
      ++edges[{a, b}], ++edges[{b, c}], ++edges[{c, a}];
      volume += m.vertices_M[t[0]].dot(m.vertices_M[t[1]].cross(m.vertices_M[t[2]])) / 6;
    }
    int unpaired = 0;
    for (const auto& [ab, n] : edges) unpaired += n != 1 || edges.count({ab.second, ab.first}) == 0;
    EXPECT_EQ(unpaired, 0);
    const double ring = 2 * kPlateWidth * kPi;
    EXPECT_GT(volume, ring * (e.root * e.root - hub * hub));
    EXPECT_LT(volume, ring * (e.outer * e.outer - hub * hub));
  }
}

TEST(SprocketVisual, TheDrawnGapTurnsToThePinAsTheContactDoes) {
  Gear g;
  g.build(single_pin());
  if (HasFatalFailure()) return;
  // a fixed pin at the assembly radius 15 deg off gap 0's centre line (-90
  // deg in the gear's (x, z)): engage() turns the teeth so the pin sits in
  // the gap, and the drawing's deepest point turns with them
  const double a = -kPi / 2 + 15 * kPi / 180, RA = 0.245;
  BodySpec b;
  b.name = "pin";
  b.fixed = true;
  b.position_W = Vec3(RA * std::cos(a), 0, RA * std::sin(a));
  const BodyId pin = g.system.add_body(b);
  SprocketEngagement e;
  e.pins.push_back({pin, Vec3::Zero(), 0.015, 0.15});
  e.material.young_modulus = 1e9;
  ASSERT_TRUE(g.sprocket().engage({e}, g.system).ok);
  const std::vector<VisualMesh> meshes = g.meshes();
  ASSERT_EQ(meshes.size(), 1u);
  // the rim's points in the gap below the middle radius, within half a
  // pitch of the pin: the gap's arc is sampled evenly from mouth to mouth,
  // so their mean angle is the gap's middle, at the pin
  const std::vector<std::pair<double, double>> rim = rim_by_angle(meshes[0], 0.211);
  const double mid = 0.5 * (0.211 + 0.2605);
  double sum = 0, deepest = 1e9;
  int n = 0;
  for (const auto& [angle, r] : rim) {
    const double off = std::remainder(angle - a, 2 * kPi);
    if (std::abs(off) < kPi / 10 && r < mid) sum += off, ++n, deepest = std::min(deepest, r);
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, 0, 1e-6);
  EXPECT_NEAR(deepest, 0.211, 2e-3);
}

TEST(SprocketVisual, AMeshFileThatExistsReplacesThePlates) {
  Gear g;
  std::filesystem::create_directories(g.dir.path() / "meshes");
  g.dir.write("meshes/gear.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
  g.build(single_pin(", \"Visualization\": {\"Mesh\": \"vehicle/meshes/gear.obj\"}"));
  if (HasFatalFailure()) return;
  const std::vector<VisualMesh> meshes = g.meshes();
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].name, "vehicle/meshes/gear.obj");
  EXPECT_FALSE(meshes[0].path.empty());
  EXPECT_TRUE(meshes[0].vertices_M.empty());
  EXPECT_EQ(meshes[0].body.index, g.sprocket().gear().index);
  EXPECT_GT(meshes[0].key.line, 0);  // where the file names it, for a warning

  Gear missing;
  missing.build(single_pin(", \"Visualization\": {\"Mesh\": \"vehicle/meshes/none.obj\"}"));
  if (HasFatalFailure()) return;
  const std::vector<VisualMesh> both = missing.meshes();
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].name, "vehicle/meshes/none.obj");
  EXPECT_TRUE(both[0].path.empty());  // the replay warns, naming it
  EXPECT_FALSE(both[1].vertices_M.empty());  // and draws the plates
}

}  // namespace
}  // namespace motive
