// `motive suspension-rig CONFIG`: what the rig reads.  CONFIG is either a
// Chrono::Vehicle rig file as it is ("Type": "SuspensionTestRig": "Vehicle
// Input File", "Test Axle Indices", "Test Steering Indices", "Initial Ride
// Height", "Displacement Limit"; Chrono::Vehicle ChSuspensionTestRig,
// release 9/10, for the keys' meaning), swept with the defaults below, or a
// Motive rig config (YAML or JSON) that names one with "Rig Input File" (or
// holds its keys itself) and sets the sweeps (docs/cli.md).
#pragma once

#include "motive/registry/plugin_registry.h"

#include <limits>
#include <string>
#include <vector>

namespace motive::cli::rig {

struct RigConfig {
  std::string name = "suspension rig";
  const ConfigValue* rig = nullptr;       // the object holding the Chrono rig keys
  const ConfigNode* vehicle = nullptr;    // the vehicle file's node
  std::vector<int> axles;                 // "Test Axle Indices"
  std::vector<int> steerings;             // "Test Steering Indices"
  double ride_height = std::numeric_limits<double>::quiet_NaN();  // m, "Initial Ride Height"
  double displacement_limit = 0.1;        // m, the travel sweeps' half range
  // the vehicle file's steering index of each axle (-1 none) and wheelbase
  std::vector<int> axle_steering;
  double wheelbase = std::numeric_limits<double>::quiet_NaN();    // m
  // sweeps
  int points = 21;                        // per sweep, from one end to the other
  double move_time = 0.1;                 // s, moving to a point (smoothstep)
  double hold_time = 0.1;                 // s, holding it before the sample
  double settle_time = 0.3;               // s, at design before the first sweep
  bool parallel = true, roll = true, steering = true, compliance = true;
  double lateral_force = 4000;            // N, the compliance sweeps' half range
  double longitudinal_force = 4000;       // N
  double aligning_moment = 400;           // N m
  double tire_radius = std::numeric_limits<double>::quiet_NaN();  // m; default from the ride height
  double gravity = 9.81;                  // m/s^2, along -z
  double step = 1e-3;                     // s
  std::string output = "suspension_rig.csv", report;
};

// Reads and checks the config (errors to `d`, each naming file:line:col,
// pointer and key); `output`/`report` override the file's "Output".
RigConfig read_rig_config(const ConfigTree& tree, const std::string& output, const std::string& report,
                          Diagnostics& d);

}  // namespace motive::cli::rig
