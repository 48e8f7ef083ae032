// The Fiala force model (plugins/tires/fiala/fiala_model.h) against the
// closed forms of the brush model (Pacejka, "Tire and Vehicle Dynamics", 3rd
// ed., sec. 3.2) and of the MSC ADAMS Fiala manual, written out again here;
// the ADAMS-style form of Chrono::Vehicle's ChFialaTire (release 10) against
// hand calculations from the HMMWV file's numbers;
// the slip relaxation (tire_common slip_relaxation.h) against the exponential solution of
// Pacejka's sec. 7.1 equation; and the parameter reading from Chrono's
// JSON, the corpus's Fiala files and errors naming file and key.
#include "fiala_model.h"
#include "fiala_params.h"
#include "slip_relaxation.h"

#include "tire_params_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace motive {
namespace {

namespace fs = std::filesystem;
using tire_test::corpus;
using tire_test::parse;
using tire_test::read_file;
using tire_test::replaced;
using fiala::Coefficients;
using fiala::steady_forces;

// the HMMWV file's numbers, constant friction
constexpr Coefficients kHmmwv{193929.0, 50000.0, 0.9, 0.9};
constexpr double kFz = 4000, kMu = 0.9, kA = 0.1;

// ADAMS Fiala lateral force (pure slip), in its own sign (Fy > 0 for alpha_P > 0)
double adams_fy(double C_alpha, double mu, double Fz, double tan_alpha_P) {
  const double alpha_critical = std::atan(3 * mu * Fz / C_alpha);
  if (std::fabs(std::atan(tan_alpha_P)) >= alpha_critical) return std::copysign(mu * Fz, tan_alpha_P);
  const double H = 1 - C_alpha * std::fabs(tan_alpha_P) / (3 * mu * Fz);
  return std::copysign(mu * Fz * (1 - H * H * H), tan_alpha_P);
}

TEST(FialaModel, CorneringStiffnessAtZeroSlipIsCalpha) {
  const double t = 1e-6;
  const double slope = (steady_forces(kHmmwv, kFz, 0, t, kMu, kA).Fy - steady_forces(kHmmwv, kFz, 0, -t, kMu, kA).Fy) / (2 * t);
  // Motive's alpha: positive alpha gives negative Fy
  EXPECT_NEAR(slope, -kHmmwv.C_alpha, 1e-4 * kHmmwv.C_alpha);
  const double kslope = (steady_forces(kHmmwv, kFz, t, 0, kMu, kA).Fx - steady_forces(kHmmwv, kFz, -t, 0, kMu, kA).Fx) / (2 * t);
  EXPECT_NEAR(kslope, kHmmwv.C_kappa, 1e-4 * kHmmwv.C_kappa);
}

TEST(FialaModel, LateralForceIsAdamsFialaAndSaturatesAtAlphaSliding) {
  const double alpha_sl = std::atan(3 * kMu * kFz / kHmmwv.C_alpha);
  for (double alpha = 0.001; alpha < 2 * alpha_sl; alpha += 0.003) {
    const double Fy = steady_forces(kHmmwv, kFz, 0, std::tan(alpha), kMu, kA).Fy;
    EXPECT_NEAR(Fy, -adams_fy(kHmmwv.C_alpha, kMu, kFz, std::tan(alpha)), 1e-9 * kFz) << alpha;
  }
  // below alpha_sl the force is short of mu Fz, from alpha_sl on it is mu Fz
  EXPECT_LT(std::fabs(steady_forces(kHmmwv, kFz, 0, std::tan(0.99 * alpha_sl), kMu, kA).Fy), kMu * kFz * (1 - 1e-7));
  EXPECT_NEAR(std::fabs(steady_forces(kHmmwv, kFz, 0, std::tan(alpha_sl), kMu, kA).Fy), kMu * kFz, 1e-9 * kFz);
  EXPECT_DOUBLE_EQ(std::fabs(steady_forces(kHmmwv, kFz, 0, std::tan(1.2 * alpha_sl), kMu, kA).Fy), kMu * kFz);
  // and the aligning moment vanishes at full sliding (brush model)
  EXPECT_NEAR(steady_forces(kHmmwv, kFz, 0, std::tan(alpha_sl), kMu, kA).Mz, 0, 1e-9);
}

TEST(FialaModel, PneumaticTrailAtSmallSlipIsAThirdOfHalfContactLength) {
  // brush model, parabolic pressure: t0 = a / 3 (Pacejka sec. 3.2.1)
  const fiala::Forces f = steady_forces(kHmmwv, kFz, 0, 1e-7, kMu, kA);
  EXPECT_NEAR(-f.Mz / f.Fy, kA / 3, 1e-5 * kA);
  EXPECT_GT(f.Mz, 0);  // Fy < 0 behind the contact centre turns the wheel into the motion
  // and at larger slip the brush model's trail a psi (1 - psi)^3 / (1 - (1 - psi)^3)
  const double t = std::tan(0.04), psi = kHmmwv.C_alpha * t / (3 * kMu * kFz);
  const fiala::Forces g = steady_forces(kHmmwv, kFz, 0, t, kMu, kA);
  EXPECT_NEAR(-g.Mz / g.Fy, kA * psi * std::pow(1 - psi, 3) / (1 - std::pow(1 - psi, 3)), 1e-12);
}

TEST(FialaModel, FyIsOddInAlphaAndFxOddInKappa) {
  for (double t = -0.5; t <= 0.5; t += 0.0137) {
    for (double kappa : {0.0, 0.02, -0.05}) {
      const fiala::Forces p = steady_forces(kHmmwv, kFz, kappa, t, kMu, kA);
      const fiala::Forces m = steady_forces(kHmmwv, kFz, kappa, -t, kMu, kA);
      EXPECT_NEAR(p.Fy, -m.Fy, 1e-9 * kFz);
      EXPECT_NEAR(p.Fx, m.Fx, 1e-9 * kFz);
      EXPECT_NEAR(p.Mz, -m.Mz, 1e-9 * kFz);
      const fiala::Forces q = steady_forces(kHmmwv, kFz, -kappa, t, kMu, kA);
      EXPECT_NEAR(q.Fx, -p.Fx, 1e-9 * kFz);
    }
  }
}

TEST(FialaModel, CombinedSlipStaysInsideTheFrictionCircle) {
  double largest = 0;
  for (double kappa = -1; kappa <= 1; kappa += 0.01)
    for (double t = -1; t <= 1; t += 0.01) {
      const fiala::Forces f = steady_forces(kHmmwv, kFz, kappa, t, kMu, kA);
      largest = std::max(largest, std::hypot(f.Fx, f.Fy) / (kMu * kFz));
    }
  EXPECT_LE(largest, 1 + 1e-12);
  EXPECT_GT(largest, 1 - 1e-9);  // and reaches it when sliding
  // combined slip takes from each direction: Fy at a slip angle falls with kappa
  const double t = std::tan(0.02);
  const double pure = std::fabs(steady_forces(kHmmwv, kFz, 0, t, kMu, kA).Fy);
  EXPECT_LT(std::fabs(steady_forces(kHmmwv, kFz, 0.05, t, kMu, kA).Fy), 0.8 * pure);
}

TEST(FialaModel, FrictionFallsFromUmaxToUminWithComprehensiveSlip) {
  const Coefficients c{193929.0, 50000.0, 0.5568, 0.9835};  // the HMMWV file
  EXPECT_DOUBLE_EQ(fiala::friction(c, 0, 0, 1), 0.9835);
  // ADAMS: mu = UMAX - (UMAX - UMIN) sqrt(S^2 + tan^2 alpha)
  EXPECT_NEAR(fiala::friction(c, 0.3, 0.4, 1), 0.9835 - (0.9835 - 0.5568) * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(fiala::friction(c, -2, 0, 1), 0.5568);
  EXPECT_NEAR(fiala::friction(c, 0, 0, 0.5), 0.5 * 0.9835, 1e-12);
}

TEST(FialaModel, HalfContactLengthIsTheChord) {
  // r0 = 0.5, 2 cm in: half chord sqrt(0.5^2 - 0.48^2)
  EXPECT_NEAR(fiala::half_contact_length(0.5, 0.02), std::sqrt(0.25 - 0.48 * 0.48), 1e-12);
  EXPECT_EQ(fiala::half_contact_length(0.5, 0), 0);
}

// sigma dx/dt + v x = v x_ss (x = tan(alpha'), Pacejka sec. 7.1) from x = 0:
// x(t) = x_ss (1 - exp(-v t / sigma)); the carcass deflection w = sigma x.
TEST(FialaModel, RelaxationIsAFirstOrderLagWithTimeConstantSigmaOverV) {
  const double sigma = 2.0, v = 10, tan_alpha = std::tan(0.03);
  const double vy = v * tan_alpha;
  for (double h : {1e-3, 2e-2}) {
    plugins::tire_common::RelaxedSlip s;
    double t = 0;
    for (int i = 0; i < static_cast<int>(1.0 / h + 0.5); ++i) {
      s.w = plugins::tire_common::relax(s.w, vy, v / sigma, h);
      t += h;
      const double expected = tan_alpha * (1 - std::exp(-v * t / sigma));
      ASSERT_NEAR(s.w / sigma, expected, 1e-12) << "t = " << t << ", h = " << h;
    }
  }
  // at stand-still the deflection is the displacement itself (a spring)
  EXPECT_DOUBLE_EQ(plugins::tire_common::relax(0.01, 0.2, 0, 0.5), 0.01 + 0.1);
}

// Where the characteristic's slope has fallen to g of its initial value the
// relaxation length is g sigma (Pacejka sec. 7.1, carcass spring in series):
// the same steady state, reached g times sooner; g is kept >= 0.05.
TEST(FialaModel, RelaxationLengthScalesWithTheSlopeRatio) {
  const double sigma = 2.0, v = 10, tan_alpha = 0.05, h = 1e-3;
  for (double g : {1.0, 0.5, 0.2}) {
    double w = 0, t = 0;
    for (int i = 0; i < 500; ++i) {
      w = plugins::tire_common::relax(w, v * tan_alpha, v / sigma, g, h);
      t += h;
      ASSERT_NEAR(w / sigma, tan_alpha * (1 - std::exp(-v * t / (g * sigma))), 1e-12) << g;
    }
  }
  EXPECT_DOUBLE_EQ(plugins::tire_common::relax(0.0, 1.0, 0, 0.001, 0.1),
                   plugins::tire_common::relax(0.0, 1.0, 0, 0.05, 0.1));
  EXPECT_DOUBLE_EQ(plugins::tire_common::relax(0.0, 1.0, 0, -3, 0.1), 0.1 / 0.05);
}

// ---- the ADAMS-style form of Chrono's ChFialaTire -----------------------------
// (the default "steady state" model; fiala_model.h has its equations)

constexpr double kW = 0.318;  // the HMMWV file's "Width"

TEST(FialaAdams, TwoDegreesIsTheHandCalculation) {
  // by hand, Fz 4000 N, U 0.9, CALPHA 50000 N/rad, W 0.318 m, alpha 2 deg:
  // H = 1 - 50000 tan(2 deg) / (3 0.9 4000) = 0.838330,
  // Fy = -3600 (1 - H^3) = -1478.97 N, Mz = 3600 0.318 (1 - H) H^3 = 109.045 N m
  const fiala::Forces f = fiala::adams_forces(kHmmwv, kFz, 0, 2 * std::numbers::pi / 180, kMu, kW);
  EXPECT_NEAR(f.Fy, -1478.97, 0.01);
  EXPECT_NEAR(f.Mz, 109.045, 0.001);
  EXPECT_EQ(f.Fx, 0);
  // mirrored slip, mirrored force and moment
  const fiala::Forces m = fiala::adams_forces(kHmmwv, kFz, 0, -2 * std::numbers::pi / 180, kMu, kW);
  EXPECT_DOUBLE_EQ(m.Fy, -f.Fy);
  EXPECT_DOUBLE_EQ(m.Mz, -f.Mz);
}

TEST(FialaAdams, TrailAtZeroSlipIsAThirdOfTheWidthAndMzVanishesAtSliding) {
  // Mz / -Fy = W (1 - H) H^3 / (1 - H^3) -> W / 3 as H -> 1
  const fiala::Forces f = fiala::adams_forces(kHmmwv, kFz, 0, 1e-7, kMu, kW);
  EXPECT_NEAR(-f.Mz / f.Fy, kW / 3, 1e-5 * kW);
  EXPECT_GT(f.Mz, 0);
  const double alpha_c = std::atan(3 * kMu * kFz / kHmmwv.C_alpha);
  for (double a : {alpha_c, 1.01 * alpha_c, 0.5}) {
    const fiala::Forces g = fiala::adams_forces(kHmmwv, kFz, 0, a, kMu, kW);
    EXPECT_NEAR(g.Fy, -kMu * kFz, 1e-9 * kFz) << a;
    EXPECT_NEAR(g.Mz, 0, 1e-9) << a;
  }
  // the lateral force is the brush model's pure-slip curve (ADAMS manual)
  for (double a = 0.001; a < 2 * alpha_c; a += 0.007)
    EXPECT_NEAR(fiala::adams_forces(kHmmwv, kFz, 0, a, kMu, kW).Fy,
                -adams_fy(kHmmwv.C_alpha, kMu, kFz, std::tan(a)), 1e-9 * kFz) << a;
}

TEST(FialaAdams, LongitudinalForceIsLinearThenTheParabolasTail) {
  // kappa_c = U Fz / (2 CSLIP) = 3600 / 387858 = 0.0092817
  const double kappa_c = kMu * kFz / (2 * kHmmwv.C_kappa);
  EXPECT_NEAR(kappa_c, 0.0092817, 1e-7);
  EXPECT_DOUBLE_EQ(fiala::adams_forces(kHmmwv, kFz, 0.005, 0, kMu, kW).Fx, 193929.0 * 0.005);
  // by hand at kappa 0.05: 3600 - 3600^2 / (4 0.05 193929) = 3265.86 N
  EXPECT_NEAR(fiala::adams_forces(kHmmwv, kFz, 0.05, 0, kMu, kW).Fx, 3265.86, 0.01);
  EXPECT_NEAR(fiala::adams_forces(kHmmwv, kFz, -0.05, 0, kMu, kW).Fx, -3265.86, 0.01);
  // continuous at kappa_c (both U Fz / 2) and tending to U Fz
  EXPECT_NEAR(fiala::adams_forces(kHmmwv, kFz, kappa_c * (1 + 1e-9), 0, kMu, kW).Fx, kMu * kFz / 2, 1e-3);
  EXPECT_NEAR(fiala::adams_forces(kHmmwv, kFz, kappa_c * (1 - 1e-9), 0, kMu, kW).Fx, kMu * kFz / 2, 1e-3);
  // (at kappa 1000 short of it by 3600^2 / (4 1000 193929) = 0.0167 N)
  EXPECT_NEAR(fiala::adams_forces(kHmmwv, kFz, 1e3, 0, kMu, kW).Fx, kMu * kFz - 0.0167, 1e-4);
}

TEST(FialaAdams, EachForceFromItsOwnSlip) {
  // no combination at a given U (it enters through the friction only)
  const double a = 0.03, kappa = 0.02;
  const fiala::Forces both = fiala::adams_forces(kHmmwv, kFz, kappa, a, kMu, kW);
  EXPECT_DOUBLE_EQ(both.Fx, fiala::adams_forces(kHmmwv, kFz, kappa, 0, kMu, kW).Fx);
  EXPECT_DOUBLE_EQ(both.Fy, fiala::adams_forces(kHmmwv, kFz, 0, a, kMu, kW).Fy);
  EXPECT_DOUBLE_EQ(both.Mz, fiala::adams_forces(kHmmwv, kFz, 0, a, kMu, kW).Mz);
  EXPECT_EQ(fiala::adams_forces(kHmmwv, 0, kappa, a, kMu, kW).Fy, 0);  // no load, no force
}

// ---- parameters -------------------------------------------------------------


std::string error_of(const std::string& text) {
  return tire_test::config_error_of(plugins::fiala_tire::read_params, text);
}


const std::string kFile = R"({
  "Name": "Test Fiala", "Type": "Tire", "Template": "FialaTire",
  "Mass": 37.6, "Inertia": [3.84, 6.69, 3.84],
  "Coefficient of Friction": 0.8,
  "Fiala Parameters": {
    "Unloaded Radius": 0.47, "Width": 0.318, "Vertical Damping": 7500, "Vertical Stiffness": 326332,
    "Rolling Resistance": 0.015, "CSLIP": 193929.0, "CALPHA": 50000.0, "UMIN": 0.5568, "UMAX": 0.9835,
    "X Relaxation Length": 2.0, "Y Relaxation Length": 1.5
  }
})";

