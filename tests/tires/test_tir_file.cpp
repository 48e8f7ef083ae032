// The TNO/ADAMS property file reader (plugins/tires/common/tir_file.h):
// sections, comments, quoted strings, tables, [UNITS] conversion to SI,
// keys kept and reported when unused, and errors that name file, line and
// key.  The corpus's .tir files all load (skipped without the corpus).
#include "support/chrono_data.h"
#include "tir_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace motive::plugins::tire_common {
namespace {

namespace fs = std::filesystem;

const char* kSample = R"($---------------------------------------------- units
[UNITS]
LENGTH   = 'mm'        $ millimetres
FORCE    = 'kN'
ANGLE    = 'deg'
MASS     = 'kg'
TIME     = 'second'
! a comment line of the other kind
[MODEL]
PROPERTY_FILE_FORMAT = 'PAC2002'
USE_MODE = 14  ! trailing comment of the other kind
[DIMENSION]
UNLOADED_RADIUS = 469.9   $Free tyre radius
WIDTH           = 3.175e+2
[VERTICAL]
VERTICAL_STIFFNESS = 441.9    $ kN/mm = 441.9e3 N/mm
VERTICAL_DAMPING   = 0.5      $ kN s/mm
FNOMIN  = 35
LONGVL  = 16700               $ mm/s
[SLIP_ANGLE_RANGE]
ALPMAX  = 90
[LATERAL_COEFFICIENTS]
PKY1 = -10.289
MY_OWN_KEY = 3.5
[DEFLECTION_LOAD_CURVE]
{pen   fz}
0   0
10  2.0
20  4.5
)";

TEST(TirFile, ConvertsUnitsToSi) {
  const TirFile f = TirFile::parse(kSample, "sample.tir");
  EXPECT_DOUBLE_EQ(f.number("UNLOADED_RADIUS", dim::length), 0.4699);
  EXPECT_DOUBLE_EQ(f.number("WIDTH", dim::length), 0.3175);
  EXPECT_DOUBLE_EQ(f.number("FNOMIN", dim::force), 35000);
  EXPECT_DOUBLE_EQ(f.number("VERTICAL_STIFFNESS", dim::stiffness), 441.9e3 / 1e-3);
  EXPECT_DOUBLE_EQ(f.number("VERTICAL_DAMPING", dim::damping), 0.5e3 / 1e-3);
  EXPECT_DOUBLE_EQ(f.number("LONGVL", dim::speed), 16.7);
  EXPECT_DOUBLE_EQ(f.number("ALPMAX", dim::angle), M_PI / 2);
  // dimensionless coefficients are as written
  EXPECT_DOUBLE_EQ(f.number("PKY1", dim::none), -10.289);
  const auto curve = f.table("DEFLECTION_LOAD_CURVE", {dim::length, dim::force});
  ASSERT_TRUE(curve);
  ASSERT_EQ(curve->size(), 3u);
  EXPECT_DOUBLE_EQ((*curve)[2][0], 0.020);
  EXPECT_DOUBLE_EQ((*curve)[2][1], 4500);
}

TEST(TirFile, ReadsStringsSectionsAndComments) {
  const TirFile f = TirFile::parse(kSample, "sample.tir");
  EXPECT_EQ(f.text("PROPERTY_FILE_FORMAT").value(), "PAC2002");
  EXPECT_DOUBLE_EQ(f.number("USE_MODE", dim::none), 14);
  const TirEntry* e = f.find("UNLOADED_RADIUS");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->section, "DIMENSION");
  EXPECT_EQ(e->line, 13);
  EXPECT_FALSE(f.find("NOT_THERE"));
}

TEST(TirFile, KeepsUnknownKeysAndListsThemUnused) {
  const TirFile f = TirFile::parse(kSample, "sample.tir");
  f.number("PKY1", dim::none);
  bool found = false;
  for (const TirEntry* e : f.unused()) {
    EXPECT_NE(e->key, "PKY1");
    EXPECT_NE(e->key, "LENGTH");  // [UNITS] is read by the reader itself
    if (e->key == "MY_OWN_KEY") {
      found = true;
      EXPECT_EQ(e->line, 24);
      EXPECT_DOUBLE_EQ(e->number, 3.5);
    }
  }
  EXPECT_TRUE(found);
}

// the message of parsing `text`, empty when it parses
std::string error_of(const std::string& text) {
  try {
    TirFile::parse(text, "bad.tir");
  } catch (const TirError& e) {
    return e.what();
  }
  return {};
}

