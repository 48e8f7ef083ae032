#include "run_assembly.h"
#include "session.h"
#include "vehicle_bundle.h"

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

namespace motive::cli {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

void check(const Status& s, const std::string& what) {
  if (!s.ok) throw std::runtime_error(what + ": " + s.message);
}

// The bodies locked to `spindle` (its wheel, a rim...): they spin with it.
std::set<int> locked_to(const System& system, BodyId spindle) {
  std::set<int> group{spindle.index};
  for (bool grew = true; grew;) {
    grew = false;
    for (int c = 0; c < system.num_constraints(); ++c) {
      const Constraint& k = system.constraint(ConstraintId{c});
      if (std::string(k.kind()) != "lock" || k.nodes().size() != 2) continue;
      const int a = k.nodes()[0].index, b = k.nodes()[1].index;
      if (group.count(a) != group.count(b) && !system.body_fixed(BodyId{group.count(a) ? b : a})) {
        group.insert(a), group.insert(b);
        grew = true;
      }
    }
  }
  return group;
}

// Every moving body translates at the initial speed along the heading; the
// wheels roll without slip on their unloaded radius.  finalize() projects
// the rest (driveline shafts) onto the constraints.
void set_initial_speed(RunAssembly& a, const RunSettings& s) {
  if (s.forward_speed == 0) return;
  System& sys = a.system;
  const Vec3 v_W = s.forward_speed * Vec3(std::cos(s.yaw), std::sin(s.yaw), 0);
  for (int i = 0; i < sys.num_bodies(); ++i)
    if (!sys.body_fixed(BodyId{i})) sys.set_body_velocity(BodyId{i}, v_W, Vec3::Zero());
  for (std::size_t k = 0; k < a.spindles.size() && k < a.tires.size(); ++k) {
    const double r = static_cast<const TireSubsystem*>(a.tires[k].get())->unloaded_radius();
    for (int b : locked_to(sys, a.spindles[k])) {
      // spin about the spindle's y axis, expressed in each body's axes
      const Vec3 w_W = (s.forward_speed / r) * sys.body(a.spindles[k]).R_WB.col(1);
      sys.set_body_velocity(BodyId{b}, v_W, sys.body(BodyId{b}).R_WB.transpose() * w_W);
    }
  }
}

}  // namespace

