// Transmission AutomaticTransmissionSimpleCVT: Chrono::Vehicle's kinematic
// continuously variable gearbox, read from Chrono's JSON files as they are.
//
// Chrono (ChAutomaticTransmissionSimpleCVT, releases 9/10): the ratio
// (output / input speed) is a function of the driveshaft speed alone,
//   r(w) = r_min                                       for |w| <= w_begin,
//   r(w) = r_min + (r_max - r_min) (|w| - w_begin) / (w_end - w_begin)  between,
//   r(w) = r_max                                       for |w| >= w_end,
// ("Gear Box": "Minimum/Maximum Gear Ratio", "Driveshaft Speed Begin/End",
// rad/s), and the driveshaft receives eta T / r of the crankshaft torque T
// ("Efficiency" eta).  Chrono's reader clamps eta to [0.8, 1] and its
// SetOperationRange rejects w_begin <= 0, w_end < 10 w_begin, ratios <= 0
// and r_min > r_max; Motive refuses all of these when the file is read,
// naming the key (a map whose ratio would fall with speed is not a CVT map).
//
// As AutomaticTransmissionSimpleMap: the crankshaft (input_shaft) and the
// driveshaft (output_shaft) are tied by a RatioCoupling against the ground,
// w_driveshaft = r w_crankshaft, its ratio set each synchronize() from the
// driveshaft speed (Chrono's Synchronize does the same).  The efficiency is
// a loss torque -(1 - eta) lambda on the driveshaft, lambda the coupling's
// torque on it in the previous step: exact at steady speed, one step of lag
// otherwise.  Always in forward drive (gear 1), as Chrono's default mode.
#pragma once

#include <span>

#include "../common/powertrain_common.h"

namespace motive::plugins {

class AutomaticTransmissionSimpleCVT final : public TransmissionSubsystem {
 public:
  static constexpr const char* kTemplate = "AutomaticTransmissionSimpleCVT";
  static constexpr const char* kMeaning = "kinematic CVT whose ratio rises linearly with the driveshaft speed";
  static std::span<const motive_param> parameters();

  struct Params {
    double efficiency = 1;          // -
    double ratio_min = 0, ratio_max = 0;  // output / input speed
    double speed_begin = 0, speed_end = 0;  // rad/s of the driveshaft
  };

  AutomaticTransmissionSimpleCVT(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  int current_gear() const noexcept override { return 1; }
  double current_ratio() const noexcept override { return ratio_; }
  // The map: the ratio at driveshaft speed w (rad/s).
  double ratio_at(double w) const noexcept;
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  System* system_ = nullptr;
  ShaftId output_;
  powertrain::RatioCoupling* coupling_ = nullptr;  // owned by the system
  ConstraintId coupling_id_;
  double ratio_ = 0;
  BuildSummary summary_;
};

}  // namespace motive::plugins
