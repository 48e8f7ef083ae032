// The `motive` command line: one function per command, sharing argument
// parsing and exit codes (docs/cli.md).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace motive::cli {

enum ExitCode : int {
  kOk = 0,
  kInvalid = 1,   // a config is invalid, or a template is unknown
  kUsage = 2,     // bad command line
  kPlugins = 3,   // a plugin library was refused
  kIo = 4,        // a file could not be written
  kSimulation = 5 // a run failed (diverged, left the terrain)
};

// Arguments after the command name.
struct Args {
  std::vector<std::string> positional;
  std::vector<std::string> data_roots;   // --data-root DIR (repeatable)
  std::vector<std::string> plugin_dirs;  // --plugin-dir DIR (repeatable)
  std::string category;                  // --category CAT
  std::string dir;                       // --dir DIR
  std::string output;                    // --output FILE
  std::string report;                    // --report FILE (motive run: HTML page)
  std::string csv;                       // --csv FILE (motive run: a CSV next to an HDF5 --output)
  std::string command_line;              // the whole command, for the HDF5 file's metadata
  std::string replay;                    // --replay FILE (motive run: 3-D replay page)
  std::string povray;                    // --povray DIR (motive run: POV-Ray scenes)
  bool profile = false;                  // --profile (motive run: where the time goes)
  bool state_hash = false;               // --state-hash (motive run: a hash of the whole trajectory)
  int threads = 0;                       // --threads N (motive run), 0: not given
  double checkpoint_at = -1;             // --checkpoint-at T FILE (motive run), s; < 0: not given
  std::string checkpoint_file;           //   its FILE
  std::string restart;                   // --restart FILE (motive run)
  bool strict = false;                   // --strict
  bool trust_config_plugins = false;     // --trust-config-plugins
  std::vector<std::pair<std::string, std::string>> sets;  // --set KEY=VALUE (repeatable)
  bool help = false;                     // --help / -h
  int live_port = -1;                    // --live [PORT] (motive run: the live view), -1: not given
  std::string listen;                    // --listen ADDR (motive run --live), empty: 127.0.0.1
};

// The live view's port when --live names none.
inline constexpr int kDefaultLivePort = 8765;

// Parses options; on an unknown option prints to stderr and returns false.
bool parse_args(const std::vector<std::string>& argv, const std::string& command, Args& out);

int run_plugins(const Args& args);
int run_describe(const Args& args);
int run_validate(const Args& args);
int run_new_plugin(const Args& args);
int run_run(const Args& args);
int run_tire_rig(const Args& args);
int run_suspension_rig(const Args& args);

extern const char* const kPluginsHelp;
extern const char* const kDescribeHelp;
extern const char* const kValidateHelp;
extern const char* const kNewPluginHelp;
extern const char* const kRunHelp;
extern const char* const kTireRigHelp;
extern const char* const kSuspensionRigHelp;

}  // namespace motive::cli
