// MFTire's MF 6.1 equations against references other than the Python
// evaluation (test_mf_tire_reference.cpp):
//  - PAC2002 (Pac02Tire's model, tested on its own): at zero camber and
//    nominal pressure an MF 5.2 file gives the same pure-slip Fx and Fy
//    through both sets of equations (their differences are camber terms,
//    PKY4 = 2 reproduces the 5.2 Ky, and MF 6.1's slip is tan(alpha)),
//    on the corpus's FEDA files, and Mz up to the cos(alpha) each applies;
//  - closed forms from the file's numbers: the slip stiffnesses at zero
//    slip Kx = Fz (PKX1 + PKX2 dfz) e^(PKX3 dfz) (1 + PPX1 dpi + PPX2 dpi^2)
//    and the peak mu_y Fz (Pacejka 2012 4.E15, 4.E25, 4.E13 with the
//    pressure terms of Besselink et al. 2010) on Chrono's MF 6.1 set;
//  - the inflation pressure spring: Fz at a deflection scales by 1 + PFZ1 dpi;
//  - turn slip: the spin force that replaces the camber thrust with turn
//    slip on (KyRphi0 = Kyg0 / (1 - eps_gamma), Pacejka 2012 4.89) gives
//    back the no-turn-slip camber thrust at small camber, and its sign is
//    the physical one (a wheel leaning right, gamma > 0, pushes right).
#include "mf_model.h"
#include "mf_params.h"
#include "pac02_model.h"
#include "pac02_params.h"

#include "motive/registry/config_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace motive {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = MOTIVE_CHRONO_DATA;

ConfigValue parse_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  Diagnostics d;
  std::optional<ConfigValue> v = parse_json(s.str(), path.string(), d);
  EXPECT_TRUE(v) << d.to_string();
  return v ? *v : ConfigValue{};
}

class MFAgainstPac2002 : public ::testing::TestWithParam<const char*> {};

TEST_P(MFAgainstPac2002, PureSlipForcesAgreeAtZeroCamber) {
  const fs::path tir = kCorpus / "feda/tires" / GetParam();
  if (!fs::exists(tir)) GTEST_SKIP() << "no corpus at " << kCorpus;
  const auto mf = plugins::mf_tire::read_tir(tir.string());
  const auto pac = plugins::pac02_tire::read_tir(tir.string());
  int n = 0;
  for (double load : {0.6, 1.0, 1.4})
    for (double x : {-0.6, -0.3, -0.1, -0.03, 0.0, 0.03, 0.1, 0.3, 0.6}) {
      const double Fz = load * mf.coefficients.Fz0;
      // pure longitudinal slip
      mf61::Inputs m;
      pac02::Inputs q;
      m.Fz = q.Fz = Fz, m.vx = q.vx = 10;
      m.kappa = q.kappa = x;
      EXPECT_NEAR(mf61::evaluate(mf.coefficients, m).Fx, pac02::evaluate(pac.coefficients, q).Fx, 1e-9 * Fz)
          << "kappa " << x << " Fz " << Fz;
      // pure lateral slip: MF 6.1 at alpha = atan(x) is PAC2002 at alpha = x
      m.kappa = q.kappa = 0;
      q.alpha = 0.3 * x;
      m.alpha = std::atan(q.alpha);
      if (std::fabs(m.alpha) <= mf.coefficients.ALPMAX && std::fabs(q.alpha) <= pac.coefficients.ALPMAX) {
        const mf61::Forces fm = mf61::evaluate(mf.coefficients, m);
        const pac02::Forces fp = pac02::evaluate(pac.coefficients, q);
        EXPECT_NEAR(fm.Fy, fp.Fy, 1e-9 * Fz) << "alpha " << q.alpha << " Fz " << Fz;
        // Mz: both take the trail and residual moment at the same argument,
        // times cos(alpha) of their own alpha (the files' SSZ are 0)
        EXPECT_NEAR(fm.Mz, fp.Mz * std::cos(m.alpha) / std::cos(q.alpha), 1e-9 * Fz * mf.coefficients.R0)
            << "alpha " << q.alpha << " Fz " << Fz;
        ++n;
      }
    }
  EXPECT_GT(n, 20);
}

