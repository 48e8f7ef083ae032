#include "automatic_transmission_simple_cvt.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kGearBox[] = {
    number("Efficiency", "-", "share of the torque the gearbox passes on (Chrono's range 0.8 .. 1)")
        .at_least(0.8)
        .at_most(1),
    number("Minimum Gear Ratio", "-", "output / input speed at and below the begin speed").greater_than(0),
    number("Maximum Gear Ratio", "-", "output / input speed at and above the end speed, >= the minimum")
        .greater_than(0),
    number("Driveshaft Speed Begin", "rad/s", "driveshaft speed where the ratio starts to rise").greater_than(0),
    number("Driveshaft Speed End", "rad/s", "driveshaft speed where the ratio reaches its maximum, >= 10 x begin")
        .greater_than(0),
};

constexpr motive_param kParams[] = {
    object("Gear Box", kGearBox, "the ratio map and the efficiency"),
};

std::string number_text(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

std::span<const motive_param> AutomaticTransmissionSimpleCVT::parameters() { return kParams; }

AutomaticTransmissionSimpleCVT::AutomaticTransmissionSimpleCVT(const ConfigValue& config, const CreateContext&)
    : TransmissionSubsystem(read_string(config, "Name", "automatic_transmission_simple_cvt")) {
  const ConfigValue& box = require(config, "Gear Box");
  Params& p = params_;
  p.efficiency = powertrain::read_bounded(box, "Efficiency", 0.8, true, "");
  if (p.efficiency > 1)
    throw ConfigError(require(box, "Efficiency").where,
                      "expected an efficiency in [0.8, 1], got " + require(box, "Efficiency").describe());
  p.ratio_min = powertrain::read_bounded(box, "Minimum Gear Ratio", 0, false, "");
  p.ratio_max = powertrain::read_bounded(box, "Maximum Gear Ratio", 0, false, "");
  p.speed_begin = powertrain::read_bounded(box, "Driveshaft Speed Begin", 0, false, "rad/s");
  p.speed_end = powertrain::read_bounded(box, "Driveshaft Speed End", 0, false, "rad/s");
  // the map must rise with speed, over at least a decade (Chrono's SetOperationRange)
  if (p.ratio_max < p.ratio_min)
    throw ConfigError(require(box, "Maximum Gear Ratio").where,
                      "expected a maximum gear ratio >= the minimum gear ratio " + number_text(p.ratio_min) +
                          " (the ratio must not fall with speed), got " + require(box, "Maximum Gear Ratio").describe());
  if (p.speed_end < 10 * p.speed_begin)
    throw ConfigError(require(box, "Driveshaft Speed End").where,
                      "expected a driveshaft end speed >= 10 x the begin speed (" + number_text(10 * p.speed_begin) +
                          " rad/s), got " + require(box, "Driveshaft Speed End").describe());
  ratio_ = p.ratio_min;
}

double AutomaticTransmissionSimpleCVT::ratio_at(double w) const noexcept {
  const Params& p = params_;
  const double s = std::abs(w);
  if (s <= p.speed_begin) return p.ratio_min;
  if (s >= p.speed_end) return p.ratio_max;
  return p.ratio_min + (p.ratio_max - p.ratio_min) * (s - p.speed_begin) / (p.speed_end - p.speed_begin);
}

Status AutomaticTransmissionSimpleCVT::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    if (ctx.input_shaft.index < 0 || ctx.output_shaft.index < 0)
      throw std::invalid_argument(name_ + ": needs the engine's crankshaft (input_shaft) and the driveline's "
                                          "driveshaft (output_shaft) in its build context");
    summary_ = {};
    system_ = &ctx.system;
    output_ = ctx.output_shaft;
    ratio_ = ratio_at(ctx.system.shaft(output_).speed);
    auto c = std::make_unique<powertrain::RatioCoupling>(name_ + "_cvt", ctx.input_shaft, ctx.output_shaft, kGround,
                                                         Vec3::UnitX(), ratio_);
    coupling_ = c.get();
    coupling_id_ = ctx.system.add_constraint(std::move(c));
    ++summary_.joints;
  });
}

Status AutomaticTransmissionSimpleCVT::synchronize(double, const DriverInputs&) noexcept {
  return guarded([&] {
    if (!system_) throw std::logic_error(name_ + ": synchronize before initialize");
    ratio_ = ratio_at(system_->shaft(output_).speed);
    coupling_->set_ratio(ratio_);
    if (params_.efficiency < 1 && system_->finalized()) {
      // the coupling's multiplier is the torque it put on the output shaft
      // last step (the kernel's constraint force -J^T lambda, J = -1 there);
      // the loss takes (1 - eta) of it back
      const std::vector<double> m = system_->multipliers(coupling_id_);
      if (!m.empty()) system_->add_shaft_torque(output_, -(1 - params_.efficiency) * m[0]);
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_automatic_transmission_simple_cvt", "0.1.0",
                       motive::plugins::AutomaticTransmissionSimpleCVT)
