#include "path_follower.h"

#include <cmath>
#include <stdexcept>

#include "../common/text_table.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kGains[] = {
    number("Kp", "-", "proportional gain"),
    number("Ki", "-", "integral gain").optional("0"),
    number("Kd", "-", "derivative gain").optional("0"),
};

constexpr motive_param kLaneChange[] = {
    vector3("Start [m]", "m", "first point of the path, world"),
    number("Run-in Length [m]", "m", "straight before the first ramp").at_least(0),
    number("Ramp Length [m]", "m", "length along x over which the path moves sideways").greater_than(0),
    number("Lateral Width [m]", "m", "sideways offset of the second lane").greater_than(0),
    number("Lane Length [m]", "m", "straight in the second lane").at_least(0),
    number("Run-out Length [m]", "m", "straight after the second ramp").at_least(0).optional("the run-in length"),
    string("Direction", "\"Left\" (to +y first) or \"Right\"").optional("Left"),
};

constexpr motive_param kParams[] = {
    file("Path File", "Chrono path text file (\"N C\" header, 9 or 3 columns)").optional(),
    object("Double Lane Change", kLaneChange, "generated lane-change path along world +x").optional(),
    number("Target Speed [m/s]", "m/s", "speed the speed controller holds").at_least(0),
    number("Look Ahead Distance [m]", "m", "distance of the sentinel point ahead of the vehicle").greater_than(0),
    object("Steering Gains", kGains, "PID gains on the lateral error (m) -> steering"),
    object("Speed Gains", kGains, "PID gains on the speed error (m/s) -> throttle / braking"),
};

drivers::PidGains read_gains(const ConfigValue& node) {
  return {read_number(node, "Kp"), read_number(node, "Ki", 0), read_number(node, "Kd", 0)};
}

drivers::BezierPath read_path(const ConfigValue& config, const CreateContext& context) {
  const ConfigValue* file = config.find("Path File");
  const ConfigValue* dlc = config.find("Double Lane Change");
  if ((file != nullptr) == (dlc != nullptr))
    throw ConfigError(config.where, file ? "give either \"Path File\" or \"Double Lane Change\", not both"
                                         : "missing the path: give \"Path File\" or \"Double Lane Change\"");
  if (file) {
    try {
      const std::string path = drivers::resolve_data_file(file->string(), context.data_path);
      return drivers::read_path_file(path, path);
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw ConfigError(file->where, e.what());
    }
  }
  drivers::DoubleLaneChange d;
  d.start = read_vec3(*dlc, "Start [m]");
  d.run_in = read_number(*dlc, "Run-in Length [m]");
  d.ramp = read_number(*dlc, "Ramp Length [m]");
  d.width = read_number(*dlc, "Lateral Width [m]");
  d.lane_length = read_number(*dlc, "Lane Length [m]");
  d.run_out = read_number(*dlc, "Run-out Length [m]", d.run_in);
  const std::string dir = read_string(*dlc, "Direction", "Left");
  if (dir != "Left" && dir != "Right")
    throw ConfigError(require(*dlc, "Direction").where, "expected \"Left\" or \"Right\", got \"" + dir + "\"");
  d.left = dir == "Left";
  return drivers::double_lane_change(d);
}

}  // namespace

std::span<const motive_param> PathFollower::parameters() { return kParams; }

PathFollower::PathFollower(const ConfigValue& config, const CreateContext& context)
    : DriverSubsystem(read_string(config, "Name", "path_follower")) {
  drivers::PathFollowerParams p;
  p.path = read_path(config, context);
  p.target_speed = read_number(config, "Target Speed [m/s]");
  p.look_ahead = read_number(config, "Look Ahead Distance [m]");
  p.steering = read_gains(require(config, "Steering Gains"));
  p.speed = read_gains(require(config, "Speed Gains"));
  control_ = std::make_unique<drivers::PathFollowerControl>(std::move(p));
}

Status PathFollower::synchronize(double time, const DriverInputs&) noexcept {
  return guarded([&] {
    inputs_ = control_->update(time, state_.X_WV, state_.forward_speed);
    if (!std::isfinite(inputs_.steering) || !std::isfinite(inputs_.throttle) || !std::isfinite(inputs_.braking))
      throw std::runtime_error(name_ + ": non-finite driver command at t = " + std::to_string(time) + " s");
  });
}

std::vector<Vec3> PathFollower::path_W() const {
  const drivers::BezierPath& path = control_->params().path;
  std::vector<Vec3> points;
  constexpr int kSamples = 8;
  for (int k = 0; k < path.num_segments(); ++k)
    for (int j = 0; j < kSamples; ++j) points.push_back(path.eval(k, static_cast<double>(j) / kSamples));
  if (path.num_points() > 0) points.push_back(path.points().back());
  return points;
}

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_path_follower", "0.1.0", motive::plugins::PathFollower)
