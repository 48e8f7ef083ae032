#include "pac89_params.h"

#include "motive/plugin_api/params.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins::pac89_tire {

namespace {

using namespace motive::param;

// (the registry adds " [Tire Pac89Tire]" to every message)

constexpr motive_param kDesign[] = {
    number("Unloaded Radius", "m", "radius of the unloaded tire").greater_than(0),
    number("Width", "m", "section width").greater_than(0),
    number("Vertical Stiffness", "N/m", "linear radial stiffness (when no curve is given)").greater_than(0)
        .optional(),
    number("Vertical Damping", "N s/m", "radial damping").at_least(0),
    table("Vertical Curve Data", "m -> N", "radial force over deflection; takes priority over the stiffness")
        .optional(),
    number("Lateral Stiffness", "N/m", "lateral carcass stiffness: sigma_alpha = C_alpha / it").greater_than(0)
        .optional(),
    number("Rolling Resistance", "", "My = -fr Fz r0").at_least(0).optional("0"),
};

constexpr motive_param kParams[] = {
    number("Mass", "kg", "tire mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of inertia, spindle axes"),
    number("Coefficient of Friction", "", "friction of the road the coefficients were measured on")
        .greater_than(0).optional("0.8"),
    object("Design Parameters", kDesign, "geometry, vertical and carcass stiffness"),
    any("Lateral Coefficients", "a0..a13 (SAE 890087; Fz in kN, angles in degrees)"),
    any("Longitudinal Coefficients", "b0..b10 (slip in percent)"),
    any("Aligning Coefficients", "c0..c17"),
    string("Contact Method", "\"single point\" or \"four point\" (Motive's key)").optional("single point"),
    string("Slip Curve",
           "\"chrono\": as Chrono::Vehicle's ChPac89Tire (release 9/10), kappa limited to [-1, 1], the slip "
           "angle to +-(pi/2 - 0.001), the camber to +-3 deg and the shifted slip angle alpha + Sh of Fy, Mz to "
           "+-89.5 deg; \"full\" (Motive's key): no limits, the curves at the slips as they come")
        .optional("chrono"),
    any("Visualization", "meshes for display; not used by the simulation").optional(),
};

struct Problems {
  std::vector<std::string> lines;
  void add(const SourceLocation& where, const std::string& what) {
    lines.push_back(where.to_string() + ": " + what);
  }
  void throw_if_any(const SourceLocation& where) const {
    if (lines.empty()) return;
    std::ostringstream out;
    for (std::size_t i = 0; i < lines.size(); ++i) out << (i ? "\n" : "") << lines[i];
    throw ConfigError(where, "invalid Pac89Tire parameters:\n" + out.str());
  }
};

std::optional<double> number_at(const ConfigValue& node, const std::string& key, bool required, double lo,
                                bool exclusive, const std::string& expected, Problems& p) {
  const ConfigValue* v = node.find(key);
  if (!v) {
    if (required) p.add(node.where, "missing required key \"" + key + "\": expected " + expected);
    return std::nullopt;
  }
  if (!v->is_number() || !std::isfinite(v->number) || (exclusive ? v->number <= lo : v->number < lo)) {
    p.add(v->where, "expected " + expected + ", got " + v->describe());
    return std::nullopt;
  }
  return v->number;
}

// coefficients named <letter>0..<letter>(n-1); every one required (the files give all)
template <std::size_t N>
void read_group(const ConfigValue& root, const char* group, char letter, double (&out)[N], Problems& p) {
  const ConfigValue* g = root.find(group);
  if (!g || !g->is_object()) {
    p.add(g ? g->where : root.where, std::string(g ? "expected an object for \"" : "missing required key \"") +
                                         group + "\"");
    return;
  }
  for (std::size_t i = 0; i < N; ++i) {
    const std::string key = std::string(1, letter) + std::to_string(i);
    out[i] = number_at(*g, key, true, -INFINITY, false, "a number", p).value_or(0);
  }
}

}  // namespace

