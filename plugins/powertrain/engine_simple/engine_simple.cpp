#include "engine_simple.h"

#include <algorithm>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Maximum Engine Torque", "N m", "torque at full throttle up to the corner speed (power / torque)")
        .greater_than(0),
    number("Maximum Engine Power", "W", "power held beyond the corner speed; the torque falls as power / speed")
        .greater_than(0),
    number("Maximum Engine Speed", "rad/s", "at and above this crankshaft speed the torque is 0").greater_than(0),
    number("Motorshaft Inertia", "kg m^2", "crankshaft inertia (Motive; Chrono's model has none)")
        .greater_than(0)
        .optional("0.05"),
};

}  // namespace

std::span<const motive_param> EngineSimple::parameters() { return kParams; }

EngineSimple::EngineSimple(const ConfigValue& config, const CreateContext&)
    : EngineSubsystem(read_string(config, "Name", "engine_simple")) {
  params_.max_torque = powertrain::read_bounded(config, "Maximum Engine Torque", 0, false, "N m");
  params_.max_power = powertrain::read_bounded(config, "Maximum Engine Power", 0, false, "W");
  params_.max_speed = powertrain::read_bounded(config, "Maximum Engine Speed", 0, false, "rad/s");
  if (config.find("Motorshaft Inertia"))
    params_.crank_inertia = powertrain::read_bounded(config, "Motorshaft Inertia", 0, false, "kg m^2");
}

Status EngineSimple::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    summary_ = {};
    system_ = &ctx.system;
    ShaftSpec s;
    s.name = name_ + "_crankshaft";
    s.inertia = params_.crank_inertia;
    crank_ = ctx.system.add_shaft(s);
    ++summary_.shafts;
  });
}

double EngineSimple::torque(double w, double throttle) const noexcept {
  if (w >= params_.max_speed) return 0;
  const double corner = params_.max_power / params_.max_torque;
  const double full = w <= corner ? params_.max_torque : params_.max_power / w;
  return std::clamp(throttle, 0.0, 1.0) * full;
}

Status EngineSimple::synchronize(double, const DriverInputs& inputs) noexcept {
  return guarded([&] {
    if (!system_) throw std::logic_error(name_ + ": synchronize before initialize");
    torque_ = torque(system_->shaft(crank_).speed, inputs.throttle);
    system_->add_shaft_torque(crank_, torque_);
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_engine_simple", "0.1.0", motive::plugins::EngineSimple)
