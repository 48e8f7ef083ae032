#include "mf_params.h"

#include "tir_file.h"
#include "tir_params.h"

#include "motive/plugin_api/params.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace motive::plugins::mf_tire {

namespace {

using namespace motive::param;
using tire_common::Dimension;
using tire_common::TirError;
using tire_common::TirFile;
using tire_common::tire_side_named;
using tire_common::turn_slip_key;
using Problems = tire_common::TirProblems;
namespace dim = tire_common::dim;

// the property file's sections, as the corpus's JSON form inlines them
constexpr const char* kSections[] = {
    "MDI_HEADER",       "UNITS",          "MODEL",           "DIMENSION",
    "OPERATING_CONDITIONS", "INERTIA",    "VERTICAL",        "STRUCTURAL",
    "CONTACT_PATCH",    "INFLATION_PRESSURE_RANGE", "VERTICAL_FORCE_RANGE", "LONG_SLIP_RANGE",
    "SLIP_ANGLE_RANGE", "INCLINATION_ANGLE_RANGE", "SCALING_COEFFICIENTS", "LONGITUDINAL_COEFFICIENTS",
    "OVERTURNING_COEFFICIENTS", "LATERAL_COEFFICIENTS", "ROLLING_COEFFICIENTS", "ALIGNING_COEFFICIENTS",
    "TURNSLIP_COEFFICIENTS"};

constexpr motive_param kParams[] = {
    number("Mass", "kg", "tire mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of inertia, spindle axes (y the spin axis)"),
    number("Friction", "", "friction of the road the coefficients were measured on (corpus form)")
        .greater_than(0).optional("1"),
    number("Coefficient of Friction", "", "the same (Chrono's MFTire JSON key)").greater_than(0).optional("1"),
    string("TIR Specification File", "TNO MF-Tyre 5.2/6.1/6.2 property file (.tir), relative to the data path")
        .optional(),
    number("Inflation Pressure [Pa]", "Pa",
           "Motive's key: the pressure the tire runs at (default the file's INFLPRES, else NOMPRES)")
        .greater_than(0).optional(),
    string("Contact Method", "\"single point\" or \"four point\" (Motive's key)").optional("single point"),
    boolean("Turn Slip", "Motive's key: evaluate the camber spin's turn-slip factors (default: when the file gives "
                         "[TURNSLIP_COEFFICIENTS])").optional("the file's"),
    any("Visualization", "meshes for display; not used by the simulation").optional(),
    any("MDI_HEADER", "inline .tir section").optional(),
    any("UNITS", "inline .tir section: units of the dimensional values").optional(),
    any("MODEL", "inline .tir section: FITTYP, USE_MODE, TYRESIDE, LONGVL, VXLOW").optional(),
    any("DIMENSION", "inline .tir section: UNLOADED_RADIUS, WIDTH ...").optional(),
    any("OPERATING_CONDITIONS", "inline .tir section: INFLPRES, NOMPRES").optional(),
    any("INERTIA", "inline .tir section (the top-level Mass and Inertia are used)").optional(),
    any("VERTICAL", "inline .tir section: FNOMIN, VERTICAL_STIFFNESS, VERTICAL_DAMPING").optional(),
    any("STRUCTURAL", "inline .tir section: carcass stiffnesses (relaxation lengths)").optional(),
    any("CONTACT_PATCH", "inline .tir section (not used: single-point contact)").optional(),
    any("INFLATION_PRESSURE_RANGE", "inline .tir section: PRESMIN, PRESMAX").optional(),
    any("VERTICAL_FORCE_RANGE", "inline .tir section: FZMIN, FZMAX").optional(),
    any("LONG_SLIP_RANGE", "inline .tir section: KPUMIN, KPUMAX").optional(),
    any("SLIP_ANGLE_RANGE", "inline .tir section: ALPMIN, ALPMAX").optional(),
    any("INCLINATION_ANGLE_RANGE", "inline .tir section: CAMMIN, CAMMAX").optional(),
    any("SCALING_COEFFICIENTS", "inline .tir section: LFZO, LMUX ...").optional(),
    any("LONGITUDINAL_COEFFICIENTS", "inline .tir section: PCX1 ...").optional(),
    any("OVERTURNING_COEFFICIENTS", "inline .tir section: QSX1 ...").optional(),
    any("LATERAL_COEFFICIENTS", "inline .tir section: PCY1 ...").optional(),
    any("ROLLING_COEFFICIENTS", "inline .tir section: QSY1 ...").optional(),
    any("ALIGNING_COEFFICIENTS", "inline .tir section: QBZ1 ...").optional(),
    any("TURNSLIP_COEFFICIENTS", "inline .tir section: turn slip on when given (PDXP1 ... QBRP1)").optional(),
};

using Member = double mf61::Coefficients::*;
struct Named {
  const char* key;
  Member member;
};
#define MF_KEY(k) Named{#k, &mf61::Coefficients::k}
constexpr Named kCoefficients[] = {
    MF_KEY(LFZO),  MF_KEY(LCX),   MF_KEY(LMUX),  MF_KEY(LEX),   MF_KEY(LKX),   MF_KEY(LHX),   MF_KEY(LVX),
    MF_KEY(LCY),   MF_KEY(LMUY),  MF_KEY(LEY),   MF_KEY(LKY),   MF_KEY(LKYC),  MF_KEY(LKZC),  MF_KEY(LHY),
    MF_KEY(LVY),   MF_KEY(LTR),   MF_KEY(LRES),  MF_KEY(LXAL),  MF_KEY(LYKA),  MF_KEY(LVYKA), MF_KEY(LS),
    MF_KEY(LMX),   MF_KEY(LVMX),  MF_KEY(LMY),
    MF_KEY(PCX1),  MF_KEY(PDX1),  MF_KEY(PDX2),  MF_KEY(PDX3),  MF_KEY(PEX1),  MF_KEY(PEX2),  MF_KEY(PEX3),
    MF_KEY(PEX4),  MF_KEY(PKX1),  MF_KEY(PKX2),  MF_KEY(PKX3),  MF_KEY(PHX1),  MF_KEY(PHX2),  MF_KEY(PVX1),
    MF_KEY(PVX2),  MF_KEY(PPX1),  MF_KEY(PPX2),  MF_KEY(PPX3),  MF_KEY(PPX4),  MF_KEY(RBX1),  MF_KEY(RBX2),
    MF_KEY(RBX3),  MF_KEY(RCX1),  MF_KEY(REX1),  MF_KEY(REX2),  MF_KEY(RHX1),
    MF_KEY(PCY1),  MF_KEY(PDY1),  MF_KEY(PDY2),  MF_KEY(PDY3),  MF_KEY(PEY1),  MF_KEY(PEY2),  MF_KEY(PEY3),
    MF_KEY(PEY4),  MF_KEY(PEY5),  MF_KEY(PKY1),  MF_KEY(PKY2),  MF_KEY(PKY3),  MF_KEY(PKY4),  MF_KEY(PKY5),
    MF_KEY(PKY6),  MF_KEY(PKY7),  MF_KEY(PHY1),  MF_KEY(PHY2),  MF_KEY(PVY1),  MF_KEY(PVY2),  MF_KEY(PVY3),
    MF_KEY(PVY4),  MF_KEY(PPY1),  MF_KEY(PPY2),  MF_KEY(PPY3),  MF_KEY(PPY4),  MF_KEY(PPY5),  MF_KEY(RBY1),
    MF_KEY(RBY2),  MF_KEY(RBY3),  MF_KEY(RBY4),  MF_KEY(RCY1),  MF_KEY(REY1),  MF_KEY(REY2),  MF_KEY(RHY1),
    MF_KEY(RHY2),  MF_KEY(RVY1),  MF_KEY(RVY2),  MF_KEY(RVY3),  MF_KEY(RVY4),  MF_KEY(RVY5),  MF_KEY(RVY6),
    MF_KEY(QBZ1),  MF_KEY(QBZ2),  MF_KEY(QBZ3),  MF_KEY(QBZ5),  MF_KEY(QBZ6),  MF_KEY(QBZ9),  MF_KEY(QBZ10),
    MF_KEY(QCZ1),  MF_KEY(QDZ1),  MF_KEY(QDZ2),  MF_KEY(QDZ3),  MF_KEY(QDZ4),  MF_KEY(QDZ6),  MF_KEY(QDZ7),
    MF_KEY(QDZ8),  MF_KEY(QDZ9),  MF_KEY(QDZ10), MF_KEY(QDZ11), MF_KEY(QEZ1),  MF_KEY(QEZ2),  MF_KEY(QEZ3),
    MF_KEY(QEZ4),  MF_KEY(QEZ5),  MF_KEY(QHZ1),  MF_KEY(QHZ2),  MF_KEY(QHZ3),  MF_KEY(QHZ4),  MF_KEY(PPZ1),
    MF_KEY(PPZ2),  MF_KEY(SSZ1),  MF_KEY(SSZ2),  MF_KEY(SSZ3),  MF_KEY(SSZ4),
    MF_KEY(QSX1),  MF_KEY(QSX2),  MF_KEY(QSX3),  MF_KEY(QSX4),  MF_KEY(QSX5),  MF_KEY(QSX6),  MF_KEY(QSX7),
    MF_KEY(QSX8),  MF_KEY(QSX9),  MF_KEY(QSX10), MF_KEY(QSX11), MF_KEY(QSX12), MF_KEY(QSX13), MF_KEY(QSX14),
    MF_KEY(PPMX1), MF_KEY(QSY1),  MF_KEY(QSY2),  MF_KEY(QSY3),  MF_KEY(QSY4),  MF_KEY(QSY5),  MF_KEY(QSY6),
    MF_KEY(QSY7),  MF_KEY(QSY8),
    MF_KEY(PDXP1), MF_KEY(PDXP2), MF_KEY(PDXP3), MF_KEY(PKYP1), MF_KEY(PDYP1), MF_KEY(PDYP2), MF_KEY(PDYP3),
    MF_KEY(PDYP4), MF_KEY(PHYP1), MF_KEY(PHYP2), MF_KEY(PHYP3), MF_KEY(PHYP4), MF_KEY(PECP1), MF_KEY(PECP2),
    MF_KEY(QDTP1), MF_KEY(QBRP1),
};
#undef MF_KEY

constexpr const char* kRequired[] = {"UNLOADED_RADIUS", "FNOMIN", "VERTICAL_STIFFNESS", "VERTICAL_DAMPING",
                                     "PCX1", "PDX1", "PKX1", "PCY1", "PDY1", "PKY1", "PKY2"};

// Sections whose other keys the steady-state evaluation reads past on
// purpose (identification, model switches, belt dynamics, the contact
// patch's shape, the MF 6.2 vertical model's speed and force terms, the
// INERTIA section the top-level Mass and Inertia replace): kept silently.
bool quiet_section(const std::string& s) {
  return s == "MDI_HEADER" || s == "UNITS" || s == "MODEL" || s == "DIMENSION" || s == "OPERATING_CONDITIONS" ||
         s == "INERTIA" || s == "VERTICAL" || s == "STRUCTURAL" || s == "CONTACT_PATCH" || s == "GOODYEAR" ||
         s.find("_RANGE") != std::string::npos;
}

// The section a required key belongs in, for the message.
std::string section_of(const std::string& key) {
  if (key == "UNLOADED_RADIUS") return "DIMENSION";
  if (key == "FNOMIN" || key.rfind("VERTICAL_", 0) == 0) return "VERTICAL";
  if (key.size() == 4 && key[2] == 'X') return "LONGITUDINAL_COEFFICIENTS";
  return "LATERAL_COEFFICIENTS";
}

// `where(key)`: "file:line:col" of a key for messages (the inline form's
// JSON location, or the property file's line).
using Where = std::function<std::string(const std::string&)>;

// The validity ranges into the coefficients (mf_model.h).  A slip range
// that does not contain both signs (a braking-only fit, KPUMAX = 0, the
// FEDA files) is widened to the symmetric range of its larger bound, with a
// warning, as Pac02Tire does (pac02_params.cpp explains why).
void read_ranges(const TirFile& f, const Where& where, Params& out, Problems& p) {
  mf61::Coefficients& c = out.coefficients;
  const auto range = [&](const char* lo_key, const char* hi_key, Dimension d, double& lo, double& hi) {
    lo = f.number_or(lo_key, d).value_or(-HUGE_VAL);
    hi = f.number_or(hi_key, d).value_or(HUGE_VAL);
    if (!(lo < hi)) {
      p.add(where(hi_key) + ": " + hi_key + ": expected a bound > " + lo_key + " " + std::to_string(lo) + ", got " +
            std::to_string(hi));
      return;
    }
    if (lo < 0 && hi > 0) return;
    const double m = std::max(std::fabs(lo), std::fabs(hi));
    out.warnings.push_back(where(hi_key) + ": the range " + lo_key + " .. " + hi_key + " = " + std::to_string(lo) +
                           " .. " + std::to_string(hi) + " does not contain both signs; MFTire uses -" +
                           std::to_string(m) + " .. " + std::to_string(m));
    lo = -m, hi = m;
  };
  range("KPUMIN", "KPUMAX", dim::none, c.KPUMIN, c.KPUMAX);
  range("ALPMIN", "ALPMAX", dim::angle, c.ALPMIN, c.ALPMAX);
  range("CAMMIN", "CAMMAX", dim::angle, c.CAMMIN, c.CAMMAX);
  c.FZMIN = f.number_or("FZMIN", dim::force).value_or(0);
  c.FZMAX = f.number_or("FZMAX", dim::force).value_or(HUGE_VAL);
  if (!(c.FZMIN >= 0) || !(c.FZMAX > c.FZMIN))
    p.add(where("FZMAX") + ": FZMIN, FZMAX: expected 0 <= FZMIN < FZMAX, got " + std::to_string(c.FZMIN) + ", " +
          std::to_string(c.FZMAX));
  c.PRESMIN = f.number_or("PRESMIN", dim::pressure).value_or(0);
  c.PRESMAX = f.number_or("PRESMAX", dim::pressure).value_or(HUGE_VAL);
  if (!(c.PRESMIN >= 0) || !(c.PRESMAX > c.PRESMIN))
    p.add(where("PRESMAX") + ": PRESMIN, PRESMAX: expected 0 <= PRESMIN < PRESMAX, got " +
          std::to_string(c.PRESMIN) + ", " + std::to_string(c.PRESMAX));
}

// The vertical spring: MF 6.1's quadratic in the deflection with its
// pressure term (MF-Tyre/MF-Swift 6.1 equation manual, vertical force;
// Besselink et al. 2010 eq. 14, without the speed and Fx/Fy terms):
//   Fz = Fz0 (1 + PFZ1 dpi) (Q_FZ1 rho / R0 + Q_FZ2 (rho / R0)^2),
//   Q_FZ1 = sqrt((Cz R0 / Fz0)^2 - 4 Q_FZ2),
// which gives the stiffness Cz at Fz0 and the nominal pressure; linear
// (Cz) when the file has neither Q_FZ2 nor PFZ1.  As a table to 40 % of R0.
void read_vertical(const TirFile& f, const Where& where, Params& out, Problems& p) {
  const mf61::Coefficients& c = out.coefficients;
  const double Cz = f.number("VERTICAL_STIFFNESS", dim::stiffness) * f.number_or("LCZ", dim::none).value_or(1.0);
  const double damping = f.number("VERTICAL_DAMPING", dim::damping);
  if (!(Cz > 0)) p.add(where("VERTICAL_STIFFNESS") + ": VERTICAL_STIFFNESS: expected a stiffness > 0 N/m");
  if (!(damping >= 0)) p.add(where("VERTICAL_DAMPING") + ": VERTICAL_DAMPING: expected a damping >= 0 N s/m");
  if (!p.lines.empty()) return;
  const double q2 = f.number_or("Q_FZ2", dim::none).value_or(0);
  const double pfz1 = f.number_or("PFZ1", dim::none).value_or(0);
  const double dpi = c.p0 > 0 ? (out.pressure - c.p0) / c.p0 : 0;
  const double cz = Cz * c.R0 / c.Fz0;
  if ((q2 == 0 && pfz1 == 0) || c.R0 <= 0) {
    out.vertical = tire_common::VerticalLoad(Cz, damping);
    return;
  }
  if (!(cz * cz - 4 * q2 > 0) || !(1 + pfz1 * dpi > 0)) {
    p.add(where("Q_FZ2") + ": Q_FZ2, PFZ1: expected (VERTICAL_STIFFNESS UNLOADED_RADIUS / FNOMIN)^2 > 4 Q_FZ2 "
                           "and 1 + PFZ1 dpi > 0");
    return;
  }
  const double q1 = std::sqrt(cz * cz - 4 * q2);
  std::vector<std::pair<double, double>> curve;
  constexpr int kRows = 64;
  for (int i = 0; i <= kRows; ++i) {
    const double x = 0.4 * i / kRows;  // rho / R0
    curve.emplace_back(x * c.R0, c.Fz0 * (1 + pfz1 * dpi) * (q1 * x + q2 * x * x));
  }
  out.vertical = tire_common::VerticalLoad(curve, damping);
}

// Warnings for what the file gives and the MF 6.1 steady state does not
// use: turn slip (listed once), MF 5.2 terms that are not neutral (a
// coefficient != 0, a scaling factor != 1), and unknown keys.
void collect_unused(const TirFile& f, const Where& where, Params& out) {
  for (const std::string& r : f.remarks()) out.warnings.push_back(r);
  std::string turn_slip, other;
  for (const tire_common::TirEntry* e : f.unused()) {
    if (quiet_section(e->section)) continue;
    if (turn_slip_key(e->key)) {
      if (!e->is_text && e->number != 0) turn_slip += (turn_slip.empty() ? "" : ", ") + e->key;
      continue;
    }
    const bool scaling = e->section == "SCALING_COEFFICIENTS";
    if (!e->is_text && e->number == (scaling ? 1.0 : 0.0)) continue;  // neutral: no effect either way
    // relaxation coefficients of MF 5.2 are read by relaxation_lengths
    if (e->key.rfind("PTX", 0) == 0 || e->key.rfind("PTY", 0) == 0) continue;
    other += (other.empty() ? "" : ", ") + e->key + " (" + where(e->key) + ")";
  }
  if (!turn_slip.empty())
    out.warnings.push_back(f.file() + ": turn-slip coefficients not used (" +
                           (out.coefficients.turn_slip
                                ? std::string("the path curvature is not an input: zeta_7 = zeta_8 = 1")
                                : std::string("turn slip off, every zeta = 1")) +
                           "): " + turn_slip);
  if (!other.empty())
    out.warnings.push_back(f.file() + ": coefficients the MF 6.1 equations do not have, kept but not used by MFTire" +
                           (out.fittyp < 61 ? " (this MF 5.2 set is PAC2002's: Pac02Tire reads it as fitted)" : "") +
                           ": " + other);
}

// `pressure`: the pressure the tire runs at when not the file's INFLPRES.
Params from_tir(const TirFile& f, const Where& where, const SourceLocation* loc, std::optional<double> pressure,
                std::optional<bool> turn_slip_option) {
  Params out;
  Problems p;
  mf61::Coefficients& c = out.coefficients;
  try {
    for (const char* key : kRequired)
      if (!f.number_or(key, dim::none)) p.add(f.file() + ": missing required key " + key + " (" + section_of(key) + ")");
    p.throw_if_any(loc);
    for (const Named& n : kCoefficients)
      if (const auto v = f.number_or(n.key, dim::none)) c.*n.member = *v;
    c.R0 = f.number("UNLOADED_RADIUS", dim::length);
    c.Fz0 = f.number("FNOMIN", dim::force);
    c.Vref = f.number_or("LONGVL", dim::speed).value_or(16.7);
    c.p0 = f.number_or("NOMPRES", dim::pressure).value_or(0);
    out.pressure = pressure ? *pressure : f.number_or("INFLPRES", dim::pressure).value_or(c.p0);
    out.width = f.number_or("WIDTH", dim::length).value_or(0.25 * c.R0);
    out.vx_low = f.number_or("VXLOW", dim::speed).value_or(1.0);
    out.fittyp = static_cast<int>(f.number_or("FITTYP", dim::none).value_or(61));
    const auto check = [&](const char* key, bool ok, const std::string& expected) {
      if (!ok) p.add(where(key) + ": " + key + ": expected " + expected);
    };
    check("UNLOADED_RADIUS", c.R0 > 0, "a radius > 0 m");
    check("FNOMIN", c.Fz0 > 0, "a nominal load > 0 N");
    check("PCX1", c.PCX1 > 0, "a shape factor > 0");
    check("PCY1", c.PCY1 > 0, "a shape factor > 0");
    check("PDX1", c.PDX1 > 0, "a friction coefficient > 0");
    check("PDY1", c.PDY1 != 0, "a friction coefficient != 0");
    check("PKY2", c.PKY2 > 0, "a load factor > 0");
    check("LFZO", c.LFZO > 0, "a scale factor > 0");
    check("LMUX", c.LMUX > 0, "a scale factor > 0");
    check("LMUY", c.LMUY > 0, "a scale factor > 0");
    check("NOMPRES", c.p0 >= 0, "a pressure >= 0 Pa");
    check("INFLPRES", out.pressure >= 0, "a pressure >= 0 Pa");
    if (const tire_common::TirEntry* e = f.find("FITTYP"); e && !(out.fittyp == 5 || out.fittyp == 6 ||
                                                                  out.fittyp == 61 || out.fittyp == 62))
      p.add(where("FITTYP") + ": FITTYP: expected 5 or 6 (MF 5.2 data), 61 or 62 (MF 6.1, 6.2), got " +
            std::to_string(out.fittyp));
    // turn slip on when the file gives its coefficients (mf_model.h)
    c.turn_slip = turn_slip_option.value_or(f.number_or("PDXP1", dim::none) || f.number_or("PKYP1", dim::none) ||
                                            f.number_or("PDYP1", dim::none) || f.number_or("PHYP1", dim::none));
    if (c.turn_slip && c.PHYP1 * c.PHYP2 == 0)
      p.add(where("PHYP1") + ": PHYP1, PHYP2: expected shape and peak factors != 0 with turn slip on");
    read_ranges(f, where, out, p);
    if (const auto mode = f.number_or("USE_MODE", dim::none)) out.combined = std::abs(static_cast<int>(*mode)) % 10 != 3;
    if (const tire_common::TirEntry* e = f.find("TYRESIDE")) {
      const std::optional<TireSide> side = e->is_text ? tire_side_named(e->text) : std::nullopt;
      if (side) out.measured_side = *side;
      else
        p.add(where("TYRESIDE") + ": TYRESIDE: expected 'LEFT', 'RIGHT' or 'UNKNOWN'");
    }
    p.throw_if_any(loc);
    read_vertical(f, where, out, p);

    // relaxation lengths: MF 6.1 carcass stiffnesses, else MF 5.2 PTX/PTY
    out.Cx = f.number_or("LONGITUDINAL_STIFFNESS", dim::stiffness).value_or(0);
    out.Cy = f.number_or("LATERAL_STIFFNESS", dim::stiffness).value_or(0);
    out.PCFX1 = f.number_or("PCFX1", dim::none).value_or(0);
    out.PCFX2 = f.number_or("PCFX2", dim::none).value_or(0);
    out.PCFX3 = f.number_or("PCFX3", dim::none).value_or(0);
    out.PCFY1 = f.number_or("PCFY1", dim::none).value_or(0);
    out.PCFY2 = f.number_or("PCFY2", dim::none).value_or(0);
    out.PCFY3 = f.number_or("PCFY3", dim::none).value_or(0);
    out.PTX1 = f.number_or("PTX1", dim::none).value_or(0);
    out.PTX2 = f.number_or("PTX2", dim::none).value_or(0);
    out.PTX3 = f.number_or("PTX3", dim::none).value_or(0);
    out.PTY1 = f.number_or("PTY1", dim::none).value_or(0);
    out.PTY2 = f.number_or("PTY2", dim::none).value_or(0);
    if (out.Cx > 0 && out.Cy > 0) out.relaxation = Params::Relaxation::Structural;
    else if (out.PTX1 != 0 && out.PTY1 != 0 && out.PTY2 != 0) out.relaxation = Params::Relaxation::Pac2002;
  } catch (const TirError& e) {
    p.add(e.what());
  }
  p.throw_if_any(loc);
  collect_unused(f, where, out);
  out.source = f.file();
  return out;
}

// The corpus's inline form as property-file text, one "[SECTION]" per JSON
// object of a known section name; `where` maps each key to its JSON location.
TirFile inline_tir(const ConfigValue& node, std::map<std::string, SourceLocation>& where) {
  std::ostringstream text;
  text.precision(17);
  // every problem of the sections together, at the first one's location
  std::vector<std::string> problems;
  std::optional<SourceLocation> first;
  const auto problem = [&](const SourceLocation& at, const std::string& what) {
    // (the ConfigError names the first one's location itself)
    problems.push_back(first ? at.to_string() + ": " + what : what);
    if (!first) first = at;
  };
  for (const char* section : kSections) {
    const ConfigValue* s = node.find(section);
    // [INERTIA]: the top-level Mass and Inertia are the tire's (and its
    // MASS would repeat [UNITS]'s key)
    if (!s || std::string(section) == "INERTIA") continue;
    if (!s->is_object()) {
      problem(s->where, std::string(section) + ": expected an object of KEY: value, got " + s->describe());
      continue;
    }
    // names and switches are text; every coefficient is a number
    const std::string name = section;
    const bool text_allowed = name == "MDI_HEADER" || name == "UNITS" || name == "MODEL";
    text << "[" << section << "]\n";
    for (const auto& [key, v] : s->members()) {
      if (v.is_number() && std::isfinite(v.number)) {
        text << key.str() << " = " << v.number << "\n";
      } else if (text_allowed && v.is_string() && v.string().find('\'') == std::string::npos) {
        text << key.str() << " = '" << v.string() << "'\n";
      } else {
        problem(v.where, key + ": expected " + (text_allowed ? "a number or a name" : "a number") + ", got " +
                             v.describe());
        continue;
      }
      where.emplace(key, v.where);
    }
  }
  if (!problems.empty()) {
    std::string all;
    for (const std::string& line : problems) all += (all.empty() ? "" : "\n") + line;
    throw ConfigError(*first, all);
  }
  return TirFile::parse(text.str(), node.where.file_name() + " (inline property sections)");
}

}  // namespace

