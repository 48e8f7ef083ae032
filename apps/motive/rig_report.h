// `motive suspension-rig --report FILE`: the standard kinematics and
// compliance (K&C) plots of the rig's channels as one self-contained HTML
// page (the plots of report_html.h).
#pragma once

#include "channel_table.h"

#include <string>
#include <vector>

namespace motive::cli::rig {

// `summary`: (label, value) lines printed above the plots.
bool write_rig_report(const std::string& file, const std::string& title, const ChannelTable& table,
                      const std::vector<int>& axles, const std::vector<std::pair<std::string, std::string>>& summary,
                      const std::string& outcome);

}  // namespace motive::cli::rig
