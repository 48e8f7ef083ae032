#include "toebar_leafspring_axle.h"

namespace motive::plugins {

namespace {

using namespace motive::param;
using namespace leafspring::param_tables;
using namespace toebar::param_tables;

constexpr motive_param kParams[] = {
    number("Camber Angle (deg)", "deg", "static camber, positive: wheel top outward").optional("0"),
    number("Toe Angle (deg)", "deg", "static toe, positive: wheel front inward").optional("0"),
    object("Spindle", kSpindleParams, "the wheel carrier turning on the knuckle"),
    object("Knuckle", kKnuckleParams, "the steering knuckle turning on the axle about the kingpin"),
    object("Axle Tube", kTubeParams, "the beam, rolling and rising on its guide"),
    object("Tierod", kTierodParams, "the toe bar joining the knuckles"),
    object("Draglink", kDraglinkParams, "steering link (or chassis) to the left knuckle (the right one if the knuckle's draglink point has y < 0)"),
    object("Spring", kSpringParams, "the leaf spring's rate, chassis to axle"),
    object("Shock", kShockParams, "damper between chassis and axle"),
    object("Axle", kAxleParams, "the axle shaft driving the spindle"),
};

}  // namespace

std::span<const motive_param> ToeBarLeafspringAxle::parameters() { return kParams; }

ToeBarLeafspringAxle::ToeBarLeafspringAxle(const ConfigValue& config, const CreateContext&)
    : SuspensionSubsystem(read_string(config, "Name", "toebar_leafspring_axle")) {
  Params& p = params_;
  p.leaf = leafspring::read_leaf(config);
  p.steering = toebar::read(config);
}

Status ToeBarLeafspringAxle::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& system = ctx.system;
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    const BodyId chassis = ctx.attach_to;
    const Params& p = params_;
    const leafspring::LeafParams& leaf = p.leaf;
    tube_ = leafspring::build_guided_tube(system, name_, X_WR, chassis, leaf, summary_);
    const toebar::SideBodies sides = toebar::build(system, name_, ctx, tube_, p.steering, leaf.spindle, leaf.camber_rad,
                                                   leaf.toe_rad, leaf.axle_inertia, summary_);
    for (Side s : wishbone::kSides) {
      const int i = wishbone::index(s);
      knuckle_[i] = sides.knuckle[i], spindle_[i] = sides.spindle[i], axle_[i] = sides.axle[i];
      leafspring::add_spring_and_shock(system, name_, X_WR, chassis, tube_, leaf, s, summary_);
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_toebar_leafspring_axle", "0.1.0", motive::plugins::ToeBarLeafspringAxle)
