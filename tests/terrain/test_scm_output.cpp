// SCM output files (plugins/terrain/scm/scm_output.h, image_writer.h): the
// images are read back with libpng's own reader and compared with values
// worked out here: the colour map's documented stops interpolated by hand,
// the image size from the nodes' bounding rectangle, the footprint counted
// from the box geometry (the grid nodes strictly inside the boxes' outline),
// and the pressure under a flat box from Bekker's p = k_phi z^n (Wong, Theory
// of Ground Vehicles, 4th ed., eq. 2.52, k_c = 0).  Chrono's co-simulation
// SCM files are read through the registry.
#include "support/chrono_data.h"
#include "support/subsystem_loader.h"
#include "support/temp_dir.h"
#include "scm_output.h"
#include "scm_params.h"
#include "scm_soil.h"

#include "motive/registry/config_reader.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace motive {
namespace {

namespace fs = std::filesystem;
using namespace plugins::scm;

// A PNG as libpng reads it: size, channels, pixels row by row, text chunks.
struct ReadPng {
  bool ok = false;
  int width = 0, height = 0, channels = 0, bit_depth = 0;
  std::vector<unsigned char> pixels;
  std::map<std::string, std::string> text;
  Rgb rgb(int col, int row) const {
    const unsigned char* p = &pixels[(static_cast<std::size_t>(row) * width + col) * channels];
    return {p[0], p[1], p[2]};
  }
  int gray(int col, int row) const { return pixels[(static_cast<std::size_t>(row) * width + col) * channels]; }
};

bool read_png_into(std::FILE* f, ReadPng& out) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  out.channels = png_get_channels(png, info);
  out.bit_depth = png_get_bit_depth(png, info);
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * out.channels);
  for (int r = 0; r < out.height; ++r)
    png_read_row(png, out.pixels.data() + static_cast<std::size_t>(r) * out.width * out.channels, nullptr);
  png_read_end(png, info);
  png_textp text = nullptr;
  const int n = png_get_text(png, info, &text, nullptr);
  for (int k = 0; k < n; ++k) out.text[text[k].key] = std::string(text[k].text, text[k].text_length);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

ReadPng read_png(const fs::path& path) {
  ReadPng out;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return out;
  out.ok = read_png_into(f, out);
  std::fclose(f);
  return out;
}

fs::path temp(const std::string& name) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "scm_output";
  fs::create_directories(dir);
  return dir / name;
}

