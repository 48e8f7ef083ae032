// `motive run --replay FILE.html`: one self-contained page showing the run in
// 3-D (three.js) with its channel plots (uPlot) under it, opened from disk
// with no network.  The scene and its recording go into the page as JSON
// (the shapes) and base64 float32 arrays (poses, forces, channels, terrain
// changes).  docs/cli.md, "Replays".
#pragma once

#include "channel_table.h"
#include "scene_recorder.h"

#include <ostream>
#include <string>

namespace motive::cli {

struct ReplayInfo {
  std::string title;     // the scenario's name
  std::string scenario;  // its file
  std::string outcome;   // "completed" or why it stopped
};

// Writes the page; returns false when the stream fails.
bool write_replay_html(std::ostream& out, const Scene& scene, const SceneRecording& rec,
                       const ChannelTable& channels, const ReplayInfo& info);

// The standard base64 encoding (RFC 4648, section 4) of n bytes.
std::string base64(const void* data, std::size_t n);

}  // namespace motive::cli
