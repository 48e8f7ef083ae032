// Transmission AutomaticTransmissionSimpleMap: Chrono::Vehicle's kinematic
// automatic gearbox, read from Chrono's JSON files as they are.  No torque
// converter, no shafts of its own: the engine's crankshaft
// (BuildContext::input_shaft) and the driveline's driveshaft (output_shaft)
// are tied by a gear whose ratio is the current gear's,
//   w_driveshaft = ratio x w_crankshaft,
// (a RatioCoupling against the ground: like Chrono's model, it puts no
// reaction on the chassis), so the crankshaft torque T reaches the
// driveshaft as T / ratio.
//
// "Gear Box": "Forward Gear Ratios" (output / input speed, > 0; gear 1
// first), "Reverse Gear Ratio" (< 0), "Shift Points Map RPM": one
// [downshift rpm, upshift rpm] row per forward gear.  Each synchronize(),
// in gear g, it upshifts when the crankshaft speed exceeds g's upshift
// speed and downshifts below g's downshift speed (Chrono's
// ChAutomaticTransmissionSimpleMap), at once and without latency; with the
// opt-in "Skip Hunting Shifts" a shift whose new engine speed would cross
// the new gear's opposite threshold is skipped (powertrain::automatic_shift).
// It starts in first gear.  The current gear is its state (num_states 1).
#pragma once

#include <span>
#include <vector>

#include "../common/powertrain_common.h"

namespace motive::plugins {

class AutomaticTransmissionSimpleMap final : public TransmissionSubsystem {
 public:
  static constexpr const char* kTemplate = "AutomaticTransmissionSimpleMap";
  static constexpr const char* kMeaning = "kinematic gearbox shifting at per-gear engine speeds";
  static std::span<const motive_param> parameters();

  struct Params {
    powertrain::GearRatios ratios;
    std::vector<double> downshift, upshift;  // rad/s of the crankshaft, per forward gear
    bool skip_hunting = false;               // "Skip Hunting Shifts" (Motive; Chrono has none)
  };

  AutomaticTransmissionSimpleMap(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  int num_states() const noexcept override { return 1; }
  void save_state(double* out) const noexcept override { out[0] = gear_; }
  void restore_state(const double* in) noexcept override;

  int current_gear() const noexcept override { return gear_; }
  double current_ratio() const noexcept override { return params_.ratios.ratio(gear_); }
  // Selects a gear by hand: 1..n forward or -1 reverse; false otherwise.
  // The automatic rule acts on forward gears only.
  bool select_gear(int gear) noexcept;
  ConstraintId gear_coupling() const noexcept { return coupling_id_; }
  const Params& params() const noexcept { return params_; }

 private:
  void apply_ratio() noexcept;

  Params params_;
  System* system_ = nullptr;
  ShaftId input_;
  powertrain::RatioCoupling* coupling_ = nullptr;  // owned by the system
  ConstraintId coupling_id_;
  int gear_ = 1;
  BuildSummary summary_;
};

}  // namespace motive::plugins
