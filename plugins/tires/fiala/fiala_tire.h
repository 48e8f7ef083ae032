// Tire FialaTire: the Fiala tire on the wheel body the vehicle attaches it
// to, reading Chrono's Fiala JSON as it is (fiala_params.h), in one of two
// models ("Slip Model"):
//
//  "steady state" (default): Chrono::Vehicle's ChFialaTire (release 10), for
//  which Chrono's files were written: the forces of fiala::adams_forces() at
//  the kinematic slips of each step, no slip lag (the files' relaxation
//  lengths are not used), no states; at stand-still the tire is a damper
//  (a parked vehicle creeps on a slope, as Chrono's does).
//
//  "relaxation" (opt-in, Motive's): the combined-slip brush model
//  (fiala::steady_forces(), Mz from the half contact length) on two
//  first-order slip states (slip_relaxation.h: the file's relaxation lengths
//  at small slip, shrinking with the characteristic's slope towards
//  saturation), which make the tire a spring at stand-still; the patch is
//  found after the vehicle's step (find_contact_after_step_,
//  force_element_tire.h explains why); the report gives the relaxed slips.
//  Its dampers (low-speed, and a longitudinal carcass damper against
//  wheel-spin ringing) are explained in fiala_tire.cpp.
//
// The contact patch comes from the shared tire frame (force_element_tire.h).
#pragma once

#include "fiala_model.h"
#include "fiala_params.h"
#include "force_element_tire.h"
#include "slip_relaxation.h"

#include <span>

namespace motive::plugins {

class FialaTire final : public ForceElementTire {
 public:
  static constexpr const char* kTemplate = "FialaTire";
  static constexpr const char* kMeaning =
      "Fiala tire: Chrono's steady-state ADAMS Fiala by default, relaxation-length slip states opt-in "
      "(\"Slip Model\")";
  static std::span<const motive_param> parameters() { return fiala_tire::parameter_description(); }

  using Params = fiala_tire::Params;

  FialaTire(const ConfigValue& config, const CreateContext& context);

  int num_model_states() const noexcept override { return relaxed() ? 2 : 0; }
  void save_model_state(double* out) const noexcept override {
    if (relaxed()) out[0] = slip_.u, out[1] = slip_.w;
  }
  void restore_model_state(const double* in) noexcept override {
    if (relaxed()) slip_.u = in[0], slip_.w = in[1];
  }

  const Params& params() const noexcept { return params_; }

 private:
  bool relaxed() const noexcept { return params_.slip_model == fiala_tire::SlipModel::Relaxation; }
  Output evaluate(const tire_common::Patch& patch, double time) override;
  Output evaluate_steady(const tire_common::Patch& patch);
  Output evaluate_relaxed(const tire_common::Patch& patch, double time);
  double rolling_resistance(const tire_common::Patch& patch, double Fz) const;  // My, N m
  void integrate(const tire_common::Patch& patch, double h) override;

  Params params_;
  tire_common::VerticalLoad vertical_;
  double sigma_kappa_ = 0, sigma_alpha_ = 0;  // m, at least kMinRelaxationLength
  tire_common::RelaxedSlip slip_;                   // the state ("relaxation" only)
  // from synchronize() to advance(): the load and friction the state is limited by
  double Fz_ = 0, mu_ = 0;
};

}  // namespace motive::plugins
