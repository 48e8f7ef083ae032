// motive plugins, motive describe, motive validate.
#include "cli.h"
#include "validate_listing.h"
#include "vehicle_bundle.h"

#include "motive/plugin_api/params.h"
#include "motive/plugin_api/wheel_ports.h"
#include "motive/registry/plugin_registry.h"
#include "motive/registry/text.h"

#include <iostream>
#include <optional>

namespace motive::cli {

const char* const kPluginsHelp = R"(usage: motive plugins [--plugin-dir DIR]...

Lists every plugin library found, with its version, file and templates.
Folders searched, in order: the build's (or install's) plugin folder, each
folder of MOTIVE_PLUGIN_PATH (colon-separated), each --plugin-dir.
Refused libraries are reported on stderr.

Exit codes: 0 all libraries usable, 3 some library refused, 2 bad usage.
)";

const char* const kDescribeHelp = R"(usage: motive describe TEMPLATE [--plugin-dir DIR]...

Prints a template's parameters as they are written in config files: key,
type, unit, required or default, range and meaning.  TEMPLATE is a template
name ("RigidChassis") or a type and name ("Chassis RigidChassis").

Exit codes: 0 described, 1 no plugin provides it, 2 bad usage.
)";

const char* const kValidateHelp = R"(usage: motive validate FILE [--data-root DIR]... [--strict] [--plugin-dir DIR]...

Reads FILE (JSON or YAML) and every file it refers to ("Input File" keys),
checks each node against its template's parameter description, builds each
subsystem into a scratch system, and prints what it would build.  Nothing is
simulated.  Errors and warnings go to stderr, all the errors of a file
together, each as  file:line:col /json/pointer: message [Type Template].

  --data-root DIR   resolve data files against DIR first (repeatable); then
                    MOTIVE_DATA_PATH (colon-separated), the referring file's
                    folder, and Motive's configs/ folder
  --strict          unknown keys are errors instead of warnings
  --plugin-dir DIR  also search DIR for plugins (repeatable); FILE itself may
                    list more under "Plugin Folders" (relative to its folder),
                    used only when they lie under a trusted folder (the
                    install's, MOTIVE_PLUGIN_PATH, --plugin-dir)
  --trust-config-plugins
                    also use FILE's "Plugin Folders" that lie elsewhere

Exit codes: 0 valid, 1 invalid (or a template no plugin provides), 2 bad usage.
)";