TEST(FialaParams, ReadsChronoKeysInSI) {
  const plugins::fiala_tire::Params p = plugins::fiala_tire::read_params(parse(kFile));
  EXPECT_DOUBLE_EQ(p.mass, 37.6);
  EXPECT_DOUBLE_EQ(p.inertia.y(), 6.69);
  EXPECT_DOUBLE_EQ(p.unloaded_radius, 0.47);
  EXPECT_DOUBLE_EQ(p.width, 0.318);
  EXPECT_DOUBLE_EQ(p.vertical_stiffness, 326332);
  EXPECT_TRUE(p.vertical_curve.empty());
  EXPECT_DOUBLE_EQ(p.coefficients.C_kappa, 193929.0);
  EXPECT_DOUBLE_EQ(p.coefficients.C_alpha, 50000.0);
  EXPECT_DOUBLE_EQ(p.coefficients.mu_min, 0.5568);
  EXPECT_DOUBLE_EQ(p.coefficients.mu_max, 0.9835);
  EXPECT_DOUBLE_EQ(p.sigma_kappa, 2.0);
  EXPECT_DOUBLE_EQ(p.sigma_alpha, 1.5);
  EXPECT_DOUBLE_EQ(p.vertical_load().force(0.01, 0), 3263.32);
  EXPECT_EQ(p.slip_model, plugins::fiala_tire::SlipModel::SteadyState);  // Chrono's, by default
  // without "Coefficient of Friction" (the generic file) the data's road is 0.8
  const std::string no_mu = replaced(kFile, R"("Coefficient of Friction": 0.8,)", "");
  EXPECT_DOUBLE_EQ(plugins::fiala_tire::read_params(parse(no_mu)).mu0, 0.8);
}

