// JSON config text (registry/json_reader.cpp): parse_json on the bytes,
// with the reader's default limits; the tree is then walked by describe()
// and to_json(), as error messages do.
#include "fuzz_targets.h"

#include "fuzz_input.h"
#include "motive/registry/config_reader.h"

namespace motive::fuzz {

std::string load_json(const std::uint8_t* data, std::size_t size) {
  Diagnostics d;
  const auto root = parse_json(as_text(data, size), "fuzz.json", d);
  if (root) {
    (void)root->describe();
    (void)root->to_json(200);
  }
  return root ? std::string() : d.to_string();
}

}  // namespace motive::fuzz

MOTIVE_FUZZ_ENTRY(load_json)
