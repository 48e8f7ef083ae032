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

// The scene's description as members of a JSON object (no braces):
// "bodies" (each with its shapes), "ground", "terrain" and "path", as the
// replay page and the live page (live_run.h) read them.
void scene_description_json(std::ostream& out, const Scene& scene);

// A JSON string, escaped so that it cannot close a <script> element.
void json_string(std::ostream& out, const std::string& s);

// The standard base64 encoding (RFC 4648, section 4) of n bytes.
std::string base64(const void* data, std::size_t n);

}  // namespace motive::cli
