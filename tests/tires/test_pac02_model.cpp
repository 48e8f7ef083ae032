// Pac02Tire's force model (plugins/tires/pac02/pac02_model.h) against
// independent references:
//  - the PAC2002 equations (MSC ADAMS/Tire PAC2002 manual; Pacejka 2006,
//    sec. 4.3.2) evaluated again here, straight from the documentation, on
//    coefficients this test reads itself from the property files (published
//    sets: Motive's HMMWV file, the corpus's pactest.tir, MSC's 235/60R16
//    PAC2002 example, and Chrono's Audi file);
//  - the closed forms of the slip and cornering stiffness at zero slip;
//  - the peak D = mu Fz, reached where the shape factor C > 1 allows it;
//  - odd symmetry of the curves without shifts and asymmetry terms;
//  - the mirror image for a tire mounted on the other side than it was
//    measured on (MF-Tyre's TYRESIDE convention), against the reference at
//    -alpha, -gamma;
//  - the validity ranges: inputs limited to them, linear below FZMIN.
#include "support/chrono_data.h"
#include "pac02_model.h"
#include "pac02_params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace motive {
namespace {

namespace fs = std::filesystem;

// ---- the test's own reading of a .tir (numbers only, SI files) ----
using Coeffs = std::map<std::string, double>;

Coeffs load_plain(const fs::path& path) {
  Coeffs c;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (line.empty() || line[0] == '$' || line[0] == '!' || eq == std::string::npos) continue;
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string value = line.substr(eq + 1, line.find('$') == std::string::npos ? std::string::npos
                                                                                     : line.find('$') - eq - 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end != value.c_str()) c[key] = v;
  }
  return c;
}

double get(const Coeffs& c, const std::string& k) {
  const auto it = c.find(k);
  if (it != c.end()) return it->second;
  return k[0] == 'L' ? 1.0 : 0.0;  // absent scaling factors are 1, coefficients 0
}

struct Ref {
  double Fx, Fy, Mz, Mx;
};

