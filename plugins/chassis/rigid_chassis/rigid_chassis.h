// Chassis RigidChassis: the chassis as one rigid body whose mass properties
// combine the components of Chrono's chassis JSON ("Components": centroidal
// frame, mass, moments and products of inertia, "Void" to subtract), with the
// driver's position and a rear connector point.
//
// Frames: R the chassis reference frame (placed in the vehicle frame V by
// the vehicle), B the body frame: origin at the composite centre of mass,
// axes of R.
#pragma once

#include "../common/chassis_visual.h"
#include "../common/mass_components.h"

#include <span>

namespace motive::plugins {

class RigidChassis final : public ChassisSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = "RigidChassis";
  static constexpr const char* kMeaning = "the chassis as one rigid body built from mass components";
  static std::span<const motive_param> parameters();

  struct Params {
    std::vector<MassComponent> components;
    Eigen::Isometry3d X_RD = Eigen::Isometry3d::Identity();  // driver's eye frame
    Vec3 p_RRc_R = Vec3::Zero();                             // rear connector location, m
    std::vector<VisualMesh> meshes;                          // "Visualization" "Mesh", pose not yet set
  };

  RigidChassis(const ConfigValue& config, const CreateContext& context);

  Status initialize(const BuildContext& ctx) noexcept override;
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {body_.index >= 0 ? 1 : 0, 0, 0, 0}; }

  BodyId body() const noexcept override { return body_; }
  double mass() const noexcept override { return props_.mass; }
  Vec3 com_R() const noexcept override { return props_.com_R; }
  Eigen::Isometry3d driver_position_R() const noexcept override { return params_.X_RD; }
  Vec3 rear_connector_R() const noexcept override { return params_.p_RRc_R; }
  std::vector<VisualMesh> visual_meshes() const override;

 private:
  Params params_;
  MassProperties props_;
  BodyId body_;
};

}  // namespace motive::plugins
