#include "dedion_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace leafspring::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the axle tube"),
    object("Axle Tube", ball_axle::param_tables::kDeDionTubeParams, "the beam, on its push bar"),
    object("Watt Mechanism", ball_axle::param_tables::kWattParams, "lateral guide: a centre link, two side links"),
    object("Spring", kSpringParams, "spring between chassis and axle tube"),
    object("Shock", kShockParams, "damper between chassis and axle tube"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
    boolean("Watt Pivot At Midpoint",
            "Motive's opt-in: the Watt centre link turns at the midpoint of its two link points (as "
            "ToeBarDeDionAxle's does); false: where Chrono's DeDionAxle puts it, left + right / 2")
        .optional("false"),
};

}  // namespace

std::span<const motive_param> DeDionAxle::parameters() { return kParams; }

DeDionAxle::DeDionAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "dedion_axle")),
      params_(ball_axle::read_dedion(config, read_bool(config, "Watt Pivot At Midpoint", false)
                                                 ? ball_axle::WattPivot::Midpoint
                                                 : ball_axle::WattPivot::ChronoDeDion)) {}

Status DeDionAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    axle::require_unsteered(ctx, "a DeDionAxle");
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const BodyId chassis = ctx.attach_to;
    const Params& p = params_;
    tube_ = ball_axle::build_guided_tube(system, name_, X_WR, chassis, p, summary_);
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, p.leaf.spindle, p.leaf.camber_rad,
                                                         p.leaf.toe_rad, p.leaf.axle_inertia, tube_, s, summary_);
      spindle_[i] = sb.spindle;
      axle_[i] = sb.axle;
      // on a subchassis the spring hangs from its beam (Chrono's scbeam)
      leafspring::add_spring_and_shock(system, name_, X_WR, chassis, tube_, p.leaf, s, summary_,
                                       ctx.subchassis_beam_or_chassis(wishbone::index(s)));
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_dedion_axle", "0.1.0", motive::plugins::DeDionAxle)