std::span<const motive_param> parameter_description() { return kParams; }

Params read_tir(const std::string& path) {
  const TirFile f = TirFile::read(path);
  return from_tir(f, [&f](const std::string& key) {
    const tire_common::TirEntry* e = f.find(key);
    return e ? f.where(*e) : f.file();
  }, nullptr, std::nullopt, std::nullopt);
}

Params read_params(const ConfigValue& node, const std::vector<std::string>& data_path) {
  Params out;
  std::optional<double> pressure;
  if (const ConfigValue* p = node.find("Inflation Pressure [Pa]")) {
    if (!p->is_number() || !(p->number > 0))
      throw ConfigError(p->where, "expected a pressure > 0 Pa, got " + p->describe());
    pressure = p->number;
  }
  std::optional<bool> turn_slip;
  if (const ConfigValue* t = node.find("Turn Slip")) {
    if (!t->is_boolean()) throw ConfigError(t->where, "expected true or false, got " + t->describe());
    turn_slip = t->boolean;
  }
  if (const ConfigValue* tir = node.find("TIR Specification File")) {
    if (!tir->is_string()) throw ConfigError(tir->where, "expected a file name, got " + tir->describe());
    const std::string path = find_data_file(tir->string(), data_path, true);
    if (path.empty()) {
      std::string folders;
      for (const std::string& d : data_path) folders += (folders.empty() ? "" : ", ") + d;
      throw ConfigError(tir->where, "cannot find the property file \"" + tir->string() + "\" (searched " + folders + ")");
    }
    try {
      const TirFile f = TirFile::read(path);
      out = from_tir(f, [&f](const std::string& key) {
        const tire_common::TirEntry* e = f.find(key);
        return e ? f.where(*e) : f.file();
      }, &tir->where, pressure, turn_slip);
    } catch (const TirError& e) {
      throw ConfigError(tir->where, std::string("in ") + e.what());
    }
  } else {
    std::map<std::string, SourceLocation> where;
    TirFile f;
    try {
      f = inline_tir(node, where);
    } catch (const TirError& e) {
      throw ConfigError(node.where, e.what());
    }
    const Where at = [&](const std::string& key) {
      const auto w = where.find(key);
      return (w != where.end() ? w->second : node.where).to_string();
    };
    try {
      out = from_tir(f, at, &node.where, pressure, turn_slip);
    } catch (const TirError& e) {
      throw ConfigError(node.where, e.what());
    }
    out.source = node.where.file_name() + " (inline property sections)";
  }
  const ConfigValue& mass = require(node, "Mass");
  if (!mass.is_number() || !(mass.number > 0))
    throw ConfigError(mass.where, "expected a mass > 0 kg, got " + mass.describe());
  out.mass = mass.number;
  out.inertia = read_vec3(node, "Inertia");
  if (!(out.inertia.minCoeff() > 0))
    throw ConfigError(require(node, "Inertia").where, "expected three moments of inertia > 0 kg m^2");
  const char* mu_key = node.find("Friction") ? "Friction" : "Coefficient of Friction";
  out.mu0 = read_number(node, mu_key, 1.0);
  if (!(out.mu0 > 0)) throw ConfigError(require(node, mu_key).where, "expected a friction > 0");
  return out;
}

