#include "toebar_rigid_panhard_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace rigid_panhard::param_tables;
using namespace toebar::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", axle::kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the axle about the kingpin"),
    object("Axle Tube", kTubeParams, "the beam carrying both knuckles, on a planar guide"),
    object("Tierod", kTierodParams, "the toe bar joining the knuckles"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to the left knuckle (the right one if the knuckle's draglink point has y < 0)"),
    object("Panhard Rod", kPanhardParams, "lateral rod, axle tube to chassis"),
    object("Anti Roll Bar", kArbParams, "torsion bar on the chassis, its arms on the axle tube"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> ToeBarRigidPanhardAxle::parameters() { return kParams; }

ToeBarRigidPanhardAxle::ToeBarRigidPanhardAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "toebar_rigid_panhard_axle")) {
  Params& p = params_;
  p.located = rigid_panhard::read_panhard(config);
  p.steering = toebar::read(config);
}

Status ToeBarRigidPanhardAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Params& p = params_;
    const rigid_panhard::PanhardParams& l = p.located;
    tube_ = rigid_panhard::build_guided_tube(system, name_, X_WR, ctx.attach_to, l, summary_);
    const toebar::SideBodies sides = toebar::build(system, name_, ctx, tube_, p.steering, l.spindle, l.camber_rad,
                                                   l.toe_rad, l.axle_inertia, summary_);
    for (int i = 0; i < 2; ++i) knuckle_[i] = sides.knuckle[i], spindle_[i] = sides.spindle[i], axle_[i] = sides.axle[i];
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_toebar_rigid_panhard_axle", "0.1.0", motive::plugins::ToeBarRigidPanhardAxle)
