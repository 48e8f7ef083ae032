// What `motive run` builds from a scenario: its settings (read and checked
// once) and the assembled system with the vehicle, tires, powertrain,
// terrain and driver wired as docs/vehicle_assembly.md describes.
#pragma once

#include "input_rate_limits.h"
#include "motive/kernel/system.h"
#include "motive/plugin_api/plugin_api.h"
#include "motive/registry/plugin_registry.h"

#include <string>
#include <vector>

namespace motive::cli {

struct RunSettings {
  double duration = 10;       // s
  double step = 2e-3;         // vehicle step, s
  double tire_step = 2e-3;    // s
  Vec3 location_W = Vec3(0, 0, 0.5);  // the vehicle reference frame's origin
  double yaw = 0;             // rad
  double forward_speed = 0;   // initial, m/s
  double drag = 0;            // 1/2 rho Cd A, kg/m
  double output_rate = 50;    // Hz
  std::string output;         // CSV file
  IntegratorSettings integrator;
  cli::InputRateLimits input_rate_limits;  // "Driver Input Rate Limits"
};

// Reads the scenario's keys (docs/cli.md); errors go to `d`.
RunSettings read_run_settings(const ConfigValue& scenario, const std::string& output_override, Diagnostics& d);

struct RunAssembly {
  System system;
  SubsystemPtr vehicle, engine, transmission, terrain, driver;
  std::vector<SubsystemPtr> tires;  // axle by axle, left then right
  VehicleSubsystem* vehicle_sub = nullptr;
  const ChassisSubsystem* chassis_sub = nullptr;
  BodyId chassis;
  std::vector<BodyId> spindles;     // as the tires
  ShaftId crankshaft{-1}, driveshaft{-1};
};

// Instantiates the scenario's subsystems (errors to `d`; returns false then).
bool instantiate_subsystems(RunAssembly& a, const ConfigTree& tree, PluginRegistry& registry, const DataPath& data,
                            Diagnostics& d);
// Initializes them in order (terrain, vehicle, tires, engine, transmission,
// driver), sets the initial speed and finalizes the system; throws on a
// subsystem's error, naming it.
void build_system(RunAssembly& a, const RunSettings& s);

}  // namespace motive::cli
