#include "engine_simple_map.h"

#include <algorithm>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;
using powertrain::kRpmToRadPerS;

constexpr motive_param kParams[] = {
    number("Maximal Engine Speed RPM", "rpm", "the maps are read at most at this speed").greater_than(0),
    table("Map Full Throttle", "rpm -> N m", "crankshaft torque at full throttle vs engine speed"),
    table("Map Zero Throttle", "rpm -> N m", "crankshaft torque at zero throttle (drag) vs engine speed"),
    number("Motorshaft Inertia", "kg m^2", "crankshaft inertia (Motive; Chrono's model has none)")
        .greater_than(0)
        .optional("0.001"),
};

}  // namespace

std::span<const motive_param> EngineSimpleMap::parameters() { return kParams; }

EngineSimpleMap::EngineSimpleMap(const ConfigValue& config, const CreateContext&)
    : EngineSubsystem(read_string(config, "Name", "engine_simple_map")) {
  params_.max_speed = powertrain::read_bounded(config, "Maximal Engine Speed RPM", 0, false, "rpm") * kRpmToRadPerS;
  params_.full = powertrain::read_curve(config, "Map Full Throttle", kRpmToRadPerS);
  params_.zero = powertrain::read_curve(config, "Map Zero Throttle", kRpmToRadPerS);
  if (config.find("Motorshaft Inertia"))
    params_.crank_inertia = powertrain::read_bounded(config, "Motorshaft Inertia", 0, false, "kg m^2");
}

Status EngineSimpleMap::initialize(const BuildContext& ctx) noexcept {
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

double EngineSimpleMap::torque(double w, double throttle) const noexcept {
  const double u = std::clamp(throttle, 0.0, 1.0);
  const double ws = std::clamp(w, 0.0, params_.max_speed);
  return (1 - u) * params_.zero(ws) + u * params_.full(ws);
}

Status EngineSimpleMap::synchronize(double, const DriverInputs& inputs) noexcept {
  return guarded([&] {
    if (!system_) throw std::logic_error(name_ + ": synchronize before initialize");
    torque_ = torque(system_->shaft(crank_).speed, inputs.throttle);
    system_->add_shaft_torque(crank_, torque_);
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_engine_simple_map", "0.1.0", motive::plugins::EngineSimpleMap)
