#include "pac02_tire.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace motive::plugins {

namespace {

// Damper on the slip states' rate, as a time constant against their
// spring (Rill's tread damper, "Road Vehicle Dynamics" sec. 3.5; the same
// 10 ms TMeasyTire uses, tmeasy_tire.cpp explains it).
constexpr double kTreadTimeConstant = 10e-3;  // s
// Bounds of the slip states.  Not the file's validity ranges (KPUMIN..ALPMAX):
// those limit the Magic Formula's inputs (pac02_model.h), not the states.
constexpr double kMaxKappa = 1.5;
// The force is held over a vehicle step h while the wheel spins up against
// it: with the small spin inertia of a wheel that explicit coupling rings (a
// slip limit cycle of +-0.5 on the HMMWV lane change) when the longitudinal
// relaxation length is short against h.  PAC2002's sigma_kappa (0.11-0.18 m
// on the HMMWV file) ran clean at h = 1 ms but rang at h = 2 ms, where a
// floor of 0.19 m still rang and 0.235 m did not.  So sigma_kappa is raised
// to kMinRelaxationPerStep h when shorter (0.24 m at 2 ms, 0.12 m at 1 ms):
// an empirical numerical bound, not physics; steady states do not depend on
// it, the longitudinal transient is slower.
constexpr double kMinRelaxationPerStep = 120;  // m/s
constexpr double kMaxAlpha = 1.5;  // rad

}  // namespace

Pac02Tire::Pac02Tire(const ConfigValue& config, const CreateContext& context)
    : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0),
      params_(pac02_tire::read_params(config, context.data_path)) {
  set_properties(params_.coefficients.R0, params_.width, params_.mass, params_.inertia, params_.mu0,
                 read_contact_method(config));
  // no warning channel in the plugin API yet: once per tire, on stderr
  for (const std::string& w : params_.warnings) std::cerr << "warning: " << w << " [Tire Pac02Tire]\n";
}

Status Pac02Tire::initialize(const BuildContext& ctx) noexcept {
  const Status base = ForceElementTire::initialize(ctx);
  if (!base.ok) return base;
  return guarded([&] {
    using pac02_tire::TireSide;
    mirrored_ = false;
    if (ctx.attach_to.index <= 0 || params_.measured_side == TireSide::Unknown) return;
    // the wheel centre in the vehicle frame: y > 0 on the left (ISO 8855)
    const double y_V = (ctx.X_WV.inverse() * ctx.system.body(ctx.attach_to).p_W).y();
    constexpr double kCentreLine = 1e-3;  // m
    if (std::fabs(y_V) < kCentreLine) return;
    const TireSide mounted = y_V > 0 ? TireSide::Left : TireSide::Right;
    mirrored_ = mounted != params_.measured_side;
  });
}

ForceElementTire::Output Pac02Tire::evaluate(const tire_common::Patch& k, double) {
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
  in.alpha = std::atan(slips_.tan_alpha);  // ISO-W = Motive's sign (pac02_model.h)
  in.gamma = k.camber;
  in.vx = k.vx;
  in.friction_scale = k.mu / params_.mu0;
  in.combined = params_.combined;
  in.mirrored = mirrored_;
  in.chrono_slip_limits = params_.chrono_slip_limits;
  pac02::Detail d;
  const pac02::Forces f = pac02::evaluate(c, in, &d);

  // the damper on the states' rate (steady state: no force), always on:
  // besides the stand-still spring it damps the wheel-spin mode that the
  // relaxation model alone leaves at zeta = vx / (2 sigma omega_n), which the
  // explicit coupling to a 2 ms vehicle step cannot hold (a slip limit cycle
  // of +-0.5 in the HMMWV lane change without it)
  const double Fx = f.Fx + kTreadTimeConstant * d.Kx * slips_.kappa_rate();
  const double Fy = f.Fy + kTreadTimeConstant * d.Ky * slips_.tan_alpha_rate();

  // at stand-still the states are tread deflections: beyond the slip of
  // the force's peak (about 2 C D / K) the tread slides instead of winding
  // up further; from VXLOW on, slips up to 1.5 (and 1.5 rad)
  const double w = std::min(1.0, slips_.vx_abs / params_.vx_low);
  slips_.set_limits(2 * std::fabs(c.PCX1 * c.LCX * d.mux * Fz / d.Kx), 2 * std::fabs(c.PCY1 * c.LCY * d.muy * Fz / d.Ky),
                    w, kMaxKappa, std::tan(kMaxAlpha));

  out.force_K = Vec3(Fx, Fy, Fz);
  out.moment_K = Vec3(f.Mx, f.My, f.Mz);
  return out;
}

void Pac02Tire::integrate(const tire_common::Patch& k, double h) {
  // off the ground the states relax on their own time constant
  if (!slips_.integrate(k.in_contact, h, kTreadTimeConstant))
    throw std::runtime_error("tire " + name_ + ": non-finite slip state");
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_pac02_tire", "0.1.0", motive::plugins::Pac02Tire)
