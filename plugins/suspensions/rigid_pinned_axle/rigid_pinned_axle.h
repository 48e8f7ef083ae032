// Suspension RigidPinnedAxle: Chrono::Vehicle's rigid axle pinned to the
// chassis (ChRigidPinnedAxle / RigidPinnedAxle.cpp, release 9/10): the axle
// tube ("Tube": "Mass", "COM", "Inertia" principal in R's axes) turns on the
// chassis about R's x axis through "Pin Location" (Chrono's joint frame is
// the chassis turned a quarter about y: a roll pin), with no spring; per side
// a spindle at "Spindle"/"COM" (mirrored for the right) turning on the tube
// about its y axis, and the axle shaft ("Axle"/"Inertia", Chrono's sign).  No
// camber, no toe, not steerable (Chrono's IsSteerable is false): built
// with a steering link (the vehicle's "Steering Index" on its axle), it
// refuses before anything runs.
#pragma once

#include <span>

#include "../common/axle_common.h"

namespace motive::plugins {

class RigidPinnedAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "RigidPinnedAxle";
  static constexpr const char* kMeaning = "rigid axle rolling freely on a pin along the chassis x axis";
  static std::span<const motive_param> parameters();

  struct Params {
    axle::SpindleParams spindle;
    axle::DiagBody tube;
    Vec3 tube_com_R = Vec3::Zero(), pin_R = Vec3::Zero();  // m, not mirrored
    double axle_inertia = 0;                               // kg m^2
  };

  RigidPinnedAxle(const ConfigValue& config, const CreateContext& context);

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
