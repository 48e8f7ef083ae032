#include "scm_params.h"

#include "motive/plugin_api/params.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

namespace motive::plugins::scm {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [Terrain SCMTerrain]";

constexpr motive_param kPatch[] = {
    number("Length", "m", "patch extent along world x").greater_than(0),
    number("Width", "m", "patch extent along world y").greater_than(0),
};

constexpr motive_param kSoil[] = {
    number("Bekker Kphi", "Pa/m^n", "frictional modulus k_phi of p = (k_c/b + k_phi) z^n").at_least(0),
    number("Bekker Kc", "Pa/m^(n-1)", "cohesive modulus k_c").at_least(0),
    number("Bekker n exponent", "-", "sinkage exponent n").greater_than(0),
    number("Mohr cohesive limit", "Pa", "cohesion c of tau_max = c + p tan(phi)").at_least(0),
    number("Mohr friction limit", "deg", "internal friction angle phi").at_least(0).less_than(90),
    number("Janosi shear coefficient", "m", "shear deformation modulus K of 1 - exp(-j/K)").greater_than(0),
    number("Elastic stiffness", "Pa/m", "pressure per elastic sinkage, before yield and on unloading")
        .greater_than(0),
    number("Damping", "Pa s/m", "pressure per sinkage speed").at_least(0),
};

constexpr motive_param kOutput[] = {
    string("Prefix", "path prefix of the grid CSV and the PNG/SVG sinkage, height, pressure and footprint images")
        .optional(),
    integer("Largest Image Side", "pixels along the longer side at most; beyond, a pixel shows k x k nodes")
        .at_least(16).at_most(65536).optional("2048"),
    string("Sinkage File", "CSV of the touched nodes (i, j, x, y, sinkage, pressure), written at the end").optional(),
    string("Sinkage Image", "PGM image of the sinkage over the touched area, written at the end").optional(),
};

constexpr motive_param kBulldozing[] = {
    number("Erosion Angle (deg)", "deg", "steepest slope the rim keeps; steeper slopes slide down")
        .greater_than(0).less_than(90).optional("40"),
    number("Flow Factor", "-", "share of the volume pushed out of the rut that reaches the rim")
        .at_least(0).at_most(1).optional("1"),
    integer("Erosion Iterations", "smoothing passes over the rim a step").at_least(1).at_most(100).optional("3"),
};

constexpr motive_param kParams[] = {
    object("Patch dimensions", kPatch, "extent of the soil patch, centred on Location"),
    number("Grid spacing", "m", "distance between soil nodes along x and y").greater_than(0),
    object("Soil parameters", kSoil, "Bekker-Wong, Mohr-Coulomb, Janosi-Hanamoto and elastic parameters"),
    any("Simulation settings", "Chrono's co-simulation proxy settings; not used").optional(),
    vector3("Location", "m", "centre of the undisturbed soil surface, world").optional("[0, 0, 0]"),
    integer("Threads", "threads of the soil's team; 0 = all cores, or motive run --threads N (MOTIVE_SCM_THREADS overrides)")
        .at_least(0).optional("0"),
    object("Bulldozing", kBulldozing, "soil pushed to the rim of the ruts, with erosion; absent: none").optional(),
    object("Output", kOutput, "sinkage, height, pressure and footprint files, written at the end").optional(),
};

// Collects every problem of the file, thrown together at the end.
class Problems {
 public:
  void add(const SourceLocation& where, const std::string& message) {
    if (!first_) first_ = where;
    else text_ << '\n' << where.to_string() << ": ";
    text_ << message << kContext;
  }
  void throw_if_any() const {
    if (first_) throw ConfigError(*first_, text_.str());
  }

 private:
  std::optional<SourceLocation> first_;
  std::ostringstream text_;
};

struct Range {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool lo_open = false, hi_open = false;
};

std::string range_text(const Range& r, const char* unit) {
  std::ostringstream s;
  if (r.lo > -HUGE_VAL && r.hi < HUGE_VAL)
    s << "in " << (r.lo_open ? "(" : "[") << r.lo << ", " << r.hi << (r.hi_open ? ")" : "]");
  else if (r.lo > -HUGE_VAL)
    s << (r.lo_open ? "> " : ">= ") << r.lo;
  else
    s << "any";
  if (*unit) s << ' ' << unit;
  return s.str();
}

// The number at node[key] within range, or the fallback with a problem.
double number_in(const ConfigValue* node, const char* key, Range r, const char* unit, Problems& p,
                 double fallback = 0, bool required = true) {
  if (!node || !node->is_object()) return fallback;
  const ConfigValue* v = node->find(key);
  const std::string expected = "a number " + range_text(r, unit);
  if (!v) {
    if (required) p.add(node->where, std::string("missing required key \"") + key + "\": expected " + expected);
    return fallback;
  }
  const bool ok = v->is_number() && std::isfinite(v->number) && (r.lo_open ? v->number > r.lo : v->number >= r.lo) &&
                  (r.hi_open ? v->number < r.hi : v->number <= r.hi);
  if (!ok) {
    p.add(v->where, "expected " + expected + ", got " + v->describe());
    return fallback;
  }
  return v->number;
}

const ConfigValue* object_at(const ConfigValue& node, const char* key, bool required, Problems& p) {
  const ConfigValue* v = node.find(key);
  if (!v) {
    if (required) p.add(node.where, std::string("missing required key \"") + key + "\": expected an object");
    return nullptr;
  }
  if (!v->is_object()) {
    p.add(v->where, "expected an object, got " + v->describe());
    return nullptr;
  }
  return v;
}

}  // namespace

