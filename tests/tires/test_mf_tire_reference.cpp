// MFTire's Magic Formula 6.1 against an independent evaluation of the same
// equations: scripts/mf61_reference.py, written from Pacejka 2012 sec. 4.3.2
// and Besselink et al. 2010 apart from the C++, run here on 154 points
// (kappa, alpha, gamma, Fz, p, vx, spin) per property set: the corpus's four
// FEDA .tir files (MF 5.2 data, FITTYP 5, through the MF 6.1 equations) and
// Chrono's MF 6.1 and 6.2 JSON sets (with the inflation pressure terms and
// the turn slip of the camber spin).
// Fx, Fy, Mx, My, Mz agree within 1e-6 relative (1e-6 N or N m absolute
// near zero): the two differ only in rounding.  Skips without python3 or
// without the corpus.
#include "support/temp_dir.h"
#include "mf_model.h"
#include "mf_params.h"

#include "motive/registry/config_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace motive::plugins::mf_tire {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = MOTIVE_CHRONO_DATA;
const fs::path kScript = fs::path(MOTIVE_SOURCE_DIR) / "scripts" / "mf61_reference.py";
const std::string kPython = MOTIVE_PYTHON3;

struct Point {
  double kappa, alpha, gamma, Fz, p, vx;
  double omega = 0, vc = 0;  // spin and contact speed (turn slip)
};

// 150 points spread over the slips, camber, load and pressure (a fixed
// linear congruential sequence: the same points every run), a few of them
// past the file's ranges to exercise the limits.
std::vector<Point> points(double Fz0, double p0, double R0) {
  std::uint64_t state = 12345;
  const auto uniform = [&state](double lo, double hi) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  std::vector<Point> out;
  for (int i = 0; i < 150; ++i) {
    Point q;
    const bool wide = i % 10 == 9;
    q.kappa = uniform(wide ? -1.2 : -0.3, wide ? 1.2 : 0.3);
    q.alpha = uniform(wide ? -0.6 : -0.2, wide ? 0.6 : 0.2);
    q.gamma = uniform(-0.1, 0.1);
    q.Fz = uniform(0.3, 1.6) * Fz0;
    q.p = p0 > 0 ? uniform(0.75, 1.3) * p0 : 0;
    q.vx = uniform(2, 30);
    // rolling at about the slip kappa on a radius a little under R0
    q.omega = q.vx * (1 + q.kappa) / (0.97 * R0);
    q.vc = std::hypot(q.vx, q.vx * std::tan(q.alpha));
    out.push_back(q);
  }
  // pure slips and the origin: the shifts alone
  const double w = 10 / (0.97 * R0);
  out.push_back({0, 0, 0, Fz0, p0, 10, w, 10});
  out.push_back({0.1, 0, 0, Fz0, p0, 10, 1.1 * w, 10});
  out.push_back({0, 0.1, 0, Fz0, p0, 10, w, 10});
  out.push_back({0, 0, 0.05, Fz0, p0, 10, w, 10});
  return out;
}

ConfigValue parse_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  Diagnostics d;
  std::optional<ConfigValue> v = parse_json(s.str(), path.string(), d);
  EXPECT_TRUE(v) << d.to_string();
  return v ? *v : ConfigValue{};
}

struct Errors {
  double abs[5] = {0, 0, 0, 0, 0}, rel[5] = {0, 0, 0, 0, 0};
};

