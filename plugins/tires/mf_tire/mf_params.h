// MFTire's parameters, read once into SI, from either form:
//  - Chrono's corpus form (generic/tire/MagicFormula{52,61,62}_Parameters.json):
//    "Mass", "Inertia", "Friction" and the property file's sections inline
//    as JSON objects ("MDI_HEADER", "UNITS", "MODEL", "DIMENSION", ...,
//    "ALIGNING_COEFFICIENTS"), keyed by the .tir names;
//  - a TNO property file named by "TIR Specification File" (Chrono's MFTire
//    JSON key, release 8) with "Mass", "Inertia", "Coefficient of Friction".
// Both are read by the .tir reader (tir_file.h), [UNITS] converted, into the
// named MF 6.1 coefficients (mf_model.h).
#pragma once

#include "mf_model.h"
#include "tir_params.h"
#include "tire_contact.h"

#include "motive/plugin_api/config.h"
#include "motive/plugin_api/manifest.h"

#include <span>
#include <string>
#include <vector>

namespace motive::plugins::mf_tire {

using TireSide = tire_common::TireSide;  // TYRESIDE (tir_params.h)

struct Params {
  double mass = 0;              // kg
  Vec3 inertia = Vec3::Zero();  // kg m^2, spindle axes
  double mu0 = 1;               // friction of the road the coefficients were measured on
  double width = 0;             // m
  int fittyp = 0;               // FITTYP: 5/6 MF 5.2 data, 61, 62

  mf61::Coefficients coefficients;
  double pressure = 0;  // inflation pressure the tire runs at, Pa (INFLPRES or Motive's key)
  tire_common::VerticalLoad vertical;
  bool combined = true;  // USE_MODE's last digit 3: pure slip

  // contact-patch slip states: relaxation lengths from the carcass
  // stiffnesses ([STRUCTURAL], MF 6.1), the 5.2 PTX/PTY, or fixed
  enum class Relaxation { Structural, Pac2002, Fixed } relaxation = Relaxation::Fixed;
  double Cx = 0, Cy = 0;                 // LONGITUDINAL_, LATERAL_STIFFNESS, N/m
  double PCFX1 = 0, PCFX2 = 0, PCFX3 = 0, PCFY1 = 0, PCFY2 = 0, PCFY3 = 0;
  double PTX1 = 0, PTX2 = 0, PTX3 = 0, PTY1 = 0, PTY2 = 0;
  double vx_low = 1;  // VXLOW, m/s
  TireSide measured_side = TireSide::Left;  // TYRESIDE

  std::string source;
  std::vector<std::string> warnings;
};

std::span<const motive_param> parameter_description();

// Reads and checks `node`; throws ConfigError naming file, line, key.
Params read_params(const ConfigValue& node, const std::vector<std::string>& data_path);

// From a property file alone (tests, tools); mass and inertia 0.
Params read_tir(const std::string& path);

// Relaxation lengths of the slip states at load Fz (MF 6.1: sigma = K / C,
// the slip stiffness over the carcass stiffness, Pacejka 2012 sec. 7.2 and
// the MF-Tyre 6.1 carcass stiffness 1 + PCFX1 dfz + PCFX2 dfz^2, 1 + PCFX3 dpi;
// MF 5.2: the PTX/PTY formulas of PAC2002); m.
struct Relaxation {
  double sigma_kappa = 0, sigma_alpha = 0;
};
Relaxation relaxation_lengths(const Params& p, double Fz, const mf61::Detail& d);

}  // namespace motive::plugins::mf_tire
