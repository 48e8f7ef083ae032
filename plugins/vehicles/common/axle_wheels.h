// The wheels and brakes of one axle, shared by the wheeled vehicle and the
// wheeled trailer: single wheels ("Left/Right Wheel Input File") or dual
// wheels ("Wheel Separation" with "Left/Right Inside/Outside Wheel Input
// File"), read from the axle's object of the vehicle file and built on the
// suspension's spindles.
//
// Dual wheels follow Chrono::Vehicle ChAxle::Initialize and ChWheel::
// Initialize (release 9/10): four wheels in the order inner left, inner
// right, outer left, outer right, all on the side's spindle; the inner ones
// sit half the separation inboard of the spindle's centre, the outer ones
// half outboard (along the spindle's y axis, which points left on both
// sides: -s/2 and +s/2 on the left, +s/2 and -s/2 on the right).  As in
// Chrono, every wheel's mass and inertia go to the spindle at its centre.
#pragma once

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/wheel_ports.h"

#include <memory>
#include <string>
#include <vector>

namespace motive::plugins::vehicle_common {

struct AxleWheel {
  std::shared_ptr<Subsystem> wheel;
  Side side = Side::Left;
  double offset = 0;   // m along the spindle's y axis
  std::string label;   // "L", "R" or "LI", "RI", "LO", "RO"
  std::string file;    // as the vehicle file names it
};

struct AxleWheels {
  std::vector<AxleWheel> wheels;          // in Chrono's order
  std::shared_ptr<Subsystem> brake[2];    // left, right (optional)
};

// Reads the axle object's wheel and brake keys and creates the children
// (appending them to `order`).  Throws ConfigError naming the key when dual
// wheel files are missing or the separation is not > 0.
AxleWheels read_axle_wheels(const ConfigValue& axle, SubsystemFactory& make, std::vector<Subsystem*>& order);

// Appends " [axle i left]"-style suffixes to the children's names.
void name_axle_wheels(AxleWheels& w, int axle_index);

// Builds each wheel and brake on the suspension's spindle of its side
// (attach_to = spindle, reaction_body = upright, X_VR = the axle's frame),
// then requires each spindle's inertia with its wheels positive definite.
// `X_WV`: the vehicle frame; `suspension_file`: for messages.
void build_axle_wheels(AxleWheels& w, const SuspensionSubsystem& suspension, System& system,
                       const Eigen::Isometry3d& X_WV, const Eigen::Isometry3d& X_VR, BodyId chassis,
                       const std::string& suspension_file);

// The wheel ports of an axle (WheelMount), spindles as
// built (-1 before).
void append_wheel_mounts(const AxleWheels& w, const SuspensionSubsystem& suspension, int axle_index,
                         std::vector<WheelMount>& out);

}  // namespace motive::plugins::vehicle_common
