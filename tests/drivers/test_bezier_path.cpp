// Bezier paths: evaluation and tangent against de Casteljau's construction
// done here independently; the closest point against brute-force sampling;
// the C2 interpolation of point-only files; Chrono's path files as they are
// and bad ones; the double lane change's geometry against the NATO AVTP
// 03-160 numbers (run 50 m, ramp 28.93 m, width 3.6105 m, lane 25 m).
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "drivers/common/bezier_path.h"

namespace motive::plugins::drivers {
namespace {

namespace fs = std::filesystem;

// de Casteljau: repeated linear interpolation of the four control points;
// the tangent is 3 (Q1 - Q0) with Q0, Q1 the second-to-last level.
std::pair<Vec3, Vec3> de_casteljau(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double t) {
  const auto lerp = [t](const Vec3& a, const Vec3& b) { return Vec3((1 - t) * a + t * b); };
  const Vec3 a = lerp(p0, p1), b = lerp(p1, p2), c = lerp(p2, p3);
  const Vec3 q0 = lerp(a, b), q1 = lerp(b, c);
  return {lerp(q0, q1), 3 * (q1 - q0)};
}

BezierPath random_path(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<Vec3> p, in, out;
  Vec3 base = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    base += Vec3(8 + u(rng) * 0.3, u(rng) * 0.5, u(rng) * 0.05);
    p.push_back(base);
    in.push_back(base + Vec3(u(rng), u(rng), 0) * 0.3);
    out.push_back(base + Vec3(u(rng), u(rng), 0) * 0.3);
  }
  return BezierPath(p, in, out);
}

TEST(BezierPath, PointAndTangentMatchDeCasteljau) {
  std::mt19937 rng(7);
  const BezierPath path = random_path(rng, 6);
  for (int i = 0; i < path.num_segments(); ++i)
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
      const auto [p, d] = de_casteljau(path.points()[i], path.out_cp()[i], path.in_cp()[i + 1], path.points()[i + 1], t);
      EXPECT_NEAR((path.eval(i, t) - p).norm(), 0, 1e-12);
      EXPECT_NEAR((path.tangent(i, t) - d).norm(), 0, 1e-11);
      // second derivative by central differences of the tangent
      const double h = 1e-5, tc = std::clamp(t, h, 1 - h);
      const Vec3 dd = (path.tangent(i, tc + h) - path.tangent(i, tc - h)) / (2 * h);
      EXPECT_NEAR((path.second_derivative(i, tc) - dd).norm(), 0, 1e-5);
    }
}

TEST(BezierPath, ClosestPointMatchesBruteForce) {
  std::mt19937 rng(11);
  const BezierPath path = random_path(rng, 5);
  std::uniform_real_distribution<double> ux(-2, 42), uy(-6, 6);
  for (int k = 0; k < 40; ++k) {
    const Vec3 q(ux(rng), uy(rng), 3);  // z plays no part
    double brute = INFINITY;
    for (int i = 0; i < path.num_segments(); ++i)
      for (int j = 0; j <= 20000; ++j) {
        const Vec3 d = path.eval(i, j / 20000.0) - q;
        brute = std::min(brute, std::hypot(d.x(), d.y()));
      }
    const BezierPath::Closest c = path.closest(q);
    EXPECT_LE(c.distance, brute + 1e-12);
    EXPECT_NEAR(c.distance, brute, 1e-6);
    const Vec3 d = c.point - q;
    EXPECT_NEAR(std::hypot(d.x(), d.y()), c.distance, 1e-12);
  }
}

TEST(BezierPath, TrackerStaysOnItsStretch) {
  // a hairpin: the return leg passes 2 m from the outgoing one
  const BezierPath path = BezierPath::interpolating({Vec3(0, 0, 0), Vec3(20, 0, 0), Vec3(30, 1, 0), Vec3(20, 2, 0),
                                                     Vec3(0, 2, 0)});
  PathTracker tracker(path);
  EXPECT_EQ(tracker.closest(Vec3(1, 0.2, 0)).segment, 0);
  // walking along the first leg close to the second, the tracker keeps to the first
  for (double x = 2; x < 15; x += 1) EXPECT_EQ(tracker.closest(Vec3(x, 1.2, 0)).segment, 0) << x;
  // the global search would take the nearer return leg
  EXPECT_EQ(path.closest(Vec3(14, 1.2, 0)).segment, 3);
}

