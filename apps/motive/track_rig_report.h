// `motive track-rig --report FILE`: the rig's sweeps as one self-contained
// HTML page (the plots of report_html.h).
#pragma once

#include "channel_table.h"

#include <string>
#include <utility>
#include <vector>

namespace motive::cli::track_rig {

// `summary`: (label, value) lines printed above the plots.
bool write_track_rig_report(const std::string& file, const std::string& title, const ChannelTable& table,
                            int stations, const std::vector<std::pair<std::string, std::string>>& summary,
                            const std::string& outcome);

}  // namespace motive::cli::track_rig
