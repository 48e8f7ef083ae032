#include "solid_three_link_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace three_link::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", axle::kSpindleParams, "the wheel carrier turning on the axle tube"),
    object("Axle Tube", kTubeParams, "the beam carrying both spindles"),
    object("Triangular Link", kTriangleParams, "A-arm, chassis (lateral pivot) to the tube (ball joint)"),
    object("Longitudinal Link", kLinkParams, "per side a link, chassis (universal) to the tube (ball joint)"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> SolidThreeLinkAxle::parameters() { return kParams; }

SolidThreeLinkAxle::SolidThreeLinkAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "solid_three_link_axle")),
      params_(three_link::read_three_link(config)) {}

Status SolidThreeLinkAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    axle::require_unsteered(ctx, "a SolidThreeLinkAxle");
    summary_ = {};
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Params& p = params_;
    // on a subchassis the springs' chassis ends sit on its beam of their
    // side (Chrono's ChSolidThreeLinkAxle::Construct, release 9/10, passes
    // the left beam to both sides, an evident slip: Motive takes GetBeam(side))
    tube_ = three_link::build_located_tube(ctx.system, name_, X_WR, ctx.attach_to, p, summary_,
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

MOTIVE_REGISTER_PLUGIN("motive_solid_three_link_axle", "0.1.0", motive::plugins::SolidThreeLinkAxle)
