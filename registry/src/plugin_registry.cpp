#include "motive/registry/plugin_registry.h"

#include "motive/plugin_api/fingerprint.h"
#include "motive/plugin_api/wheel_ports.h"
#include "motive/registry/text.h"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>
#include <elf.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>

namespace fs = std::filesystem;

namespace motive {

struct PluginRegistry::Library {
  boost::dll::shared_library library;
  const motive_plugin_manifest* manifest = nullptr;
  std::string file;
};

struct PluginRegistry::Entry {
  TemplateInfo info;
  const motive_template* tmpl = nullptr;
  std::shared_ptr<Library> library;
  std::vector<std::string> other_files;  // further libraries providing it: refused
};

namespace {

const SourceLocation kNowhere{};

bool is_shared_library(const fs::path& p) {
  const std::string name = p.filename().string();
  return p.extension() == ".so" || name.find(".so.") != std::string::npos;
}

bool known_category(const char* c) {
  // and the towed units of wheel_ports.h
  if (std::strcmp(c, TrailerSubsystem::kCategory) == 0) return true;
  return std::any_of(std::begin(kCategories), std::end(kCategories),
                     [&](const char* k) { return std::strcmp(k, c) == 0; });
}

bool is_under(const fs::path& p, const fs::path& dir) {
  const fs::path rel = p.lexically_normal().lexically_relative(dir.lexically_normal());
  return !rel.empty() && *rel.begin() != "..";
}

std::string str(const char* s) { return s ? s : "(null)"; }

constexpr std::size_t kMaxTemplatesPerPlugin = 4096;

// Why the dynamic loader must not be given this file, or "" when it may:
// glibc maps a truncated library's segments past the end of the file and the
// process dies of SIGBUS on first touch, so the ELF header and program
// headers are checked here first (System V gABI, "ELF Header" and "Program
// Header"): this machine's class, byte order and architecture, a shared
// object, and every loadable segment inside the file.
std::string elf_problem(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  Elf64_Ehdr eh{};
  if (!in.read(reinterpret_cast<char*>(&eh), sizeof eh)) return "shorter than an ELF header";
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) return "not an ELF file";
  if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_ident[EI_DATA] != ELFDATA2LSB)
    return "an ELF file of another word size or byte order";
#if defined(__x86_64__)
  constexpr int kMachine = EM_X86_64;
#elif defined(__aarch64__)
  constexpr int kMachine = EM_AARCH64;
#else
  constexpr int kMachine = -1;
#endif
  if (kMachine >= 0 && eh.e_machine != kMachine)
    return "built for another architecture (ELF machine " + std::to_string(eh.e_machine) + ", this one is " +
           std::to_string(kMachine) + ")";
  if (eh.e_type != ET_DYN) return "not a shared library (ELF type " + std::to_string(eh.e_type) + ")";
  if (eh.e_phentsize != sizeof(Elf64_Phdr) || eh.e_phnum == 0 ||
      eh.e_phoff + std::uint64_t{eh.e_phnum} * sizeof(Elf64_Phdr) > size)
    return "its program headers lie outside the file (truncated?)";
  in.seekg(static_cast<std::streamoff>(eh.e_phoff));
  for (int i = 0; i < eh.e_phnum; ++i) {
    Elf64_Phdr ph{};
    if (!in.read(reinterpret_cast<char*>(&ph), sizeof ph)) return "its program headers cannot be read";
    if (ph.p_type == PT_LOAD && ph.p_offset + ph.p_filesz > size)
      return "truncated: a segment ends at byte " + std::to_string(ph.p_offset + ph.p_filesz) + " of a " +
             std::to_string(size) + "-byte file";
  }
  return "";
}

// The loader's own words (dlerror: "file too short", "wrong ELF class")
// where Boost.DLL gives only a generic error code.
std::string dlopen_reason(const std::string& file, const boost::system::error_code& ec) {
  void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h) {
    dlclose(h);
    return ec.message();
  }
  const char* why = dlerror();
  return why ? why : ec.message();
}

