// Pac02Tire's parameters, read once into SI, from either form Chrono's
// corpus uses:
//  - a JSON (or YAML) node naming a TNO/ADAMS property file under
//    "TIR Specification File" (tir_file.h reads it, [UNITS] converted);
//  - the coefficients inline: "Dimension", "Vertical", "Scaling Factors",
//    "Longitudinal/Lateral/Aligning/Overturning/Rolling Coefficients",
//    keyed by the .tir names (PCX1, ...), SI.
// Both land in the same named coefficients (pac02_model.h).
#pragma once

#include "pac02_model.h"
#include "tir_params.h"
#include "tire_contact.h"

#include "motive/plugin_api/config.h"
#include "motive/plugin_api/manifest.h"

#include <span>
#include <string>
#include <vector>

namespace motive::plugins::pac02_tire {

// The side of the vehicle a tire was measured on (TYRESIDE) or is mounted on.
using TireSide = tire_common::TireSide;

struct Params {
  double mass = 0;              // kg
  Vec3 inertia = Vec3::Zero();  // kg m^2, spindle axes
  double mu0 = 0.8;             // friction of the road the file was measured on
  double width = 0;             // m
  double rim_radius = 0;        // m

  pac02::Coefficients coefficients;
  tire_common::VerticalLoad vertical;
  bool combined = true;  // |USE_MODE| mod 10 == 4 (or absent); 3: uncombined
  // "Slip Curve": "chrono" (true): ChPac02Tire's slip limits; "full": the
  // file's whole curve (pac02_model.h, Inputs::chrono_slip_limits)
  bool chrono_slip_limits = true;

  // slip states (pac02_tire.h): the file's PTX/PTY or fixed lengths
  bool file_relaxation = false;
  double sigma_kappa_fixed = 0, sigma_alpha_fixed = 0;  // m, when the file has none
  double vx_low = 1;  // VXLOW, m/s
  // TYRESIDE of the property file (or the inline form's "TYRESIDE"): the
  // side the data were measured on, LEFT when not given (MF-Tyre's
  // default); UNKNOWN: never mirrored.  The validity ranges are in
  // coefficients (KPUMIN ... FZMAX).
  TireSide measured_side = TireSide::Left;

  std::string source;                 // the property file, or "inline coefficients"
  std::vector<std::string> warnings;  // keys kept but not used, repeated keys
};

std::span<const motive_param> parameter_description();

// Reads and checks `node`; a property file name resolves against
// `data_path` (then, when not found there, its file name alone against the
// same folders: some corpus files give a stale folder).  Throws ConfigError
// naming file, line and key (and every missing coefficient together).
Params read_params(const ConfigValue& node, const std::vector<std::string>& data_path);

// The same from a property file alone (tests, tools); mass and inertia 0.
// Throws tire_common::TirError naming file, line and key.
Params read_tir(const std::string& path);

}  // namespace motive::plugins::pac02_tire
