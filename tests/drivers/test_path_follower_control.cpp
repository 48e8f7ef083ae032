// The PathFollower's control law on model vehicles written here:
//   - the PID alone (proportional, integral, derivative, first update);
//   - a kinematic bicycle (rear-axle reference point, wheelbase 3.3 m,
//     steering 1 = 0.5 rad at the front wheel; Rajamani, Vehicle Dynamics
//     and Control, 2nd ed., sec. 2.2): offset by 1 m from a straight path it
//     steers back toward it (right when left of it) and converges; on a
//     circle of radius R it settles at the steering whose kinematic radius
//     L / tan(delta) is R, with the turn's sign;
//   - a first-order speed model dv/dt = 4 throttle - 8 braking - 0.05 v: the
//     speed PID reaches the target, braking when too fast; outputs stay in
//     their ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drivers/path_follower/path_follower_control.h"

namespace motive::plugins::drivers {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Pid, ProportionalIntegralDerivative) {
  PidState s;
  const PidGains g{2, 0.5, 0.1};
  EXPECT_DOUBLE_EQ(pid_update(g, s, 0, 1), 2);  // first update: no history
  EXPECT_DOUBLE_EQ(pid_update(g, s, 0.5, 1), 2 + 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(pid_update(g, s, 0.5, 1), 2 + 0.5 * 0.5);  // same time again: unchanged
  // error ramps by 1 per s: derivative 1
  EXPECT_NEAR(pid_update(g, s, 1.0, 1.5), 2 * 1.5 + 0.5 * (0.5 + 0.75) + 0.1 * 1, 1e-12);
}

struct Bicycle {
  static constexpr double kWheelbase = 3.3, kMaxSteer = 0.5;
  double x = 0, y = 0, yaw = 0, v = 10;
  Eigen::Isometry3d X_WV() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    X.translation() = Vec3(x, y, 0.5);
    return X;
  }
  void step(double steering, double h) {
    const double delta = steering * kMaxSteer;
    x += h * v * std::cos(yaw);
    y += h * v * std::sin(yaw);
    yaw += h * v * std::tan(delta) / kWheelbase;
  }
};

PathFollowerParams params(BezierPath path, double kp) {
  PathFollowerParams p;
  p.path = std::move(path);
  p.look_ahead = 5;
  p.target_speed = 10;
  p.steering = {kp, 0, 0};
  p.speed = {0.4, 0, 0};
  return p;
}

// 23 of the 24 arcs of a circle of radius r around c, exact cubic arcs
// (handles 4/3 tan(a/4) r), counterclockwise when ccw, starting one arc
// before the angle a0: no stretch of it is there twice.
BezierPath circle(const Vec3& c, double r, double a0, bool ccw) {
  const int n = 24;
  const double da = (ccw ? 1 : -1) * 2 * kPi / n, k = 4.0 / 3 * std::tan(std::abs(da) / 4) * r;
  a0 -= da;
  std::vector<Vec3> p, in, out;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + i * da;
    const Vec3 radial(std::cos(a), std::sin(a), 0);
    const Vec3 tangent = (ccw ? 1 : -1) * Vec3(-std::sin(a), std::cos(a), 0);
    const Vec3 q = c + r * radial;
    p.push_back(q);
    in.push_back(q - k * tangent);
    out.push_back(q + k * tangent);
  }
  return BezierPath(p, in, out);
}

TEST(PathFollowerControl, BackToAStraightLineFromEitherSide) {
  for (double y0 : {1.0, -1.0}) {
    SCOPED_TRACE(y0);
    PathFollowerControl c(params(BezierPath::interpolating({Vec3(-50, 0, 0), Vec3(2000, 0, 0)}), 0.8));
    Bicycle b;
    b.y = y0;
    const double h = 0.01;
    double first = 0;
    for (int i = 0; i <= 3000; ++i) {
      const DriverInputs u = c.update(i * h, b.X_WV(), b.v);
      if (i == 0) first = u.steering;
      EXPECT_LE(std::abs(u.steering), 1);
      b.step(u.steering, h);
    }
    // left of the line (y > 0): turn right, negative steering; and the mirror
    EXPECT_LT(first * y0, 0);
    EXPECT_NEAR(first, -0.8 * y0, 1e-9);  // heading along the line: error = -y
    EXPECT_LT(std::abs(b.y), 1e-3);
    EXPECT_LT(std::abs(b.yaw), 1e-4);
  }
}

TEST(PathFollowerControl, CircleSettlesAtTheKinematicSteering) {
  const double R = 40;
  for (bool ccw : {true, false}) {
    SCOPED_TRACE(ccw ? "counterclockwise" : "clockwise");
    // start on the circle at its lowest (ccw) / highest (cw) point, heading +x
    const Vec3 centre(0, ccw ? R : -R, 0);
    PathFollowerControl c(params(circle(centre, R, ccw ? -kPi / 2 : kPi / 2, ccw), 2.0));
    Bicycle b;
    b.v = 8;
    const double h = 0.005;
    double last = 0, lo = INFINITY, hi = -INFINITY;
    const int n = static_cast<int>(25 / h);  // 200 m: 0.8 of the circle
    for (int i = 0; i <= n; ++i) {
      last = c.update(i * h, b.X_WV(), b.v).steering;
      if (i > n - static_cast<int>(5 / h)) lo = std::min(lo, last), hi = std::max(hi, last);
      b.step(last, h);
    }
    EXPECT_GT(ccw ? last : -last, 0);  // left turn positive, right turn negative
    EXPECT_LT(hi - lo, 1e-4);          // steady
    const double radius = Bicycle::kWheelbase / std::tan(std::abs(last) * Bicycle::kMaxSteer);
    EXPECT_NEAR(radius, R, 0.02 * R);
    EXPECT_NEAR((Vec3(b.x, b.y, 0) - centre).norm(), R, 0.02 * R);
    // pure P needs an error to hold a steering: the sentinel's error
    EXPECT_NEAR(c.report().lateral_error, last / 2.0, 1e-9);
  }
}

