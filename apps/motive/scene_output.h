// The hooks `motive run` calls for --replay FILE.html and --povray DIR: open
// the outputs before the run (a path that cannot be written fails then,
// exit code 4, before any simulation), record a frame with each output row,
// write the files at the end.
#pragma once

#include "channel_table.h"
#include "replay_html.h"
#include "scene_recorder.h"

#include <fstream>
#include <memory>
#include <string>

namespace motive::cli {

class SceneOutput {
 public:
  // Nothing is recorded when both paths are empty.
  SceneOutput(std::string replay_path, std::string povray_dir);
  bool active() const { return !replay_path_.empty() || !povray_dir_.empty(); }
  // Checks the paths and extracts the scene; false with `error` set when a
  // path cannot be written (or the page's scripts are missing).
  bool open(const RunAssembly& a, const std::vector<Vec3>& path_W, std::string& error);
  void add_frame(const RunAssembly& a) {
    if (recorder_) recorder_->add_frame(a);
  }
  // Writes the files; false with `error` set when one cannot be written.
  bool finish(const ChannelTable& channels, const ReplayInfo& info, std::string& error);

 private:
  std::string replay_path_, povray_dir_;
  std::ofstream replay_;
  Scene scene_;
  std::unique_ptr<SceneRecorder> recorder_;
};

}  // namespace motive::cli
