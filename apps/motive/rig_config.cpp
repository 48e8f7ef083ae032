#include "rig_config.h"

#include <cmath>
#include <string>

namespace motive::cli::rig {

namespace {

const ConfigNode* node_referred_by(const ConfigTree& tree, const ConfigValue* name) {
  for (const ConfigNode& n : tree.nodes())
    if (name && n.reference_name == name) return &n;
  return nullptr;
}

// A list of whole numbers >= 0.
std::vector<int> read_indices(const ConfigValue& node, const char* key, bool required) {
  std::vector<int> out;
  const ConfigValue* v = node.find(key);
  if (!v) {
    if (required) throw ConfigError(node.where, std::string("missing \"") + key + "\" [SuspensionTestRig]");
    return out;
  }
  if (!v->is_array())
    throw ConfigError(v->where, std::string("\"") + key + "\": expected a list of indices, got " + v->describe() +
                                    " [SuspensionTestRig]");
  for (const ConfigValue& e : v->elements()) {
    if (!e.is_number() || !e.integral || e.number < 0)
      throw ConfigError(e.where, std::string("\"") + key + "\": expected a whole number >= 0, got " + e.describe() +
                                     " [SuspensionTestRig]");
    out.push_back(static_cast<int>(e.number));
  }
  return out;
}

double positive(const ConfigValue& node, const char* key, double fallback, const char* unit) {
  const double v = read_number(node, key, fallback);
  if (!(v > 0) || !std::isfinite(v))
    throw ConfigError(require(node, key).where, std::string("\"") + key + "\": expected a number > 0 " + unit +
                                                    ", got " + require(node, key).describe());
  return v;
}

void read_sweeps(const ConfigValue& c, RigConfig& r) {
  if (const ConfigValue* s = c.find("Sweeps")) {
    if (const ConfigValue* n = s->find("Points")) {
      if (!n->is_number() || !n->integral || n->number < 3 || n->number > 1001)
        throw ConfigError(n->where, "\"Points\": expected a whole number from 3 to 1001, got " + n->describe());
      r.points = static_cast<int>(n->number);
    }
    r.move_time = positive(*s, "Move Time [s]", r.move_time, "s");
    r.hold_time = positive(*s, "Hold Time [s]", r.hold_time, "s");
    r.settle_time = positive(*s, "Settle Time [s]", r.settle_time, "s");
    r.parallel = read_bool(*s, "Parallel Travel", r.parallel);
    r.roll = read_bool(*s, "Roll Travel", r.roll);
    r.steering = read_bool(*s, "Steering", r.steering);
    r.compliance = read_bool(*s, "Compliance", r.compliance);
  }
  r.lateral_force = positive(c, "Lateral Force [N]", r.lateral_force, "N");
  r.longitudinal_force = positive(c, "Longitudinal Force [N]", r.longitudinal_force, "N");
  r.aligning_moment = positive(c, "Aligning Moment [N m]", r.aligning_moment, "N m");
  if (c.find("Tire Radius [m]")) r.tire_radius = positive(c, "Tire Radius [m]", 0, "m");
  r.gravity = read_number(c, "Gravity [m/s2]", r.gravity);
  if (!std::isfinite(r.gravity)) throw ConfigError(require(c, "Gravity [m/s2]").where, "expected a finite number");
  r.step = positive(c, "Step [s]", r.step, "s");
  if (c.find("Wheelbase [m]")) r.wheelbase = positive(c, "Wheelbase [m]", 0, "m");
}

// The vehicle file's axles: how many, and the steering each names.
void read_vehicle(RigConfig& out, const ConfigValue& rig) {
  const RigConfig& r = out;
  const ConfigValue& v = r.vehicle->value();
  const ConfigValue* axles = v.find("Axles");
  if (!axles || !axles->is_array())
    throw ConfigError(require(rig, "Vehicle Input File").where,
                      "\"Vehicle Input File\" names no wheeled vehicle with \"Axles\" (got a " + r.vehicle->label() +
                          ") [SuspensionTestRig]");
  for (const ConfigValue& a : axles->elements()) {
    const ConfigValue* s = a.find("Steering Index");
    out.axle_steering.push_back(s && s->is_number() ? static_cast<int>(s->number) : -1);
  }
  if (std::isnan(out.wheelbase)) out.wheelbase = read_number(v, "Wheelbase", out.wheelbase);
  const ConfigValue* steerings = v.find("Steering Subsystems");
  const int num_steerings = steerings && steerings->is_array() ? static_cast<int>(steerings->elements().size()) : 0;
  const ConfigValue& ia = require(rig, "Test Axle Indices");
  for (std::size_t k = 0; k < out.axles.size(); ++k)
    if (out.axles[k] >= static_cast<int>(out.axle_steering.size()))
      throw ConfigError(ia.elements()[k].where, "\"Test Axle Indices\": axle " + std::to_string(out.axles[k]) +
                                                  " does not exist (" + r.vehicle->file->display + " has " +
                                                  std::to_string(out.axle_steering.size()) +
                                                  " axle(s)) [SuspensionTestRig]");
  for (std::size_t k = 0; k < out.steerings.size(); ++k) {
    const int s = out.steerings[k];
    const ConfigValue& where = require(rig, "Test Steering Indices").elements()[k];
    if (s >= num_steerings)
      throw ConfigError(where.where, "\"Test Steering Indices\": steering " + std::to_string(s) + " does not exist (" +
                                   r.vehicle->file->display + " has " + std::to_string(num_steerings) +
                                   " steering subsystem(s)) [SuspensionTestRig]");
    bool steers_tested = false;
    std::string steered;
    for (int a : out.axles) {
      steers_tested = steers_tested || out.axle_steering[a] == s;
      steered += (steered.empty() ? "" : ", ") + std::to_string(a) + " (" +
                 (out.axle_steering[a] < 0 ? std::string("not steerable") :
                                             "steering " + std::to_string(out.axle_steering[a])) + ")";
    }
    if (!steers_tested)
      throw ConfigError(where.where, "\"Test Steering Indices\": steering " + std::to_string(s) +
                                   " steers none of the tested axles: expected the steering index of a tested "
                                   "axle, got " + std::to_string(s) + " for axle(s) " + steered +
                                   " [SuspensionTestRig]");
  }
}

}  // namespace

RigConfig read_rig_config(const ConfigTree& tree, const std::string& output, const std::string& report,
                          Diagnostics& d) {
  RigConfig r;
  const ConfigValue& root = tree.files()[0]->root;
  try {
    r.name = read_string(root, "Name", r.name);
    r.rig = &root;
    if (const ConfigValue* f = root.find("Rig Input File")) {
      const ConfigNode* n = node_referred_by(tree, f);
      if (!n) throw ConfigError(f->where, "\"Rig Input File\" names no readable rig file");
      r.rig = &n->value();
    }
    const ConfigValue& rig = *r.rig;
    const std::string type = read_string(rig, "Type", "SuspensionTestRig");
    if (type != "SuspensionTestRig")
      throw ConfigError(require(rig, "Type").where, "expected \"Type\": \"SuspensionTestRig\", got \"" + type + "\"");
    const ConfigValue& vf = require(rig, "Vehicle Input File");
    r.vehicle = node_referred_by(tree, &vf);
    if (!r.vehicle) throw ConfigError(vf.where, "\"Vehicle Input File\" names no vehicle file [SuspensionTestRig]");
    r.axles = read_indices(rig, "Test Axle Indices", true);
    if (r.axles.empty())
      throw ConfigError(require(rig, "Test Axle Indices").where, "\"Test Axle Indices\": expected at least one axle");
    r.steerings = read_indices(rig, "Test Steering Indices", false);
    if (rig.find("Test Subchassis Indices"))
      d.warning(require(rig, "Test Subchassis Indices").where,
                "\"Test Subchassis Indices\": not supported yet; the vehicle builds its subchassis and the rig does not move them");
    if (rig.find("Initial Ride Height")) r.ride_height = positive(rig, "Initial Ride Height", 0, "m");
    r.displacement_limit = positive(rig, "Displacement Limit", r.displacement_limit, "m");
    read_sweeps(root, r);
    if (std::isnan(r.ride_height) && std::isnan(r.tire_radius))
      throw ConfigError(rig.where, "neither \"Initial Ride Height\" (the rig file) nor \"Tire Radius [m]\" (the rig "
                                   "config) is given: the contact centre, where the compliance loads act, is unknown");
    read_vehicle(r, rig);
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

}  // namespace motive::cli::rig
