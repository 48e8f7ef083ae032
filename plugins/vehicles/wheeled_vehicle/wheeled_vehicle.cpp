// Vehicle WheeledVehicle: a chassis, any rear units (rear chassis, each
// joined to the unit in front by a chassis connector), any number of axles (each a suspension
// at its location, left and right wheels and brakes, an optional steering
// index), any number of steering mechanisms, an optional driveline over the
// listed axles.  Chrono's vehicle JSON as it is (see docs/vehicle_assembly.md
// for the order in which children are built and the ports they receive).
//
// Frames: V the vehicle (chassis) reference frame, R a child's reference
// frame, placed at X_VR from the "... Location" / "Orientation" keys; the
// vehicle itself is placed at X_WV by whoever builds it.  A rear unit's
// frame U sits at X_VU: the front unit's rear connector on the rear unit's
// front connector, axes of the front unit (Chrono::Vehicle ChChassisRear::
// Initialize, release 9).  "Chassis Index" (of an axle, a steering, a rear
// unit) keeps Chrono's meaning: -1 the main chassis, k >= 0 the k-th rear unit.
// A subchassis (the MTV's walking beams) sits on the unit its "Chassis Index"
// names, at its "Subchassis Location" in that unit's axes; an axle with a
// "Subchassis Index" hands that subchassis's beams to its suspension
// (BuildContext::subchassis_beams), which chooses what attaches to them
// (Chrono::Vehicle WheeledVehicle.cpp and ChSuspension::Initialize, release 9/10).
#include "../common/axle_wheels.h"
#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/subsystem_group.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins {

