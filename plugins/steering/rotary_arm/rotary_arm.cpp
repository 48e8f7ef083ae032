#include "rotary_arm.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using steering::format;
using steering::kTolerance;

constexpr motive_param kArmParams[] = {
    number("Mass", "kg", "mass of the arm").greater_than(0),
    vector3("Inertia", "kg m^2", "Ixx, Iyy, Izz about the centre, steering frame axes").at_least(0),
    vector3("Inertia Products", "kg m^2", "Ixy, Ixz, Iyz about the centre, steering frame axes").optional("[0, 0, 0]"),
    vector3("Axis of Rotation", "-", "the arm's pivot axis on the chassis (need not be unit)"),
    vector3("Point of Rotation", "m", "the arm's pivot on the chassis"),
    vector3("Point to Draglink", "m", "the draglink's ball joint on the arm"),
    number("Maximum Angle (deg)", "deg", "the arm's rotation at full steering input").greater_than(0).less_than(180),
    number("Radius", "m", "for display only").optional(),
};

constexpr motive_param kParams[] = {
    object("Pitman Arm", kArmParams, "the arm the steering gear turns"),
};

}  // namespace

std::span<const motive_param> RotaryArm::parameters() { return kParams; }

RotaryArm::RotaryArm(const ConfigValue& config, const CreateContext&)
    : SteeringSubsystem(read_string(config, "Name", "rotary_arm")) {
  Params& p = params_;
  const ConfigValue& arm = require(config, "Pitman Arm");
  p.mass = read_number(arm, "Mass");
  if (!(p.mass > 0)) throw ConfigError(require(arm, "Mass").where, "expected a number > 0 kg, got " + format(p.mass));
  p.inertia = steering::read_inertia(arm, "Inertia", "Inertia Products");
  p.axis_R = steering::read_direction(arm, "Axis of Rotation");
  const steering::Named pivot = steering::named(config, "Pitman Arm", "Point of Rotation");
  const steering::Named end = steering::named(config, "Pitman Arm", "Point to Draglink");
  p.pivot_R = pivot.v_R;
  p.draglink_R = end.v_R;
  p.max_angle = read_number(arm, "Maximum Angle (deg)") * steering::kDegree;
  if (!(p.max_angle > 0 && p.max_angle < 180 * steering::kDegree))
    throw ConfigError(require(arm, "Maximum Angle (deg)").where,
                      "expected a number in (0, 180) deg, got " + format(p.max_angle / steering::kDegree));
  // turning the arm must move the draglink's end: the end lies off the axis
  steering::require_distinct(pivot, end);
  if (!((p.draglink_R - p.pivot_R).cross(p.axis_R).norm() > kTolerance))
    throw ConfigError(end.where->where, "lies on the arm's axis (/Pitman Arm/Point of Rotation " + format(p.pivot_R) +
                                            " along /Pitman Arm/Axis of Rotation): turning the arm would not move "
                                            "the draglink, got " +
                                            format(p.draglink_R));
}

Status RotaryArm::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    system_ = &system;
    const Params& p = params_;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Mat3 R_WR = X_WR.rotation();
    const BodyId chassis = ctx.chassis.index >= 0 ? ctx.chassis : ctx.attach_to;
    BodySpec spec;
    spec.name = name_ + "_arm";
    spec.mass = p.mass;
    spec.inertia_B = p.inertia;
    spec.position_W = X_WR * (0.5 * (p.pivot_R + p.draglink_R));
    spec.orientation_WB = Quat(R_WR);
    arm_ = system.add_body(spec);
    ++summary_.bodies;
    setpoint_ = {};
    system.add_rotation_actuator(name_ + "_revolute", chassis, arm_,
                                 frame_from_z_axis(X_WR * p.pivot_R, R_WR * p.axis_R), setpoint_.function());
    ++summary_.joints;
    draglink_B_ = R_WR.transpose() * (X_WR * p.draglink_R - spec.position_W);
  });
}

Status RotaryArm::synchronize(double time, const DriverInputs& inputs) noexcept {
  return guarded([&] {
    const double input = steering::checked_input(name_, time, inputs.steering);
    setpoint_.update(time, -input * params_.max_angle);
  });
}

Vec3 RotaryArm::draglink_point_W() const noexcept {
  if (!system_) return Vec3::Constant(std::nan(""));
  return system_->body(arm_).point_W(draglink_B_);
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rotary_arm", "0.1.0", motive::plugins::RotaryArm)
