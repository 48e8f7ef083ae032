#include "rigid_suspension.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kSpindleParams[] = {
    number("Mass", "kg", "mass of the spindle").greater_than(0),
    vector3("COM", "m", "spindle centre (wheel centre), left side, in the suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, spindle axes (y: spin axis)").greater_than(0),
    number("Radius", "m", "for display only").optional(),
    number("Width", "m", "for display only").optional(),
};

constexpr motive_param kAxleParams[] = {
    number("Inertia", "kg m^2", "axle shaft inertia about its axis").greater_than(0),
};

constexpr motive_param kParams[] = {
    object("Spindle", kSpindleParams, "the wheel carrier turning on the chassis"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> RigidSuspension::parameters() { return kParams; }

RigidSuspension::RigidSuspension(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "rigid_suspension")) {
  params_.spindle = axle::read_spindle(config);
  axle::require_left(wishbone::point(config, "Spindle", "COM"));
  params_.axle_inertia = wishbone::read_positive(require(config, "Axle"), "Inertia");
}

Status RigidSuspension::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    axle::require_unsteered(ctx, "a RigidSuspension");
    chassis_ = ctx.attach_to;
    for (Side s : wishbone::kSides) {
      const axle::SpindleBodies sb = axle::build_spindle(ctx.system, name_, ctx.X_WR(), params_.spindle, 0, 0,
                                                         params_.axle_inertia, chassis_, s, summary_);
      spindle_[wishbone::index(s)] = sb.spindle;
      axle_[wishbone::index(s)] = sb.axle;
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rigid_suspension", "0.1.0", motive::plugins::RigidSuspension)