namespace {

constexpr motive_param kChassisRef[] = {param::file("Input File", "the chassis")};
constexpr motive_param kRearChassisParams[] = {
    param::file("Input File", "the rear unit's chassis (a ChassisRear file)"),
    param::file("Connector Input File", "the joint to the unit in front (a ChassisConnector file)"),
    param::integer("Chassis Index", "the unit in front: -1 the main chassis, k an earlier rear unit").at_least(-1),
    param::boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kSubchassisParams[] = {
    param::file("Input File", "the subchassis (a Subchassis file)"),
    param::vector3("Subchassis Location", "m", "its reference frame origin in the unit's frame (axes of the unit)"),
    param::integer("Chassis Index", "the unit it sits on: -1 the main chassis, k the k-th rear unit").at_least(-1),
};
constexpr motive_param kAxleParams[] = {
    param::file("Suspension Input File", "the axle's suspension"),
    param::vector3("Suspension Location", "m", "the suspension's reference frame origin in V"),
    param::integer("Steering Index", "the steering mechanism its tierods attach to").optional("none").at_least(0),
    param::file("Left Wheel Input File", "left wheel").optional(),
    param::file("Right Wheel Input File", "right wheel").optional(),
    param::file("Left Brake Input File", "left brake").optional(),
    param::file("Right Brake Input File", "right brake").optional(),
    param::file("Antirollbar Input File", "anti-roll bar on this axle's suspension").optional(),
    param::vector3("Antirollbar Location", "m", "anti-roll bar location in V").optional(),
    param::integer("Chassis Index", "the unit it sits on: -1 the main chassis, k the k-th rear unit")
        .optional("-1")
        .at_least(-1),
    param::integer("Subchassis Index", "the subchassis whose beams its suspension attaches to, by index in "
                   "Subchassis").optional("none").at_least(0),
    // Chrono's dual wheels (ChAxle with four wheels on the two spindles,
    // inner and outer at -/+ half the separation; axle_wheels.h)
    param::number("Wheel Separation", "m", "dual wheels: inner to outer wheel centre").optional().greater_than(0),
    param::file("Left Inside Wheel Input File", "dual wheels: inner left wheel").optional(),
    param::file("Right Inside Wheel Input File", "dual wheels: inner right wheel").optional(),
    param::file("Left Outside Wheel Input File", "dual wheels: outer left wheel").optional(),
    param::file("Right Outside Wheel Input File", "dual wheels: outer right wheel").optional(),
};
constexpr motive_param kSteeringParams[] = {
    param::file("Input File", "the steering mechanism"),
    param::vector3("Location", "m", "its reference frame origin in V"),
    param::quaternion("Orientation", "its reference frame orientation in V").optional("[1, 0, 0, 0]"),
    param::integer("Chassis Index", "the unit it sits on: -1 the main chassis, k the k-th rear unit")
        .optional("-1")
        .at_least(-1),
};
constexpr motive_param kDrivelineParams[] = {
    param::file("Input File", "the driveline"),
    param::numbers("Suspension Indexes", "", "the driven axles, by index in Axles"),
};
constexpr motive_param kParams[] = {
    param::object("Chassis", kChassisRef, "the chassis, whose frame is the vehicle frame V").optional("required"),
    param::array("Axles", kAxleParams, "axles, numbered from the front").optional("required"),
    param::array("Steering Subsystems", kSteeringParams, "steering mechanisms").optional("none"),
    param::object("Driveline", kDrivelineParams, "the driveline").optional("none"),
    param::number("Wheelbase", "m", "distance between the front and rear axles").optional().greater_than(0),
    param::number("Minimum Turning Radius", "m", "at full steering, for checks").optional().greater_than(0),
    param::number("Maximum Steering Angle (deg)", "deg", "of the inner front wheel").optional().at_least(0),
    param::array("Rear Chassis", kRearChassisParams, "rear units (articulated vehicles, trucks), each with its "
                 "connector").optional("none"),
    param::array("Subchassis", kSubchassisParams, "subchassis (walking beams) on the chassis or a rear unit")
        .optional("none"),
    // Chrono's co-simulation specifications use this template name for a
    // wrapper naming a vehicle file, its tires and powertrain
    param::any("Vehicle", "co-simulation wrapper: the vehicle file (not supported yet)").optional(),
    param::any("Tire", "co-simulation wrapper: the tires (not supported yet)").optional(),
    param::any("Powertrain", "co-simulation wrapper: the powertrain (not supported yet)").optional(),
    param::any("Zombie", "co-simulation wrapper: visualization (not supported yet)").optional(),
};

template <class T>
std::shared_ptr<T> as(const std::shared_ptr<Subsystem>& s, const SourceLocation& where, const char* category) {
  if (!s) throw std::runtime_error("");  // the factory reported why
  if (std::string(s->category()) != category)
    throw ConfigError(where, "expected a " + std::string(category) + " file, got a " + s->category());
  return std::static_pointer_cast<T>(s);
}

Eigen::Isometry3d placement(const Vec3& p, const Quat& q = Quat::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

class WheeledVehicle final : public SubsystemGroup<VehicleSubsystem>, public WheelPorts {
 public:
  static constexpr const char* kTemplate = "WheeledVehicle";
  static constexpr const char* kMeaning = "chassis, axles with suspensions, wheels and brakes, steerings, a driveline";
  static std::span<const motive_param> parameters() { return kParams; }

  // A rear unit: its chassis, the connector to the unit in front (index
  // `front`, -1 the main chassis) and its frame U in V.
  struct RearUnit {
    std::shared_ptr<ChassisRearSubsystem> chassis;
    std::shared_ptr<ChassisConnectorSubsystem> connector;
    int front = -1;
    Eigen::Isometry3d X_VU = Eigen::Isometry3d::Identity();
  };
  struct Subchassis {
    std::shared_ptr<SubchassisSubsystem> subchassis;
    int unit = -1;
    Eigen::Isometry3d X_VR = Eigen::Isometry3d::Identity();
  };
  struct Axle {
    std::shared_ptr<SuspensionSubsystem> suspension;
    int unit = -1;  // the chassis it sits on: -1 main, k rear unit k
    int subchassis = -1;  // "Subchassis Index", -1 none
    std::string files[3];  // suspension, left and right wheel files as the vehicle file names them
    Eigen::Isometry3d X_VR = Eigen::Isometry3d::Identity();
    int steering = -1;
    vehicle_common::AxleWheels wheels;  // and brakes
    std::shared_ptr<Subsystem> antiroll_bar;
    Eigen::Isometry3d X_VA = Eigen::Isometry3d::Identity();  // the bar's frame in V
  };
  struct Steering {
    std::shared_ptr<SteeringSubsystem> mechanism;
    int unit = -1;
    Eigen::Isometry3d X_VR = Eigen::Isometry3d::Identity();
  };

  WheeledVehicle(const ConfigValue& config, const CreateContext& context)
      : SubsystemGroup(read_string(config, "Name", "vehicle")) {
    if (!context.factory) throw std::runtime_error("WheeledVehicle must be built from a config tree (no subsystem factory)");
    SubsystemFactory& make = *context.factory;
    if (const ConfigValue* v = config.find("Vehicle"))
      throw ConfigError(v->where, "the co-simulation wrapper form (Vehicle, Tire, Powertrain Input Files) is not "
                                  "supported yet; simulate the vehicle file it names");
    const ConfigValue& chassis = require(config, "Chassis");
    chassis_ = as<ChassisSubsystem>(make.create(chassis, "Input File"), chassis.where, "Chassis");
    order_.push_back(chassis_.get());
    if (const ConfigValue* list = config.find("Rear Chassis")) read_rear_units(*list, make);
    if (const ConfigValue* list = config.find("Subchassis"))
      for (const ConfigValue& s : list->elements()) {
        Subchassis sc;
        sc.subchassis = as<SubchassisSubsystem>(make.create(s, "Input File"), s.where, "Subchassis");
        sc.unit = unit_index(s);  // required by kSubchassisParams
        sc.X_VR = unit_frame(sc.unit) * placement(read_vec3(s, "Subchassis Location"));
        order_.push_back(sc.subchassis.get());
        subchassis_.push_back(std::move(sc));
      }

    if (const ConfigValue* list = config.find("Steering Subsystems"))
      for (const ConfigValue& s : list->elements()) {
        Steering st;
        st.mechanism = as<SteeringSubsystem>(make.create(s, "Input File"), s.where, "Steering");
        st.unit = unit_index(s);
        st.X_VR = unit_frame(st.unit) * placement(read_vec3(s, "Location"), read_quat(s, "Orientation", Quat::Identity()));
        order_.push_back(st.mechanism.get());
        steerings_.push_back(std::move(st));
      }

    const ConfigValue& axles = require(config, "Axles");
    if (axles.elements().empty()) throw ConfigError(axles.where, "a wheeled vehicle needs at least one axle");
    for (const ConfigValue& a : axles.elements()) {
      Axle axle;
      axle.suspension = as<SuspensionSubsystem>(make.create(a, "Suspension Input File"), a.where, "Suspension");
      axle.unit = unit_index(a);
      axle.X_VR = unit_frame(axle.unit) * placement(read_vec3(a, "Suspension Location"));
      if (const ConfigValue* si = a.find("Subchassis Index")) {
        axle.subchassis = static_cast<int>(si->number);
        if (!si->integral || axle.subchassis < 0 || axle.subchassis >= static_cast<int>(subchassis_.size()))
          throw ConfigError(si->where, "subchassis index " + si->describe() + " names no subchassis (the vehicle has " +
                                           std::to_string(subchassis_.size()) + " in \"Subchassis\")");
      }
      axle.files[0] = read_string(a, "Suspension Input File", "");
      axle.files[1] = read_string(a, "Left Wheel Input File", "");
      axle.files[2] = read_string(a, "Right Wheel Input File", "");
      if (const ConfigValue* si = a.find("Steering Index")) {
        axle.steering = static_cast<int>(si->number);
        if (axle.steering >= static_cast<int>(steerings_.size()))
          throw ConfigError(si->where, "steering index " + std::to_string(axle.steering) + " is past the " +
                                           std::to_string(steerings_.size()) + " steering subsystem(s)");
      }
      order_.push_back(axle.suspension.get());
      axle.wheels = vehicle_common::read_axle_wheels(a, make, order_);
      if (a.find("Antirollbar Input File")) {
        axle.antiroll_bar = as<Subsystem>(make.create(a, "Antirollbar Input File"), a.where, "Antirollbar");
        axle.X_VA = unit_frame(axle.unit) * placement(read_vec3(a, "Antirollbar Location"));
        order_.push_back(axle.antiroll_bar.get());
      }
      axles_.push_back(std::move(axle));
    }
    name_children();

    if (const ConfigValue* d = config.find("Driveline")) {
      driveline_ = as<DrivelineSubsystem>(make.create(*d, "Input File"), d->where, "Driveline");
      const ConfigValue& indexes = require(*d, "Suspension Indexes");
      for (const ConfigValue& i : indexes.elements()) {
        const int k = static_cast<int>(i.number);
        if (!i.integral || k < 0 || k >= static_cast<int>(axles_.size()))
          throw ConfigError(i.where, "driven axle " + i.describe() + " does not exist (the vehicle has " +
                                         std::to_string(axles_.size()) + " axle(s))");
        driven_.push_back(k);
      }
      order_.push_back(driveline_.get());
    }
  }

  void read_rear_units(const ConfigValue& list, SubsystemFactory& make) {
    for (const ConfigValue& r : list.elements()) {
      RearUnit u;
      u.chassis = as<ChassisRearSubsystem>(make.create(r, "Input File"), r.where, "ChassisRear");
      u.connector = as<ChassisConnectorSubsystem>(make.create(r, "Connector Input File"), r.where, "ChassisConnector");
      const ConfigValue& index = require(r, "Chassis Index");
      u.front = static_cast<int>(index.number);
      // the unit in front is placed first (Chrono initializes them in list order)
      if (!index.integral || u.front >= static_cast<int>(rear_.size()))
        throw ConfigError(index.where, "the unit in front must be -1 (the main chassis) or an earlier rear unit (" +
                                           (rear_.empty() ? std::string("none before this one")
                                                          : "0 to " + std::to_string(rear_.size() - 1)) +
                                           "), got " + index.describe());
      const Vec3 front_connector_V = unit_frame(u.front) * rear_connector(u.front);
      u.X_VU = unit_frame(u.front);
      u.X_VU.translation() = front_connector_V - u.X_VU.linear() * u.chassis->front_connector_R();
      order_.push_back(u.chassis.get());
      order_.push_back(u.connector.get());
      rear_.push_back(std::move(u));
    }
  }
  // The unit an axle or a steering names with "Chassis Index" (-1 when absent).
  int unit_index(const ConfigValue& node) const {
    const ConfigValue* index = node.find("Chassis Index");
    if (!index) return -1;
    const int k = static_cast<int>(index->number);
    if (!index->integral || k < -1 || k >= static_cast<int>(rear_.size()))
      throw ConfigError(index->where, "chassis index " + index->describe() + " names no unit (-1 the main chassis, " +
                                          std::to_string(rear_.size()) + " rear unit(s))");
    return k;
  }
  Eigen::Isometry3d unit_frame(int k) const { return k < 0 ? Eigen::Isometry3d::Identity() : rear_[k].X_VU; }
  Vec3 rear_connector(int k) const { return k < 0 ? chassis_->rear_connector_R() : rear_[k].chassis->rear_connector_R(); }
  BodyId unit_body(int k) const { return k < 0 ? chassis_->body() : rear_[k].chassis->body(); }

  // Wheels and brakes carry their position; a suspension or steering file
  // used twice gets its axle or index.
  void name_children() {
    for (std::size_t i = 0; i < axles_.size(); ++i) {
      Axle& a = axles_[i];
      vehicle_common::name_axle_wheels(a.wheels, static_cast<int>(i));
      if (a.antiroll_bar) a.antiroll_bar->rename(a.antiroll_bar->name() + " [axle " + std::to_string(i) + "]");
    }
    auto used_twice = [this](const std::string& n) {
      int count = 0;
      for (const Subsystem* s : order_) count += s->name() == n;
      return count > 1;
    };
    std::vector<std::string> suspension_names, steering_names;
    for (const Axle& a : axles_) suspension_names.push_back(a.suspension->name());
    for (const Steering& s : steerings_) steering_names.push_back(s.mechanism->name());
    for (std::size_t i = 0; i < axles_.size(); ++i)
      if (used_twice(suspension_names[i])) axles_[i].suspension->rename(suspension_names[i] + " [axle " + std::to_string(i) + "]");
    for (std::size_t j = 0; j < steerings_.size(); ++j)
      if (used_twice(steering_names[j])) steerings_[j].mechanism->rename(steering_names[j] + " [steering " + std::to_string(j) + "]");
    std::vector<std::string> rear_names, connector_names;
    for (const RearUnit& u : rear_) rear_names.push_back(u.chassis->name()), connector_names.push_back(u.connector->name());
    for (std::size_t k = 0; k < rear_.size(); ++k) {
      if (used_twice(rear_names[k])) rear_[k].chassis->rename(rear_names[k] + " [unit " + std::to_string(k) + "]");
      if (used_twice(connector_names[k])) rear_[k].connector->rename(connector_names[k] + " [unit " + std::to_string(k) + "]");
    }
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      const Eigen::Isometry3d X_WV = ctx.X_WR();
      auto build = [&](Subsystem& s, BuildContext c) {
        c.X_WV = X_WV;
        const Status st = s.initialize(c);
        if (!st.ok) throw std::runtime_error(s.name() + ": " + st.message);
      };
      build(*chassis_, BuildContext(ctx.system));
      const BodyId main_chassis = chassis_->body();
      for (RearUnit& u : rear_) {
        BuildContext c(ctx.system);
        c.X_VR = u.X_VU;
        c.attach_to = unit_body(u.front);
        c.chassis = unit_body(u.front);
        build(*u.chassis, c);
        BuildContext j(ctx.system);
        j.X_VR = u.X_VU * placement(u.chassis->front_connector_R());
        j.attach_to = u.chassis->body();
        j.chassis = unit_body(u.front);
        build(*u.connector, j);
      }
      for (Subchassis& sc : subchassis_) {
        BuildContext c(ctx.system);
        c.X_VR = sc.X_VR;
        c.attach_to = unit_body(sc.unit);
        c.chassis = unit_body(sc.unit);
        build(*sc.subchassis, c);
      }
      for (Steering& st : steerings_) {
        const BodyId chassis = unit_body(st.unit);
        BuildContext c(ctx.system);
        c.X_VR = st.X_VR;
        c.attach_to = chassis;
        c.chassis = chassis;
        build(*st.mechanism, c);
      }
      for (Axle& a : axles_) {
        const BodyId chassis = unit_body(a.unit);
        BuildContext c(ctx.system);
        c.X_VR = a.X_VR;
        c.attach_to = chassis;
        c.chassis = chassis;
        if (a.steering >= 0) c.steering_link = steerings_[a.steering].mechanism->steering_link();
        if (a.subchassis >= 0) {
          const SubchassisSubsystem& sc = *subchassis_[a.subchassis].subchassis;
          c.subchassis_beams = {sc.beam(Side::Left), sc.beam(Side::Right)};
        }
        build(*a.suspension, c);
        vehicle_common::build_axle_wheels(a.wheels, *a.suspension, ctx.system, X_WV, a.X_VR, chassis, a.files[0]);
        if (a.antiroll_bar) {
          BuildContext b(ctx.system);
          b.X_VR = a.X_VA;
          b.attach_to = chassis;
          b.chassis = chassis;
          b.antiroll_bodies = {a.suspension->antiroll_body(Side::Left), a.suspension->antiroll_body(Side::Right)};
          build(*a.antiroll_bar, b);
        }
      }
      // the driveline reacts on the main chassis, whichever unit its axles
      // sit on (Chrono::Vehicle WheeledVehicle::Initialize, release 9)
      if (driveline_) {
        BuildContext c(ctx.system);
        c.attach_to = main_chassis;
        c.chassis = main_chassis;
        for (int k : driven_)
          c.driven_axles.push_back({axles_[k].suspension->axle(Side::Left), axles_[k].suspension->axle(Side::Right)});
        build(*driveline_, c);
      }
    });
  }

  BodyId chassis_body() const noexcept override { return chassis_->body(); }
  std::vector<WheelMount> wheel_mounts() const override {
    std::vector<WheelMount> mounts;
    for (std::size_t i = 0; i < axles_.size(); ++i)
      vehicle_common::append_wheel_mounts(axles_[i].wheels, *axles_[i].suspension, static_cast<int>(i), mounts);
    return mounts;
  }

 private:
  std::shared_ptr<ChassisSubsystem> chassis_;
  std::vector<RearUnit> rear_;
  std::vector<Subchassis> subchassis_;
  std::vector<Steering> steerings_;
  std::vector<Axle> axles_;
  std::shared_ptr<DrivelineSubsystem> driveline_;
  std::vector<int> driven_;
  // order_ (SubsystemGroup), the build order: chassis, rear units and
  // connectors, subchassis, steerings, per axle suspension, wheels, brakes;
  // driveline
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_wheeled_vehicle", "0.1.0", motive::plugins::WheeledVehicle)
