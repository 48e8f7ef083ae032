// The plugin shell of the Magic Formula tires with contact-patch slip states
// (Pac02Tire, PacejkaTire, MFTire): a ForceElementTire whose forces are a
// steady-state formula evaluated at two relaxed slips, kappa' and
// tan(alpha') (transient_slips.h: the first-order relaxation-length model of
// Pacejka, "Tire and Vehicle Dynamics", 2006, ch. 7; the PAC2002 manual's
// transient mode, USE_MODE 1x).  The shell finds the load, keeps the states
// (and their checkpoint), adds the tread damper, bounds the states and finds
// the side the wheel is mounted on; a model brings only its formula:
//
//   struct Formula {
//     using Params = ...;  // coefficients.R0, width, mass, inertia, mu0,
//                          // vertical, vx_low, measured_side, warnings
//     // at load Fz and the slip states (kappa', alpha' = atan(tan(alpha')));
//     // `mirrored`: mounted on the other side than TYRESIDE
//     static SlipStateForces evaluate(const Params& p, const Patch& k, double Fz, double kappa,
//                                     double alpha, bool mirrored);
//   };
//
// Mounting side: initialize() takes the side of the wheel centre in the
// vehicle frame the assembler passes (BuildContext::X_WV; y > 0 left,
// ISO 8855), because the plugin API gives a tire no side of its own.  Within
// 1 mm of the centre line (a tire rig) the side is unknown and the data are
// used as measured.
#pragma once

#include "force_element_tire.h"
#include "transient_slips.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

namespace motive::plugins {

// What a formula gives at the slip states.
struct SlipStateForces {
  double Fx = 0, Fy = 0;         // N, the steady-state forces (ISO-W, Motive's signs)
  Vec3 moment_K = Vec3::Zero();  // Mx, My, Mz, N m
  double Kx = 0, Ky = 0;         // N, N/rad: the slip stiffnesses the tread damper acts through
  // the slips of the forces' peaks at this load: the states' bounds at
  // stand-still, where the tread slides rather than winding up
  double kappa_peak = 0, tan_alpha_peak = 0;
  // the relaxation lengths, m, before the numerical floor on sigma_kappa
  double sigma_kappa = 1, sigma_alpha = 1;
};

namespace magic_formula_tire {

// Damper on the slip states' rate, as a time constant against their spring
// (Rill's tread damper, "Road Vehicle Dynamics" sec. 3.5; the same 10 ms
// TMeasyTire uses, tmeasy_tire.cpp explains it).  Always on: besides the
// stand-still spring (stiffness K / sigma) it damps the wheel-spin mode that
// the relaxation model alone leaves at zeta = vx / (2 sigma omega_n), which
// the explicit coupling to a 2 ms vehicle step cannot hold (a slip limit
// cycle of +-0.5 in the HMMWV lane change without it).  It adds nothing in a
// steady state.  Off the ground the states relax on the same time constant.
inline constexpr double kTreadTimeConstant = 10e-3;  // s
// Bounds of the slip states from the low speed (VXLOW) on.  Not the file's
// validity ranges (KPUMIN..ALPMAX): those limit the formula's inputs, not
// the states.
inline constexpr double kMaxKappa = 1.5;
inline constexpr double kMaxAlpha = 1.5;  // rad
// The force is held over a vehicle step h while the wheel spins up against
// it: with the small spin inertia of a wheel that explicit coupling rings (a
// slip limit cycle of +-0.5 on the HMMWV lane change) when the longitudinal
// relaxation length is short against h.  PAC2002's sigma_kappa (0.11-0.18 m
// on the HMMWV file) ran clean at h = 1 ms but rang at h = 2 ms, where a
// floor of 0.19 m still rang and 0.235 m did not.  So sigma_kappa is raised
// to kMinRelaxationPerStep h when shorter (0.24 m at 2 ms, 0.12 m at 1 ms):
// an empirical numerical bound, not physics; steady states do not depend on
// it, the longitudinal transient is slower.
inline constexpr double kMinRelaxationPerStep = 120;  // m/s
// Within this distance of the vehicle's centre line a wheel has no side.
inline constexpr double kCentreLine = 1e-3;  // m

}  // namespace magic_formula_tire

template <class Formula>
class MagicFormulaTire : public ForceElementTire {
 public:
  using Params = typename Formula::Params;

