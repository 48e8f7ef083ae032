// Finding plugin libraries, checking them, and instantiating their templates
// by the (Type, Template) names a config gives.
//
// Plugins load only from the registry's folders (a config names templates,
// never library paths).  The default folders, in order:
//   1. the build's plugin folder when running from the build tree, otherwise
//      the install's (<prefix>/lib/motive/plugins, found next to the executable);
//   2. every folder of MOTIVE_PLUGIN_PATH (colon-separated);
//   3. folders added with add_folder: those given with --plugin-dir, and
//      those the top file of a run (a scenario) names under "Plugin Folders"
//      (scenario_plugin_folders); files it refers to cannot add folders.
//      A config's folder is used only when it lies under a folder the user
//      already trusts (1, 2 and --plugin-dir) or the user says so
//      (--trust-config-plugins): a scenario from elsewhere must not run a
//      library of its choice.  No config names a library file.
// A library is refused, with a diagnostic and without being used, when it is
// not a Motive plugin (a warning: other libraries may share the folder), when
// its plugin API version, struct sizes or build fingerprint differ from
// Motive's (an error saying which it found and which is needed), and a
// template two libraries provide is refused in both (an error naming the two
// files) rather than picked at random.
#pragma once

#include "motive/plugin_api/manifest.h"
#include "motive/plugin_api/subsystem.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/diagnostics.h"
#include "motive/registry/validate.h"

#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace motive {

struct TemplateInfo {
  std::string category;  // config "Type"
  std::string name;      // config "Template"
  std::string meaning;
  std::span<const motive_param> params;
  std::string library;   // file it comes from
  std::string plugin;    // plugin name and version
  std::string label() const { return category + " " + name; }
};

struct PluginInfo {
  std::string file;
  std::string name;
  std::string version;
  std::vector<std::string> templates;  // "Type Template"
};

// An instance keeps its library loaded; deleting it calls the plugin's destroy.
using SubsystemPtr = std::shared_ptr<Subsystem>;

// Which of a config's plugin folders may be used.
struct PluginFolderTrust {
  std::vector<std::filesystem::path> trusted;  // the default folders and --plugin-dir
  bool trust_config = false;                   // --trust-config-plugins
};

// The "Plugin Folders" a scenario file lists (strings, relative to its
// folder), or none.  Only the file given on the command line is asked.  A
// folder outside `trust` (or one that names a file) is an error naming the
// entry, and is not returned.
std::vector<std::filesystem::path> scenario_plugin_folders(const ConfigFile& scenario, const PluginFolderTrust& trust,
                                                           Diagnostics& diagnostics);

class PluginRegistry {
 public:
  // The default folders (see above), then `extra`.
  static std::vector<std::filesystem::path> default_folders();
  // A registry over exactly these folders.
  explicit PluginRegistry(std::vector<std::filesystem::path> folders);
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  void add_folder(const std::filesystem::path& folder);
  const std::vector<std::filesystem::path>& folders() const { return folders_; }

  // Loads and checks every shared library (*.so) in the folders, in folder
  // order and then name order.  May be called again after add_folder.
  void discover(Diagnostics& diagnostics);

  std::vector<PluginInfo> plugins() const;
  std::vector<const TemplateInfo*> templates() const;
  // The usable template, or nullptr.  An empty type (a file that names its
  // model by "Type" alone, ConfigTree) matches the one template of that name
  // in any category, none when several categories have it.
  const TemplateInfo* find(const std::string& type, const std::string& name) const;
  // Templates of any type with this name.
  std::vector<const TemplateInfo*> find_by_name(const std::string& name) const;
  // "no plugin provides Suspension DoubleWishbone; closest: ...; folders searched: ..."
  // (or the duplicate message when two libraries provided it).
  std::string not_found_message(const std::string& type, const std::string& name) const;

  // Validates `node` against its template; false (with diagnostics) when the
  // template is unknown or the node invalid.
  bool validate(const ConfigNode& node, const ValidationOptions& options, Diagnostics& diagnostics) const;
  // Validates, then creates an instance.  nullptr (with diagnostics) on failure.
  // With the tree the node belongs to, a composite template (a vehicle) can
  // create the subsystems its file refers to (CreateContext::factory).
  SubsystemPtr instantiate(const ConfigNode& node, const ValidationOptions& options,
                           const DataPath& data, Diagnostics& diagnostics,
                           const ConfigTree* tree = nullptr) const;

 private:
  struct Library;
  struct Entry;
  void load_library(const std::filesystem::path& file, Diagnostics& diagnostics);

  std::vector<std::filesystem::path> folders_;
  std::vector<std::filesystem::path> loaded_files_;  // canonical, tried already
  std::vector<std::shared_ptr<Library>> libraries_;
  std::map<std::string, std::unique_ptr<Entry>> entries_;  // "Type Template"
};

}  // namespace motive