// Why a manifest cannot be used, or "" when it can.  Reads the version first:
// nothing past it is trusted in a manifest of another version.
std::string manifest_problem(const motive_plugin_manifest* m) {
  if (!m || m->magic != MOTIVE_PLUGIN_MAGIC) return "its entry returned no Motive manifest";
  if (m->api_version != MOTIVE_PLUGIN_API_VERSION)
    return "built against plugin API version " + std::to_string(m->api_version) + ", this Motive needs version " +
           std::to_string(MOTIVE_PLUGIN_API_VERSION) + "; rebuild the plugin against this Motive";
  if (m->manifest_size != sizeof(motive_plugin_manifest) || m->template_size != sizeof(motive_template) ||
      m->param_size != sizeof(motive_param))
    return "manifest struct sizes " + std::to_string(m->manifest_size) + "/" + std::to_string(m->template_size) +
           "/" + std::to_string(m->param_size) + ", needed " + std::to_string(sizeof(motive_plugin_manifest)) +
           "/" + std::to_string(sizeof(motive_template)) + "/" + std::to_string(sizeof(motive_param));
  // a manifest of the right version and sizes can still be garbage
  if (m->num_templates > kMaxTemplatesPerPlugin)
    return "its manifest lists " + std::to_string(m->num_templates) + " templates (at most " +
           std::to_string(kMaxTemplatesPerPlugin) + ")";
  if (m->num_templates > 0 && !m->templates) return "its manifest lists templates but gives none";
  if (m->fingerprint != kBuildFingerprint)
    return "build fingerprint mismatch: the plugin was built with \"" + str(m->fingerprint_text) +
           "\", this Motive needs \"" + kBuildFingerprintText + "\"";
  return "";
}

}  // namespace

std::vector<fs::path> PluginRegistry::default_folders() {
  std::vector<fs::path> out;
  std::error_code ec;
  boost::system::error_code bec;
  const fs::path exe = fs::weakly_canonical(boost::dll::program_location(bec).string(), ec);
  bool in_build_tree = false;
#ifdef MOTIVE_BUILD_DIR
  in_build_tree = is_under(exe, fs::weakly_canonical(MOTIVE_BUILD_DIR, ec));
  if (in_build_tree) out.emplace_back(MOTIVE_BUILD_PLUGIN_DIR);
#endif
  if (!in_build_tree) {
    const fs::path beside = exe.parent_path().parent_path() / "lib" / "motive" / "plugins";
    if (fs::is_directory(beside, ec)) {
      out.push_back(beside);
    } else {
#ifdef MOTIVE_INSTALL_PLUGIN_DIR
      out.emplace_back(MOTIVE_INSTALL_PLUGIN_DIR);
#endif
    }
  }
  if (const char* env = std::getenv("MOTIVE_PLUGIN_PATH"))
    for (const std::string& dir : split_path_list(env)) out.emplace_back(dir);
  return out;
}

std::vector<fs::path> scenario_plugin_folders(const ConfigFile& scenario, const PluginFolderTrust& trust,
                                             Diagnostics& diagnostics) {
  std::vector<fs::path> out;
  const ConfigValue* list = scenario.root.find("Plugin Folders");
  if (!list) return out;
  if (!list->is_array()) {
    diagnostics.error(list->where, "expected an array of folder names, got " + list->describe());
    return out;
  }
  std::error_code ec;
  std::vector<fs::path> trusted;
  for (const fs::path& t : trust.trusted) trusted.push_back(fs::weakly_canonical(fs::absolute(t, ec), ec));
  for (const ConfigValue& v : list->elements()) {
    if (!v.is_string()) {
      diagnostics.error(v.where, "expected a folder name (a string), got " + v.describe());
      continue;
    }
    const fs::path given(v.string());
    const fs::path p = given.is_absolute() ? given : (scenario.path.parent_path() / given).lexically_normal();
    if (fs::exists(p, ec) && !fs::is_directory(p, ec)) {
      diagnostics.error(v.where, "\"" + v.string() + "\" is a file: \"Plugin Folders\" lists folders, and no config " +
                                     "can name a library");
      continue;
    }
    // canonical, so that "trusted/../elsewhere" or a symbolic link cannot
    // lead out of a trusted folder
    const fs::path real = fs::weakly_canonical(fs::absolute(p, ec), ec);
    const bool under_trusted = std::any_of(trusted.begin(), trusted.end(), [&](const fs::path& t) {
      return real == t || is_under(real, t);
    });
    if (!trust.trust_config && !under_trusted) {
      diagnostics.error(v.where, "plugin folder \"" + real.generic_string() +
                                     "\" is not under a trusted plugin folder (the install's, MOTIVE_PLUGIN_PATH, " +
                                     "--plugin-dir): a config cannot load code from elsewhere unless run with " +
                                     "--trust-config-plugins");
      continue;
    }
    out.push_back(p);
  }
  return out;
}

PluginRegistry::PluginRegistry(std::vector<fs::path> folders) : folders_(std::move(folders)) {}

PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::add_folder(const fs::path& folder) { folders_.push_back(folder); }

void PluginRegistry::discover(Diagnostics& diagnostics) {
  for (const fs::path& folder : folders_) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder, ec))
      if (e.is_regular_file(ec) && is_shared_library(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      const fs::path canonical = fs::weakly_canonical(f, ec);
      if (std::find(loaded_files_.begin(), loaded_files_.end(), canonical) != loaded_files_.end()) continue;
      loaded_files_.push_back(canonical);
      load_library(f, diagnostics);
    }
  }
}

