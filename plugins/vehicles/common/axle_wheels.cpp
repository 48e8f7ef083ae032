#include "axle_wheels.h"

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <stdexcept>

namespace motive::plugins::vehicle_common {

namespace {

std::shared_ptr<Subsystem> create_of(SubsystemFactory& make, const ConfigValue& axle, const char* key,
                                     const char* category) {
  std::shared_ptr<Subsystem> s = make.create(axle, key);
  if (!s) throw std::runtime_error("");  // the factory reported why
  if (std::string(s->category()) != category)
    throw ConfigError(require(axle, key).where,
                      "expected a " + std::string(category) + " file, got a " + s->category());
  return s;
}

}  // namespace

AxleWheels read_axle_wheels(const ConfigValue& a, SubsystemFactory& make, std::vector<Subsystem*>& order) {
  AxleWheels w;
  struct Slot {
    const char* key;
    Side side;
    double sign;  // of the half separation, along the spindle's y
    const char* label;
  };
  std::vector<Slot> slots;
  double half = 0;
  if (const ConfigValue* sep = a.find("Wheel Separation")) {
    const double s = read_number(a, "Wheel Separation");
    if (!(s > 0)) throw ConfigError(sep->where, "\"Wheel Separation\" must be > 0 m (inner to outer wheel), got " +
                                                    sep->describe());
    half = s / 2;
    slots = {{"Left Inside Wheel Input File", Side::Left, -1, "LI"},
             {"Right Inside Wheel Input File", Side::Right, +1, "RI"},
             {"Left Outside Wheel Input File", Side::Left, +1, "LO"},
             {"Right Outside Wheel Input File", Side::Right, -1, "RO"}};
    for (const Slot& s : slots)
      if (!a.find(s.key))
        throw ConfigError(sep->where, std::string("an axle with \"Wheel Separation\" (dual wheels) needs \"") + s.key +
                                          "\" (Chrono's four wheel files: inside and outside, left and right)");
  } else {
    slots = {{"Left Wheel Input File", Side::Left, 0, "L"}, {"Right Wheel Input File", Side::Right, 0, "R"}};
  }
  for (const Slot& s : slots) {
    if (!a.find(s.key)) continue;
    AxleWheel aw;
    aw.wheel = create_of(make, a, s.key, "Wheel");
    aw.side = s.side;
    aw.offset = s.sign * half;
    aw.label = s.label;
    aw.file = read_string(a, s.key, "");
    order.push_back(aw.wheel.get());
    w.wheels.push_back(std::move(aw));
  }
  const char* brake_keys[2] = {"Left Brake Input File", "Right Brake Input File"};
  for (int side = 0; side < 2; ++side)
    if (a.find(brake_keys[side])) {
      w.brake[side] = create_of(make, a, brake_keys[side], "Brake");
      order.push_back(w.brake[side].get());
    }
  return w;
}

void name_axle_wheels(AxleWheels& w, int axle_index) {
  const std::string at = " [axle " + std::to_string(axle_index) + " ";
  static const char* side_name[2] = {"left", "right"};
  for (AxleWheel& aw : w.wheels) {
    std::string where = side_name[aw.side == Side::Left ? 0 : 1];
    if (aw.label.size() == 2) where += aw.label[1] == 'I' ? " inner" : " outer";
    aw.wheel->rename(aw.wheel->name() + at + where + "]");
  }
  for (int side = 0; side < 2; ++side)
    if (w.brake[side]) w.brake[side]->rename(w.brake[side]->name() + at + side_name[side] + "]");
}

void build_axle_wheels(AxleWheels& w, const SuspensionSubsystem& suspension, System& system,
                       const Eigen::Isometry3d& X_WV, const Eigen::Isometry3d& X_VR, BodyId chassis,
                       const std::string& suspension_file) {
  auto context = [&](Side s) {
    BuildContext c(system);
    c.X_WV = X_WV;
    c.X_VR = X_VR;
    c.attach_to = suspension.spindle(s);
    c.chassis = chassis;
    c.reaction_body = suspension.upright(s);
    return c;
  };
  auto build = [](Subsystem& s, const BuildContext& c) {
    const Status st = s.initialize(c);
    if (!st.ok) throw std::runtime_error(s.name() + ": " + st.message);
  };
  for (AxleWheel& aw : w.wheels) build(*aw.wheel, context(aw.side));
  for (int side = 0; side < 2; ++side)
    if (w.brake[side]) build(*w.brake[side], context(side == 0 ? Side::Left : Side::Right));
  // the body Chrono integrates for a spindle is the spindle with its wheels
  // (ChWheel::Initialize adds their mass and inertia to it); a spindle's
  // file may leave moments at zero (Chrono's MTV axles), the sum must not
  for (const AxleWheel& aw : w.wheels) {
    const BodyId spindle = suspension.spindle(aw.side);
    if (spindle.index < 0) continue;
    const Vec3 p = Eigen::SelfAdjointEigenSolver<Mat3>(system.body_inertia(spindle)).eigenvalues();
    if (p.minCoeff() > 0) continue;
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%g, %g, %g]", p[0], p[1], p[2]);
    throw std::runtime_error("the " + std::string(aw.side == Side::Left ? "left" : "right") + " spindle of " +
                             suspension_file + " with the wheel " + aw.file +
                             " has an inertia that is not positive definite (principal moments " + buf +
                             " kg m^2): the spindle's \"Inertia\" and the wheel's must sum to positive moments");
  }
}

void append_wheel_mounts(const AxleWheels& w, const SuspensionSubsystem& suspension, int axle_index,
                         std::vector<WheelMount>& out) {
  // an axle without wheel files still gets its two tires, as before
  if (w.wheels.empty()) {
    out.push_back({axle_index, std::to_string(axle_index) + "L", suspension.spindle(Side::Left), Side::Left, 0});
    out.push_back({axle_index, std::to_string(axle_index) + "R", suspension.spindle(Side::Right), Side::Right, 0});
    return;
  }
  for (const AxleWheel& aw : w.wheels)
    out.push_back({axle_index, std::to_string(axle_index) + aw.label, suspension.spindle(aw.side), aw.side, aw.offset});
}

}  // namespace motive::plugins::vehicle_common
