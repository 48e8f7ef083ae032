// Which tire file each wheel of a scenario gets (docs/cli.md, scenario keys):
//   "Axle Tire Input Files": [f0, f1, ...]  one per axle of the vehicle, front first;
//   "Front Tire Input File" / "Rear Tire Input File": axle 0 / every other axle;
//   "Tire Input File": every wheel the keys above leave (Chrono's demos give one
//   tire file to all wheels);
//   "Trailer Tire Input File": every wheel of the trailer.
// The wheels are the vehicle's wheel ports (VehicleSubsystem::wheel_mounts:
// two a single-wheel axle, four a dual-wheel one: wheel_ports.h), each tire its own instance.
#include "run_assembly.h"
#include "session.h"

#include <algorithm>

namespace motive::cli {

namespace {

const ConfigNode* node_of(const ConfigTree& tree, const ConfigValue& name) {
  for (const ConfigNode& n : tree.nodes())
    if (n.reference_name == &name) return &n;
  return nullptr;
}

// One tire from `node`, checked to be a tire; named after its wheel.
SubsystemPtr make_tire(const ConfigNode& node, const char* key, const std::string& wheel, PluginRegistry& registry,
                       const ConfigTree& tree, const DataPath& data, Diagnostics& d) {
  SubsystemPtr t = instantiate_node(registry, tree, data, node, d);
  if (!t) return nullptr;
  if (std::string(t->category()) != TireSubsystem::kCategory) {
    d.error(node.reference_name ? node.reference_name->where : node.file->root.where,
            std::string("\"") + key + "\" names " + node.file->display + ", a " + t->category() +
                " file; expected a Tire");
    return nullptr;
  }
  t->rename(t->name() + " [" + wheel + "]");
  return t;
}

std::string wheel_name(const WheelMount& m, bool trailer) {
  const std::string where = m.label.substr(std::to_string(m.axle).size());
  return std::string(trailer ? "trailer " : "") + "axle " + std::to_string(m.axle) + " " + where;
}

}  // namespace

bool instantiate_tires(RunAssembly& a, const ConfigTree& tree, PluginRegistry& registry, const DataPath& data,
                       Diagnostics& d, const ConfigNode* tire_file) {
  const ConfigValue& scenario = tree.files()[0]->root;
  const std::vector<WheelMount> mounts = wheel_mounts_of(*a.vehicle_sub);
  int axles = 0;
  for (const auto& m : mounts) axles = std::max(axles, m.axle + 1);

  // the file of each axle, by the precedence above
  const ConfigNode* all = tire_file;
  const ConfigNode* front = node_named_by(tree, "Front Tire Input File");
  const ConfigNode* rear = node_named_by(tree, "Rear Tire Input File");
  std::vector<const ConfigNode*> per_axle(static_cast<std::size_t>(axles), nullptr);
  std::vector<const char*> key_of(static_cast<std::size_t>(axles), "Tire Input File");
  if (const ConfigValue* list = scenario.find("Axle Tire Input Files")) {
    if (!list->is_array() || static_cast<int>(list->elements().size()) != axles) {
      d.error(list->where, "\"Axle Tire Input Files\" must list one tire file per axle: the vehicle has " +
                               std::to_string(axles) + " axle(s), got " +
                               (list->is_array() ? std::to_string(list->elements().size()) + " file(s)"
                                                 : list->describe()));
      return false;
    }
    if (front || rear)
      d.warning(list->where, "\"Axle Tire Input Files\" is given: \"Front/Rear Tire Input File\" are not used");
    for (int i = 0; i < axles; ++i) {
      per_axle[i] = node_of(tree, list->elements()[i]);
      key_of[i] = "Axle Tire Input Files";
      if (!per_axle[i]) {
        d.error(list->elements()[i].where, "\"Axle Tire Input Files\" entry " + std::to_string(i) +
                                             " names no config file with a \"Type\"");
        return false;
      }
    }
  } else {
    for (int i = 0; i < axles; ++i) {
      const ConfigNode* own = i == 0 ? front : rear;
      per_axle[i] = own ? own : all;
      if (own) key_of[i] = i == 0 ? "Front Tire Input File" : "Rear Tire Input File";
    }
    // a vehicle without any tire key runs without tires (a tracked vehicle);
    // with some, every axle needs one
    if (all || front || rear)
      for (int i = 0; i < axles; ++i)
        if (!per_axle[i]) {
          d.error(scenario.where, "axle " + std::to_string(i) + " has no tire: give \"Tire Input File\" or \"" +
                                      (i == 0 ? "Front" : "Rear") + " Tire Input File\"");
          return false;
        }
  }
  for (const auto& m : mounts) {
    const ConfigNode* node = per_axle[static_cast<std::size_t>(m.axle)];
    if (!node) continue;
    SubsystemPtr t = make_tire(*node, key_of[static_cast<std::size_t>(m.axle)], wheel_name(m, false), registry,
                               tree, data, d);
    if (!t) return false;
    a.tires.push_back(t);
    a.mounts.push_back(m);
    a.tire_unit.push_back(0);
    a.tire_labels.push_back(m.label);
  }

  if (a.trailer_sub) {
    const ConfigNode* node = node_named_by(tree, "Trailer Tire Input File");
    if (!node) {
      d.error(require(scenario, "Trailer Input File").where,
              "a trailer needs its tires: \"Trailer Tire Input File\" is missing");
      return false;
    }
    for (const auto& m : wheel_mounts_of(*a.trailer_sub)) {
      SubsystemPtr t = make_tire(*node, "Trailer Tire Input File", wheel_name(m, true), registry, tree, data, d);
      if (!t) return false;
      a.tires.push_back(t);
      a.mounts.push_back(m);
      a.tire_unit.push_back(1);
      a.tire_labels.push_back("T" + m.label);
    }
  }
  return !d.has_errors();
}

}  // namespace motive::cli