void PluginRegistry::load_library(const fs::path& file, Diagnostics& diagnostics) {
  const std::string name = file.generic_string();
  auto lib = std::make_shared<Library>();
  lib->file = name;
  // load everything now, so that a missing symbol refuses the library here
  // instead of aborting the process at the first call
  if (const std::string why = elf_problem(name); !why.empty()) {
    diagnostics.error(kNowhere, name + ": refused: cannot be loaded (" + why + ")");
    return;
  }
  boost::system::error_code ec;
  lib->library.load(boost::dll::fs::path(name), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local,
                    ec);
  if (ec) {
    // a truncated file, another architecture's, or one whose dependencies
    // are missing: a broken installation the user must hear of
    diagnostics.error(kNowhere, name + ": refused: cannot be loaded (" + dlopen_reason(name, ec) + ")");
    return;
  }
  if (!lib->library.has(MOTIVE_PLUGIN_ENTRY_NAME)) {
    diagnostics.warning(kNowhere, name + ": not a Motive plugin (no " MOTIVE_PLUGIN_ENTRY_NAME " symbol); skipped");
    return;
  }
  const auto entry = lib->library.get<const motive_plugin_manifest*()>(MOTIVE_PLUGIN_ENTRY_NAME);
  const motive_plugin_manifest* m = nullptr;
  try {
    m = entry();
  } catch (...) {
    // a C entry should never throw; one that does is not trusted further
  }
  auto refuse = [&](const std::string& why) { diagnostics.error(kNowhere, name + ": refused: " + why); };
  if (const std::string why = manifest_problem(m); !why.empty()) return refuse(why);
  lib->manifest = m;
  const std::string plugin = str(m->plugin_name) + " " + str(m->plugin_version);
  bool used = false;
  for (std::size_t i = 0; i < m->num_templates; ++i) {
    const motive_template& t = m->templates[i];
    if (!t.category || !t.name || !t.create || !t.destroy) {
      refuse("template " + std::to_string(i) + " lacks a category, name, factory or destroyer");
      continue;
    }
    if (!known_category(t.category)) {
      refuse("template " + std::string(t.name) + " has unknown category \"" + t.category + "\"");
      continue;
    }
    const std::string key = std::string(t.category) + " " + t.name;
    if (auto it = entries_.find(key); it != entries_.end()) {
      it->second->other_files.push_back(name);
      diagnostics.error(kNowhere, "duplicate template " + key + ": provided by both " + it->second->info.library +
                                      " and " + name + "; neither is used");
      continue;
    }
    auto e = std::make_unique<Entry>();
    e->info = {t.category, t.name, str(t.meaning), {t.params, t.num_params}, name, plugin};
    e->tmpl = &t;
    e->library = lib;
    entries_[key] = std::move(e);
    used = true;
  }
  if (used) libraries_.push_back(lib);
}

