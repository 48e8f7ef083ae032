#include "tmeasy_tire.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace motive::plugins {

namespace {

// The files give no tread stiffness; estimated from the relaxation lengths
// sigma = dF0 / c of a linear tire (Rill sec. 3.5; Pacejka, "Tire and Vehicle
// Dynamics", sec. 7.1: the lateral relaxation length is of the order of the
// radius, the longitudinal one shorter): sigma_x = r0 / 2, sigma_y = r0 at
// the nominal load, and a damper with a 10 ms time constant against the
// spring: a standing vehicle's fore-aft mode on its tread springs (about
// 4 Hz for the HMMWV) is then damped by some 25 % of critical, of which the
// explicit coupling to the vehicle step (the force is set before the step)
// takes back about a third at 2 ms steps.
constexpr double kSigmaX_r0 = 0.5;
constexpr double kSigmaY_r0 = 1.0;
constexpr double kTreadTimeConstant = 10e-3;  // s

}  // namespace

TMeasyTire::TMeasyTire(const ConfigValue& config, const CreateContext&)
    : ForceElementTire(read_string(config, "Name", "tire"), 0, 0, 0), params_(tmeasy_tire::read_params(config)) {
  set_properties(params_.unloaded_radius, params_.width, params_.mass, params_.inertia, params_.coefficients.mu0,
                 read_contact_method(config));
  const tmeasy::Coefficients& c = params_.coefficients;
  cx_ = c.x[0].dF0 / (kSigmaX_r0 * params_.unloaded_radius);
  cy_ = c.y[0].dF0 / (kSigmaY_r0 * params_.unloaded_radius);
  dx_ = kTreadTimeConstant * cx_;
  dy_ = kTreadTimeConstant * cy_;
}

ForceElementTire::Output TMeasyTire::evaluate(const tire_common::Patch& k, double) {
  Output out;
  kx_ = ky_ = 0;
  const double r0 = params_.unloaded_radius;
  const double dz = k.deflection;
  const double r_dyn = tmeasy::dynamic_radius(r0, dz);
  const tmeasy::Slips s = tmeasy::slips(k.vx, k.vy, k.omega, r_dyn);
  out.kappa = s.kappa;
  out.alpha = s.alpha;
  const double Fz = tmeasy::vertical_force(params_.vertical, dz, k.deflection_rate);
  if (Fz <= 0) return out;

  tmeasy::Detail detail;
  const tmeasy::Kinematics kin{Fz, s.kappa, s.alpha, k.camber, k.omega, r0};
  tmeasy::Forces f = tmeasy::evaluate(params_.coefficients, kin, dz, k.mu, &detail);

  // first-order tire dynamics: the tread deflections carry the force
  const tmeasy::Combined& fc = detail.combined;
  vsx_ = k.vx - r_dyn * k.omega;
  vsy_ = k.vy - detail.camber_slip * detail.v_ref;
  kx_ = fc.F_over_s / fc.sx_hat;
  ky_ = fc.F_over_s / fc.sy_hat;
  v_ref_ = detail.v_ref;
  // rolling: r_D |Omega|; sliding on a locked wheel: the sliding speed
  v_roll_ = tmeasy::relaxation_speed(r_dyn * std::fabs(k.omega), std::hypot(vsx_, vsy_), v_ref_);
  f_max_ = fc.generalized.FM;
  const double xe_rate = tmeasy::deflection_rate(xe_, vsx_, cx_, dx_, kx_, v_ref_, v_roll_);
  const double ye_rate = tmeasy::deflection_rate(ye_, vsy_, cy_, dy_, ky_, v_ref_, v_roll_);
  f.Fx = cx_ * xe_ + dx_ * xe_rate;
  f.Fy = cy_ * ye_ + dy_ * ye_rate;
  f.Mz = -detail.trail * f.Fy;
  out.force_K = Vec3(f.Fx, f.Fy, f.Fz);
  out.moment_K = Vec3(0, f.My, f.Mz);
  return out;
}

void TMeasyTire::integrate(const tire_common::Patch& k, double h) {
  if (!k.in_contact || (kx_ == 0 && ky_ == 0)) {
    // off the ground the tread springs back with its damper's time constant
    xe_ /= 1 + h * cx_ / dx_, ye_ /= 1 + h * cy_ / dy_;
    return;
  }
  xe_ = tmeasy::deflection_step(xe_, vsx_, cx_, dx_, kx_, v_ref_, v_roll_, h);
  ye_ = tmeasy::deflection_step(ye_, vsy_, cy_, dy_, ky_, v_ref_, v_roll_, h);
  // the tread's springs carry at most what the road gives: beyond, it slides
  const double spring = std::hypot(cx_ * xe_, cy_ * ye_);
  if (spring > f_max_) {
    const double scale = f_max_ / spring;
    xe_ *= scale, ye_ *= scale;
  }
  if (!std::isfinite(xe_) || !std::isfinite(ye_))
    throw std::runtime_error("tire " + name_ + ": non-finite tread deflection");
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_tmeasy_tire", "0.1.0", motive::plugins::TMeasyTire)