// PAC2002 steady state, combined slip, ISO-W sign (alpha = atan(vy/|vx|)).
// x1_limit: the bound on the arguments Bx kx, By ay of Fx0, Fy0 (Chrono's
// ChPac02Tire limits them to pi/2 - 0.01); infinite: the manual's formula.
Ref reference(const Coeffs& p, double Fz, double kappa, double alpha, double gamma, double x1_limit = HUGE_VAL) {
  auto q = [&](const char* k) { return get(p, k); };
  auto sign = [](double x) { return x >= 0 ? 1.0 : -1.0; };
  const double R0 = q("UNLOADED_RADIUS");
  const double Fz0 = q("FNOMIN") * q("LFZO");
  const double dfz = Fz / Fz0 - 1;
  const double gx = gamma * q("LGAX"), gy = gamma * q("LGAY"), gz = gamma * q("LGAZ");

  // Fx0
  const double SHx = (q("PHX1") + q("PHX2") * dfz) * q("LHX");
  const double SVx = Fz * (q("PVX1") + q("PVX2") * dfz) * q("LVX") * q("LMUX");
  const double kx = kappa + SHx;
  const double Cx = q("PCX1") * q("LCX");
  const double Dx = (q("PDX1") + q("PDX2") * dfz) * (1 - q("PDX3") * gx * gx) * q("LMUX") * Fz;
  double Ex = (q("PEX1") + q("PEX2") * dfz + q("PEX3") * dfz * dfz) * (1 - q("PEX4") * sign(kx)) * q("LEX");
  if (Ex > 1) Ex = 1;
  const double Kx = Fz * (q("PKX1") + q("PKX2") * dfz) * std::exp(q("PKX3") * dfz) * q("LKX");
  const double Bx = Kx / (Cx * Dx);
  const double X1 = std::clamp(Bx * kx, -x1_limit, x1_limit);
  const double Fx0 = Dx * std::sin(Cx * std::atan(X1 - Ex * (X1 - std::atan(X1)))) + SVx;

  // Fy0
  const double SHy = (q("PHY1") + q("PHY2") * dfz) * q("LHY") + q("PHY3") * gy;
  const double SVy = Fz * ((q("PVY1") + q("PVY2") * dfz) * q("LVY") + (q("PVY3") + q("PVY4") * dfz) * gy) * q("LMUY");
  const double ay = alpha + SHy;
  const double Cy = q("PCY1") * q("LCY");
  const double muy = (q("PDY1") + q("PDY2") * dfz) * (1 - q("PDY3") * gy * gy) * q("LMUY");
  const double Dy = muy * Fz;
  double Ey = (q("PEY1") + q("PEY2") * dfz) * (1 - (q("PEY3") + q("PEY4") * gy) * sign(ay)) * q("LEY");
  if (Ey > 1) Ey = 1;
  const double Ky = q("PKY1") * q("FNOMIN") * std::sin(2 * std::atan(Fz / (q("PKY2") * Fz0))) *
                    (1 - q("PKY3") * std::fabs(gy)) * q("LFZO") * q("LKY");
  const double By = Ky / (Cy * Dy);
  const double Y1 = std::clamp(By * ay, -x1_limit, x1_limit);
  const double Fy0 = Dy * std::sin(Cy * std::atan(Y1 - Ey * (Y1 - std::atan(Y1)))) + SVy;

  // combined Fx
  const double Bxa = q("RBX1") * std::cos(std::atan(q("RBX2") * kappa)) * q("LXAL");
  const double Cxa = q("RCX1");
  double Exa = q("REX1") + q("REX2") * dfz;
  if (Exa > 1) Exa = 1;
  const double SHxa = q("RHX1");
  const double as = alpha + SHxa;
  const double Dxa = Fx0 / std::cos(Cxa * std::atan(Bxa * SHxa - Exa * (Bxa * SHxa - std::atan(Bxa * SHxa))));
  const double Fx = Dxa * std::cos(Cxa * std::atan(Bxa * as - Exa * (Bxa * as - std::atan(Bxa * as))));

  // combined Fy
  const double DVyk = muy * Fz * (q("RVY1") + q("RVY2") * dfz + q("RVY3") * gy) * std::cos(std::atan(q("RVY4") * alpha));
  const double SVyk = DVyk * std::sin(q("RVY5") * std::atan(q("RVY6") * kappa)) * q("LVYKA");
  const double SHyk = q("RHY1") + q("RHY2") * dfz;
  const double ks = kappa + SHyk;
  const double Byk = q("RBY1") * std::cos(std::atan(q("RBY2") * (alpha - q("RBY3")))) * q("LYKA");
  const double Cyk = q("RCY1");
  double Eyk = q("REY1") + q("REY2") * dfz;
  if (Eyk > 1) Eyk = 1;
  const double Dyk = Fy0 / std::cos(Cyk * std::atan(Byk * SHyk - Eyk * (Byk * SHyk - std::atan(Byk * SHyk))));
  const double Fy = Dyk * std::cos(Cyk * std::atan(Byk * ks - Eyk * (Byk * ks - std::atan(Byk * ks)))) + SVyk;

  // Mz: trail and residual moment with the equivalent slips, plus s Fx
  const double SHt = q("QHZ1") + q("QHZ2") * dfz + (q("QHZ3") + q("QHZ4") * dfz) * gz;
  const double at = alpha + SHt;
  const double SHf = SHy + SVy / Ky;
  const double ar = alpha + SHf;
  const double Bt = (q("QBZ1") + q("QBZ2") * dfz + q("QBZ3") * dfz * dfz) * (1 + q("QBZ4") * gz + q("QBZ5") * std::fabs(gz)) *
                    q("LKY") / q("LMUY");
  const double Ct = q("QCZ1");
  const double Dt = Fz * (q("QDZ1") + q("QDZ2") * dfz) * (1 + q("QDZ3") * gz + q("QDZ4") * gz * gz) * (R0 / Fz0) * q("LTR");
  double Et = (q("QEZ1") + q("QEZ2") * dfz + q("QEZ3") * dfz * dfz) *
              (1 + (q("QEZ4") + q("QEZ5") * gz) * (2 / M_PI) * std::atan(Bt * Ct * at));
  if (Et > 1) Et = 1;
  const double Br = q("QBZ9") * q("LKY") / q("LMUY") + q("QBZ10") * By * Cy;
  const double Dr = Fz * ((q("QDZ6") + q("QDZ7") * dfz) * q("LRES") + (q("QDZ8") + q("QDZ9") * dfz) * gz) * R0 * q("LMUY");
  const double r = Kx / Ky;
  const double at_eq = std::atan(std::sqrt(std::pow(std::tan(at), 2) + r * r * kappa * kappa)) * sign(at);
  const double ar_eq = std::atan(std::sqrt(std::pow(std::tan(ar), 2) + r * r * kappa * kappa)) * sign(ar);
  const double t = Dt * std::cos(Ct * std::atan(Bt * at_eq - Et * (Bt * at_eq - std::atan(Bt * at_eq)))) * std::cos(alpha);
  const double Mzr = Dr * std::cos(std::atan(Br * ar_eq)) * std::cos(alpha);
  const double s = R0 * (q("SSZ1") + q("SSZ2") * (Fy / Fz0) + (q("SSZ3") + q("SSZ4") * dfz) * gz) * q("LS");
  const double Mz = -t * (Fy - SVyk) + Mzr + s * Fx;
  // overturning couple (PAC2002 manual)
  const double Mx = R0 * Fz * (q("QSX1") * q("LVMX") - q("QSX2") * gamma + q("QSX3") * Fy / Fz0) * q("LMX");
  return {Fx, Fy, Mz, Mx};
}

fs::path own_hmmwv() { return fs::path(MOTIVE_SOURCE_DIR) / "configs/vehicles/hmmwv/HMMWV_Pac02Tire.tir"; }

