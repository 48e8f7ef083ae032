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

// ---- Chrono's limits ("Slip Curve": "chrono", ChPac89Tire release 9/10) ----

pac89::Forces at_limited(const pac89::Coefficients& c, double Fz, double kappa, double alpha, double gamma, bool chrono) {
  pac89::Inputs in;
  in.Fz = Fz, in.kappa = kappa, in.alpha = alpha, in.gamma = gamma, in.chrono_limits = chrono;
  return pac89::evaluate(c, in);
}

// The paper's Y(X) by hand: D sin(C atan(B X1 - E (B X1 - atan(B X1)))) + Sv.
double magic(double B, double C, double D, double E, double X1, double Sv) {
  return D * std::sin(C * std::atan(B * X1 - E * (B * X1 - std::atan(B * X1)))) + Sv;
}

// kappa is limited to [-1, 1]: Fx at 140 % slip is the paper's curve at
// 100 %, by hand from the file's b0..b10 (Sh = b9 Fz + b10 = 0 on it);
// "full" gives the curve at 140 %.
TEST(Pac89ChronoLimits, LongitudinalSlipPastOneGivesTheCurveAtOne) {
  const pac89::Coefficients c = own_hmmwv().coefficients;
  const double* b = c.b;
  ASSERT_EQ(b[9], 0);
  ASSERT_EQ(b[10], 0);
  for (double Fz_kN : {3.0, 6.0}) {
    const double C = b[0], D = b[1] * Fz_kN * Fz_kN + b[2] * Fz_kN;
    const double B = (b[3] * Fz_kN * Fz_kN + b[4] * Fz_kN) * std::exp(-b[5] * Fz_kN) / (C * D);
    const double E = b[6] * Fz_kN * Fz_kN + b[7] * Fz_kN + b[8];
    for (double sign : {1.0, -1.0}) {
      EXPECT_NEAR(at_limited(c, 1000 * Fz_kN, 1.4 * sign, 0, 0, true).Fx, magic(B, C, D, E, 100 * sign, 0), 1e-9 * D);
      EXPECT_NEAR(at_limited(c, 1000 * Fz_kN, 1.4 * sign, 0, 0, false).Fx, magic(B, C, D, E, 140 * sign, 0), 1e-9 * D);
    }
    // and the limit changes the force there
    EXPECT_GT(std::fabs(magic(B, C, D, E, 100, 0) - magic(B, C, D, E, 140, 0)), 1e-3 * D);
  }
}

// The camber is limited to +-3 deg: with a5 = 0.01 per degree, the
// cornering stiffness at 5 deg camber is BCD (1 - 0.03), the paper's form at
// 3 deg; "full": (1 - 0.05).
TEST(Pac89ChronoLimits, CamberPastThreeDegreesActsAsThreeDegrees) {
  pac89::Coefficients c = own_hmmwv().coefficients;
  c.a[5] = 0.01;
  const double h = 1e-7, Fz = 6000;
  const auto slope = [&](bool chrono) {
    return (at_limited(c, Fz, 0, h, 5 * kDeg, chrono).Fy - at_limited(c, Fz, 0, -h, 5 * kDeg, chrono).Fy) / (2 * h);
  };
  const double bcd = c.a[3] * std::sin(2 * std::atan(6.0 / c.a[4])) / kDeg;  // N/rad at zero camber
  EXPECT_NEAR(slope(true), -bcd * (1 - 0.03), 1e-5 * bcd);
  EXPECT_NEAR(slope(false), -bcd * (1 - 0.05), 1e-5 * bcd);
}

