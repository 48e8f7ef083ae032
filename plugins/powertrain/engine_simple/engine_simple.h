// Engine EngineSimple: Chrono::Vehicle's three-number engine, read from
// Chrono's JSON files as they are.  The crankshaft torque at speed w and
// throttle u is (Chrono::Vehicle ChEngineSimple, releases 9/10)
//   T(w) = u T_max            for w <= w_c = P_max / T_max,
//   T(w) = u P_max / w        for w_c < w < w_max   (constant power),
//   T(w) = 0                  for w >= w_max,
// a DC-motor-like curve: full torque up to the corner speed, then the power
// held at "Maximum Engine Power" (the torque falling off as 1/w), then cut
// at "Maximum Engine Speed".  Keys in SI as Chrono reads them: N m, W, rad/s.
//
// As for EngineSimpleMap, the crankshaft is a free shaft driven by the
// torque computed from the speed at the start of each step, and the engine
// has no block (Chrono's model is kinematic and reacts on nothing).
// "Motorshaft Inertia" is a Motive key (optional, small by default) giving
// that shaft the inertia Chrono's model does not have.
#pragma once

#include <span>

#include "../common/powertrain_common.h"

namespace motive::plugins {

class EngineSimple final : public EngineSubsystem {
 public:
  static constexpr const char* kTemplate = "EngineSimple";
  static constexpr const char* kMeaning =
      "crankshaft torque from maximum torque, power and speed (constant torque, then constant power, then cut)";
  static std::span<const motive_param> parameters();

  struct Params {
    double max_torque = 0;         // N m
    double max_power = 0;          // W
    double max_speed = 0;          // rad/s
    double crank_inertia = 0.05;   // kg m^2
  };

  EngineSimple(const ConfigValue& config, const CreateContext& context);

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
