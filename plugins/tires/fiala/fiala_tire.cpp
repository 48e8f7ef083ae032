#include "fiala_tire.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motive::plugins {

namespace {

// Near stand-still the relaxation equations leave the standing tire an
// undamped spring (C / sigma on the patch's displacement).  As in the
// low-speed correction of MF-Tyre's transient model (Pacejka, "Tire and
// Vehicle Dynamics", 3rd ed., ch. 8: damping added below a speed V_low, faded
// out with 0.5 (1 + cos(pi |vx| / V_low))), a damper on the slip velocity
// acts below kLowSpeed: kDampingTime times the spring.  Every damper here is
// explicit in the vehicle step, so it is capped at half the wheel's
// equivalent mass I / r0^2 (the tire's own inertia) over the step.
constexpr double kLowSpeed = 1.0;       // m/s
// The relaxation model's own damping of the wheel's spin against the carcass
// spring is v / (2 sigma omega) of critical (a mass on a spring and damper in
// series), a few per cent for the HMMWV's 2 m: on the vehicle the spin mode
// rang at 12 Hz through the driveline (kappa +-0.06 at 12 m/s).  A carcass damper in parallel with the
// longitudinal spring (Kelvin-Voigt, as Rill's tread model has, "Road Vehicle
// Dynamics" sec. 3.5) with a 10 ms time constant damps it; in steady state
// (d kappa'/dt = 0) it adds nothing.
constexpr double kCarcassTime = 0.01;   // s
constexpr double kDampingTime = 0.1;    // s
constexpr double kAirborneTime = 0.01;  // s, carcass springing back off the ground
constexpr double kRollingSpeedBlend = 0.1;  // m/s, rolling resistance faded in below

// The steady-state model's slips divide by |vx| (Chrono::Vehicle
// ChFialaTire), which Chrono leaves singular at stand-still.  Laterally
// |vx| is kept at least kMinSlipSpeed: a damper C_alpha / kMinSlipSpeed on
// vy, a tenth of a vehicle's wheel load over 2 ms steps.  Longitudinally the
// slip stiffness is a damper c = C_kappa / |vx| on the slip velocity, held
// over the vehicle step h (forces are explicit): the wheel's spin then
// follows e_{n+1} = (1 - h c r0^2 / I) e_n, which rings above 1 and diverges
// above 2 (below 6 m/s for the HMMWV's tire at 2 ms).  So |vx| is kept at
// least h C_kappa r0^2 / (kSpinStepRatio I), I the tire's spin inertia (the
// rim adds to it: a margin); above that speed the slips are Chrono's.
constexpr double kMinSlipSpeed = 1.0;   // m/s
constexpr double kSpinStepRatio = 1.5;  // -, between deadbeat (1) and the limit (2)

double low_speed_fade(double vx) {
  const double v = std::fabs(vx);
  return v >= kLowSpeed ? 0.0 : 0.5 * (1 + std::cos(std::numbers::pi * v / kLowSpeed));
}

}  // namespace

FialaTire::FialaTire(const ConfigValue& config, const CreateContext&)
    : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0), params_(fiala_tire::read_params(config)) {
  set_properties(params_.unloaded_radius, params_.width, params_.mass, params_.inertia, params_.mu0,
                 read_contact_method(config));
  // integrate the slip states with the patch after the vehicle's step
  // (force_element_tire.h: against a limit cycle of the spin mode)
  find_contact_after_step_ = params_.slip_model == fiala_tire::SlipModel::Relaxation;
  vertical_ = params_.vertical_load();
  sigma_kappa_ = std::max(params_.sigma_kappa, fiala_tire::kMinRelaxationLength);
  sigma_alpha_ = std::max(params_.sigma_alpha, fiala_tire::kMinRelaxationLength);
}

double FialaTire::rolling_resistance(const tire_common::Patch& k, double Fz) const {
  // opposes the spin, faded in over a rolling speed of kRollingSpeedBlend
  // (Chrono fades it in over |vx| 0.125..0.5 m/s; on the spin it also
  // vanishes for a wheel locked while sliding)
  const double r_e = tire_common::effective_rolling_radius(params_.unloaded_radius, k.deflection);
  const double roll = std::clamp(r_e * k.omega / kRollingSpeedBlend, -1.0, 1.0);
  // steady state: the ADAMS Fiala's My = -RR Fz sgn(omega), "Rolling
  // Resistance" a lever arm in m (MSC ADAMS/Tire Fiala manual; Chrono::Vehicle
  // ChFialaTire); relaxation (Motive's): a coefficient fr, My = -fr Fz r_e
  const double arm = relaxed() ? params_.rolling_resistance * r_e : params_.rolling_resistance;
  return -arm * Fz * roll;
}

ForceElementTire::Output FialaTire::evaluate(const tire_common::Patch& k, double time) {
  if (params_.slip_model == fiala_tire::SlipModel::SteadyState) return evaluate_steady(k);
  return evaluate_relaxed(k, time);
}

