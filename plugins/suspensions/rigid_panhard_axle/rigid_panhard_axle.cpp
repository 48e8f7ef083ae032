#include "rigid_panhard_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace rigid_panhard::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", axle::kSpindleParams, "the wheel carrier turning on the axle tube"),
    object("Axle Tube", kTubeParams, "the beam carrying both spindles, on a planar guide"),
    object("Panhard Rod", kPanhardParams, "lateral rod, axle tube to chassis"),
    object("Anti Roll Bar", kArbParams, "torsion bar on the chassis, its arms on the axle tube"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> RigidPanhardAxle::parameters() { return kParams; }

RigidPanhardAxle::RigidPanhardAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "rigid_panhard_axle")),
      params_(rigid_panhard::read_panhard(config)) {}

Status RigidPanhardAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    axle::require_unsteered(ctx, "a RigidPanhardAxle");
    summary_ = {};
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Params& p = params_;
    // on a subchassis the springs hang from its beams (Chrono's scbeam)
    tube_ = rigid_panhard::build_guided_tube(ctx.system, name_, X_WR, ctx.attach_to, p, summary_,
                                             {ctx.subchassis_beam_or_chassis(0), ctx.subchassis_beam_or_chassis(1)});
    for (Side s : wishbone::kSides) {
      const axle::SpindleBodies sb = axle::build_spindle(ctx.system, name_, X_WR, p.spindle, p.camber_rad, p.toe_rad,
                                                         p.axle_inertia, tube_, s, summary_);
      spindle_[wishbone::index(s)] = sb.spindle;
      axle_[wishbone::index(s)] = sb.axle;
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rigid_panhard_axle", "0.1.0", motive::plugins::RigidPanhardAxle)
