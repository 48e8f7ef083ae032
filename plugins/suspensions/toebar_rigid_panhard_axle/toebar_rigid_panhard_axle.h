// Suspension ToeBarRigidPanhardAxle: Chrono::Vehicle's steerable solid axle
// on a planar guide with a Panhard rod, an anti-roll bar and a toe bar
// (ChToeBarRigidPanhardAxle / ToeBarRigidPanhardAxle.cpp, release 9/10),
// as in Chrono's G500 front axle: rigid_panhard_common.h's tube, guide,
// rod, bar, springs and shocks, and
//   - per side a knuckle, revolute to the tube about the kingpin from
//     "Location Upper" to "Location Lower", its axes those of the spindle at
//     design; the spindle turns on it (camber, toe as in the
//     RigidPanhardAxle);
//   - the tierod (toe bar), one body between the knuckles at
//     "Tierod"/"Location Knuckle": spherical to the left knuckle, universal
//     to the right one (cross along R's x in the rod and R's z in the
//     knuckle);
//   - the draglink, from the steering link (the chassis when the axle is
//     not steered) at "Draglink"/"Location Chassis", spherical, to the left
//     knuckle's "Location Draglink", universal (Chrono's default: the left
//     knuckle is actuated).  Its axes: z from the knuckle end to the
//     steering end, y along the cross product of the two ends' positions;
//     Chrono crosses their world positions, here their positions in the
//     vehicle frame V (the same for a vehicle started at the world origin),
//     as the ToeBarLeafspringAxle does.
#pragma once

#include <span>

#include "../common/rigid_panhard_common.h"
#include "../common/toebar_steering.h"

namespace motive::plugins {

class ToeBarRigidPanhardAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "ToeBarRigidPanhardAxle";
  static constexpr const char* kMeaning =
      "steerable solid axle on a planar guide, a Panhard rod and an anti-roll bar: knuckles on kingpins, a toe "
      "bar, a draglink to the left knuckle";
  static std::span<const motive_param> parameters();

  struct Params {
    rigid_panhard::PanhardParams located;
    toebar::Params steering;  // knuckles, toe bar, draglink
  };

  ToeBarRigidPanhardAxle(const ConfigValue& config, const CreateContext& context);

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
