#include "automatic_transmission_simple_map.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;
using powertrain::kRpmToRadPerS;

constexpr motive_param kGearBox[] = {
    numbers("Forward Gear Ratios", "-", "output / input speed of each forward gear, first gear first").greater_than(0),
    number("Reverse Gear Ratio", "-", "output / input speed in reverse").less_than(0),
    any("Shift Points Map RPM", "one [downshift rpm, upshift rpm] pair per forward gear"),
    boolean("Skip Hunting Shifts",
            "Motive: skip a shift whose new engine speed would at once cross the new gear's opposite threshold; "
            "false: every shift the map calls for, as Chrono")
        .optional("false"),
};

constexpr motive_param kParams[] = {
    object("Gear Box", kGearBox, "gear ratios and shift speeds"),
};

}  // namespace

std::span<const motive_param> AutomaticTransmissionSimpleMap::parameters() { return kParams; }

AutomaticTransmissionSimpleMap::AutomaticTransmissionSimpleMap(const ConfigValue& config, const CreateContext&)
    : TransmissionSubsystem(read_string(config, "Name", "automatic_transmission_simple_map")) {
  const ConfigValue& box = require(config, "Gear Box");
  params_.ratios = powertrain::read_gear_ratios(box);
  const ConfigValue& map = require(box, "Shift Points Map RPM");
  const std::size_t n = params_.ratios.forward.size();
  if (!map.is_array() || map.elements().size() != n)
    throw ConfigError(map.where, "expected " + std::to_string(n) +
                                     " rows [downshift rpm, upshift rpm], one per forward gear, got " + map.describe());
  for (const ConfigValue& row : map.elements()) {
    if (!row.is_array() || row.elements().size() != 2 || !row.elements()[0].is_number() || !row.elements()[1].is_number() ||
        !std::isfinite(row.elements()[0].number) || !std::isfinite(row.elements()[1].number))
      throw ConfigError(row.where, "expected a pair [downshift rpm, upshift rpm], got " + row.describe());
    const double down = row.elements()[0].number, up = row.elements()[1].number;
    if (!(down >= 0) || !(up > down))
      throw ConfigError(row.where, "expected 0 <= downshift rpm < upshift rpm, got " + row.describe());
    params_.downshift.push_back(down * kRpmToRadPerS);
    params_.upshift.push_back(up * kRpmToRadPerS);
  }
  params_.skip_hunting = read_bool(box, "Skip Hunting Shifts", false);
}

Status AutomaticTransmissionSimpleMap::initialize(const BuildContext& ctx) noexcept {
  return guarded([&] {
    if (ctx.input_shaft.index < 0 || ctx.output_shaft.index < 0)
      throw std::invalid_argument(name_ + ": needs the engine's crankshaft (input_shaft) and the driveline's "
                                          "driveshaft (output_shaft) in its build context");
    summary_ = {};
    system_ = &ctx.system;
    input_ = ctx.input_shaft;
    auto c = std::make_unique<powertrain::RatioCoupling>(name_ + "_gear", ctx.input_shaft, ctx.output_shaft, kGround,
                                                         Vec3::UnitX(), current_ratio());
    coupling_ = c.get();
    coupling_id_ = ctx.system.add_constraint(std::move(c));
    ++summary_.joints;
  });
}

void AutomaticTransmissionSimpleMap::apply_ratio() noexcept {
  if (coupling_) coupling_->set_ratio(current_ratio());
}

bool AutomaticTransmissionSimpleMap::select_gear(int gear) noexcept {
  if (gear == 0 || gear < -1 || gear > params_.ratios.num_forward()) return false;
  gear_ = gear;
  apply_ratio();
  return true;
}

void AutomaticTransmissionSimpleMap::restore_state(const double* in) noexcept {
  gear_ = static_cast<int>(std::lround(in[0]));
  apply_ratio();
}

Status AutomaticTransmissionSimpleMap::synchronize(double, const DriverInputs&) noexcept {
  return guarded([&] {
    if (!system_) throw std::logic_error(name_ + ": synchronize before initialize");
    const double w = system_->shaft(input_).speed;
    const int g = powertrain::automatic_shift(params_.ratios, params_.downshift, params_.upshift, gear_, w, params_.skip_hunting);
    if (g != gear_) {
      gear_ = g;
      apply_ratio();
    }
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_automatic_transmission_simple_map", "0.1.0",
                       motive::plugins::AutomaticTransmissionSimpleMap)
