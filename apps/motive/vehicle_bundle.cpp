#include "vehicle_bundle.h"

namespace motive::cli {

namespace {

// The node a file reference `name` (an "... Input File" string) names.
const ConfigNode* node_of(const ConfigTree& tree, const ConfigValue* name) {
  if (!name) return nullptr;
  for (const ConfigNode& n : tree.nodes())
    if (n.reference_name == name) return &n;
  return nullptr;
}

// The node `key` names inside `object` ("Input File" of "Tire"), or null.
const ConfigNode* named(const ConfigTree& tree, const ConfigValue& root, const char* object, const char* key) {
  const ConfigValue* o = root.find(object);
  return o ? node_of(tree, o->find(key)) : nullptr;
}

// `n` when it is of `type`; otherwise an error at the key naming it.
const ConfigNode* expect(const ConfigNode* n, const char* type, const ConfigNode& bundle,
                         Diagnostics& d) {
  if (!n || n->type == type) return n;
  d.error(n->reference_name ? n->reference_name->where : bundle.value().where,
          std::string("expected a file of \"Type\": \"") + type + "\", got \"" + n->type + "\" (" +
              n->file->display + ")",
          bundle.label());
  return nullptr;
}

}  // namespace

bool is_vehicle_bundle(const ConfigValue& root) {
  const ConfigValue* v = root.find("Vehicle");
  return v && v->is_object() && v->find("Input File");
}

VehicleParts vehicle_parts(const ConfigTree& tree, const ConfigNode* vehicle, Diagnostics& d) {
  VehicleParts p;
  p.vehicle = vehicle;
  if (!vehicle || !is_vehicle_bundle(vehicle->value())) return p;
  const ConfigNode& b = *vehicle;
  const ConfigValue& root = b.value();
  p.bundle = vehicle;
  p.vehicle = expect(named(tree, root, "Vehicle", "Input File"), "Vehicle", b, d);
  p.tire = expect(named(tree, root, "Tire", "Input File"), "Tire", b, d);
  // "Powertrain": Chrono 9's pair of files, or one file; before Chrono 8 that
  // one file was a combined powertrain (SimpleMapPowertrain), which Chrono 8
  // split into an engine and a transmission
  p.engine = expect(named(tree, root, "Powertrain", "Engine Input File"), "Engine", b, d);
  p.transmission = expect(named(tree, root, "Powertrain", "Transmission Input File"), "Transmission",
                          b, d);
  if (const ConfigNode* one = named(tree, root, "Powertrain", "Input File")) {
    if (one->type == "Engine" && !p.engine)
      p.engine = one;
    else if (one->type == "Transmission" && !p.transmission)
      p.transmission = one;
    else
      d.error(one->reference_name->where,
              "\"" + one->file->display + "\" is a \"" + one->type +
                  "\" file; a bundle's powertrain is an engine and a transmission (\"Engine Input File\", "
                  "\"Transmission Input File\"), as Chrono 8 split the combined powertrain",
              b.label());
  }
  return p;
}

}  // namespace motive::cli
