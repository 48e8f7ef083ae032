#include "pac02_formula.h"

#include <algorithm>
#include <cmath>

namespace motive::plugins::pac02_tire {

SlipStateForces Formula::evaluate(const Params& p, const tire_common::Patch& k, double Fz, double kappa, double alpha,
                                  bool mirrored) {
  const pac02::Coefficients& c = p.coefficients;
  SlipStateForces out;
  if (p.file_relaxation) {
    const pac02::Relaxation r = pac02::relaxation_lengths(c, Fz, k.camber);
    out.sigma_kappa = std::max(r.sigma_kappa, 1e-3);
    out.sigma_alpha = std::max(r.sigma_alpha, 1e-3);
  } else {
    out.sigma_kappa = p.sigma_kappa_fixed;
    out.sigma_alpha = p.sigma_alpha_fixed;
  }

  pac02::Inputs in;
  in.Fz = Fz;
  in.kappa = kappa;
  in.alpha = alpha;  // ISO-W = Motive's sign (pac02_model.h)
  in.gamma = k.camber;
  in.vx = k.vx;
  in.friction_scale = k.mu / p.mu0;
  in.combined = p.combined;
  in.mirrored = mirrored;
  in.chrono_slip_limits = p.chrono_slip_limits;
  pac02::Detail d;
  const pac02::Forces f = pac02::evaluate(c, in, &d);

  out.Fx = f.Fx, out.Fy = f.Fy;
  out.moment_K = Vec3(f.Mx, f.My, f.Mz);
  out.Kx = d.Kx, out.Ky = d.Ky;
  // the slips of the peaks, about 2 C D / K
  out.kappa_peak = 2 * std::fabs(c.PCX1 * c.LCX * d.mux * Fz / d.Kx);
  out.tan_alpha_peak = 2 * std::fabs(c.PCY1 * c.LCY * d.muy * Fz / d.Ky);
  return out;
}

}  // namespace motive::plugins::pac02_tire