std::vector<PluginInfo> PluginRegistry::plugins() const {
  std::vector<PluginInfo> out;
  for (const auto& lib : libraries_) {
    PluginInfo p{lib->file, str(lib->manifest->plugin_name), str(lib->manifest->plugin_version), {}};
    for (const auto& [key, e] : entries_)
      if (e->library == lib) p.templates.push_back(key + (e->other_files.empty() ? "" : " (duplicate, refused)"));
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<const TemplateInfo*> PluginRegistry::templates() const {
  std::vector<const TemplateInfo*> out;
  for (const auto& [key, e] : entries_)
    if (e->other_files.empty()) out.push_back(&e->info);
  return out;
}

const TemplateInfo* PluginRegistry::find(const std::string& type, const std::string& name) const {
  if (type.empty()) {
    const std::vector<const TemplateInfo*> named = find_by_name(name);
    return named.size() == 1 ? named.front() : nullptr;
  }
  const auto it = entries_.find(type + " " + name);
  return it != entries_.end() && it->second->other_files.empty() ? &it->second->info : nullptr;
}

std::vector<const TemplateInfo*> PluginRegistry::find_by_name(const std::string& name) const {
  std::vector<const TemplateInfo*> out;
  for (const auto& [key, e] : entries_)
    if (e->other_files.empty() && (e->info.name == name || key == name)) out.push_back(&e->info);
  return out;
}

std::string PluginRegistry::not_found_message(const std::string& type, const std::string& name) const {
  const std::string key = type + " " + name;
  if (const auto it = entries_.find(key); it != entries_.end() && !it->second->other_files.empty())
    return "template " + key + " is provided by more than one library (" + it->second->info.library + ", " +
           join(it->second->other_files) + "); remove all but one from the plugin folders";
  std::vector<std::string> same_type, all, names;
  for (const auto& [k, e] : entries_) {
    all.push_back(k);
    names.push_back(e->info.name);
    if (e->info.category == type) same_type.push_back(e->info.name);
  }
  std::string message = type.empty() ? "no plugin provides a template named " + name : "no plugin provides " + key;
  std::vector<std::string> near;
  if (type.empty()) {
    near = closest_names(name, names, 3);
  } else {
    near = closest_names(name, same_type, 3);
    if (near.empty())
      near = closest_names(key, all, 3);
    else
      for (auto& n : near) n = type + " " + n;
  }
  if (!near.empty()) message += "; closest: " + join(near);
  std::vector<std::string> folders;
  for (const fs::path& f : folders_) folders.push_back(f.generic_string());
  message += "; folders searched: " + (folders.empty() ? std::string("none") : join(folders));
  return message;
}

bool PluginRegistry::validate(const ConfigNode& node, const ValidationOptions& options,
                              Diagnostics& diagnostics) const {
  const TemplateInfo* t = find(node.type, node.template_name);
  if (!t) {
    const ConfigValue* tmpl = node.value().find("Template");
    diagnostics.error(tmpl ? tmpl->where : node.value().where, not_found_message(node.type, node.template_name));
    return false;
  }
  Diagnostics mine;
  ValidationOptions o = options;
  o.referring_dir = node.file->path.parent_path();
  validate_parameters(node.value(), t->params, node.label(), o, mine);
  diagnostics.append(mine);
  return !mine.has_errors();
}

namespace {

// The factory a composite template gets: children are the tree's uses whose
// "Input File" string is referring_object[key].
class TreeFactory final : public SubsystemFactory {
 public:
  TreeFactory(const PluginRegistry& registry, const ConfigTree& tree, const ValidationOptions& options,
              const DataPath& data, Diagnostics& diagnostics)
      : registry_(registry), tree_(tree), options_(options), data_(data), diagnostics_(diagnostics) {}

  std::shared_ptr<Subsystem> create(const ConfigValue& referring_object, const std::string& key) noexcept override {
    try {
      const ConfigValue* name = referring_object.find(key);
      if (!name || !name->is_string()) {
        diagnostics_.error(referring_object.where, "expected a file name under \"" + key + "\"");
        return nullptr;
      }
      for (const ConfigNode& n : tree_.nodes())
        if (n.reference_name == name) return registry_.instantiate(n, options_, data_, diagnostics_, &tree_);
      // not in the tree: the file was missing or unreadable (already reported) or names no template
      diagnostics_.error(name->where, "\"" + name->string() + "\" does not describe a subsystem (no Type and Template)");
      return nullptr;
    } catch (const std::exception& e) {
      diagnostics_.error(referring_object.where, e.what());
      return nullptr;
    }
  }

 private:
  const PluginRegistry& registry_;
  const ConfigTree& tree_;
  const ValidationOptions& options_;
  const DataPath& data_;
  Diagnostics& diagnostics_;
};

}  // namespace

SubsystemPtr PluginRegistry::instantiate(const ConfigNode& node, const ValidationOptions& options,
                                         const DataPath& data, Diagnostics& diagnostics,
                                         const ConfigTree* tree) const {
  if (!validate(node, options, diagnostics)) return nullptr;
  std::optional<TreeFactory> factory;
  if (tree) factory.emplace(*this, *tree, options, data, diagnostics);
  const TemplateInfo* found = find(node.type, node.template_name);
  const Entry& e = *entries_.at(found->category + " " + found->name);
  CreateContext context;
  context.type = found->category;
  context.template_name = node.template_name;
  context.file = node.file->display;
  for (const fs::path& f : data.folders(node.file->path.parent_path())) context.data_path.push_back(f.string());
  if (factory) context.factory = &*factory;
  std::string report;
  auto collect = [](void* target, const char* message) {
    *static_cast<std::string*>(target) += message ? message : "(no message)";
  };
  void* raw = e.tmpl->create(&node.value(), &context, collect, &report);
  if (!raw) {
    // a ConfigError from the template already starts with its location
    if (report.rfind(node.file->display + ":", 0) == 0)
      diagnostics.error({}, report, node.label());
    else
      diagnostics.error(node.value().where, "cannot create: " + (report.empty() ? "the factory failed" : report),
                        node.label());
    return nullptr;
  }
  auto destroy = e.tmpl->destroy;
  std::shared_ptr<Library> keep = e.library;
  SubsystemPtr s(static_cast<Subsystem*>(raw), [destroy, keep](Subsystem* p) { destroy(p); });
  if (std::strcmp(s->category(), e.tmpl->category) != 0) {
    diagnostics.error(node.value().where,
                      "the factory returned a " + std::string(s->category()) + " instead of a " + e.tmpl->category,
                      node.label());
    return nullptr;
  }
  return s;
}

}  // namespace motive