std::string text_of(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// linear between two 8-bit values, rounded half away from zero
int mix(int a, int b, double u) { return static_cast<int>(std::lround(a + u * (b - a))); }

// The stops the header documents: white, #fade78, #e8882a, #a03020, #300c20 at 0, 1/4, 1/2, 3/4, 1.
TEST(ScmOutputColourMap, EndsAndInterpolatedColoursAreTheDocumentedOnes) {
  EXPECT_EQ(colour_of(0), (Rgb{255, 255, 255}));
  EXPECT_EQ(colour_of(-3), (Rgb{255, 255, 255}));
  EXPECT_EQ(colour_of(std::nan("")), (Rgb{255, 255, 255}));
  EXPECT_EQ(colour_of(0.5), (Rgb{0xe8, 0x88, 0x2a}));
  EXPECT_EQ(colour_of(1), (Rgb{0x30, 0x0c, 0x20}));
  EXPECT_EQ(colour_of(7), (Rgb{0x30, 0x0c, 0x20}));
  // a tenth of the way from the 3/4 stop to the end
  EXPECT_EQ(colour_of(0.775), (Rgb{static_cast<std::uint8_t>(mix(0xa0, 0x30, 0.1)),
                                   static_cast<std::uint8_t>(mix(0x30, 0x0c, 0.1)),
                                   static_cast<std::uint8_t>(mix(0x20, 0x20, 0.1))}));
}

// Deeper must look darker: Rec. 709 luminance falls along the map.
TEST(ScmOutputColourMap, LuminanceFallsMonotonically) {
  double last = 1e9;
  for (int k = 0; k <= 1000; ++k) {
    const Rgb c = colour_of(k / 1000.0);
    const double y = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_LE(y, last + 1e-9) << "t = " << k / 1000.0;
    last = y;
  }
}

// A synthetic field: a 5 x 3 block of nodes i in [10, 14], j in [20, 22]
// with sinkage 0.01 (i - 10) + 0.001 (j - 20) m and pressure 1000 (i - 10) Pa,
// and one node (17, 25) of sinkage 0.08 m (the deepest) and 500 Pa.
std::vector<NodeSample> synthetic_field() {
  std::vector<NodeSample> nodes;
  for (int i = 10; i <= 14; ++i)
    for (int j = 20; j <= 22; ++j) nodes.push_back({i, j, 0.01 * (i - 10) + 0.001 * (j - 20), 1000.0 * (i - 10)});
  nodes.push_back({17, 25, 0.08, 500});
  return nodes;
}

TEST(ScmOutputImages, SyntheticFieldReadsBackWithItsSizeColoursAndScale) {
  const std::vector<NodeSample> nodes = synthetic_field();
  const fs::path prefix = temp("synthetic");
  const GridFrame frame{-5.0, -2.0, 0.1};
  const std::vector<std::string> problems = write_field_files(nodes, frame, prefix.string(), 4096);
  ASSERT_TRUE(problems.empty()) << problems.front();

  // bounding rectangle i in [10, 17], j in [20, 25]: 8 x 6 pixels, row 0 = j 25
  const ReadPng s = read_png(prefix.string() + "_sinkage.png");
  ASSERT_TRUE(s.ok);
  EXPECT_EQ(s.width, 8);
  EXPECT_EQ(s.height, 6);
  EXPECT_EQ(s.channels, 3);
  EXPECT_EQ(s.bit_depth, 8);
  auto px = [&](const ReadPng& img, int i, int j) { return img.rgb(i - 10, 25 - j); };
  EXPECT_EQ(px(s, 17, 25), (Rgb{0x30, 0x0c, 0x20}));   // deepest: the end of the map
  EXPECT_EQ(px(s, 10, 20), (Rgb{255, 255, 255}));      // sinkage 0
  EXPECT_EQ(px(s, 16, 23), (Rgb{255, 255, 255}));      // no node: undisturbed
  // node (12, 21): 0.021 m of 0.08 -> t = 0.2625, 5 % from the 1/4 stop to the 1/2 stop
  const double u = (0.021 / 0.08 - 0.25) / 0.25;
  EXPECT_EQ(px(s, 12, 21), (Rgb{static_cast<std::uint8_t>(mix(0xfa, 0xe8, u)),
                                static_cast<std::uint8_t>(mix(0xde, 0x88, u)),
                                static_cast<std::uint8_t>(mix(0x78, 0x2a, u))}));
  EXPECT_DOUBLE_EQ(std::stod(s.text.at("Scale Min")), 0.0);
  EXPECT_DOUBLE_EQ(std::stod(s.text.at("Scale Max")), 0.08);
  EXPECT_EQ(s.text.at("Unit"), "m");
  EXPECT_EQ(s.text.at("Lower Left Node"), "10 20");
  EXPECT_EQ(s.text.at("Nodes Per Pixel"), "1 x 1");
  // node 10 at x = -5 + 10 * 0.1, node 20 at y = -2 + 20 * 0.1
  std::istringstream ll(s.text.at("Lower Left [m]"));
  double x0 = 0, y0 = 0;
  ll >> x0 >> y0;
  EXPECT_NEAR(x0, -4.0, 1e-12);
  EXPECT_NEAR(y0, 0.0, 1e-12);

  // pressure: 0 .. 4000 Pa; node (14, 22) is the highest, (12, 20) half of it
  const ReadPng p = read_png(prefix.string() + "_pressure.png");
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(px(p, 14, 22), (Rgb{0x30, 0x0c, 0x20}));
  EXPECT_EQ(px(p, 12, 20), (Rgb{0xe8, 0x88, 0x2a}));
  EXPECT_EQ(p.text.at("Unit"), "Pa");
  EXPECT_DOUBLE_EQ(std::stod(p.text.at("Scale Max")), 4000.0);

  // height = -sinkage: the scale runs from -0.08 (deepest, t = 0) to 0 (white end)
  const ReadPng h = read_png(prefix.string() + "_height.png");
  ASSERT_TRUE(h.ok);
  EXPECT_EQ(px(h, 17, 25), (Rgb{255, 255, 255}));
  EXPECT_EQ(px(h, 16, 23), (Rgb{0x30, 0x0c, 0x20}));
  EXPECT_DOUBLE_EQ(std::stod(h.text.at("Scale Min")), -0.08);

  // the footprint: gray, exactly the 16 stored nodes white
  const ReadPng f = read_png(prefix.string() + "_footprint.png");
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.channels, 1);
  int white = 0, black = 0;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) white += f.gray(c, r) == 255, black += f.gray(c, r) == 0;
  EXPECT_EQ(white, 16);
  EXPECT_EQ(black, 8 * 6 - 16);
  EXPECT_EQ(f.gray(17 - 10, 0), 255);
  EXPECT_EQ(f.gray(15 - 10, 25 - 21), 0);

  // the SVG overview names its PNG and shows the scale's ends
  const std::string svg = text_of(prefix.string() + "_sinkage.svg");
  EXPECT_NE(svg.find("href=\"synthetic_sinkage.png\""), std::string::npos);
  EXPECT_NE(svg.find(">0.08 m</text>"), std::string::npos);
  EXPECT_NE(svg.find(">0 m</text>"), std::string::npos);
}

