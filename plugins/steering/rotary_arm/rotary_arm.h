// Steering RotaryArm: Chrono::Vehicle's rotary-arm steering (a Pitman arm
// alone, for axles whose draglink reaches it directly), read from Chrono's
// JSON files as they are (ChRotaryArm / RotaryArm.cpp, release 9/10):
//   - the arm, one body: the steering link a steered axle's draglink
//     attaches to (steering_link()); its centre halfway between "Point of
//     Rotation" and "Point to Draglink", the axes of the steering frame R;
//     "Inertia" (moments) and "Inertia Products" in those axes;
//   - its revolute to the chassis at "Point of Rotation" about "Axis of
//     Rotation", driven to minus the steering input times "Maximum Angle
//     (deg)": Chrono's ChLinkMotorRotationAngle turns its first body, the
//     chassis, relative to the arm by plus that angle (the sign that steers
//     Chrono's files left with a positive input, as for PitmanArm; see
//     steering_common.h);
//   - "Point to Draglink": where the draglink's ball joint sits on the arm
//     (the suspension's own "Draglink"/"Location Chassis" point places it,
//     as in Chrono; draglink_point_W() reports the arm's point).
#pragma once

#include <span>

#include "../common/steering_common.h"

namespace motive::plugins {

class RotaryArm final : public SteeringSubsystem {
 public:
  static constexpr const char* kTemplate = "RotaryArm";
  static constexpr const char* kMeaning = "rotary (Pitman) arm turned by the steering gear, the draglink on its end";
  static std::span<const motive_param> parameters();

  struct Params {
    double mass = 0;                                      // kg
    Mat3 inertia = Mat3::Zero();                          // kg m^2 about the centre, R's axes
    Vec3 pivot_R = Vec3::Zero(), axis_R = Vec3::UnitZ();  // "Point of Rotation", unit "Axis of Rotation"
    Vec3 draglink_R = Vec3::Zero();                       // "Point to Draglink"
    double max_angle = 0;                                 // rad, in (0, pi)
  };

  RotaryArm(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  int num_states() const noexcept override { return steering::Setpoint::kStates; }
  void save_state(double* out) const noexcept override { setpoint_.save(out); }
  void restore_state(const double* in) noexcept override { setpoint_.restore(in); }

  BodyId steering_link() const noexcept override { return arm_; }
  const Params& params() const noexcept { return params_; }
  // The arm's commanded angle about its axis, rad (minus the input times the
  // maximum angle).
  double arm_angle() const noexcept { return setpoint_.value; }
  // The arm's draglink point now, world coordinates.
  Vec3 draglink_point_W() const noexcept;

 private:
  Params params_;
  steering::Setpoint setpoint_;
  const System* system_ = nullptr;
  BodyId arm_;
  Vec3 draglink_B_ = Vec3::Zero();
  BuildSummary summary_;
};

}  // namespace motive::plugins