TEST(FialaParams, SlipModelPicksTheModelAndOnlyRelaxationNeedsTheLengths) {
  using plugins::fiala_tire::SlipModel;
  const std::string kLengths = "\"UMAX\": 0.9835,\n    \"X Relaxation Length\": 2.0, \"Y Relaxation Length\": 1.5";
  const std::string relaxed = replaced(kFile, R"("Coefficient of Friction": 0.8,)",
                                       R"("Coefficient of Friction": 0.8, "Slip Model": "relaxation",)");
  EXPECT_EQ(plugins::fiala_tire::read_params(parse(relaxed)).slip_model, SlipModel::Relaxation);
  // Chrono reads no relaxation lengths: the steady-state model does without
  const std::string no_lengths =
      replaced(kFile, kLengths, R"("UMAX": 0.9835)");
  EXPECT_DOUBLE_EQ(plugins::fiala_tire::read_params(parse(no_lengths)).sigma_alpha, 0);
  const std::string relaxed_without =
      error_of(replaced(relaxed, kLengths, R"("UMAX": 0.9835)"));
  EXPECT_NE(relaxed_without.find("missing required key \"X Relaxation Length\""), std::string::npos)
      << relaxed_without;
  const std::string bad = error_of(replaced(kFile, R"("Coefficient of Friction": 0.8,)",
                                            R"("Coefficient of Friction": 0.8, "Slip Model": "lagged",)"));
  EXPECT_NE(bad.find("/Slip Model: expected \"steady state\" or \"relaxation\", got \"lagged\""),
            std::string::npos) << bad;
}

