// The track test rig's mechanism (the idea of Chrono::Vehicle's
// ChTrackTestRig, release 9/10): one track assembly built through the
// registry on a chassis body locked to the ground (the chassis frame, and
// the assembly's frame R, at the world frame W), gravity on, and under each
// road wheel a post: a body moved vertically by a prescribed displacement
// (the kernel's linear actuator from the ground) carrying a box whose top
// face touches the bottom of the shoes under that wheel at zero
// displacement.  The post's box collides with the shoes' ground-contact
// shapes only (subsystem.h's contact filters), so the track rests on the
// posts as on the ground.  The sprocket is held by the assembly's brake
// (full braking), or turned at a prescribed speed or driven by a torque on
// its axle shaft (the driveline's port, TrackAssemblySubsystem::
// sprocket_axle).
//
// What the rig reads of the assembly it did not build itself it finds by
// the kernel names the segmented track assemblies give their parts
// (plugins/tracks/common/track_common.cpp): station k's arm is the body
// "<suspension> [<assembly> station k]_arm", its torsion spring
// "<suspension> [...]_spring", its damper "..._shock"; the road wheel on it
// "<wheel> [<arm body>]_wheel"; the idler's carrier "<idler> [<assembly>]_carrier"
// and its tensioner "..._tensioner".  A station or idler the rig cannot find
// is an error naming it.
#pragma once

#include "smooth_move.h"
#include "track_rig_config.h"

#include <memory>
#include <optional>
#include <vector>

namespace motive::cli::track_rig {

using Move = SmoothMove;  // smooth_move.h

// One road-wheel station at a sample.
struct StationSample {
  double post_displacement = 0;  // m, the post's prescribed displacement, positive up
  double post_force = 0;         // N, the shoes' push down on the post (the post's push up)
  double post_drag = 0;          // N, the shoes' force on the post along +x (friction of a moving track)
  int shoes_on_post = 0;         // shoes touching the post
  double wheel_travel = 0;       // m, the road wheel centre's height change from assembly (chassis fixed)
  double wheel_x = 0;            // m, its longitudinal change from assembly
  double arm_angle = 0;          // rad, the arm's turn from assembly, positive lifting the wheel
  double spring_torque = 0;      // N m, the torsion spring's (and its damping's) torque on the arm about +y
  double damper_force = kNaN;    // N, positive pushing its ends apart; NaN without a shock
};

struct RigSample {
  double time = 0;
  std::vector<StationSample> stations;
  double idler_tension = 0;      // N, the tensioner's force, positive pushing the carrier out
  double idler_travel = 0;       // m, the carrier's slide from assembly along +x_R (towards the chassis point)
  double tensioner_length = 0;   // m, between its attachment points
  double sprocket_speed = 0;     // rad/s, relative to the chassis, positive driving forward
  double sprocket_torque = 0;    // N m, on the sprocket from the shoes, reversed (the assembly's report)
  double chassis_support = 0;    // N, the lock's vertical force holding the chassis up
  double post_total = 0;         // N, the posts' forces summed
  double kinetic_energy = 0;     // J, of the whole rig (how far from rest a sample is)
  // N, d/dt of the vertical momentum of the chassis and the assembly (the
  // posts' bodies not): what the posts and the chassis support carry
  // beyond the weight while the track still rocks
  double momentum_rate_z = 0;
};

class TrackRig {
 public:
  // Builds the rig around the track assembly; throws naming what fails.
  TrackRig(const TrackRigConfig& config, SubsystemPtr track);

  // Moves every post to its target displacement (m, one per station) over
  // `move`, holds them for `hold`; throws on a subsystem's or the kernel's
  // failure.
  void go_to(const std::vector<double>& targets, double move, double hold);
  RigSample sample() const;
  // The mean of the samples of the next `window` seconds, posts held (a
  // quasi-static value: what the track still rocks averages out); the
  // shoes on each post are the last step's.
  RigSample sample_mean(double window);

  int num_stations() const { return static_cast<int>(stations_.size()); }
  double time() const { return system_.time(); }
  long steps() const { return steps_; }
  long iterations() const { return iterations_; }  // Newton iterations of all steps
  int num_bodies() const { return system_.num_bodies(); }
  double moving_mass() const { return moving_mass_; }  // kg, the kernel's bodies but the chassis and posts
  double post_top_z() const { return post_top_z_; }    // m, the posts' top face at zero displacement (in W = V)

 private:
  struct Station {
    BodyId arm{-1}, wheel{-1}, post{-1};
    ForceId spring{-1};
    std::optional<ForceId> shock;
    Vec3 wheel0_W = Vec3::Zero();   // at assembly
    Mat3 R_WA0 = Mat3::Identity();  // the arm's orientation at assembly
    double up_sign = 1;             // +1 when a turn about +y lifts the wheel
    int post_shape = -1;
    std::shared_ptr<Move> move;
  };
  const TrackRigConfig& config_;
  System system_;
  SubsystemPtr track_;
  TrackAssemblySubsystem* assembly_ = nullptr;
  BodyId chassis_{-1}, carrier_{-1};
  ShaftId axle_{-1};
  ConstraintId lock_{-1};
  std::optional<ForceId> tensioner_;
  Vec3 carrier0_W = Vec3::Zero();
  std::vector<Station> stations_;
  std::vector<int> shape_shoe_;  // per contact shape: the shoe index of its body, else -1
  Move sprocket_;
  double moving_mass_ = 0, post_top_z_ = 0;
  long steps_ = 0, iterations_ = 0;

  void step();
};

}  // namespace motive::cli::track_rig
