// Engine EngineSimpleMap: Chrono::Vehicle's map engine, read from Chrono's
// JSON files as they are.  The crankshaft is a free shaft; each step
// synchronize() applies to it the torque
//   T = (1 - throttle) T_zero(w) + throttle T_full(w),
// with w the crankshaft speed clamped to [0, "Maximal Engine Speed RPM"]
// (Chrono's ChEngineSimpleMap: beyond the maximal speed the maps are read
// at the maximal speed) and the maps "Map Full Throttle" / "Map Zero
// Throttle" (rpm -> N m, read as rad/s -> N m, held constant beyond their
// end points).  The torque is explicit: computed from the speed at the
// start of the step and held over it.
//
// The engine has no block: the torque reacts on nothing, as in Chrono,
// whose simple map engine is kinematic (its speed is the driveshaft's over
// the gear ratio).  Chrono's model has no crankshaft inertia either; Motive
// needs a shaft, and gives it "Motorshaft Inertia" (a Motive key, optional,
// 1e-3 kg m^2 by default so that the engine stays kinematic: reflected
// through the Audi's first gear and final drive, 1 / 0.0588^2, it adds
// 0.3 kg m^2 at the wheels, 0.2 % of the car's; the former 0.05 added 7 %
// and slowed the launch, whose torque grows with speed).
#pragma once

#include <span>

#include "../common/powertrain_common.h"

namespace motive::plugins {

class EngineSimpleMap final : public EngineSubsystem {
 public:
  static constexpr const char* kTemplate = "EngineSimpleMap";
  static constexpr const char* kMeaning = "crankshaft torque from full- and zero-throttle speed maps";
  static std::span<const motive_param> parameters();

  struct Params {
    double max_speed = 0;          // rad/s
    powertrain::Curve full, zero;  // N m vs rad/s
    double crank_inertia = 1e-3;   // kg m^2
  };

  EngineSimpleMap(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  ShaftId crankshaft() const noexcept override { return crank_; }
  double output_torque() const noexcept override { return torque_; }
  // The torque at crankshaft speed w (rad/s) and throttle in [0, 1].
  double torque(double w, double throttle) const noexcept;
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  System* system_ = nullptr;
  ShaftId crank_;
  double torque_ = 0;
  BuildSummary summary_;
};

}  // namespace motive::plugins
