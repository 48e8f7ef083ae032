#include "tmsimple_tire.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motive::plugins {

namespace {

// Low-speed damping of the standing tire's spring, as in fiala_tire.cpp
// (cf. MF-Tyre's low-speed correction, Pacejka, "Tire and Vehicle Dynamics",
// 3rd ed., ch. 8: damping below V_low faded out with
// 0.5 (1 + cos(pi |vx| / V_low))); dampers capped as there.
constexpr double kLowSpeed = 1.0;           // m/s
// A carcass damper in parallel with the longitudinal spring, 10 ms time
// constant, against the wheel-spin ringing (fiala_tire.cpp explains it).
constexpr double kCarcassTime = 0.01;       // s
constexpr double kDampingTime = 0.1;        // s
constexpr double kAirborneTime = 0.01;      // s
constexpr double kRollingSpeedBlend = 0.1;  // m/s
// exp(-s / A) = 1 % : the characteristic is within 1 % of its sliding value
constexpr double kSlidingSlipOverA = 4.6;

double low_speed_fade(double vx) {
  const double v = std::fabs(vx);
  return v >= kLowSpeed ? 0.0 : 0.5 * (1 + std::cos(std::numbers::pi * v / kLowSpeed));
}

}  // namespace

TMsimpleTire::TMsimpleTire(const ConfigValue& config, const CreateContext&)
    : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0), params_(tmsimple_tire::read_params(config)) {
  set_properties(params_.unloaded_radius, params_.width, params_.mass, params_.inertia, params_.coefficients.mu0,
                 read_contact_method(config));
  // integrate the slip states with the patch after the vehicle's step
  // (force_element_tire.h: against a limit cycle of the spin mode)
  find_contact_after_step_ = true;
  vertical_ = params_.vertical_load();
}

ForceElementTire::Output TMsimpleTire::evaluate(const tire_common::Patch& k, double) {
  Output out;
  const double sx = slip_.u / params_.sigma_kappa;
  const double tan_alpha = slip_.w / params_.sigma_alpha;
  out.kappa = sx;
  out.alpha = std::atan(tan_alpha);
  const double Fz = vertical_.force(k.deflection, k.deflection_rate);
  loaded_ = Fz > 0;
  if (!loaded_) return out;

  const tmsimple::Coefficients& c = params_.coefficients;
  const tmsimple::Curve cx = tmsimple::curve_at(c, c.x, Fz, k.mu);
  const tmsimple::Curve cy = tmsimple::curve_at(c, c.y, Fz, k.mu);
  const tmsimple::Shape kx = tmsimple::shape(cx), ky = tmsimple::shape(cy);
  shape_x_ = kx, shape_y_ = ky;
  sx_limit_ = kSlidingSlipOverA * kx.A;
  sy_limit_ = kSlidingSlipOverA * ky.A;
  tmsimple::Forces f = tmsimple::combined(kx, ky, sx, -tan_alpha);
  // aligning moment from the pneumatic trail (tmsimple_model.h), on the
  // characteristic's Fy: the dampers below are no force of the patch's
  // pressure distribution
  const tmsimple::Trail trail = tmsimple::estimated_trail(c, ky, Fz);
  const double n = tmsimple::trail_over_length(trail, -tan_alpha) *
                   tmsimple::contact_length(params_.unloaded_radius, k.deflection);
  const double Mz = -n * f.Fy;

  const double r_e = tire_common::effective_rolling_radius(params_.unloaded_radius, k.deflection);
  // dampers (explicit in the vehicle step, so capped by the wheel's mass
  // I / r0^2 over the tire step), then no more than the friction ellipse of the two maxima
  const double r0 = params_.unloaded_radius;
  const double cap = 0.5 * params_.inertia.y() / (r0 * r0) / step_;
  const double vsx = r_e * k.omega - k.vx;
  const double u_rate = vsx - std::fabs(k.vx) / params_.sigma_kappa * slip_.u;
  f.Fx += std::min(kCarcassTime * cx.dF0 / params_.sigma_kappa, cap) * u_rate;
  if (const double fade = low_speed_fade(k.vx); fade > 0) {
    f.Fx += std::min(kDampingTime * cx.dF0 / params_.sigma_kappa, cap) * fade * vsx;
    f.Fy -= std::min(kDampingTime * cy.dF0 / params_.sigma_alpha, cap) * fade * k.vy;
  }
  const double e = std::hypot(f.Fx / cx.FM, f.Fy / cy.FM);
  if (e > 1) f.Fx /= e, f.Fy /= e;
  // rolling resistance opposes the spin
  const double roll = std::clamp(r_e * k.omega / kRollingSpeedBlend, -1.0, 1.0);
  const double My = -c.rolling_resistance * Fz * r_e * roll;
  out.force_K = Vec3(f.Fx, f.Fy, Fz);
  out.moment_K = Vec3(0, My, Mz);
  return out;
}

void TMsimpleTire::integrate(const tire_common::Patch& k, double h) {
  if (!k.in_contact || !loaded_) {
    slip_.u /= 1 + h / kAirborneTime, slip_.w /= 1 + h / kAirborneTime;
    return;
  }
  const double r_e = tire_common::effective_rolling_radius(params_.unloaded_radius, k.deflection);
  const double v = std::fabs(k.vx);
  // slope ratios of the two characteristics at the combined slip:
  // F'(s) / F'(0) = exp(-s / A) cos(B (1 - exp(-s / A))) (slip_relaxation.h)
  const double s = std::hypot(slip_.u / params_.sigma_kappa, slip_.w / params_.sigma_alpha);
  const auto slope_ratio = [s](const tmsimple::Shape& q) {
    if (!(q.A > 0)) return 1.0;
    const double e = std::exp(-s / q.A);
    return e * std::cos(q.B * (1 - e));
  };
  slip_.u = tire_common::relax(slip_.u, r_e * k.omega - k.vx, v / params_.sigma_kappa, slope_ratio(shape_x_), h);
  slip_.w = tire_common::relax(slip_.w, k.vy, v / params_.sigma_alpha, slope_ratio(shape_y_), h);
  // beyond the sliding slip the force no longer changes: the carcass stops
  // winding up there (else a spinning wheel at rest would store metres of it)
  const double e = std::hypot(slip_.u / (params_.sigma_kappa * sx_limit_), slip_.w / (params_.sigma_alpha * sy_limit_));
  if (e > 1) slip_.u /= e, slip_.w /= e;
  if (!std::isfinite(slip_.u) || !std::isfinite(slip_.w))
    throw std::runtime_error("tire " + name_ + ": non-finite slip state");
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_tmsimple_tire", "0.1.0", motive::plugins::TMsimpleTire)