void expect_matches_reference(const fs::path& file) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(file.string()).coefficients;
  const Coeffs p = load_plain(file);
  const double Fz0 = get(p, "FNOMIN") * get(p, "LFZO");
  int n = 0;
  for (double load : {0.3, 1.0, 1.8})
    for (double kappa : {-0.4, -0.06, 0.0, 0.015, 0.1, 0.6})
      for (double alpha : {-0.25, -0.04, 0.01, 0.08, 0.4})
        for (double gamma : {0.0, 0.04}) {
          pac02::Inputs in;
          in.Fz = load * Fz0, in.kappa = kappa, in.alpha = alpha, in.gamma = gamma;
          const pac02::Forces f = pac02::evaluate(c, in);
          const Ref r = reference(p, in.Fz, kappa, alpha, gamma);
          SCOPED_TRACE("Fz " + std::to_string(in.Fz) + " kappa " + std::to_string(kappa) + " alpha " +
                       std::to_string(alpha) + " gamma " + std::to_string(gamma));
          EXPECT_NEAR(f.Fx, r.Fx, 1e-9 * in.Fz);
          EXPECT_NEAR(f.Fy, r.Fy, 1e-9 * in.Fz);
          EXPECT_NEAR(f.Mz, r.Mz, 1e-9 * in.Fz);
          ++n;
        }
  EXPECT_EQ(n, 180);
}

TEST(Pac02Model, SteadyStateEqualsThePac2002EquationsOnTheHmmwvSet) { expect_matches_reference(own_hmmwv()); }

TEST(Pac02Model, SteadyStateEqualsThePac2002EquationsOnMscsExampleSet) {
  const fs::path file = motive_test::chrono_data_dir() / "hmmwv/pactest.tir";
  if (!fs::is_regular_file(file)) GTEST_SKIP() << "no corpus file " << file;
  expect_matches_reference(file);
}

// Chrono's Audi 245/40 R18 (issue 14.3's launch): a set without combined-slip
// coefficients, where the weighting functions must be 1.
TEST(Pac02Model, SteadyStateEqualsThePac2002EquationsOnChronosAudiSet) {
  const fs::path file = motive_test::chrono_data_dir() / "audi/json/audi_Pac02Tire.tir";
  if (!fs::is_regular_file(file)) GTEST_SKIP() << "no corpus file " << file;
  expect_matches_reference(file);
}

// The HMMWV set with every shift and asymmetry term zeroed.
pac02::Coefficients symmetric_hmmwv() {
  pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  c.PHX1 = c.PHX2 = c.PVX1 = c.PVX2 = c.PEX4 = 0;
  c.PHY1 = c.PHY2 = c.PHY3 = c.PVY1 = c.PVY2 = c.PVY3 = c.PVY4 = c.PEY3 = 0;
  c.RHX1 = c.RHY1 = c.RHY2 = c.RVY1 = c.RVY2 = c.RVY3 = 0;
  c.QHZ1 = c.QHZ2 = c.QHZ3 = c.QHZ4 = c.QEZ4 = c.QDZ6 = c.QDZ7 = c.QDZ8 = c.QDZ9 = c.SSZ1 = 0;
  return c;
}

pac02::Forces at(const pac02::Coefficients& c, double Fz, double kappa, double alpha, bool combined = false) {
  pac02::Inputs in;
  in.Fz = Fz, in.kappa = kappa, in.alpha = alpha, in.combined = combined;
  return pac02::evaluate(c, in);
}

TEST(Pac02Model, CorneringStiffnessAtZeroSlipIsItsClosedForm) {
  pac02::Coefficients c = symmetric_hmmwv();
  c.LKY = 1.3;  // a scaling factor other than 1 enters as a factor
  const double Fz0 = c.Fz0, LFZO = c.LFZO;
  for (double Fz : {2000.0, 6000.0, 15000.0, 30000.0}) {
    // BCD = PKY1 Fz0 sin(2 atan(Fz / (PKY2 Fz0 LFZO))) LFZO LKY
    const double closed = c.PKY1 * Fz0 * std::sin(2 * std::atan(Fz / (c.PKY2 * Fz0 * LFZO))) * LFZO * c.LKY;
    const double h = 1e-6;
    const double slope = (at(c, Fz, 0, h).Fy - at(c, Fz, 0, -h).Fy) / (2 * h);
    EXPECT_NEAR(slope, closed, 1e-5 * std::fabs(closed)) << Fz;
    EXPECT_LT(slope, 0);  // ISO-W: Fy opposes a positive alpha
  }
}

TEST(Pac02Model, SlipStiffnessAtZeroSlipIsItsClosedForm) {
  pac02::Coefficients c = symmetric_hmmwv();
  c.LKX = 0.8;
  for (double Fz : {2000.0, 6000.0, 15000.0}) {
    const double Fz0 = c.Fz0 * c.LFZO, dfz = (Fz - Fz0) / Fz0;
    // BCD = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz) LKX
    const double closed = Fz * (c.PKX1 + c.PKX2 * dfz) * std::exp(c.PKX3 * dfz) * c.LKX;
    const double h = 1e-7;
    const double slope = (at(c, Fz, h, 0).Fx - at(c, Fz, -h, 0).Fx) / (2 * h);
    EXPECT_NEAR(slope, closed, 1e-5 * closed) << Fz;
  }
}

