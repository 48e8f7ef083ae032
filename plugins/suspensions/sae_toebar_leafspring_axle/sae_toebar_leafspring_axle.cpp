#include "sae_toebar_leafspring_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace leafspring::param_tables;
using namespace sae_leaf::param_tables;
using namespace toebar::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Knuckle", kKnuckleParams,
           "the steering knuckle turning on the axle about the kingpin (chassis axes; \"Location Draglink\" "
           "y > 0: left knuckle steered, y < 0: right)"),
    object("Axle Tube", sae_leaf::param_tables::kTubeParams, "the beam, held by the leaves"),
    object("Tierod", kTierodParams, "the toe bar joining the knuckles"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to the steered knuckle"),
    object("Auxiliary Spring", kAuxSpringParams, "a spring beside the leaves, chassis to axle"),
    object("Shock", kShockParams, "damper between chassis and axle"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
    object("Leafspring", kLeafspringParams, "the SAE three-link leaf spring, its hardpoints, rates and parts"),
};

}  // namespace

std::span<const motive_param> SAEToeBarLeafspringAxle::parameters() { return kParams; }

SAEToeBarLeafspringAxle::SAEToeBarLeafspringAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "sae_toebar_leafspring_axle")) {
  Params& p = params_;
  p.sae = sae_leaf::read(config);
  p.steering = toebar::read(config);
  p.steering.knuckle_axes_of_chassis = true;
}

Status SAEToeBarLeafspringAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const Params& p = params_;
    const leafspring::LeafParams& a = p.sae.axle;
    tube_ = sae_leaf::add_tube(system, name_, X_WR, p.sae, summary_);
    const toebar::SideBodies sides = toebar::build(system, name_, ctx, tube_, p.steering, a.spindle, a.camber_rad,
                                                   a.toe_rad, a.axle_inertia, summary_);
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      knuckle_[i] = sides.knuckle[i], spindle_[i] = sides.spindle[i], axle_[i] = sides.axle[i];
      sae_leaf::build_side(system, name_, X_WR, ctx.attach_to, tube_, p.sae, s, summary_);
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_sae_toebar_leafspring_axle", "0.1.0", motive::plugins::SAEToeBarLeafspringAxle)
