#include "rigid_chassis.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    array("Components", kComponentParams, "mass components whose sum is the chassis body"),
    object("Driver Position", kFrameParams, "the driver's eye frame, in the chassis reference frame"),
    vector3("Rear Connector Location", "m", "where a trailer or rear chassis connects, in the reference frame")
        .optional("[0, 0, 0]"),
    object("Visualization", kChassisVisualParams, "a mesh and primitives for display; not used by the simulation")
        .optional(),
    any("Contact", "collision shapes and materials; not used yet").optional(),
};

}  // namespace

std::span<const motive_param> RigidChassis::parameters() { return kParams; }

RigidChassis::RigidChassis(const ConfigValue& config, const CreateContext& context)
    : ChassisSubsystem(read_string(config, "Name", "chassis")) {
  params_.components = read_mass_components(config);
  const ConfigValue& driver = require(config, "Driver Position");
  params_.X_RD.linear() = read_quat(driver, "Orientation", Quat::Identity()).toRotationMatrix();
  params_.X_RD.translation() = read_vec3(driver, "Location");
  params_.p_RRc_R = read_vec3(config, "Rear Connector Location", Vec3::Zero());
  params_.meshes = read_chassis_mesh(config, context.data_path);
  props_ = combine(params_.components);
  check_rigid_body(props_, require(config, "Components").where);
}

Status RigidChassis::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    body_ = add_chassis_body(ctx.system, name_, props_, ctx.X_WR());
  });
}

std::vector<VisualMesh> RigidChassis::visual_meshes() const {
  return chassis_mesh_on(params_.meshes, body_, props_.com_R);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rigid_chassis", "0.1.0", motive::plugins::RigidChassis)
