#include "fiala_params.h"

#include "config_problems.h"

#include "motive/plugin_api/params.h"

#include <cmath>
#include <optional>
#include <string>

namespace motive::plugins::fiala_tire {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [Tire FialaTire]";

constexpr motive_param kFiala[] = {
    number("Unloaded Radius", "m", "radius of the unloaded tire").greater_than(0),
    number("Width", "m", "section width (contact patch); in the steady-state model's Mz also the moment's "
           "length W (trail W / 3 at zero slip), as Chrono's Fiala files were fitted").greater_than(0),
    number("Vertical Stiffness", "N/m", "linear radial stiffness, when no curve is given")
        .greater_than(0).optional(),
    table("Vertical Curve Data", "m -> N", "radial force over deflection; has precedence").optional(),
    number("Vertical Damping", "N s/m", "radial damping").at_least(0),
    number("Rolling Resistance", "m or -",
           "steady state: the lever arm RR of My = -RR Fz sgn(omega), in m (ADAMS Fiala, Chrono's "
           "ChFialaTire); relaxation: a coefficient fr, My = -fr Fz r_e sgn(omega)").at_least(0),
    number("CSLIP", "N", "longitudinal slip stiffness dFx/dkappa").greater_than(0),
    number("CALPHA", "N/rad", "cornering stiffness dFy/dalpha").greater_than(0),
    number("UMIN", "", "friction at full slip").greater_than(0),
    number("UMAX", "", "friction at zero slip").greater_than(0),
    number("X Relaxation Length", "m", "longitudinal relaxation length; used only with \"Slip Model\": "
           "\"relaxation\" (raised to 0.05 m), where it is required; Chrono's ChFialaTire ignores it")
        .at_least(0).optional(),
    number("Y Relaxation Length", "m", "lateral relaxation length; used only with \"Slip Model\": "
           "\"relaxation\" (raised to 0.05 m), where it is required; Chrono's ChFialaTire ignores it")
        .at_least(0).optional(),
};

constexpr motive_param kParams[] = {
    number("Mass", "kg", "tire mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of inertia, spin axis y"),
    number("Coefficient of Friction", "", "friction of the road the data were measured on")
        .greater_than(0).optional("0.8"),
    object("Fiala Parameters", kFiala, "the Fiala model's coefficients (ADAMS names)"),
    string("Contact Method", "\"single point\" or \"four point\" (Motive's key)").optional("single point"),
    string("Slip Model",
           "Motive's key: \"steady state\" (Chrono::Vehicle's ChFialaTire, release 10: Fx and Fy each from its "
           "own kinematic slip, no lag, Mz = U Fz W (1 - H) H^3 sgn(alpha)) or \"relaxation\" (opt-in: the "
           "combined-slip brush model on slip states with the relaxation lengths, Mz from the half contact "
           "length; a spring at stand-still)").optional("steady state"),
    any("Visualization", "meshes for display; not used by the simulation").optional(),
};

using Problems = tire_common::ConfigProblems;

// The number under `key`, > 0 (or >= 0 when !strict), or `fallback` and a
// problem when missing (if required) or out of range.
double number_or(const ConfigValue& node, const std::string& key, bool required, bool strict,
                 const std::string& unit, double fallback, Problems& p) {
  return tire_common::nonnegative_at(node, key, required, strict, unit, p).value_or(fallback);
}

}  // namespace

tire_common::VerticalLoad Params::vertical_load() const {
  if (!vertical_curve.empty()) return tire_common::VerticalLoad(vertical_curve, vertical_damping);
  return tire_common::VerticalLoad(vertical_stiffness, vertical_damping);
}

std::span<const motive_param> parameter_description() { return kParams; }

Params read_params(const ConfigValue& node) {
  Problems p(kContext);
  Params out;
  out.mass = number_or(node, "Mass", true, true, "kg", 1, p);
  tire_common::inertia_at(node, "Inertia", out.inertia, p);
  out.mu0 = number_or(node, "Coefficient of Friction", false, true, "", 0.8, p);
  if (const ConfigValue* m = node.find("Slip Model")) {
    if (m->is_string() && m->string() == "steady state")
      out.slip_model = SlipModel::SteadyState;
    else if (m->is_string() && m->string() == "relaxation")
      out.slip_model = SlipModel::Relaxation;
    else
      p.add(m->where, "expected \"steady state\" or \"relaxation\", got " + m->describe());
  }

  if (const ConfigValue* f = tire_common::object_at(node, "Fiala Parameters", p)) {
    out.unloaded_radius = number_or(*f, "Unloaded Radius", true, true, "m", 0.5, p);
    out.width = number_or(*f, "Width", true, true, "m", 0.2, p);
    if (const ConfigValue* curve = f->find("Vertical Curve Data")) {
      tire_common::spring_curve_at(*curve, out.vertical_curve, p);
      // the linear key may stand beside the table; it must still be sane
      out.vertical_stiffness = number_or(*f, "Vertical Stiffness", false, true, "N/m", 0, p);
    } else {
      out.vertical_stiffness = number_or(*f, "Vertical Stiffness", true, true, "N/m", 1, p);
    }
    out.vertical_damping = number_or(*f, "Vertical Damping", true, false, "N s/m", 0, p);
    out.rolling_resistance = number_or(*f, "Rolling Resistance", true, false, "", 0, p);
    fiala::Coefficients& c = out.coefficients;
    c.C_kappa = number_or(*f, "CSLIP", true, true, "N", 1, p);
    c.C_alpha = number_or(*f, "CALPHA", true, true, "N/rad", 1, p);
    c.mu_min = number_or(*f, "UMIN", true, true, "", 0.8, p);
    c.mu_max = number_or(*f, "UMAX", true, true, "", 0.8, p);
    if (c.mu_min > c.mu_max)
      if (const ConfigValue* v = f->find("UMIN"))
        p.add(v->where, "expected UMIN <= UMAX " + std::to_string(c.mu_max) + ", got " + v->describe());
    // Chrono reads no relaxation length; the opt-in transient model needs both
    const bool relaxed = out.slip_model == SlipModel::Relaxation;
    out.sigma_kappa = number_or(*f, "X Relaxation Length", relaxed, false, "m", 0, p);
    out.sigma_alpha = number_or(*f, "Y Relaxation Length", relaxed, false, "m", 0, p);
  }
  p.throw_if_any();
  return out;
}

}  // namespace motive::plugins::fiala_tire
