// Transmission ManualTransmissionShafts: Chrono::Vehicle's shaft manual
// gearbox with a friction clutch, read from Chrono's JSON files as they are.
//
// Shafts (inertias in kg m^2), as Chrono's ChManualTransmissionShafts
// (releases 9/10) builds them:
//   motorshaft "Motorshaft Inertia"   tied 1:1 to BuildContext::input_shaft
//                                     (the engine's crankshaft) when given;
//   ingear     "Input Shaft Inertia"  between clutch and gears;
//   driveshaft "Driveshaft Inertia"   tied 1:1 to output_shaft (the
//                                     driveline's driveshaft) when given;
//   block      "Transmission Block Inertia", turning with the chassis about
//                                     the reference frame's x axis (fixed
//                                     without a chassis); nothing acts on it.
//
// Clutch: a friction clutch between motorshaft and ingear of capacity
// "Clutch Torque Limit" (N m, 500 when absent, Chrono's default) times the
// modulation 1 - DriverInputs::clutch (pedal 1 = down = disengaged), 0 in
// neutral; it sticks below its capacity and slips at it.
//
// Gears ("Gear Box": "Forward Gear Ratios" > 0, "Reverse Gear Ratio" < 0,
// output / input speed): a gearbox between ingear and driveshaft whose box is
// the chassis (Chrono's ChShaftsGearbox, so the chassis takes the reaction),
//   ratio (w_ingear - w_box) - (w_driveshaft - w_box) = 0.
// In neutral Chrono sets the ratio to 1e20; its limit, written here, is
// w_ingear = w_box with the driveshaft free.  Chrono's reader turns a
// positive reverse ratio negative without a word; Motive refuses ratios of
// the wrong sign, naming the key.
//
// Gear selection is the driver's: DriverInputs::gear (-1, 0, 1..n) selects
// that gear at the next synchronize(); kKeepGear or a gear the box does not
// have leaves it.  It starts in first gear, as Chrono's.  The gear is its
// state outside the kernel (num_states 1).
#pragma once

#include <span>

#include "../common/powertrain_common.h"

namespace motive::plugins {

class ManualTransmissionShafts final : public TransmissionSubsystem {
 public:
  static constexpr const char* kTemplate = "ManualTransmissionShafts";
  static constexpr const char* kMeaning = "manual gearbox on shafts with a driver-operated friction clutch";
  static std::span<const motive_param> parameters();

  struct Params {
    double block_inertia = 0, ingear_inertia = 0;          // kg m^2
    double motorshaft_inertia = 0, driveshaft_inertia = 0;  // kg m^2
    double clutch_limit = 500;                               // N m
    powertrain::GearRatios ratios;
  };

  ManualTransmissionShafts(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  int num_states() const noexcept override { return 1; }
  void save_state(double* out) const noexcept override { out[0] = gear_; }
  void restore_state(const double* in) noexcept override;

  int current_gear() const noexcept override { return gear_; }
  double current_ratio() const noexcept override { return params_.ratios.ratio(gear_); }
  double clutch_modulation() const noexcept { return modulation_; }
  ShaftId motorshaft() const noexcept { return motorshaft_; }
  ShaftId ingear() const noexcept { return ingear_; }
  ShaftId driveshaft() const noexcept { return driveshaft_; }
  const Params& params() const noexcept { return params_; }

 private:
  void apply_gear() noexcept;

  Params params_;
  System* system_ = nullptr;
  ShaftId motorshaft_, ingear_, driveshaft_, block_;
  ConstraintId clutch_;
  class Gearbox;
  Gearbox* gearbox_ = nullptr;  // owned by the system
  int gear_ = 1;
  double modulation_ = 1;
  BuildSummary summary_;
};

}  // namespace motive::plugins
