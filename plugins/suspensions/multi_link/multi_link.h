// Suspension MultiLink: Chrono::Vehicle's five-link suspension (ChMultiLink,
// release 9/10), read from Chrono's JSON files as they are.  Per side:
//   - spindle S, revolute to the upright about S's y axis (the spin axis),
//     turned by "Camber Angle (deg)" (positive: top outward) and "Toe Angle
//     (deg)" (positive: front inward);
//   - upright U (axes of R, principal "Inertia" in them);
//   - upper arm: revolute to the chassis about "Location Chassis Back" ->
//     "Front", spherical to the upright at "Location Upright"; axes as a
//     double wishbone arm's (x back to front, z normal to its plane);
//   - lateral link and trailing link: each a body with a universal joint
//     to the chassis at "Location Chassis" and a spherical joint to the
//     upright at "Location Upright".  The universal joint's frame has x
//     along "Universal Joint Axis Chassis" and y along "Universal Joint
//     Axis Link" (made exactly perpendicular); as in Chrono, whose
//     ChLinkUniversal takes the link as its first body, the x axis turns
//     with the link and the y axis stays with the chassis.  Link axes: z
//     from the upright end to the chassis end, y normal to the plane of the
//     link and the other link's upright end (lateral) or the spring's end
//     (trailing link);
//   - tierod: a distance constraint from "Location Chassis" on the steering
//     link (or the chassis) to "Location Upright", or with the tierod's
//     "Mass" a body, spherical to the upright and universal to the anchor
//     (bushings instead with the tierod's "Bushing Data");
//   - spring and shock between the chassis and the trailing link ("Location
//     Link"), with Chrono's TSDA laws (wishbone_common.h);
//   - axle shaft coupled to the spindle (Chrono's convention: negative when
//     rolling forward).
// The anti-roll bar attaches to the trailing link (Chrono's
// GetAntirollBody).  Hardpoints, centres of mass and directions are the left
// side's, in the suspension frame R; the right side mirrors them (y -> -y).
#pragma once

#include <span>

#include "../common/independent_common.h"

namespace motive::plugins {

class MultiLink final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "MultiLink";
  static constexpr const char* kMeaning =
      "multi-link: spindle, upright, upper arm, lateral and trailing links, tierod, spring, shock";
  static std::span<const motive_param> parameters();

  // A link with a universal joint to the chassis and a ball joint to the
  // upright.
  struct Link {
    wishbone::BodyParams body;  // principal inertia in the link's axes
    Vec3 chassis = Vec3::Zero(), upright = Vec3::Zero();  // m, left, R
    Vec3 axis_chassis = Vec3::UnitX(), axis_link = Vec3::UnitY();  // unit, perpendicular, left, R
  };
  struct Params {
    wishbone::CommonParams carrier;  // spindle, upright, camber, toe, axle (no hardpoints)
    wishbone::BodyParams upper_arm;  // principal inertia in the arm's axes
    Vec3 arm_front = Vec3::Zero(), arm_back = Vec3::Zero(), arm_upright = Vec3::Zero();
    Link lateral, trailing;
    Vec3 tierod_chassis = Vec3::Zero(), tierod_upright = Vec3::Zero();
    std::optional<independent::TierodBody> tierod;  // a body when the file gives its mass
    wishbone::TsdaParams spring, shock;          // p_other_R: the end on the trailing link
  };

  MultiLink(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return upright_[wishbone::index(side)]; }
  BodyId antiroll_body(Side side) const noexcept override { return trailing_[wishbone::index(side)]; }
  const Params& params() const noexcept { return params_; }

 private:
  void build_side(const BuildContext& ctx, Side s);

  Params params_;
  BodyId spindle_[2], upright_[2], trailing_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
