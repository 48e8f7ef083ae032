// YAML config text (registry/yaml_reader.cpp): parse_yaml on the bytes, with
// the reader's default limits (nesting, alias expansion, array points).
#include "fuzz_targets.h"

#include "fuzz_input.h"
#include "motive/registry/config_reader.h"

namespace motive::fuzz {

std::string load_yaml(const std::uint8_t* data, std::size_t size) {
  Diagnostics d;
  const auto root = parse_yaml(as_text(data, size), "fuzz.yaml", d);
  if (root) {
    (void)root->describe();
    (void)root->to_json(200);
  }
  return root ? std::string() : d.to_string();
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_yaml)
