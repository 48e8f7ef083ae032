// Suspension LeafspringAxle: Chrono::Vehicle's leaf-spring solid axle as
// Chrono models it (ChLeafspringAxle / LeafspringAxle.cpp, release 9/10):
// the leaves are not bodies; their rate is a spring between chassis and
// axle.
//   - axle tube at "Axle Tube"/"COM" (not mirrored), axes of R, principal
//     "Inertia"; guided on the chassis by a revolute-prismatic joint at its
//     centre: it rolls about R's x and moves along R's z (Chrono's joint
//     frame is the chassis turned a quarter about y);
//   - per side a spindle at "Spindle"/"COM" turning on the tube about its y
//     axis, oriented by "Camber Angle (deg)" and "Toe Angle (deg)";
//   - per side a spring ("Spring": "Spring Coefficient", "Free Length",
//     optional "Preload", and Chrono's stops when both "Minimum Length" and
//     "Maximum Length" are given) and a shock ("Shock": "Damping
//     Coefficient", degressive with "Degressivity Compression" and
//     "Degressivity Expansion"), chassis to tube, "Location Chassis" to
//     "Location Axle" (mirrored); the laws are Chrono's (chrono_tsda.h);
//   - axle shafts ("Axle"/"Inertia"), Chrono's sign.
// Not steerable (Chrono's IsSteerable is false): built with a steering
// link it refuses before anything runs.
#pragma once

#include <span>

#include "../common/leafspring_common.h"

namespace motive::plugins {

class LeafspringAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "LeafspringAxle";
  static constexpr const char* kMeaning =
      "solid axle on leaf springs (a spring and a shock per side), guided to roll and rise";
  static std::span<const motive_param> parameters();

  using Params = leafspring::LeafParams;

  LeafspringAxle(const ConfigValue& config, const CreateContext& context);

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
