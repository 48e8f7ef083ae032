// The symmetric M113 (configs/vehicles/m113/M113_Vehicle_SinglePin_Symmetric,
// the right track the left one mirrored) driving at full throttle from rest
// on flat rigid ground, in fast mode (one linearized iteration a step of
// 0.5 ms; no braked start: in fast mode the braked sprockets slip for
// a second as the wrapped chain snaps taut, docs/plugins.md).
//   - straight, zero steering, 10 s: the chassis stays within 0.1 m of its
//     start line (a mirror-symmetric vehicle has no reason to turn: what
//     drift there is, is rounding amplified by the pins' engagement, 0.029 m
//     from this start at the origin, 0.138 m from the scenarios' x = -100 m,
//     bench/m113_checks.sh straight), the
//     speed rises (its settling is printed: it still rises at 10 s), and
//     the engaged gears never repeat a gear of an earlier shift (no hunting);
//   - steering 0.5 from 3 s: it turns left (positive yaw rate, ISO 8855) on
//     a circle fitted to the chassis path over 6-10 s, whose radius is at
//     least the skid-steer kinematic radius R = B/2 (w_o + w_i)/(w_o - w_i)
//     from the mean sprocket speeds over the same time and the track centre
//     distance B = 2 x 1.0795 m (the vehicle file's offsets): track slip
//     only makes the real radius larger (Wong, "Theory of Ground Vehicles",
//     4th ed., sec. 7.3, kinematics of skid steering).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cstdio>

#include "tracks/tracked_run_util.h"

namespace motive {
namespace {

using m113::M113;

constexpr const char* kSymmetric = "vehicles/m113/M113_Vehicle_SinglePin_Symmetric.yaml";

struct Sample {
  double t, x, y, yaw_rate, speed, gear;
  double sprocket[2];  // rad/s, each side's mean over the 0.1 s before the sample (every step)
};

// Full throttle from rest for `seconds`, steering `steering` from 3 s;
// one sample every 0.1 s.
std::vector<Sample> drive(double steering, double seconds) {
  std::vector<Sample> out;
  M113 m;
  EXPECT_TRUE(m.load("drive" + std::to_string(steering), kSymmetric)) << m.d.to_string();
  m.settings.integrator.fast_mode = true;
  m.build();
  const long every = std::lround(0.1 / m.settings.step);
  long i = 0;
  double turned[2] = {0, 0};
  while (m.a.system.time() < seconds - 1e-9) {
    DriverInputs in;
    in.throttle = 1;
    in.steering = m.a.system.time() >= 3 ? steering : 0.0;
    m.step(in);
    if (::testing::Test::HasFatalFailure()) return out;
    // the sprocket speeds swing by +-1 rad/s as the pins climb the teeth: a
    // sample every 0.1 s would not resolve a 0.1 rad/s difference
    for (int side = 0; side < 2; ++side) turned[side] += m.track(side)->report().sprocket_speed;
    if (++i % every) continue;
    const BodyKinematics& c = m.a.system.body(m.a.chassis);
    Sample s{m.a.system.time(), c.p_W.x(), c.p_W.y(), c.w_W().z(), c.v_W.dot(c.R_WB.col(0)),
             static_cast<double>(static_cast<TransmissionSubsystem*>(m.a.transmission.get())->current_gear()),
             {turned[0] / every, turned[1] / every}};
    turned[0] = turned[1] = 0;
    out.push_back(s);
  }
  return out;
}

TEST(TrackedVehicleDrive, SymmetricStraightLineStaysOnItsLine) {
  const std::vector<Sample> d = drive(0.0, 10.0);
  if (HasFatalFailure()) return;
  ASSERT_GE(d.size(), 99u);
  double worst = 0;
  for (const Sample& s : d) worst = std::max(worst, std::abs(s.y - d.front().y));
  EXPECT_LT(worst, 0.1);
  // the speed rises, then settles
  const auto at = [&](double t) { return d[static_cast<std::size_t>(std::lround(t / 0.1)) - 1].speed; };
  EXPECT_GT(at(4), at(1) + 0.5);
  EXPECT_GT(at(10), at(4));
  // reported, not checked: the "settles" (in first gear at full
  // throttle the speed still rises at 10 s, about 0.3 m/s^2)
  // no hunting: each shift engages a gear not engaged before
  std::vector<double> engaged{d.front().gear};
  for (const Sample& s : d)
    if (s.gear != engaged.back()) {
      EXPECT_EQ(std::count(engaged.begin(), engaged.end(), s.gear), 0) << "gear " << s.gear << " again at " << s.t;
      engaged.push_back(s.gear);
    }
  std::printf("largest lateral offset %.4f m; speed %.2f m/s at 8 s, %.2f m/s at 10 s; %zu gear(s) engaged, last %g\n",
              worst, at(8), at(10), engaged.size(), engaged.back());
}

TEST(TrackedVehicleDrive, SymmetricHalfLeftSteeringTurnsOnACircle) {
  const std::vector<Sample> d = drive(0.5, 10.0);
  if (HasFatalFailure()) return;
  // algebraic circle fit (Kasa 1976): x^2 + y^2 + D x + E y + F = 0
  Eigen::MatrixXd A(0, 3);
  Eigen::VectorXd b(0);
  double yaw_rate = 0, w[2] = {0, 0}, speed = 0;
  int n = 0;
  for (const Sample& s : d) {
    if (s.t < 6 - 1e-9) continue;
    A.conservativeResize(n + 1, 3);
    b.conservativeResize(n + 1);
    A.row(n) << s.x, s.y, 1;
    b[n] = -(s.x * s.x + s.y * s.y);
    yaw_rate += s.yaw_rate, w[0] += s.sprocket[0], w[1] += s.sprocket[1], speed += s.speed;
    ++n;
  }
  ASSERT_GT(n, 30);
  yaw_rate /= n, w[0] /= n, w[1] /= n, speed /= n;
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  const double radius = std::sqrt(0.25 * (c[0] * c[0] + c[1] * c[1]) - c[2]);
  const double B = 2 * 1.0795;
  const double w_outer = w[1], w_inner = w[0];  // a left turn: the right track outside
  const double kinematic = 0.5 * B * (w_outer + w_inner) / (w_outer - w_inner);
  std::printf("yaw rate %.4f rad/s at %.2f m/s; fitted radius %.1f m (v / yaw rate %.1f m); sprockets %.3f (inner) "
              "%.3f (outer) rad/s, kinematic radius %.1f m\n",
              yaw_rate, speed, radius, speed / yaw_rate, w_inner, w_outer, kinematic);
  EXPECT_GT(yaw_rate, 0.005);
  EXPECT_GT(w_outer, w_inner);
  EXPECT_GE(radius, kinematic);
  // the fitted circle and the steady-turn relation R = v / r agree
  EXPECT_NEAR(radius, speed / yaw_rate, 0.1 * radius);
}

}  // namespace
}  // namespace motive
