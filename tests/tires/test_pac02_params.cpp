// Pac02Tire's parameters: Chrono's JSON forms (a property file by name, or
// the coefficients inline), the property files of the corpus, and errors
// that name file, line and key.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "pac02_params.h"
#include "tir_file.h"

#include "motive/registry/config_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace motive::plugins::pac02_tire {
namespace {

namespace fs = std::filesystem;

ConfigValue parse(const std::string& text, const std::string& file = "tire.json") {
  Diagnostics d;
  std::optional<ConfigValue> v = parse_json(text, file, d);
  EXPECT_TRUE(v) << d.to_string();
  return v ? *v : ConfigValue{};
}

ConfigValue parse_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return parse(s.str(), path.string());
}

const fs::path kCorpus = motive_test::chrono_data_dir();
const fs::path kOwn = fs::path(MOTIVE_SOURCE_DIR) / "configs";

TEST(Pac02Params, ReadsMotivesHmmwvYamlAndItsPropertyFile) {
  Diagnostics d;
  const fs::path yaml = kOwn / "vehicles/hmmwv/HMMWV_Pac02Tire.yaml";
  const std::optional<ConfigValue> v = read_config_file(yaml, yaml.string(), d);
  ASSERT_TRUE(v) << d.to_string();
  const Params p = read_params(*v, {kOwn.string()});
  EXPECT_DOUBLE_EQ(p.coefficients.R0, 0.4699);
  EXPECT_DOUBLE_EQ(p.coefficients.Fz0, 35000);
  EXPECT_DOUBLE_EQ(p.coefficients.LFZO, 0.580904846);
  EXPECT_DOUBLE_EQ(p.width, 0.3175);
  EXPECT_DOUBLE_EQ(p.mass, 37.6);
  EXPECT_DOUBLE_EQ(p.inertia.y(), 6.69);
  EXPECT_DOUBLE_EQ(p.vertical.stiffness(), 1e6 * 0.4419);  // LCZ scales the stiffness
  EXPECT_DOUBLE_EQ(p.vertical.damping(), 500);
  EXPECT_TRUE(p.combined);
  EXPECT_TRUE(p.file_relaxation);
}

TEST(Pac02Params, EveryCorpusPac02JsonLoads) {
  if (!fs::is_directory(kCorpus)) GTEST_SKIP() << "no Chrono vehicle data at " << kCorpus;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    std::stringstream s;
    s << in.rdbuf();
    if (s.str().find("\"Pac02Tire\"") == std::string::npos) continue;
    SCOPED_TRACE(e.path().string());
    const ConfigValue node = parse(s.str(), e.path().string());
    // the registry's data path: the corpus root, then the file's folder
    const Params p = read_params(node, {kCorpus.string(), e.path().parent_path().string()});
    EXPECT_GT(p.coefficients.R0, 0.2);
    EXPECT_GT(p.coefficients.Fz0, 1000);
    EXPECT_LT(p.coefficients.PKY1, 0);  // ISO-W fits
    EXPECT_GT(p.mass, 0);
    ++n;
  }
  EXPECT_GE(n, 9);
}

TEST(Pac02Params, InlineJsonFormGivesTheSameNumbersAsItsProperty) {
  const fs::path f = kCorpus / "VW_microbus/json/van_Pac02Tire.json";
  if (!fs::is_regular_file(f)) GTEST_SKIP() << "no corpus file " << f;
  const Params p = read_params(parse_file(f), {kCorpus.string()});
  EXPECT_EQ(p.source, "inline coefficients");
  EXPECT_DOUBLE_EQ(p.coefficients.R0, 0.376);
  EXPECT_DOUBLE_EQ(p.coefficients.Fz0, 4700);
  EXPECT_DOUBLE_EQ(p.coefficients.PKY1, -12.536);
  EXPECT_DOUBLE_EQ(p.coefficients.QSY1, 0.01);
  EXPECT_DOUBLE_EQ(p.vertical.stiffness(), 332736.8);
  EXPECT_FALSE(p.combined);  // "Use Mode": 3
}