RunSettings read_run_settings(const ConfigValue& scenario, const std::string& output_override, Diagnostics& d) {
  RunSettings s;
  try {
    s.duration = read_number(scenario, "Duration [s]", 10);
    s.step = read_number(scenario, "Vehicle Step [s]", 2e-3);
    s.tire_step = read_number(scenario, "Tire Step [s]", s.step);
    s.location_W = read_vec3(scenario, "Initial Location [m]", Vec3(0, 0, 0.5));
    s.yaw = read_number(scenario, "Initial Yaw (deg)", 0) * kDeg;
    s.forward_speed = read_number(scenario, "Initial Forward Speed [m/s]", 0);
    if (!(s.duration > 0) || !(s.step > 0) || !(s.tire_step > 0))
      d.error(scenario.where, "\"Duration [s]\", \"Vehicle Step [s]\" and \"Tire Step [s]\" must be > 0 s");
    if (!std::isfinite(s.forward_speed))
      d.error(require(scenario, "Initial Forward Speed [m/s]").where, "the initial speed must be finite");
    if (const ConfigValue* aero = scenario.find("Aerodynamic Drag")) {
      const double cd = read_number(*aero, "Drag Coefficient"), area = read_number(*aero, "Frontal Area [m2]"),
                   rho = read_number(*aero, "Air Density [kg/m3]");
      if (!(cd >= 0) || !(area >= 0) || !(rho >= 0))
        d.error(aero->where, "drag coefficient, frontal area and air density must be >= 0");
      s.drag = 0.5 * cd * area * rho;
    }
    if (const ConfigValue* r = scenario.find("Driver Input Rate Limits")) {
      // each in 1/s of its range (steering [-1, 1], pedals [0, 1]); > 0
      cli::InputRateLimits& l = s.input_rate_limits;
      for (auto [key, rate] : {std::pair{"Steering [1/s]", &l.steering}, std::pair{"Throttle [1/s]", &l.throttle},
                               std::pair{"Braking [1/s]", &l.braking}, std::pair{"Clutch [1/s]", &l.clutch}}) {
        if (!r->find(key)) continue;
        *rate = read_number(*r, key);
        if (!(*rate > 0)) d.error(require(*r, key).where, std::string("\"") + key + "\" must be > 0");
      }
    }
    s.output = output_override;
    if (const ConfigValue* o = scenario.find("Output")) {
      if (s.output.empty()) s.output = read_string(*o, "File", "");
      s.output_rate = read_number(*o, "Rate [Hz]", 50);
      if (!(s.output_rate > 0)) d.error(require(*o, "Rate [Hz]").where, "the output rate must be > 0 Hz");
      s.soil_snapshot_interval = read_number(*o, "Soil Snapshot Interval [s]", s.soil_snapshot_interval);
      if (!(s.soil_snapshot_interval >= 0))
        d.error(require(*o, "Soil Snapshot Interval [s]").where,
                "the soil snapshot interval must be >= 0 s (0: no snapshots)");
    }
    if (s.output.empty()) s.output = "motive_run.csv";
    IntegratorSettings& in = s.integrator;
    in.rho_infinity = 0.7;
    in.max_iterations = 4;
    in.tolerance = 1e-8;
    if (const ConfigValue* c = scenario.find("Integrator")) {
      // "Mode": "newton" (default) or "fast" (one linearized iteration a step)
      const std::string mode = read_string(*c, "Mode", "newton");
      if (mode != "newton" && mode != "fast")
        d.error(require(*c, "Mode").where, "\"Mode\" is \"" + mode + "\"; expected \"newton\" or \"fast\"");
      in.fast_mode = mode == "fast";
      in.rho_infinity = read_number(*c, "Rho Infinity", in.rho_infinity);
      in.max_iterations = static_cast<int>(read_number(*c, "Maximum Iterations", in.max_iterations));
      in.tolerance = read_number(*c, "Tolerance [m]", in.tolerance);
    }
  } catch (const ConfigError& e) {
    d.error(scenario.where, e.what());
  }
  return s;
}

bool instantiate_subsystems(RunAssembly& a, const ConfigTree& tree, PluginRegistry& registry, const DataPath& data,
                            Diagnostics& d) {
  const ConfigValue& scenario = tree.files()[0]->root;
  // a vehicle bundle (vehicle_bundle.h) brings its own tire and powertrain
  const VehicleParts parts = vehicle_parts(tree, node_named_by(tree, "Vehicle Input File"), d);
  auto part = [&](const char* key, const ConfigNode* from_bundle) {
    const ConfigNode* own = node_named_by(tree, key);
    if (from_bundle && own)
      d.warning(own->reference_name->where, std::string("\"") + key + "\" is replaced by the one the vehicle bundle " +
                                                parts.bundle->file->display + " names");
    return from_bundle ? from_bundle : own;
  };
  auto make = [&](const char* key, const ConfigNode* n, bool required) -> SubsystemPtr {
    if (!n) {
      if (required) d.error(scenario.where, std::string("missing \"") + key + "\"");
      return nullptr;
    }
    return instantiate_node(registry, tree, data, *n, d);
  };
  if (d.has_errors()) return false;
  a.vehicle = make("Vehicle Input File", parts.vehicle, true);
  a.terrain = make("Terrain Input File", node_named_by(tree, "Terrain Input File"), true);
  a.driver = make("Driver Input File", node_named_by(tree, "Driver Input File"), true);
  a.engine = make("Engine Input File", part("Engine Input File", parts.engine), false);
  a.transmission = make("Transmission Input File", part("Transmission Input File", parts.transmission), false);
  a.vehicle_sub = dynamic_cast<VehicleSubsystem*>(a.vehicle.get());
  if (a.vehicle && !a.vehicle_sub) d.error(scenario.where, "\"Vehicle Input File\" does not name a vehicle");
  if (d.has_errors() || !instantiate_trailer(a, tree, registry, data, d)) return false;
  return instantiate_tires(a, tree, registry, data, d, part("Tire Input File", parts.tire));
}

