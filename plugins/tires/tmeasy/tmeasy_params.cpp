#include "tmeasy_params.h"

#include "config_problems.h"

#include "motive/plugin_api/params.h"

#include <cmath>
#include <optional>
#include <vector>

namespace motive::plugins::tmeasy_tire {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [Tire TMeasyTire]";

constexpr motive_param kDesign[] = {
    number("Unloaded Radius [m]", "m", "radius of the unloaded tire").greater_than(0),
    number("Mass [kg]", "kg", "tire mass").greater_than(0),
    vector3("Inertia [kg.m2]", "kg m^2", "principal moments of inertia, spindle axes"),
    number("Width [m]", "m", "section width").greater_than(0),
    number("Rim Radius [m]", "m", "rim radius").greater_than(0),
    number("Roundness of Cross Section", "", "0 rectangular .. 1 round; not used on flat roads")
        .at_least(0).at_most(1).optional("0"),
};

constexpr motive_param kVertical[] = {
    number("Nominal Vertical Force [N]", "N", "the load Fz_nom the characteristics refer to").greater_than(0),
    number("Maximum Vertical Force [N]", "N", "load beyond which the characteristics stay constant")
        .greater_than(0).optional("3.5 x nominal"),
    number("Vertical Tire Stiffness [N/m]", "N/m", "linear radial stiffness").greater_than(0).optional(),
    table("Tire Spring Curve Data", "m -> N", "radial force over deflection; fitted by a1 dz + a2 dz^2")
        .optional(),
    number("Vertical Tire Damping [Ns/m]", "N s/m", "radial damping").at_least(0),
    number("Tire Bottoming Radius [m]", "m", "radius at which the rim bottoms").greater_than(0).optional(),
    number("Tire Bottoming Stiffness [N/m]", "N/m", "stiffness once bottomed").at_least(0).optional(),
};
constexpr motive_param kLongitudinal[] = {
    numbers("Initial Slopes dFx/dsx [N]", "N", "dF0x at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Maximum Fx Load [N]", "N", "FMx at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Sliding Fx Load [N]", "N", "FSx at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Slip sx at Maximum Fx", "", "sMx at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Slip sx where sliding begins", "", "sSx at [Fz_nom, 2 Fz_nom]").greater_than(0),
};
constexpr motive_param kLateral[] = {
    numbers("Initial Slopes dFy/dsy [N]", "N", "dF0y at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Maximum Fy Load [N]", "N", "FMy at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Sliding Fy Load [N]", "N", "FSy at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Slip sy at Maximum Fy", "", "sMy at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Slip sy where sliding begins", "", "sSy at [Fz_nom, 2 Fz_nom]").greater_than(0),
};
constexpr motive_param kAligning[] = {
    numbers("Normalized Trail at Zero Slip sy", "", "n0/L at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Slip sy where Trail Changes Sign", "", "sy0 at [Fz_nom, 2 Fz_nom]").greater_than(0),
    numbers("Slip sy where Trail Tends to Zero", "", "syE at [Fz_nom, 2 Fz_nom]").greater_than(0),
};
constexpr motive_param kCoefficients[] = {
    object("Vertical", kVertical, "radial spring and damper"),
    object("Longitudinal", kLongitudinal, "longitudinal force characteristic"),
    object("Lateral", kLateral, "lateral force characteristic"),
    object("Aligning", kAligning, "pneumatic trail"),
};

constexpr motive_param kParams[] = {
    object("Design", kDesign, "tire geometry and mass"),
    number("Coefficient of Friction", "", "road friction the characteristics were measured on").greater_than(0),
    number("Rolling Resistance Coefficient", "", "My = fr Fz r").at_least(0).optional("0.015"),
    number("Rolling Resistance Coefficients", "", "spelling of some corpus files; same meaning")
        .at_least(0).optional(),
    string("Vehicle Type", "\"Truck\" or \"Passenger\": the estimation pattern").optional(),
    integer("Load Index", "payload by ISO 4000 load index (estimation)").at_least(0).at_most(279).optional(),
    number("Maximum Bearing Capacity [N]", "N", "payload (estimation, when no load index)")
        .greater_than(0).optional(),
    number("Inflation Pressure Design [Pa]", "Pa", "pressure the payload refers to (estimation)")
        .greater_than(0).optional(),
    number("Inflation Pressure Use [Pa]", "Pa", "pressure in use (estimation)").greater_than(0).optional(),
    object("Parameters", kCoefficients, "the TMeasy coefficients; without them they are estimated")
        .optional(),
    any("Visualization", "meshes for display; not used by the simulation").optional(),
};

using tire_common::number_at;
using tire_common::object_at;
using tire_common::pair_at;
using Problems = tire_common::ConfigProblems;

double positive(const ConfigValue& node, const std::string& key, const std::string& unit, Problems& p) {
  return number_at(node, key, true, 0, true, "a number > 0" + (unit.empty() ? "" : " " + unit), p).value_or(1);
}

void read_design(const ConfigValue& root, Params& out, Problems& p) {
  const ConfigValue* d = object_at(root, "Design", p);
  if (!d) return;
  out.unloaded_radius = positive(*d, "Unloaded Radius [m]", "m", p);
  out.mass = positive(*d, "Mass [kg]", "kg", p);
  out.width = positive(*d, "Width [m]", "m", p);
  out.rim_radius = positive(*d, "Rim Radius [m]", "m", p);
  out.roundness = number_at(*d, "Roundness of Cross Section", false, 0, false, "a number in [0, 1]", p).value_or(0);
  if (const ConfigValue* r = d->find("Rim Radius [m]"); r && r->is_number() && r->number >= out.unloaded_radius &&
                                                          out.unloaded_radius > 0)
    p.add(r->where, "expected a rim radius < the unloaded radius " + std::to_string(out.unloaded_radius) +
                        " m, got " + r->describe());
  tire_common::inertia_at(*d, "Inertia [kg.m2]", out.inertia, p);
}

// Least squares Fz = a1 dz + a2 dz^2 through the curve's points.
void fit_spring(const ConfigValue& curve, tmeasy::Vertical& v, Problems& p) {
  const std::string expected = "a table [[deflection m, force N], ...] with increasing deflection and force";
  double s2 = 0, s3 = 0, s4 = 0, sf1 = 0, sf2 = 0, dmax = 0, last_d = -1, last_f = -1;
  bool ok = curve.is_array() && curve.elements().size() >= 2;
  for (const ConfigValue& row : curve.elements()) {
    if (!ok) break;
    ok = row.is_array() && row.elements().size() == 2 && row.elements()[0].is_number() && row.elements()[1].is_number();
    if (!ok) break;
    const double d = row.elements()[0].number, f = row.elements()[1].number;
    ok = d > last_d && f >= last_f && d >= 0;
    last_d = d, last_f = f, dmax = std::max(dmax, d);
    s2 += d * d, s3 += d * d * d, s4 += d * d * d * d, sf1 += d * f, sf2 += d * d * f;
  }
  const double det = s2 * s4 - s3 * s3;
  if (ok && det > 0) {
    v.a1 = (sf1 * s4 - sf2 * s3) / det;
    v.a2 = (s2 * sf2 - s3 * sf1) / det;
  } else if (ok && s2 > 0) {
    v.a1 = sf1 / s2, v.a2 = 0;
  }
  // the fitted stiffness a1 + 2 a2 dz must stay positive over the data
  if (!ok || !(v.a1 > 0) || !(v.a1 + 2 * v.a2 * dmax > 0))
    p.add(curve.where, "expected " + expected + " (a stiffening or linear spring), got " + curve.to_json());
}

void read_coefficients(const ConfigValue& params, Params& out, Problems& p) {
  tmeasy::Coefficients& c = out.coefficients;
  if (const ConfigValue* v = object_at(params, "Vertical", p)) {
    c.Fz_nom = positive(*v, "Nominal Vertical Force [N]", "N", p);
    c.Fz_max = number_at(*v, "Maximum Vertical Force [N]", false, 0, true, "a number > 0 N", p)
                   .value_or(3.5 * c.Fz_nom);
    if (const ConfigValue* curve = v->find("Tire Spring Curve Data")) {
      fit_spring(*curve, out.vertical, p);
    } else {
      out.vertical.a1 = positive(*v, "Vertical Tire Stiffness [N/m]", "N/m", p);
    }
    out.vertical.damping =
        number_at(*v, "Vertical Tire Damping [Ns/m]", true, 0, false, "a number >= 0 N s/m", p).value_or(0);
    out.vertical.r_bottom =
        number_at(*v, "Tire Bottoming Radius [m]", false, 0, true, "a number > 0 m", p).value_or(0);
    out.vertical.k_bottom =
        number_at(*v, "Tire Bottoming Stiffness [N/m]", false, 0, false, "a number >= 0 N/m", p).value_or(0);
  }
  const auto curve = [&](const char* group, const char* dir, tmeasy::Curve (&k)[2]) {
    const ConfigValue* g = object_at(params, group, p);
    if (!g) return;
    const std::string s = dir;
    double dF0[2] = {1, 1}, FM[2] = {1, 1}, FS[2] = {1, 1}, sM[2] = {1, 1}, sS[2] = {2, 2};
    pair_at(*g, "Initial Slopes dF" + s + "/ds" + s + " [N]", "N", dF0, p);
    pair_at(*g, "Maximum F" + s + " Load [N]", "N", FM, p);
    pair_at(*g, "Sliding F" + s + " Load [N]", "N", FS, p);
    pair_at(*g, "Slip s" + s + " at Maximum F" + s, "", sM, p);
    pair_at(*g, "Slip s" + s + " where sliding begins", "", sS, p);
    for (int i = 0; i < 2; ++i) k[i] = {dF0[i], sM[i], FM[i], sS[i], FS[i]};
    if (sS[0] <= sM[0] || sS[1] <= sM[1])
      p.add(g->where, "expected the slip where sliding begins > the slip at the maximum, got " +
                          std::to_string(sS[0]) + ", " + std::to_string(sS[1]) + " against " +
                          std::to_string(sM[0]) + ", " + std::to_string(sM[1]));
  };
  curve("Longitudinal", "x", c.x);
  curve("Lateral", "y", c.y);
  if (const ConfigValue* a = object_at(params, "Aligning", p)) {
    double n0[2] = {1, 1}, sy0[2] = {1, 1}, syE[2] = {2, 2};
    pair_at(*a, "Normalized Trail at Zero Slip sy", "", n0, p);
    pair_at(*a, "Slip sy where Trail Changes Sign", "", sy0, p);
    pair_at(*a, "Slip sy where Trail Tends to Zero", "", syE, p);
    for (int i = 0; i < 2; ++i) c.trail[i] = {n0[i], sy0[i], syE[i]};
    if (syE[0] <= sy0[0] || syE[1] <= sy0[1])
      p.add(a->where, "expected the slip where the trail tends to zero > the slip where it changes sign");
  }
  out.source = "Parameters";
}

void estimate_coefficients(const ConfigValue& root, Params& out, Problems& p) {
  const ConfigValue* type = root.find("Vehicle Type");
  tmeasy::EstimateInput in;
  in.family = tire_common::read_tire_family(root, p);
  const std::optional<double> load = tire_common::read_payload(root, out.source, p);
  // an invalid bearing capacity (reported) still lets the rest be checked
  if (!load && (root.find("Load Index") || !root.find("Maximum Bearing Capacity [N]"))) return;
  in.max_load = load.value_or(0);
  out.source += type && type->is_string() ? " (" + type->string() + ")" : "";
  in.width = out.width;
  in.aspect_ratio = (out.unloaded_radius - out.rim_radius) / out.width;
  in.p_design = number_at(root, "Inflation Pressure Design [Pa]", false, 0, true, "a number > 0 Pa", p).value_or(1);
  in.p_use = number_at(root, "Inflation Pressure Use [Pa]", false, 0, true, "a number > 0 Pa", p).value_or(1);
  in.tire_mass = out.mass;
  in.mu0 = out.coefficients.mu0;
  in.rolling_resistance = out.coefficients.rolling_resistance;
  const tmeasy::Estimate e = tmeasy::estimate(in);
  out.coefficients = e.coefficients;
  out.vertical.a1 = e.stiffness;
  out.vertical.a2 = 0;
  out.vertical.damping = e.damping;
}

}  // namespace

std::span<const motive_param> parameter_description() { return kParams; }

Params read_params(const ConfigValue& node) {
  Problems p(kContext);
  Params out;
  read_design(node, out, p);
  out.coefficients.mu0 =
      number_at(node, "Coefficient of Friction", true, 0, true, "a number > 0", p).value_or(0.8);
  const char* rr_key = node.find("Rolling Resistance Coefficient") ? "Rolling Resistance Coefficient"
                                                                    : "Rolling Resistance Coefficients";
  out.coefficients.rolling_resistance =
      number_at(node, rr_key, false, 0, false, "a number >= 0", p).value_or(0.015);
  if (const ConfigValue* params = node.find("Parameters")) {
    if (params->is_object()) read_coefficients(*params, out, p);
    else p.add(params->where, "expected an object, got " + params->describe());
  } else {
    estimate_coefficients(node, out, p);
  }
  out.vertical.r0 = out.unloaded_radius;
  p.throw_if_any();
  return out;
}

}  // namespace motive::plugins::tmeasy_tire
