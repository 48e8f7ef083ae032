// Trailer WheeledTrailer: a towed unit, Chrono::Vehicle's WheeledTrailer
// (ChWheeledTrailer and its JSON reader, release 9/10): a rear chassis (a
// ChassisRear file), the connector that joins it to the towing vehicle (a
// ChassisConnector file, the hitch), and axles with suspensions, wheels
// (single or dual) and optional brakes.  No steering, no driveline.
//
// Frames: the run builds it with X_VR = a frame at the towing chassis's rear
// connector, axes of the towing vehicle V (TrailerSubsystem).  The trailer's
// frame U is that frame moved so that the trailer chassis's "Front Connector
// Location" lands on it (Chrono's ChChassisRear::Initialize); axles sit at
// their "Suspension Location" in U.
//
// Checked when the file is read: the hitch (the chassis's front connector)
// must lie ahead of every axle, as on a drawbar; a hitch behind or over an
// axle is off the trailer's chassis and the trailer could not stand.
#include "../common/axle_wheels.h"
#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/subsystem_group.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins {

namespace {

constexpr motive_param kChassisRef[] = {
    param::file("Input File", "the trailer's chassis (a ChassisRear file, with its \"Front Connector Location\")"),
    param::boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kConnectorRef[] = {
    param::file("Input File", "the joint to the towing vehicle (a ChassisConnector file: a hitch)"),
    param::boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kAxleParams[] = {
    param::file("Suspension Input File", "the axle's suspension"),
    param::vector3("Suspension Location", "m", "the suspension's reference frame origin in the trailer frame"),
    param::file("Left Wheel Input File", "left wheel").optional(),
    param::file("Right Wheel Input File", "right wheel").optional(),
    param::number("Wheel Separation", "m", "dual wheels: inner to outer wheel centre").optional().greater_than(0),
    param::file("Left Inside Wheel Input File", "dual wheels: inner left wheel").optional(),
    param::file("Right Inside Wheel Input File", "dual wheels: inner right wheel").optional(),
    param::file("Left Outside Wheel Input File", "dual wheels: outer left wheel").optional(),
    param::file("Right Outside Wheel Input File", "dual wheels: outer right wheel").optional(),
    param::file("Left Brake Input File", "left brake").optional(),
    param::file("Right Brake Input File", "right brake").optional(),
    param::file("Tire Input File", "Chrono's per-axle trailer tire; the run takes the scenario's \"Trailer Tire "
                "Input File\"").optional(),
    param::boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kParams[] = {
    param::object("Chassis", kChassisRef, "the trailer's chassis, whose frame is the trailer frame").optional("required"),
    param::object("Connector", kConnectorRef, "the hitch to the towing vehicle").optional("required"),
    param::array("Axles", kAxleParams, "axles, numbered from the front").optional("required"),
};

template <class T>
std::shared_ptr<T> as(const std::shared_ptr<Subsystem>& s, const SourceLocation& where, const char* category) {
  if (!s) throw std::runtime_error("");  // the factory reported why
  if (std::string(s->category()) != category)
    throw ConfigError(where, "expected a " + std::string(category) + " file, got a " + s->category());
  return std::static_pointer_cast<T>(s);
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Eigen::Isometry3d placement(const Vec3& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

class WheeledTrailer final : public SubsystemGroup<TrailerSubsystem>, public WheelPorts {
 public:
  static constexpr const char* kTemplate = "WheeledTrailer";
  static constexpr const char* kMeaning = "towed unit: a rear chassis, a hitch, axles with suspensions, wheels, brakes";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Axle {
    std::shared_ptr<SuspensionSubsystem> suspension;
    std::string file;
    Vec3 location_U = Vec3::Zero();
    vehicle_common::AxleWheels wheels;
  };

  WheeledTrailer(const ConfigValue& config, const CreateContext& context)
      : SubsystemGroup(read_string(config, "Name", "trailer")) {
    if (!context.factory)
      throw std::runtime_error("WheeledTrailer must be built from a config tree (no subsystem factory)");
    SubsystemFactory& make = *context.factory;
    const ConfigValue& chassis = require(config, "Chassis");
    chassis_ = as<ChassisRearSubsystem>(make.create(chassis, "Input File"), chassis.where, "ChassisRear");
    order_.push_back(chassis_.get());
    const ConfigValue& connector = require(config, "Connector");
    connector_ = as<ChassisConnectorSubsystem>(make.create(connector, "Input File"), connector.where,
                                               "ChassisConnector");
    order_.push_back(connector_.get());
    const ConfigValue& axles = require(config, "Axles");
    if (axles.elements().empty()) throw ConfigError(axles.where, "a trailer needs at least one axle");
    const Vec3 hitch_U = chassis_->front_connector_R();
    for (std::size_t i = 0; i < axles.elements().size(); ++i) {
      const ConfigValue& a = axles.elements()[i];
      Axle axle;
      axle.suspension = as<SuspensionSubsystem>(make.create(a, "Suspension Input File"), a.where, "Suspension");
      axle.file = read_string(a, "Suspension Input File", "");
      axle.location_U = read_vec3(a, "Suspension Location");
      if (!(hitch_U.x() > axle.location_U.x()))
        throw ConfigError(require(chassis, "Input File").where,
                          "the hitch (\"Front Connector Location\" of " + read_string(chassis, "Input File", "") +
                              ", x = " + number_text(hitch_U.x()) + " m) is not ahead of axle " + std::to_string(i) +
                              " (\"Suspension Location\" x = " + number_text(axle.location_U.x()) +
                              " m): a trailer's hitch must lie on its chassis ahead of its axles");
      order_.push_back(axle.suspension.get());
      axle.wheels = vehicle_common::read_axle_wheels(a, make, order_);
      vehicle_common::name_axle_wheels(axle.wheels, static_cast<int>(i));
      axles_.push_back(std::move(axle));
    }
    // a suspension file used on two axles: each suspension gets its axle's index
    bool repeated = false;
    for (std::size_t i = 0; i < axles_.size(); ++i)
      for (std::size_t j = i + 1; j < axles_.size(); ++j)
        repeated = repeated || axles_[i].suspension->name() == axles_[j].suspension->name();
    if (repeated)
      for (std::size_t k = 0; k < axles_.size(); ++k)
        axles_[k].suspension->rename(axles_[k].suspension->name() + " [axle " + std::to_string(k) + "]");
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.attach_to.index <= kGround.index)
        throw std::runtime_error("a trailer needs the towing vehicle's chassis (BuildContext::attach_to)");
      system_ = &ctx.system;
      towing_chassis_ = ctx.attach_to;
      auto build = [&](Subsystem& s, BuildContext c) {
        c.X_WV = ctx.X_WV;
        const Status st = s.initialize(c);
        if (!st.ok) throw std::runtime_error(s.name() + ": " + st.message);
      };
      // the trailer frame U in V: the hitch frame moved back by the front
      // connector, axes of V
      Eigen::Isometry3d X_VU = ctx.X_VR;
      X_VU.translation() = ctx.X_VR.translation() - ctx.X_VR.linear() * chassis_->front_connector_R();
      BuildContext c(ctx.system);
      c.X_VR = X_VU;
      c.attach_to = towing_chassis_;
      c.chassis = towing_chassis_;
      build(*chassis_, c);
      BuildContext j(ctx.system);
      j.X_VR = X_VU * placement(chassis_->front_connector_R());
      j.attach_to = chassis_->body();
      j.chassis = towing_chassis_;
      build(*connector_, j);
      for (Axle& a : axles_) {
        BuildContext s(ctx.system);
        s.X_VR = X_VU * placement(a.location_U);
        s.attach_to = chassis_->body();
        s.chassis = chassis_->body();
        build(*a.suspension, s);
        vehicle_common::build_axle_wheels(a.wheels, *a.suspension, ctx.system, ctx.X_WV, s.X_VR, chassis_->body(),
                                          a.file);
      }
      find_hitch_joints();
    });
  }

  BodyId chassis_body() const noexcept override { return chassis_->body(); }
  std::vector<WheelMount> wheel_mounts() const override {
    std::vector<WheelMount> mounts;
    for (std::size_t i = 0; i < axles_.size(); ++i)
      vehicle_common::append_wheel_mounts(axles_[i].wheels, *axles_[i].suspension, static_cast<int>(i), mounts);
    return mounts;
  }
  // The connector's joints: every constraint between the towing chassis and
  // the trailer's (the connector template's own; a hitch's ball joint).
  // Their reactions on the trailer are the hitch force.
  void find_hitch_joints() {
    hitch_joints_.clear();
    const BodyId t = chassis_->body();
    for (int c = 0; c < system_->num_constraints(); ++c) {
      const auto nodes = system_->constraint(ConstraintId{c}).nodes();
      int hits = 0;
      for (const auto& n : nodes)
        hits += n.kind == NodeRef::Kind::Body && (n.index == t.index || n.index == towing_chassis_.index);
      if (hits == 2 && nodes.size() == 2) hitch_joints_.push_back(ConstraintId{c});
    }
  }

  // The trailer's forward speed (its chassis's centre of mass along the
  // chassis's x axis) and the force of the towing vehicle on the trailer at
  // the hitch, world axes (z up: a positive hitch_Fz holds the trailer's
  // nose up, the drawbar load the towing vehicle carries).
  std::vector<Channel> channels() const override {
    double speed = 0;
    Vec3 F = Vec3::Zero();
    if (system_ && chassis_->body().index >= 0) {
      const BodyKinematics& b = system_->body(chassis_->body());
      speed = b.v_W.dot(b.R_WB.col(0));
      for (const ConstraintId k : hitch_joints_) F += system_->reaction(k).force_W;
    }
    return {{"trailer_speed [m/s]", speed}, {"hitch_Fx [N]", F.x()}, {"hitch_Fy [N]", F.y()},
            {"hitch_Fz [N]", F.z()}};
  }

 private:
  std::shared_ptr<ChassisRearSubsystem> chassis_;
  std::shared_ptr<ChassisConnectorSubsystem> connector_;
  std::vector<Axle> axles_;
  // order_ (SubsystemGroup): chassis, connector, per axle suspension, wheels, brakes
  const System* system_ = nullptr;
  BodyId towing_chassis_{-1};
  std::vector<ConstraintId> hitch_joints_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_wheeled_trailer", "0.1.0", motive::plugins::WheeledTrailer)