// max |F| over a fine sweep of the slip
double peak(const pac02::Coefficients& c, double Fz, bool longitudinal) {
  double m = 0;
  for (int i = 1; i <= 20000; ++i) {
    const double s = 1.5 * i / 20000;
    const pac02::Forces f = longitudinal ? at(c, Fz, s, 0) : at(c, Fz, 0, s);
    m = std::max(m, std::fabs(longitudinal ? f.Fx : f.Fy));
  }
  return m;
}

TEST(Pac02Model, PeakForceIsMuTimesLoad) {
  const pac02::Coefficients c = symmetric_hmmwv();
  ASSERT_GT(c.PCX1, 1);  // C > 1: the sine reaches 1, the peak is D = mu Fz
  ASSERT_GT(c.PCY1, 1);
  for (double Fz : {4000.0, 8000.0, 20000.0}) {
    const double dfz = (Fz - c.Fz0 * c.LFZO) / (c.Fz0 * c.LFZO);
    const double mux = (c.PDX1 + c.PDX2 * dfz) * c.LMUX, muy = (c.PDY1 + c.PDY2 * dfz) * c.LMUY;
    EXPECT_NEAR(peak(c, Fz, true), mux * Fz, 0.01 * mux * Fz) << Fz;
    EXPECT_NEAR(peak(c, Fz, false), muy * Fz, 0.01 * muy * Fz) << Fz;
  }
  // the road's friction scales the peak
  pac02::Inputs in;
  in.Fz = 8000, in.alpha = 0.3, in.friction_scale = 0.5;
  double m = 0;
  for (int i = 1; i <= 3000; ++i) {
    in.alpha = 1.5 * i / 3000;
    m = std::max(m, std::fabs(pac02::evaluate(c, in).Fy));
  }
  const double dfz = (8000 - c.Fz0 * c.LFZO) / (c.Fz0 * c.LFZO);
  EXPECT_NEAR(m, 0.5 * (c.PDY1 + c.PDY2 * dfz) * 8000, 0.01 * 0.5 * (c.PDY1 + c.PDY2 * dfz) * 8000);
}

TEST(Pac02Model, CurvesAreOddWithoutShiftsAtZeroCamber) {
  const pac02::Coefficients c = symmetric_hmmwv();
  for (double s : {0.005, 0.03, 0.1, 0.3, 0.8}) {
    for (bool combined : {false, true}) {
      const pac02::Forces p = at(c, 7000, s, 0, combined), n = at(c, 7000, -s, 0, combined);
      EXPECT_NEAR(p.Fx, -n.Fx, 1e-9 * 7000) << s;
      const pac02::Forces a = at(c, 7000, 0, s, combined), b = at(c, 7000, 0, -s, combined);
      EXPECT_NEAR(a.Fy, -b.Fy, 1e-9 * 7000) << s;
      EXPECT_NEAR(a.Mz, -b.Mz, 1e-9 * 7000) << s;
      EXPECT_NE(a.Fy, 0);
    }
  }
  // the unmodified file is not symmetric (its shifts are not zero)
  const pac02::Coefficients raw = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  EXPECT_GT(std::fabs(at(raw, 7000, 0, 0.05).Fy + at(raw, 7000, 0, -0.05).Fy), 1.0);
}

TEST(Pac02Model, AligningMomentRestoresAndRollingResistanceOpposesRolling) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  pac02::Inputs in;
  in.Fz = 6000, in.alpha = 0.03, in.vx = 10;
  pac02::Detail d;
  const pac02::Forces f = pac02::evaluate(c, in, &d);
  EXPECT_LT(f.Fy, 0);  // moving left: pushed right
  EXPECT_GT(f.Mz, 0);  // and turned left, towards the motion
  EXPECT_GT(d.trail, 0);
  // My = -R0 Fz QSY1 LMY at QSY2..4 = 0 (the HMMWV set), sign against vx
  EXPECT_NEAR(f.My, -std::tanh(10 / 0.1) * c.R0 * 6000 * c.QSY1, 1e-9);
}

TEST(Pac02Model, RelaxationLengthsAreThePac2002Forms) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  const double Fz = 6000, Fz0 = 35000 * 0.580904846, dfz = (Fz - Fz0) / Fz0;
  const pac02::Relaxation r = pac02::relaxation_lengths(c, Fz, 0);
  EXPECT_NEAR(r.sigma_kappa, Fz * (1.5 + 1.4 * dfz) * std::exp(-1.0 * dfz) * 0.4699 / Fz0, 1e-12);
  EXPECT_NEAR(r.sigma_alpha, 1.2 * std::sin(2 * std::atan(Fz / (2.5 * Fz0))) * 0.4699 * 0.580904846, 1e-12);
}

