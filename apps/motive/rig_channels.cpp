#include "rig_channels.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace motive::cli::rig {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = 180 / std::numbers::pi;
constexpr const char* kSides[2] = {"L", "R"};
constexpr const char* kWheelChannels[] = {
    "travel_%s [m]",       "x_%s [m]",          "y_%s [m]",           "toe_%s [deg]",         "camber_%s [deg]",
    "steer_%s [deg]",      "caster_%s [deg]",   "kpi_%s [deg]",       "scrub_%s [m]",         "post_force_%s [N]",
    "wheel_rate_%s [N/m]", "spring_length_%s [m]", "spring_force_%s [N]", "shock_length_%s [m]", "shock_force_%s [N]",
    "compliance_steer_%s [deg/kN]", "compliance_camber_%s [deg/kN]"};
constexpr int kNumWheelChannels = sizeof kWheelChannels / sizeof kWheelChannels[0];

Side side_of(int s) { return s == 0 ? Side::Left : Side::Right; }

// d y / d x between the neighbours of point i (one-sided at the ends)
double slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < x.size() ? i + 1 : i;
  if (a == b || !(std::fabs(x[b] - x[a]) > 1e-12)) return kNaN;
  return (y[b] - y[a]) / (x[b] - x[a]);
}

}  // namespace

std::vector<std::string> channel_names() {
  std::vector<std::string> n{"sweep", "point", "axle", "input"};
  char b[64];
  for (const char* s : kSides)
    for (const char* c : kWheelChannels) std::snprintf(b, sizeof b, c, s), n.emplace_back(b);
  for (const char* c : {"roll_centre_height [m]", "roll_angle [deg]", "roll_moment [N m]", "roll_stiffness [N m/deg]",
                        "ackermann [%]"})
    n.emplace_back(c);
  return n;
}

std::vector<std::vector<double>> channel_rows(const std::vector<Point>& sweep, const Rig& rig,
                                              const RigConfig& config) {
  std::vector<std::vector<double>> rows;
  const std::size_t n = sweep.size();
  if (n == 0) return rows;
  const SweepKind kind = sweep[0].sweep;
  for (std::size_t a = 0; a < config.axles.size(); ++a) {
    const auto& design = rig.design()[a];
    auto at = [&](std::size_t i, int s) -> const WheelSample& { return sweep[i].wheels[a][s]; };
    auto contact = [&](const WheelPose& p, int s) {
      return Vec3(p.centre_W - Vec3(0, 0, design[s].pose.centre_W.z() - rig.ground_z(static_cast<int>(a), side_of(s))));
    };
    // the sweep's columns needed for differences
    std::vector<double> input(n), travel[2], post[2], toe_deg[2], camber_deg[2], roll_deg(n), moment(n);
    for (int s = 0; s < 2; ++s) travel[s].resize(n), post[s].resize(n), toe_deg[s].resize(n), camber_deg[s].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      input[i] = sweep[i].input;
      for (int s = 0; s < 2; ++s) {
        const WheelSample& w = at(i, s);
        travel[s][i] = w.pose.centre_W.z() - design[s].pose.centre_W.z();
        post[s][i] = w.post_force;
        toe_deg[s][i] = toe(w.pose, side_of(s)) * kDeg;
        camber_deg[s][i] = camber(w.pose, side_of(s)) * kDeg;
      }
      const Vec3 l = at(i, 0).pose.centre_W, r = at(i, 1).pose.centre_W;
      // the axle's roll about x relative to the chassis, positive left wheel up
      roll_deg[i] = std::atan2(l.z() - r.z(), l.y() - r.y()) * kDeg;
      moment[i] = at(i, 0).post_force * l.y() + at(i, 1).post_force * r.y();
    }
    const double track = design[0].pose.centre_W.y() - design[1].pose.centre_W.y();
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> row{static_cast<double>(kind), static_cast<double>(sweep[i].index),
                              static_cast<double>(config.axles[a]), input[i]};
      const std::size_t before = i == 0 ? 0 : i - 1, after = i + 1 < n ? i + 1 : i;
      std::array<std::optional<Line2>, 2> ic;
      for (int s = 0; s < 2; ++s) {
        const Side side = side_of(s);
        const WheelSample& w = at(i, s);
        const WheelSample& d = design[s];
        double caster_deg = kNaN, kpi_deg = kNaN, scrub = kNaN;
        if (kind == kSteering && !sweep[i].steered.empty() && !sweep[i].raised.empty()) {
          const Twist steer = twist(w.pose, sweep[i].steered[a][s].pose);
          const Twist lift = twist(w.pose, sweep[i].raised[a][s].pose);
          if (const auto k = steering_axis(steer, &lift)) {
            caster_deg = caster(*k) * kDeg;
            kpi_deg = kingpin_inclination(*k, side) * kDeg;
            scrub = scrub_radius(*k, contact(w.pose, s), side, rig.ground_z(static_cast<int>(a), side));
          }
        }
        // each wheel's front-view line through its contact centre and its
        // instant centre: in parallel travel for independent suspensions
        // (parallel lines, no centre, for a rigid axle), in roll for both
        // (a rigid axle's lines meet at the axle's own instant centre)
        if ((kind == kParallel || kind == kRoll) && before != after) {
          // the wheel-fixed point at the contact centre, at the neighbours
          const Vec3 c = contact(w.pose, s);
          const Vec3 b_S = w.pose.R_WS.transpose() * (c - w.pose.centre_W);
          const WheelPose& pb = at(before, s).pose;
          const WheelPose& pa = at(after, s).pose;
          ic[s] = instant_centre_line(c, pb.centre_W + pb.R_WS * b_S, pa.centre_W + pa.R_WS * b_S);
        }
        // per kN (per kN m for the aligning moment)
        const double per_kn = kind == kLateral || kind == kLongitudinal || kind == kAligning ? 1000 : kNaN;
        const double cs = std::isnan(per_kn) ? kNaN : slope(input, toe_deg[s], i) * per_kn;
        const double cc = std::isnan(per_kn) ? kNaN : slope(input, camber_deg[s], i) * per_kn;
        const double values[kNumWheelChannels] = {
            travel[s][i],
            w.pose.centre_W.x() - d.pose.centre_W.x(),
            w.pose.centre_W.y() - d.pose.centre_W.y(),
            toe_deg[s][i],
            camber_deg[s][i],
            (heading(w.pose) - heading(d.pose)) * kDeg,
            caster_deg,
            kpi_deg,
            scrub,
            w.post_force,
            kind == kParallel ? slope(travel[s], post[s], i) : kNaN,
            w.spring_length,
            w.spring_force,
            w.shock_length,
            w.shock_force,
            cs,
            cc};
        row.insert(row.end(), values, values + kNumWheelChannels);
      }
      double rc = kNaN;
      if (ic[0] && ic[1])
        if (const auto p = intersect(*ic[0], *ic[1]))
          rc = p->y() - 0.5 * (rig.ground_z(static_cast<int>(a), Side::Left) + rig.ground_z(static_cast<int>(a), Side::Right));
      double ackermann = kNaN;
      if (kind == kSteering)
        ackermann = ackermann_percent(heading(at(i, 0).pose) - heading(design[0].pose),
                                      heading(at(i, 1).pose) - heading(design[1].pose), config.wheelbase, track);
      const double roll_stiffness = kind == kRoll ? slope(roll_deg, moment, i) : kNaN;
      for (double v : {rc, roll_deg[i], moment[i], roll_stiffness, ackermann}) row.push_back(v);
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

}  // namespace motive::cli::rig
