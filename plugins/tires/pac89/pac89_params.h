// Pac89Tire's parameters as Chrono's Pac89 JSON gives them ("Design
// Parameters", "Lateral/Longitudinal/Aligning Coefficients" a0..a13,
// b0..b10, c0..c17), read once into SI (the coefficients stay in the
// paper's units, pac89_model.h).
#pragma once

#include "pac89_model.h"
#include "tire_contact.h"

#include "motive/plugin_api/config.h"
#include "motive/plugin_api/manifest.h"

#include <span>

namespace motive::plugins::pac89_tire {

struct Params {
  double mass = 0;              // kg
  Vec3 inertia = Vec3::Zero();  // kg m^2, spindle axes
  double mu0 = 0.8;             // friction of the road the coefficients were measured on
  double unloaded_radius = 0;   // m
  double width = 0;             // m
  double lateral_stiffness = 0; // N/m, carcass; 0 when not given
  double rolling_resistance = 0;  // My = -fr Fz r0
  tire_common::VerticalLoad vertical;
  pac89::Coefficients coefficients;
  // "Slip Curve": "chrono" (true): ChPac89Tire's limits; "full": none
  // (pac89_model.h, Inputs::chrono_limits)
  bool chrono_limits = true;
};

std::span<const motive_param> parameter_description();

// Reads and checks `node`; throws ConfigError naming file, line and pointer
// (every problem of the node together).
Params read_params(const ConfigValue& node);

}  // namespace motive::plugins::pac89_tire