namespace {

std::vector<std::filesystem::path> plugin_folders(const Args& args) {
  auto folders = PluginRegistry::default_folders();
  for (const std::string& d : args.plugin_dirs) folders.emplace_back(d);
  return folders;
}

std::string count(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void print_params(std::span<const motive_param> params, int depth) {
  for (const motive_param& p : params) {
    const std::string indent(2 * depth + 2, ' ');
    std::cout << indent << '"' << p.key << "\"  " << param_type_name(p.type);
    if (p.unit && *p.unit) std::cout << " [" << p.unit << "]";
    if (p.flags & MOTIVE_PARAM_REQUIRED)
      std::cout << ", required";
    else
      std::cout << ", optional" << (p.default_text ? std::string(" (default ") + p.default_text + ")" : "");
    std::cout << "\n" << indent << "    " << p.meaning;
    const std::string expected = describe_expected(p);
    if (p.type == MOTIVE_PARAM_NUMBER || p.type == MOTIVE_PARAM_INTEGER || p.type == MOTIVE_PARAM_VECTOR3)
      std::cout << "; " << expected;
    std::cout << "\n";
    if (p.num_children) print_params(children_of(p), depth + 1);
  }
}

}  // namespace

int run_plugins(const Args& args) {
  if (!args.positional.empty()) {
    std::cerr << "motive plugins: unexpected argument " << args.positional[0] << "\n";
    return kUsage;
  }
  PluginRegistry registry(plugin_folders(args));
  Diagnostics d;
  registry.discover(d);
  std::cout << "plugin folders:";
  for (const auto& f : registry.folders()) std::cout << " " << f.generic_string();
  std::cout << "\n";
  for (const PluginInfo& p : registry.plugins()) {
    std::cout << p.name << " " << p.version << "  " << p.file << "\n";
    for (const std::string& t : p.templates) std::cout << "  " << t << "\n";
  }
  if (registry.plugins().empty()) std::cout << "no plugins found\n";
  std::cerr << d.to_string();
  return d.has_errors() ? kPlugins : kOk;
}

int run_describe(const Args& args) {
  if (args.positional.empty() || args.positional.size() > 2) {
    std::cerr << "motive describe: expected TEMPLATE (see motive describe --help)\n";
    return kUsage;
  }
  PluginRegistry registry(plugin_folders(args));
  Diagnostics d;
  registry.discover(d);
  std::cerr << d.to_string();
  const std::string name = join(args.positional, " ");
  auto found = registry.find_by_name(name);
  if (found.empty()) {
    const std::size_t space = name.find(' ');
    const std::string type = space == std::string::npos ? "" : name.substr(0, space);
    const std::string tmpl = space == std::string::npos ? name : name.substr(space + 1);
    std::cerr << "motive describe: " << registry.not_found_message(type, tmpl) << "\n";
    return kInvalid;
  }
  for (const TemplateInfo* t : found) {
    std::cout << t->label() << ": " << t->meaning << "\n"
              << "  from " << t->plugin << " (" << t->library << ")\n"
              << "  config: \"Type\": \"" << t->category << "\", \"Template\": \"" << t->name << "\"\n"
              << "parameters:\n";
    print_params(t->params, 0);
  }
  return kOk;
}

int run_validate(const Args& args) {
  if (args.positional.size() != 1) {
    std::cerr << "motive validate: expected one FILE (see motive validate --help)\n";
    return kUsage;
  }
  std::vector<std::filesystem::path> roots(args.data_roots.begin(), args.data_roots.end());
  const DataPath data = DataPath::standard(roots);
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(args.positional[0], data, d);
  PluginRegistry registry(plugin_folders(args));
  const PluginFolderTrust trust{registry.folders(), args.trust_config_plugins};
  if (!tree.files().empty())
    for (const auto& folder : scenario_plugin_folders(*tree.files()[0], trust, d)) registry.add_folder(folder);
  Diagnostics plugin_problems;
  registry.discover(plugin_problems);
  std::cerr << plugin_problems.to_string();
  ValidationOptions options;
  options.strict = args.strict;
  options.data = &data;
  BuildSummary total;
  int built = 0;
  std::size_t subsystems = tree.nodes().size();
  std::cout << "would build from " << args.positional[0] << ":\n";
  auto print_summary = [](const BuildSummary& b) {
    std::cout << count(b.bodies, "body", "bodies") << ", " << count(b.shafts, "shaft", "shafts") << ", "
              << count(b.joints, "joint", "joints") << ", " << count(b.forces, "force element", "force elements")
              << "\n";
  };
  // a suspension rig file (Chrono's "Type": "SuspensionTestRig", which no
  // plugin builds: `motive suspension-rig` reads it) is checked through the
  // vehicle it names
  std::size_t first = 0;
  while (first < tree.nodes().size() && tree.nodes()[first].type.empty() &&
         tree.nodes()[first].template_name == "SuspensionTestRig")
    ++first;
  std::optional<FittingFiles> fitting;
  // a vehicle, or a trailer (built hitched to a fixed stand-in for the
  // towing chassis, at the origin)
  const bool trailer = first < tree.nodes().size() && tree.nodes()[first].type == TrailerSubsystem::kCategory;
  const bool composite = first < tree.nodes().size() && (tree.nodes()[first].type == "Vehicle" || trailer) &&
                         registry.find(tree.nodes()[first].type, tree.nodes()[first].template_name);
  // a vehicle bundle (vehicle_bundle.h) is checked through the files it names
  const VehicleParts parts = composite ? vehicle_parts(tree, &tree.nodes()[first], d) : VehicleParts{};
  if (composite && !parts.vehicle) std::cout << "  vehicle bundle " << tree.nodes()[first].file->display << ": no vehicle\n";
  if (composite && parts.vehicle) {
    // a vehicle builds its children with the ports they need: build it whole,
    // then check the assembly in the kernel
    const ConfigNode& top = *parts.vehicle;
    SubsystemPtr s = registry.instantiate(top, options, data, d, &tree);
    std::cout << "  " << top.label() << " '" << top.name << "' (" << top.file->display << "): ";
    auto* vehicle = dynamic_cast<VehicleSubsystem*>(s.get());
    if (!vehicle) {
      std::cout << "not built\n";
    } else {
      System system;
      BuildContext ctx{system};
      if (trailer) {
        BodySpec towing;
        towing.name = "towing vehicle (stand-in)";
        towing.fixed = true;
        ctx.attach_to = ctx.chassis = system.add_body(towing);
      }
      const Status st = s->initialize(ctx);
      if (!st.ok) {
        d.error(top.value().where, "cannot build: " + st.message, top.label());
        std::cout << "not built\n";
      } else {
        std::cout << vehicle->num_children() << " subsystems\n";
        subsystems = vehicle->num_children();
        for (int i = 0; i < vehicle->num_children(); ++i) {
          const Subsystem* c = vehicle->child(i);
          std::cout << "    " << c->category() << " '" << c->name() << "': ";
          print_summary(c->built());
        }
        total = s->built();
        built = vehicle->num_children();
        try {
          system.finalize();
        } catch (const std::exception& e) {
          d.error(top.value().where, std::string("the assembled vehicle is inconsistent: ") + e.what(), top.label());
        }
      }
    }
    // the bundle's tire and powertrain, each on its own
    for (const ConfigNode* part : {parts.tire, parts.engine, parts.transmission}) {
      if (!part) continue;
      ++subsystems;
      SubsystemPtr p = registry.instantiate(*part, options, data, d);
      std::cout << "  " << part->label() << " '" << part->name << "' (" << part->file->display << "): ";
      if (!p) {
        std::cout << "not built\n";
        continue;
      }
      std::cout << "valid\n";
      ++built;
    }
    fitting = fitting_files(top, data, registry, top.template_name.find("Tracked") == std::string::npos);
  }
  for (std::size_t k = first; k < tree.nodes().size(); ++k) {
    const ConfigNode& node = tree.nodes()[k];
    if (composite) break;
    // a file used twice is reported once
    Diagnostics repeat;
    Diagnostics& sink = node.first_use ? d : repeat;
    SubsystemPtr s = registry.instantiate(node, options, data, sink);
    std::cout << "  " << node.label() << " '" << node.name << "' (" << node.file->display << "): ";
    if (!s) {
      std::cout << "not built\n";
      continue;
    }
    System system;
    const Status st = s->initialize(BuildContext{system});
    if (!st.ok) {
      sink.error(node.value().where, "cannot build: " + st.message, node.label());
      std::cout << "not built\n";
      continue;
    }
    const BuildSummary b = s->built();
    std::cout << count(b.bodies, "body", "bodies") << ", " << count(b.shafts, "shaft", "shafts") << ", "
              << count(b.joints, "joint", "joints") << ", " << count(b.forces, "force element", "force elements")
              << "\n";
    total.bodies += b.bodies;
    total.shafts += b.shafts;
    total.joints += b.joints;
    total.forces += b.forces;
    ++built;
  }
  std::cout << "total: " << built << " of " << subsystems << " subsystems built, "
            << count(total.bodies, "body", "bodies") << ", " << count(total.shafts, "shaft", "shafts") << ", "
            << count(total.joints, "joint", "joints") << ", "
            << count(total.forces, "force element", "force elements") << "\n";
  if (fitting) print_fitting_files(*fitting, std::cout);
  require_something_to_build(tree, d);
  std::cerr << d.to_string();
  if (d.has_errors()) {
    std::cerr << args.positional[0] << ": " << d.num_errors() << " error(s), " << d.num_warnings()
              << " warning(s)\n";
    return kInvalid;
  }
  std::cout << "valid (" << d.num_warnings() << " warning(s))\n";
  return kOk;
}

}  // namespace motive::cli
