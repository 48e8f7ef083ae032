// The PathFollower's control law, apart from the plugin so that tests can
// drive it on a model vehicle.
//
// Lateral loop (Chrono's path steering controller idea): a sentinel point S
// at the look-ahead distance d ahead of the vehicle frame's origin along its
// heading (x_V projected on the horizontal plane), the closest point P of the
// path to S (horizontal distance), and the error
//   e = +|P - S| when P lies to the left of the heading, -|P - S| to the right,
// in m.  steering = PID(e), positive turns left, clamped to [-1, 1].  Past
// either end of the path, P is S's foot on the end's tangent line.
// Speed loop: u = PID(v_target - v_forward); throttle = clamp(u, 0, 1),
// braking = clamp(-u, 0, 1).
#pragma once

#include <utility>

#include "../common/bezier_path.h"
#include "../common/pid.h"
#include "motive/plugin_api/subsystem.h"

namespace motive::plugins::drivers {

struct PathFollowerParams {
  BezierPath path;                // world coordinates, m
  double look_ahead = 5;          // m
  double target_speed = 0;        // m/s
  PidGains steering;              // 1/m, 1/(m s), s/m
  PidGains speed;                 // s/m, 1/m, s^2/m
};

class PathFollowerControl {
 public:
  explicit PathFollowerControl(PathFollowerParams p) : params_(std::move(p)), tracker_(params_.path) {}
  PathFollowerControl(const PathFollowerControl&) = delete;
  PathFollowerControl& operator=(const PathFollowerControl&) = delete;

  // The commands at time t for a vehicle frame at X_WV moving forward at
  // `forward_speed` (m/s); advances the controllers' states.
  DriverInputs update(double t, const Eigen::Isometry3d& X_WV, double forward_speed);

  // What the last update saw, for output and tests.
  struct Report {
    Vec3 sentinel_W = Vec3::Zero();
    Vec3 target_W = Vec3::Zero();
    double lateral_error = 0;  // m, positive: the path is to the left
    double speed_error = 0;    // m/s
  };
  const Report& report() const { return report_; }
  const PathFollowerParams& params() const { return params_; }

  static constexpr int kNumStates = 9;
  void save_state(double* out) const;
  void restore_state(const double* in);

 private:
  Vec3 beyond_the_ends(const BezierPath::Closest& c, const Vec3& sentinel) const;

  PathFollowerParams params_;
  PathTracker tracker_;
  PidState steer_, speed_;
  Report report_;
};

}  // namespace motive::plugins::drivers