void build_system(RunAssembly& a, const RunSettings& s) {
  System& system = a.system;
  system.set_integrator(s.integrator);
  BuildContext vc(system);
  vc.X_VR.translation() = s.location_W;
  vc.X_VR.linear() = Eigen::AngleAxisd(s.yaw, Vec3::UnitZ()).toRotationMatrix();
  check(a.vehicle->initialize(vc), "vehicle");
  a.chassis = a.vehicle_sub->chassis_body();
  for (int i = 0; i < a.vehicle_sub->num_children(); ++i) {
    Subsystem* c = a.vehicle_sub->child(i);
    const std::string cat = c->category();
    if (cat == "Chassis") a.chassis_sub = static_cast<ChassisSubsystem*>(c);
    if (cat == DrivelineSubsystem::kCategory) a.driveshaft = static_cast<DrivelineSubsystem*>(c)->driveshaft();
    // a tracked vehicle's driveline takes the transmission's output the same way
    if (cat == TrackDrivelineSubsystem::kCategory) a.driveshaft = static_cast<TrackDrivelineSubsystem*>(c)->driveshaft();
  }
  if (a.trailer) build_trailer(a, vc.X_WR());
  // the wheel ports as built: the vehicle's, then the trailer's
  {
    std::vector<WheelMount> built = wheel_mounts_of(*a.vehicle_sub);
    if (a.trailer_sub)
      for (const WheelMount& m : wheel_mounts_of(*a.trailer_sub)) built.push_back(m);
    for (std::size_t k = 0; k < a.tires.size() && k < built.size(); ++k) {
      a.mounts[k] = built[k];
      a.spindles.push_back(built[k].spindle);
    }
  }
  auto* terrain = static_cast<TerrainSubsystem*>(a.terrain.get());
  for (std::size_t k = 0; k < a.tires.size(); ++k) {
    auto* tire = static_cast<TireSubsystem*>(a.tires[k].get());
    BuildContext tc(system);
    tc.attach_to = a.spindles[k];
    // a dual wheel's tire sits off the spindle's centre
    if (a.mounts[k].offset != 0) {
      auto* offset = dynamic_cast<OffsetWheelTire*>(tire);
      if (!offset)
        throw std::runtime_error(tire->name() + ": this tire template cannot sit on a dual wheel (off its "
                                 "spindle's centre); choose a force-element tire (TMeasy, Fiala, Pac02...)");
      offset->set_wheel_offset(a.mounts[k].offset);
    }
    tc.X_WV = vc.X_WR();  // the vehicle frame: a tire learns its side from it (Pac02Tire's TYRESIDE)
    check(tire->initialize(tc), tire->name());
    // the tire's mass and inertia ride on the spindle, as Chrono adds a
    // tire's (ChTire::GetAddedMass) to it: without them the HMMWV's wheels
    // had a tenth of their spin inertia (0.69 of 7.4 kg m^2) and 150 kg
    // of unsprung mass went missing
    system.add_body_mass(a.spindles[k], tire->mass(), tire->inertia().asDiagonal());
    tire->set_terrain(terrain);
    tire->set_step(s.tire_step);
  }
  // after the bodies and their contact shapes: a deformable soil adds its
  // elements to the bodies it will carry (SCMTerrain)
  check(a.terrain->initialize(BuildContext(system)), "terrain");
  if (a.engine) {
    BuildContext ec(system);
    ec.chassis = a.chassis;
    ec.attach_to = a.chassis;
    ec.X_WV = vc.X_WR();
    check(a.engine->initialize(ec), "engine");
    a.crankshaft = static_cast<EngineSubsystem*>(a.engine.get())->crankshaft();
  }
  if (a.transmission) {
    BuildContext tc(system);
    tc.chassis = a.chassis;
    tc.attach_to = a.chassis;
    tc.input_shaft = a.crankshaft;
    tc.output_shaft = a.driveshaft;
    check(a.transmission->initialize(tc), "transmission");
  }
  check(a.driver->initialize(BuildContext(system)), "driver");
  set_initial_speed(a, s);
  system.finalize();
}

}  // namespace motive::cli
