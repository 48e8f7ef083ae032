#include "motive/registry/config_tree.h"

#include "motive/registry/config_reader.h"

#include <algorithm>
#include <functional>
#include <map>

namespace fs = std::filesystem;

namespace motive {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string join_chain(const std::vector<std::string>& chain, const std::string& last = {}) {
  std::string s;
  for (const std::string& c : chain) s += (s.empty() ? "" : " -> ") + c;
  if (!last.empty()) s += (s.empty() ? "" : " -> ") + last;
  return s;
}

fs::path canonical_or_self(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p : c;
}

}  // namespace

bool is_file_reference_key(const std::string& key) {
  return key == "Input File" || key == "Input_File" || ends_with(key, " Input File") ||
         ends_with(key, " Input_File") || ends_with(key, "_Input_File");
}

struct ConfigTree::Loader {
  ConfigTree& tree;
  const DataPath& data;
  Diagnostics& diagnostics;
  bool follow;
  std::map<fs::path, const ConfigFile*> loaded;  // canonical path -> file (nullptr: unreadable)
  std::vector<fs::path> stack;                   // canonical paths being loaded
  std::vector<std::string> chain;                // their display names

  const std::vector<ConfigTree::Override>* overrides = nullptr;  // of the top file

  // Loads one file found at `path`, then what it refers to.
  void load(const fs::path& path, const ConfigValue* reference, const ConfigValue* reference_name) {
    const fs::path key = canonical_or_self(path);
    if (auto it = loaded.find(key); it != loaded.end()) {
      if (it->second) add_node(*it->second, reference, reference_name, false);
      return;
    }
    auto file = std::make_unique<ConfigFile>();
    file->path = path;
    file->display = data.display_name(path);
    auto root = read_config_file(path, file->display, diagnostics);
    if (!root) {
      loaded[key] = nullptr;
      return;
    }
    file->root = std::move(*root);
    if (overrides && tree.files_.empty()) apply_overrides(file->root);
    const ConfigFile* f = file.get();
    tree.files_.push_back(std::move(file));
    loaded[key] = f;
    add_node(*f, reference, reference_name, true);
    if (!follow) return;
    stack.push_back(key);
    chain.push_back(f->display);
    walk(f->root, path.parent_path());
    stack.pop_back();
    chain.pop_back();
  }

  void apply_overrides(ConfigValue& root) {
    if (!root.is_object()) {
      diagnostics.error(root.where, "--set needs a top file that is an object (a scenario)");
      return;
    }
    for (const ConfigTree::Override& o : *overrides) {
      const std::string option = "--set \"" + o.key + "=" + o.value + "\"";
      auto value = parse_yaml(o.value, option, diagnostics);
      if (!value) continue;
      // its locations: the option, and the key's pointer in the top file
      const std::string prefix = "/" + json_pointer_token(o.key);
      std::function<void(ConfigValue&)> relocate = [&](ConfigValue& v) {
        std::string pointer = prefix;
        pointer += v.where.pointer();
        v.where.set_pointer(std::move(pointer));
        if (!v.elements().empty())
          for (ConfigValue& e : v.mutable_elements()) relocate(e);
        if (!v.members().empty())
          for (auto& m : v.mutable_members()) relocate(m.second);
      };
      relocate(*value);
      auto& members = root.mutable_members();
      auto it = std::find_if(members.begin(), members.end(),
                             [&](const ConfigValue::Member& m) { return m.first == o.key; });
      if (it != members.end()) it->second = std::move(*value);
      else members.emplace_back(o.key, std::move(*value));
    }
  }

