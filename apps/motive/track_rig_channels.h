// The track rig's output: one row per sampled point (settled, each post in
// turn, all posts together), with the posts', road wheels', arms' and
// springs' channels per station and the track's (docs/cli.md lists them
// with their signs).
#pragma once

#include "track_rig_assembly.h"

#include <string>
#include <vector>

namespace motive::cli::track_rig {

enum SweepKind { kSettled = 0, kSinglePost, kParallel };
inline constexpr const char* kSweepNames[] = {"settled", "single_post", "parallel_travel"};

struct Point {
  SweepKind sweep = kSettled;
  int post = -1;        // the moving post of a single-post sweep, else -1
  int index = 0;        // within its sweep
  double input = 0;     // m, the moving posts' displacement
  RigSample sample;
};

// The CSV's column names, in order, for `stations` road-wheel stations.
std::vector<std::string> channel_names(int stations);
std::vector<double> channel_row(const Point& p);

}  // namespace motive::cli::track_rig
