#include "mf_tire.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace motive::plugins {

namespace {

// The tread damper, slip bounds and relaxation floor of Pac02Tire
// (pac02_tire.cpp says why each is there and how it was found).
constexpr double kTreadTimeConstant = 10e-3;   // s
constexpr double kMaxKappa = 1.5;
constexpr double kMinRelaxationPerStep = 120;  // m/s
constexpr double kMaxAlpha = 1.5;              // rad

}  // namespace

MFTire::MFTire(const ConfigValue& config, const CreateContext& context)
    : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0),
      params_(mf_tire::read_params(config, context.data_path)) {
  set_properties(params_.coefficients.R0, params_.width, params_.mass, params_.inertia, params_.mu0,
                 read_contact_method(config));
  for (const std::string& w : params_.warnings) std::cerr << "warning: " << w << " [Tire MFTire]\n";
}

Status MFTire::initialize(const BuildContext& ctx) noexcept {
  const Status base = ForceElementTire::initialize(ctx);
  if (!base.ok) return base;
  return guarded([&] {
    using mf_tire::TireSide;
    mirrored_ = false;
    if (ctx.attach_to.index <= 0 || params_.measured_side == TireSide::Unknown) return;
    const double y_V = (ctx.X_WV.inverse() * ctx.system.body(ctx.attach_to).p_W).y();
    constexpr double kCentreLine = 1e-3;  // m: a tire rig
    if (std::fabs(y_V) < kCentreLine) return;
    const TireSide mounted = y_V > 0 ? TireSide::Left : TireSide::Right;
    mirrored_ = mounted != params_.measured_side;
  });
}

ForceElementTire::Output MFTire::evaluate(const tire_common::Patch& k, double) {
  Output out;
  const mf61::Coefficients& c = params_.coefficients;
  const double r_e = tire_common::effective_rolling_radius(c.R0, k.deflection);
  const tire_common::Slips s = tire_common::practical_slips(k.vx, k.vy, k.omega, r_e);
  out.kappa = s.kappa;
  out.alpha = s.alpha;
  slips_.set_inputs(k, r_e);
  const double Fz = params_.vertical.force(k.deflection, k.deflection_rate);
  if (Fz <= 0) return out;

  mf61::Inputs in;
  in.Fz = Fz;
  in.kappa = slips_.kappa;
  in.alpha = std::atan(slips_.tan_alpha);
  in.gamma = k.camber;
  in.p = params_.pressure;
  in.vx = k.vx;
  in.omega = k.omega;
  in.vc = std::max(std::hypot(k.vx, k.vy), params_.vx_low);  // Vc', kept finite at stand-still
  in.friction_scale = k.mu / params_.mu0;
  in.combined = params_.combined;
  in.mirrored = mirrored_;
  mf61::Detail d;
  const mf61::Forces f = mf61::evaluate(c, in, &d);

  const mf_tire::Relaxation r = mf_tire::relaxation_lengths(params_, std::min(Fz, c.FZMAX), d);
  slips_.sigma_kappa = std::max({r.sigma_kappa, 1e-3, kMinRelaxationPerStep * vehicle_step_});
  slips_.sigma_alpha = std::max(r.sigma_alpha, 1e-3);

  // the tread damper on the states' rate (no force in a steady state)
  const double Fx = f.Fx + kTreadTimeConstant * d.Kx * slips_.kappa_rate();
  const double Fy = f.Fy + kTreadTimeConstant * d.Ky * slips_.tan_alpha_rate();
  const double w = std::min(1.0, slips_.vx_abs / params_.vx_low);
  const double Kx = std::fabs(d.Kx) > 1e-9 ? d.Kx : 1e-9, Ky = std::fabs(d.Ky) > 1e-9 ? d.Ky : -1e-9;
  slips_.set_limits(2 * std::fabs(c.PCX1 * c.LCX * d.mux * Fz / Kx), 2 * std::fabs(c.PCY1 * c.LCY * d.muy * Fz / Ky), w,
                    kMaxKappa, std::tan(kMaxAlpha));

  out.force_K = Vec3(Fx, Fy, Fz);
  out.moment_K = Vec3(f.Mx, f.My, f.Mz);
  return out;
}

void MFTire::integrate(const tire_common::Patch& k, double h) {
  if (!slips_.integrate(k.in_contact, h, kTreadTimeConstant))
    throw std::runtime_error("tire " + name_ + ": non-finite slip state");
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_mf_tire", "0.1.0", motive::plugins::MFTire)
