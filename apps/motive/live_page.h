// The live view's page and its scene message (`motive run --live`): the
// page carries the scripts (three.js, uPlot, web/scene.js shared with the
// replay, web/live.js) and no data; on connecting it receives the scene
// description (replay_html.h's members, plus the channel names, the title
// and the duration) as its first WebSocket message.
#pragma once

#include "scene.h"

#include <string>
#include <vector>

namespace motive::cli {

std::string live_page_html(const std::string& title);

std::string live_scene_message(const Scene& scene, const std::vector<std::string>& channels,
                               const std::string& title, double duration);

}  // namespace motive::cli