// A footprint wider than the largest side: 100 x 10 nodes into 16 pixels
// -> blocks of ceil(100 / 16) = 7 nodes, ceil(100 / 7) = 15 x ceil(10 / 7) = 2 pixels.
TEST(ScmOutputImages, LargeFootprintIsShownInBlocks) {
  std::vector<NodeSample> nodes;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 10; ++j) nodes.push_back({1000 + i, 50 + j, i == 99 && j == 0 ? 0.2 : 0.01, 0});
  const FieldRaster r = rasterize(nodes, Field::Sinkage, 16);
  EXPECT_EQ(r.block, 7);
  EXPECT_EQ(r.width, 15);
  EXPECT_EQ(r.height, 2);
  long stored = 0;
  for (std::uint32_t s : r.stored) stored += s;
  EXPECT_EQ(stored, 1000);
  // node (1099, 50): column 99 / 7 = 14, bottom row; the block shows its deepest node
  EXPECT_FLOAT_EQ(r.value(14, 1), 0.2f);
  EXPECT_FLOAT_EQ(r.value(0, 0), 0.01f);
  const fs::path prefix = temp("blocks");
  ASSERT_TRUE(write_field_files(nodes, GridFrame{}, prefix.string(), 16).empty());
  const ReadPng f = read_png(prefix.string() + "_footprint.png");
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.width, 15);
  EXPECT_EQ(f.height, 2);
  EXPECT_EQ(f.text.at("Nodes Per Pixel"), "7 x 7");
}

Params soil_params(const std::string& prefix) {
  Params p;
  p.length = 2, p.width = 2, p.spacing = 0.02;
  p.bekker_kphi = 2e6, p.bekker_kc = 0, p.bekker_n = 1.1;
  p.friction_angle = 30 * std::numbers::pi / 180, p.janosi_k = 0.01;
  p.elastic_stiffness = 2e8, p.damping = 3e4;
  p.output_prefix = prefix;
  return p;
}

// Nodes x_min + i dx strictly inside (c - e, c + e), counted on the grid.
int nodes_inside(double x_min, double dx, int n, double c, double e) {
  int count = 0;
  for (int i = 0; i <= n; ++i) count += std::abs(x_min + i * dx - c) < e;
  return count;
}