INSTANTIATE_TEST_SUITE_P(FedaFiles, MFAgainstPac2002,
                         ::testing::Values("335_65R22_5_G275MSA_40psi.tir", "335_65R22_5_G275MSA_95psi.tir"));

// Chrono's MF 6.1 set's numbers, as the file gives them
constexpr double kFz0 = 6752, kP0 = 260000;
constexpr double PKX1 = 32.9102, PKX2 = 12.7911, PKX3 = -0.11254, PPX1 = -0.8733, PPX2 = 0.7035;
constexpr double PDY1 = 1.0085, PDY2 = -0.1323, PPY3 = 0.098508, PPY4 = -0.10018;

plugins::mf_tire::Params mf61_set() {
  return plugins::mf_tire::read_params(parse_file(kCorpus / "generic/tire/MagicFormula61_Parameters.json"),
                                       {kCorpus.string()});
}

TEST(MFClosedForms, SlipStiffnessAndPeakFollowTheFilesPressureTerms) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << "no corpus at " << kCorpus;
  const auto p = mf61_set();
  for (double load : {0.5, 1.0, 1.5})
    for (double pr : {0.8, 1.0, 1.2}) {
      const double Fz = load * kFz0, dfz = load - 1, dpi = pr - 1;
      mf61::Inputs in;
      in.Fz = Fz, in.p = pr * kP0, in.vx = 10;
      mf61::Detail d;
      mf61::evaluate(p.coefficients, in, &d);
      const double Kx = Fz * (PKX1 + PKX2 * dfz) * std::exp(PKX3 * dfz) * (1 + PPX1 * dpi + PPX2 * dpi * dpi);
      EXPECT_NEAR(d.Kx, Kx, 1e-9 * Kx) << "load " << load << " p/p0 " << pr;
      const double muy = (PDY1 + PDY2 * dfz) * (1 + PPY3 * dpi + PPY4 * dpi * dpi);
      EXPECT_NEAR(d.muy, muy, 1e-12) << "load " << load << " p/p0 " << pr;
      // the slope of Fx at zero slip, by central differences, is Kx
      // (SHx shifts the curve, so about kappa = -SHx)
      const double SHx = -0.0017527 + 0.00068824 * dfz;
      mf61::Inputs a = in, b = in;
      a.kappa = -SHx - 1e-6, b.kappa = -SHx + 1e-6;
      const double slope = (mf61::evaluate(p.coefficients, b).Fx - mf61::evaluate(p.coefficients, a).Fx) / 2e-6;
      EXPECT_NEAR(slope, Kx, 1e-4 * Kx);
    }
}

TEST(MFClosedForms, PressureScalesTheVerticalSpringByOnePlusPfz1Dpi) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << "no corpus at " << kCorpus;
  const fs::path json = kCorpus / "generic/tire/MagicFormula61_Parameters.json";
  ConfigValue node = parse_file(json);
  const auto nominal = plugins::mf_tire::read_params(node, {kCorpus.string()});
  ConfigValue high = node;
  ConfigValue p;
  p.kind = ConfigValue::Kind::Number;
  p.number = 1.25 * kP0;
  high.mutable_members().emplace_back("Inflation Pressure [Pa]", p);
  const auto raised = plugins::mf_tire::read_params(high, {kCorpus.string()});
  EXPECT_DOUBLE_EQ(raised.pressure, 1.25 * kP0);
  constexpr double PFZ1 = 0.88241;
  for (double rho : {0.005, 0.02, 0.04})
    EXPECT_NEAR(raised.vertical.force(rho, 0), (1 + PFZ1 * 0.25) * nominal.vertical.force(rho, 0),
                1e-9 * nominal.vertical.force(rho, 0));
  // and the nominal spring's stiffness at FNOMIN is VERTICAL_STIFFNESS
  const double rho0 = nominal.vertical.static_deflection(kFz0);
  const double k = (nominal.vertical.force(rho0 + 1e-5, 0) - nominal.vertical.force(rho0 - 1e-5, 0)) / 2e-5;
  EXPECT_NEAR(k, 314931.2969, 0.01 * 314931.2969);
}

