#include "path_follower_control.h"

#include <algorithm>
#include <cmath>

namespace motive::plugins::drivers {

// Past either end of an open path the target is the sentinel's foot on the
// end's tangent line, extended, so that the error stays continuous there
// and the vehicle drives on along the path's last direction.  (With the end
// point itself as the target, the error's sign flips as the sentinel passes
// it and grows with the distance beyond: on the double lane change's path
// the steering jumped from 0.54 to -0.74 in 0.02 s and the run diverged.
// Chrono's path follower at the end of its path steers to full lock.)
Vec3 PathFollowerControl::beyond_the_ends(const BezierPath::Closest& c, const Vec3& sentinel) const {
  const BezierPath& path = params_.path;
  const bool at_start = c.segment == 0 && c.t <= 0;
  const bool at_end = c.segment == path.num_segments() - 1 && c.t >= 1;
  if (!at_start && !at_end) return c.point;
  Vec3 tangent = path.tangent(c.segment, c.t);
  tangent.z() = 0;
  if (tangent.norm() < 1e-12) return c.point;
  tangent.normalize();
  Vec3 offset = sentinel - c.point;
  offset.z() = 0;
  const double along = offset.dot(tangent);
  // only outward: before the start (along < 0) or after the end (along > 0)
  if ((at_end && along <= 0) || (at_start && along >= 0)) return c.point;
  return c.point + along * tangent;
}

DriverInputs PathFollowerControl::update(double t, const Eigen::Isometry3d& X_WV, double forward_speed) {
  // the heading on the ground plane; a vehicle pointing straight up or down
  // has none, and keeps its last one's meaning through x_V's own direction
  Vec3 heading = X_WV.rotation().col(0);
  heading.z() = 0;
  if (heading.norm() < 1e-9) heading = Vec3::UnitX();
  heading.normalize();
  const Vec3 origin = X_WV.translation();
  const Vec3 sentinel = origin + params_.look_ahead * heading;
  BezierPath::Closest c = tracker_.closest(sentinel);
  c.point = beyond_the_ends(c, sentinel);
  Vec3 to_path = c.point - sentinel;
  to_path.z() = 0;
  const double side = heading.cross(to_path).z() >= 0 ? 1 : -1;
  const double e = side * to_path.norm();

  report_.sentinel_W = sentinel;
  report_.target_W = c.point;
  report_.lateral_error = e;
  report_.speed_error = params_.target_speed - forward_speed;

  DriverInputs u;
  u.steering = std::clamp(pid_update(params_.steering, steer_, t, e), -1.0, 1.0);
  const double s = pid_update(params_.speed, speed_, t, report_.speed_error);
  u.throttle = std::clamp(s, 0.0, 1.0);
  u.braking = std::clamp(-s, 0.0, 1.0);
  return u;
}

void PathFollowerControl::save_state(double* out) const {
  int i = 0;
  for (const PidState* s : {&steer_, &speed_}) {
    out[i++] = s->integral;
    out[i++] = s->last_error;
    out[i++] = s->last_time;
    out[i++] = s->started ? 1 : 0;
  }
  out[i] = tracker_.segment();
}

void PathFollowerControl::restore_state(const double* in) {
  int i = 0;
  for (PidState* s : {&steer_, &speed_}) {
    s->integral = in[i++];
    s->last_error = in[i++];
    s->last_time = in[i++];
    s->started = in[i++] != 0;
  }
  tracker_.set_segment(static_cast<int>(in[i]));
}

}  // namespace motive::plugins::drivers