  // The slip states kappa' and tan(alpha').
  int num_model_states() const noexcept override { return 2; }
  void save_model_state(double* out) const noexcept override { out[0] = slips_.kappa, out[1] = slips_.tan_alpha; }
  void restore_model_state(const double* in) noexcept override { slips_.kappa = in[0], slips_.tan_alpha = in[1]; }

  const Params& params() const noexcept { return params_; }

  // Keeps the wheel (ForceElementTire) and finds the side it is mounted on.
  Status initialize(const BuildContext& ctx) noexcept override;

 protected:
  // `read()` gives the parameters (read after the tire's "Name", as each
  // plugin did before the shell was shared); `template_name` tags the
  // parameters' warnings, printed once per tire on stderr (no warning
  // channel in the plugin API yet).
  template <class Read>
  MagicFormulaTire(const ConfigValue& config, Read&& read, const char* template_name)
      : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0), params_(read()) {
    set_properties(params_.coefficients.R0, params_.width, params_.mass, params_.inertia, params_.mu0,
                   read_contact_method(config));
    for (const std::string& w : params_.warnings) std::cerr << "warning: " << w << " [Tire " << template_name << "]\n";
  }

 private:
  Output evaluate(const tire_common::Patch& patch, double time) final;
  void integrate(const tire_common::Patch& patch, double h) final;

  Params params_;
  // the slip states, their frozen inputs, relaxation lengths and bounds
  // (evaluate() sets the lengths and bounds; the longitudinal length is
  // bounded by the vehicle step, vehicle_step_)
  tire_common::TransientSlips slips_;
  // mounted on the other side than TYRESIDE (initialize())
  bool mirrored_ = false;
};

template <class Formula>
Status MagicFormulaTire<Formula>::initialize(const BuildContext& ctx) noexcept {
  const Status base = ForceElementTire::initialize(ctx);
  if (!base.ok) return base;
  return guarded([&] {
    using TireSide = decltype(Params::measured_side);
    mirrored_ = false;
    if (ctx.attach_to.index <= 0 || params_.measured_side == TireSide::Unknown) return;
    // the wheel centre in the vehicle frame: y > 0 on the left (ISO 8855)
    const double y_V = (ctx.X_WV.inverse() * ctx.system.body(ctx.attach_to).p_W).y();
    if (std::fabs(y_V) < magic_formula_tire::kCentreLine) return;
    const TireSide mounted = y_V > 0 ? TireSide::Left : TireSide::Right;
    mirrored_ = mounted != params_.measured_side;
  });
}

template <class Formula>
ForceElementTire::Output MagicFormulaTire<Formula>::evaluate(const tire_common::Patch& k, double) {
  using namespace magic_formula_tire;
  Output out;
  const tire_common::Slips s = slips_.set_patch(k, params_.coefficients.R0);
  out.kappa = s.kappa, out.alpha = s.alpha;
  const double Fz = params_.vertical.force(k.deflection, k.deflection_rate);
  if (Fz <= 0) return out;

  // ISO-W alpha is Motive's sign (tire_contact.h, practical_slips)
  const SlipStateForces f = Formula::evaluate(params_, k, Fz, slips_.kappa, std::atan(slips_.tan_alpha), mirrored_);
  slips_.sigma_kappa = std::max(f.sigma_kappa, kMinRelaxationPerStep * vehicle_step_);
  slips_.sigma_alpha = f.sigma_alpha;

  // the tread damper on the states' rate (no force in a steady state)
  const double Fx = f.Fx + kTreadTimeConstant * f.Kx * slips_.kappa_rate();
  const double Fy = f.Fy + kTreadTimeConstant * f.Ky * slips_.tan_alpha_rate();

  // at stand-still the states are tread deflections bounded by the peaks'
  // slips; from VXLOW on, by kMaxKappa and kMaxAlpha
  const double w = std::min(1.0, slips_.vx_abs / params_.vx_low);
  slips_.set_limits(f.kappa_peak, f.tan_alpha_peak, w, kMaxKappa, std::tan(kMaxAlpha));

  out.force_K = Vec3(Fx, Fy, Fz);
  out.moment_K = f.moment_K;
  return out;
}

template <class Formula>
void MagicFormulaTire<Formula>::integrate(const tire_common::Patch& k, double h) {
  // off the ground the states relax on the tread's time constant
  if (!slips_.integrate(k.in_contact, h, magic_formula_tire::kTreadTimeConstant))
    throw std::runtime_error("tire " + name_ + ": non-finite slip state");
}

}  // namespace motive::plugins
