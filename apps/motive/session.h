// What `motive run` and `motive tire-rig` start with: the data path from
// --data-root, the config tree of the one positional file, and the registry
// over the standard plugin folders, --plugin-dir and the file's own plugin
// folders, discovered (discovery warnings printed).
#pragma once

#include "cli.h"

#include "motive/registry/plugin_registry.h"

#include <memory>

namespace motive::cli {

struct Session {
  DataPath data;
  ConfigTree tree;
  std::unique_ptr<PluginRegistry> registry;
  Diagnostics diagnostics;  // the tree's and later problems

  const ConfigValue& root() const { return tree.files()[0]->root; }
};

// The node a key of the tree's root file names (its "... Input File"), or
// nullptr when the key is absent.
const ConfigNode* node_named_by(const ConfigTree& tree, const char* key);

// `node` instantiated with its data files resolved along `data`.
SubsystemPtr instantiate_node(PluginRegistry& registry, const ConfigTree& tree, const DataPath& data,
                              const ConfigNode& node, Diagnostics& d);

// A rig's subject (a vehicle, a track assembly: `node`, from the rig's
// config) instantiated, the session's warnings printed; nullptr, with the
// errors and their count printed, when the config read so far or the
// instantiation failed (the command then exits kInvalid).
SubsystemPtr instantiate_subject(Session& s, const ConfigNode* node, const Args& args);

// nullptr with `status` set (and the messages printed) when the command line
// or the tree is bad; `what` names the positional argument ("SCENARIO").
std::unique_ptr<Session> open_session(const Args& args, const char* command, const char* what, int& status);

}  // namespace motive::cli
