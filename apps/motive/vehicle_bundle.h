// A vehicle bundle: the wrapper file of Chrono's corpus (sedan/Sedan.json,
// truck/json/truck.json...) that names a vehicle with the tire and
// powertrain it runs with,
//   "Vehicle": {"Input File": ...}, "Tire": {"Input File": ...},
//   "Powertrain": {"Input File": ...}
// (SynChrono's wheeled-vehicle description, Chrono::Vehicle release 9).  The
// wrapper is no vehicle template: `motive run` and `motive validate` build
// the files it names.
#pragma once

#include "motive/registry/config_tree.h"
#include "motive/registry/diagnostics.h"

namespace motive::cli {

// Whether a file's root is such a wrapper (a "Vehicle" object with an
// "Input File").
bool is_vehicle_bundle(const ConfigValue& root);

// The nodes that make the vehicle: for a plain vehicle node the vehicle
// alone; for a bundle the vehicle, tire, engine and transmission it names
// (null where it names none).  Parts the bundle names that are no tire,
// engine or transmission are errors in `d` naming the bundle's key.
struct VehicleParts {
  const ConfigNode* vehicle = nullptr;
  const ConfigNode* tire = nullptr;
  const ConfigNode* engine = nullptr;
  const ConfigNode* transmission = nullptr;
  const ConfigNode* bundle = nullptr;  // the wrapper's node, or null
};
VehicleParts vehicle_parts(const ConfigTree& tree, const ConfigNode* vehicle, Diagnostics& d);

}  // namespace motive::cli
