// motive suspension-rig CONFIG: a vehicle's axles on a kinematics and
// compliance (K&C) rig, as Chrono::Vehicle's ChSuspensionTestRig reads its
// rig files (release 9/10): the chassis fixed, each tested wheel centre on a
// post, sweeps of parallel and opposite wheel travel, of the steering input
// at design height, and of a lateral force, a longitudinal force and an
// aligning moment at the contact centres at design height, each point held
// before it is sampled (quasi-static).  Channels (rig_channels.h) as CSV and
// the standard K&C plots as HTML; a summary at design height on stdout.
#include "channel_table.h"
#include "cli.h"
#include "rig_assembly.h"
#include "rig_channels.h"
#include "rig_config.h"
#include "rig_report.h"
#include "session.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace motive::cli {

const char* const kSuspensionRigHelp = R"(usage: motive suspension-rig CONFIG [--data-root DIR]... [--plugin-dir DIR]... [--output FILE]
                                [--report FILE]

Puts a vehicle's tested axles on a kinematics and compliance rig (docs/cli.md,
"motive suspension-rig").  CONFIG is a Chrono rig file ("Type":
"SuspensionTestRig": "Vehicle Input File", "Test Axle Indices", "Test
Steering Indices", "Initial Ride Height", "Displacement Limit") or a Motive
rig config naming one with "Rig Input File" and setting the sweeps.  The
chassis is fixed; posts move the wheel centres in parallel and opposite
travel over the displacement limit, the steering input sweeps full lock to
full lock at design height, then lateral and longitudinal forces and an
aligning moment act at the contact centres.  Writes toe, camber, steer,
caster, kingpin inclination, scrub radius, wheel-centre displacements, post
loads and wheel rate, spring and shock lengths and forces, roll centre
height, roll stiffness, Ackermann and compliance steer and camber as CSV
(--output, or the config's "Output"/"File") and the K&C plots as HTML
(--report, or "Output"/"Report").

Exit codes: 0 done, 1 invalid config, 2 bad usage, 4 output not writable,
5 the simulation failed.
)";

namespace {

using namespace rig;

// The sweeps' points, in the order the rig visits them.
std::vector<std::vector<Point>> plan(const RigConfig& c) {
  std::vector<std::vector<Point>> sweeps;
  auto sweep = [&](SweepKind kind, double half_range, auto targets) {
    std::vector<Point> s;
    for (int i = 0; i < c.points; ++i) {
      const double u = -1 + 2.0 * i / (c.points - 1);
      Point p;
      p.sweep = kind;
      p.index = i;
      p.input = half_range * u;
      targets(p.targets, p.input);
      s.push_back(p);
    }
    sweeps.push_back(std::move(s));
  };
  const double a = c.displacement_limit;
  if (c.parallel) sweep(kParallel, a, [](Rig::Targets& t, double x) { t.travel = {x, x}; });
  if (c.roll) sweep(kRoll, a, [](Rig::Targets& t, double x) { t.travel = {x, -x}; });
  if (c.steering && !c.steerings.empty()) sweep(kSteering, 1, [](Rig::Targets& t, double x) { t.steering = x; });
  if (c.compliance) {
    sweep(kLateral, c.lateral_force, [](Rig::Targets& t, double x) { t.fy = x; });
    sweep(kLongitudinal, c.longitudinal_force, [](Rig::Targets& t, double x) { t.fx = x; });
    sweep(kAligning, c.aligning_moment, [](Rig::Targets& t, double x) { t.mz = x; });
  }
  return sweeps;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Values at design height from the rows: (label, value) lines.
std::vector<std::pair<std::string, std::string>> summarize(const std::vector<std::vector<double>>& rows,
                                                           const RigConfig& c) {
  const std::vector<std::string> names = channel_names();
  auto column = [&](const std::string& n) {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == n) return k;
    return names.size();
  };
  auto find = [&](SweepKind kind, int point, int axle) -> const std::vector<double>* {
    for (const auto& r : rows)
      if (static_cast<int>(r[0]) == kind && static_cast<int>(r[1]) == point && static_cast<int>(r[2]) == axle)
        return &r;
    return nullptr;
  };
  std::vector<std::pair<std::string, std::string>> out;
  const int mid = c.points / 2, last = c.points - 1;
  for (int a : c.axles) {
    const std::string ax = "axle " + std::to_string(a) + ": ";
    auto add = [&](const char* label, SweepKind kind, int point, const char* channel, const char* f, bool sides) {
      const std::vector<double>* r = find(kind, point, a);
      if (!r) return;
      auto value = [&](const std::string& n) {
        const std::size_t k = column(n);
        return k < r->size() ? (*r)[k] : NAN;
      };
      std::string ch = channel;
      std::string text;
      if (sides) {
        const auto p = ch.find("%s");
        const double l = value(ch.substr(0, p) + "L" + ch.substr(p + 2));
        const double rr = value(ch.substr(0, p) + "R" + ch.substr(p + 2));
        if (std::isnan(l) && std::isnan(rr)) return;
        text = "L " + fmt(f, l) + ", R " + fmt(f, rr);
      } else {
        const double v = value(ch);
        if (std::isnan(v)) return;
        text = fmt(f, v);
      }
      out.emplace_back(ax + label, text);
    };
    add("static post load [N]", kDesign, 0, "post_force_%s [N]", "%.1f", true);
    add("spring force at design [N]", kDesign, 0, "spring_force_%s [N]", "%.1f", true);
    add("spring length at design [m]", kDesign, 0, "spring_length_%s [m]", "%.4f", true);
    add("toe at design [deg]", kDesign, 0, "toe_%s [deg]", "%.4f", true);
    add("camber at design [deg]", kDesign, 0, "camber_%s [deg]", "%.4f", true);
    add("wheel rate at design [N/m]", kParallel, mid, "wheel_rate_%s [N/m]", "%.0f", true);
    add("roll centre height at design [m]", kParallel, mid, "roll_centre_height [m]", "%.4f", false);
    add("roll centre height at design, from roll [m]", kRoll, mid, "roll_centre_height [m]", "%.4f", false);
    add("roll stiffness at design [N m/deg]", kRoll, mid, "roll_stiffness [N m/deg]", "%.1f", false);
    add("caster at design [deg]", kSteering, mid, "caster_%s [deg]", "%.3f", true);
    add("kingpin inclination at design [deg]", kSteering, mid, "kpi_%s [deg]", "%.3f", true);
    add("scrub radius at design [m]", kSteering, mid, "scrub_%s [m]", "%.4f", true);
    add("steer angle at full left lock [deg]", kSteering, last, "steer_%s [deg]", "%.3f", true);
    add("steer angle at full right lock [deg]", kSteering, 0, "steer_%s [deg]", "%.3f", true);
    add("Ackermann at full left lock [%]", kSteering, last, "ackermann [%]", "%.1f", false);
    add("lateral compliance steer [deg/kN]", kLateral, mid, "compliance_steer_%s [deg/kN]", "%.5f", true);
    add("lateral compliance camber [deg/kN]", kLateral, mid, "compliance_camber_%s [deg/kN]", "%.5f", true);
    add("longitudinal compliance steer [deg/kN]", kLongitudinal, mid, "compliance_steer_%s [deg/kN]", "%.5f", true);
    add("aligning-moment compliance steer [deg/kN m]", kAligning, mid, "compliance_steer_%s [deg/kN]", "%.5f", true);
  }
  return out;
}

}  // namespace

int run_suspension_rig(const Args& args) {
  int status = kOk;
  const std::unique_ptr<Session> session = open_session(args, "suspension-rig", "CONFIG", status);
  if (!session) return status;
  Diagnostics& d = session->diagnostics;
  const RigConfig config = read_rig_config(session->tree, args.output, args.report, d);
  SubsystemPtr vehicle = instantiate_subject(*session, config.vehicle, args);
  if (!vehicle) return kInvalid;

  std::ofstream csv(config.output);
  if (!csv) {
    std::cerr << "motive suspension-rig: cannot write '" << config.output << "'\n";
    return kIo;
  }
  ChannelTable table(channel_names(), csv);
  std::string outcome = "completed";
  std::vector<std::vector<double>> all_rows;
  const auto start = std::chrono::steady_clock::now();
  long steps = 0, iterations = 0;
  int points = 0, bodies = 0;
  try {
    Rig rig(config, vehicle);
    // settle at design (gravity on the unsprung bodies), then sample it
    rig.go_to({}, config.settle_time, config.hold_time);
    rig.record_design();
    Point design;
    design.wheels = rig.sample();
    std::vector<std::vector<Point>> done{{design}};
    for (std::vector<Point>& sweep : plan(config)) {
      for (std::size_t i = 0; i < sweep.size(); ++i) {
        // the jump to a sweep's first point is the longest: give it longer
        rig.go_to(sweep[i].targets, (i == 0 ? 3 : 1) * config.move_time, config.hold_time);
        sweep[i].wheels = rig.sample();
        ++points;
        if (sweep[i].sweep == kSteering) {
          // the steering axis: a small steer, then a small travel, from here
          constexpr double kSteer = 0.005, kTravel = 0.001, kTime = 0.05;  // -, m, s
          Rig::Targets t = sweep[i].targets;
          t.steering += t.steering + kSteer <= 1 ? kSteer : -kSteer;
          rig.go_to(t, kTime, kTime);
          sweep[i].steered = rig.sample();
          t = sweep[i].targets;
          t.travel = {kTravel, kTravel};
          rig.go_to(t, kTime, kTime);
          sweep[i].raised = rig.sample();
        }
      }
      rig.go_to({}, 3 * config.move_time, config.hold_time);
      done.push_back(std::move(sweep));
    }
    steps = rig.steps();
    bodies = rig.num_bodies();
    iterations = rig.iterations();
    for (const auto& s : done)
      for (auto& row : channel_rows(s, rig, config)) {
        table.add_row(row);
        all_rows.push_back(std::move(row));
      }
  } catch (const std::exception& e) {
    outcome = std::string("failed: ") + e.what();
    std::cerr << "motive suspension-rig: " << outcome << "\n";
    status = kSimulation;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto summary = summarize(all_rows, config);
  if (!config.report.empty() &&
      !write_rig_report(config.report, config.name, table, config.axles, summary, outcome)) {
    std::cerr << "motive suspension-rig: cannot write '" << config.report << "'\n";
    return kIo;
  }
  if (status != kOk) return status;
  for (const auto& [k, v] : summary) std::printf("%s: %s\n", k.c_str(), v.c_str());
  std::printf("%d points, %zu rows in %s%s%s; %d bodies, %ld steps in %.2f s wall (%.1f us/step, %.2f Newton "
              "iterations a step)\n",
              points, table.num_rows(), config.output.c_str(), config.report.empty() ? "" : ", plots in ",
              config.report.c_str(), bodies, steps, wall, steps > 0 ? 1e6 * wall / steps : 0.0,
              steps > 0 ? static_cast<double>(iterations) / steps : 0.0);
  return kOk;
}

}  // namespace motive::cli
