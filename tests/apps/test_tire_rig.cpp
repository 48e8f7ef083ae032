// `motive tire-rig` on a TMeasy tire whose coefficients are given: the
// rig's curves reproduce the file's characteristic values (Rill, Road
// Vehicle Dynamics, sec. 3.3: the initial slope dF0, the maximum FM), the
// normal load is the one applied (statics), combined slip stays inside the
// friction ellipse, and the page carries the standard plots.  Step-and-hold
// sweeps remove a relaxation tire's lag (first-order lag theory), the
// Fiala tire's held Mz is Chrono's formula, and "Tire Side" mirrors a tire
// with sided data (the mirror image, Fy_R(alpha) = -Fy_L(-alpha)).
#include "support/temp_dir.h"
#include "vehicles/cli_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Rill's example passenger-car tire, nominal load 1900 N.
const char* kTire = R"({
  "Name": "Rig Tire", "Type": "Tire", "Template": "TMeasyTire",
  "Design": {"Unloaded Radius [m]": 0.376, "Mass [kg]": 19.8, "Inertia [kg.m2]": [1.2369, 2.22357, 1.2369],
             "Width [m]": 0.185, "Rim Radius [m]": 0.1778},
  "Coefficient of Friction": 0.8,
  "Rolling Resistance Coefficient": 0.012,
  "Parameters": {
    "Vertical": {"Nominal Vertical Force [N]": 1900, "Vertical Tire Stiffness [N/m]": 175000,
                 "Vertical Tire Damping [Ns/m]": 1801.74},
    "Longitudinal": {"Initial Slopes dFx/dsx [N]": [34910.7, 73974.3], "Maximum Fx Load [N]": [2145.5, 4140.6],
                     "Sliding Fx Load [N]": [1522.8, 2922.8], "Slip sx at Maximum Fx": [0.13913, 0.13913],
                     "Slip sx where sliding begins": [0.66667, 0.66667]},
    "Lateral": {"Initial Slopes dFy/dsy [N]": [30366.9, 48833.6], "Maximum Fy Load [N]": [1901.7, 3472.0],
                "Sliding Fy Load [N]": [1583.8, 2938.8], "Slip sy at Maximum Fy": [0.14852, 0.18504],
                "Slip sy where sliding begins": [0.96524, 1.0714]},
    "Aligning": {"Normalized Trail at Zero Slip sy": [0.178, 0.19],
                 "Slip sy where Trail Changes Sign": [0.16337, 0.20355],
                 "Slip sy where Trail Tends to Zero": [0.96524, 1.0714]}
  }
})";

struct Rig {
  fs::path dir;
  test::Csv csv;
  int code = -1;
};

// `sweeps` and other keys on the rig; the tire is `tire` (a file's text,
// written as tire.json) or, when `tire_file` is given, that file of configs/.
Rig run_rig(const std::string& name, const std::string& sweeps, const char* tire = kTire,
            const std::string& load = "1900", const std::string& tire_file = "") {
  Rig r;
  r.dir = fs::path(test_support::process_temp_dir()) / ("tire_rig_" + name);
  fs::create_directories(r.dir);
  std::ofstream(r.dir / "tire.json") << tire;
  std::ofstream(r.dir / "rig.yaml") << "Name: " << name << "\nTire Input File: "
                                    << (tire_file.empty() ? "tire.json" : tire_file) << "\n"
                                    << "Normal Loads [N]: [" << load << "]\nForward Speed [m/s]: 10\n"
                                    << sweeps << "\nOutput:\n  Rate [Hz]: 100\n";
  std::string extra = "--report " + (r.dir / "rig.html").string();
  if (!tire_file.empty()) extra += " --data-root " + (fs::path(MOTIVE_SOURCE_DIR) / "configs").string();
  r.code = test::run_command("tire-rig", r.dir / "rig.yaml", r.dir, "rig.csv", extra);
  if (r.code == 0) r.csv = test::read_csv(r.dir / "rig.csv");
  return r;
}