Relaxation relaxation_lengths(const Params& p, double Fz, const mf61::Detail& d) {
  const mf61::Coefficients& c = p.coefficients;
  const double Fz0s = c.Fz0 * c.LFZO;
  const double dfz = (Fz - Fz0s) / Fz0s;
  const double dpi = c.p0 > 0 ? (p.pressure - c.p0) / c.p0 : 0;
  Relaxation r;
  switch (p.relaxation) {
    case Params::Relaxation::Structural: {
      const double Cx = p.Cx * (1 + p.PCFX1 * dfz + p.PCFX2 * dfz * dfz) * (1 + p.PCFX3 * dpi);
      const double Cy = p.Cy * (1 + p.PCFY1 * dfz + p.PCFY2 * dfz * dfz) * (1 + p.PCFY3 * dpi);
      r.sigma_kappa = Cx > 0 ? std::fabs(d.Kx) / Cx : 0;
      r.sigma_alpha = Cy > 0 ? std::fabs(d.Ky) / Cy : 0;
      break;
    }
    case Params::Relaxation::Pac2002:
      r.sigma_kappa = Fz * (p.PTX1 + p.PTX2 * dfz) * std::exp(-p.PTX3 * dfz) * (c.R0 / Fz0s);
      r.sigma_alpha = p.PTY1 * 2 * (Fz / (p.PTY2 * Fz0s)) / (1 + (Fz / (p.PTY2 * Fz0s)) * (Fz / (p.PTY2 * Fz0s))) *
                      c.R0 * c.LFZO;
      break;
    case Params::Relaxation::Fixed:
      r.sigma_kappa = 0.5 * c.R0;
      r.sigma_alpha = c.R0;
      break;
  }
  return r;
}

}  // namespace motive::plugins::mf_tire
