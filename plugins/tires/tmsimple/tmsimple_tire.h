// Tire TMsimpleTire: Hirschberg's TMsimple characteristic (tmsimple_model.h)
// with first-order slip relaxation (slip_relaxation.h: the relaxation
// lengths at small slip, shrinking with the characteristic's slope) on the
// wheel body the vehicle attaches it to, reading Chrono's TMsimple JSON as it is
// (tmsimple_params.h), coefficients given or estimated.
//
// The contact patch comes from the shared tire frame (force_element_tire.h).
// evaluate() turns the relaxed slips into forces; integrate(h) advances the
// two slip states (num_model_states() == 2) with the patch found after the
// vehicle's step (find_contact_after_step_, force_element_tire.h explains
// why).  The report gives the relaxed slips kappa' and alpha' (Motive's
// sign), the ones the forces come from.  The aligning moment is the
// pneumatic trail's, Mz = -n Fy, with the trail estimated from the lateral
// characteristic (tmsimple_model.h).  The dampers (low-speed, and a
// longitudinal carcass damper against wheel-spin ringing) are explained in
// tmsimple_tire.cpp.
#pragma once

#include "force_element_tire.h"
#include "slip_relaxation.h"
#include "tmsimple_model.h"
#include "tmsimple_params.h"

#include <span>

namespace motive::plugins {

class TMsimpleTire final : public ForceElementTire {
 public:
  static constexpr const char* kTemplate = "TMsimpleTire";
  static constexpr const char* kMeaning =
      "Hirschberg's TMsimple handling tire with relaxation-length slip states, coefficients given or estimated";
  static std::span<const motive_param> parameters() { return tmsimple_tire::parameter_description(); }

  using Params = tmsimple_tire::Params;

  TMsimpleTire(const ConfigValue& config, const CreateContext& context);

  int num_model_states() const noexcept override { return 2; }
  void save_model_state(double* out) const noexcept override { out[0] = slip_.u, out[1] = slip_.w; }
  void restore_model_state(const double* in) noexcept override { slip_.u = in[0], slip_.w = in[1]; }

  const Params& params() const noexcept { return params_; }

 private:
  Output evaluate(const tire_common::Patch& patch, double time) override;
  void integrate(const tire_common::Patch& patch, double h) override;

  Params params_;
  tire_common::VerticalLoad vertical_;
  tire_common::RelaxedSlip slip_;  // the state
  // from synchronize() to advance(): the slips beyond which the force is the sliding force
  double sx_limit_ = 0, sy_limit_ = 0;
  tmsimple::Shape shape_x_, shape_y_;  // the characteristics at the load
  bool loaded_ = false;
};

}  // namespace motive::plugins
