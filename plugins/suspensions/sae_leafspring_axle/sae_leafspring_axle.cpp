#include "sae_leafspring_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace leafspring::param_tables;
using namespace sae_leaf::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the axle tube"),
    object("Axle Tube", sae_leaf::param_tables::kTubeParams, "the beam, held by the leaves"),
    object("Auxiliary Spring", kAuxSpringParams, "a spring beside the leaves, chassis to axle"),
    object("Shock", kShockParams, "damper between chassis and axle"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
    object("Leafspring", kLeafspringParams, "the SAE three-link leaf spring, its hardpoints, rates and parts"),
};

}  // namespace

std::span<const motive_param> SAELeafspringAxle::parameters() { return kParams; }

SAELeafspringAxle::SAELeafspringAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "sae_leafspring_axle")), params_(sae_leaf::read(config)) {}

Status SAELeafspringAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    axle::require_unsteered(ctx, "an SAELeafspringAxle");
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Params& p = params_;
    tube_ = sae_leaf::add_tube(system, name_, X_WR, p, summary_);
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      const axle::SpindleBodies sb = axle::build_spindle(system, name_, X_WR, p.axle.spindle, p.axle.camber_rad,
                                                         p.axle.toe_rad, p.axle.axle_inertia, tube_, s, summary_);
      spindle_[i] = sb.spindle;
      axle_[i] = sb.axle;
      sae_leaf::build_side(system, name_, X_WR, ctx.attach_to, tube_, p, s, summary_);
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_sae_leafspring_axle", "0.1.0", motive::plugins::SAELeafspringAxle)
