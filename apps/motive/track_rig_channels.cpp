#include "track_rig_channels.h"

#include <cmath>
#include <numbers>

namespace motive::cli::track_rig {

namespace {

constexpr const char* kStationChannels[] = {"post_displacement_%d [m]", "post_force_%d [N]", "post_drag_%d [N]", "shoes_on_post_%d",
                                            "wheel_travel_%d [m]",      "wheel_x_%d [m]",    "arm_angle_%d [deg]",
                                            "spring_torque_%d [N m]",   "damper_force_%d [N]"};

std::string with_index(const char* pattern, int k) {
  std::string s = pattern;
  const auto p = s.find("%d");
  return s.substr(0, p) + std::to_string(k) + s.substr(p + 2);
}

}  // namespace

std::vector<std::string> channel_names(int stations) {
  std::vector<std::string> n{"sweep", "post", "point", "input [m]", "time [s]"};
  for (int k = 0; k < stations; ++k)
    for (const char* c : kStationChannels) n.push_back(with_index(c, k));
  for (const char* c : {"post_force_total [N]", "chassis_support [N]", "idler_tension [N]", "idler_travel [m]",
                        "tensioner_length [m]", "sprocket_speed [rad/s]", "sprocket_torque [N m]", "kinetic_energy [J]", "momentum_rate_z [N]"})
    n.emplace_back(c);
  return n;
}

std::vector<double> channel_row(const Point& p) {
  const RigSample& s = p.sample;
  std::vector<double> r{static_cast<double>(p.sweep), static_cast<double>(p.post), static_cast<double>(p.index),
                        p.input, s.time};
  for (const StationSample& st : s.stations) {
    r.push_back(st.post_displacement);
    r.push_back(st.post_force);
    r.push_back(st.post_drag);
    r.push_back(st.shoes_on_post);
    r.push_back(st.wheel_travel);
    r.push_back(st.wheel_x);
    r.push_back(st.arm_angle * 180 / std::numbers::pi);
    r.push_back(st.spring_torque);
    r.push_back(st.damper_force);
  }
  for (double v : {s.post_total, s.chassis_support, s.idler_tension, s.idler_travel, s.tensioner_length,
                   s.sprocket_speed, s.sprocket_torque, s.kinetic_energy, s.momentum_rate_z})
    r.push_back(v);
  return r;
}

}  // namespace motive::cli::track_rig
