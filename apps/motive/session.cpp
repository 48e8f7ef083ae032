#include "session.h"

#include <iostream>

namespace motive::cli {

const ConfigNode* node_named_by(const ConfigTree& tree, const char* key) {
  const ConfigValue* name = tree.files().empty() ? nullptr : tree.files()[0]->root.find(key);
  if (!name) return nullptr;
  for (const ConfigNode& n : tree.nodes())
    if (n.reference_name == name) return &n;
  return nullptr;
}

SubsystemPtr instantiate_node(PluginRegistry& registry, const ConfigTree& tree, const DataPath& data,
                              const ConfigNode& node, Diagnostics& d) {
  ValidationOptions options;
  options.data = &data;
  return registry.instantiate(node, options, data, d, &tree);
}

SubsystemPtr instantiate_subject(Session& s, const ConfigNode* node, const Args& args) {
  Diagnostics& d = s.diagnostics;
  SubsystemPtr subject;
  if (!d.has_errors() && node) subject = instantiate_node(*s.registry, s.tree, s.data, *node, d);
  if (d.has_errors() || !subject) {
    std::cerr << d.to_string() << args.positional[0] << ": " << d.num_errors() << " error(s)\n";
    return nullptr;
  }
  std::cerr << d.to_string();  // warnings
  return subject;
}

std::unique_ptr<Session> open_session(const Args& args, const char* command, const char* what, int& status) {
  if (args.positional.size() != 1) {
    std::cerr << "motive " << command << ": expected one " << what << " (see motive " << command << " --help)\n";
    status = kUsage;
    return nullptr;
  }
  std::vector<std::filesystem::path> roots(args.data_roots.begin(), args.data_roots.end());
  auto s = std::make_unique<Session>(Session{DataPath::standard(roots), {}, nullptr, {}});
  std::vector<ConfigTree::Override> overrides;
  for (const auto& [key, value] : args.sets) overrides.push_back({key, value});
  s->tree = ConfigTree::load(args.positional[0], s->data, s->diagnostics, overrides);
  if (!s->diagnostics.has_errors()) require_something_to_build(s->tree, s->diagnostics);
  if (s->tree.files().empty() || s->diagnostics.has_errors()) {
    std::cerr << s->diagnostics.to_string();
    status = kInvalid;
    return nullptr;
  }
  auto folders = PluginRegistry::default_folders();
  for (const std::string& p : args.plugin_dirs) folders.emplace_back(p);
  s->registry = std::make_unique<PluginRegistry>(folders);
  const PluginFolderTrust trust{s->registry->folders(), args.trust_config_plugins};
  for (const auto& f : scenario_plugin_folders(*s->tree.files()[0], trust, s->diagnostics)) s->registry->add_folder(f);
  if (s->diagnostics.has_errors()) {
    std::cerr << s->diagnostics.to_string();
    status = kInvalid;
    return nullptr;
  }
  Diagnostics discovery;
  s->registry->discover(discovery);
  std::cerr << discovery.to_string();
  status = kOk;
  return s;
}

}  // namespace motive::cli