// ---- mounting side: the mirror image of the measured tire ----

pac02::Forces at_full(const pac02::Coefficients& c, double Fz, double kappa, double alpha, double gamma,
                      bool mirrored) {
  pac02::Inputs in;
  in.Fz = Fz, in.kappa = kappa, in.alpha = alpha, in.gamma = gamma, in.mirrored = mirrored;
  return pac02::evaluate(c, in);
}

TEST(Pac02Model, LeftDataOnTheRightIsTheMirrorImageOfTheMeasuredTire) {
  // the HMMWV file: TYRESIDE 'LEFT', asymmetric (ply steer, conicity, shifts)
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  const Coeffs p = load_plain(own_hmmwv());
  double largest_change = 0;
  for (double Fz : {6000.0, 20000.0})
    for (double kappa : {-0.2, 0.0, 0.05})
      for (double alpha : {-0.1, -0.01, 0.0, 0.02, 0.2})
        for (double gamma : {-0.03, 0.0, 0.05}) {
          SCOPED_TRACE("Fz " + std::to_string(Fz) + " kappa " + std::to_string(kappa) + " alpha " +
                       std::to_string(alpha) + " gamma " + std::to_string(gamma));
          const pac02::Forces f = at_full(c, Fz, kappa, alpha, gamma, true);
          // Fy(alpha, gamma) = -Fy_left(-alpha, -gamma), likewise Mz and Mx; Fx as it is there
          const Ref left = reference(p, Fz, kappa, -alpha, -gamma);
          EXPECT_NEAR(f.Fy, -left.Fy, 1e-9 * Fz);
          EXPECT_NEAR(f.Mz, -left.Mz, 1e-9 * Fz);
          EXPECT_NEAR(f.Mx, -left.Mx, 1e-9 * Fz);
          EXPECT_NEAR(f.Fx, left.Fx, 1e-9 * Fz);
          largest_change = std::max(largest_change, std::fabs(f.Fy - at_full(c, Fz, kappa, alpha, gamma, false).Fy));
        }
  // the file's asymmetry is not negligible: mirroring matters for it
  EXPECT_GT(largest_change, 100.0);
}

TEST(Pac02Model, WithoutAsymmetricTermsMirroringChangesNothing) {
  pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  // the terms that make a tire differ from its mirror image: force and
  // moment at zero slip and camber (shifts, residual torque, QSX1), and the
  // sign-dependent curvatures and factors (PEY3, QEZ4, QBZ4, QDZ3, RBY3);
  // the camber terms (PHY3, PVY3, PVY4, QHZ3, QHZ4, ...) are odd in the mirror
  // and stay
  c.PHY1 = c.PHY2 = c.PVY1 = c.PVY2 = c.PEY3 = 0;
  c.QHZ1 = c.QHZ2 = c.QBZ4 = c.QDZ3 = c.QEZ4 = c.QDZ6 = c.QDZ7 = c.SSZ1 = c.QSX1 = 0;
  c.RHX1 = c.RBY3 = c.RVY1 = c.RVY2 = 0;
  ASSERT_NE(c.PHY3, 0);
  ASSERT_NE(c.PVY3, 0);
  for (double kappa : {-0.1, 0.0, 0.04})
    for (double alpha : {-0.15, -0.02, 0.0, 0.03, 0.3})
      for (double gamma : {-0.04, 0.0, 0.06}) {
        const pac02::Forces m = at_full(c, 9000, kappa, alpha, gamma, true);
        const pac02::Forces u = at_full(c, 9000, kappa, alpha, gamma, false);
        EXPECT_NEAR(m.Fx, u.Fx, 1e-9 * 9000);
        EXPECT_NEAR(m.Fy, u.Fy, 1e-9 * 9000);
        EXPECT_NEAR(m.Mz, u.Mz, 1e-9 * 9000);
        EXPECT_NEAR(m.Mx, u.Mx, 1e-9 * 9000);
        EXPECT_NEAR(m.My, u.My, 1e-9 * 9000);
      }
}

// ---- validity ranges ----

TEST(Pac02Model, RangesAreTheFilesKeys) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  const Coeffs p = load_plain(own_hmmwv());
  EXPECT_EQ(c.KPUMIN, get(p, "KPUMIN"));
  EXPECT_EQ(c.KPUMAX, get(p, "KPUMAX"));
  EXPECT_EQ(c.ALPMIN, get(p, "ALPMIN"));
  EXPECT_EQ(c.ALPMAX, get(p, "ALPMAX"));
  EXPECT_EQ(c.CAMMIN, get(p, "CAMMIN"));
  EXPECT_EQ(c.CAMMAX, get(p, "CAMMAX"));
  EXPECT_EQ(c.FZMIN, 1750);
  EXPECT_EQ(c.FZMAX, 78750);
}

