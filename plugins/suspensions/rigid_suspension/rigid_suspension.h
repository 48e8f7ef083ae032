// Suspension RigidSuspension: Chrono::Vehicle's "suspension" with no travel
// (ChRigidSuspension / RigidSuspension.cpp, release 9/10): per side a
// spindle at "Spindle"/"COM" (left side, mirrored for the right) turning on
// the chassis about its y axis, and the axle shaft ("Axle"/"Inertia") that
// drives it with Chrono's sign (the spindle's absolute spin about minus its
// y axis).  No camber, no toe, not steerable (Chrono's IsSteerable is false): built
// with a steering link (the vehicle's "Steering Index" on its axle), it
// refuses before anything runs.
#pragma once

#include <span>

#include "../common/axle_common.h"

namespace motive::plugins {

class RigidSuspension final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "RigidSuspension";
  static constexpr const char* kMeaning = "no suspension: each spindle turns on the chassis";
  static std::span<const motive_param> parameters();

  struct Params {
    axle::SpindleParams spindle;
    double axle_inertia = 0;  // kg m^2
  };

  RigidSuspension(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  // the spindles turn on the chassis
  BodyId upright(Side) const noexcept override { return chassis_; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  const Params& params() const noexcept { return params_; }

 private:
  Params params_;
  BodyId chassis_;
  BodyId spindle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
