// Chrono's "Contact Material" object of the tracked-vehicle files (wheels,
// sprockets, shoes), read into the kernel's ContactMaterial.
//
//   "Contact Material": {
//     "Coefficient of Friction": 0.4, "Coefficient of Restitution": 0.75,
//     "Properties":   { "Young Modulus": 1e7, "Poisson Ratio": 0.3 },
//     "Coefficients": { "Normal Stiffness": 2e5, "Normal Damping": 40,
//                       "Tangential Stiffness": 2e5, "Tangential Damping": 20 } }
//
// Key meanings and defaults: Chrono ChContactMaterialData and
// ReadMaterialInfoJSON (release 9/10): friction and restitution required,
// "Properties" default E = 2e7 Pa, nu = 0.3.  Chrono's SMC system derives
// the penalty stiffness and damping from the Properties by default
// (ChSystemSMC::UseMaterialProperties(true)); the explicit "Coefficients"
// apply only when a system turns that off, which Motive's kernel does not
// offer: they are read, range-checked and kept, not used.
//
// Usage in a template's description and constructor:
//   object("Contact Material", tracks::kContactMaterialParams, "...")
//   params.material = tracks::read_contact_material(require(config, "Contact Material"), "");
#pragma once

#include "motive/kernel/contact.h"
#include "motive/plugin_api/config.h"
#include "motive/plugin_api/params.h"

#include <string>

namespace motive::plugins::tracks {

inline constexpr motive_param kContactMaterialProperties[] = {
    param::number("Young Modulus", "Pa", "Young's modulus, for the smooth contact's stiffness").greater_than(0).optional("2e7"),
    param::number("Poisson Ratio", "-", "Poisson's ratio").at_least(0).less_than(0.5).optional("0.3"),
};

inline constexpr motive_param kContactMaterialCoefficients[] = {
    param::number("Normal Stiffness", "N/m", "Chrono's explicit SMC normal stiffness").at_least(0).optional("2e5"),
    param::number("Normal Damping", "N s/m", "Chrono's explicit SMC normal damping").at_least(0).optional("40"),
    param::number("Tangential Stiffness", "N/m", "Chrono's explicit SMC tangential stiffness").at_least(0).optional("2e5"),
    param::number("Tangential Damping", "N s/m", "Chrono's explicit SMC tangential damping").at_least(0).optional("20"),
};

inline constexpr motive_param kContactMaterialParams[] = {
    param::number("Coefficient of Friction", "-", "Coulomb friction coefficient").at_least(0),
    param::number("Coefficient of Restitution", "-", "normal restitution").at_least(0).at_most(1),
    param::object("Properties", kContactMaterialProperties, "elastic data the contact stiffness derives from").optional(),
    param::object("Coefficients", kContactMaterialCoefficients,
                  "explicit penalty coefficients; read, not used (Chrono uses them only when its SMC system is told "
                  "not to use the material properties)")
        .optional(),
};

// Chrono's ChContactMaterialData as read from a file.
struct ContactMaterialData {
  ContactMaterial material;  // friction, restitution, E, nu: what the kernel uses
  double normal_stiffness = 2e5;      // N/m, "Coefficients" (not used by the kernel)
  double normal_damping = 40;         // N s/m
  double tangential_stiffness = 2e5;  // N/m
  double tangential_damping = 20;     // N s/m
};

// Reads the "Contact Material" object `node`; throws ConfigError naming the
// key for a value out of range, `context` appended ("" from a factory: the
// registry adds the template's label).  The kernel material uses Chrono's SMC tangential law
// (FrictionLaw::SmcOneStep), as Chrono's tracked vehicles run in an SMC
// system.
ContactMaterialData read_contact_material(const ConfigValue& node, const std::string& context);

}  // namespace motive::plugins::tracks
