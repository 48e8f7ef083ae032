// Suspension SAEToeBarLeafspringAxle: Chrono::Vehicle's steerable solid axle
// on SAE three-link leaf springs with a toe bar
// (ChSAEToeBarLeafspringAxle / SAEToeBarLeafspringAxle.cpp, release 9/10):
// the SAELeafspringAxle's tube, leaf chains, auxiliary springs and shocks
// (sae_leafspring_common.h) and the toe-bar steering of the ToeBar axles
// (toebar_steering.h) with Chrono's two differences for this template:
//   - the knuckles take the chassis' axes (their "Inertia" in those axes);
//   - "Knuckle"/"Location Draglink" with y > 0 joins the draglink to the
//     left knuckle, with y < 0 to the right one at that point.
// Otherwise: per side a knuckle revolute to the tube about the kingpin
// ("Location Upper" to "Location Lower"), the spindle on it, the tierod (toe
// bar) spherical on the left knuckle and universal on the right one, the
// draglink spherical on the steering link (the chassis when the axle is not
// steered) at "Draglink"/"Location Chassis" and universal on the knuckle.
#pragma once

#include <span>

#include "../common/sae_leafspring_common.h"
#include "../common/toebar_steering.h"

namespace motive::plugins {

class SAEToeBarLeafspringAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "SAEToeBarLeafspringAxle";
  static constexpr const char* kMeaning =
      "steerable solid axle on SAE three-link leaf springs: knuckles on kingpins, a toe bar, a draglink";
  static std::span<const motive_param> parameters();

  struct Params {
    sae_leaf::Params sae;     // axle, leaves, springs, shocks
    toebar::Params steering;  // knuckles, toe bar, draglink
  };

  SAEToeBarLeafspringAxle(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return knuckle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId antiroll_body(Side) const noexcept override { return tube_; }
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  BodyId tube_;
  BodyId spindle_[2], knuckle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
