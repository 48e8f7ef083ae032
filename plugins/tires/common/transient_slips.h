// The contact-patch slip states kappa' and tan(alpha') of the first-order
// relaxation-length model (Pacejka, "Tire and Vehicle Dynamics", 2nd ed.
// 2006, ch. 7; the PAC2002 manual's transient mode, USE_MODE 1x), shared by
// the Magic Formula tires (magic_formula_tire.h) and Pac89Tire:
//   sigma_kappa dkappa'/dt + |vx| kappa' = -vsx     (vsx = vx - r_e omega)
//   sigma_alpha dtan(alpha')/dt + |vx| tan(alpha') = vy
// whose steady state is the practical slip.  The model sets the relaxation
// lengths and the bounds of the states; integrate() advances them by
// implicit Euler (stable for any h).
#pragma once

#include "tire_contact.h"

#include <algorithm>
#include <cmath>

namespace motive::plugins::tire_common {

struct TransientSlips {
  double kappa = 0, tan_alpha = 0;  // the states (the tire's state block)
  // inputs of the state equations, frozen from synchronize() to advance()
  double vsx = 0, vy = 0, vx_abs = 0;
  double sigma_kappa = 1, sigma_alpha = 1;        // m
  double kappa_limit = 1.5, tan_alpha_limit = 14;  // |state| bounds

  // The slip velocities of the patch k at the effective rolling radius r_e.
  void set_inputs(const Patch& k, double r_e) {
    vsx = k.vx - r_e * k.omega;
    vy = k.vy;
    vx_abs = std::fabs(k.vx);
  }
  // The same at the effective rolling radius of a tire of unloaded radius
  // r0 on the patch k; returns the practical slips there (what the tire
  // reports, against the states' lag).
  Slips set_patch(const Patch& k, double r0) {
    const double r_e = effective_rolling_radius(r0, k.deflection);
    set_inputs(k, r_e);
    return practical_slips(k.vx, k.vy, k.omega, r_e);
  }
  // d kappa' / dt and d tan(alpha') / dt at the current states
  double kappa_rate() const { return (-vsx - vx_abs * kappa) / sigma_kappa; }
  double tan_alpha_rate() const { return (vy - vx_abs * tan_alpha) / sigma_alpha; }

  // At stand-still the states are tread deflections: beyond the slip of the
  // force's peak they slide instead of winding up further.  w in [0, 1]
  // blends from those (w = 0) to the bounds kappa_max, tan_alpha_max (w = 1,
  // from the low speed on); the peak slips are capped by the same bounds.
  void set_limits(double kappa_peak, double tan_alpha_peak, double w, double kappa_max, double tan_alpha_max) {
    const double kappa_slide = std::min(kappa_max, kappa_peak);
    const double alpha_slide = std::min(tan_alpha_max, tan_alpha_peak);
    kappa_limit = kappa_slide + w * (kappa_max - kappa_slide);
    tan_alpha_limit = alpha_slide + w * (tan_alpha_max - alpha_slide);
  }

  // One step h; off the ground the states relax on the time constant
  // `airborne_time`.  False when a state is no longer finite.
  bool integrate(bool in_contact, double h, double airborne_time) {
    if (!in_contact) {
      kappa /= 1 + h / airborne_time, tan_alpha /= 1 + h / airborne_time;
      return true;
    }
    // implicit Euler of sigma dx/dt + |vx| x = input
    kappa = (kappa - h * vsx / sigma_kappa) / (1 + h * vx_abs / sigma_kappa);
    tan_alpha = (tan_alpha + h * vy / sigma_alpha) / (1 + h * vx_abs / sigma_alpha);
    kappa = std::clamp(kappa, -kappa_limit, kappa_limit);
    tan_alpha = std::clamp(tan_alpha, -tan_alpha_limit, tan_alpha_limit);
    return std::isfinite(kappa) && std::isfinite(tan_alpha);
  }
};

}  // namespace motive::plugins::tire_common
