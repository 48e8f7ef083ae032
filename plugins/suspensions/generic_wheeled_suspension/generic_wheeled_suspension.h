// Suspension GenericWheeledSuspension: Chrono::Vehicle's data-driven
// suspension, whose file lists its own bodies, joints, distance constraints
// and spring-dampers (Chrono::Vehicle ChGenericWheeledSuspension /
// GenericWheeledSuspension, release 9/10, for the meaning of every key).
//
// Frames: R the suspension frame (axes of the chassis); every position,
// rotation and axis of the file is in R.  An element with "Mirrored": true
// is given for the left side and built twice, the right copy reflected in
// R's x-z plane: points y -> -y; a frame's x and z axes reflected and its y
// their cross product (so it stays right-handed, as Chrono does); an RSDA's
// axis, a rotation axis, reflected as an axial vector (x, z -> -x, -z).
// Elements with "Mirrored": false are built once, as given.
//
// Bodies are named; a joint, constraint or force names its two bodies by
// "Chassis", "Steering" (the steering link, or the chassis when the
// suspension is not steered or has no steering), a body of the file, or
// [name, "Left"|"Right"] for one side of a mirrored body.  A mirrored
// element's plain body name means that body's same-side copy (or the
// unmirrored body of that name).
//
// Joint types (Chrono's ChJoint): "Revolute" (about the frame's z),
// "Spherical", "Universal" (about Body1's frame x and Body2's frame y),
// "Lock", "Point Plane" (Body2's point in the plane normal to z),
// "Point Line" (Body2's point on the line along x).
//
// The spindle is the template's own body per side, at "Spindle"/"COM",
// turned by camber and toe as in DoubleWishbone, revolute about its y axis
// to its "Attachment Body".  The axle shaft's speed is the spindle's spin
// about minus its y axis (Chrono's convention).  Known divergences from
// Chrono, where Chrono's result is undefined: Chrono multiplies a mirrored
// RSDA's axis by (-1, 0, -1), zeroing its y part (an axis (0, -1, 0)
// becomes zero); Motive reflects it.  A mirrored body's products of
// inertia are used as given on both sides, as Chrono does.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "../common/chrono_tsda.h"
#include "../common/wishbone_common.h"

namespace motive::plugins {

class GenericWheeledSuspension final : public SuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "GenericWheeledSuspension";
  static constexpr const char* kMeaning =
      "data-driven suspension: the file lists its bodies, joints, distance constraints, TSDAs and RSDAs";
  static std::span<const motive_param> parameters();

  // A body named by an element: the chassis, the steering link, or a part.
  struct BodyRef {
    enum class Kind { Chassis, Steering, Subchassis, Part } kind = Kind::Chassis;
    std::string name;  // a part's name
    int side = -1;     // a part's side: 0 left, 1 right, -1 as the element's
  };
  struct Part {
    std::string name;
    bool mirrored = false;
    Vec3 p_R = Vec3::Zero();
    Mat3 R_RB = Mat3::Identity();
    double mass = 0;
    Mat3 inertia = Mat3::Zero();  // body axes, kg m^2
  };
  enum class JointType { Lock, Spherical, Revolute, Universal, PointPlane, PointLine };
  struct Joint {
    std::string name;
    bool mirrored = false;
    JointType type = JointType::Lock;
    BodyRef body1, body2;
    Vec3 p_R = Vec3::Zero();
    Mat3 R_RJ = Mat3::Identity();
  };
  struct Distance {
    std::string name;
    bool mirrored = false;
    BodyRef body1, body2;
    Vec3 p1_R = Vec3::Zero(), p2_R = Vec3::Zero();
  };
  struct Tsda {
    std::string name;
    bool mirrored = false;
    BodyRef body1, body2;
    wishbone::TsdaParams law;                           // points in law.p_chassis_R (1), p_other_R (2)
    std::optional<axle::ChronoTsdaParams> chrono_law;  // coefficients only: Chrono's functors and stops
  };
  struct Rsda {
    std::string name;
    bool mirrored = false;
    BodyRef body1, body2;
    Vec3 p_R = Vec3::Zero(), axis_R = Vec3::UnitZ();
    double free_angle = 0;  // rad
    double stiffness = 0, damping = 0, preload = 0;
    std::vector<std::pair<double, double>> stiffness_curve, damping_curve;
  };
  struct Params {
    bool steerable = false, independent = true;
    double camber_rad = 0, toe_rad = 0;
    wishbone::BodyParams spindle;  // inertia in spindle axes
    BodyRef spindle_attachment;
    std::optional<BodyRef> antiroll;  // none: the attachment body
    std::vector<Part> parts;
    std::vector<Joint> joints;
    std::vector<Distance> distances;
    std::vector<Tsda> tsdas;
    std::vector<Rsda> rsdas;
    double axle_inertia = 0;
  };

  GenericWheeledSuspension(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }

  BodyId spindle(Side side) const noexcept override { return spindle_[wishbone::index(side)]; }
  ShaftId axle(Side side) const noexcept override { return axle_[wishbone::index(side)]; }
  BodyId upright(Side side) const noexcept override { return upright_[wishbone::index(side)]; }
  BodyId antiroll_body(Side side) const noexcept override { return antiroll_[wishbone::index(side)]; }
  const Params& params() const noexcept { return params_; }

 private:
  BodyId resolve(const BuildContext& ctx, const BodyRef& ref, int side) const;
  std::string element_name(const std::string& name, int side) const;

  Params params_;
  std::vector<BodyId> part_ids_;  // per (part, side): 2 i + side, side 0 for an unmirrored part
  BodyId spindle_[2], upright_[2], antiroll_[2];
  ShaftId axle_[2];
  BuildSummary summary_;
};

}  // namespace motive::plugins
