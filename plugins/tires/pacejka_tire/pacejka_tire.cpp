// Tire PacejkaTire: Chrono::Vehicle's older Pacejka tire (ChPacejkaTire,
// releases up to 8, removed in 2023), whose JSON names a TNO/ADAMS PAC2002
// property file under "Pacejka Parameter File" (hmmwv/tire/HMMWV_PacejkaTire
// .json -> hmmwv/tire/HMMWV_pacejka.tir).  ChPacejkaTire evaluated the
// Magic Formula 2002 (its header: "Pacejka type Magic formula 2002 tire
// model", Pacejka 2006 sec. 4.3.2), which is Pac02Tire's model: this plugin
// reads the old form and builds that model (pac02_model.h, pac02_params.h)
// with the same slip states as Pac02Tire.  Chrono's own transient and
// contact details of ChPacejkaTire are not reproduced (it is superseded by
// ChPac02Tire, which Pac02Tire follows).
#include "magic_formula_tire.h"
#include "pac02_formula.h"
#include "pac02_params.h"
#include "tir_file.h"

#include "motive/plugin_api/params.h"

#include <span>
#include <string>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Mass", "kg", "tire mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments of inertia, spindle axes (y the spin axis)"),
    string("Pacejka Parameter File", "TNO/ADAMS PAC2002 property file (.tir), relative to the data path"),
    number("Coefficient of Friction", "", "Motive's key: friction of the road the file was measured on")
        .greater_than(0).optional("0.8"),
    string("Contact Method", "\"single point\" or \"four point\" (Motive's key)").optional("single point"),
    any("Visualization", "meshes for display; not used by the simulation").optional(),
};

pac02_tire::Params read(const ConfigValue& config, const CreateContext& context) {
  const ConfigValue& file = require(config, "Pacejka Parameter File");
  if (!file.is_string()) throw ConfigError(file.where, "expected a file name, got " + file.describe());
  const std::string path = find_data_file(file.string(), context.data_path, true);
  if (path.empty()) {
    std::string folders;
    for (const std::string& d : context.data_path) folders += (folders.empty() ? "" : ", ") + d;
    throw ConfigError(file.where, "cannot find the property file \"" + file.string() + "\" (searched " + folders + ")");
  }
  pac02_tire::Params p;
  try {
    p = pac02_tire::read_tir(path);
  } catch (const tire_common::TirError& e) {
    throw ConfigError(file.where, std::string("in ") + e.what());
  }
  const ConfigValue& mass = require(config, "Mass");
  if (!mass.is_number() || !(mass.number > 0))
    throw ConfigError(mass.where, "expected a mass > 0 kg, got " + mass.describe());
  p.mass = mass.number;
  p.inertia = read_vec3(config, "Inertia");
  if (!(p.inertia.minCoeff() > 0))
    throw ConfigError(require(config, "Inertia").where, "expected three moments of inertia > 0 kg m^2");
  p.mu0 = read_number(config, "Coefficient of Friction", 0.8);
  if (!(p.mu0 > 0)) throw ConfigError(require(config, "Coefficient of Friction").where, "expected a friction > 0");
  // the file's whole curve: ChPacejkaTire limited no slips (ChPac02Tire's
  // limits, Pac02Tire's default "Slip Curve", came with that class)
  p.chrono_slip_limits = false;
  return p;
}

class PacejkaTire final : public MagicFormulaTire<pac02_tire::Formula> {
 public:
  static constexpr const char* kTemplate = "PacejkaTire";
  static constexpr const char* kMeaning =
      "Chrono's older Pacejka tire JSON: the PAC2002 Magic Formula of its .tir (Pac02Tire's model)";
  static std::span<const motive_param> parameters() { return kParams; }

  // Pac02Tire's shell and formula (magic_formula_tire.h, pac02_formula.h)
  // on the parameters of the old form
  PacejkaTire(const ConfigValue& config, const CreateContext& context)
      : MagicFormulaTire(config, [&] { return read(config, context); }, kTemplate) {}
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_pacejka_tire", "0.1.0", motive::plugins::PacejkaTire)
