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
// vehicle step (magic_formula_tire.h: a numerical bound for the explicit
// coupling to the wheel's spin).  They stay finite at stand-still, where the
// states act as tread springs (stiffness K / sigma).  A damper on their rate
// (time constant 10 ms, as TMeasy's tread) keeps that spring from ringing
// and damps the wheel-spin mode at speed; it adds nothing in a steady state.
// The states are bounded by |kappa'| <= 1.5 and |alpha'| <= 1.5 rad, and at
// stand-still by the slip of the force's peak, where the tread slides rather
// than winding up.  The shell of all this (states, damper, bounds, mounting
// side) is magic_formula_tire.h; the model's part pac02_formula.h.
//
// Mounting side: by the wheel centre's y in the vehicle frame
// (magic_formula_tire.h); on the other side than TYRESIDE the
// characteristics are mirrored (pac02_model.h).
#pragma once

#include "magic_formula_tire.h"
#include "pac02_formula.h"
#include "pac02_params.h"

#include <span>

namespace motive::plugins {

class Pac02Tire final : public MagicFormulaTire<pac02_tire::Formula> {
 public:
  static constexpr const char* kTemplate = "Pac02Tire";
  static constexpr const char* kMeaning = "PAC2002 Magic Formula tire (MF-Tyre 5.2) from a TNO/ADAMS .tir or inline coefficients";
  static std::span<const motive_param> parameters() { return pac02_tire::parameter_description(); }

  Pac02Tire(const ConfigValue& config, const CreateContext& context);
};

}  // namespace motive::plugins
