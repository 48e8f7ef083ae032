// `motive validate VEHICLE` also lists the tire, engine and transmission
// files of the vehicle's own folder that fit it, best first, so a user can
// pick them for a scenario (--set "Tire Input File=...").
#pragma once

#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace motive::cli {

struct FittingFile {
  std::string file;           // as a scenario names it (relative to the data folder)
  std::string template_name;  // "TMeasyTire"
  std::string problem;        // why it does not fit (empty: it fits)
};

struct FittingFiles {
  std::vector<std::string> folders;  // searched, as displayed
  std::vector<FittingFile> tires, engines, transmissions;
};

// The files whose "Type" is Tire, Engine or Transmission below the vehicle's
// folder, each validated against its template.  For each kind the folder is
// the vehicle file's own or the nearest one above it holding such a file
// (Chrono's uaz/vehicle/ keeps them in uaz/tire/ and uaz/powertrain/,
// fmi/wheeled_vehicle_ptrain/ its tire in fmi/handling_tire/), never the data
// folder itself.
// Ordered best first: tires with the semi-empirical models (TMeasy, Pac02,
// Fiala, TMsimple) before the others and rigid ones last; shaft-based
// engines and transmissions (a torque converter between them) before the
// map-based ones (the engine locked to the wheels through the gear: at a
// standing start on half throttle the corpus's HMMWV spins its wheels, hunts
// between first and second gear and turns 0.02 rad off its line; with its
// shaft files it keeps its line within 1 cm); automatic transmissions before
// manual ones (a scenario's driver shifts nothing).
FittingFiles fitting_files(const ConfigNode& vehicle, const DataPath& data, const PluginRegistry& registry,
                           bool wheeled);

// "  Tire Input File: FILE (Template)" lines, the fitting ones first.
void print_fitting_files(const FittingFiles& f, std::ostream& out);

}  // namespace motive::cli
