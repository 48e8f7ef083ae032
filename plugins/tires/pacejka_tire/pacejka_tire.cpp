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
#include "force_element_tire.h"
#include "pac02_model.h"
#include "pac02_params.h"
#include "tir_file.h"
#include "transient_slips.h"

#include "motive/plugin_api/params.h"

#include <algorithm>
#include <cmath>
#include <iostream>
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

// Pac02Tire's tread damper, slip bounds and relaxation floor (pac02_tire.cpp
// says why each is there and how it was found).
constexpr double kTreadTimeConstant = 10e-3;   // s
constexpr double kMaxKappa = 1.5;
constexpr double kMinRelaxationPerStep = 120;  // m/s
constexpr double kMaxAlpha = 1.5;              // rad

pac02_tire::Params read(const ConfigValue& config, const CreateContext& context) {
  const ConfigValue& file = require(config, "Pacejka Parameter File");
  if (!file.is_string()) throw ConfigError(file.where, "expected a file name, got " + file.describe());
  const std::string path = find_data_file(file.string, context.data_path, true);
  if (path.empty()) {
    std::string folders;
    for (const std::string& d : context.data_path) folders += (folders.empty() ? "" : ", ") + d;
    throw ConfigError(file.where, "cannot find the property file \"" + file.string + "\" (searched " + folders + ")");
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
  return p;
}

class PacejkaTire final : public ForceElementTire {
 public:
  static constexpr const char* kTemplate = "PacejkaTire";
  static constexpr const char* kMeaning =
      "Chrono's older Pacejka tire JSON: the PAC2002 Magic Formula of its .tir (Pac02Tire's model)";
  static std::span<const motive_param> parameters() { return kParams; }

  PacejkaTire(const ConfigValue& config, const CreateContext& context)
      : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0), params_(read(config, context)) {
    set_properties(params_.coefficients.R0, params_.width, params_.mass, params_.inertia, params_.mu0,
                   read_contact_method(config));
    for (const std::string& w : params_.warnings) std::cerr << "warning: " << w << " [Tire PacejkaTire]\n";
  }

  int num_model_states() const noexcept override { return 2; }
  void save_model_state(double* out) const noexcept override { out[0] = slips_.kappa, out[1] = slips_.tan_alpha; }
  void restore_model_state(const double* in) noexcept override { slips_.kappa = in[0], slips_.tan_alpha = in[1]; }

  // the side the wheel is mounted on against TYRESIDE, as Pac02Tire
  Status initialize(const BuildContext& ctx) noexcept override {
    const Status base = ForceElementTire::initialize(ctx);
    if (!base.ok) return base;
    return guarded([&] {
      using pac02_tire::TireSide;
      mirrored_ = false;
      if (ctx.attach_to.index <= 0 || params_.measured_side == TireSide::Unknown) return;
      const double y_V = (ctx.X_WV.inverse() * ctx.system.body(ctx.attach_to).p_W).y();
      if (std::fabs(y_V) < 1e-3) return;  // a tire rig: as measured
      mirrored_ = (y_V > 0 ? TireSide::Left : TireSide::Right) != params_.measured_side;
    });
  }

 private:
  // Pac02Tire's evaluation (pac02_tire.cpp): the model at the slip states,
  // plus the tread damper; the states' limits at stand-still.
  Output evaluate(const tire_common::Patch& k, double) override {
    Output out;
    const pac02::Coefficients& c = params_.coefficients;
    const double r_e = tire_common::effective_rolling_radius(c.R0, k.deflection);
    const tire_common::Slips s = tire_common::practical_slips(k.vx, k.vy, k.omega, r_e);
    out.kappa = s.kappa;
    out.alpha = s.alpha;
    slips_.set_inputs(k, r_e);
    const double Fz = params_.vertical.force(k.deflection, k.deflection_rate);
    if (Fz <= 0) return out;
    if (params_.file_relaxation) {
      const pac02::Relaxation r = pac02::relaxation_lengths(c, Fz, k.camber);
      slips_.sigma_kappa = std::max(r.sigma_kappa, 1e-3);
      slips_.sigma_alpha = std::max(r.sigma_alpha, 1e-3);
    } else {
      slips_.sigma_kappa = params_.sigma_kappa_fixed;
      slips_.sigma_alpha = params_.sigma_alpha_fixed;
    }
    slips_.sigma_kappa = std::max(slips_.sigma_kappa, kMinRelaxationPerStep * vehicle_step_);
    pac02::Inputs in;
    in.Fz = Fz;
    in.kappa = slips_.kappa;
    in.alpha = std::atan(slips_.tan_alpha);
    in.gamma = k.camber;
    in.vx = k.vx;
    in.friction_scale = k.mu / params_.mu0;
    in.combined = params_.combined;
    in.mirrored = mirrored_;
    pac02::Detail d;
    const pac02::Forces f = pac02::evaluate(c, in, &d);
    const double Fx = f.Fx + kTreadTimeConstant * d.Kx * slips_.kappa_rate();
    const double Fy = f.Fy + kTreadTimeConstant * d.Ky * slips_.tan_alpha_rate();
    const double w = std::min(1.0, slips_.vx_abs / params_.vx_low);
    slips_.set_limits(2 * std::fabs(c.PCX1 * c.LCX * d.mux * Fz / d.Kx),
                      2 * std::fabs(c.PCY1 * c.LCY * d.muy * Fz / d.Ky), w, kMaxKappa, std::tan(kMaxAlpha));
    out.force_K = Vec3(Fx, Fy, Fz);
    out.moment_K = Vec3(f.Mx, f.My, f.Mz);
    return out;
  }

  void integrate(const tire_common::Patch& k, double h) override {
    if (!slips_.integrate(k.in_contact, h, kTreadTimeConstant))
      throw std::runtime_error("tire " + name_ + ": non-finite slip state");
  }

  pac02_tire::Params params_;
  tire_common::TransientSlips slips_;
  bool mirrored_ = false;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_pacejka_tire", "0.1.0", motive::plugins::PacejkaTire)
