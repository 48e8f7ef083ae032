// Tire Pac02Tire: the PAC2002 Magic Formula (pac02_model.h) on the wheel
// body the vehicle attaches it to, reading Chrono's Pac02 JSON and the
// TNO/ADAMS property files it names (pac02_params.h).
//
// Transient behaviour: two contact-patch slip states, kappa' and tan(alpha'),
// with the first-order relaxation-length model of Pacejka 2006, ch. 7 (and
// the PAC2002 manual's transient mode, USE_MODE 1x), in each direction:
//   sigma_kappa dkappa'/dt + |vx| kappa' = -vsx     (vsx = vx - r_e omega)
//   sigma_alpha dtan(alpha')/dt + |vx| tan(alpha') = vy
// whose steady state is the practical slip; the relaxation lengths are the
// file's (PTX, PTY) or fixed ones, sigma_kappa at least 120 m/s times the
// vehicle step (pac02_tire.cpp: a numerical bound for the explicit coupling
// to the wheel's spin).  They stay finite at stand-still, where the
// states act as tread springs (stiffness K / sigma).  A damper on their rate
// (time constant kTreadTimeConstant, as TMeasy's tread) keeps that spring
// from ringing and damps the wheel-spin mode at speed; it adds nothing in a
// steady state.  The states are bounded by |kappa'| <= 1.5 and
// |alpha'| <= 1.5 rad, and at stand-still by the slip of the force's peak,
// where the tread slides rather than winding up.
//
// Mounting side: initialize() takes the side of the wheel centre in the
// vehicle frame the assembler passes (BuildContext::X_WV; y > 0 left,
// ISO 8855), because the plugin API gives a tire no side of its own.  Within
// 1 mm of the centre line (a tire rig) the side is unknown and the data are
// used as measured.  On the other side than TYRESIDE the characteristics
// are mirrored (pac02_model.h).
#pragma once

#include "force_element_tire.h"
#include "pac02_model.h"
#include "pac02_params.h"
#include "transient_slips.h"

#include <span>

namespace motive::plugins {

class Pac02Tire final : public ForceElementTire {
 public:
  static constexpr const char* kTemplate = "Pac02Tire";
  static constexpr const char* kMeaning = "PAC2002 Magic Formula tire (MF-Tyre 5.2) from a TNO/ADAMS .tir or inline coefficients";
  static std::span<const motive_param> parameters() { return pac02_tire::parameter_description(); }

  using Params = pac02_tire::Params;

  Pac02Tire(const ConfigValue& config, const CreateContext& context);

  int num_model_states() const noexcept override { return 2; }
  void save_model_state(double* out) const noexcept override { out[0] = slips_.kappa, out[1] = slips_.tan_alpha; }
  void restore_model_state(const double* in) noexcept override { slips_.kappa = in[0], slips_.tan_alpha = in[1]; }

  const Params& params() const noexcept { return params_; }

  // Keeps the wheel (ForceElementTire) and finds the side it is mounted on.
  Status initialize(const BuildContext& ctx) noexcept override;

 private:
  Output evaluate(const tire_common::Patch& patch, double time) override;
  void integrate(const tire_common::Patch& patch, double h) override;

  Params params_;
  // the slip states, their frozen inputs, relaxation lengths and bounds
  // (evaluate() sets the lengths and bounds; the longitudinal length is
  // bounded by the vehicle step, vehicle_step_)
  tire_common::TransientSlips slips_;
  // mounted on the other side than TYRESIDE (initialize())
  bool mirrored_ = false;
};

}  // namespace motive::plugins
