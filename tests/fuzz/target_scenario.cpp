// Scenario files as `motive run` and `validate` open them
// (registry/config_tree.cpp): the bytes are the top file (YAML), loaded with
// the files it refers to, found along a data path whose only folder is
// Motive's configs/ (so a reference may reach a real vehicle file).
#include "fuzz_targets.h"

#include "fuzz_input.h"
#include "motive/registry/config_tree.h"

namespace motive::fuzz {

std::string load_scenario(const std::uint8_t* data, std::size_t size) {
  static InputFile file("scenario", ".yaml");
  const std::string& path = file.write(data, size);
  DataPath folders;
  folders.set_configs_dir(MOTIVE_FUZZ_CONFIGS_DIR);
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(path, folders, d);
  require_something_to_build(tree, d);
  for (const ConfigNode& n : tree.nodes()) (void)n.label();
  return d.has_errors() ? d.to_string() : std::string();
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_scenario)
