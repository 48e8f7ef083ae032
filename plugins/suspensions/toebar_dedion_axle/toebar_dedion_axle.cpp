#include "toebar_dedion_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace leafspring::param_tables;
using namespace ball_axle::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the axle about the kingpin"),
    object("Axle Tube", kDeDionTubeParams, "the beam, on the push bar's joint and the Watt linkage"),
    object("Watt Mechanism", kWattParams, "the lateral guide: a centre link and two side links"),
    object("Tierod", kTierodParams, "the toe bar joining the knuckles"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to one knuckle"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> ToeBarDeDionAxle::parameters() { return kParams; }

ToeBarDeDionAxle::ToeBarDeDionAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "toebar_dedion_axle")),
      params_{ball_axle::read_dedion(config, ball_axle::WattPivot::Midpoint), ball_axle::read_toe_bar(config)} {}

Status ToeBarDeDionAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Params& p = params_;
    tube_ = ball_axle::build_guided_tube(ctx.system, name_, X_WR, ctx.attach_to, p.axle, summary_);
    const ball_axle::ToeBarBodies b = ball_axle::build_toe_bar(ctx, name_, tube_, p.axle.leaf, p.toe_bar,
                                                               ball_axle::DraglinkKnuckleJoint::Spherical, summary_);
    tierod_ = b.tierod;
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      knuckle_[i] = b.knuckle[i], spindle_[i] = b.spindle[i], axle_[i] = b.axle[i];
      leafspring::add_spring_and_shock(ctx.system, name_, X_WR, ctx.attach_to, tube_, p.axle.leaf, s, summary_);
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_toebar_dedion_axle", "0.1.0", motive::plugins::ToeBarDeDionAxle)
