#include "automatic_transmission_shafts.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;
using powertrain::kRpmToRadPerS;

constexpr motive_param kConverter[] = {
    table("Capacity Factor Map", "- -> (rad/s)/sqrt(N m)", "capacity factor K vs speed ratio turbine / pump"),
    table("Torque Ratio Map", "- -> -", "turbine torque / pump torque vs speed ratio"),
};

constexpr motive_param kGearBox[] = {
    numbers("Forward Gear Ratios", "-", "output / input speed of each forward gear, first gear first").greater_than(0),
    number("Reverse Gear Ratio", "-", "output / input speed in reverse").less_than(0),
    number("Upshift RPM", "rpm", "turbine speed above which it shifts up").greater_than(0),
    number("Downshift RPM", "rpm", "turbine speed below which it shifts down (< Upshift RPM)").at_least(0),
    number("Shift Latency", "s", "a new gear is held this long before the next shift").at_least(0).optional("0.5"),
    number("Shift Duration", "s",
           "Motive: the ratio passes smoothly from the old gear's to the new one's in this time (a powershift's "
           "inertia phase); 0: at once, as Chrono")
        .at_least(0)
        .optional("0"),
    boolean("Skip Hunting Shifts",
            "Motive: skip a shift whose new turbine speed would at once cross the new gear's opposite threshold; "
            "false: every shift the thresholds call for, as Chrono")
        .optional("false"),
};

constexpr motive_param kParams[] = {
    number("Transmission Block Inertia", "kg m^2", "transmission housing (converter stator) inertia").greater_than(0),
    number("Input Shaft Inertia", "kg m^2", "turbine and gear input shaft inertia").greater_than(0),
    number("Motorshaft Inertia", "kg m^2",
           "crankshaft and pump inertia: set on the engine's crankshaft, whose own inertia does not act (Chrono)")
        .greater_than(0)
        .optional("0.5"),
    number("Driveshaft Inertia", "kg m^2",
           "gear box output shaft inertia, only without a driveline (Chrono: the driveline's driveshaft acts)")
        .greater_than(0)
        .optional("0.5"),
    object("Torque Converter", kConverter, "the hydrodynamic torque converter"),
    object("Gear Box", kGearBox, "gear ratios and shift speeds"),
};

}  // namespace

std::span<const motive_param> AutomaticTransmissionShafts::parameters() { return kParams; }

AutomaticTransmissionShafts::AutomaticTransmissionShafts(const ConfigValue& config, const CreateContext&)
    : TransmissionSubsystem(read_string(config, "Name", "automatic_transmission_shafts")) {
  using powertrain::read_bounded;
  params_.block_inertia = read_bounded(config, "Transmission Block Inertia", 0, false, "kg m^2");
  params_.turbine_inertia = read_bounded(config, "Input Shaft Inertia", 0, false, "kg m^2");
  if (config.find("Motorshaft Inertia"))
    params_.pump_inertia = read_bounded(config, "Motorshaft Inertia", 0, false, "kg m^2");
  if (config.find("Driveshaft Inertia"))
    params_.driveshaft_inertia = read_bounded(config, "Driveshaft Inertia", 0, false, "kg m^2");

  const ConfigValue& tc = require(config, "Torque Converter");
  params_.capacity_factor = powertrain::read_curve(tc, "Capacity Factor Map", 1.0, powertrain::Ordinate::Positive,
                                                   "capacity factor (rad/s)/sqrt(N m)");
  params_.torque_ratio =
      powertrain::read_curve(tc, "Torque Ratio Map", 1.0, powertrain::Ordinate::NonNegative, "torque ratio");

  const ConfigValue& box = require(config, "Gear Box");
  params_.ratios = powertrain::read_gear_ratios(box);
  params_.upshift = read_bounded(box, "Upshift RPM", 0, false, "rpm") * kRpmToRadPerS;
  params_.downshift = read_bounded(box, "Downshift RPM", 0, true, "rpm") * kRpmToRadPerS;
  if (!(params_.downshift < params_.upshift))
    throw ConfigError(require(box, "Downshift RPM").where,
                      "expected the downshift speed below the upshift speed (" +
                          require(box, "Upshift RPM").describe() + " rpm), got " +
                          require(box, "Downshift RPM").describe() + " rpm");
  down_.assign(params_.ratios.forward.size(), params_.downshift);
  up_.assign(params_.ratios.forward.size(), params_.upshift);
  if (box.find("Shift Latency")) params_.latency = read_bounded(box, "Shift Latency", 0, true, "s");
  if (box.find("Shift Duration")) params_.shift_duration = read_bounded(box, "Shift Duration", 0, true, "s");
  params_.skip_hunting = read_bool(box, "Skip Hunting Shifts", false);
}

