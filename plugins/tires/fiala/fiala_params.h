// FialaTire's parameters as Chrono's Fiala JSON gives them, read once into SI:
// "Mass", "Inertia", an optional "Coefficient of Friction" (the road the data
// were measured on; the forces scale with the terrain's friction over it),
// and the "Fiala Parameters" object with the ADAMS names (CSLIP, CALPHA, UMIN,
// UMAX), the relaxation lengths, and either a linear "Vertical Stiffness" or
// a "Vertical Curve Data" table [[deflection m, force N], ...] (the table
// has precedence, as the corpus files say).  Keys carry no units; all are SI.
// Motive's "Slip Model" picks the force model (fiala_tire.h): "steady state"
// (default, Chrono's) or "relaxation" (which alone needs the relaxation
// lengths).
#pragma once

#include "fiala_model.h"
#include "tire_contact.h"

#include "motive/plugin_api/config.h"
#include "motive/plugin_api/manifest.h"

#include <span>
#include <utility>
#include <vector>

namespace motive::plugins::fiala_tire {

// Relaxation lengths below this (the corpus's converted file gives 0, i.e. a
// steady-state tire) are raised to it: the slip states need sigma > 0 to stay
// finite at stand-still, and 5 cm keeps the standing tire's spring C / sigma
// within what an explicit 2 ms vehicle step carries.
inline constexpr double kMinRelaxationLength = 0.05;  // m

enum class SlipModel {
  SteadyState,  // Chrono::Vehicle's ChFialaTire: fiala::adams_forces() at the kinematic slips
  Relaxation,   // opt-in: fiala::steady_forces() at relaxed slips (relaxation lengths)
};

struct Params {
  SlipModel slip_model = SlipModel::SteadyState;
  double mass = 0;              // kg
  Vec3 inertia = Vec3::Zero();  // kg m^2, principal, spin axis y
  double mu0 = 0.8;             // friction of the data's road
  double unloaded_radius = 0;   // m
  double width = 0;             // m
  double vertical_stiffness = 0;                      // N/m, linear (when no curve)
  std::vector<std::pair<double, double>> vertical_curve;  // (m, N), when given
  double vertical_damping = 0;  // N s/m
  double rolling_resistance = 0;  // m, My = RR Fz (steady state); -, My = fr Fz r_e (relaxation)
  fiala::Coefficients coefficients;
  double sigma_kappa = 0;       // m, as given, 0 when absent (kMinRelaxationLength applies in the model)
  double sigma_alpha = 0;       // m

  tire_common::VerticalLoad vertical_load() const;
};

// The parameter description the registry validates against.
std::span<const motive_param> parameter_description();

// Reads and checks `node`; throws ConfigError listing every problem of the
// node, each naming file, line, column and JSON pointer.
Params read_params(const ConfigValue& node);

}  // namespace motive::plugins::fiala_tire
