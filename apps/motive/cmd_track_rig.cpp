// motive track-rig CONFIG: one track assembly on a fixed chassis with a post
// under each road wheel (the idea of Chrono::Vehicle's ChTrackTestRig,
// release 9/10; its driver's inputs are the posts' displacements and the
// throttle): settle on the posts, then each post in turn through +-travel
// and all posts together, each point held before it is sampled
// (quasi-static).  Channels (track_rig_channels.h) as CSV, plots as HTML,
// a summary of the settled state on stdout.
#include "channel_table.h"
#include "track_rig_command.h"
#include "session.h"
#include "track_rig_assembly.h"
#include "track_rig_channels.h"
#include "track_rig_config.h"
#include "track_rig_report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace motive::cli {

const char* const kTrackRigHelp = R"(usage: motive track-rig CONFIG [--data-root DIR]... [--plugin-dir DIR]... [--output FILE]
                            [--report FILE]

Puts one track assembly on a track test rig (docs/cli.md, "motive
track-rig"): the chassis fixed, a post under each road wheel moving
vertically by a prescribed displacement, the sprocket held by the brake or
turned at "Sprocket Speed [rad/s]".  CONFIG (YAML or JSON) names the
assembly with "Track Assembly Input File" and sets "Post Travel [m]",
"Posts" (the stations swept one at a time) and the "Sweeps".  The track
settles on the posts, then each post in turn moves through +-travel, then
all together.  Writes per station the post's displacement, force and shoes
on it, the road wheel's travel, the arm angle, the torsion spring's torque
and the damper's force, and the idler's tension and carrier travel and the
sprocket's speed and torque as CSV (--output, or "Output"/"File") and plots
as HTML (--report, or "Output"/"Report").

Exit codes: 0 done, 1 invalid config, 2 bad usage, 4 output not writable,
5 the simulation failed.
)";

namespace {

using namespace track_rig;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The targets of each sweep, in the order the rig visits them.
std::vector<Point> plan(const TrackRigConfig& c) {
  std::vector<Point> out;
  auto sweep = [&](SweepKind kind, int post) {
    for (int i = 0; i < c.points; ++i) {
      Point p;
      p.sweep = kind;
      p.post = post;
      p.index = i;
      p.input = c.travel * (-1 + 2.0 * i / (c.points - 1));
      out.push_back(p);
    }
  };
  if (c.single)
    for (int k : c.posts) sweep(kSinglePost, k);
  if (c.parallel) sweep(kParallel, -1);
  return out;
}

std::vector<std::pair<std::string, std::string>> summarize(const RigSample& s, const TrackRig& rig, double g) {
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("moving mass on the chassis [kg]", fmt("%.2f", rig.moving_mass()));
  out.emplace_back("its weight [N]", fmt("%.1f", rig.moving_mass() * g));
  out.emplace_back("posts' total force, settled [N]", fmt("%.1f", s.post_total));
  out.emplace_back("chassis frame above the posts' top [m]", fmt("%.4f", -rig.post_top_z()));
  for (std::size_t k = 0; k < s.stations.size(); ++k) {
    const StationSample& st = s.stations[k];
    const std::string p = "station " + std::to_string(k) + ": ";
    out.emplace_back(p + "post force [N]", fmt("%.1f", st.post_force));
    out.emplace_back(p + "arm angle [deg]", fmt("%.3f", st.arm_angle * 57.29577951308232));
    out.emplace_back(p + "spring torque [N m]", fmt("%.1f", st.spring_torque));
  }
  out.emplace_back("idler tension, settled [N]", fmt("%.1f", s.idler_tension));
  return out;
}

}  // namespace

int run_track_rig(const Args& args) {
  int status = kOk;
  const std::unique_ptr<Session> session = open_session(args, "track-rig", "CONFIG", status);
  if (!session) return status;
  Diagnostics& d = session->diagnostics;
  const TrackRigConfig config = read_track_rig_config(session->tree, args.output, args.report, d);
  SubsystemPtr track = instantiate_subject(*session, config.track, args);
  if (!track) return kInvalid;

  std::ofstream csv(config.output);
  if (!csv) {
    std::cerr << "motive track-rig: cannot write '" << config.output << "'\n";
    return kIo;
  }
  const int stations = static_cast<int>(config.stations.size());
  ChannelTable table(channel_names(stations), csv);
  std::string outcome = "completed";
  std::vector<std::pair<std::string, std::string>> summary;
  const auto start = std::chrono::steady_clock::now();
  long steps = 0, iterations = 0;
  int bodies = 0, points = 0;
  try {
    TrackRig rig(config, track);
    bodies = rig.num_bodies();
    // settle on the posts at zero displacement
    const std::vector<double> zero(stations, 0.0);
    rig.go_to(zero, config.move_time, config.settle_time);
    Point settled;
    settled.sample = rig.sample_mean(config.sample_window);
    table.add_row(channel_row(settled));
    summary = summarize(settled.sample, rig, config.gravity);
    for (Point& p : plan(config)) {
      std::vector<double> targets = zero;
      if (p.sweep == kParallel)
        targets.assign(stations, p.input);
      else
        targets[p.post] = p.input;
      // the jump to a sweep's first point is the longest: give it longer
      rig.go_to(targets, (p.index == 0 ? 2 : 1) * config.move_time, config.hold_time);
      p.sample = rig.sample_mean(config.sample_window);
      table.add_row(channel_row(p));
      ++points;
    }
    steps = rig.steps();
    iterations = rig.iterations();
  } catch (const std::exception& e) {
    outcome = std::string("failed: ") + e.what();
    std::cerr << "motive track-rig: " << outcome << "\n";
    status = kSimulation;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!config.report.empty() &&
      !write_track_rig_report(config.report, config.name, table, stations, summary, outcome)) {
    std::cerr << "motive track-rig: cannot write '" << config.report << "'\n";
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
