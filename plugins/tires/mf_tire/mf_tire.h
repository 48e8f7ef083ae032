// Tire MFTire: the Magic Formula 6.1 steady state (mf_model.h) on the wheel
// body the vehicle attaches it to, from Chrono's MFTire JSON forms and the
// TNO property files (mf_params.h), at the inflation pressure the file (or
// Motive's "Inflation Pressure [Pa]") gives.
//
// Transient behaviour as Pac02Tire (pac02_tire.h): two contact-patch slip
// states kappa', tan(alpha') with first-order relaxation, here of the MF 6.1
// lengths sigma = K / C (the slip stiffness over the carcass stiffness of
// [STRUCTURAL], Pacejka 2012 sec. 7.2), the same tread damper, bounds and
// numerical floor on sigma_kappa; mounting side by the wheel centre's y in
// the vehicle frame against TYRESIDE.
#pragma once

#include "force_element_tire.h"
#include "mf_model.h"
#include "mf_params.h"
#include "transient_slips.h"

#include <span>

namespace motive::plugins {

class MFTire final : public ForceElementTire {
 public:
  static constexpr const char* kTemplate = "MFTire";
  static constexpr const char* kMeaning =
      "Magic Formula 6.1/6.2 tire (steady state with load, camber and inflation pressure) from a TNO .tir or "
      "Chrono's inline property sections";
  static std::span<const motive_param> parameters() { return mf_tire::parameter_description(); }

  using Params = mf_tire::Params;

  MFTire(const ConfigValue& config, const CreateContext& context);

  int num_model_states() const noexcept override { return 2; }
  void save_model_state(double* out) const noexcept override { out[0] = slips_.kappa, out[1] = slips_.tan_alpha; }
  void restore_model_state(const double* in) noexcept override { slips_.kappa = in[0], slips_.tan_alpha = in[1]; }

  const Params& params() const noexcept { return params_; }
  Status initialize(const BuildContext& ctx) noexcept override;

 private:
  Output evaluate(const tire_common::Patch& patch, double time) override;
  void integrate(const tire_common::Patch& patch, double h) override;

  Params params_;
  tire_common::TransientSlips slips_;
  bool mirrored_ = false;
};

}  // namespace motive::plugins
