// Helpers for the independent-suspension tests (MacPhersonStrut,
// SemiTrailingArm, MultiLink, ...), on top of wishbone_test_util.h's rig:
//   - RigidPose: an independent solution of an upright's pose from its
//     hardpoints.  The test states the mechanism as residuals of the
//     upright's displacement from design (a rotation vector r about a
//     reference point and a translation t); Newton with a numerical
//     Jacobian finds the pose.  It knows nothing of the plugin.
//   - corpus checks every template shares: the file validates without a
//     warning, builds on the rig with the joint equations satisfied to 1e-9
//     at assembly, steps 1 s with gravity over a moving wheel travel, and
//     the right wheel's camber and toe equal the left's over the travel.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "wishbone_test_util.h"

namespace motive::test {

// A rigid displacement of the upright from its design pose: p -> o + t +
// R (p - o), R = exp(r), o the reference point.
struct Displacement {
  Vec3 o = Vec3::Zero(), r = Vec3::Zero(), t = Vec3::Zero();
  Mat3 R() const {
    const double a = r.norm();
    return a > 0 ? Mat3(Eigen::AngleAxisd(a, r / a)) : Mat3::Identity();
  }
  Vec3 point(const Vec3& p0) const { return o + t + R() * (p0 - o); }
  Vec3 vector(const Vec3& v0) const { return R() * v0; }
};

// Newton over the 6 pose coordinates for the residual function (6
// equations), from the design pose; fails the test unless it converges.
inline Displacement solve_pose(const Vec3& o, const std::function<Eigen::Matrix<double, 6, 1>(const Displacement&)>& f,
                               const std::string& what) {
  using V6 = Eigen::Matrix<double, 6, 1>;
  const auto at = [&](const V6& x) {
    Displacement d;
    d.o = o, d.r = x.head<3>(), d.t = x.tail<3>();
    return d;
  };
  V6 x = V6::Zero();
  for (int it = 0; it < 60; ++it) {
    const V6 r = f(at(x));
    if (r.norm() < 1e-14) break;
    Eigen::Matrix<double, 6, 6> J;
    for (int j = 0; j < 6; ++j) {
      V6 dx = V6::Zero();
      dx[j] = 1e-7;
      J.col(j) = (f(at(x + dx)) - f(at(x - dx))) / 2e-7;
    }
    x -= J.fullPivLu().solve(r);
  }
  EXPECT_LT(f(at(x)).norm(), 1e-11) << "reference pose did not converge: " << what;
  return at(x);
}

// Residuals of a point held on a circle about the axis a -> b (a link
// pivoting on the chassis): its distance from the axis and its coordinate
// along it, as at design.
inline Eigen::Vector2d on_arc(const Vec3& p, const Vec3& p0, const Vec3& a, const Vec3& b) {
  return {distance_to_line(p, a, b) - distance_to_line(p0, a, b), along_line(p, a, b) - along_line(p0, a, b)};
}

// A design spin axis of a left wheel with camber c and toe t (deg): y turned
// by -c about x, then by -t about z.
inline Vec3 design_spin_axis(double camber_deg, double toe_deg) {
  const double c = camber_deg * 3.14159265358979323846 / 180, t = toe_deg * 3.14159265358979323846 / 180;
  return {std::sin(t) * std::cos(c), std::cos(t) * std::cos(c), -std::sin(c)};
}

// The right wheel's spin axis seen as a left one: mirrored and reversed
// (both spindles' y axes point left, Chrono's convention).
inline Vec3 as_left(const Vec3& right_axis) { return -Vec3(right_axis.x(), -right_axis.y(), right_axis.z()); }

// The file validates with no diagnostic at all (no unknown key), builds on
// the rig with the joint equations satisfied to 1e-9 at assembly, and steps
// 1 s with gravity while the wheel centres move +-3 cm at 2 Hz, the joints
// holding.  Returns the build summary.
inline BuildSummary check_builds_and_steps(const LoadedConfig& config) {
  Diagnostics d;
  EXPECT_TRUE(registry().validate(config.node(), {}, d)) << d.to_string();
  EXPECT_TRUE(d.empty()) << d.to_string();
  Rig rig;
  rig.build(config, TimeFunction::sine(0.03, 2));
  if (::testing::Test::HasFatalFailure()) return {};
  EXPECT_LT(rig.system.position_violation(), 1e-9);
  rig.system.set_gravity(Vec3(0, 0, -9.81));
  for (int i = 0; i < 400; ++i) rig.system.step(kRigStep);
  EXPECT_NEAR(rig.system.time(), 1.0, 1e-9);
  EXPECT_LT(rig.system.position_violation(), 1e-8);
  for (Side s : {Side::Left, Side::Right}) EXPECT_LT(rig.spindle(s).v_W.norm(), 10.0);
  return rig.subsystem->built();
}

// Both wheels through the staircase: the right wheel's camber and toe equal
// the left's to 1e-6 rad at every level, and every right body mirrors its
// left twin (check_mirror_symmetry).
inline void check_left_right_agree(const LoadedConfig& config) {
  Rig rig;
  rig.build(config, staircase());
  if (::testing::Test::HasFatalFailure()) return;
  run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const Vec3 left = rig.spindle(Side::Left).R_WB.col(1);
    const Vec3 right = as_left(rig.spindle(Side::Right).R_WB.col(1));
    EXPECT_NEAR(camber_left(right), camber_left(left), 1e-6);
    EXPECT_NEAR(toe_left(right), toe_left(left), 1e-6);
  });
  check_mirror_symmetry(config);
}

// The registry's message for an inline config that must be refused.
inline std::string refusal(const std::string& file, const std::string& text) {
  TempFolder dir;
  dir.write(file, text);
  const LoadedConfig config(dir.path(), file);
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.has_errors());
  return d.to_string();
}

// `text` with the first occurrence of `from` replaced by `to` (the test's
// way of breaking one key of an inline file).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace motive::test