TEST(Pac02Model, LoadAboveFzmaxGivesTheForcesAtFzmax) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  const Coeffs p = load_plain(own_hmmwv());
  for (double alpha : {-0.1, 0.05})
    for (double kappa : {-0.05, 0.1}) {
      const Ref r = reference(p, c.FZMAX, kappa, alpha, 0.02);
      for (double over : {1.0001, 1.3, 2.0}) {
        const pac02::Forces f = at_full(c, over * c.FZMAX, kappa, alpha, 0.02, false);
        EXPECT_NEAR(f.Fx, r.Fx, 1e-9 * c.FZMAX);
        EXPECT_NEAR(f.Fy, r.Fy, 1e-9 * c.FZMAX);
        EXPECT_NEAR(f.Mz, r.Mz, 1e-9 * c.FZMAX);
        EXPECT_NEAR(f.Mx, r.Mx, 1e-9 * c.FZMAX);
      }
    }
  // just below FZMAX the formula is unlimited (and differs from its value at FZMAX)
  EXPECT_NEAR(at_full(c, 0.9 * c.FZMAX, 0.1, 0.05, 0.02, false).Fy, reference(p, 0.9 * c.FZMAX, 0.1, 0.05, 0.02).Fy,
              1e-9 * c.FZMAX);
  EXPECT_GT(std::fabs(at_full(c, 0.9 * c.FZMAX, 0.1, 0.05, 0.02, false).Fy - reference(p, c.FZMAX, 0.1, 0.05, 0.02).Fy),
            100);
}

TEST(Pac02Model, BelowFzminForcesFallLinearlyToZero) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  const Coeffs p = load_plain(own_hmmwv());
  const Ref r = reference(p, c.FZMIN, 0.08, -0.06, 0.01);
  for (double w : {0.999, 0.5, 0.1}) {
    const pac02::Forces f = at_full(c, w * c.FZMIN, 0.08, -0.06, 0.01, false);
    EXPECT_NEAR(f.Fx, w * r.Fx, 1e-9 * c.FZMIN);
    EXPECT_NEAR(f.Fy, w * r.Fy, 1e-9 * c.FZMIN);
    EXPECT_NEAR(f.Mz, w * r.Mz, 1e-9 * c.FZMIN);
    EXPECT_NEAR(f.Mx, w * r.Mx, 1e-9 * c.FZMIN);
  }
  // the slip stiffnesses (the plugin's tread damper uses them) scale alike
  pac02::Inputs in;
  in.Fz = c.FZMIN;
  pac02::Detail at_min, at_half;
  pac02::evaluate(c, in, &at_min);
  in.Fz = 0.5 * c.FZMIN;
  pac02::evaluate(c, in, &at_half);
  EXPECT_NEAR(at_half.Kx, 0.5 * at_min.Kx, 1e-9 * std::fabs(at_min.Kx));
  EXPECT_NEAR(at_half.Ky, 0.5 * at_min.Ky, 1e-9 * std::fabs(at_min.Ky));
}

TEST(Pac02Model, SlipsAndCamberBeyondTheirRangesGiveTheForcesAtTheBounds) {
  pac02::Coefficients c = plugins::pac02_tire::read_tir(own_hmmwv().string()).coefficients;
  // narrower ranges than the file's, so that the bounds lie on the curves' slopes
  c.KPUMIN = -0.3, c.KPUMAX = 0.05;
  c.ALPMIN = -0.12, c.ALPMAX = 0.04;
  c.CAMMIN = -0.05, c.CAMMAX = 0.02;
  const Coeffs p = load_plain(own_hmmwv());
  const double Fz = 15000;
  const auto expect_reference = [&](double kappa, double alpha, double gamma, double k_ref, double a_ref,
                                    double g_ref) {
    SCOPED_TRACE("kappa " + std::to_string(kappa) + " alpha " + std::to_string(alpha) + " gamma " +
                 std::to_string(gamma));
    const pac02::Forces f = at_full(c, Fz, kappa, alpha, gamma, false);
    const Ref r = reference(p, Fz, k_ref, a_ref, g_ref);
    EXPECT_NEAR(f.Fx, r.Fx, 1e-9 * Fz);
    EXPECT_NEAR(f.Fy, r.Fy, 1e-9 * Fz);
    EXPECT_NEAR(f.Mz, r.Mz, 1e-9 * Fz);
    EXPECT_NEAR(f.Mx, r.Mx, 1e-9 * Fz);
  };
  expect_reference(0.02, 0.01, 0.01, 0.02, 0.01, 0.01);   // inside: as it is
  expect_reference(0.4, 0.01, 0.01, 0.05, 0.01, 0.01);    // kappa > KPUMAX
  expect_reference(-0.9, 0.01, 0.01, -0.3, 0.01, 0.01);   // kappa < KPUMIN
  expect_reference(0.02, 0.5, 0.01, 0.02, 0.04, 0.01);    // alpha > ALPMAX
  expect_reference(0.02, -0.5, 0.01, 0.02, -0.12, 0.01);  // alpha < ALPMIN
  expect_reference(0.02, 0.01, 0.2, 0.02, 0.01, 0.02);    // gamma > CAMMAX
  expect_reference(0.02, 0.01, -0.2, 0.02, 0.01, -0.05);  // gamma < CAMMIN
  // mirrored: the measured tire's ranges apply to the mirrored inputs
  // (alpha = -0.1 on the right is +0.1 on the measured left tire, beyond ALPMAX)
  const pac02::Forces m = at_full(c, Fz, 0.02, -0.1, 0.0, true);
  EXPECT_NEAR(m.Fy, -reference(p, Fz, 0.02, 0.04, 0.0).Fy, 1e-9 * Fz);
}

