// motive: inspect plugins, describe templates, validate configs, start a
// new plugin.  See docs/cli.md.
#include "cli.h"
#include "track_rig_command.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace motive::cli {

namespace {

constexpr const char* kHelp = R"(usage: motive <command> [options]

Commands:
  plugins               list the plugins found, with their files and templates
  describe TEMPLATE     print a template's parameters
  validate FILE         read and check a vehicle tree or one subsystem file
  new-plugin NAME       write a new out-of-tree plugin project
  run SCENARIO          run a scenario and write its channels as CSV
  tire-rig CONFIG       sweep a tire on a test rig: force curves as CSV and HTML
  suspension-rig CONFIG put a vehicle's axles on a K&C rig: kinematics and compliance as CSV and HTML
  track-rig CONFIG      put a track assembly on posts: wheel travel, arms, springs, tension as CSV and HTML

Run 'motive <command> --help' for a command's options.

Exit codes: 0 success, 1 invalid config or unknown template, 2 bad command
line, 3 a plugin library was refused, 4 a file could not be written, 5 a
simulation failed.
)";

}  // namespace

bool parse_args(const std::vector<std::string>& argv, const std::string& command, Args& out) {
  auto value = [&](std::size_t& i, std::string& into) {
    if (i + 1 >= argv.size()) {
      std::cerr << "motive " << command << ": " << argv[i] << " needs a value\n";
      return false;
    }
    into = argv[++i];
    return true;
  };
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    std::string v;
    if (a == "--help" || a == "-h") {
      out.help = true;
    } else if (a == "--strict") {
      out.strict = true;
    } else if (a == "--trust-config-plugins") {
      out.trust_config_plugins = true;
    } else if (a == "--set") {
      if (!value(i, v)) return false;
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::cerr << "motive " << command << ": --set needs KEY=VALUE, got '" << v << "'\n";
        return false;
      }
      out.sets.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--data-root") {
      if (!value(i, v)) return false;
      out.data_roots.push_back(v);
    } else if (a == "--plugin-dir") {
      if (!value(i, v)) return false;
      out.plugin_dirs.push_back(v);
    } else if (a == "--category") {
      if (!value(i, out.category)) return false;
    } else if (a == "--dir") {
      if (!value(i, out.dir)) return false;
    } else if (a == "--output") {
      if (!value(i, out.output)) return false;
    } else if (a == "--csv") {
      if (!value(i, out.csv)) return false;
    } else if (a == "--report") {
      if (!value(i, out.report)) return false;
    } else if (a == "--replay") {
      if (!value(i, out.replay)) return false;
    } else if (a == "--povray") {
      if (!value(i, out.povray)) return false;
    } else if (a == "--profile") {
      out.profile = true;
    } else if (a == "--state-hash") {
      out.state_hash = true;
    } else if (a == "--threads") {
      if (!value(i, v)) return false;
      char* end = nullptr;
      const long t = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || t < 1 || t > 256) {
        std::cerr << "motive " << command << ": --threads needs a whole number from 1 to 256, got '" << v << "'\n";
        return false;
      }
      out.threads = static_cast<int>(t);
    } else if (a == "--checkpoint-at") {
      // T FILE: the time, s, then the file
      if (!value(i, v) || !value(i, out.checkpoint_file)) return false;
      char* end = nullptr;
      out.checkpoint_at = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !(out.checkpoint_at >= 0)) {
        std::cerr << "motive " << command << ": --checkpoint-at needs a time >= 0 s and a file, got '" << v << "'\n";
        return false;
      }
    } else if (a == "--restart") {
      if (!value(i, out.restart)) return false;
    } else if (a == "--live") {
      // --live [PORT]: the port is optional, a number when given (0: any free one)
      out.live_port = kDefaultLivePort;
      if (i + 1 < argv.size() && !argv[i + 1].empty() &&
          argv[i + 1].find_first_not_of("0123456789") == std::string::npos) {
        const std::string& port = argv[++i];
        if (port.size() > 5 || std::stol(port) > 65535) {
          std::cerr << "motive " << command << ": --live needs a port from 0 to 65535, got " << port << "\n";
          return false;
        }
        out.live_port = static_cast<int>(std::stol(port));
      }
    } else if (a == "--listen") {
      if (!value(i, out.listen)) return false;
    } else if (a.size() > 1 && a[0] == '-') {
      std::cerr << "motive " << command << ": unknown option " << a << " (see motive " << command << " --help)\n";
      return false;
    } else {
      out.positional.push_back(a);
    }
  }
  // Chrono's vehicle data (its repository's data/vehicle folder), the
  // variable the tests read too (tests/support/chrono_data.h): after the
  // --data-root folders
  if (const char* chrono = std::getenv("MOTIVE_CHRONO_DATA"); chrono && *chrono) out.data_roots.emplace_back(chrono);
  return true;
}

}  // namespace motive::cli

int main(int argc, char** argv) {
  using namespace motive::cli;
  if (argc < 2) {
    std::cerr << kHelp;
    return kUsage;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kHelp;
    return kOk;
  }
  struct Command {
    const char* name;
    int (*run)(const Args&);
    const char* help;
  };
  const Command commands[] = {{"plugins", run_plugins, kPluginsHelp},
                              {"describe", run_describe, kDescribeHelp},
                              {"validate", run_validate, kValidateHelp},
                              {"new-plugin", run_new_plugin, kNewPluginHelp},
                              {"run", run_run, kRunHelp},
                              {"tire-rig", run_tire_rig, kTireRigHelp},
                              {"suspension-rig", run_suspension_rig, kSuspensionRigHelp},
                              {"track-rig", run_track_rig, kTrackRigHelp}};
  for (const Command& c : commands) {
    if (command != c.name) continue;
    Args args;
    if (!parse_args({argv + 2, argv + argc}, command, args)) return kUsage;
    for (int i = 0; i < argc; ++i) args.command_line += (i ? " " : "") + std::string(argv[i]);
    if (args.help) {
      std::cout << c.help;
      return kOk;
    }
    try {
      return c.run(args);
    } catch (const std::exception& e) {
      std::cerr << "motive " << command << ": " << e.what() << "\n";
      return kInvalid;
    }
  }
  std::cerr << "motive: unknown command '" << command << "'\n\n" << kHelp;
  return kUsage;
}