// Fy at the row whose reported slip angle is nearest `alpha`.
double value_at(const test::Csv& c, int sweep, const char* x, double at, const char* y) {
  const int S = c.column("sweep"), X = c.column(x), Y = c.column(y);
  double best = 1e9, v = 0;
  for (const auto& r : c.rows)
    if (static_cast<int>(r[S]) == sweep && std::abs(r[X] - at) < best) best = std::abs(r[X] - at), v = r[Y];
  return v;
}

TEST(TireRig, CurvesCarryTheFilesSlopesAndMaxima) {
  const Rig r = run_rig("curves", "Slip Ratio Sweep: {From: -0.3, To: 0.3}\nSlip Angle Sweep (deg): {From: -12, To: 12}\n"
                                  "Combined Slip Angles (deg): [4]\n");
  ASSERT_EQ(r.code, 0) << test::slurp(r.dir / "rig.csv.log");
  const test::Csv& c = r.csv;
  ASSERT_GT(c.rows.size(), 1000u);
  const int S = c.column("sweep"), FX = c.column("Fx"), FY = c.column("Fy"), FZ = c.column("Fz");
  // sweeps: 0 slip ratio, 1 slip angle, 2 combined at 4 deg
  double fx_peak = 0, fy_peak = 0, ellipse = 0;
  for (const auto& row : c.rows) {
    EXPECT_NEAR(row[FZ], 1900, 0.005 * 1900);  // the slider's load, carried by the tire
    const int sweep = static_cast<int>(row[S]);
    if (sweep == 0) fx_peak = std::max(fx_peak, std::abs(row[FX]));
    if (sweep == 1) fy_peak = std::max(fy_peak, std::abs(row[FY]));
    if (sweep == 2) ellipse = std::max(ellipse, std::hypot(row[FX] / 2145.5, row[FY] / 1901.7));
  }
  EXPECT_NEAR(fx_peak, 2145.5, 0.03 * 2145.5);  // FMx at the nominal load
  EXPECT_NEAR(fy_peak, 1901.7, 0.03 * 1901.7);  // FMy
  EXPECT_LT(ellipse, 1.03);                      // combined slip inside the ellipse of the maxima
  // the curve is odd at zero camber
  EXPECT_NEAR(value_at(c, 1, "alpha", 6 * kDeg, "Fy"), -value_at(c, 1, "alpha", -6 * kDeg, "Fy"), 0.03 * 1901.7);

  const std::string html = test::slurp(r.dir / "rig.html");
  for (const char* plot : {"Fx vs slip ratio", "Fy vs slip angle", "Mz vs slip angle", "friction ellipse"})
    EXPECT_NE(html.find(plot), std::string::npos) << plot;
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(TireRig, CorneringStiffnessIsTheFilesInitialSlope) {
  // a slow sweep (1 deg/s, against a relaxation time of about 0.05 s): for a
  // free-rolling wheel sy = tan(alpha), so dFy/dalpha at 0 = -dF0y; the
  // central difference cancels what lag remains
  const Rig r = run_rig("stiffness", "Slip Angle Sweep (deg): {From: -2, To: 2}\n");
  ASSERT_EQ(r.code, 0) << test::slurp(r.dir / "rig.csv.log");
  const double a = 0.25 * kDeg;
  const double dfy = value_at(r.csv, 0, "alpha", a, "Fy") - value_at(r.csv, 0, "alpha", -a, "Fy");
  EXPECT_NEAR(-dfy / (2 * a), 30366.9, 0.02 * 30366.9);
}

// ---- step and hold, and the tire's side -------------------------------------

// Chrono's HMMWV Fiala numbers, constant friction 0.9, 2 m relaxation lengths
std::string fiala(const char* slip_model) {
  return std::string(R"({
  "Name": "Rig Fiala", "Type": "Tire", "Template": "FialaTire", "Slip Model": ")") + slip_model + R"(",
  "Mass": 37.6, "Inertia": [3.84, 6.69, 3.84], "Coefficient of Friction": 0.8,
  "Fiala Parameters": {
    "Unloaded Radius": 0.47, "Width": 0.318, "Vertical Damping": 7500, "Vertical Stiffness": 326332,
    "Rolling Resistance": 0.015, "CSLIP": 193929.0, "CALPHA": 50000.0, "UMIN": 0.9, "UMAX": 0.9,
    "X Relaxation Length": 2.0, "Y Relaxation Length": 2.0
  }
})";
}