std::span<const motive_param> parameter_description() { return kParams; }

Params read_params(const ConfigValue& node) {
  Problems p;
  Params out;
  out.mass = number_at(node, "Mass", true, 0, true, "a number > 0 kg", p).value_or(1);
  if (const ConfigValue* in = node.find("Inertia")) {
    bool ok = in->is_array() && in->elements().size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) ok = in->elements()[i].is_number() && in->elements()[i].number > 0;
    if (ok) out.inertia = Vec3(in->elements()[0].number, in->elements()[1].number, in->elements()[2].number);
    else p.add(in->where, "expected three numbers > 0 kg m^2, got " + in->describe());
  } else {
    p.add(node.where, "missing required key \"Inertia\": expected three numbers > 0 kg m^2");
  }
  out.mu0 = number_at(node, "Coefficient of Friction", false, 0, true, "a number > 0", p).value_or(0.8);

  const ConfigValue* d = node.find("Design Parameters");
  if (!d || !d->is_object()) {
    p.add(d ? d->where : node.where, "expected an object \"Design Parameters\"");
  } else {
    out.unloaded_radius = number_at(*d, "Unloaded Radius", true, 0, true, "a number > 0 m", p).value_or(1);
    out.width = number_at(*d, "Width", true, 0, true, "a number > 0 m", p).value_or(0.2);
    const double damping = number_at(*d, "Vertical Damping", true, 0, false, "a number >= 0 N s/m", p).value_or(0);
    out.lateral_stiffness = number_at(*d, "Lateral Stiffness", false, 0, true, "a number > 0 N/m", p).value_or(0);
    out.rolling_resistance = number_at(*d, "Rolling Resistance", false, 0, false, "a number >= 0", p).value_or(0);
    if (const ConfigValue* curve = d->find("Vertical Curve Data")) {
      try {
        out.vertical = tire_common::VerticalLoad(read_table(*d, "Vertical Curve Data"), damping);
      } catch (const std::exception&) {
        p.add(curve->where, "expected a table [[deflection m, force N], ...] rising with deflection, got " +
                                curve->to_json());
      }
    } else if (const auto k = number_at(*d, "Vertical Stiffness", true, 0, true, "a number > 0 N/m (or a "
                                        "\"Vertical Curve Data\" table)", p)) {
      out.vertical = tire_common::VerticalLoad(*k, damping);
    }
  }
  if (const ConfigValue* curve = node.find("Slip Curve")) {
    if (curve->is_string() && (curve->string() == "chrono" || curve->string() == "full"))
      out.chrono_limits = curve->string() == "chrono";
    else
      p.add(curve->where, "expected \"chrono\" or \"full\", got " + curve->describe());
  }
  read_group(node, "Lateral Coefficients", 'a', out.coefficients.a, p);
  read_group(node, "Longitudinal Coefficients", 'b', out.coefficients.b, p);
  read_group(node, "Aligning Coefficients", 'c', out.coefficients.c, p);
  // the shape factors and a4 divide
  if (const ConfigValue* g = node.find("Lateral Coefficients"); g && g->is_object()) {
    if (const ConfigValue* a4 = g->find("a4"); a4 && a4->is_number() && a4->number == 0)
      p.add(a4->where, "expected a4 != 0 (BCD = a3 sin(2 atan(Fz / a4))), got 0");
    if (const ConfigValue* a0 = g->find("a0"); a0 && a0->is_number() && !(a0->number > 0))
      p.add(a0->where, "expected a shape factor a0 > 0, got " + a0->describe());
  }
  if (const ConfigValue* g = node.find("Longitudinal Coefficients"); g && g->is_object())
    if (const ConfigValue* b0 = g->find("b0"); b0 && b0->is_number() && !(b0->number > 0))
      p.add(b0->where, "expected a shape factor b0 > 0, got " + b0->describe());
  p.throw_if_any(node.where);
  return out;
}

}  // namespace motive::plugins::pac89_tire
