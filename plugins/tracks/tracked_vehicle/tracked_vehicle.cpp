// Vehicle TrackedVehicle: Chrono::Vehicle's tracked vehicle (ChTrackedVehicle
// and TrackedVehicle, release 9/10), read from Chrono's files as they are:
// a chassis, the left and right track assemblies (in that order, each at its
// "Offset" along y_V) and a track driveline driving both sprockets.
//
// Build order and ports (plugin_api/subsystem.h, "tracked vehicles"): the
// chassis; each assembly with attach_to = the chassis and X_VR = (0,
// Offset, 0); the driveline with driven_axles = {{left sprocket axle, right
// sprocket axle}}.  Each step the driveline splits the driver's braking and
// steering between the sides (TrackDrivelineSubsystem::brake_inputs) and
// each assembly is synchronized with its side's braking.
//
// Output channels per side (L, R): sprocket speed and torque, the idler's
// track tension, the shoes touching the ground (TrackAssemblySubsystem::
// Report).
#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/subsystem_group.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kRef[] = {
    file("Input File", "the subsystem's file"),
    boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kTrackRef[] = {
    file("Input File", "the track assembly's file"),
    number("Offset", "m", "the assembly frame's offset along y_V (left positive)"),
    boolean("Output", "Chrono's output flag; not used").optional(),
};
constexpr motive_param kParams[] = {
    object("Chassis", kRef, "the chassis, whose frame is the vehicle frame V"),
    array("Track Assemblies", kTrackRef, "the left and the right track assembly, in that order"),
    object("Driveline", kRef, "the track driveline"),
};

constexpr const char* kContext = " [Vehicle TrackedVehicle]";

template <class T>
std::shared_ptr<T> as(const std::shared_ptr<Subsystem>& s, const SourceLocation& where) {
  if (!s) throw std::runtime_error("");  // the factory reported why
  if (std::string(s->category()) != T::kCategory)
    throw ConfigError(where, "expected a " + std::string(T::kCategory) + " file, got a " + s->category() + kContext);
  return std::static_pointer_cast<T>(s);
}

class TrackedVehicle final : public SubsystemGroup<VehicleSubsystem> {
 public:
  static constexpr const char* kTemplate = "TrackedVehicle";
  static constexpr const char* kMeaning = "chassis, left and right track assemblies, a track driveline";
  static std::span<const motive_param> parameters() { return kParams; }

  TrackedVehicle(const ConfigValue& config, const CreateContext& context)
      : SubsystemGroup(read_string(config, "Name", "tracked_vehicle")) {
    if (!context.factory) throw std::runtime_error("TrackedVehicle must be built from a config tree (no subsystem factory)");
    SubsystemFactory& make = *context.factory;
    const ConfigValue& chassis = require(config, "Chassis");
    chassis_ = as<ChassisSubsystem>(make.create(chassis, "Input File"), chassis.where);
    const ConfigValue& tracks = require(config, "Track Assemblies");
    if (tracks.elements().size() != 2)
      throw ConfigError(tracks.where, "expected two track assemblies (left, right), got " +
                                          std::to_string(tracks.elements().size()) + kContext);
    for (int side = 0; side < 2; ++side) {
      const ConfigValue& t = tracks.elements()[side];
      tracks_[side] = as<TrackAssemblySubsystem>(make.create(t, "Input File"), t.where);
      offset_[side] = read_number(t, "Offset");
    }
    if (!(offset_[0] > offset_[1]))
      throw ConfigError(tracks.where, "the first (left) assembly's Offset must be left of the second's (" +
                                          std::to_string(offset_[0]) + " m vs " + std::to_string(offset_[1]) + " m)" +
                                          kContext);
    if (tracks_[0]->name() == tracks_[1]->name()) {
      tracks_[0]->rename(tracks_[0]->name() + " [left]");
      tracks_[1]->rename(tracks_[1]->name() + " [right]");
    }
    const ConfigValue& d = require(config, "Driveline");
    driveline_ = as<TrackDrivelineSubsystem>(make.create(d, "Input File"), d.where);
    order_ = {chassis_.get(), tracks_[0].get(), tracks_[1].get(), driveline_.get()};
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
      const BodyId chassis = chassis_->body();
      for (int side = 0; side < 2; ++side) {
        BuildContext c(ctx.system);
        c.X_VR.translation() = Vec3(0, offset_[side], 0);
        c.attach_to = chassis;
        c.chassis = chassis;
        build(*tracks_[side], c);
      }
      BuildContext c(ctx.system);
      c.attach_to = chassis;
      c.chassis = chassis;
      c.driven_axles.push_back({tracks_[0]->sprocket_axle(), tracks_[1]->sprocket_axle()});
      build(*driveline_, c);
    });
  }

  Status synchronize(double time, const DriverInputs& inputs) noexcept override {
    auto sync = [&](Subsystem& s, const DriverInputs& in) {
      const Status st = s.synchronize(time, in);
      return st.ok ? st : Status::error(s.name() + ": " + st.message);
    };
    if (Status st = sync(*chassis_, inputs); !st.ok) return st;
    const std::array<double, 2> braking = driveline_->brake_inputs(inputs);
    for (int side = 0; side < 2; ++side) {
      DriverInputs in = inputs;
      in.braking = braking[side];
      if (Status st = sync(*tracks_[side], in); !st.ok) return st;
    }
    return sync(*driveline_, inputs);
  }
  BodyId chassis_body() const noexcept override { return chassis_->body(); }

  std::vector<Channel> channels() const override {
    std::vector<Channel> out;
    const char* side_name[2] = {"L", "R"};
    for (int side = 0; side < 2; ++side) {
      const TrackAssemblySubsystem::Report r = tracks_[side]->report();
      const std::string s = side_name[side];
      out.push_back({"sprocket_speed_" + s + " [rad/s]", r.sprocket_speed});
      out.push_back({"sprocket_torque_" + s + " [N m]", r.sprocket_torque});
      out.push_back({"track_tension_" + s + " [N]", r.idler_tension});
      out.push_back({"shoes_in_contact_" + s + " [-]", static_cast<double>(r.shoes_in_ground_contact)});
    }
    return out;
  }

 private:
  std::shared_ptr<ChassisSubsystem> chassis_;
  std::shared_ptr<TrackAssemblySubsystem> tracks_[2];
  double offset_[2] = {0, 0};
  std::shared_ptr<TrackDrivelineSubsystem> driveline_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_tracked_vehicle", "0.1.0", motive::plugins::TrackedVehicle)
