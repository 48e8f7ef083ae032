// What `motive run` builds from a scenario: its settings (read and checked
// once) and the assembled system with the vehicle, tires, powertrain,
// terrain and driver wired as docs/vehicle_assembly.md describes.
#pragma once

#include "input_rate_limits.h"
#include "motive/kernel/system.h"
#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/wheel_ports.h"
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
  double soil_snapshot_interval = 1;  // s, "Soil Snapshot Interval [s]": HDF5 output of a deformable soil
  std::string output;         // CSV file
  IntegratorSettings integrator;
  cli::InputRateLimits input_rate_limits;  // "Driver Input Rate Limits"
};

// Reads the scenario's keys (docs/cli.md); errors go to `d`.
RunSettings read_run_settings(const ConfigValue& scenario, const std::string& output_override, Diagnostics& d);

struct RunAssembly {
  System system;
  SubsystemPtr vehicle, engine, transmission, terrain, driver;
  SubsystemPtr trailer;             // "Trailer Input File" (run_trailer.h), or null
  std::vector<SubsystemPtr> tires;  // the vehicle's wheels (wheel_mounts_of), then the trailer's
  // per tire: its wheel port, the unit (0 the vehicle, 1 the trailer), and
  // its label for output channels ("0L", "1LI", trailer "T0L")
  std::vector<WheelMount> mounts;
  std::vector<int> tire_unit;
  std::vector<std::string> tire_labels;
  VehicleSubsystem* vehicle_sub = nullptr;
  TrailerSubsystem* trailer_sub = nullptr;
  const ChassisSubsystem* chassis_sub = nullptr;
  BodyId chassis;
  std::vector<BodyId> spindles;     // as the tires
  BodyId trailer_chassis{-1};
  ShaftId crankshaft{-1}, driveshaft{-1};
};

// Instantiates the scenario's subsystems (errors to `d`; returns false then).
bool instantiate_subsystems(RunAssembly& a, const ConfigTree& tree, PluginRegistry& registry, const DataPath& data,
                            Diagnostics& d);
// The tires of the vehicle's and the trailer's wheels, from "Tire Input
// File", "Front/Rear Tire Input File", "Axle Tire Input Files" and "Trailer
// Tire Input File" (run_tires.cpp); errors to `d`.  `tire_file` stands for
// "Tire Input File" (a vehicle bundle's own tire replaces the scenario's).
bool instantiate_tires(RunAssembly& a, const ConfigTree& tree, PluginRegistry& registry, const DataPath& data,
                       Diagnostics& d, const ConfigNode* tire_file);
// The trailer "Trailer Input File" names, if any (run_trailer.cpp).
bool instantiate_trailer(RunAssembly& a, const ConfigTree& tree, PluginRegistry& registry, const DataPath& data,
                         Diagnostics& d);
// Builds the trailer at the towing chassis's rear connector (after the
// vehicle, before the tires); throws naming it.
void build_trailer(RunAssembly& a, const Eigen::Isometry3d& X_WV);

// Initializes them in order (terrain, vehicle, tires, engine, transmission,
// driver), sets the initial speed and finalizes the system; throws on a
// subsystem's error, naming it.
void build_system(RunAssembly& a, const RunSettings& s);

}  // namespace motive::cli
