#include "mf_tire.h"

#include <algorithm>
#include <cmath>

namespace motive::plugins {

MFTire::MFTire(const ConfigValue& config, const CreateContext& context)
    : MagicFormulaTire(config, [&] { return mf_tire::read_params(config, context.data_path); }, kTemplate) {}

SlipStateForces mf_tire::Formula::evaluate(const Params& p, const tire_common::Patch& k, double Fz, double kappa,
                                           double alpha, bool mirrored) {
  const mf61::Coefficients& c = p.coefficients;
  mf61::Inputs in;
  in.Fz = Fz;
  in.kappa = kappa;
  in.alpha = alpha;
  in.gamma = k.camber;
  in.p = p.pressure;
  in.vx = k.vx;
  in.omega = k.omega;
  in.vc = std::max(std::hypot(k.vx, k.vy), p.vx_low);  // Vc', kept finite at stand-still
  in.friction_scale = k.mu / p.mu0;
  in.combined = p.combined;
  in.mirrored = mirrored;
  mf61::Detail d;
  const mf61::Forces f = mf61::evaluate(c, in, &d);

  SlipStateForces out;
  const mf_tire::Relaxation r = relaxation_lengths(p, std::min(Fz, c.FZMAX), d);
  out.sigma_kappa = std::max(r.sigma_kappa, 1e-3);
  out.sigma_alpha = std::max(r.sigma_alpha, 1e-3);
  out.Fx = f.Fx, out.Fy = f.Fy;
  out.moment_K = Vec3(f.Mx, f.My, f.Mz);
  out.Kx = d.Kx, out.Ky = d.Ky;
  // the slips of the peaks, about 2 C D / K (a slip stiffness kept off zero)
  const double Kx = std::fabs(d.Kx) > 1e-9 ? d.Kx : 1e-9, Ky = std::fabs(d.Ky) > 1e-9 ? d.Ky : -1e-9;
  out.kappa_peak = 2 * std::fabs(c.PCX1 * c.LCX * d.mux * Fz / Kx);
  out.tan_alpha_peak = 2 * std::fabs(c.PCY1 * c.LCY * d.muy * Fz / Ky);
  return out;
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_mf_tire", "0.1.0", motive::plugins::MFTire)