// Two flat boxes pressed 1 cm into the soil, one after the other: the
// footprint is both outlines; at the end only the second carries pressure,
// Bekker's k_phi z^n at z = 1 cm; the first has sprung back elastically by p / K_e.
TEST(ScmOutputImages, FootprintOfTwoPressesCountsTheTouchedNodesExactly) {
  const fs::path prefix = temp("two_presses");
  SoilGrid soil(soil_params(prefix.string()));
  const ContactShape box = ContactShape::box(Vec3(0.2, 0.1, 0.05));
  const double depth = 0.01;
  const Vec3 centres[2] = {Vec3(0.013, -0.027, 0.05 - depth), Vec3(0.511, 0.309, 0.05 - depth)};
  int expected = 0;
  std::vector<int> in_contact;
  for (const Vec3& c : centres) {
    SoilContactBody b;
    b.body = BodyId{1};
    b.shape = &box;
    b.X_WS.translation() = c;
    b.p_W = c;
    const std::vector<SoilLoad> loads = soil.update(std::span(&b, 1), 0.01);
    const int n = nodes_inside(-1, 0.02, soil.nx(), c.x(), 0.2) * nodes_inside(-1, 0.02, soil.ny(), c.y(), 0.1);
    ASSERT_EQ(loads[0].nodes, n);
    expected += n;
  }
  ASSERT_EQ(expected, 2 * 20 * 10);
  const std::vector<std::string> problems = write_output_files(soil);
  ASSERT_TRUE(problems.empty()) << problems.front();

  const ReadPng f = read_png(prefix.string() + "_footprint.png");
  ASSERT_TRUE(f.ok);
  int white = 0;
  for (int r = 0; r < f.height; ++r)
    for (int c = 0; c < f.width; ++c) white += f.gray(c, r) == 255;
  EXPECT_EQ(white, expected);
  EXPECT_EQ(f.text.at("Stored Nodes"), std::to_string(expected));
  // bounding rectangle: x from -0.18 to 0.70 (45 nodes), y from -0.12 to 0.40 (27 nodes)
  EXPECT_EQ(f.width, 45);
  EXPECT_EQ(f.height, 27);

  // pixel of world (x, y): column (x + 0.18) / 0.02, row from the top (0.40 - y) / 0.02
  auto at = [](const ReadPng& img, double x, double y) {
    return img.rgb(static_cast<int>(std::lround((x + 0.18) / 0.02)), static_cast<int>(std::lround((0.40 - y) / 0.02)));
  };
  const double p_bekker = 2e6 * std::pow(depth, 1.1);
  const ReadPng p = read_png(prefix.string() + "_pressure.png");
  ASSERT_TRUE(p.ok);
  EXPECT_NEAR(std::stod(p.text.at("Scale Max")), p_bekker, 1e-6 * p_bekker);
  EXPECT_EQ(at(p, 0.50, 0.30), colour_of(1));   // under the second box
  EXPECT_EQ(at(p, 0.00, 0.00), colour_of(0));   // the first box has lifted
  // the largest pressure of the run: both boxes' Bekker pressure (kept as a float)
  const ReadPng pp = read_png(prefix.string() + "_peak_pressure.png");
  ASSERT_TRUE(pp.ok);
  EXPECT_NEAR(std::stod(pp.text.at("Scale Max")), p_bekker, 1e-6 * p_bekker);
  EXPECT_EQ(at(pp, 0.50, 0.30), colour_of(1));
  EXPECT_EQ(at(pp, 0.00, 0.00), colour_of(1));

  // sinkage: under the second box 1 cm; the first sprang back to 1 cm - p / K_e
  const ReadPng s = read_png(prefix.string() + "_sinkage.png");
  ASSERT_TRUE(s.ok);
  EXPECT_NEAR(std::stod(s.text.at("Scale Max")), depth, 1e-12);
  EXPECT_EQ(at(s, 0.50, 0.30), colour_of(1));
  EXPECT_EQ(at(s, 0.00, 0.00), colour_of((depth - p_bekker / 2e8) / depth));

  // the grid file: one line per stored node and a header
  const std::string csv = text_of(prefix.string() + "_sinkage.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), expected + 1);
}

// An unwritable prefix is reported with the file, not a crash.
TEST(ScmOutputImages, UnwritablePathIsReported) {
  const std::vector<NodeSample> nodes = synthetic_field();
  const std::vector<std::string> problems =
      write_field_files(nodes, GridFrame{}, "/nonexistent-folder/x/synthetic", 64);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems.front().find("/nonexistent-folder/x/synthetic_sinkage.png"), std::string::npos);
}