// the largest |reported - commanded| slip angle over the rows, deg
double worst_lag_deg(const test::Csv& c) {
  const int A = c.column("alpha"), C = c.column("alpha_command");
  double worst = 0;
  for (const auto& r : c.rows) worst = std::max(worst, std::abs(r[A] - r[C]) / kDeg);
  return worst;
}

TEST(TireRig, StepAndHoldRemovesTheSlipLagOfARamp) {
  // a first-order slip state (sigma 2 m at 10 m/s: tau = 0.2 s, Pacejka sec.
  // 7.1) trails a ramp of 1 deg/s by tau x rate = 0.2 deg; held 2 s (10 tau)
  // it has caught up to within exp(-10) of the step
  const std::string relaxed = fiala("relaxation");
  const Rig ramp = run_rig("lag_ramp", "Slip Angle Sweep (deg): {From: -2, To: 2}\n", relaxed.c_str(), "6000");
  ASSERT_EQ(ramp.code, 0) << test::slurp(ramp.dir / "rig.csv.log");
  const Rig held = run_rig("lag_hold",
                           // (block style: a key with brackets is not valid in a YAML flow map)
                           "Slip Angle Sweep (deg):\n  From: -2\n  To: 2\n  Mode: step and hold\n  Points: 5\n"
                           "  Step Time [s]: 0.2\n  Hold Time [s]: 2.0\n  Average Time [s]: 0.2\n",
                           relaxed.c_str(), "6000");
  ASSERT_EQ(held.code, 0) << test::slurp(held.dir / "rig.csv.log");
  // the ramp's rows after the first tau (the lag builds up from rest)
  test::Csv late = ramp.csv;
  const int T = late.column("t");
  std::erase_if(late.rows, [&](const auto& r) { return r[T] < 1.0 + 1.0; });
  EXPECT_NEAR(worst_lag_deg(late), 0.2, 0.03);
  // one row per held point, at the commanded -2, -1, 0, 1, 2 deg
  ASSERT_EQ(held.csv.rows.size(), 5u);
  const int C = held.csv.column("alpha_command");
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(held.csv.rows[i][C] / kDeg, -2 + i, 1e-9);
  EXPECT_LT(worst_lag_deg(held.csv), 0.002);
}

TEST(TireRig, FialaMzAtTwoDegreesIsChronosFormula) {
  // the default (steady-state) FialaTire held at 2 deg: Chrono::Vehicle
  // ChFialaTire's Mz = U Fz W (1 - H) H^3, H = 1 - CALPHA tan(alpha) / (3 U Fz)
  const std::string steady = fiala("steady state");
  const Rig r = run_rig("fiala_mz",
                        "Slip Angle Sweep (deg): {From: 0, To: 2, Mode: step and hold, Points: 2}\n",
                        steady.c_str(), "6000");
  ASSERT_EQ(r.code, 0) << test::slurp(r.dir / "rig.csv.log");
  ASSERT_EQ(r.csv.rows.size(), 2u);
  const auto& row = r.csv.rows[1];
  const double alpha = row[r.csv.column("alpha")], U_Fz = 0.9 * row[r.csv.column("Fz")];
  EXPECT_NEAR(alpha / kDeg, 2, 1e-3);
  EXPECT_NEAR(row[r.csv.column("Fz")], 6000, 0.005 * 6000);
  const double H = 1 - 50000.0 * std::tan(alpha) / (3 * U_Fz);
  EXPECT_NEAR(row[r.csv.column("Mz")], U_Fz * 0.318 * (1 - H) * H * H * H, 0.002 * U_Fz * 0.318);
  EXPECT_NEAR(row[r.csv.column("Fy")], -U_Fz * (1 - H * H * H), 0.002 * U_Fz);
  // and its rolling resistance My = -RR Fz, RR = 0.015 m (ADAMS Fiala)
  EXPECT_NEAR(row[r.csv.column("My")], -0.015 * row[r.csv.column("Fz")], 1e-6 * 6000);
}