// The shifted slip angle X1 = alpha + Sh of Fy and Mz is limited to
// +-89.5 deg: at 89.7 deg (Sh = 0 on the file) Fy and Mz are the paper's
// curves at 89.5 deg, by hand.
TEST(Pac89ChronoLimits, ShiftedSlipAngleIsLimitedTo89Point5Degrees) {
  const pac89::Coefficients c = own_hmmwv().coefficients;
  const double* a = c.a;
  const double* k = c.c;
  const double Fz_kN = 6, alpha = -89.7 * kDeg;  // Motive's sign: +89.7 deg in the paper's
  const double Cy = a[0], Dy = a[1] * Fz_kN * Fz_kN + a[2] * Fz_kN;
  const double By = a[3] * std::sin(2 * std::atan(Fz_kN / a[4])) / (Cy * Dy), Ey = a[6] * Fz_kN + a[7];
  const double Cz = k[0], Dz = k[1] * Fz_kN * Fz_kN + k[2] * Fz_kN;
  const double Bz = (k[3] * Fz_kN * Fz_kN + k[4] * Fz_kN) / (Cz * Dz), Ez = k[7] * Fz_kN * Fz_kN + k[8] * Fz_kN + k[9];
  const pac89::Forces lim = at_limited(c, 1000 * Fz_kN, 0, alpha, 0, true);
  const pac89::Forces full = at_limited(c, 1000 * Fz_kN, 0, alpha, 0, false);
  EXPECT_NEAR(lim.Fy, magic(By, Cy, Dy, Ey, 89.5, 0), 1e-9 * Dy);
  EXPECT_NEAR(lim.Mz, magic(Bz, Cz, Dz, Ez, 89.5, 0), 1e-9 * std::fabs(Dz));
  EXPECT_NEAR(full.Fy, magic(By, Cy, Dy, Ey, 89.7, 0), 1e-9 * Dy);
  EXPECT_NEAR(full.Mz, magic(Bz, Cz, Dz, Ez, 89.7, 0), 1e-9 * std::fabs(Dz));
  // within the limits the two agree
  const pac89::Forces a1 = at_limited(c, 5000, 0.05, 0.1, 0.02, true), a2 = at_limited(c, 5000, 0.05, 0.1, 0.02, false);
  EXPECT_DOUBLE_EQ(a1.Fx, a2.Fx);
  EXPECT_DOUBLE_EQ(a1.Fy, a2.Fy);
  EXPECT_DOUBLE_EQ(a1.Mz, a2.Mz);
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


TEST(Pac89Params, SlipCurveIsChronoUnlessFullIsAskedFor) {
  EXPECT_TRUE(own_hmmwv().chrono_limits);
  const std::string body = R"("Mass": 37.6, "Inertia": [3.84, 6.69, 3.84],
    "Design Parameters": {"Unloaded Radius": 0.464, "Width": 0.318, "Vertical Damping": 5, "Vertical Stiffness": 3e5},
    "Lateral Coefficients": {"a0": 1.5, "a1": 0, "a2": 800, "a3": 2600, "a4": 48, "a5": 0, "a6": 0, "a7": 0,
      "a8": 0, "a9": 0, "a10": 0, "a11": 0, "a12": 0, "a13": 0},
    "Longitudinal Coefficients": {"b0": 1.5, "b1": 0, "b2": 1000, "b3": 0, "b4": 200, "b5": 0, "b6": 0, "b7": 0,
      "b8": 0, "b9": 0, "b10": 0},
    "Aligning Coefficients": {"c0": 2.3, "c1": 1, "c2": 3, "c3": 0, "c4": -1, "c5": 0, "c6": 0, "c7": 0, "c8": 0,
      "c9": 0, "c10": 0, "c11": 0, "c12": 0, "c13": 0, "c14": 0, "c15": 0, "c16": 0, "c17": 0})";
  const auto read = [&](const std::string& extra) {
    Diagnostics d;
    const std::optional<ConfigValue> v = parse_json("{" + body + extra + "}", "curve89.json", d);
    EXPECT_TRUE(v) << d.to_string();
    return read_params(*v);
  };
  EXPECT_TRUE(read("").chrono_limits);
  EXPECT_FALSE(read(R"(, "Slip Curve": "full")").chrono_limits);
  try {
    read(R"(, "Slip Curve": true)");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("curve89.json:8"), std::string::npos) << m;
    EXPECT_NE(m.find("/Slip Curve"), std::string::npos) << m;
    EXPECT_NE(m.find("\"chrono\""), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace motive