std::optional<ConfigValue> parse(const std::string& text, Diagnostics& d) { return parse_json(text, "soil.json", d); }

const char* kSoil = R"("Patch dimensions": { "Length": 4, "Width": 2 }, "Grid spacing": 0.05,
  "Soil parameters": { "Bekker Kphi": 2e6, "Bekker Kc": 0, "Bekker n exponent": 1.1,
    "Mohr cohesive limit": 0, "Mohr friction limit": 30, "Janosi shear coefficient": 0.01,
    "Elastic stiffness": 2e8, "Damping": 3e4 })";

TEST(ScmOutputParams, PrefixAndLargestImageSideAreRead) {
  Diagnostics d;
  const auto v = parse(std::string("{ ") + kSoil + R"(, "Output": { "Prefix": "out/run", "Largest Image Side": 512 } })", d);
  ASSERT_TRUE(v) << d.to_string();
  const Params p = read_params(*v);
  EXPECT_EQ(p.output_prefix, "out/run");
  EXPECT_EQ(p.image_max_side, 512);
  const auto none = parse(std::string("{ ") + kSoil + " }", d);
  EXPECT_EQ(read_params(*none).output_prefix, "");
  EXPECT_EQ(read_params(*none).image_max_side, 2048);
}

TEST(ScmOutputParams, TooSmallImageSideNamesTheKey) {
  Diagnostics d;
  const auto v = parse(std::string("{ ") + kSoil + R"(, "Output": { "Largest Image Side": 3 } })", d);
  ASSERT_TRUE(v) << d.to_string();
  try {
    read_params(*v);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("soil.json"), std::string::npos) << m;
    EXPECT_NE(m.find("/Output/Largest Image Side"), std::string::npos) << m;
    EXPECT_NE(m.find("got 3"), std::string::npos) << m;
  }
}

// Motive's 1 km patch (the memory benchmark's) is a valid terrain: on the
// patch to +-500 m, off it beyond, with its output prefix.
TEST(ScmOutputParams, OneKilometrePatchConfigLoads) {
  const test_loader::Loaded l = test_loader::load(fs::path(MOTIVE_CONFIGS), "terrain/scm_1km.yaml");
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  EXPECT_EQ(l.terrain()->height(499.9, -499.9), 0.0);
  EXPECT_TRUE(std::isnan(l.terrain()->height(500.1, 0.0)));
  Diagnostics d;
  const auto v = read_config_file(fs::path(MOTIVE_CONFIGS) / "terrain/scm_1km.yaml", "scm_1km.yaml", d);
  ASSERT_TRUE(v) << d.to_string();
  const Params p = read_params(*v);
  EXPECT_EQ(p.spacing, 0.02);
  EXPECT_EQ(p.output_prefix, "out/scm_1km");
}

// Chrono's co-simulation SCM files say "Type": "SCM" and no "Template", so
// ConfigTree makes no node of them (registry/src/config_tree.cpp needs both).
// Given the node (Terrain, SCMTerrain), the plugin reads them as they are:
// the patch extent (4 m x 1 m about the origin) and the friction tan(phi)
// come back through the terrain interface, the soil numbers through read_params.
struct CosimFile {
  const char* name;
  double kphi, elastic_stiffness, friction_deg;
};

void PrintTo(const CosimFile& c, std::ostream* os) { *os << c.name; }