TEST(FialaParams, BadInputNamesFileAndPointer) {
  const std::string neg = error_of(replaced(kFile, R"("CALPHA": 50000.0)", R"("CALPHA": -5)"));
  EXPECT_EQ(neg.rfind("bad_tire.json:", 0), 0u) << neg;
  EXPECT_NE(neg.find("/Fiala Parameters/CALPHA: expected a number > 0 N/rad, got -5"), std::string::npos) << neg;
  EXPECT_NE(neg.find("[Tire FialaTire]"), std::string::npos) << neg;

  const std::string zero = error_of(replaced(kFile, R"("Unloaded Radius": 0.47)", R"("Unloaded Radius": 0)"));
  EXPECT_NE(zero.find("/Fiala Parameters/Unloaded Radius: expected a number > 0 m, got 0"), std::string::npos)
      << zero;

  const std::string kind = error_of(replaced(kFile, R"("CSLIP": 193929.0)", R"("CSLIP": "stiff")"));
  EXPECT_NE(kind.find("/Fiala Parameters/CSLIP: expected a number > 0 N, got \"stiff\""), std::string::npos) << kind;

  const std::string missing = error_of(replaced(kFile, R"("UMIN": 0.5568, )", ""));
  EXPECT_NE(missing.find("/Fiala Parameters: missing required key \"UMIN\""), std::string::npos) << missing;

  const std::string order = error_of(replaced(kFile, R"("UMIN": 0.5568)", R"("UMIN": 1.5)"));
  EXPECT_NE(order.find("/Fiala Parameters/UMIN: expected UMIN <= UMAX"), std::string::npos) << order;

  const std::string curve = error_of(replaced(kFile, R"("Vertical Stiffness": 326332,)",
                                              R"("Vertical Curve Data": [[0, 0], [0.01, 2000], [0.005, 3000]],)"));
  EXPECT_NE(curve.find("/Fiala Parameters/Vertical Curve Data: expected a table"), std::string::npos) << curve;

  // every problem of the file at once
  const std::string two = error_of(replaced(replaced(kFile, R"("CALPHA": 50000.0)", R"("CALPHA": -5)"),
                                            R"("Mass": 37.6)", R"("Mass": 0)"));
  EXPECT_NE(two.find("/Mass"), std::string::npos) << two;
  EXPECT_NE(two.find("/Fiala Parameters/CALPHA"), std::string::npos) << two;
}