// A minimal inline set (the corpus's JSON form) and its errors: each names
// the file, line, column and JSON pointer of the bad value.
std::string minimal_set(const std::string& lateral_pdy1 = "1.0", const std::string& side = "'RIGHT'",
                        const std::string& extra = "") {
  std::string side_json = side;
  for (char& ch : side_json)
    if (ch == '\'') ch = '"';
  return R"({"Type": "Tire", "Template": "MFTire", "Mass": 17, "Inertia": [0.4, 0.7, 0.4],)" + extra + R"(
  "MODEL": {"FITTYP": 61, "TYRESIDE": )" + side_json + R"(},
  "DIMENSION": {"UNLOADED_RADIUS": 0.39, "WIDTH": 0.25},
  "VERTICAL": {"FNOMIN": 6000, "VERTICAL_STIFFNESS": 3e5, "VERTICAL_DAMPING": 500},
  "LONGITUDINAL_COEFFICIENTS": {"PCX1": 1.6, "PDX1": 1.1, "PKX1": 30},
  "LATERAL_COEFFICIENTS": {"PCY1": 1.4, "PDY1": )" + lateral_pdy1 + R"(, "PKY1": -25, "PKY2": 3}
})";
}

std::string error_of(const std::string& text) {
  Diagnostics d;
  std::optional<ConfigValue> v = parse_json(text, "set.json", d);
  EXPECT_TRUE(v) << d.to_string();
  try {
    plugins::mf_tire::read_params(*v, {});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(MFParams, MinimalInlineSetReadsAndBadValuesNameTheirPlace) {
  EXPECT_EQ(error_of(minimal_set()), "");
  const std::string text_coefficient = error_of(minimal_set("\"big\""));
  EXPECT_NE(text_coefficient.find("set.json:6:"), std::string::npos) << text_coefficient;
  EXPECT_NE(text_coefficient.find("/LATERAL_COEFFICIENTS/PDY1"), std::string::npos) << text_coefficient;
  EXPECT_NE(text_coefficient.find("expected a number, got \"big\""), std::string::npos) << text_coefficient;
  const std::string side = error_of(minimal_set("1.0", "'MIDDLE'"));
  EXPECT_NE(side.find("/MODEL/TYRESIDE: TYRESIDE: expected 'LEFT', 'RIGHT' or 'UNKNOWN'"), std::string::npos) << side;
  const std::string pressure = error_of(minimal_set("1.0", "'RIGHT'", R"( "Inflation Pressure [Pa]": -3,)"));
  EXPECT_NE(pressure.find("/Inflation Pressure [Pa]: expected a pressure > 0 Pa, got -3"), std::string::npos)
      << pressure;
  const std::string missing = error_of(minimal_set("1.0", "'RIGHT'", R"( "Turn Slip": 1,)"));
  EXPECT_NE(missing.find("/Turn Slip: expected true or false"), std::string::npos) << missing;
}

TEST(MFTurnSlip, CamberSpinGivesBackTheCamberThrustAtSmallCamber) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << "no corpus at " << kCorpus;
  const auto p = mf61_set();
  ASSERT_TRUE(p.coefficients.turn_slip);
  mf61::Coefficients off = p.coefficients;
  off.turn_slip = false;
  for (double gamma : {0.005, 0.01, 0.02}) {
    mf61::Inputs in;
    in.Fz = kFz0, in.p = kP0, in.gamma = gamma, in.vx = in.vc = 15;
    in.omega = 15 / p.coefficients.R0;  // rolling on R0: phi = (1 - eps) sin(gamma) / R0
    mf61::Inputs flat = in;
    flat.gamma = 0;
    // the camber thrust: Fy at gamma less Fy at zero camber (the residual shifts)
    const double thrust_on = mf61::evaluate(p.coefficients, in).Fy - mf61::evaluate(p.coefficients, flat).Fy;
    const double thrust_off = mf61::evaluate(off, in).Fy - mf61::evaluate(off, flat).Fy;
    EXPECT_LT(thrust_off, 0) << "gamma " << gamma;  // leaning right pushes right (ISO: -y)
    EXPECT_LT(thrust_on, 0) << "gamma " << gamma;
    std::cout << "gamma " << gamma << ": camber thrust with turn slip " << thrust_on << " N, without " << thrust_off
              << " N\n";
    EXPECT_NEAR(thrust_on, thrust_off, 0.01 * std::fabs(thrust_off)) << "gamma " << gamma;
  }
}

}  // namespace
}  // namespace motive