// Runs the reference on `pts` and compares; returns the largest errors.
Errors compare(const Params& params, const std::string& source_flag, const fs::path& source,
               const std::vector<Point>& pts, const std::string& tag) {
  const std::string dir = test_support::process_temp_dir();
  const std::string in_csv = dir + tag + "_points.csv", out_csv = dir + tag + "_reference.csv";
  {
    std::ofstream f(in_csv);
    f.precision(17);
    f << "kappa,alpha_rad,gamma_rad,Fz_N,p_Pa,vx_mps,omega_radps,vc_mps\n";
    for (const Point& q : pts)
      f << q.kappa << "," << q.alpha << "," << q.gamma << "," << q.Fz << "," << q.p << "," << q.vx << "," << q.omega
        << "," << q.vc << "\n";
  }
  const std::string cmd = "\"" + kPython + "\" \"" + kScript.string() + "\" " + source_flag + " \"" +
                          source.string() + "\" --points \"" + in_csv + "\" --out \"" + out_csv + "\"";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream ref(out_csv);
  std::string line;
  std::getline(ref, line);
  EXPECT_EQ(line, "Fx,Fy,Mx,My,Mz");
  Errors e;
  const char* names[5] = {"Fx", "Fy", "Mx", "My", "Mz"};
  std::size_t n = 0;
  for (const Point& q : pts) {
    if (!std::getline(ref, line)) break;
    double r[5];
    char comma;
    std::istringstream row(line);
    row >> r[0] >> comma >> r[1] >> comma >> r[2] >> comma >> r[3] >> comma >> r[4];
    mf61::Inputs in;
    in.Fz = q.Fz, in.kappa = q.kappa, in.alpha = q.alpha, in.gamma = q.gamma, in.p = q.p, in.vx = q.vx;
    in.omega = q.omega, in.vc = q.vc;
    in.combined = params.combined;
    const mf61::Forces f = mf61::evaluate(params.coefficients, in);
    const double got[5] = {f.Fx, f.Fy, f.Mx, f.My, f.Mz};
    for (int k = 0; k < 5; ++k) {
      const double d = std::fabs(got[k] - r[k]);
      e.abs[k] = std::max(e.abs[k], d);
      if (std::fabs(r[k]) > 1) e.rel[k] = std::max(e.rel[k], d / std::fabs(r[k]));
      EXPECT_LE(d, std::max(1e-6, 1e-6 * std::fabs(r[k])))
          << tag << " " << names[k] << " at kappa " << q.kappa << " alpha " << q.alpha << " gamma " << q.gamma
          << " Fz " << q.Fz << " p " << q.p << ": MFTire " << got[k] << ", reference " << r[k];
      EXPECT_TRUE(std::isfinite(got[k]));
    }
    ++n;
  }
  EXPECT_EQ(n, pts.size()) << "the reference gave fewer rows";
  std::cout << tag << ": " << n << " points, max |error| (rel) Fx " << e.abs[0] << " (" << e.rel[0] << "), Fy "
            << e.abs[1] << " (" << e.rel[1] << "), Mx " << e.abs[2] << " (" << e.rel[2] << "), My " << e.abs[3]
            << " (" << e.rel[3] << "), Mz " << e.abs[4] << " (" << e.rel[4] << ")\n";
  return e;
}

void skip_unless_ready() {
  if (kPython.empty()) GTEST_SKIP() << "python3 not found at configure time";
  if (!fs::exists(kCorpus)) GTEST_SKIP() << "Chrono's vehicle data not at " << kCorpus;
}

class MFReferenceFeda : public ::testing::TestWithParam<const char*> {};

TEST_P(MFReferenceFeda, AgreesWithTheIndependentEvaluation) {
  skip_unless_ready();
  if (IsSkipped()) return;
  const fs::path tir = kCorpus / "feda/tires" / GetParam();
  const Params params = read_tir(tir.string());
  const std::vector<Point> pts = points(params.coefficients.Fz0, 0, params.coefficients.R0);
  // the forces are not trivially zero: the test would pass on nothing
  mf61::Inputs in;
  in.Fz = params.coefficients.Fz0, in.kappa = -0.1, in.alpha = 0.1, in.vx = 10;
  const mf61::Forces f = mf61::evaluate(params.coefficients, in);
  EXPECT_GT(std::fabs(f.Fx), 0.2 * in.Fz);
  EXPECT_GT(std::fabs(f.Fy), 0.2 * in.Fz);
  compare(params, "--tir", tir, pts, fs::path(GetParam()).stem().string());
}

INSTANTIATE_TEST_SUITE_P(FedaFiles, MFReferenceFeda,
                         ::testing::Values("335_65R22_5_G275MSA_40psi.tir", "335_65R22_5_G275MSA_60psi.tir",
                                           "335_65R22_5_G275MSA_70psi.tir", "335_65R22_5_G275MSA_95psi.tir"));

class MFReferenceJson : public ::testing::TestWithParam<const char*> {};

TEST_P(MFReferenceJson, AgreesWithTheIndependentEvaluationAcrossPressures) {
  skip_unless_ready();
  if (IsSkipped()) return;
  const fs::path json = kCorpus / "generic/tire" / GetParam();
  const Params params = read_params(parse_file(json), {kCorpus.string()});
  ASSERT_GT(params.coefficients.p0, 0);
  const std::vector<Point> pts = points(params.coefficients.Fz0, params.coefficients.p0, params.coefficients.R0);
  EXPECT_TRUE(params.coefficients.turn_slip);  // the sets give [TURNSLIP_COEFFICIENTS]
  // the pressure terms act: Ky and the peak change with p
  mf61::Inputs lo, hi;
  lo.Fz = hi.Fz = params.coefficients.Fz0, lo.alpha = hi.alpha = 0.02, lo.vx = hi.vx = 10;
  lo.p = 0.8 * params.coefficients.p0, hi.p = 1.2 * params.coefficients.p0;
  EXPECT_GT(std::fabs(mf61::evaluate(params.coefficients, lo).Fy - mf61::evaluate(params.coefficients, hi).Fy),
            0.01 * lo.Fz * 0.02 * 10);
  compare(params, "--json", json, pts, fs::path(GetParam()).stem().string());
}

INSTANTIATE_TEST_SUITE_P(ChronoSets, MFReferenceJson,
                         ::testing::Values("MagicFormula61_Parameters.json", "MagicFormula62_Parameters.json"));

}  // namespace
}  // namespace motive::plugins::mf_tire
