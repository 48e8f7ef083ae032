#include "leafspring_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace leafspring::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the axle tube"),
    object("Axle Tube", kTubeParams, "the beam, rolling and rising on its guide"),
    object("Spring", kSpringParams, "the leaf spring's rate, chassis to axle"),
    object("Shock", kShockParams, "damper between chassis and axle"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> LeafspringAxle::parameters() { return kParams; }

LeafspringAxle::LeafspringAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "leafspring_axle")), params_(leafspring::read_leaf(config)) {}

Status LeafspringAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    axle::require_unsteered(ctx, "a LeafspringAxle");
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const BodyId chassis = ctx.attach_to;
    const Params& p = params_;
    tube_ = leafspring::build_guided_tube(system, name_, X_WR, chassis, p, summary_);
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, p.spindle, p.camber_rad, p.toe_rad,
                                                         p.axle_inertia, tube_, s, summary_);
      spindle_[i] = sb.spindle;
      axle_[i] = sb.axle;
      // on a subchassis the spring hangs from its beam (Chrono's scbeam)
      leafspring::add_spring_and_shock(system, name_, X_WR, chassis, tube_, p, s, summary_,
                                       ctx.subchassis_beam_or_chassis(wishbone::index(s)));
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_leafspring_axle", "0.1.0", motive::plugins::LeafspringAxle)
