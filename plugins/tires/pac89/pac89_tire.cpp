#include "pac89_tire.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace motive::plugins {

namespace {

// Damper on the slip states' rate (magic_formula_tire.h explains it).
constexpr double kTreadTimeConstant = 10e-3;  // s
constexpr double kVxLow = 1.0;                // m/s, below which the states are bounded by sliding
constexpr double kDeg = 180 / M_PI;
constexpr double kMinRelaxationPerStep = 120;  // m/s (magic_formula_tire.h explains it)

}  // namespace

Pac89Tire::Pac89Tire(const ConfigValue& config, const CreateContext&)
    : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0), params_(pac89_tire::read_params(config)) {
  set_properties(params_.unloaded_radius, params_.width, params_.mass, params_.inertia, params_.mu0,
                 read_contact_method(config));
}

ForceElementTire::Output Pac89Tire::evaluate(const tire_common::Patch& k, double) {
  Output out;
  const double r0 = params_.unloaded_radius;
  const tire_common::Slips s = slips_.set_patch(k, r0);
  out.kappa = s.kappa, out.alpha = s.alpha;
  const double Fz = params_.vertical.force(k.deflection, k.deflection_rate);
  if (Fz <= 0) return out;

  // slopes at zero slip, per unit slip and per radian
  const double Fz_kN = Fz / 1000, gamma_deg = k.camber * kDeg;
  const pac89::Curve x = pac89::longitudinal(params_.coefficients, Fz_kN);
  const pac89::Curve y = pac89::lateral(params_.coefficients, Fz_kN, gamma_deg);
  const double C_kappa = std::fabs(x.B * x.C * x.D) * 100;
  const double C_alpha = std::fabs(y.B * y.C * y.D) * kDeg;
  // and at least kMinRelaxationPerStep h (magic_formula_tire.h explains why)
  slips_.sigma_kappa = std::max(0.5 * r0, kMinRelaxationPerStep * vehicle_step_);
  slips_.sigma_alpha =
      params_.lateral_stiffness > 0 ? std::clamp(C_alpha / params_.lateral_stiffness, 0.02, 2 * r0) : r0;

  pac89::Inputs in;
  in.Fz = Fz;
  in.kappa = slips_.kappa;
  in.alpha = std::atan(slips_.tan_alpha);
  in.gamma = k.camber;
  in.friction_scale = k.mu / params_.mu0;
  in.chrono_limits = params_.chrono_limits;
  const pac89::Forces f = pac89::evaluate(params_.coefficients, in);

  // the damper of Pac02Tire (magic_formula_tire.h), always on; Fx rises with
  // kappa, Fy falls with Motive's alpha
  // kappa_rate grows without bound at stand-still (omega r over sigma) while
  // the state is held at its sliding bound, so the damper alone could ask
  // the road for more than friction gives: the tread slides at the peak D
  // (mu Fz), no more.  Unclamped, the open differential's counter-rotation
  // mode diverged at touch-down (0.03 m/s) in the lane change.
  const double Dx = std::fabs(x.D) * in.friction_scale, Dy = std::fabs(y.D) * in.friction_scale;
  const double Fx = std::clamp(f.Fx + kTreadTimeConstant * C_kappa * slips_.kappa_rate(), -Dx, Dx);
  const double Fy = std::clamp(f.Fy - kTreadTimeConstant * C_alpha * slips_.tan_alpha_rate(), -Dy, Dy);
  const double My = -std::tanh(k.vx / 0.1) * params_.rolling_resistance * Fz * r0;
  // the stand-still bound of the states, as Pac02Tire: the slip of the peak
  const double w = std::min(1.0, slips_.vx_abs / kVxLow);
  slips_.set_limits(std::fabs(2 * x.C * x.D / C_kappa), std::fabs(2 * y.C * y.D / C_alpha), w, 1.5, std::tan(1.5));
  out.force_K = Vec3(Fx, Fy, Fz);
  out.moment_K = Vec3(0, My, f.Mz);
  return out;
}

void Pac89Tire::integrate(const tire_common::Patch& k, double h) {
  // implicit Euler of the relaxation equations, as Pac02Tire (transient_slips.h)
  if (!slips_.integrate(k.in_contact, h, kTreadTimeConstant))
    throw std::runtime_error("tire " + name_ + ": non-finite slip state");
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_pac89_tire", "0.1.0", motive::plugins::Pac89Tire)
