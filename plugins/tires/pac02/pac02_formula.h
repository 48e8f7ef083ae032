// PAC2002 at the contact-patch slip states, for the plugins that run it in
// the Magic Formula tire shell (magic_formula_tire.h): Pac02Tire and
// PacejkaTire, Chrono's older JSON form of the same model.
#pragma once

#include "magic_formula_tire.h"
#include "pac02_model.h"
#include "pac02_params.h"

namespace motive::plugins::pac02_tire {

struct Formula {
  using Params = pac02_tire::Params;
  // The model (pac02_model.h) at load Fz, slip states kappa and alpha (rad),
  // camber and friction of the patch k; the relaxation lengths are the
  // file's (PTX, PTY) or the fixed ones.
  static SlipStateForces evaluate(const Params& p, const tire_common::Patch& k, double Fz, double kappa, double alpha,
                                  bool mirrored);
};

}  // namespace motive::plugins::pac02_tire
