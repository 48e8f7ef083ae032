// The JavaScript and CSS the replay page embeds: three.js and uPlot as npm
// installed them at build time (apps/motive/web/package.json and its lock
// file pin the versions) and Motive's own viewers (web/scene.js, replay.js, .css; web/live.js, .css).
// They are compiled into the executable (.incbin, replay_assets.cpp) so a
// replay needs no file of the build or install tree at run time and the
// page needs nothing beyond itself.
#pragma once

#include <string_view>

namespace motive::cli {

struct ReplayAssets {
  std::string_view three_js;    // three.module.min.js (an ES module)
  std::string_view uplot_js;    // uPlot.iife.min.js (defines uPlot)
  std::string_view uplot_css;   // uPlot.min.css
  std::string_view viewer_js;   // web/replay.js
  std::string_view viewer_css;  // web/replay.css
  std::string_view scene_js;    // web/scene.js (the 3-D scene, shared by both viewers)
  std::string_view live_js;     // web/live.js (the live view, motive run --live)
  std::string_view live_css;    // web/live.css
};

// The assets, or empty views when Motive was built without npm.
ReplayAssets replay_assets();

}  // namespace motive::cli
