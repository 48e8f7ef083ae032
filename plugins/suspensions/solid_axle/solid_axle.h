// Suspension SolidAxle: Chrono::Vehicle's solid (beam) axle located by four
// links and a trackbar, with steerable knuckles, read from Chrono's JSON
// files as they are (Chrono::Vehicle ChSolidAxle / SolidAxle.cpp, release
// 9/10: same bodies, joints and meaning of each key):
//   - axle tube, at "Axle Tube"/"COM" (not mirrored), axes of R;
//   - per side an upper and a lower link, universal to the chassis at
//     "Location Chassis", spherical to the axle tube at "Location Axle"; the
//     link's axes: z from the axle point to the chassis point (upper) or from
//     the chassis point to the axle point (lower), y normal to the plane of
//     the link and the other link's axle point (Chrono's convention); the
//     universal's cross is the chassis-side x and the link-side y;
//   - trackbar (Panhard rod), when the file has one: a body spherical to the
//     axle tube at "Location Axle" and to the chassis at "Location Chassis",
//     both points as given (the rod crosses the vehicle; not mirrored);
//   - per side a knuckle, revolute to the axle tube about the kingpin through
//     "Location Upper" and "Location Lower", its axes those of the spindle
//     at design (camber and toe);
//   - spindle, revolute to the knuckle about its y axis (the spin axis),
//     oriented by "Camber Angle (deg)" (positive: top outward) and "Toe
//     Angle (deg)" (positive: front inward);
//   - tierod, one body between the knuckles at "Tierod"/"Location Knuckle":
//     spherical to the left knuckle, universal to the right one (cross along
//     R's x and z, so the rod does not spin about its own axis);
//   - bell crank (left only), revolute to the axle tube at "Location Axle"
//     about R's z axis (Chrono's joint frame is the identity: vertical, not
//     the normal of the crank's three points), its "Location Tierod" point
//     held in the tierod's plane normal to R's y (Chrono's point-plane
//     joint): the crank pushes the tierod sideways;
//   - draglink (left only), spherical to the steering link (or the chassis
//     when the axle is not steered) at "Location Chassis", universal to the
//     bell crank at "Location Bell Crank";
//   - spring and shock between the chassis and the axle tube ("Location
//     Chassis" / "Location Axle", mirrored): Chrono's TSDA laws as in the
//     double wishbone (linear or curve spring with "Free Length", damper by
//     coefficient, curve or "Map Data", optional stops and preload);
//   - axle shafts ("Axle"/"Inertia"): the spindle's absolute spin about
//     minus its y axis, Chrono's sign.
// Body inertias are principal moments in the body's axes ("Inertia"), as
// Chrono's SetInertiaXX; the spindle's y is the spin axis.
//
// Differences from Chrono, all at files Chrono cannot read: "Trackbar" is
// optional (Chrono requires it; the city bus files have none, and Chrono
// would read zeros there); the display "Radius"/"Width" keys are optional.
// Mobility: four links leave the axle bounce and roll; a trackbar on top
// leaves one motion (Chrono's generic file: the links' slant and the
// trackbar's tilt disagree on pure bounce), as in Chrono.
#pragma once

#include <optional>
#include <span>

#include "../common/axle_common.h"

namespace motive::plugins {

class SolidAxle final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "SolidAxle";
  static constexpr const char* kMeaning =
      "steerable solid axle: axle tube on four links and a trackbar, knuckles, tierod, bell crank, draglink";
  static std::span<const motive_param> parameters();

  struct Link {
    axle::DiagBody body;
    Vec3 p_RBo_R = Vec3::Zero();                           // centre of mass, left side, m
    Vec3 axle_R = Vec3::Zero(), chassis_R = Vec3::Zero();  // left side, m
  };
  struct Params {
    double camber_rad = 0, toe_rad = 0;
    axle::SpindleParams spindle;
    axle::DiagBody knuckle;
    Vec3 knuckle_com_R = Vec3::Zero(), kingpin_lower_R = Vec3::Zero(), kingpin_upper_R = Vec3::Zero();
    Link upper, lower;
    axle::DiagBody tube;
    Vec3 tube_com_R = Vec3::Zero();
    struct Trackbar {
      axle::DiagBody body;
      Vec3 axle_R = Vec3::Zero(), chassis_R = Vec3::Zero();  // as given, not mirrored
    };
    std::optional<Trackbar> trackbar;
    axle::DiagBody tierod;
    Vec3 tierod_knuckle_R = Vec3::Zero();  // left side
    axle::DiagBody draglink;
    Vec3 draglink_chassis_R = Vec3::Zero(), draglink_crank_R = Vec3::Zero();  // left only
    axle::DiagBody crank;
    Vec3 crank_tierod_R = Vec3::Zero(), crank_axle_R = Vec3::Zero();  // left only
    wishbone::TsdaParams spring, shock;
    double axle_inertia = 0;  // kg m^2
  };

  SolidAxle(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return knuckle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  // An anti-roll bar acts on the axle tube (the body that rolls).
  BodyId antiroll_body(Side) const noexcept override { return tube_; }
  BodyId axle_tube() const noexcept { return tube_; }
  const Params& params() const noexcept { return params_; }

 private:
  void build_side(const BuildContext& ctx, Side s);
  void build_steering_linkage(const BuildContext& ctx);

  Params params_;
  BodyId tube_, tierod_;
  BodyId spindle_[2], knuckle_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