TEST(TireRig, TireSideMirrorsATireWithSidedData) {
  // Chrono's HMMWV Pac02 data are measured on the LEFT (TYRESIDE) with a
  // ply-steer force at zero slip (PHY1, PVY1); mounted on the right the tire
  // is the mirror image: Fy_right(alpha) = -Fy_left(-alpha), and the same
  // for Mz; on the left, or on the rig's centre line, it is as measured
  const std::string sweep = "Slip Angle Sweep (deg): {From: -1, To: 1, Mode: step and hold, Points: 3}\n";
  const std::string file = "vehicles/hmmwv/HMMWV_Pac02Tire.yaml";
  const Rig left = run_rig("side_left", sweep + "Tire Side: left\n", kTire, "6000", file);
  const Rig right = run_rig("side_right", sweep + "Tire Side: right\n", kTire, "6000", file);
  const Rig centre = run_rig("side_none", sweep, kTire, "6000", file);
  for (const Rig* r : {&left, &right, &centre}) ASSERT_EQ(r->code, 0) << test::slurp(r->dir / "rig.csv.log");
  ASSERT_EQ(left.csv.rows.size(), 3u);
  ASSERT_EQ(right.csv.rows.size(), 3u);
  const int FY = left.csv.column("Fy"), MZ = left.csv.column("Mz");
  EXPECT_GT(std::abs(left.csv.rows[1][FY]), 0.005 * 6000);  // the ply-steer force: sided data
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(right.csv.rows[i][FY], -left.csv.rows[2 - i][FY], 1e-3 * 6000) << i;
    EXPECT_NEAR(right.csv.rows[i][MZ], -left.csv.rows[2 - i][MZ], 0.5) << i;
    EXPECT_NEAR(centre.csv.rows[i][FY], left.csv.rows[i][FY], 1e-6 * 6000) << i;
  }
}

TEST(TireRig, ABadSweepModeOrSideIsRefusedNamingTheFile) {
  const Rig mode = run_rig("badmode", "Slip Angle Sweep (deg): {From: -1, To: 1, Mode: stepwise}\n");
  EXPECT_EQ(mode.code, 1);
  const std::string log = test::slurp(mode.dir / "rig.csv.log");
  EXPECT_NE(log.find("rig.yaml"), std::string::npos) << log;
  EXPECT_NE(log.find("expected \"ramp\" or \"step and hold\""), std::string::npos) << log;
  const Rig points = run_rig("badpoints", "Slip Angle Sweep (deg): {From: -1, To: 1, Mode: step and hold}\n");
  EXPECT_EQ(points.code, 1);
  EXPECT_NE(test::slurp(points.dir / "rig.csv.log").find("Points"), std::string::npos);
  const Rig side = run_rig("badside", "Slip Angle Sweep (deg): {From: -1, To: 1}\nTire Side: middle\n");
  EXPECT_EQ(side.code, 1);
  EXPECT_NE(test::slurp(side.dir / "rig.csv.log").find("\"Tire Side\": expected \"left\" or \"right\""),
            std::string::npos);
}

TEST(TireRig, AConfigWithoutASweepIsRefusedNamingTheFile) {
  const Rig r = run_rig("nosweep", "");
  EXPECT_EQ(r.code, 1);
  const std::string log = test::slurp(r.dir / "rig.csv.log");
  EXPECT_NE(log.find("rig.yaml"), std::string::npos) << log;
  EXPECT_NE(log.find("no sweep"), std::string::npos) << log;
}

}  // namespace
