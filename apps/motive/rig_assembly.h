// The suspension rig's mechanism: the whole vehicle built through the
// registry (its tires not), its chassis locked to the ground at the vehicle
// frame V = W, and under every wheel centre a post: a body driven vertically
// (a prescribed-displacement prismatic from the ground) that holds the wheel
// centre in its horizontal plane (a point-on-plane joint), so the wheel is
// otherwise free (longitudinal and lateral travel, steer, camber) and the
// post's reaction is the vertical wheel load.  Each spindle's spin on its
// upright is locked by a rotational brake of unbounded torque (so a force at
// the contact patch reacts through the upright, as a locked brake would).
// Only the tested axles' posts move; the others hold their wheels at design.
// Compliance loads are external forces and moments on the spindle at its
// contact centre (the wheel centre minus the tire radius along z).
#pragma once

#include "rig_config.h"
#include "smooth_move.h"
#include "rig_measures.h"

#include <array>
#include <cmath>
#include <memory>
#include <optional>

namespace motive::cli::rig {

using Move = SmoothMove;  // smooth_move.h

// What a sample records of one wheel.
struct WheelSample {
  WheelPose pose;
  double post_force = 0;      // N, the post's push up on the wheel
  double spring_length = NAN, spring_force = NAN;  // m, N (compression positive)
  double shock_length = NAN, shock_force = NAN;
};

class Rig {
 public:
  // Builds the vehicle of `config` and the rig around it; throws naming the
  // subsystem that fails.
  Rig(const RigConfig& config, SubsystemPtr vehicle);

  // Moves the tested wheels' posts (m, positive up, from the reference:
  // design, or the ride height when a tire radius is given too), the
  // steering input (-1..1) and the loads on each tested wheel's contact
  // centre (N, N m, world axes) to the given targets over `move`, holds them
  // for `hold`; throws on a subsystem's or the kernel's failure.
  struct Targets {
    std::array<double, 2> travel{0, 0};
    double steering = 0;
    double fx = 0, fy = 0, mz = 0;
  };
  void go_to(const Targets& t, double move, double hold);

  // The tested axles' wheels now (left, right), in the order of the config.
  std::vector<std::array<WheelSample, 2>> sample() const;
  // The contact centre's height (the ground) under a tested wheel at design.
  double ground_z(int tested, Side side) const { return ground_z_[tested][static_cast<int>(side)]; }
  const std::vector<std::array<WheelSample, 2>>& design() const { return design_; }
  void record_design() { design_ = sample(); }
  double time() const { return system_.time(); }
  long steps() const { return steps_; }
  long iterations() const { return iterations_; }  // Newton iterations of all steps
  int num_bodies() const { return system_.num_bodies(); }

 private:
  struct Wheel {
    BodyId spindle{-1}, upright{-1};
    ConstraintId post{-1};
    std::optional<ForceId> spring, shock;
    std::shared_ptr<Move> move;  // the post's
  };
  const RigConfig& config_;
  System system_;
  SubsystemPtr vehicle_;
  VehicleSubsystem* vehicle_sub_ = nullptr;
  std::vector<std::array<Wheel, 2>> tested_;  // the tested axles'
  std::vector<std::shared_ptr<Move>> tested_idle_;  // the other axles' posts (held at design)
  std::vector<std::array<double, 2>> ground_z_, radius_;
  std::vector<std::array<double, 2>> offset_;  // m, the posts' start from design (ride height)
  std::vector<std::array<WheelSample, 2>> design_;
  Move steering_, fx_, fy_, mz_;
  long steps_ = 0, iterations_ = 0;

  WheelSample sample(const Wheel& w) const;
  void step();
};

}  // namespace motive::cli::rig