std::span<const motive_param> parameter_description() { return kParams; }

Params read_params(const ConfigValue& config) {
  Params out;
  Problems p;
  out.name = read_string(config, "Name", out.name);
  const Range positive{0, HUGE_VAL, true, false};
  const Range non_negative{0, HUGE_VAL, false, false};

  const ConfigValue* patch = object_at(config, "Patch dimensions", true, p);
  out.length = number_in(patch, "Length", positive, "m", p);
  out.width = number_in(patch, "Width", positive, "m", p);
  out.spacing = number_in(&config, "Grid spacing", positive, "m", p);

  const ConfigValue* soil = object_at(config, "Soil parameters", true, p);
  out.bekker_kphi = number_in(soil, "Bekker Kphi", non_negative, "Pa/m^n", p);
  out.bekker_kc = number_in(soil, "Bekker Kc", non_negative, "Pa/m^(n-1)", p);
  out.bekker_n = number_in(soil, "Bekker n exponent", positive, "", p, 1);
  out.cohesion = number_in(soil, "Mohr cohesive limit", non_negative, "Pa", p);
  out.friction_angle =
      number_in(soil, "Mohr friction limit", Range{0, 90, false, true}, "deg", p) * std::numbers::pi / 180;
  out.janosi_k = number_in(soil, "Janosi shear coefficient", positive, "m", p, 1);
  out.elastic_stiffness = number_in(soil, "Elastic stiffness", positive, "Pa/m", p, 1);
  out.damping = number_in(soil, "Damping", non_negative, "Pa s/m", p);
  if (soil && out.bekker_kphi == 0 && out.bekker_kc == 0 && soil->find("Bekker Kphi") && soil->find("Bekker Kc"))
    p.add(soil->where, "expected \"Bekker Kphi\" or \"Bekker Kc\" > 0: with both 0 the soil carries no load");

  if (const ConfigValue* loc = config.find("Location")) {
    if (loc->is_array() && loc->elements().size() == 3 && loc->elements()[0].is_number() &&
        loc->elements()[1].is_number() && loc->elements()[2].is_number())
      out.center_W = as_vec3(*loc);
    else
      p.add(loc->where, "expected [x, y, z] in m, got " + loc->describe());
  }
  out.threads = static_cast<int>(number_in(&config, "Threads", Range{0, 1024}, "", p, 0, false));
  if (const ConfigValue* b = object_at(config, "Bulldozing", false, p)) {
    out.bulldozing = true;
    out.erosion_angle = number_in(b, "Erosion Angle (deg)", Range{0, 90, true, true}, "deg", p, 40, false) *
                        std::numbers::pi / 180;
    out.flow_factor = number_in(b, "Flow Factor", Range{0, 1}, "", p, 1, false);
    out.erosion_iterations = static_cast<int>(number_in(b, "Erosion Iterations", Range{1, 100}, "", p, 3, false));
  }
  if (const ConfigValue* o = object_at(config, "Output", false, p)) {
    out.sinkage_file = read_string(*o, "Sinkage File", "");
    out.sinkage_image = read_string(*o, "Sinkage Image", "");
    out.output_prefix = read_string(*o, "Prefix", "");
    out.image_max_side =
        static_cast<int>(number_in(o, "Largest Image Side", Range{16, 65536}, "px", p, 2048, false));
  }
  // a patch must hold at least one cell
  if (out.spacing > 0 && ((out.length > 0 && out.spacing > out.length) || (out.width > 0 && out.spacing > out.width)))
    p.add(require(config, "Grid spacing").where, "expected a spacing no larger than the patch (" +
                                                    std::to_string(out.length) + " m x " +
                                                    std::to_string(out.width) + " m)");
  p.throw_if_any();
  return out;
}

}  // namespace motive::plugins::scm
