// Engine EngineShafts: Chrono::Vehicle's shaft engine, read from Chrono's
// JSON files as they are.  Two shafts:
//   - the crankshaft ("Motorshaft Inertia", kg m^2), crankshaft plus
//     flywheel, which the transmission couples to.  A transmission that
//     models the crankshaft's inertia itself replaces it (Chrono's
//     AutomaticTransmissionShafts: its engine shaft follows the
//     transmission's motorshaft, so only that inertia acts);
//   - the engine block ("Motor Block Inertia", kg m^2), coupled to the
//     chassis body (BuildContext::chassis, else attach_to) about the
//     reference frame's x axis (Chrono's dir_motor_block (1, 0, 0): a
//     longitudinal engine), so the block turns with the chassis and its
//     reaction rolls the chassis.  With no chassis (attach_to the ground)
//     the block is fixed.
// Each step synchronize() applies, between crankshaft and block (equal and
// opposite, as Chrono's ChShaftsThermalEngine does),
//   T = throttle T_map(w) + T_loss(w),   w = w_crank - w_block,
// with "Torque Map" and "Losses Map" (rpm -> N m, read as rad/s -> N m and
// held constant beyond their end points; the losses are signed torques,
// negative when the engine turns forward).  The torque is explicit:
// computed from the speeds at the start of the step and held over it.
#pragma once

#include <span>

#include "../common/powertrain_common.h"

namespace motive::plugins {

class EngineShafts final : public EngineSubsystem {
 public:
  static constexpr const char* kTemplate = "EngineShafts";
  static constexpr const char* kMeaning = "crankshaft and engine block shafts, torque and losses maps";
  static std::span<const motive_param> parameters();

  struct Params {
    double block_inertia = 0;        // kg m^2
    double crank_inertia = 0;        // kg m^2
    powertrain::Curve torque, loss;  // N m vs rad/s
  };

  EngineShafts(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  ShaftId crankshaft() const noexcept override { return crank_; }
  // Map torque plus losses applied to the crankshaft this step (Chrono's
  // GetOutputMotorshaftTorque), N m.
  double output_torque() const noexcept override { return torque_; }
  // That torque at relative speed w (rad/s) and throttle in [0, 1].
  double torque(double w, double throttle) const noexcept;
  ShaftId block() const noexcept { return block_; }
  // The block-chassis coupling (its multiplier is the torque on the chassis).
  ConstraintId block_mount() const noexcept { return mount_; }
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  System* system_ = nullptr;
  ShaftId crank_, block_;
  ConstraintId mount_;
  bool block_fixed_ = false;
  double torque_ = 0;
  BuildSummary summary_;
};

}  // namespace motive::plugins
