// Records what the replay and POV-Ray writers show over a run: the scene
// bodies' poses, the tires' contact forces and the terrain's changes, one
// frame per output row (the CSV's rows), compactly in float32.
#pragma once

#include "scene.h"

#include <cstdint>
#include <vector>

namespace motive::cli {

// A terrain change: the grid nodes (indices into HeightGrid::heights) whose
// height moved by more than the threshold since they were last written.
struct TerrainChange {
  int frame = 0;
  std::vector<std::uint32_t> nodes;
  std::vector<float> heights;
};

struct SceneRecording {
  std::vector<float> times;   // s, one per frame
  // per frame, per scene body: p_W (x y z, m) and q_WB (x y z w)
  std::vector<float> poses;
  // per frame, per tire: contact point (m) and force on the wheel (N), world axes
  std::vector<float> forces;
  int num_tires = 0;
  std::vector<TerrainChange> terrain;
};

// Options of the terrain's re-sampling: every `terrain_every` frames, the
// grid nodes within `terrain_radius` (m) of the chassis (where a wheel or a
// track can have moved the soil), written when they moved by more than
// `terrain_threshold` (m).  Every 10th row (5 Hz at the usual 50 Hz) keeps
// the re-sampling to some 3 % of the DLC's wall time on a rigid terrain
// (bench/replay_rtf.sh), and a vehicle on soil (a few m/s) moves less than
// the radius between two samples.
struct RecorderOptions {
  int terrain_every = 10;
  double terrain_radius = 6;
  double terrain_threshold = 1e-3;
};

// Samples the terrain's height() at the nodes of `grid` within `radius` (m,
// in x and y) of the chassis, where a wheel or a track can have moved a
// soil since the last sampling, into `heights` (one per grid node): a node
// whose finite new height differs from the stored one by more than
// `threshold` (m) is stored and, with `changed`, listed.  True when one was.
// Nothing when the chassis's position is not finite (a failed run's last
// state).  The replay's recorder and the live view both sample this way.
bool resample_terrain_near(const RunAssembly& a, const HeightGrid& grid, double radius, double threshold,
                           std::vector<float>& heights, std::vector<std::uint32_t>* changed = nullptr);

class SceneRecorder {
 public:
  SceneRecorder(const Scene& scene, const RecorderOptions& options = {});
  // One frame of the run's present state.
  void add_frame(const RunAssembly& a);
  const SceneRecording& recording() const { return rec_; }

 private:
  const Scene& scene_;
  RecorderOptions options_;
  SceneRecording rec_;
  std::vector<float> current_;  // the heights as last written
  int frame_ = 0;
};

}  // namespace motive::cli
