#include "engine_shafts.h"

#include <algorithm>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;
using powertrain::kRpmToRadPerS;

constexpr motive_param kParams[] = {
    number("Motor Block Inertia", "kg m^2", "engine block inertia about the crankshaft axis").greater_than(0),
    number("Motorshaft Inertia", "kg m^2",
           "crankshaft and flywheel inertia; an AutomaticTransmissionShafts connected sets its own (as Chrono)")
        .greater_than(0),
    table("Torque Map", "rpm -> N m", "crankshaft torque at full throttle vs engine speed"),
    table("Losses Map", "rpm -> N m", "friction and pumping torque (signed) vs engine speed"),
};

}  // namespace

std::span<const motive_param> EngineShafts::parameters() { return kParams; }

EngineShafts::EngineShafts(const ConfigValue& config, const CreateContext&)
    : EngineSubsystem(read_string(config, "Name", "engine_shafts")) {
  params_.block_inertia = powertrain::read_bounded(config, "Motor Block Inertia", 0, false, "kg m^2");
  params_.crank_inertia = powertrain::read_bounded(config, "Motorshaft Inertia", 0, false, "kg m^2");
  params_.torque = powertrain::read_curve(config, "Torque Map", kRpmToRadPerS);
  params_.loss = powertrain::read_curve(config, "Losses Map", kRpmToRadPerS);
}

Status EngineShafts::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    system_ = &ctx.system;
    ShaftSpec crank;
    crank.name = name_ + "_crankshaft";
    crank.inertia = params_.crank_inertia;
    crank_ = ctx.system.add_shaft(crank);
    const BodyId chassis = powertrain::reaction_body(ctx);
    ShaftSpec block;
    block.name = name_ + "_block";
    block.inertia = params_.block_inertia;
    block.fixed = chassis == kGround;
    block_ = ctx.system.add_shaft(block);
    block_fixed_ = block.fixed;
    summary_.shafts += 2;
    if (!block.fixed) {
      // the block turns with the chassis about the crankshaft axis
      mount_ = ctx.system.add_shaft_body_coupling(name_ + "_block_mount", block_, chassis, kGround,
                                                  powertrain::longitudinal_axis_W(ctx));
      ++summary_.joints;
    }
  });
}

double EngineShafts::torque(double w, double throttle) const noexcept {
  return std::clamp(throttle, 0.0, 1.0) * params_.torque(w) + params_.loss(w);
}

Status EngineShafts::synchronize(double, const DriverInputs& inputs) noexcept {
  return guarded([&] {
    if (!system_) throw std::logic_error(name_ + ": synchronize before initialize");
    const double w = system_->shaft(crank_).speed - system_->shaft(block_).speed;
    torque_ = torque(w, inputs.throttle);
    // the engine acts between crankshaft and block: equal and opposite
    system_->add_shaft_torque(crank_, torque_);
    if (!block_fixed_) system_->add_shaft_torque(block_, -torque_);
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_engine_shafts", "0.1.0", motive::plugins::EngineShafts)
