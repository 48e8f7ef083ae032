// `motive track-rig CONFIG`: what the track test rig reads.  CONFIG is a
// Motive rig config (YAML or JSON; docs/cli.md, "motive track-rig") that
// names one track assembly file, or that track assembly file itself (the
// default sweeps), as Chrono::Vehicle's ChTrackTestRig takes a track
// assembly file (release 9/10: the assembly on a fixed chassis, a post
// under each road wheel, the driver's inputs the posts' displacements and
// the throttle).  Chrono's data has no rig file beyond that (its rig demos
// set the rest in code), so there is no Chrono rig schema to read.
#pragma once

#include "motive/registry/plugin_registry.h"

#include <limits>
#include <string>
#include <vector>

namespace motive::cli::track_rig {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What the track assembly's file says of one road-wheel station (NaN where
// its suspension template has no "Suspension Arm" hardpoints).
struct StationGeometry {
  std::string file;                 // the suspension file, for messages
  double pivot_dx = kNaN;           // m, pivot from the wheel centre along x_R
  double pivot_dz = kNaN;           // m, ... along z_R
  double arm_length = kNaN;         // m, pivot to wheel centre in the x-z plane
  double max_up = kNaN, max_down = kNaN;  // m, travel the arm's circle allows
};

struct TrackRigConfig {
  std::string name = "track rig";
  const ConfigNode* track = nullptr;      // "Track Assembly Input File"
  std::vector<StationGeometry> stations;  // the file's "Suspension Subsystems", in order
  std::vector<int> posts;                 // "Posts": stations swept one at a time (default all)
  double travel = 0.05;                   // m, "Post Travel [m]": the sweeps' half range
  int points = 5;                         // per sweep, -travel to +travel
  double move_time = 0.2;                 // s, to a point (smoothstep)
  double hold_time = 0.4;                 // s, holding it before the sample
  double settle_time = 2.0;               // s, posts at zero before the first sample
  double sample_window = 0.1;             // s, each sample the mean over this long after the hold
  bool single = true, parallel = true;    // which sweeps
  double sprocket_speed = kNaN;           // rad/s, "Sprocket Speed [rad/s]", positive driving forward
  double sprocket_torque = kNaN;          // N m, "Sprocket Torque [N m]" on the axle, positive driving
                                          // forward (Chrono's rig: its maximum torque times the throttle);
                                          // both NaN: the sprocket held by the brake
  double chassis_mass = 1000;             // kg, "Chassis Mass [kg]" (the chassis is locked)
  double gravity = 9.81;                  // m/s^2, along -z
  double step = 5e-4;                     // s
  // "Integrator" as in a scenario (docs/cli.md): Mode newton/fast, Rho
  // Infinity, Maximum Iterations, Tolerance [m].  Stricter than `motive
  // run`'s 4 and 1e-8 (the suspension rig's): with those the M113's steps
  // stop short of convergence and the rig's static balance is off by 2-3 %
  IntegratorSettings integrator = [] {
    IntegratorSettings in;
    in.rho_infinity = 0.7;
    in.max_iterations = 8;
    in.tolerance = 1e-9;
    return in;
  }();
  std::string output = "track_rig.csv", report;
};

// Reads and checks the config (errors to `d`, each naming file:line:col and
// key); `output`/`report` override the file's "Output".
TrackRigConfig read_track_rig_config(const ConfigTree& tree, const std::string& output, const std::string& report,
                                     Diagnostics& d);

}  // namespace motive::cli::track_rig
