#include "manual_transmission_shafts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kGearBox[] = {
    numbers("Forward Gear Ratios", "-", "output / input speed of each forward gear, first gear first").greater_than(0),
    number("Reverse Gear Ratio", "-", "output / input speed in reverse").less_than(0),
};

constexpr motive_param kParams[] = {
    number("Transmission Block Inertia", "kg m^2", "gearbox housing, turning with the chassis").greater_than(0),
    number("Input Shaft Inertia", "kg m^2", "shaft between clutch and gears").greater_than(0),
    number("Motorshaft Inertia", "kg m^2", "shaft from the engine to the clutch").greater_than(0),
    number("Driveshaft Inertia", "kg m^2", "shaft from the gears to the driveline").greater_than(0),
    number("Clutch Torque Limit", "N m", "torque the engaged clutch transmits before it slips")
        .greater_than(0)
        .optional("500"),
    object("Gear Box", kGearBox, "gear ratios; the driver selects the gear (DriverInputs::gear)"),
};

}  // namespace

// The gearbox's Willis equation a (w_in - w_box) - b (w_out - w_box) = 0:
// (ratio, 1) in gear, (1, 0) in neutral.  Columns: w_in, w_out, then the
// box's [v_W (3), omega_B (3)].
class ManualTransmissionShafts::Gearbox final : public Constraint {
 public:
  Gearbox(std::string name, ShaftId in, ShaftId out, BodyId box, const Vec3& axis_B)
      : Constraint(std::move(name)),
        nodes_{NodeRef::shaft(in), NodeRef::shaft(out), NodeRef::body(box)},
        axis_B_(axis_B.normalized()) {}
  const char* kind() const override { return "manual gearbox"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  int num_equations() const override { return 1; }
  Level level(int) const override { return Level::Velocity; }
  bool writes_every_output() const override { return true; }
  void evaluate(const KinematicsView&, ConstraintOutput& out) const override {
    out.J(0, 0) = a_;
    out.J(0, 1) = -b_;
    for (int k = 0; k < 3; ++k) {
      out.J(0, 2 + k) = 0;
      out.J(0, 5 + k) = (b_ - a_) * axis_B_[k];
    }
    out.value[0] = 0;
    out.rhs[0] = 0;
  }
  void set(double ratio) {
    const bool neutral = ratio == 0;
    a_ = neutral ? 1 : ratio;
    b_ = neutral ? 0 : 1;
  }

 private:
  std::array<NodeRef, 3> nodes_;
  Vec3 axis_B_;
  double a_ = 1, b_ = 0;
};

std::span<const motive_param> ManualTransmissionShafts::parameters() { return kParams; }

ManualTransmissionShafts::ManualTransmissionShafts(const ConfigValue& config, const CreateContext&)
    : TransmissionSubsystem(read_string(config, "Name", "manual_transmission_shafts")) {
  using powertrain::read_bounded;
  params_.block_inertia = read_bounded(config, "Transmission Block Inertia", 0, false, "kg m^2");
  params_.ingear_inertia = read_bounded(config, "Input Shaft Inertia", 0, false, "kg m^2");
  params_.motorshaft_inertia = read_bounded(config, "Motorshaft Inertia", 0, false, "kg m^2");
  params_.driveshaft_inertia = read_bounded(config, "Driveshaft Inertia", 0, false, "kg m^2");
  if (config.find("Clutch Torque Limit"))
    params_.clutch_limit = read_bounded(config, "Clutch Torque Limit", 0, false, "N m");
  params_.ratios = powertrain::read_gear_ratios(require(config, "Gear Box"));
}

Status ManualTransmissionShafts::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    System& sys = ctx.system;
    system_ = &sys;
    const auto shaft = [&](const char* tag, double inertia, bool fixed = false) {
      ShaftSpec s;
      s.name = name_ + "_" + tag;
      s.inertia = inertia;
      s.fixed = fixed;
      ++summary_.shafts;
      return sys.add_shaft(s);
    };
    const BodyId chassis = powertrain::reaction_body(ctx);
    const Vec3 axis_W = powertrain::longitudinal_axis_W(ctx);
    motorshaft_ = shaft("motorshaft", params_.motorshaft_inertia);
    ingear_ = shaft("ingear", params_.ingear_inertia);
    driveshaft_ = shaft("driveshaft", params_.driveshaft_inertia);
    const bool block_fixed = chassis == kGround;
    block_ = shaft("block", params_.block_inertia, block_fixed);
    if (!block_fixed) {
      sys.add_shaft_body_coupling(name_ + "_block_mount", block_, chassis, kGround, axis_W);
      ++summary_.joints;
    }
    if (ctx.input_shaft.index >= 0) {
      sys.add_gear(name_ + "_input", ctx.input_shaft, motorshaft_, 1.0);
      ++summary_.joints;
    }
    if (ctx.output_shaft.index >= 0) {
      sys.add_gear(name_ + "_output", driveshaft_, ctx.output_shaft, 1.0);
      ++summary_.joints;
    }
    clutch_ = sys.add_clutch(name_ + "_clutch", motorshaft_, ingear_, params_.clutch_limit);
    ++summary_.joints;
    const Vec3 axis_B = sys.body(chassis).R_WB.transpose() * axis_W;
    auto g = std::make_unique<Gearbox>(name_ + "_gearbox", ingear_, driveshaft_, chassis, axis_B);
    gearbox_ = g.get();
    sys.add_constraint(std::move(g));
    ++summary_.joints;
    apply_gear();
  });
}

void ManualTransmissionShafts::apply_gear() noexcept {
  if (gearbox_) gearbox_->set(current_ratio());
}

void ManualTransmissionShafts::restore_state(const double* in) noexcept {
  gear_ = static_cast<int>(std::lround(in[0]));
  apply_gear();
}

Status ManualTransmissionShafts::synchronize(double, const DriverInputs& inputs) noexcept {
  return guarded([&] {
    if (!system_) throw std::logic_error(name_ + ": synchronize before initialize");
    const int g = inputs.gear;
    if (g != DriverInputs::kKeepGear && g >= -1 && g <= params_.ratios.num_forward() && g != gear_) {
      gear_ = g;
      apply_gear();
    }
    // Chrono: modulation 1 - pedal, the clutch open in neutral
    modulation_ = gear_ == 0 ? 0.0 : 1.0 - std::clamp(inputs.clutch, 0.0, 1.0);
    system_->set_clutch_modulation(clutch_, modulation_);
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_manual_transmission_shafts", "0.1.0", motive::plugins::ManualTransmissionShafts)