TEST(Pac02Model, OneSidedSlipRangeIsWidenedWithAWarning) {
  const fs::path file = motive_test::chrono_data_dir() / "feda/tires/335_65R22_5_G275MSA_60psi.tir";
  if (!fs::is_regular_file(file)) GTEST_SKIP() << "no corpus file " << file;
  const plugins::pac02_tire::Params params = plugins::pac02_tire::read_tir(file.string());
  const Coeffs p = load_plain(file);
  ASSERT_EQ(get(p, "KPUMAX"), 0);  // a braking-only fit
  EXPECT_EQ(params.coefficients.KPUMIN, get(p, "KPUMIN"));
  EXPECT_EQ(params.coefficients.KPUMAX, -get(p, "KPUMIN"));
  bool warned = false;
  for (const std::string& w : params.warnings) warned = warned || w.find("KPUMIN .. KPUMAX") != std::string::npos;
  EXPECT_TRUE(warned);
  // so a driven wheel still has a drive force
  EXPECT_GT(at_full(params.coefficients, params.coefficients.Fz0, 0.05, 0, 0, false).Fx, 0);
}

// ---- Chrono's slip limits ("Slip Curve": "chrono", ChPac02Tire release 9/10) ----

constexpr double kChronoX1 = M_PI / 2 - 0.01;  // ChPac02Tire's bound on Bx kx and By ay

// Pure-slip Fx0 and Fy0 at nominal load, zero camber, by hand from the file's
// numbers (PAC2002 manual; Pacejka 2006, 4.E9-4.E30 at dfz = 0), the
// argument B x replaced by x1 when given.
struct PureSlip {
  double B, C, D, E, Sh, Sv;
  double at(double x, double x1_limit = HUGE_VAL) const {
    const double X1 = std::clamp(B * (x + Sh), -x1_limit, x1_limit);
    return D * std::sin(C * std::atan(X1 - E * (X1 - std::atan(X1)))) + Sv;
  }
};
PureSlip longitudinal_by_hand(const Coeffs& p, double sign_of_slip) {
  auto q = [&](const char* k) { return get(p, k); };
  const double Fz = q("FNOMIN") * q("LFZO");  // dfz = 0
  PureSlip x;
  x.C = q("PCX1") * q("LCX");
  x.D = q("PDX1") * q("LMUX") * Fz;
  x.E = std::min(1.0, q("PEX1") * (1 - q("PEX4") * sign_of_slip) * q("LEX"));
  x.B = Fz * q("PKX1") * q("LKX") / (x.C * x.D);
  x.Sh = q("PHX1") * q("LHX");
  x.Sv = Fz * q("PVX1") * q("LVX") * q("LMUX");
  return x;
}
PureSlip lateral_by_hand(const Coeffs& p, double sign_of_slip) {
  auto q = [&](const char* k) { return get(p, k); };
  const double Fz = q("FNOMIN") * q("LFZO");
  PureSlip y;
  y.C = q("PCY1") * q("LCY");
  y.D = q("PDY1") * q("LMUY") * Fz;
  y.E = std::min(1.0, q("PEY1") * (1 - q("PEY3") * sign_of_slip) * q("LEY"));
  y.B = q("PKY1") * q("FNOMIN") * std::sin(2 * std::atan(1 / q("PKY2"))) * q("LFZO") * q("LKY") / (y.C * y.D);
  y.Sh = q("PHY1") * q("LHY");
  y.Sv = Fz * q("PVY1") * q("LVY") * q("LMUY");
  return y;
}

pac02::Forces pure(const pac02::Coefficients& c, double kappa, double alpha, bool chrono) {
  pac02::Inputs in;
  in.Fz = c.Fz0 * c.LFZO, in.kappa = kappa, in.alpha = alpha, in.combined = false;
  in.chrono_slip_limits = chrono;
  return pac02::evaluate(c, in);
}