ForceElementTire::Output FialaTire::evaluate_steady(const tire_common::Patch& k) {
  Output out;
  const fiala::Coefficients& c = params_.coefficients;
  // Chrono::Vehicle ChFialaTire's kinematics: the slip velocity at the loaded
  // radius r0 - deflection, kappa = -vsx / |vx|, alpha = atan2(vy, |vx|)
  const double r0 = params_.unloaded_radius;
  const double vsx = k.vx - k.omega * (r0 - k.deflection);
  const double spin_floor = vehicle_step_ * c.C_kappa * r0 * r0 / (kSpinStepRatio * params_.inertia.y());
  const double kappa = -vsx / std::max({std::fabs(k.vx), kMinSlipSpeed, spin_floor});
  const double alpha = std::atan2(k.vy, std::max(std::fabs(k.vx), kMinSlipSpeed));
  out.kappa = kappa;
  out.alpha = alpha;
  Fz_ = vertical_.force(k.deflection, k.deflection_rate);
  if (Fz_ <= 0) return out;
  // U at the comprehensive slip, scaled by the terrain's friction over the
  // data's.  (Chrono scales U after it has placed the critical slips, so
  // its forces jump there when the two frictions differ; here the scaled U
  // places them, the same forces when they agree.)
  mu_ = fiala::friction(c, kappa, std::tan(alpha), k.mu / params_.mu0);
  const fiala::Forces f = fiala::adams_forces(c, Fz_, kappa, alpha, mu_, params_.width);
  out.force_K = Vec3(f.Fx, f.Fy, Fz_);
  out.moment_K = Vec3(0, rolling_resistance(k, Fz_), f.Mz);
  return out;
}

ForceElementTire::Output FialaTire::evaluate_relaxed(const tire_common::Patch& k, double) {
  Output out;
  const fiala::Coefficients& c = params_.coefficients;
  const double kappa = slip_.u / sigma_kappa_;
  const double tan_alpha = slip_.w / sigma_alpha_;
  out.kappa = kappa;
  out.alpha = std::atan(tan_alpha);
  Fz_ = vertical_.force(k.deflection, k.deflection_rate);
  if (Fz_ <= 0) return out;

  // friction falls with the kinematic slip (the sliding state, not the carcass's)
  const double r_e = tire_common::effective_rolling_radius(params_.unloaded_radius, k.deflection);
  const tire_common::Slips kinematic = tire_common::practical_slips(k.vx, k.vy, k.omega, r_e);
  mu_ = fiala::friction(c, kinematic.kappa, std::tan(kinematic.alpha), k.mu / params_.mu0);
  const double a = fiala::half_contact_length(params_.unloaded_radius, k.deflection);
  fiala::Forces f = fiala::steady_forces(c, Fz_, kappa, tan_alpha, mu_, a);

  // dampers (explicit in the vehicle step, so capped by the wheel's mass
  // I / r0^2 over the tire step), then no more than friction
  const double r0 = params_.unloaded_radius;
  const double cap = 0.5 * params_.inertia.y() / (r0 * r0) / step_;
  const double vsx = r_e * k.omega - k.vx;
  const double u_rate = vsx - std::fabs(k.vx) / sigma_kappa_ * slip_.u;
  f.Fx += std::min(kCarcassTime * c.C_kappa / sigma_kappa_, cap) * u_rate;
  if (const double fade = low_speed_fade(k.vx); fade > 0) {
    f.Fx += std::min(kDampingTime * c.C_kappa / sigma_kappa_, cap) * fade * vsx;
    f.Fy -= std::min(kDampingTime * c.C_alpha / sigma_alpha_, cap) * fade * k.vy;
  }
  const double limit = mu_ * Fz_, F = std::hypot(f.Fx, f.Fy);
  if (F > limit) f.Fx *= limit / F, f.Fy *= limit / F;
  out.force_K = Vec3(f.Fx, f.Fy, Fz_);
  out.moment_K = Vec3(0, rolling_resistance(k, Fz_), f.Mz);
  return out;
}

void FialaTire::integrate(const tire_common::Patch& k, double h) {
  if (params_.slip_model == fiala_tire::SlipModel::SteadyState) return;  // no states
  if (!k.in_contact || Fz_ <= 0) {
    slip_.u /= 1 + h / kAirborneTime, slip_.w /= 1 + h / kAirborneTime;
    return;
  }
  const double r_e = tire_common::effective_rolling_radius(params_.unloaded_radius, k.deflection);
  const double v = std::fabs(k.vx);
  const fiala::Coefficients& c = params_.coefficients;
  const double limit = 3 * mu_ * Fz_;
  // slope ratio of the brush characteristic at the combined normalized slip:
  // dF/dpsi = 3 mu Fz (1 - psi)^2 (exact in pure slip, slip_relaxation.h)
  const double psi_now = std::hypot(c.C_kappa * slip_.u / sigma_kappa_, c.C_alpha * slip_.w / sigma_alpha_) / limit;
  const double rest = 1 - std::min(psi_now, 1.0);
  slip_.u = tire_common::relax(slip_.u, r_e * k.omega - k.vx, v / sigma_kappa_, rest * rest, h);
  slip_.w = tire_common::relax(slip_.w, k.vy, v / sigma_alpha_, rest * rest, h);
  // the carcass carries at most full sliding (psi = 1): beyond, the patch slides
  const double psi = std::hypot(c.C_kappa * slip_.u / sigma_kappa_, c.C_alpha * slip_.w / sigma_alpha_) / limit;
  if (psi > 1) slip_.u /= psi, slip_.w /= psi;
  if (!std::isfinite(slip_.u) || !std::isfinite(slip_.w))
    throw std::runtime_error("tire " + name_ + ": non-finite slip state");
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_fiala_tire", "0.1.0", motive::plugins::FialaTire)
