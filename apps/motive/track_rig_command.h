// `motive track-rig`: the command's entry and help (cmd_track_rig.cpp),
// kept out of cli.h so that adding it rebuilds only main.cpp.
#pragma once

#include "cli.h"

namespace motive::cli {

int run_track_rig(const Args& args);
extern const char* const kTrackRigHelp;

}  // namespace motive::cli
