#include "pac02_params.h"

#include "tir_file.h"
#include "tir_params.h"

#include "motive/plugin_api/params.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

namespace motive::plugins::pac02_tire {

namespace {

using namespace motive::param;
using tire_common::Dimension;
using tire_common::TirError;
using tire_common::TirFile;
using tire_common::tire_side_named;
using tire_common::turn_slip_key;
using Problems = tire_common::TirProblems;
namespace dim = tire_common::dim;

// (the registry adds " [Tire Pac02Tire]" to every message)

constexpr motive_param kParams[] = {
    number("Mass", "kg", "tire mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of inertia, spindle axes (y the spin axis)"),
    number("Coefficient of Friction", "", "friction of the road the coefficients were measured on")
        .greater_than(0).optional("0.8"),
    string("TIR Specification File", "TNO/ADAMS PAC2002 property file (.tir), relative to the data path")
        .optional(),
    integer("Use Mode", "PAC2002 USE_MODE: 3 uncombined, 4 combined slip").optional("4"),
    string("TYRESIDE", "side the coefficients were measured on: LEFT, RIGHT or UNKNOWN (overrides the file's)")
        .optional("LEFT"),
    any("Dimension", "inline form: Unloaded Radius, Width, Aspect Ratio, Rim Radius, Rim Width (m)").optional(),
    any("Vertical", "inline form: Vertical Stiffness (N/m), Vertical Damping (N s/m), Nominal Wheel Load (N)")
        .optional(),
    any("Scaling Factors", "inline form: LFZO, LMUX, ... (default 1)").optional(),
    any("Longitudinal Coefficients", "inline form: PCX1, PDX1, ...").optional(),
    any("Lateral Coefficients", "inline form: PCY1, PDY1, ...").optional(),
    any("Aligning Coefficients", "inline form: QBZ1, QCZ1, ...").optional(),
    any("Overturning Coefficients", "inline form: QSX1..QSX3").optional(),
    any("Rolling Coefficients", "inline form: QSY1..QSY4").optional(),
    string("Contact Method", "\"single point\" or \"four point\" (Motive's key)").optional("single point"),
    string("Slip Curve",
           "\"chrono\": as Chrono::Vehicle's ChPac02Tire (release 9/10), kappa limited to [-1, 1], alpha and "
           "the Magic Formula's arguments Bx kappa, By alpha of Fx0, Fy0 to +-(pi/2 - 0.01), so past about the "
           "peak Fx0 and Fy0 stay constant; \"full\" (Motive's key): the file's whole curve, falling past the "
           "peak as fitted (the PAC2002 manual's evaluation)")
        .optional("chrono"),
    any("Visualization", "meshes for display; not used by the simulation").optional(),
};

using Member = double pac02::Coefficients::*;
struct Named {
  const char* key;
  Member member;
};
#define MOTIVE_PAC02_KEY(k) Named{#k, &pac02::Coefficients::k}
constexpr Named kCoefficients[] = {
    MOTIVE_PAC02_KEY(LFZO), MOTIVE_PAC02_KEY(LCX),  MOTIVE_PAC02_KEY(LMUX),  MOTIVE_PAC02_KEY(LEX),
    MOTIVE_PAC02_KEY(LKX),  MOTIVE_PAC02_KEY(LHX),  MOTIVE_PAC02_KEY(LVX),   MOTIVE_PAC02_KEY(LGAX),
    MOTIVE_PAC02_KEY(LCY),  MOTIVE_PAC02_KEY(LMUY), MOTIVE_PAC02_KEY(LEY),   MOTIVE_PAC02_KEY(LKY),
    MOTIVE_PAC02_KEY(LHY),  MOTIVE_PAC02_KEY(LVY),  MOTIVE_PAC02_KEY(LGAY),  MOTIVE_PAC02_KEY(LTR),
    MOTIVE_PAC02_KEY(LRES), MOTIVE_PAC02_KEY(LGAZ), MOTIVE_PAC02_KEY(LXAL),  MOTIVE_PAC02_KEY(LYKA),
    MOTIVE_PAC02_KEY(LVYKA), MOTIVE_PAC02_KEY(LS),  MOTIVE_PAC02_KEY(LSGKP), MOTIVE_PAC02_KEY(LSGAL),
    MOTIVE_PAC02_KEY(LMX),  MOTIVE_PAC02_KEY(LVMX), MOTIVE_PAC02_KEY(LMY),
    MOTIVE_PAC02_KEY(PCX1), MOTIVE_PAC02_KEY(PDX1), MOTIVE_PAC02_KEY(PDX2), MOTIVE_PAC02_KEY(PDX3),
    MOTIVE_PAC02_KEY(PEX1), MOTIVE_PAC02_KEY(PEX2), MOTIVE_PAC02_KEY(PEX3), MOTIVE_PAC02_KEY(PEX4),
    MOTIVE_PAC02_KEY(PKX1), MOTIVE_PAC02_KEY(PKX2), MOTIVE_PAC02_KEY(PKX3), MOTIVE_PAC02_KEY(PHX1),
    MOTIVE_PAC02_KEY(PHX2), MOTIVE_PAC02_KEY(PVX1), MOTIVE_PAC02_KEY(PVX2), MOTIVE_PAC02_KEY(RBX1),
    MOTIVE_PAC02_KEY(RBX2), MOTIVE_PAC02_KEY(RCX1), MOTIVE_PAC02_KEY(REX1), MOTIVE_PAC02_KEY(REX2),
    MOTIVE_PAC02_KEY(RHX1), MOTIVE_PAC02_KEY(PTX1), MOTIVE_PAC02_KEY(PTX2), MOTIVE_PAC02_KEY(PTX3),
    MOTIVE_PAC02_KEY(PCY1), MOTIVE_PAC02_KEY(PDY1), MOTIVE_PAC02_KEY(PDY2), MOTIVE_PAC02_KEY(PDY3),
    MOTIVE_PAC02_KEY(PEY1), MOTIVE_PAC02_KEY(PEY2), MOTIVE_PAC02_KEY(PEY3), MOTIVE_PAC02_KEY(PEY4),
    MOTIVE_PAC02_KEY(PKY1), MOTIVE_PAC02_KEY(PKY2), MOTIVE_PAC02_KEY(PKY3), MOTIVE_PAC02_KEY(PHY1),
    MOTIVE_PAC02_KEY(PHY2), MOTIVE_PAC02_KEY(PHY3), MOTIVE_PAC02_KEY(PVY1), MOTIVE_PAC02_KEY(PVY2),
    MOTIVE_PAC02_KEY(PVY3), MOTIVE_PAC02_KEY(PVY4), MOTIVE_PAC02_KEY(RBY1), MOTIVE_PAC02_KEY(RBY2),
    MOTIVE_PAC02_KEY(RBY3), MOTIVE_PAC02_KEY(RCY1), MOTIVE_PAC02_KEY(REY1), MOTIVE_PAC02_KEY(REY2),
    MOTIVE_PAC02_KEY(RHY1), MOTIVE_PAC02_KEY(RHY2), MOTIVE_PAC02_KEY(RVY1), MOTIVE_PAC02_KEY(RVY2),
    MOTIVE_PAC02_KEY(RVY3), MOTIVE_PAC02_KEY(RVY4), MOTIVE_PAC02_KEY(RVY5), MOTIVE_PAC02_KEY(RVY6),
    MOTIVE_PAC02_KEY(PTY1), MOTIVE_PAC02_KEY(PTY2),
    MOTIVE_PAC02_KEY(QBZ1), MOTIVE_PAC02_KEY(QBZ2), MOTIVE_PAC02_KEY(QBZ3), MOTIVE_PAC02_KEY(QBZ4),
    MOTIVE_PAC02_KEY(QBZ5), MOTIVE_PAC02_KEY(QBZ9), MOTIVE_PAC02_KEY(QBZ10), MOTIVE_PAC02_KEY(QCZ1),
    MOTIVE_PAC02_KEY(QDZ1), MOTIVE_PAC02_KEY(QDZ2), MOTIVE_PAC02_KEY(QDZ3), MOTIVE_PAC02_KEY(QDZ4),
    MOTIVE_PAC02_KEY(QDZ6), MOTIVE_PAC02_KEY(QDZ7), MOTIVE_PAC02_KEY(QDZ8), MOTIVE_PAC02_KEY(QDZ9),
    MOTIVE_PAC02_KEY(QEZ1), MOTIVE_PAC02_KEY(QEZ2), MOTIVE_PAC02_KEY(QEZ3), MOTIVE_PAC02_KEY(QEZ4),
    MOTIVE_PAC02_KEY(QEZ5), MOTIVE_PAC02_KEY(QHZ1), MOTIVE_PAC02_KEY(QHZ2), MOTIVE_PAC02_KEY(QHZ3),
    MOTIVE_PAC02_KEY(QHZ4), MOTIVE_PAC02_KEY(SSZ1), MOTIVE_PAC02_KEY(SSZ2), MOTIVE_PAC02_KEY(SSZ3),
    MOTIVE_PAC02_KEY(SSZ4), MOTIVE_PAC02_KEY(QSX1), MOTIVE_PAC02_KEY(QSX2), MOTIVE_PAC02_KEY(QSX3),
    MOTIVE_PAC02_KEY(QSY1), MOTIVE_PAC02_KEY(QSY2), MOTIVE_PAC02_KEY(QSY3), MOTIVE_PAC02_KEY(QSY4),
};
#undef MOTIVE_PAC02_KEY

// Coefficients the Magic Formula cannot do without (the rest default to 0,
// scaling factors to 1).
constexpr const char* kRequired[] = {"UNLOADED_RADIUS", "FNOMIN", "VERTICAL_DAMPING", "PCX1", "PDX1", "PKX1",
                                     "PCY1",            "PDY1",   "PKY1",             "PKY2"};

// A named-number source: a property file or the inline JSON groups.  get()
// returns the value in SI (or nullopt when absent) and throws on a value of
// the wrong type; missing() collects required keys not found.
struct Source {
  std::function<std::optional<double>(const std::string&, Dimension)> get;
  std::function<std::string(const std::string&)> missing;  // the message for a missing key
  std::function<std::string(const std::string&)> where;    // "file:line" of a present key
};

// The validity ranges ([LONG_SLIP_RANGE] ... [VERTICAL_FORCE_RANGE]) into
// the coefficients, which limit the inputs to them (pac02_model.h).  Absent:
// no limit.  A slip or camber range that does not reach past 0 on both sides
// (a braking-only fit, KPUMAX = 0) is widened to the symmetric range of its
// larger bound, with a warning: limited as it is, it would remove all force
// in the other direction.
void read_ranges(const Source& s, Params& out, Problems& p) {
  pac02::Coefficients& c = out.coefficients;
  const auto range = [&](const char* lo_key, const char* hi_key, Dimension d, double& lo, double& hi) {
    lo = s.get(lo_key, d).value_or(-HUGE_VAL);
    hi = s.get(hi_key, d).value_or(HUGE_VAL);
    if (!(lo < hi)) {
      p.add(s.where(hi_key) + ": " + hi_key + ": expected a bound > " + lo_key + " " + std::to_string(lo) + ", got " +
            std::to_string(hi));
      return;
    }
    if (lo < 0 && hi > 0) return;
    const double m = std::max(std::fabs(lo), std::fabs(hi));
    out.warnings.push_back(s.where(hi_key) + ": the range " + lo_key + " .. " + hi_key + " = " + std::to_string(lo) +
                           " .. " + std::to_string(hi) + " does not contain both signs; Pac02Tire uses -" +
                           std::to_string(m) + " .. " + std::to_string(m));
    lo = -m, hi = m;
  };
  range("KPUMIN", "KPUMAX", dim::none, c.KPUMIN, c.KPUMAX);
  range("ALPMIN", "ALPMAX", dim::angle, c.ALPMIN, c.ALPMAX);
  range("CAMMIN", "CAMMAX", dim::angle, c.CAMMIN, c.CAMMAX);
  c.FZMIN = s.get("FZMIN", dim::force).value_or(0);
  c.FZMAX = s.get("FZMAX", dim::force).value_or(HUGE_VAL);
  if (!(c.FZMIN >= 0) || !(c.FZMAX > c.FZMIN))
    p.add(s.where("FZMAX") + ": FZMIN, FZMAX: expected 0 <= FZMIN < FZMAX, got " + std::to_string(c.FZMIN) + ", " +
          std::to_string(c.FZMAX));
}

void read_from(const Source& s, Params& out, Problems& p) {
  pac02::Coefficients& c = out.coefficients;
  for (const char* key : kRequired)
    if (!s.get(key, dim::none)) p.add(s.missing(key));
  if (!p.lines.empty()) return;

  for (const Named& n : kCoefficients)
    if (const auto v = s.get(n.key, dim::none)) c.*n.member = *v;
  c.R0 = *s.get("UNLOADED_RADIUS", dim::length);
  c.Fz0 = *s.get("FNOMIN", dim::force);
  c.Vref = s.get("LONGVL", dim::speed).value_or(16.7);
  out.width = s.get("WIDTH", dim::length).value_or(0.25 * c.R0);
  out.rim_radius = s.get("RIM_RADIUS", dim::length).value_or(0);
  out.vx_low = s.get("VXLOW", dim::speed).value_or(1.0);
  read_ranges(s, out, p);
  if (const auto mode = s.get("USE_MODE", dim::none)) {
    out.combined = std::abs(static_cast<int>(*mode)) % 10 != 3;
    // ADAMS's "*-1: mirroring of tyre characteristics": Pac02Tire mirrors by
    // TYRESIDE and the side the tire is mounted on instead
    if (*mode < 0)
      out.warnings.push_back(s.where("USE_MODE") + ": USE_MODE " + std::to_string(static_cast<int>(*mode)) +
                             " < 0 (mirrored characteristics) is read as " +
                             std::to_string(std::abs(static_cast<int>(*mode))) +
                             ": Pac02Tire mirrors by TYRESIDE and the side it is mounted on");
  }

  const auto check = [&](const char* key, bool ok, const std::string& expected) {
    if (!ok) {
      const auto v = s.get(key, dim::none);
      p.add(s.where(key) + ": " + key + ": expected " + expected + ", got " + (v ? std::to_string(*v) : "nothing"));
    }
  };
  check("UNLOADED_RADIUS", c.R0 > 0, "a radius > 0");
  check("FNOMIN", c.Fz0 > 0, "a nominal load > 0");
  check("PCX1", c.PCX1 > 0, "a shape factor > 0");
  check("PCY1", c.PCY1 > 0, "a shape factor > 0");
  check("PDX1", c.PDX1 > 0, "a friction coefficient > 0");
  // the sign of PDY1 varies between fits (MF-Tyre 5.0 W-axis files give
  // PDY1 < 0 with PKY1 < 0): only its size is the friction
  check("PDY1", c.PDY1 != 0, "a friction coefficient != 0");
  check("PKY2", c.PKY2 > 0, "a load factor > 0");
  if (s.get("LFZO", dim::none)) check("LFZO", c.LFZO > 0, "a scale factor > 0");
  if (s.get("LMUY", dim::none)) check("LMUY", c.LMUY > 0, "a scale factor > 0");
  if (s.get("RIM_RADIUS", dim::none)) check("RIM_RADIUS", out.rim_radius < c.R0, "a rim radius < UNLOADED_RADIUS");

  // vertical: the deflection-load table when given, else linear; LCZ scales
  // the stiffness (PAC2002 manual, [VERTICAL])
  const double LCZ = s.get("LCZ", dim::none).value_or(1.0);
  const double damping = *s.get("VERTICAL_DAMPING", dim::damping);
  check("VERTICAL_DAMPING", damping >= 0, "a damping >= 0");
  const auto stiffness = s.get("VERTICAL_STIFFNESS", dim::stiffness);
  if (stiffness) {
    check("VERTICAL_STIFFNESS", *stiffness > 0, "a stiffness > 0");
    out.vertical = tire_common::VerticalLoad(*stiffness * LCZ, damping);
  } else {
    p.add(s.missing("VERTICAL_STIFFNESS"));
  }

  // relaxation lengths: the file's, or (none given) Pacejka's orders of
  // magnitude (sec. 7.1: sigma_alpha about the radius, sigma_kappa shorter)
  out.file_relaxation = c.PTX1 != 0 && c.PTY1 != 0;
  out.sigma_kappa_fixed = 0.5 * c.R0;
  out.sigma_alpha_fixed = c.R0;
}

Source tir_source(const TirFile& f) {
  Source s;
  s.get = [&f](const std::string& key, Dimension d) -> std::optional<double> { return f.number_or(key, d); };
  s.missing = [&f](const std::string& key) {
    const char* section = key == "UNLOADED_RADIUS"                                    ? "DIMENSION"
                          : key == "FNOMIN" || key.rfind("VERTICAL_", 0) == 0         ? "VERTICAL"
                          : key.size() == 4 && key[2] == 'X'                          ? "LONGITUDINAL_COEFFICIENTS"
                          : key.size() == 4 && key[2] == 'Y'                          ? "LATERAL_COEFFICIENTS"
                                                                                      : "";
    return f.file() + ": missing required key " + key + (*section ? std::string(" in [") + section + "]" : "");
  };
  s.where = [&f](const std::string& key) {
    const tire_common::TirEntry* e = f.find(key);
    return e ? f.where(*e) + ": [" + e->section + "]" : f.file();
  };
  return s;
}

// The inline JSON form: group and key names of Chrono's Pac02 JSON.
Source json_source(const ConfigValue& node) {
  static const std::map<std::string, std::pair<std::string, std::string>> kAliases = {
      {"UNLOADED_RADIUS", {"Dimension", "Unloaded Radius"}},
      {"WIDTH", {"Dimension", "Width"}},
      {"RIM_RADIUS", {"Dimension", "Rim Radius"}},
      {"VERTICAL_STIFFNESS", {"Vertical", "Vertical Stiffness"}},
      {"VERTICAL_DAMPING", {"Vertical", "Vertical Damping"}},
      {"FNOMIN", {"Vertical", "Nominal Wheel Load"}},
  };
  static const char* kGroups[] = {"Scaling Factors",         "Longitudinal Coefficients", "Lateral Coefficients",
                                  "Aligning Coefficients",   "Overturning Coefficients",  "Rolling Coefficients"};
  const auto find = [&node](const std::string& key) -> const ConfigValue* {
    if (const auto a = kAliases.find(key); a != kAliases.end()) {
      const ConfigValue* g = node.find(a->second.first);
      return g ? g->find(a->second.second) : nullptr;
    }
    if (key == "USE_MODE") return node.find("Use Mode");
    for (const char* group : kGroups)
      if (const ConfigValue* g = node.find(group))
        if (const ConfigValue* v = g->find(key)) return v;
    return nullptr;
  };
  Source s;
  s.get = [find](const std::string& key, Dimension) -> std::optional<double> {
    const ConfigValue* v = find(key);
    if (!v) return std::nullopt;
    if (!v->is_number() || !std::isfinite(v->number))
      throw ConfigError(v->where, key + ": expected a number, got " + v->describe());
    return v->number;  // the JSON form is SI
  };
  s.missing = [&node](const std::string& key) {
    const auto a = kAliases.find(key);
    const std::string name = a != kAliases.end() ? "\"" + a->second.first + "\"/\"" + a->second.second + "\"" : key;
    return node.where.to_string() + ": missing required key " + name;
  };
  s.where = [find, &node](const std::string& key) {
    const ConfigValue* v = find(key);
    return (v ? v->where : node.where).to_string();
  };
  return s;
}

// Keys of the PAC2002 / MF-Tyre 5.x format that Pac02Tire reads past on
// purpose: inflation pressure, turn slip, belt dynamics, the effective
// rolling radius fit, the validity ranges of loads and camber, MF 6.x
// overturning and rolling terms.  They are kept silently; any other key the
// model does not read is "unknown" and warned about.
bool known_but_not_modelled(const std::string& key) {
  static const char* kKeys[] = {
      "ASPECT_RATIO", "RIM_WIDTH", "BOTTOMING_RADIUS", "BREFF", "DREFF", "FREFF", "DYNAMIC_STIFFNESS",
      "DYNAMIC_DAMPING", "IP", "IP_NOM", "INFLATION_PRESSURE", "LGYR", "LIP",
      "LKG", "LKYG", "MBELT", "QTZ1", "PPX1", "PPX2", "PPX3", "PPX4", "PPY1", "PPY2", "PPY3", "PPY4", "QPX1", "QPZ1",
      "QPZ2", "PTX4", "PTY3", "QSX4", "QSX5", "QSX6", "QSX7", "QSX8", "QSX9", "QSX10", "QSX11", "QSY5", "QSY6",
      "QSY7", "QSY8"};
  for (const char* k : kKeys)
    if (key == k) return true;
  return false;
}

// Warnings for what the property file gives and neither Pac02Tire nor the
// format knows: kept, listed per section with their lines (turn slip apart).
void collect_unused(const TirFile& f, Params& out) {
  for (const std::string& r : f.remarks()) out.warnings.push_back(r);
  std::map<std::string, std::string> by_section;
  std::string turn_slip;
  for (const tire_common::TirEntry* e : f.unused()) {
    // file identification and model switches Motive does not need
    if (e->section == "MDI_HEADER" || e->section == "GOODYEAR" || e->section == "MODEL") continue;
    if (known_but_not_modelled(e->key)) continue;
    if (turn_slip_key(e->key)) {
      turn_slip += (turn_slip.empty() ? "" : ", ") + e->key + " (line " + std::to_string(e->line) + ")";
      continue;
    }
    std::string& list = by_section[e->section];
    list += (list.empty() ? "" : ", ") + e->key + " (line " + std::to_string(e->line) + ")";
  }
  for (const auto& [section, list] : by_section)
    out.warnings.push_back(f.file() + ": [" + section + "] unknown keys, kept but not used by Pac02Tire: " + list);
  if (!turn_slip.empty())
    out.warnings.push_back(f.file() + ": turn-slip coefficients not used (Pac02Tire evaluates the no-turn-slip "
                                      "limit, every zeta = 1): " + turn_slip);
  for (const tire_common::TirTable* t : f.unused_tables())
    // the cross-section shape and the rim's bottoming matter only to 3-D contact
    if (t->section != "SHAPE" && t->section != "BOTTOMING_CURVE")
      out.warnings.push_back(f.file() + ":" + std::to_string(t->line) + ": table [" + t->section +
                             "] kept, not used by Pac02Tire");
}

Params from_tir(const TirFile& f, const SourceLocation* where) {
  Params out;
  Problems p;
  try {
    read_from(tir_source(f), out, p);
    if (const tire_common::TirEntry* e = f.find("TYRESIDE")) {
      const std::optional<TireSide> side = e->is_text ? tire_side_named(e->text) : std::nullopt;
      if (side) out.measured_side = *side;
      else
        p.add(f.where(*e) + ": [" + e->section + "] TYRESIDE: expected 'LEFT', 'RIGHT' or 'UNKNOWN', got " +
              (e->is_text ? "'" + e->text + "'" : std::to_string(e->number)));
    }
    // a measured deflection-load table replaces the linear spring
    if (const auto rows = f.table("DEFLECTION_LOAD_CURVE", {dim::length, dim::force}); rows && p.lines.empty()) {
      std::vector<std::pair<double, double>> curve;
      bool ok = true;
      for (const auto& r : *rows) {
        ok = ok && r.size() == 2;
        if (ok) curve.emplace_back(r[0], r[1] * f.number_or("LCZ", dim::none).value_or(1.0));
      }
      if (ok) {
        try {
          out.vertical = tire_common::VerticalLoad(curve, out.vertical.damping());
        } catch (const std::invalid_argument&) {
          ok = false;
        }
      }
      if (!ok)
        p.add(f.file() + ": [DEFLECTION_LOAD_CURVE]: expected rows of two numbers (deflection, load) rising "
                         "with deflection");
    }
  } catch (const TirError& e) {
    p.add(e.what());
  }
  p.throw_if_any(where);
  collect_unused(f, out);
  out.source = f.file();
  return out;
}

}  // namespace

std::span<const motive_param> parameter_description() { return kParams; }

Params read_tir(const std::string& path) { return from_tir(TirFile::read(path), nullptr); }

Params read_params(const ConfigValue& node, const std::vector<std::string>& data_path) {
  Params out;
  if (const ConfigValue* tir = node.find("TIR Specification File")) {
    if (!tir->is_string()) throw ConfigError(tir->where, "expected a file name, got " + tir->describe());
    const std::string path = find_data_file(tir->string(), data_path, true);
    if (path.empty()) {
      std::string folders;
      for (const std::string& d : data_path) folders += (folders.empty() ? "" : ", ") + d;
      throw ConfigError(tir->where, "cannot find the property file \"" + tir->string() + "\" (searched " + folders +
                                        ")");
    }
    try {
      out = from_tir(TirFile::read(path), &tir->where);
    } catch (const TirError& e) {
      throw ConfigError(tir->where, std::string("in ") + e.what());
    }
  } else {
    Problems p;
    read_from(json_source(node), out, p);
    p.throw_if_any(&node.where);
    out.source = "inline coefficients";
  }
  if (const ConfigValue* side = node.find("TYRESIDE")) {
    const std::optional<TireSide> named = side->is_string() ? tire_side_named(side->string()) : std::nullopt;
    if (!named) throw ConfigError(side->where, "expected \"LEFT\", \"RIGHT\" or \"UNKNOWN\", got " + side->describe());
    out.measured_side = *named;
  }
  if (const ConfigValue* m = node.find("Use Mode")) {
    if (!m->is_number()) throw ConfigError(m->where, "expected 3 or 4, got " + m->describe());
    out.combined = std::abs(static_cast<int>(m->number)) % 10 != 3;
  }
  if (const ConfigValue* curve = node.find("Slip Curve")) {
    if (!curve->is_string() || (curve->string() != "chrono" && curve->string() != "full"))
      throw ConfigError(curve->where, "expected \"chrono\" or \"full\", got " + curve->describe());
    out.chrono_slip_limits = curve->string() == "chrono";
  }
  const ConfigValue& mass = require(node, "Mass");
  if (!mass.is_number() || !(mass.number > 0))
    throw ConfigError(mass.where, "expected a mass > 0 kg, got " + mass.describe());
  out.mass = mass.number;
  out.inertia = read_vec3(node, "Inertia");
  if (!(out.inertia.minCoeff() > 0))
    throw ConfigError(require(node, "Inertia").where, "expected three moments of inertia > 0 kg m^2");
  out.mu0 = read_number(node, "Coefficient of Friction", 0.8);
  if (!(out.mu0 > 0))
    throw ConfigError(require(node, "Coefficient of Friction").where, "expected a friction > 0");
  return out;
}

}  // namespace motive::plugins::pac02_tire
