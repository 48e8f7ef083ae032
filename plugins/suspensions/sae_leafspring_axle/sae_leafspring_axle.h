// Suspension SAELeafspringAxle: Chrono::Vehicle's solid axle on SAE
// three-link leaf springs (ChSAELeafspringAxle / SAELeafspringAxle.cpp,
// release 9/10), the leaves as bodies (sae_leafspring_common.h):
//   - axle tube at "Axle Tube"/"COM" (not mirrored), axes of R, principal
//     "Inertia"; no guide joint: the two leaves locate it;
//   - per side a spindle at "Spindle"/"COM" turning on the tube about its y
//     axis, oriented by "Camber Angle (deg)" and "Toe Angle (deg)";
//   - per side the leaf chain from "Leafspring": front leaf, clamp halves A
//     and B, rear leaf and shackle, its joints and four rotational springs
//     whose rates follow from "Vertical Stiffness", "Stiffness Bias" and
//     "Lateral Stiffness";
//   - per side an "Auxiliary Spring" and a "Shock", chassis to tube (Chrono's
//     laws, chrono_tsda.h), and the axle shaft ("Axle"/"Inertia").
// Not steerable (Chrono's IsSteerable is false): built with a steering
// link it refuses before anything runs.
#pragma once

#include <span>

#include "../common/sae_leafspring_common.h"

namespace motive::plugins {

class SAELeafspringAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "SAELeafspringAxle";
  static constexpr const char* kMeaning =
      "solid axle on SAE three-link leaf springs (front leaf, clamp, rear leaf, shackle as bodies)";
  static std::span<const motive_param> parameters();

  using Params = sae_leaf::Params;

  SAELeafspringAxle(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  BodyId upright(Side) const noexcept override { return tube_; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId antiroll_body(Side) const noexcept override { return tube_; }
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  BodyId tube_;
  BodyId spindle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
