// Tire MFTire: the Magic Formula 6.1 steady state (mf_model.h) on the wheel
// body the vehicle attaches it to, from Chrono's MFTire JSON forms and the
// TNO property files (mf_params.h), at the inflation pressure the file (or
// Motive's "Inflation Pressure [Pa]") gives.
//
// Transient behaviour as Pac02Tire (pac02_tire.h), in the same shell
// (magic_formula_tire.h): two contact-patch slip states kappa', tan(alpha')
// with first-order relaxation, here of the MF 6.1 lengths sigma = K / C (the
// slip stiffness over the carcass stiffness of [STRUCTURAL], Pacejka 2012
// sec. 7.2; mf_tire::Formula), the same tread damper, bounds and numerical
// floor on sigma_kappa; mounting side by the wheel centre's y in the vehicle
// frame against TYRESIDE.
#pragma once

#include "magic_formula_tire.h"
#include "mf_model.h"
#include "mf_params.h"

#include <span>

namespace motive::plugins {

namespace mf_tire {
// MF 6.1 (mf_model.h) at load Fz and the slip states kappa, alpha (rad) on
// the patch k, at the parameters' inflation pressure, with MF 6.1's
// relaxation lengths (relaxation_lengths, mf_params.h).
struct Formula {
  using Params = mf_tire::Params;
  static SlipStateForces evaluate(const Params& p, const tire_common::Patch& k, double Fz, double kappa, double alpha,
                                  bool mirrored);
};
}  // namespace mf_tire

class MFTire final : public MagicFormulaTire<mf_tire::Formula> {
 public:
  static constexpr const char* kTemplate = "MFTire";
  static constexpr const char* kMeaning =
      "Magic Formula 6.1/6.2 tire (steady state with load, camber and inflation pressure) from a TNO .tir or "
      "Chrono's inline property sections";
  static std::span<const motive_param> parameters() { return mf_tire::parameter_description(); }

  MFTire(const ConfigValue& config, const CreateContext& context);
};

}  // namespace motive::plugins
