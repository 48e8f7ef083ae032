// SceneOutput (scene_output.h).
#include "scene_output.h"

#include "povray_writer.h"
#include "replay_assets.h"

#include <iostream>

namespace motive::cli {

SceneOutput::SceneOutput(std::string replay_path, std::string povray_dir)
    : replay_path_(std::move(replay_path)), povray_dir_(std::move(povray_dir)) {}

bool SceneOutput::open(const RunAssembly& a, const std::vector<Vec3>& path_W, std::string& error) {
  if (!active()) return true;
  if (!replay_path_.empty()) {
    if (replay_assets().three_js.empty()) {
      error = "this motive was built without npm: the replay page's scripts (three.js, uPlot) are missing";
      return false;
    }
    replay_.open(replay_path_, std::ios::binary | std::ios::trunc);
    if (!replay_) {
      error = "cannot write the replay '" + replay_path_ + "'";
      return false;
    }
  }
  if (!povray_dir_.empty()) {
    const std::string why = prepare_povray_dir(povray_dir_);
    if (!why.empty()) {
      error = "--povray: " + why;
      return false;
    }
  }
  scene_ = extract_scene(a, path_W);
  for (const std::string& w : scene_.warnings) std::cerr << "warning: " << w << "\n";
  recorder_ = std::make_unique<SceneRecorder>(scene_);
  return true;
}

bool SceneOutput::finish(const ChannelTable& channels, const ReplayInfo& info, std::string& error) {
  if (!recorder_) return true;
  bool ok = true;
  if (!replay_path_.empty() && !write_replay_html(replay_, scene_, recorder_->recording(), channels, info)) {
    error = "cannot write the replay '" + replay_path_ + "'";
    ok = false;
  }
  if (!povray_dir_.empty()) {
    const std::string why = write_povray(povray_dir_, scene_, recorder_->recording());
    if (!why.empty()) {
      error = "--povray: " + why;
      ok = false;
    }
  }
  return ok;
}

}  // namespace motive::cli