class ScmOutputCosim : public ::testing::TestWithParam<CosimFile> {};

TEST_P(ScmOutputCosim, ChronosCosimFileLoadsThroughTheRegistry) {
  const CosimFile c = GetParam();
  const fs::path path = motive_test::chrono_data_dir() / "cosim/terrain" / c.name;
  if (!fs::exists(path)) GTEST_SKIP() << "no Chrono data at " << path;
  Diagnostics d;
  ConfigFile file;
  file.path = path;
  file.display = std::string("cosim/terrain/") + c.name;
  std::optional<ConfigValue> root = read_config_file(path, file.display, d);
  ASSERT_TRUE(root) << d.to_string();
  file.root = std::move(*root);
  ASSERT_EQ(read_string(file.root, "Type", ""), "SCM");
  ASSERT_EQ(file.root.find("Template"), nullptr);

  const Params p = read_params(file.root);
  EXPECT_EQ(p.length, 4);
  EXPECT_EQ(p.width, 1);
  EXPECT_EQ(p.spacing, 0.1);
  EXPECT_EQ(p.bekker_kphi, c.kphi);
  EXPECT_EQ(p.bekker_kc, 0);
  EXPECT_EQ(p.bekker_n, 1.1);
  EXPECT_EQ(p.cohesion, 0);
  EXPECT_NEAR(p.friction_angle, c.friction_deg * std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(p.janosi_k, 0.01);
  EXPECT_EQ(p.elastic_stiffness, c.elastic_stiffness);
  EXPECT_EQ(p.damping, 3e4);

  ConfigNode node;
  node.file = &file;
  node.type = "Terrain";
  node.template_name = "SCMTerrain";
  const DataPath data = DataPath::standard({path.parent_path()}, false);
  ValidationOptions options;
  options.data = &data;
  const SubsystemPtr s = test_loader::registry().instantiate(node, options, data, d);
  ASSERT_NE(s, nullptr) << d.to_string();
  ASSERT_STREQ(s->category(), "Terrain");
  const auto* t = static_cast<const TerrainSubsystem*>(s.get());
  EXPECT_EQ(t->height(1.99, 0.49), 0.0);
  EXPECT_TRUE(std::isnan(t->height(0.0, 0.6)));
  EXPECT_TRUE(std::isnan(t->height(2.01, 0.0)));
  EXPECT_NEAR(t->friction(0.3, 0.1), std::tan(c.friction_deg * std::numbers::pi / 180), 1e-15);
}

// The whole path, ConfigTree and registry, once config_tree.cpp maps a file
// with "Type": "SCM" and no "Template" to (Terrain, SCMTerrain).
TEST_P(ScmOutputCosim, ChronosCosimFileLoadsThroughTheConfigTree) {
  const CosimFile c = GetParam();
  const fs::path dir = motive_test::chrono_data_dir() / "cosim/terrain";
  if (!fs::exists(dir / c.name)) GTEST_SKIP() << "no Chrono data at " << dir / c.name;
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(c.name, DataPath::standard({dir}, false), d, false);
  if (tree.nodes().empty())
    GTEST_SKIP() << "ConfigTree makes no node of a file without \"Template\" (registry change pending)";
  const test_loader::Loaded l = test_loader::load(dir, c.name);
  ASSERT_NE(l.terrain(), nullptr) << l.messages;
  EXPECT_EQ(l.terrain()->height(1.99, 0.49), 0.0);
  EXPECT_TRUE(std::isnan(l.terrain()->height(0.0, 0.6)));
  EXPECT_NEAR(l.terrain()->friction(0.3, 0.1), std::tan(c.friction_deg * std::numbers::pi / 180), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(SoftAndHard, ScmOutputCosim,
                         ::testing::Values(CosimFile{"scm_soft.json", 2e6, 4e7, 30},
                                           CosimFile{"scm_hard.json", 2e7, 2e8, 20}),
                         [](const auto& info) { return std::string(info.param.name).substr(4, 4); });

}  // namespace
}  // namespace motive
