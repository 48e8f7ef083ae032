// Pac89Tire (plugins/tires/pac89): the 1989 Magic Formula's slope BCD at
// zero slip and peak D from the paper's formulas (Bakker, Pacejka, Lidner,
// SAE 890087: Fz in kN, slip in percent and degrees), its sign in Motive's
// convention, the friction ellipse of combined slip, and the corpus's Pac89
// files read as they are.
#include "support/chrono_data.h"
#include "pac89_model.h"
#include "pac89_params.h"

#include "motive/registry/config_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace motive {
namespace {

namespace fs = std::filesystem;
using plugins::pac89_tire::Params;
using plugins::pac89_tire::read_params;

constexpr double kDeg = M_PI / 180;

Params load(const fs::path& file) {
  Diagnostics d;
  const std::optional<ConfigValue> v = read_config_file(file, file.string(), d);
  EXPECT_TRUE(v) << d.to_string();
  return read_params(*v);
}

Params own_hmmwv() { return load(fs::path(MOTIVE_SOURCE_DIR) / "configs/vehicles/hmmwv/HMMWV_Pac89Tire.yaml"); }

pac89::Forces at(const pac89::Coefficients& c, double Fz, double kappa, double alpha, double gamma = 0) {
  pac89::Inputs in;
  in.Fz = Fz, in.kappa = kappa, in.alpha = alpha, in.gamma = gamma;
  return pac89::evaluate(c, in);
}

TEST(Pac89Model, SlopesAtZeroSlipAreThePapersBcd) {
  const pac89::Coefficients c = own_hmmwv().coefficients;
  const double* a = c.a;
  const double* b = c.b;
  const double* k = c.c;
  for (double Fz_kN : {2.0, 5.0, 9.0}) {
    const double Fz = 1000 * Fz_kN;
    // lateral: BCD = a3 sin(2 atan(Fz / a4)), N per degree; Fy falls with Motive's alpha
    const double bcd_y = a[3] * std::sin(2 * std::atan(Fz_kN / a[4]));
    const double h = 1e-7;
    EXPECT_NEAR((at(c, Fz, 0, h).Fy - at(c, Fz, 0, -h).Fy) / (2 * h), -bcd_y / kDeg, 1e-5 * bcd_y / kDeg);
    // longitudinal: BCD = (b3 Fz^2 + b4 Fz) exp(-b5 Fz), N per percent
    const double bcd_x = (b[3] * Fz_kN * Fz_kN + b[4] * Fz_kN) * std::exp(-b[5] * Fz_kN);
    EXPECT_NEAR((at(c, Fz, h, 0).Fx - at(c, Fz, -h, 0).Fx) / (2 * h), 100 * bcd_x, 1e-5 * 100 * bcd_x);
    // aligning: BCD = (c3 Fz^2 + c4 Fz) exp(-c5 Fz), N m per degree
    const double bcd_z = (k[3] * Fz_kN * Fz_kN + k[4] * Fz_kN) * std::exp(-k[5] * Fz_kN);
    EXPECT_NEAR((at(c, Fz, 0, h).Mz - at(c, Fz, 0, -h).Mz) / (2 * h), -bcd_z / kDeg, 1e-5 * std::fabs(bcd_z) / kDeg);
  }
}

TEST(Pac89Model, PeaksAreThePapersD) {
  const pac89::Coefficients c = own_hmmwv().coefficients;
  ASSERT_GT(c.a[0], 1);
  ASSERT_GT(c.b[0], 1);
  for (double Fz_kN : {2.0, 5.0, 9.0}) {
    const double Dy = c.a[1] * Fz_kN * Fz_kN + c.a[2] * Fz_kN;
    const double Dx = c.b[1] * Fz_kN * Fz_kN + c.b[2] * Fz_kN;
    double my = 0, mx = 0;
    for (int i = 1; i <= 20000; ++i) {
      const double s = 1.2 * i / 20000;
      my = std::max(my, std::fabs(at(c, 1000 * Fz_kN, 0, s).Fy));
      mx = std::max(mx, std::fabs(at(c, 1000 * Fz_kN, s, 0).Fx));
    }
    EXPECT_NEAR(my, Dy, 0.01 * Dy) << Fz_kN;
    EXPECT_NEAR(mx, Dx, 0.01 * Dx) << Fz_kN;
  }
}

TEST(Pac89Model, SignsFollowIsoAndMotivesSlipAngle) {
  const pac89::Coefficients c = own_hmmwv().coefficients;
  const pac89::Forces right = at(c, 6000, 0, -0.05);  // moving right of the heading
  EXPECT_GT(right.Fy, 0);                             // pushed left
  EXPECT_LT(right.Mz, 0);                             // turned right, towards the motion
  EXPECT_GT(at(c, 6000, 0.05, 0).Fx, 0);              // driving
  EXPECT_LT(at(c, 6000, -0.05, 0).Fx, 0);             // braking
}

TEST(Pac89Model, CombinedSlipStaysInsideTheFrictionEllipse) {
  const pac89::Coefficients c = own_hmmwv().coefficients;
  const double Fz_kN = 6;
  const double Dx = c.b[1] * Fz_kN * Fz_kN + c.b[2] * Fz_kN, Dy = c.a[1] * Fz_kN * Fz_kN + c.a[2] * Fz_kN;
  for (double kappa : {0.02, 0.1, 0.5})
    for (double alpha : {0.02, 0.1, 0.4}) {
      const pac89::Forces f = at(c, 6000, kappa, alpha);
      EXPECT_LE(std::hypot(f.Fx / Dx, f.Fy / Dy), 1 + 1e-12);
      // below the ellipse the pure-slip forces are kept
      const pac89::Forces px = at(c, 6000, kappa, 0), py = at(c, 6000, 0, alpha);
      if (std::hypot(px.Fx / Dx, py.Fy / Dy) <= 1) {
        EXPECT_DOUBLE_EQ(f.Fx, px.Fx);
        EXPECT_DOUBLE_EQ(f.Fy, py.Fy);
      }
    }
}

TEST(Pac89Model, CamberReducesTheCorneringStiffnessByA5) {
  pac89::Coefficients c = own_hmmwv().coefficients;
  c.a[5] = 0.01;  // per degree
  const double h = 1e-7, gamma = 2 * kDeg;
  const double s0 = (at(c, 6000, 0, h).Fy - at(c, 6000, 0, -h).Fy) / (2 * h);
  const double s2 = (at(c, 6000, 0, h, gamma).Fy - at(c, 6000, 0, -h, gamma).Fy) / (2 * h);
  EXPECT_NEAR(s2 / s0, 1 - 0.01 * 2, 1e-6);
}

TEST(Pac89Params, CorpusFilesLoad) {
  const fs::path root = motive_test::chrono_data_dir();
  if (!fs::is_directory(root)) GTEST_SKIP() << "no Chrono vehicle data at " << root;
  for (const char* f : {"hmmwv/tire/HMMWV_Pac89Tire.json", "Nissan_Patrol/json/suv_Pac89Tire.json"}) {
    SCOPED_TRACE(f);
    const Params p = load(root / f);
    EXPECT_GT(p.unloaded_radius, 0.2);
    EXPECT_GT(p.coefficients.a[3], 0);
    EXPECT_GT(p.vertical.stiffness(), 0);
  }
  // Motive's YAML carries the corpus's numbers
  const Params mine = own_hmmwv(), theirs = load(root / "hmmwv/tire/HMMWV_Pac89Tire.json");
  for (int i = 0; i < 14; ++i) EXPECT_DOUBLE_EQ(mine.coefficients.a[i], theirs.coefficients.a[i]) << i;
  for (int i = 0; i < 11; ++i) EXPECT_DOUBLE_EQ(mine.coefficients.b[i], theirs.coefficients.b[i]) << i;
  for (int i = 0; i < 18; ++i) EXPECT_DOUBLE_EQ(mine.coefficients.c[i], theirs.coefficients.c[i]) << i;
  // the curve takes priority over the linear stiffness: its last slope
  EXPECT_NEAR(mine.vertical.stiffness(), (53140.0 - 45342.0) / 0.01, 1e-6);
}

TEST(Pac89Params, ErrorsNameFileAndKey) {
  Diagnostics d;
  const std::optional<ConfigValue> v = parse_json(R"({"Mass": 37.6, "Inertia": [3.84, 6.69, 3.84],
    "Design Parameters": {"Unloaded Radius": 0.464, "Width": 0.318, "Vertical Damping": -5},
    "Lateral Coefficients": {"a0": 1.5},
    "Longitudinal Coefficients": {}, "Aligning Coefficients": {}})", "bad89.json", d);
  ASSERT_TRUE(v);
  try {
    read_params(*v);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad89.json:2"), std::string::npos) << m;
    EXPECT_NE(m.find("Vertical Damping"), std::string::npos) << m;
    EXPECT_NE(m.find("\"a13\""), std::string::npos) << m;
    EXPECT_NE(m.find("\"b10\""), std::string::npos) << m;
    EXPECT_NE(m.find("Vertical Stiffness"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace motive