TEST(BezierPath, InterpolationIsC2WithNaturalEnds) {
  const std::vector<Vec3> k = {Vec3(0, 0, 0), Vec3(10, 2, 0), Vec3(18, -3, 0.1), Vec3(30, 0, 0), Vec3(41, 5, 0)};
  const BezierPath p = BezierPath::interpolating(k);
  ASSERT_EQ(p.num_segments(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((p.eval(i, 0) - k[i]).norm(), 0, 1e-12);
    EXPECT_NEAR((p.eval(i, 1) - k[i + 1]).norm(), 0, 1e-12);
  }
  for (int i = 1; i < 4; ++i) {
    EXPECT_NEAR((p.tangent(i - 1, 1) - p.tangent(i, 0)).norm(), 0, 1e-10);
    EXPECT_NEAR((p.second_derivative(i - 1, 1) - p.second_derivative(i, 0)).norm(), 0, 1e-10);
  }
  EXPECT_NEAR(p.second_derivative(0, 0).norm(), 0, 1e-10);
  EXPECT_NEAR(p.second_derivative(3, 1).norm(), 0, 1e-10);
  // two points: the straight line, evenly parametrized
  const BezierPath line = BezierPath::interpolating({Vec3(0, 0, 0), Vec3(9, 3, 0)});
  EXPECT_NEAR((line.eval(0, 1.0 / 3) - Vec3(3, 1, 0)).norm(), 0, 1e-12);
}

TEST(DoubleLaneChange, GeometryMatchesTheSpecNumbers) {
  DoubleLaneChange d;  // defaults: the NATO AVTP 03-160 numbers
  d.start = Vec3(-125, 0, 0.1);
  const BezierPath p = double_lane_change(d);
  ASSERT_EQ(p.num_points(), 6);
  const auto& k = p.points();
  EXPECT_DOUBLE_EQ(k[1].x() - k[0].x(), 50);      // run-in
  EXPECT_DOUBLE_EQ(k[2].x() - k[1].x(), 28.93);   // ramp
  EXPECT_DOUBLE_EQ(k[3].x() - k[2].x(), 25);      // lane
  EXPECT_DOUBLE_EQ(k[4].x() - k[3].x(), 28.93);   // ramp back
  EXPECT_DOUBLE_EQ(k[5].x() - k[4].x(), 50);      // run-out (default: the run-in)
  // lateral offset in the lane = width, to the left; back on the line after
  for (double t : {0.0, 0.4, 1.0}) {
    EXPECT_NEAR(p.eval(2, t).y(), 3.6105, 1e-12);
    EXPECT_NEAR(p.eval(0, t).y(), 0, 1e-12);
    EXPECT_NEAR(p.eval(4, t).y(), 0, 1e-12);
    EXPECT_NEAR(p.eval(2, t).z(), 0.1, 1e-12);
  }
  // along a ramp, x is linear in t and y the smoothstep width (3 s^2 - 2 s^3)
  for (double s : {0.1, 0.25, 0.5, 0.9}) {
    const Vec3 q = p.eval(1, s);
    EXPECT_NEAR(q.x(), k[1].x() + s * 28.93, 1e-12);
    EXPECT_NEAR(q.y(), 3.6105 * (3 * s * s - 2 * s * s * s), 1e-12);
    EXPECT_NEAR(p.eval(3, s).y(), 3.6105 * (1 - (3 * s * s - 2 * s * s * s)), 1e-12);
  }
  // horizontal tangent at both ends of each ramp
  for (int i : {1, 3})
    for (double t : {0.0, 1.0}) EXPECT_NEAR(p.tangent(i, t).y(), 0, 1e-12);
  // right: mirrored
  d.left = false;
  EXPECT_NEAR(double_lane_change(d).eval(2, 0.5).y(), -3.6105, 1e-12);
}

class PathFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(motive_test::chrono_data_dir())) GTEST_SKIP() << "no Chrono vehicle data at " << motive_test::chrono_data_dir().string();
  }
  static std::string corpus(const std::string& name) { return motive_test::chrono_data_dir().string() + "/" + name; }
};

TEST_F(PathFiles, ChronoPathFilesAsTheyAre) {
  const BezierPath nato = read_path_file(corpus("paths/NATO_double_lane_change.txt"), "NATO");
  ASSERT_EQ(nato.num_points(), 6);
  EXPECT_NEAR((nato.points()[2] - Vec3(3.93, -121.3895, 0.1)).norm(), 0, 1e-12);
  EXPECT_NEAR((nato.in_cp()[2] - Vec3(-6.07, -121.3895, 0.1)).norm(), 0, 1e-12);
  EXPECT_NEAR((nato.out_cp()[2] - Vec3(13.93, -121.3895, 0.1)).norm(), 0, 1e-12);
  // the NATO file's lane change: 3.6105 m over 28.93 m, as the generator's
  EXPECT_NEAR(nato.points()[2].x() - nato.points()[1].x(), 28.93, 1e-12);
  EXPECT_NEAR(nato.points()[2].y() - nato.points()[1].y(), 3.6105, 1e-12);
  const BezierPath straight = read_path_file(corpus("paths/straight.txt"), "straight");  // 3 columns
  ASSERT_EQ(straight.num_points(), 2);
  EXPECT_NEAR(straight.eval(0, 0.5).y(), -125, 1e-12);
  int n = 0;
  for (const auto& e : fs::directory_iterator(corpus("paths"))) {
    if (e.path().extension() != ".txt") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_GE(read_path_file(e.path().string(), e.path().filename().string()).num_points(), 2);
    ++n;
  }
  EXPECT_EQ(n, 8);
}

TEST(PathFilesBad, RefusedNamingFileAndLine) {
  const fs::path dir = fs::path(test_support::process_temp_dir()) / "motive_paths";
  fs::create_directories(dir);
  const auto message = [&](const std::string& text) {
    std::ofstream(dir / "p.txt") << text;
    try {
      read_path_file((dir / "p.txt").string(), "p.txt");
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("2 9\n0 0 0 0 0 0 1 0 0\n10 0 0 9 0 0\n"), "p.txt:3: expected 9 numbers, got 6");
  EXPECT_EQ(message("3 3\n0 0 0\n10 0 0\n"), "p.txt:3: the header announces 3 points, the file has 2");
  // a count beyond any size (once cast to size_t unchecked: undefined behaviour)
  EXPECT_EQ(message("1e300 3\n0 0 0\n10 0 0\n"), "p.txt:3: the header announces 1e+300 points, the file has 2");
  EXPECT_EQ(message("2 3\n0 0 0\n10 zero 0\n"), "p.txt:3: expected a number, got \"zero\"");
  EXPECT_NE(message("2 4\n0 0 0 0\n1 1 1 1\n").find("p.txt:1: expected a header"), std::string::npos);
  EXPECT_NE(message("").find("p.txt:0: empty path file"), std::string::npos);
  EXPECT_NE(message("2 3\n").find("p.txt"), std::string::npos);
}

}  // namespace
}  // namespace motive::plugins::drivers