// ---- Chrono's corpus, when present ------------------------------------------


TEST(FialaParams, HmmwvFileReadsWithItsCurve) {
  const fs::path file = corpus() / "hmmwv/tire/HMMWV_FialaTire.json";
  if (!fs::exists(file)) GTEST_SKIP() << "no Chrono vehicle data at " << corpus();
  const ConfigValue node = read_file(file, "hmmwv/tire/HMMWV_FialaTire.json");
  Diagnostics d;
  validate_parameters(node, plugins::fiala_tire::parameter_description(), "Tire FialaTire", {}, d);
  EXPECT_EQ(d.num_errors() + d.num_warnings(), 0) << d.to_string();
  const plugins::fiala_tire::Params p = plugins::fiala_tire::read_params(node);
  EXPECT_DOUBLE_EQ(p.unloaded_radius, 0.47);
  EXPECT_DOUBLE_EQ(p.coefficients.C_alpha, 50000.0);
  EXPECT_DOUBLE_EQ(p.sigma_alpha, 2.0);
  // the curve has precedence over the linear stiffness: 4798 N at 25 mm
  ASSERT_EQ(p.vertical_curve.size(), 17u);
  EXPECT_NEAR(p.vertical_load().force(0.025, 0), 4798, 1e-9);
  EXPECT_NEAR(p.vertical_load().force(0.0275, 0), 0.5 * (4798 + 6190), 1e-9);
}

TEST(FialaParams, EveryCorpusFialaFileReads) {
  if (!fs::is_directory(corpus())) GTEST_SKIP() << "no Chrono vehicle data at " << corpus();
  const int n = tire_test::for_each_corpus_file(
      "FialaTire", plugins::fiala_tire::parameter_description(), true,
      [](const ConfigValue& node, const std::string& display) {
        try {
          const plugins::fiala_tire::Params p = plugins::fiala_tire::read_params(node);
          EXPECT_GT(p.coefficients.C_alpha, 0) << display;
          EXPECT_GT(p.vertical_load().force(0.02, 0), 0) << display;
        } catch (const std::exception& x) {
          ADD_FAILURE() << x.what();
        }
      });
  EXPECT_EQ(n, 3);
}

}  // namespace
}  // namespace motive
