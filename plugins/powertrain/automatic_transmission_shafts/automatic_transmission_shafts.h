// Transmission AutomaticTransmissionShafts: Chrono::Vehicle's shaft
// automatic transmission, read from Chrono's JSON files as they are.
//
// Shafts (inertias in kg m^2):
//   pump      "Motorshaft Inertia": BuildContext::input_shaft (the engine's
//                                   crankshaft) when given, its inertia set
//                                   to this value; else a shaft of its own;
//   turbine   "Input Shaft Inertia" everything between converter and gears
//                                   (Chrono's "ingear" shaft);
//   driveshaft output_shaft (the driveline's driveshaft) when given; else a
//                                   shaft of "Driveshaft Inertia";
//   block     "Transmission Block Inertia", the converter's stator, turning
//                                   with the chassis about the reference
//                                   frame's x axis (fixed without a chassis).
// This is what Chrono's co-simulated powertrain integrates: each step its
// engine's crankshaft takes the speed of the transmission's motorshaft and
// the transmission's driveshaft the speed of the driveline's
// (ChPowertrainAssembly::Synchronize, Chrono::Vehicle release 9), so the
// engine file's "Motorshaft Inertia" and this file's "Driveshaft Inertia"
// never act on the motion.  Tying them on 1:1 instead (1.1 + 0.5 kg m^2 at
// the HMMWV's crankshaft) made the engine run up three times slower.
//
// Torque converter ("Torque Converter": "Capacity Factor Map" K(R) in
// (rad/s)/sqrt(N m), "Torque Ratio Map" TR(R), both over the speed ratio
// R = w_turbine / w_pump, speeds relative to the stator), from the
// definitions of the capacity factor and the torque ratio (e.g. Kotwicki,
// SAE 820393; Chrono's ChShaftsTorqueConverter):
//   T_pump = (w_pump / K(R))^2 absorbed from the pump,
//   T_turbine = TR(R) T_pump delivered to the turbine,
//   T_pump - T_turbine on the stator (the block, hence the chassis).
// R < 0 is read as 0 (stall); R > 1 (turbine overrunning, coasting) as
// 2 - R, with the torque reversed and TR = 1 (a fluid coupling), as Chrono
// does; a pump turning backwards transmits nothing.  The torques are
// explicit: computed in synchronize() from the speeds at the start of the
// step and applied with add_shaft_torque (the vehicle clears external loads
// each step).
//
// Gear box ("Gear Box"): a RatioCoupling between turbine and driveshaft
// with the chassis as the box (Chrono's ChShaftsGearbox: the box takes the
// reaction), ratio "Forward Gear Ratios"[g - 1] in gear g (output / input
// speed), "Reverse Gear Ratio" in reverse.  Shifting, each synchronize():
// up when the turbine speed exceeds "Upshift RPM", down below "Downshift
// RPM" (which must be lower: the band is the hysteresis); with the opt-in
// "Skip Hunting Shifts" it skips a shift that would land beyond the
// opposite threshold (powertrain::automatic_shift).  "Shift Latency" (s,
// Chrono's meaning): after a shift the new gear is held that long before
// another is considered, so shifts cannot come in bursts while the
// converter settles.  "Shift Duration" (s, a Motive key, 0 by default as in
// Chrono): the ratio passes from the old gear's to the new gear's along a
// smoothstep in that time, as the oncoming clutch pulls the turbine from one
// synchronous speed to the other in a powershift's inertia phase.  An
// instantaneous shift makes the turbine's speed jump within one step, and
// its change of angular momentum about x (0.3 kg m^2 x 130 rad/s at the
// HMMWV's 1-2 upshift) reaches the chassis, the gear box's carrier, as one
// step's impulse: a roll-rate jump of 0.03 rad/s, a lateral acceleration
// spike at the driver.  It starts in first gear.  State outside the kernel:
// the gear, the time of the last shift and the ratio it began from
// (num_states 3).
#pragma once

#include <span>
#include <vector>

#include "../common/powertrain_common.h"

namespace motive::plugins {

class AutomaticTransmissionShafts final : public TransmissionSubsystem {
 public:
  static constexpr const char* kTemplate = "AutomaticTransmissionShafts";
  static constexpr const char* kMeaning = "torque converter and shifting gearbox on shafts";
  static std::span<const motive_param> parameters();

  struct Params {
    double block_inertia = 0, turbine_inertia = 0;    // kg m^2
    double pump_inertia = 0.5, driveshaft_inertia = 0.5;  // kg m^2
    powertrain::Curve capacity_factor;  // (rad/s)/sqrt(N m) vs speed ratio
    powertrain::Curve torque_ratio;     // - vs speed ratio
    powertrain::GearRatios ratios;
    double upshift = 0, downshift = 0;  // rad/s of the turbine
    double latency = 0.5;               // s
    double shift_duration = 0;          // s, 0: instantaneous (Chrono)
    bool skip_hunting = false;          // "Skip Hunting Shifts" (Motive; Chrono has no such rule)
  };

  // What the converter did in the last synchronize().
  struct ConverterState {
    double speed_ratio = 0;     // R after the corrections above
    double capacity_factor = 0; // K(R)
    double torque_ratio = 0;    // TR(R), 1 in reverse flow
    double pump_torque = 0;     // applied to the pump, N m (negative: absorbed)
    double turbine_torque = 0;  // applied to the turbine, N m
    double stator_torque = 0;   // applied to the block, N m
  };

  AutomaticTransmissionShafts(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double time, const DriverInputs& inputs) noexcept override;
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  int num_states() const noexcept override { return 3; }
  void save_state(double* out) const noexcept override;
  void restore_state(const double* in) noexcept override;

  int current_gear() const noexcept override { return gear_; }
  double current_ratio() const noexcept override { return params_.ratios.ratio(gear_); }
  // Selects a gear by hand: 1..n forward or -1 reverse; false otherwise.
  bool select_gear(int gear) noexcept;

  // The converter's torques at pump and turbine speeds relative to the
  // stator (rad/s), the law above.
  ConverterState converter(double w_pump, double w_turbine) const noexcept;
  const ConverterState& converter_state() const noexcept { return tc_; }
  ShaftId pump() const noexcept { return pump_; }
  ShaftId turbine() const noexcept { return turbine_; }
  ShaftId driveshaft() const noexcept { return driveshaft_; }
  ShaftId block() const noexcept { return block_; }
  ConstraintId gear_coupling() const noexcept { return gear_id_; }
  const Params& params() const noexcept { return params_; }

 private:
  // The gear box's ratio at `time`: the gear's, or during a shift the
  // blend from ratio_from_ ("Shift Duration").
  double coupling_ratio(double time) const noexcept;
  void apply_ratio(double time) noexcept;

  Params params_;
  System* system_ = nullptr;
  ShaftId pump_, turbine_, driveshaft_, block_;
  bool block_fixed_ = false;
  powertrain::RatioCoupling* gearbox_ = nullptr;  // owned by the system
  ConstraintId gear_id_;
  int gear_ = 1;
  double last_shift_ = -1e300;  // s; the first shift is not delayed
  double ratio_from_ = 0;       // the coupling's ratio when the last shift began
  std::vector<double> down_, up_;  // the shift speeds per forward gear, rad/s
  ConverterState tc_;
  BuildSummary summary_;
};

}  // namespace motive::plugins
