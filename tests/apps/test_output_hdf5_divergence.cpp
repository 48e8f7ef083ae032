// Where a failed run's output is cut (issue 17; apps/motive/run_divergence.h,
// run_output.h).  Synthetic energy series with known answers, then a kernel
// fixture whose run-away starts at a known time: a 1 kg mass on a 100 N/m
// spring (omega = 10 rad/s, energy 0.5 J) that, from t = 1 s, an external
// force turns into a negative spring of 1e4 N/m net (x grows as
// cosh(100 t)): every kept row conserves the oscillator's energy (the
// analytic solution), the cut falls at the onset, and the CSV and HDF5 files
// end at the same row.
#include "apps/hdf5_read.h"
#include "motive/kernel/system.h"
#include "run_divergence.h"
#include "run_output.h"
#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace fs = std::filesystem;
using motive::cli::last_good_row;

namespace {

TEST(LastGoodRow, AVehicleSpeedingUpFromRestIsNoRunAway) {
  // 2500 kg from rest at 3 m/s^2 for 10 s, rows at 50 Hz
  std::vector<double> e;
  for (int k = 0; k <= 500; ++k) e.push_back(0.5 * 2500 * std::pow(3 * 0.02 * k, 2));
  EXPECT_EQ(last_good_row(e, 0.5 * 2500), e.size() - 1);
}

TEST(LastGoodRow, CutsBeforeAGeometricGrowth) {
  std::vector<double> e(100, 2e5);  // cruising
  for (int k = 0; k < 6; ++k) e.push_back(2e5 * std::pow(30.0, k + 1));
  EXPECT_EQ(last_good_row(e, 1250), 99u);
  // a run-away that wobbles on its way up is one run-away
  e.insert(e.end(), {1e11, 5e10, 8e11});
  EXPECT_EQ(last_good_row(e, 1250), 99u);
  // a last row that is not finite belongs to it
  e.push_back(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(last_good_row(e, 1250), 99u);
}

TEST(LastGoodRow, AJoltThatPassesIsKept) {
  // a kerb strike: the energy jumps and comes back down
  std::vector<double> e(50, 2e5);
  e.push_back(9e5);
  e.insert(e.end(), 50, 2.1e5);
  EXPECT_EQ(last_good_row(e, 1250), e.size() - 1);
  EXPECT_EQ(last_good_row({}, 1), 0u);
  EXPECT_EQ(last_good_row({5}, 1), 0u);
}

TEST(RunOutputCut, ARunAwayFromAKnownTimeIsDroppedFromBothFiles) {
  using namespace motive;
  const double m = 1, k = 100, x0 = 0.1, onset = 1.0, k_unstable = 1e4 + k;
  cli::RunAssembly a;
  System& sys = a.system;
  sys.set_gravity(Vec3::Zero());
  BodySpec b;
  b.name = "mass";
  b.mass = m;
  b.position_W = {1 + x0, 0, 0};
  const BodyId body = sys.add_body(b);
  SpringDamperSpec sd;
  sd.name = "spring";
  sd.body_A = kGround;
  sd.body_C = body;
  sd.point_A_W = Vec3::Zero();
  sd.point_C_W = b.position_W;
  sd.free_length = 1.0;
  sd.stiffness = k;
  sys.add_spring_damper(sd);
  sys.finalize();

  const fs::path dir = fs::path(test_support::process_temp_dir()) / "run_output_cut";
  fs::create_directories(dir);
  cli::RunOutput out;
  std::string error;
  ASSERT_TRUE(out.open((dir / "cut.h5").string(), (dir / "cut.csv").string(), {"t", "x", "v"}, a, {}, error))
      << error;
  const double h = 1e-3;
  std::string failure;
  try {
    for (int i = 0; i < 3000; ++i) {
      const BodyKinematics& s = sys.body(body);
      if (i % 10 == 0) out.add_row(a, {sys.time(), s.p_W.x() - 1, s.v_W.x()});
      sys.clear_external_loads();
      if (sys.time() >= onset - 1e-9)
        sys.add_external_force(body, Vec3(k_unstable * (s.p_W.x() - 1), 0, 0), s.p_W);
      sys.step(h);
    }
  } catch (const SimulationError& e) {
    failure = e.what();
  }
  ASSERT_NE(failure.find("diverged"), std::string::npos) << failure;
  const cli::RunOutput::Cut cut = out.drop_run_away(0.5 * m * 1.0);
  EXPECT_TRUE(out.finish("failed"));
  EXPECT_GT(cut.dropped, 5u);
  // the onset at 1 s; the energy passes 2 x 0.5 J + 0.5 J within a row of it
  EXPECT_GE(cut.last_good_time, onset - 0.011);
  EXPECT_LE(cut.last_good_time, onset + 0.021);

  const test::Hdf5File f((dir / "cut.h5").string());
  ASSERT_TRUE(f.ok());
  const std::vector<double> t = f.doubles("/channels/t"), x = f.doubles("/channels/x"), v = f.doubles("/channels/v");
  ASSERT_EQ(t.size(), cut.kept);
  EXPECT_EQ(t.back(), cut.last_good_time);
  std::vector<hsize_t> dims;
  f.doubles("/bodies/mass/position", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{cut.kept, 3}));
  // every row kept before the onset is the oscillator's (x0 cos wt), and
  // none kept after it has left the oscillator's energy by more than 3x
  const double w = std::sqrt(k / m);
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t[r] < onset) EXPECT_NEAR(x[r], x0 * std::cos(w * t[r]), 1e-3) << "t = " << t[r];
    EXPECT_LT(0.5 * m * v[r] * v[r] + 0.5 * k * x[r] * x[r], 3 * 0.5 * k * x0 * x0) << "t = " << t[r];
  }
  // the CSV ends at the same row
  std::ifstream csv(dir / "cut.csv");
  std::string line, last;
  std::size_t lines = 0;
  while (std::getline(csv, line)) ++lines, last = line;
  EXPECT_EQ(lines, cut.kept + 1);
  EXPECT_EQ(std::stod(last.substr(0, last.find(','))), cut.last_good_time);
}

}  // namespace
