// ChassisRear RigidChassisRear: the rear unit of an articulated vehicle or a
// trailer's chassis, one rigid body from Chrono's mass components, with the
// point where it connects to the unit in front (and optionally one behind).
//
// Frames: R the rear chassis' reference frame, B its body frame (origin at
// the composite centre of mass, axes of R).
#include "../common/chassis_visual.h"
#include "../common/mass_components.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    array("Components", kComponentParams, "mass components whose sum is the rear chassis body"),
    vector3("Front Connector Location", "m", "where it connects to the unit in front, in the reference frame"),
    vector3("Rear Connector Location", "m", "where a further unit connects, in the reference frame")
        .optional("[0, 0, 0]"),
    object("Visualization", kChassisVisualParams, "a mesh and primitives for display; not used by the simulation")
        .optional(),
    any("Contact", "collision shapes and materials; not used yet").optional(),
};

class RigidChassisRear final : public ChassisRearSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = "RigidChassisRear";
  static constexpr const char* kMeaning = "a rear chassis (articulated unit, trailer) as one rigid body";
  static std::span<const motive_param> parameters() { return kParams; }

  RigidChassisRear(const ConfigValue& config, const CreateContext& context)
      : ChassisRearSubsystem(read_string(config, "Name", "rear chassis")) {
    components_ = read_mass_components(config);
    p_RFc_R_ = read_vec3(config, "Front Connector Location");
    p_RRc_R_ = read_vec3(config, "Rear Connector Location", Vec3::Zero());
    meshes_ = read_chassis_mesh(config, context.data_path);
    props_ = combine(components_);
    check_rigid_body(props_, require(config, "Components").where);
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      body_ = add_chassis_body(ctx.system, name_, props_, ctx.X_WR());
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {body_.index >= 0 ? 1 : 0, 0, 0, 0}; }

  BodyId body() const noexcept override { return body_; }
  double mass() const noexcept override { return props_.mass; }
  Vec3 com_R() const noexcept override { return props_.com_R; }
  Vec3 front_connector_R() const noexcept override { return p_RFc_R_; }
  Vec3 rear_connector_R() const noexcept override { return p_RRc_R_; }
  std::vector<VisualMesh> visual_meshes() const override { return chassis_mesh_on(meshes_, body_, props_.com_R); }

 private:
  std::vector<MassComponent> components_;
  Vec3 p_RFc_R_ = Vec3::Zero();  // m
  Vec3 p_RRc_R_ = Vec3::Zero();  // m
  std::vector<VisualMesh> meshes_;  // "Visualization" "Mesh", pose not yet set
  MassProperties props_;
  BodyId body_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rigid_chassis_rear", "0.1.0", motive::plugins::RigidChassisRear)