TEST(Pac02Params, EveryCorpusPropertyFileLoads) {
  if (!fs::is_directory(kCorpus)) GTEST_SKIP() << "no Chrono vehicle data at " << kCorpus;
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    if (e.path().extension() != ".tir") continue;
    SCOPED_TRACE(e.path().string());
    const Params p = read_tir(e.path().string());
    EXPECT_GT(p.coefficients.R0, 0.2);
    pac02::Inputs in;
    in.Fz = p.coefficients.Fz0, in.alpha = -0.05, in.kappa = 0.05;
    const pac02::Forces f = pac02::evaluate(p.coefficients, in);
    EXPECT_GT(f.Fy, 0);  // moving right: pushed left
    EXPECT_GT(f.Fx, 0);  // driving
    ++n;
  }
  EXPECT_GE(n, 15);
}

const std::string kTir = R"([UNITS]
LENGTH = 'meter'
FORCE  = 'newton'
[DIMENSION]
UNLOADED_RADIUS = 0.4
WIDTH = 0.2
[VERTICAL]
VERTICAL_STIFFNESS = 2e5
VERTICAL_DAMPING = 50
FNOMIN = 4000
[LONGITUDINAL_COEFFICIENTS]
PCX1 = 1.6
PDX1 = 1.0
PKX1 = 20
[LATERAL_COEFFICIENTS]
PCY1 = 1.4
PDY1 = 0.9
PKY1 = -15
PKY2 = 1.7
SOMETHING_NEW = 1.0
)";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "pac02_params";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string error_of(const std::string& tir_text) {
  const fs::path f = write("t.tir", tir_text);
  try {
    read_tir(f.string());
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

TEST(Pac02Params, UnknownKeyIsKeptWithAWarningNamingLineAndKey) {
  const Params p = read_tir(write("ok.tir", kTir).string());
  bool found = false;
  for (const std::string& w : p.warnings)
    if (w.find("SOMETHING_NEW (line 20)") != std::string::npos && w.find("ok.tir") != std::string::npos) found = true;
  EXPECT_TRUE(found) << (p.warnings.empty() ? "no warnings" : p.warnings[0]);
  EXPECT_FALSE(p.file_relaxation);  // no PTX/PTY: fixed lengths
  EXPECT_DOUBLE_EQ(p.sigma_alpha_fixed, 0.4);
}

TEST(Pac02Params, FileInMillimetresKilonewtonsAndDegreesReadsAsSi) {
  std::string text = kTir;
  text.replace(text.find("LENGTH = 'meter'"), 16, "LENGTH = 'mm'");
  text.replace(text.find("FORCE  = 'newton'"), 17, "FORCE  = 'kN'\nANGLE  = 'deg'");
  text.replace(text.find("UNLOADED_RADIUS = 0.4"), 21, "UNLOADED_RADIUS = 400");
  text.replace(text.find("WIDTH = 0.2"), 11, "WIDTH = 200");
  text.replace(text.find("VERTICAL_STIFFNESS = 2e5"), 24, "VERTICAL_STIFFNESS = 0.2");  // kN/mm
  text.replace(text.find("VERTICAL_DAMPING = 50"), 21, "VERTICAL_DAMPING = 0.00005");  // kN s/mm
  text.replace(text.find("FNOMIN = 4000"), 13, "FNOMIN = 4\n[SLIP_ANGLE_RANGE]\nALPMAX = 45");
  const Params p = read_tir(write("mm.tir", text).string());
  EXPECT_DOUBLE_EQ(p.coefficients.R0, 0.4);
  EXPECT_DOUBLE_EQ(p.width, 0.2);
  EXPECT_DOUBLE_EQ(p.coefficients.Fz0, 4000);
  EXPECT_NEAR(p.vertical.stiffness(), 2e5, 1e-6);
  EXPECT_NEAR(p.vertical.damping(), 50, 1e-9);
  EXPECT_NEAR(p.coefficients.ALPMAX, M_PI / 4, 1e-15);
  EXPECT_DOUBLE_EQ(p.coefficients.PKY1, -15);  // dimensionless: as written
}

TEST(Pac02Params, MissingCoefficientNamesFileAndKey) {
  std::string text = kTir;
  text.replace(text.find("PKY1 = -15\n"), 11, "");
  const std::string m = error_of(text);
  EXPECT_NE(m.find("t.tir"), std::string::npos) << m;
  EXPECT_NE(m.find("PKY1 in [LATERAL_COEFFICIENTS]"), std::string::npos) << m;
}

TEST(Pac02Params, BadUnitNamesFileLineAndKey) {
  std::string text = kTir;
  text.replace(text.find("'newton'"), 8, "'stone'");
  const std::string m = error_of(text);
  EXPECT_NE(m.find("t.tir:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("FORCE"), std::string::npos) << m;
}

TEST(Pac02Params, GarbageLineNamesFileAndLine) {
  const std::string m = error_of(kTir + "PDY2 -0.1\n");
  EXPECT_NE(m.find("t.tir:21:"), std::string::npos) << m;
}

TEST(Pac02Params, UnphysicalValueNamesFileLineAndKey) {
  std::string text = kTir;
  text.replace(text.find("FNOMIN = 4000"), 13, "FNOMIN = -400");
  const std::string m = error_of(text);
  EXPECT_NE(m.find("t.tir:10"), std::string::npos) << m;
  EXPECT_NE(m.find("FNOMIN"), std::string::npos) << m;
}

TEST(Pac02Params, JsonErrorsNameTheJsonFileAndTheProperty) {
  const fs::path tir = write("bad.tir", kTir + "junk here\n");
  const std::string json = R"({"Mass": 10, "Inertia": [1, 2, 1], "TIR Specification File": ")" + tir.string() + "\"}";
  try {
    read_params(parse(json, "tire.json"), {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("tire.json"), std::string::npos) << m;
    EXPECT_NE(m.find("bad.tir:21"), std::string::npos) << m;
  }
  try {
    read_params(parse(R"({"Mass": 10, "Inertia": [1, 2, 1], "TIR Specification File": "nowhere.tir"})"), {"/tmp"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.tir"), std::string::npos) << e.what();
  }
  // inline form: a missing coefficient names the file and the key
  try {
    read_params(parse(R"({"Mass": 10, "Inertia": [1, 2, 1], "Dimension": {"Unloaded Radius": 0.3}})", "inline.json"),
                {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("inline.json"), std::string::npos) << m;
    EXPECT_NE(m.find("PKY1"), std::string::npos) << m;
    EXPECT_NE(m.find("Nominal Wheel Load"), std::string::npos) << m;
  }
}

// ---- TYRESIDE ----

TEST(Pac02Params, TyresideIsReadFromTheModelSection) {
  EXPECT_EQ(read_tir((kOwn / "vehicles/hmmwv/HMMWV_Pac02Tire.tir").string()).measured_side, TireSide::Left);
  // absent: LEFT, MF-Tyre's default
  EXPECT_EQ(read_tir(write("none.tir", kTir).string()).measured_side, TireSide::Left);
  EXPECT_EQ(read_tir(write("r.tir", "[MODEL]\nTYRESIDE = 'RIGHT'\n" + kTir).string()).measured_side, TireSide::Right);
  EXPECT_EQ(read_tir(write("l.tir", "[MODEL]\nTYRESIDE = 'Left'\n" + kTir).string()).measured_side, TireSide::Left);
  EXPECT_EQ(read_tir(write("u.tir", "[MODEL]\nTYRESIDE = 'UNKNOWN'\n" + kTir).string()).measured_side,
            TireSide::Unknown);
}

TEST(Pac02Params, CorpusTyresidesAreRead) {
  const fs::path feda = kCorpus / "feda/tires/335_65R22_5_G275MSA_60psi.tir";
  const fs::path sedan = kCorpus / "sedan/tire/Sedan_Pac02Tire.tir";
  if (!fs::is_regular_file(feda) || !fs::is_regular_file(sedan)) GTEST_SKIP() << "no corpus files";
  EXPECT_EQ(read_tir(feda.string()).measured_side, TireSide::Unknown);
  EXPECT_EQ(read_tir(sedan.string()).measured_side, TireSide::Left);
}

TEST(Pac02Params, BadTyresideNamesFileLineAndKey) {
  const std::string m = error_of("[MODEL]\nTYRESIDE = 'MIDDLE'\n" + kTir);
  EXPECT_NE(m.find("t.tir:2"), std::string::npos) << m;
  EXPECT_NE(m.find("TYRESIDE"), std::string::npos) << m;
  EXPECT_NE(m.find("MIDDLE"), std::string::npos) << m;
}

TEST(Pac02Params, JsonTyresideOverridesTheFilesAndIsChecked) {
  const fs::path tir = write("side.tir", kTir);
  const std::string head = R"({"Mass": 10, "Inertia": [1, 2, 1], "TIR Specification File": ")" + tir.string() + "\"";
  EXPECT_EQ(read_params(parse(head + "}"), {}).measured_side, TireSide::Left);
  EXPECT_EQ(read_params(parse(head + R"(, "TYRESIDE": "RIGHT"})"), {}).measured_side, TireSide::Right);
  try {
    read_params(parse(head + R"(, "TYRESIDE": 3})", "side.json"), {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("side.json"), std::string::npos) << m;
    EXPECT_NE(m.find("LEFT"), std::string::npos) << m;
  }
}

// "Slip Curve": Chrono's slip limits unless "full" is asked for; anything
// else is an error naming the file and the expected values.
TEST(Pac02Params, SlipCurveIsChronoUnlessFullIsAskedFor) {
  const fs::path tir = write("curve.tir", kTir);
  const std::string head = R"({"Mass": 10, "Inertia": [1, 2, 1], "TIR Specification File": ")" + tir.string() + "\"";
  EXPECT_TRUE(read_params(parse(head + "}"), {}).chrono_slip_limits);
  EXPECT_TRUE(read_tir(tir.string()).chrono_slip_limits);
  EXPECT_TRUE(read_params(parse(head + R"(, "Slip Curve": "chrono"})"), {}).chrono_slip_limits);
  EXPECT_FALSE(read_params(parse(head + R"(, "Slip Curve": "full"})"), {}).chrono_slip_limits);
  try {
    read_params(parse(head + R"(,
  "Slip Curve": "capped"})", "curve.json"), {});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("curve.json:2"), std::string::npos) << m;
    EXPECT_NE(m.find("\"full\""), std::string::npos) << m;
    EXPECT_NE(m.find("capped"), std::string::npos) << m;
  }
}

TEST(Pac02Params, TurnSlipCoefficientsAreWarnedAboutAsNotUsed) {
  const Params p = read_tir(write("turn.tir", kTir + "PDYP1 = 0.4\nPKYP1 = 1\n").string());
  bool found = false;
  for (const std::string& w : p.warnings)
    found = found || (w.find("turn-slip") != std::string::npos && w.find("PDYP1 (line 21)") != std::string::npos &&
                      w.find("PKYP1") != std::string::npos);
  EXPECT_TRUE(found) << (p.warnings.empty() ? "no warnings" : p.warnings.back());
}

TEST(Pac02Params, BadRangeNamesTheKeys) {
  const std::string m = error_of(kTir + "[LONG_SLIP_RANGE]\nKPUMIN = 0.5\nKPUMAX = 0.2\n");
  EXPECT_NE(m.find("KPUMAX"), std::string::npos) << m;
  EXPECT_NE(m.find("t.tir:23"), std::string::npos) << m;
  const std::string f = error_of(kTir + "[VERTICAL_FORCE_RANGE]\nFZMIN = 5000\nFZMAX = 100\n");
  EXPECT_NE(f.find("FZMAX"), std::string::npos) << f;
}

}  // namespace
}  // namespace motive::plugins::pac02_tire
