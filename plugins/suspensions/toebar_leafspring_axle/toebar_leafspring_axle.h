// Suspension ToeBarLeafspringAxle: Chrono::Vehicle's steerable leaf-spring
// solid axle with a toe bar (ChToeBarLeafspringAxle /
// ToeBarLeafspringAxle.cpp, release 9/10): the LeafspringAxle's tube, guide,
// springs and shocks (leafspring_common.h), and
//   - per side a knuckle, revolute to the tube about the kingpin from
//     "Location Upper" to "Location Lower", its axes those of the spindle at
//     design; the spindle turns on it (camber, toe as in the LeafspringAxle);
//   - the tierod (toe bar), one body between the knuckles at
//     "Tierod"/"Location Knuckle": spherical to the left knuckle, universal
//     to the right one (cross along R's x in the rod and R's z in the
//     knuckle);
//   - the draglink, from the steering link (or the chassis when the axle is
//     not steered) at "Draglink"/"Location Chassis", spherical, to the left
//     knuckle's "Location Draglink", universal (Chrono's default: the left
//     knuckle is actuated).  Its axes: z from the knuckle end to the
//     steering end, y along the cross product of the two ends' positions.
//     Chrono crosses their world positions, so its draglink axes depend on
//     where the vehicle starts; here their positions in the vehicle frame
//     V (the same for a vehicle started at the world origin).
#pragma once

#include <span>

#include "../common/leafspring_common.h"
#include "../common/toebar_steering.h"

namespace motive::plugins {

class ToeBarLeafspringAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "ToeBarLeafspringAxle";
  static constexpr const char* kMeaning =
      "steerable solid axle on leaf springs: knuckles on kingpins, a toe bar, a draglink to the left knuckle";
  static std::span<const motive_param> parameters();

  struct Params {
    leafspring::LeafParams leaf;
    toebar::Params steering;  // knuckles, toe bar, draglink
  };

  ToeBarLeafspringAxle(const ConfigValue& config, const CreateContext& context);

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
