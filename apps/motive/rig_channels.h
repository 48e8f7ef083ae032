// The suspension rig's output: one row per sampled point and tested axle,
// with the wheels' K&C channels (docs/cli.md lists them with their signs),
// derived from the samples of a whole sweep (rates and axes by central
// differences between neighbouring points).
#pragma once

#include "rig_assembly.h"

#include <string>
#include <vector>

namespace motive::cli::rig {

enum SweepKind { kDesign = 0, kParallel, kRoll, kSteering, kLateral, kLongitudinal, kAligning };
inline constexpr const char* kSweepNames[] = {"design",       "parallel_travel",    "roll_travel",    "steering",
                                              "lateral_force", "longitudinal_force", "aligning_moment"};

// One sampled point of a sweep.
struct Point {
  SweepKind sweep = kDesign;
  int index = 0;       // within the sweep
  double input = 0;    // travel m, steering input, force N or moment N m
  Rig::Targets targets;
  std::vector<std::array<WheelSample, 2>> wheels;  // tested axles, (left, right)
  // steering sweep: the wheels after a small extra steering input and,
  // separately, a small extra travel (for the steering axis)
  std::vector<std::array<WheelSample, 2>> steered, raised;
};

// The CSV's column names, in order.
std::vector<std::string> channel_names();

// The rows of one sweep's points (all of the same sweep, in order), one per
// tested axle and point.  `config.axles[k]` names tested axle k.
std::vector<std::vector<double>> channel_rows(const std::vector<Point>& sweep, const Rig& rig,
                                              const RigConfig& config);

}  // namespace motive::cli::rig
