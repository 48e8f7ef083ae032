// Suspension ToeBarDeDionAxle: Chrono::Vehicle's steerable De Dion axle with
// a toe bar (ChToeBarDeDionAxle / ToeBarDeDionAxle.cpp, release 9/10): the
// DeDionAxle's tube, push bar joint, Watt linkage (its centre link turning
// at the midpoint of its two link points, as ChToeBarDeDionAxle computes
// it), springs and shocks (ball_axle_common.h), and
//   - per side a knuckle at "Knuckle"/"COM", revolute to the tube about the
//     kingpin from "Location Upper" to "Location Lower"; the spindle turns on
//     it (camber, toe as in the DeDionAxle);
//   - the tierod (toe bar) between the knuckles at "Tierod"/"Location
//     Knuckle": spherical to the left knuckle, universal to the right one;
//   - the draglink, spherical at both ends (as Chrono builds it), from the
//     steering link (or the chassis when not steered) at
//     "Draglink"/"Location Chassis" (not mirrored) to the knuckle at
//     "Knuckle"/"Location Draglink": the left knuckle when that point's y is
//     > 0, else the right one at the point mirrored (Chrono's reader flips
//     its y).  Its axes: z from the knuckle end to the steering end, y along
//     the cross product of the two ends' positions in the vehicle frame V
//     (Chrono crosses world positions: the same for a vehicle started at the
//     world origin).
#pragma once

#include <span>

#include "../common/ball_axle_common.h"

namespace motive::plugins {

class ToeBarDeDionAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "ToeBarDeDionAxle";
  static constexpr const char* kMeaning =
      "steerable De Dion axle: knuckles on kingpins, a toe bar, a draglink to one knuckle";
  static std::span<const motive_param> parameters();

  struct Params {
    ball_axle::BallAxleParams axle;
    ball_axle::ToeBarParams toe_bar;
  };
  ToeBarDeDionAxle(const ConfigValue& config, const CreateContext& context);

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
  BodyId tube_, tierod_;
  BodyId spindle_[2], knuckle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