  void add_node(const ConfigFile& f, const ConfigValue* reference, const ConfigValue* reference_name,
                bool first_use) {
    const ConfigValue* type = f.root.find("Type");
    const ConfigValue* tmpl = f.root.find("Template");
    if (!type || !type->is_string() || (tmpl && !tmpl->is_string())) return;
    ConfigNode n;
    n.file = &f;
    if (tmpl) {
      n.type = type->string();
      n.template_name = tmpl->string();
    } else {
      // Chrono's co-simulation files name their model by "Type" alone
      // ("Type": "SCM"): a template of that name in any category (the
      // registry's find() with an empty type)
      n.template_name = type->string();
    }
    n.name = read_string(f.root, "Name", "");
    n.chain = chain;
    n.chain.push_back(f.display);
    n.reference = reference;
    n.reference_name = reference_name;
    n.first_use = first_use;
    tree.nodes_.push_back(std::move(n));
  }

  void walk(const ConfigValue& v, const fs::path& dir) {
    if (v.is_array()) {
      for (const ConfigValue& e : v.elements()) walk(e, dir);
      return;
    }
    if (!v.is_object()) return;
    for (const auto& [key, child] : v.members()) {
      // a list of files ("Axle Tire Input Files": one per axle)
      if (ends_with(key, " Input Files") && child.is_array()) {
        for (const ConfigValue& e : child.elements()) {
          if (e.is_string()) follow_reference(v, e, dir);
          else diagnostics.error(e.where, "expected a file name (a string), got " + e.describe());
        }
        continue;
      }
      if (!is_file_reference_key(key)) {
        walk(child, dir);
        continue;
      }
      if (!child.is_string()) {
        diagnostics.error(child.where, "expected a file name (a string), got " + child.describe());
        continue;
      }
      follow_reference(v, child, dir);
    }
  }

  void follow_reference(const ConfigValue& referrer, const ConfigValue& name, const fs::path& dir) {
    std::vector<fs::path> searched;
    const auto found = data.resolve(name.string(), dir, &searched);
    if (!found) {
      std::string folders;
      for (const fs::path& s : searched) folders += (folders.empty() ? "" : ", ") + s.generic_string();
      diagnostics.error(name.where, "cannot find \"" + name.string() + "\" (searched " + folders +
                                        "); referred to by " + join_chain(chain));
      return;
    }
    const fs::path key = canonical_or_self(*found);
    if (std::find(stack.begin(), stack.end(), key) != stack.end()) {
      diagnostics.error(name.where, "cyclic Input File reference: " +
                                        join_chain(chain, data.display_name(*found)));
      return;
    }
    load(*found, &referrer, &name);
  }
};

ConfigTree ConfigTree::load(const std::string& name, const DataPath& data, Diagnostics& diagnostics,
                            const std::vector<Override>& overrides) {
  return load_with(name, data, diagnostics, true, overrides.empty() ? nullptr : &overrides);
}

ConfigTree ConfigTree::load(const std::string& name, const DataPath& data, Diagnostics& diagnostics,
                            bool follow_references) {
  return load_with(name, data, diagnostics, follow_references, nullptr);
}

ConfigTree ConfigTree::load_with(const std::string& name, const DataPath& data, Diagnostics& diagnostics,
                                 bool follow_references, const std::vector<Override>* overrides) {
  ConfigTree tree;
  Loader loader{tree, data, diagnostics, follow_references, {}, {}, {}};
  loader.overrides = overrides;
  std::vector<fs::path> searched;
  const auto found = data.resolve(name, {}, &searched);
  if (!found) {
    std::string folders;
    for (const fs::path& s : searched) folders += (folders.empty() ? "" : ", ") + s.generic_string();
    diagnostics.error({std::make_shared<const std::string>(name), 0, 0, ""},
                      "cannot find the file (searched " + folders + ")");
    return tree;
  }
  loader.load(*found, nullptr, nullptr);
  return tree;
}

void require_something_to_build(const ConfigTree& tree, Diagnostics& diagnostics) {
  if (tree.nodes().empty() && !tree.files().empty())
    diagnostics.error({std::make_shared<const std::string>(tree.files()[0]->display), 0, 0, ""},
                      "no node names a \"Type\" and a \"Template\"; nothing to build");
}

}  // namespace motive
