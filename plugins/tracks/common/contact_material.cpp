#include "contact_material.h"

#include <cmath>

namespace motive::plugins::tracks {

namespace {

// the value of node[key], or `fallback`, checked against [lo, hi) or [lo, hi]
double number_in(const ConfigValue& node, const std::string& key, double fallback, double lo, double hi,
                 bool open_hi, bool open_lo, const std::string& expected, const std::string& context) {
  const ConfigValue* v = node.find(key);
  if (!v) return fallback;
  const double x = read_number(node, key);
  const bool ok = std::isfinite(x) && (open_lo ? x > lo : x >= lo) && (open_hi ? x < hi : x <= hi);
  if (!ok) throw ConfigError(v->where, "expected " + expected + ", got " + v->describe() + context);
  return x;
}

}  // namespace

ContactMaterialData read_contact_material(const ConfigValue& node, const std::string& context) {
  constexpr double inf = INFINITY;
  ContactMaterialData d;
  ContactMaterial& m = d.material;
  if (!node.is_object()) throw ConfigError(node.where, "expected a Contact Material object, got " + node.describe() + context);
  if (!node.find("Coefficient of Friction"))
    throw ConfigError(node.where, "missing \"Coefficient of Friction\"" + context);
  if (!node.find("Coefficient of Restitution"))
    throw ConfigError(node.where, "missing \"Coefficient of Restitution\"" + context);
  m.friction = number_in(node, "Coefficient of Friction", 0, 0, inf, false, false, "a number >= 0", context);
  m.restitution = number_in(node, "Coefficient of Restitution", 0, 0, 1, false, false, "a number in [0, 1]", context);
  m.young_modulus = 2e7;
  m.poisson_ratio = 0.3;
  if (const ConfigValue* p = node.find("Properties")) {
    m.young_modulus = number_in(*p, "Young Modulus", 2e7, 0, inf, false, true, "a number > 0 Pa", context);
    m.poisson_ratio = number_in(*p, "Poisson Ratio", 0.3, 0, 0.5, true, false, "a number in [0, 0.5)", context);
  }
  if (const ConfigValue* c = node.find("Coefficients")) {
    d.normal_stiffness = number_in(*c, "Normal Stiffness", 2e5, 0, inf, false, false, "a number >= 0 N/m", context);
    d.normal_damping = number_in(*c, "Normal Damping", 40, 0, inf, false, false, "a number >= 0 N s/m", context);
    d.tangential_stiffness =
        number_in(*c, "Tangential Stiffness", 2e5, 0, inf, false, false, "a number >= 0 N/m", context);
    d.tangential_damping = number_in(*c, "Tangential Damping", 20, 0, inf, false, false, "a number >= 0 N s/m", context);
  }
  // Chrono's SMC default tangential law (ChDefaultContactForceTorqueSMC)
  m.friction_law = FrictionLaw::SmcOneStep;
  return d;
}

}  // namespace motive::plugins::tracks