TEST(TirFile, BadUnitNamesFileLineAndKey) {
  const std::string m = error_of("[UNITS]\nLENGTH = 'meter'\nFORCE = 'furlong'\n");
  EXPECT_NE(m.find("bad.tir:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("FORCE"), std::string::npos) << m;
  EXPECT_NE(m.find("furlong"), std::string::npos) << m;
}

TEST(TirFile, GarbageLineNamesFileAndLine) {
  const std::string m = error_of("[MODEL]\nUSE_MODE = 4\nthis is not a tir line\n");
  EXPECT_NE(m.find("bad.tir:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("this is not a tir line"), std::string::npos) << m;
}

TEST(TirFile, GarbageValueNamesFileLineAndKey) {
  const std::string m = error_of("[LATERAL_COEFFICIENTS]\nPKY1 = -10.2x9\n");
  EXPECT_NE(m.find("bad.tir:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("PKY1"), std::string::npos) << m;
}

TEST(TirFile, MissingKeyNamesFileAndKey) {
  const TirFile f = TirFile::parse("[VERTICAL]\nFNOMIN = 4000\n", "short.tir");
  try {
    f.number("PKY1", dim::none);
    FAIL() << "no error for a missing key";
  } catch (const TirError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("short.tir"), std::string::npos) << m;
    EXPECT_NE(m.find("PKY1"), std::string::npos) << m;
  }
}

TEST(TirFile, StringWhereANumberIsExpectedNamesLineAndKey) {
  const TirFile f = TirFile::parse("[DIMENSION]\n\nUNLOADED_RADIUS = 'big'\n", "s.tir");
  try {
    f.number("UNLOADED_RADIUS", dim::length);
    FAIL() << "no error for a string value";
  } catch (const TirError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("s.tir:3"), std::string::npos) << m;
    EXPECT_NE(m.find("UNLOADED_RADIUS"), std::string::npos) << m;
  }
}

TEST(TirFile, RepeatedKeyIsARemarkAndTheFirstWins) {
  const TirFile f = TirFile::parse("[A]\nK = 1\n[B]\nK = 2\n", "r.tir");
  EXPECT_DOUBLE_EQ(f.number("K", dim::none), 1);
  ASSERT_EQ(f.remarks().size(), 1u);
  EXPECT_NE(f.remarks()[0].find("r.tir:4"), std::string::npos);
}

TEST(TirFile, EveryCorpusFileLoads) {
  const fs::path root = motive_test::chrono_data_dir();
  if (!fs::is_directory(root)) GTEST_SKIP() << "no Chrono vehicle data at " << root;
  int n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".tir") continue;
    SCOPED_TRACE(entry.path().string());
    const TirFile f = TirFile::read(entry.path().string());
    EXPECT_GT(f.number("UNLOADED_RADIUS", dim::length), 0.2);
    EXPECT_LT(f.number("UNLOADED_RADIUS", dim::length), 0.7);
    EXPECT_GT(f.number("FNOMIN", dim::force), 1000);
    EXPECT_TRUE(f.find("PKY1"));
    ++n;
  }
  EXPECT_GE(n, 15);
}

TEST(TirFile, MotivesOwnHmmwvFileHasTheCorpusNumbers) {
  const fs::path own = fs::path(MOTIVE_SOURCE_DIR) / "configs/vehicles/hmmwv/HMMWV_Pac02Tire.tir";
  const TirFile mine = TirFile::read(own.string());
  EXPECT_DOUBLE_EQ(mine.number("UNLOADED_RADIUS", dim::length), 0.4699);
  EXPECT_DOUBLE_EQ(mine.number("PKY1", dim::none), -10.289);
  const fs::path corpus = motive_test::chrono_data_dir() / "hmmwv/tire/HMMWV_Pac02Tire.tir";
  if (!fs::is_regular_file(corpus)) GTEST_SKIP() << "no corpus file " << corpus;
  const TirFile theirs = TirFile::read(corpus.string());
  for (const char* key : {"FNOMIN", "LFZO", "PCX1", "PKX1", "PDY1", "PKY2", "QBZ1", "QDZ1", "RBX1", "PTY1", "LCZ"})
    EXPECT_DOUBLE_EQ(mine.number(key, dim::none), theirs.number(key, dim::none)) << key;
}

}  // namespace
}  // namespace motive::plugins::tire_common
