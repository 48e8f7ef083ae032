// A vehicle (or any config) as a hierarchy of files.
//
// Each file holds a node with "Name", "Type" and "Template" and the
// template's parameters, and refers to further files with keys named
// "Input File" or "Input_File", or ending in " Input File" (Chrono's
// "Suspension Input File", "Left Wheel Input File").  JSON and YAML files may
// refer to each other.  Every file is read once however often it is referred
// to; every reference is one instance to build.
#pragma once

#include "motive/plugin_api/config.h"
#include "motive/registry/data_path.h"
#include "motive/registry/diagnostics.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace motive {

struct ConfigFile {
  std::filesystem::path path;  // as found
  std::string display;         // for messages: relative to the data folder it was found in
  ConfigValue root;
};

// One use of a file whose root names a (Type, Template).
struct ConfigNode {
  const ConfigFile* file = nullptr;
  std::string type, template_name, name;
  std::vector<std::string> chain;         // display names, from the top file to this one
  const ConfigValue* reference = nullptr; // the referring object (Location, Orientation...), or null
  const ConfigValue* reference_name = nullptr;  // the "... Input File" string naming this use, or null
  bool first_use = true;                  // the first reference to this file

  const ConfigValue& value() const { return file->root; }
  // "Suspension DoubleWishbone"; the template alone for a file named by "Type" only
  std::string label() const { return type.empty() ? template_name : type + " " + template_name; }
};

// Whether a key refers to another config file.
bool is_file_reference_key(const std::string& key);

class ConfigTree;
// An error naming the top file when no file of the tree names a template
// (no "Type"): nothing would be built (`validate` and `run` exit 1).
void require_something_to_build(const ConfigTree& tree, Diagnostics& diagnostics);

class ConfigTree {
 public:
  // Reads `name` (resolved through `data`) and, when follow_references, every
  // file it refers to.  Errors (syntax, missing files, cycles) go to
  // `diagnostics`; what could be read is kept.
  static ConfigTree load(const std::string& name, const DataPath& data, Diagnostics& diagnostics,
                         bool follow_references = true);
  // The same, with top-level keys of the top file replaced (or added) before
  // anything it refers to is read: `motive run --set "KEY=VALUE"`.  Each
  // value is YAML ("12", "[0, 0, 0.5]", "uaz/vehicle/UAZBUS_Vehicle.json");
  // its messages name the option.
  struct Override {
    std::string key;
    std::string value;
  };
  static ConfigTree load(const std::string& name, const DataPath& data, Diagnostics& diagnostics,
                         const std::vector<Override>& overrides);

  const std::vector<std::unique_ptr<ConfigFile>>& files() const { return files_; }
  const std::vector<ConfigNode>& nodes() const { return nodes_; }

 private:
  struct Loader;
  static ConfigTree load_with(const std::string& name, const DataPath& data, Diagnostics& diagnostics,
                              bool follow_references, const std::vector<Override>* overrides);
  std::vector<std::unique_ptr<ConfigFile>> files_;
  std::vector<ConfigNode> nodes_;
};

}  // namespace motive
