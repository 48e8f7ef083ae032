// Tire Pac89Tire: the 1989 Magic Formula (pac89_model.h) on the wheel body
// the vehicle attaches it to, reading Chrono's Pac89 JSON as it is
// (pac89_params.h).
//
// Transient behaviour: the contact-patch slip states kappa' and tan(alpha')
// of Pac02Tire (first-order relaxation-length model, Pacejka 2006, ch. 7),
// with sigma_alpha = C_alpha / c_y from the file's lateral carcass stiffness
// c_y ("Lateral Stiffness", Pacejka 2006 sec. 7.1: the relaxation length is
// the cornering stiffness over the lateral stiffness) or r0 without it, and
// sigma_kappa = r0 / 2 (at least 120 m/s times the vehicle step, as Pac02Tire).
#pragma once

#include "force_element_tire.h"
#include "pac89_model.h"
#include "pac89_params.h"
#include "transient_slips.h"

#include <span>

namespace motive::plugins {

class Pac89Tire final : public ForceElementTire {
 public:
  static constexpr const char* kTemplate = "Pac89Tire";
  static constexpr const char* kMeaning = "1989 Magic Formula tire (Bakker, Pacejka, Lidner, SAE 890087)";
  static std::span<const motive_param> parameters() { return pac89_tire::parameter_description(); }

  using Params = pac89_tire::Params;

  Pac89Tire(const ConfigValue& config, const CreateContext& context);

  int num_model_states() const noexcept override { return 2; }
  void save_model_state(double* out) const noexcept override { out[0] = slips_.kappa, out[1] = slips_.tan_alpha; }
  void restore_model_state(const double* in) noexcept override { slips_.kappa = in[0], slips_.tan_alpha = in[1]; }

  const Params& params() const noexcept { return params_; }

 private:
  Output evaluate(const tire_common::Patch& patch, double time) override;
  void integrate(const tire_common::Patch& patch, double h) override;

  Params params_;
  tire_common::TransientSlips slips_;  // the slip states (as Pac02Tire)
};

}  // namespace motive::plugins