void expect_pure_slip_limits(const fs::path& file) {
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(file.string()).coefficients;
  const Coeffs p = load_plain(file);
  for (double kappa : {-0.8, -0.3, 0.25, 0.5, 0.9}) {
    const PureSlip x = longitudinal_by_hand(p, kappa + get(p, "PHX1") >= 0 ? 1 : -1);
    SCOPED_TRACE(file.filename().string() + " kappa " + std::to_string(kappa));
    ASSERT_GT(std::fabs(x.B * (kappa + x.Sh)), kChronoX1);  // past the bound: the limit acts
    EXPECT_NEAR(pure(c, kappa, 0, true).Fx, x.at(kappa, kChronoX1), 1e-9 * x.D);
    EXPECT_NEAR(pure(c, kappa, 0, false).Fx, x.at(kappa), 1e-9 * x.D);
  }
  for (double alpha : {-0.8, -0.45, 0.45, 0.8, 1.2}) {
    const PureSlip y = lateral_by_hand(p, alpha + get(p, "PHY1") >= 0 ? 1 : -1);
    SCOPED_TRACE(file.filename().string() + " alpha " + std::to_string(alpha));
    ASSERT_GT(std::fabs(y.B * (alpha + y.Sh)), kChronoX1);
    EXPECT_NEAR(pure(c, 0, alpha, true).Fy, y.at(alpha, kChronoX1), 1e-9 * std::fabs(y.D));
    EXPECT_NEAR(pure(c, 0, alpha, false).Fy, y.at(alpha), 1e-9 * std::fabs(y.D));
  }
  // within the bound the two agree
  EXPECT_DOUBLE_EQ(pure(c, 0.01, 0.02, true).Fx, pure(c, 0.01, 0.02, false).Fx);
  EXPECT_DOUBLE_EQ(pure(c, 0.01, 0.02, true).Fy, pure(c, 0.01, 0.02, false).Fy);
}

// Past the slip where Bx kx reaches pi/2 - 0.01, Chrono's Fx0 stays at the
// formula's value there, and the full curve (the opt-in "full") falls on.
TEST(Pac02ChronoLimits, PureSlipForcesPastTheBoundAreTheFormulaAtTheBoundOnTheAudiSet) {
  const fs::path file = motive_test::chrono_data_dir() / "audi/json/audi_Pac02Tire.tir";
  if (!fs::is_regular_file(file)) GTEST_SKIP() << "no corpus file " << file;
  expect_pure_slip_limits(file);
  // docs/powertrain.md's figures: Chrono's plateau is within 1 % of the peak
  // D (the bound is just short of the peak's argument), and at kappa = 1 the
  // file's curve has fallen to 0.72 of D (a hand evaluation of the file's
  // numbers at the nominal load gives 0.717)
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(file.string()).coefficients;
  const PureSlip x = longitudinal_by_hand(load_plain(file), 1);
  const double plateau = pure(c, 1.0, 0, true).Fx, curve = pure(c, 1.0, 0, false).Fx;
  EXPECT_GT(plateau, 0.99 * x.D);
  EXPECT_NEAR(curve / x.D, 0.72, 0.01);
}

TEST(Pac02ChronoLimits, PureSlipForcesPastTheBoundAreTheFormulaAtTheBoundOnTheHmmwvSet) {
  expect_pure_slip_limits(own_hmmwv());
}

// Combined slip: the limited Fx0, Fy0 go through the weighting functions and
// Mz as usual, and kappa is limited to [-1, 1] (so slips past it give the
// forces at 1); the test's own equations with the limit on B x.
TEST(Pac02ChronoLimits, CombinedSlipIsTheEquationsWithTheLimitedArguments) {
  const fs::path file = own_hmmwv();
  const pac02::Coefficients c = plugins::pac02_tire::read_tir(file.string()).coefficients;
  const Coeffs p = load_plain(file);
  const double Fz0 = get(p, "FNOMIN") * get(p, "LFZO");
  for (double load : {0.5, 1.0, 1.6})
    for (double kappa : {-1.4, -0.5, -0.05, 0.0, 0.03, 0.3, 1.0, 1.3})
      for (double alpha : {-0.5, -0.05, 0.02, 0.2, 0.6}) {
        pac02::Inputs in;
        in.Fz = load * Fz0, in.kappa = kappa, in.alpha = alpha, in.gamma = 0.02, in.chrono_slip_limits = true;
        const pac02::Forces f = pac02::evaluate(c, in);
        const Ref r = reference(p, in.Fz, std::clamp(kappa, -1.0, 1.0), alpha, in.gamma, kChronoX1);
        SCOPED_TRACE("Fz " + std::to_string(in.Fz) + " kappa " + std::to_string(kappa) + " alpha " +
                     std::to_string(alpha));
        EXPECT_NEAR(f.Fx, r.Fx, 1e-9 * in.Fz);
        EXPECT_NEAR(f.Fy, r.Fy, 1e-9 * in.Fz);
        EXPECT_NEAR(f.Mz, r.Mz, 1e-9 * in.Fz);
      }
  // and the limit changes something there: the full curve differs at kappa 1.3
  pac02::Inputs in;
  in.Fz = Fz0, in.kappa = 1.3, in.alpha = 0.2;
  const double Fx_full = pac02::evaluate(c, in).Fx;
  in.chrono_slip_limits = true;
  EXPECT_GT(std::fabs(pac02::evaluate(c, in).Fx - Fx_full), 0.02 * Fz0);
}

}  // namespace
}  // namespace motive
