// Suspension SolidBellcrankThreeLinkAxle: Chrono::Vehicle's steerable solid
// axle located by a triangular link and two longitudinal links, steered
// through a bell crank on the axle (ChSolidBellcrankThreeLinkAxle /
// SolidBellcrankThreeLinkAxle.cpp, release 9/10: same bodies, joints and
// meaning of each key), as in Chrono's MAN and truck front axles.  The tube,
// triangle, links, springs and shocks are three_link_common.h's, and
//   - per side a knuckle at "Knuckle"/"COM", revolute to the tube about the
//     kingpin from "Location Upper" to "Location Lower", its axes those of
//     the spindle at design; the spindle turns on it about its y axis
//     (camber, toe as in the SolidThreeLinkAxle);
//   - the bell crank (one, the left side's points), revolute to the tube at
//     "Bellcrank"/"Location Axle" about R's z axis (Chrono's joint frame is
//     the chassis's);
//   - per side a tierod, a body at the midpoint of its ends, spherical to the
//     knuckle at "Knuckle"/"Location Tierod" and to the bell crank at
//     "Bellcrank"/"Location Tierod" (both mirrored for the right side: the
//     crank carries both inner ends); it spins freely about its own axis, as
//     in Chrono;
//   - the draglink (one), spherical to the steering link (the chassis when
//     the axle is not steered) at "Draglink"/"Location Steering" and
//     universal to the bell crank at "Draglink"/"Location Bellcrank", both as
//     given (not mirrored): the joint's z from the crank end to the steering
//     end, its y along that times R's z (Chrono's: the world's Z, the same
//     for a vehicle that starts level), its cross the draglink's x and the
//     crank's y.
// Steering: knuckles (2) and crank (1) less two tierods and the draglink
// leave no motion: the steering link's travel sets the wheels' angles.
//
// Differences from Chrono: Chrono orients the spindle body as the chassis
// (its revolute by camber and toe); here the spindle's axes are the
// revolute's (the same for the corpus files, which give no camber or toe);
// the display "Radius"/"Width" keys are optional.
#pragma once

#include <span>

#include "../common/three_link_common.h"

namespace motive::plugins {

class SolidBellcrankThreeLinkAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "SolidBellcrankThreeLinkAxle";
  static constexpr const char* kMeaning =
      "steerable solid axle on a triangular link and two longitudinal links: knuckles, a bell crank on the axle, "
      "two tierods, a draglink";
  static std::span<const motive_param> parameters();

  struct Params {
    three_link::ThreeLinkParams located;
    axle::DiagBody knuckle;
    Vec3 knuckle_com_R = Vec3::Zero(), kingpin_lower_R = Vec3::Zero(), kingpin_upper_R = Vec3::Zero();
    Vec3 knuckle_tierod_R = Vec3::Zero();  // left side
    axle::DiagBody crank;
    Vec3 crank_axle_R = Vec3::Zero(), crank_tierod_R = Vec3::Zero();  // crank's pivot; left tierod end
    axle::DiagBody draglink;
    Vec3 draglink_steering_R = Vec3::Zero(), draglink_crank_R = Vec3::Zero();  // as given
    axle::DiagBody tierod;
  };

  SolidBellcrankThreeLinkAxle(const ConfigValue& config, const CreateContext& context);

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
  BodyId tube_, crank_;
  BodyId spindle_[2], knuckle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
