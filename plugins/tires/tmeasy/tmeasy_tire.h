// Tire TMeasyTire: Rill's TMeasy handling tire (tmeasy_model.h) on the wheel
// body the vehicle attaches it to, reading Chrono's TMeasy JSON as it is
// (tmeasy_params.h), coefficients given or estimated.
//
// The contact patch comes from the shared tire frame (force_element_tire.h);
// evaluate() turns it into slips and forces, integrate(h) advances the tread
// deflections of Rill's first-order tire dynamics (sec. 3.5, with the
// stand-still change that tmeasy_model.h explains).  Those two deflections
// are the tire's state (num_model_states() == 2).
#pragma once

#include "force_element_tire.h"
#include "tmeasy_model.h"
#include "tmeasy_params.h"

#include <span>

namespace motive::plugins {

class TMeasyTire final : public ForceElementTire {
 public:
  static constexpr const char* kTemplate = "TMeasyTire";
  static constexpr const char* kMeaning = "Rill's TMeasy handling tire, coefficients given or estimated from the load index";
  static std::span<const motive_param> parameters() { return tmeasy_tire::parameter_description(); }

  using Params = tmeasy_tire::Params;

  TMeasyTire(const ConfigValue& config, const CreateContext& context);

  int num_model_states() const noexcept override { return 2; }
  void save_model_state(double* out) const noexcept override { out[0] = xe_, out[1] = ye_; }
  void restore_model_state(const double* in) noexcept override { xe_ = in[0], ye_ = in[1]; }

  const Params& params() const noexcept { return params_; }

 private:
  Output evaluate(const tire_common::Patch& patch, double time) override;
  void integrate(const tire_common::Patch& patch, double h) override;

  Params params_;
  // tread deflections (Rill sec. 3.5), m: the state
  double xe_ = 0, ye_ = 0;
  // tire dynamics' inputs, frozen from synchronize() to advance()
  double vsx_ = 0, vsy_ = 0;       // slip velocities, m/s
  double kx_ = 0, ky_ = 0;         // F(s)/s along x and y, N
  double v_ref_ = 0, v_roll_ = 0;  // r_D |Omega| + v_N and the relaxation speed (tmeasy::relaxation_speed), m/s
  double f_max_ = 0;               // the combined characteristic's maximum, N
  // tread spring and damper (tmeasy_tire.cpp explains the estimate)
  double cx_ = 0, cy_ = 0, dx_ = 0, dy_ = 0;
};

}  // namespace motive::plugins