Status AutomaticTransmissionShafts::initialize(const BuildContext& ctx) noexcept {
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
    // Chrono's powertrain exchanges speeds and torques between engine,
    // transmission and driveline once a step (ChPowertrainAssembly::
    // Synchronize): the engine's crankshaft takes the speed of the
    // transmission's motorshaft, the transmission's driveshaft the speed of
    // the driveline's.  So the inertias that move are this file's
    // "Motorshaft Inertia" on the engine side and the driveline's own
    // driveshaft on the other; the engine's crankshaft inertia and this
    // file's "Driveshaft Inertia" never act.  Here the shafts given are
    // the pump and the driveshaft themselves, the crankshaft carrying the
    // motorshaft inertia (without the doubled 1.1 + 0.5 kg m^2 of the
    // HMMWV's files the engine runs up as in Chrono).
    if (ctx.input_shaft.index >= 0) {
      pump_ = ctx.input_shaft;
      sys.set_shaft_inertia(pump_, params_.pump_inertia);
    } else {
      pump_ = shaft("motorshaft", params_.pump_inertia);
    }
    turbine_ = shaft("ingear", params_.turbine_inertia);
    driveshaft_ = ctx.output_shaft.index >= 0 ? ctx.output_shaft : shaft("driveshaft", params_.driveshaft_inertia);
    block_fixed_ = chassis == kGround;
    block_ = shaft("block", params_.block_inertia, block_fixed_);
    if (!block_fixed_) {
      sys.add_shaft_body_coupling(name_ + "_block_mount", block_, chassis, kGround, axis_W);
      ++summary_.joints;
    }
    // the gear box, carried by the chassis
    const Vec3 axis_B = sys.body(chassis).R_WB.transpose() * axis_W;
    ratio_from_ = current_ratio();
    auto g = std::make_unique<powertrain::RatioCoupling>(name_ + "_gearbox", turbine_, driveshaft_, chassis, axis_B,
                                                         current_ratio());
    gearbox_ = g.get();
    gear_id_ = sys.add_constraint(std::move(g));
    ++summary_.joints;
  });
}

AutomaticTransmissionShafts::ConverterState AutomaticTransmissionShafts::converter(double w_pump,
                                                                                   double w_turbine) const noexcept {
  ConverterState s;
  // a pump turning backwards (or not at all) moves no fluid
  if (!(w_pump > 0)) return s;
  double R = std::abs(w_turbine) < 1e-9 ? 0.0 : w_turbine / w_pump;
  const bool reverse_flow = R > 1;
  if (reverse_flow) R = 2 - R;  // Chrono's reflection of the maps about R = 1
  R = std::max(R, 0.0);
  s.speed_ratio = R;
  s.capacity_factor = params_.capacity_factor(R);
  s.torque_ratio = reverse_flow ? 1.0 : params_.torque_ratio(R);
  // K = w_pump / sqrt(T_pump), by definition of the capacity factor
  const double t = (w_pump / s.capacity_factor) * (w_pump / s.capacity_factor);
  s.pump_torque = reverse_flow ? t : -t;
  s.turbine_torque = -s.torque_ratio * s.pump_torque;
  s.stator_torque = -(s.pump_torque + s.turbine_torque);
  return s;
}

double AutomaticTransmissionShafts::coupling_ratio(double time) const noexcept {
  const double target = current_ratio();
  const double T = params_.shift_duration;
  if (!(T > 0) || time - last_shift_ >= T) return target;
  // smoothstep: the turbine's speed, hence the box's reaction torque, starts
  // and ends the shift without a jump
  const double s = std::clamp((time - last_shift_) / T, 0.0, 1.0);
  return ratio_from_ + (target - ratio_from_) * s * s * (3 - 2 * s);
}

void AutomaticTransmissionShafts::apply_ratio(double time) noexcept {
  if (gearbox_) gearbox_->set_ratio(coupling_ratio(time));
}

bool AutomaticTransmissionShafts::select_gear(int gear) noexcept {
  if (gear == 0 || gear < -1 || gear > params_.ratios.num_forward()) return false;
  gear_ = gear;
  ratio_from_ = current_ratio();  // by hand: at once
  apply_ratio(system_ ? system_->time() : 0.0);
  return true;
}

void AutomaticTransmissionShafts::save_state(double* out) const noexcept {
  out[0] = gear_;
  out[1] = last_shift_;
  out[2] = ratio_from_;
}

void AutomaticTransmissionShafts::restore_state(const double* in) noexcept {
  gear_ = static_cast<int>(std::lround(in[0]));
  last_shift_ = in[1];
  ratio_from_ = in[2];
  apply_ratio(system_ ? system_->time() : 0.0);
}

Status AutomaticTransmissionShafts::synchronize(double time, const DriverInputs&) noexcept {
  return guarded([&] {
    if (!system_) throw std::logic_error(name_ + ": synchronize before initialize");
    const System& sys = *system_;
    const double w_block = sys.shaft(block_).speed;
    const double w_turbine = sys.shaft(turbine_).speed - w_block;
    tc_ = converter(sys.shaft(pump_).speed - w_block, w_turbine);
    system_->add_shaft_torque(pump_, tc_.pump_torque);
    system_->add_shaft_torque(turbine_, tc_.turbine_torque);
    if (!block_fixed_) system_->add_shaft_torque(block_, tc_.stator_torque);

    // a new gear is held for the latency
    if (time - last_shift_ >= params_.latency) {
      const int g = powertrain::automatic_shift(params_.ratios, down_, up_, gear_, w_turbine, params_.skip_hunting);
      if (g != gear_) {
        ratio_from_ = gearbox_->ratio();  // where the coupling is now, even mid-shift
        gear_ = g;
        last_shift_ = time;
      }
    }
    apply_ratio(time);
  });
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_automatic_transmission_shafts", "0.1.0",
                       motive::plugins::AutomaticTransmissionShafts)
