#include "validate_listing.h"

#include "motive/registry/validate.h"

#include <algorithm>
#include <ostream>

namespace motive::cli {

namespace fs = std::filesystem;

namespace {

// Lower is better (validate_listing.h).
int rank(const std::string& type, const std::string& t) {
  if (type == "Tire") {
    static const char* order[] = {"TMeasyTire", "Pac02Tire", "FialaTire", "TMsimpleTire"};
    for (int i = 0; i < 4; ++i)
      if (t == order[i]) return i;
    return t.rfind("Rigid", 0) == 0 ? 6 : 5;
  }
  if (type == "Engine") return t == "EngineShafts" ? 0 : t == "EngineSimpleMap" ? 1 : 2;
  return t == "AutomaticTransmissionShafts" ? 0 : t == "AutomaticTransmissionSimpleMap" ? 1 : 2;
}

bool is_config(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".json" || e == ".yaml" || e == ".yml";
}

// The "Type" of a config file's root without reading what it refers to
// (empty when it has none or does not parse).
std::string type_of(const fs::path& file, ConfigTree& tree, const DataPath& data) {
  Diagnostics ignore;
  tree = ConfigTree::load(file.string(), data, ignore, false);
  if (tree.files().empty()) return {};
  const ConfigValue* t = tree.files()[0]->root.find("Type");
  return t && t->is_string() ? t->string() : std::string();
}

bool holds(const fs::path& folder, const std::string& type, const DataPath& data) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file() || !is_config(it->path())) continue;
    ConfigTree tree;
    if (type_of(it->path(), tree, data) == type) return true;
  }
  return false;
}

}  // namespace

FittingFiles fitting_files(const ConfigNode& vehicle, const DataPath& data, const PluginRegistry& registry,
                           bool wheeled) {
  FittingFiles out;
  // the data folder the vehicle was found in: its path less its display name
  const fs::path path = fs::absolute(vehicle.file->path).lexically_normal();
  const fs::path display(vehicle.file->display);
  fs::path root = path;
  for (auto it = display.begin(); it != display.end(); ++it) root = root.parent_path();
  if (display.is_absolute()) root = path.root_path();
  // per kind, the nearest folder holding one, from the vehicle's own up to
  // (not including) the data folder
  std::vector<std::string> types{"Engine", "Transmission"};
  if (wheeled) types.insert(types.begin(), "Tire");
  for (const std::string& type : types) {
    fs::path folder = path.parent_path();
    while (!holds(folder, type, data) && folder.parent_path() != root && folder != folder.parent_path())
      folder = folder.parent_path();
    const std::string shown = folder.lexically_relative(root).generic_string() + "/";
    if (std::find(out.folders.begin(), out.folders.end(), shown) == out.folders.end()) out.folders.push_back(shown);
    std::vector<fs::path> files;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file() && is_config(it->path())) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      ConfigTree tree;
      if (type_of(f, tree, data) != type || tree.nodes().empty()) continue;
      const ConfigNode& node = tree.nodes()[0];
      FittingFile ff{f.lexically_relative(root).generic_string(), node.template_name, {}};
      Diagnostics d;
      ValidationOptions options;
      options.data = &data;
      if (!registry.instantiate(node, options, data, d, &tree) || d.has_errors()) {
        // the first error, without its file (the listing names it)
        for (const Diagnostic& e : d.items())
          if (e.severity == Severity::Error) {
            ff.problem = e.message;
            break;
          }
        if (ff.problem.empty()) ff.problem = "does not build";
      }
      (type == "Tire" ? out.tires : type == "Engine" ? out.engines : out.transmissions).push_back(ff);
    }
  }
  for (auto* list : {&out.tires, &out.engines, &out.transmissions}) {
    const std::string type = list == &out.tires ? "Tire" : list == &out.engines ? "Engine" : "Transmission";
    std::stable_sort(list->begin(), list->end(), [&](const FittingFile& a, const FittingFile& b) {
      if (a.problem.empty() != b.problem.empty()) return a.problem.empty();
      return rank(type, a.template_name) < rank(type, b.template_name);
    });
  }
  return out;
}

void print_fitting_files(const FittingFiles& f, std::ostream& out) {
  std::string folders;
  for (const std::string& d : f.folders) folders += (folders.empty() ? "" : ", ") + d;
  out << "files in " << folders << " that fit it, best first (a scenario names them; --set \"KEY=FILE\"):\n";
  bool none = true;
  for (const auto& [key, list] : {std::pair{"Tire Input File", &f.tires}, std::pair{"Engine Input File", &f.engines},
                                  std::pair{"Transmission Input File", &f.transmissions}})
    for (const FittingFile& ff : *list) {
      none = false;
      if (ff.problem.empty())
        out << "  " << key << ": " << ff.file << " (" << ff.template_name << ")\n";
      else
        out << "  not fitting: " << ff.file << " (" << ff.template_name << "): " << ff.problem << "\n";
    }
  if (none) out << "  none\n";
}

}  // namespace motive::cli