TEST(PathFollowerControl, SpeedPidReachesTheTargetOnAFirstOrderModel) {
  for (double v0 : {0.0, 20.0}) {
    SCOPED_TRACE(v0);
    PathFollowerParams p = params(BezierPath::interpolating({Vec3(0, 0, 0), Vec3(10000, 0, 0)}), 0.5);
    p.target_speed = 12;
    p.speed = {0.4, 0.1, 0};
    PathFollowerControl c(std::move(p));
    double v = v0;
    const double h = 0.01;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    for (int i = 0; i <= 6000; ++i) {
      const DriverInputs u = c.update(i * h, X, v);
      if (i == 0) {
        EXPECT_EQ(v0 < 12 ? u.throttle : u.braking, 1.0);  // clamped
        EXPECT_EQ(v0 < 12 ? u.braking : u.throttle, 0.0);
      }
      EXPECT_GE(u.throttle, 0);
      EXPECT_LE(u.throttle, 1);
      EXPECT_GE(u.braking, 0);
      EXPECT_LE(u.braking, 1);
      EXPECT_EQ(u.throttle * u.braking, 0);
      v += h * (4 * u.throttle - 8 * u.braking - 0.05 * v);
      X.translation().x() += h * v;
    }
    EXPECT_NEAR(v, 12, 0.02);
  }
}

TEST(PathFollowerControl, StateRoundTripGivesTheSameCommands) {
  PathFollowerParams p = params(double_lane_change({}), 0.8);
  p.steering = {0.8, 0.2, 0.05};
  p.speed = {0.4, 0.1, 0.02};
  PathFollowerControl a{PathFollowerParams(p)};
  Bicycle b;
  b.y = 0.5;
  const double h = 0.01;
  for (int i = 0; i < 500; ++i) b.step(a.update(i * h, b.X_WV(), b.v).steering, h);
  double state[PathFollowerControl::kNumStates];
  a.save_state(state);
  PathFollowerControl copy{PathFollowerParams(p)};
  copy.restore_state(state);
  for (int i = 500; i < 700; ++i) {
    const DriverInputs ua = a.update(i * h, b.X_WV(), b.v), ub = copy.update(i * h, b.X_WV(), b.v);
    ASSERT_EQ(ua.steering, ub.steering) << i;
    ASSERT_EQ(ua.throttle, ub.throttle) << i;
    b.step(ua.steering, h);
  }
}


// Past the end of an open path the follower keeps to the end's tangent line
// (issue 17): a path that ends heading 30 deg left of +x, and a vehicle that
// drives 60 m beyond its end.  Reference: the extended tangent line itself
// (the vehicle settles on it, heading along it), and a steering that never
// jumps (with the end point as the target it flipped from +0.54 to -0.74
// within 0.02 s on the lane change's path).
TEST(PathFollowerControl, PastTheEndItFollowsTheLastTangent) {
  const double a = 30 * kPi / 180;
  const Vec3 end(60 + 20 * std::cos(a), 20 * std::sin(a), 0), dir(std::cos(a), std::sin(a), 0);
  // a straight run, then a quarter of a gentle turn onto the 30 deg line
  const BezierPath path({Vec3(-20, 0, 0), Vec3(40, 0, 0), end}, {Vec3(-25, 0, 0), Vec3(30, 0, 0), end - 10 * dir},
                        {Vec3(-15, 0, 0), Vec3(50, 0, 0), end + 10 * dir});
  PathFollowerControl c(params(path, 0.3));
  Bicycle b;
  const double h = 0.01;
  double last = 0, largest_change = 0;
  for (int i = 0; i <= 1500; ++i) {  // 15 s at 10 m/s: 150 m, some 60 m past the end
    const DriverInputs u = c.update(i * h, b.X_WV(), b.v);
    if (i > 0) largest_change = std::max(largest_change, std::abs(u.steering - last));
    last = u.steering;
    b.step(u.steering, h);
  }
  const Vec3 p(b.x, b.y, 0);
  ASSERT_GT((p - end).dot(dir), 40.0);  // well past the end
  const double off_line = dir.cross(p - end).z();
  EXPECT_LT(std::abs(off_line), 0.05);
  EXPECT_LT(std::abs(b.yaw - a), 0.01);
  EXPECT_LT(largest_change, 0.02);  // no jump from one 10 ms update to the next
}

// Before the start of a path the target is on the first tangent line too.
TEST(PathFollowerControl, BeforeTheStartTheTargetIsOnTheFirstTangentLine) {
  PathFollowerControl c(params(BezierPath::interpolating({Vec3(0, 0, 0), Vec3(100, 0, 0)}), 0.8));
  Bicycle b;
  b.x = -30;  // sentinel 25 m before the start, 1 m to the left of the line
  b.y = 1;
  c.update(0, b.X_WV(), b.v);
  EXPECT_NEAR(c.report().target_W.x(), -25, 1e-9);
  EXPECT_NEAR(c.report().target_W.y(), 0, 1e-9);
  EXPECT_NEAR(c.report().lateral_error, -1, 1e-9);
}

}  // namespace
}  // namespace motive::plugins::drivers
