#include "track_rig_config.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace motive::cli::track_rig {

namespace {

constexpr const char* kTag = " [TrackTestRig]";

const ConfigNode* node_referred_by(const ConfigTree& tree, const ConfigValue* name) {
  for (const ConfigNode& n : tree.nodes())
    if (name && n.reference_name == name) return &n;
  return nullptr;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

double positive(const ConfigValue& node, const char* key, double fallback, const char* unit) {
  const double v = read_number(node, key, fallback);
  if (!(v > 0) || !std::isfinite(v))
    throw ConfigError(require(node, key).where, std::string("\"") + key + "\": expected a number > 0 " + unit +
                                                    ", got " + require(node, key).describe() + kTag);
  return v;
}

// The stations of the track assembly file, with their arms' reach where the
// suspension file gives "Suspension Arm" hardpoints (Chrono's
// TranslationalDamperSuspension and RotationalDamperSuspension keys).
void read_stations(const ConfigTree& tree, TrackRigConfig& r, const ConfigValue& where) {
  const ConfigValue& track = r.track->value();
  const ConfigValue* list = track.find("Suspension Subsystems");
  if (!list || !list->is_array() || list->elements().empty())
    throw ConfigError(where.where, "\"Track Assembly Input File\": expected a track assembly with \"Suspension "
                                   "Subsystems\", got a " + r.track->label() + kTag);
  for (const ConfigValue& s : list->elements()) {
    StationGeometry g;
    const ConfigNode* n = node_referred_by(tree, s.find("Input File"));
    if (n) {
      g.file = n->file->display;
      const ConfigValue* arm = n->value().find("Suspension Arm");
      const ConfigValue* pivot = arm ? arm->find("Location Chassis") : nullptr;
      const ConfigValue* wheel = arm ? arm->find("Location Wheel") : nullptr;
      if (pivot && wheel && pivot->is_array() && wheel->is_array() && pivot->elements().size() == 3 &&
          wheel->elements().size() == 3 && pivot->elements()[0].is_number() && pivot->elements()[2].is_number() &&
          wheel->elements()[0].is_number() && wheel->elements()[2].is_number()) {
        g.pivot_dx = pivot->elements()[0].number - wheel->elements()[0].number;
        g.pivot_dz = pivot->elements()[2].number - wheel->elements()[2].number;
        g.arm_length = std::hypot(g.pivot_dx, g.pivot_dz);
        // the wheel centre moves on the circle of the arm's length about
        // the pivot: from its height below the pivot up to the top, down
        // to the bottom
        g.max_up = g.arm_length + g.pivot_dz;
        g.max_down = g.arm_length - g.pivot_dz;
      }
    }
    r.stations.push_back(g);
  }
}

void read_posts(const ConfigValue& root, TrackRigConfig& r) {
  const int n = static_cast<int>(r.stations.size());
  const ConfigValue* v = root.find("Posts");
  if (!v) {
    for (int k = 0; k < n; ++k) r.posts.push_back(k);
    return;
  }
  if (!v->is_array())
    throw ConfigError(v->where, "\"Posts\": expected a list of road-wheel station indices, got " + v->describe() + kTag);
  for (const ConfigValue& e : v->elements()) {
    if (!e.is_number() || !e.integral || e.number < 0 || e.number >= n)
      throw ConfigError(e.where, "\"Posts\": expected a station index from 0 to " + std::to_string(n - 1) + " (" +
                                     r.track->file->display + " has " + std::to_string(n) +
                                     " road-wheel station(s)), got " + e.describe() + kTag);
    r.posts.push_back(static_cast<int>(e.number));
  }
}

// The travel must stay inside every swept arm's circle.
void check_travel(const ConfigValue& root, const TrackRigConfig& r) {
  std::vector<int> swept = r.single ? r.posts : std::vector<int>{};
  if (r.parallel)
    for (int k = 0; k < static_cast<int>(r.stations.size()); ++k) swept.push_back(k);
  for (int k : swept) {
    const StationGeometry& g = r.stations[k];
    if (std::isnan(g.arm_length)) continue;
    if (r.travel >= g.max_up || r.travel >= g.max_down) {
      const ConfigValue* t = root.find("Post Travel [m]");
      throw ConfigError(t ? t->where : root.where,
                        "\"Post Travel [m]\": expected less than the arm of station " + std::to_string(k) + " allows (" +
                            g.file + ": /Suspension Arm from Location Chassis to Location Wheel, " +
                            fmt(g.arm_length) + " m long, reaches " + fmt(g.max_up) + " m up and " +
                            fmt(g.max_down) + " m down), got " + fmt(r.travel) + " m" + kTag);
    }
  }
}

void read_sweeps(const ConfigValue& root, TrackRigConfig& r) {
  if (const ConfigValue* s = root.find("Sweeps")) {
    if (const ConfigValue* n = s->find("Points")) {
      if (!n->is_number() || !n->integral || n->number < 2 || n->number > 101)
        throw ConfigError(n->where, "\"Points\": expected a whole number from 2 to 101, got " + n->describe() + kTag);
      r.points = static_cast<int>(n->number);
    }
    r.move_time = positive(*s, "Move Time [s]", r.move_time, "s");
    r.hold_time = positive(*s, "Hold Time [s]", r.hold_time, "s");
    r.settle_time = positive(*s, "Settle Time [s]", r.settle_time, "s");
    r.sample_window = positive(*s, "Sample Window [s]", r.sample_window, "s");
    r.single = read_bool(*s, "Single Posts", r.single);
    r.parallel = read_bool(*s, "Parallel Travel", r.parallel);
  }
  for (const char* key : {"Sprocket Speed [rad/s]", "Sprocket Torque [N m]"})
    if (root.find(key)) {
      (key[9] == 'S' ? r.sprocket_speed : r.sprocket_torque) = read_number(root, key);
      if (!std::isfinite(read_number(root, key)))
        throw ConfigError(require(root, key).where, "expected a finite number" + std::string(kTag));
    }
  if (!std::isnan(r.sprocket_speed) && !std::isnan(r.sprocket_torque))
    throw ConfigError(require(root, "Sprocket Torque [N m]").where,
                      "expected \"Sprocket Speed [rad/s]\" or \"Sprocket Torque [N m]\", got both" + std::string(kTag));
  r.chassis_mass = positive(root, "Chassis Mass [kg]", r.chassis_mass, "kg");
  r.gravity = read_number(root, "Gravity [m/s2]", r.gravity);
  if (!std::isfinite(r.gravity))
    throw ConfigError(require(root, "Gravity [m/s2]").where, "expected a finite number" + std::string(kTag));
  r.step = positive(root, "Step [s]", r.step, "s");
  if (const ConfigValue* c = root.find("Integrator")) {
    const std::string mode = read_string(*c, "Mode", "newton");
    if (mode != "newton" && mode != "fast")
      throw ConfigError(require(*c, "Mode").where, "\"Mode\": expected \"newton\" or \"fast\", got \"" + mode + "\"" + kTag);
    IntegratorSettings& in = r.integrator;
    in.fast_mode = mode == "fast";
    in.rho_infinity = read_number(*c, "Rho Infinity", in.rho_infinity);
    if (!(in.rho_infinity >= 0 && in.rho_infinity <= 1))
      throw ConfigError(require(*c, "Rho Infinity").where, "\"Rho Infinity\": expected a number from 0 to 1, got " +
                                                             require(*c, "Rho Infinity").describe() + kTag);
    if (const ConfigValue* n = c->find("Maximum Iterations")) {
      if (!n->is_number() || !n->integral || n->number < 1 || n->number > 100)
        throw ConfigError(n->where, "\"Maximum Iterations\": expected a whole number from 1 to 100, got " +
                                        n->describe() + kTag);
      in.max_iterations = static_cast<int>(n->number);
    }
    in.tolerance = positive(*c, "Tolerance [m]", in.tolerance, "m");
  }
}

}  // namespace

TrackRigConfig read_track_rig_config(const ConfigTree& tree, const std::string& output, const std::string& report,
                                     Diagnostics& d) {
  TrackRigConfig r;
  const ConfigValue& root = tree.files()[0]->root;
  try {
    r.name = read_string(root, "Name", r.name);
    const std::string type = read_string(root, "Type", "TrackTestRig");
    const ConfigValue* where = &root;
    if (type == "TrackAssembly") {
      // a track assembly file itself, as Chrono's ChTrackTestRig(filename)
      // takes one: the default sweeps
      for (const ConfigNode& n : tree.nodes())
        if (n.file == tree.files()[0].get() && !n.reference_name) r.track = &n;
      if (!r.track) throw ConfigError(root.where, "the track assembly file describes no subsystem" + std::string(kTag));
      r.name = "track rig: " + r.name;
    } else {
      if (type != "TrackTestRig")
        throw ConfigError(require(root, "Type").where, "expected \"Type\": \"TrackTestRig\" (a rig config) or "
                                                       "\"TrackAssembly\" (a track assembly file), got \"" + type + "\"");
      const ConfigValue& tf = require(root, "Track Assembly Input File");
      where = &tf;
      r.track = node_referred_by(tree, &tf);
      if (!r.track)
        throw ConfigError(tf.where, "\"Track Assembly Input File\" names no readable track assembly file" +
                                        std::string(kTag));
      if (r.track->type != "TrackAssembly")
        throw ConfigError(tf.where, "\"Track Assembly Input File\": expected a TrackAssembly file, got a " +
                                        r.track->label() + kTag);
    }
    const ConfigValue& tf = *where;
    const ConfigValue* travel = root.find("Post Travel [m]");
    if (travel) r.travel = positive(root, "Post Travel [m]", 0, "m");
    read_sweeps(root, r);
    read_stations(tree, r, tf);
    read_posts(root, r);
    check_travel(root, r);
    if (const ConfigValue* o = root.find("Output")) {
      r.output = read_string(*o, "File", r.output);
      r.report = read_string(*o, "Report", "");
    }
  } catch (const ConfigError& e) {
    d.error({}, e.what());  // the message starts with its own file:line:col
  }
  if (!output.empty()) r.output = output;
  if (!report.empty()) r.report = report;
  return r;
}

}  // namespace motive::cli::track_rig
