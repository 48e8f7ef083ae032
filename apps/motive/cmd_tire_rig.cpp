// motive tire-rig CONFIG: one wheel with its tire on a carriage over flat
// ground (or the config's terrain), the standard steady-state sweeps of a
// tire test machine, as CSV and an HTML page of curves.
//
// The carriage moves along world +x at the forward speed (a prescribed
// displacement); a vertical slider carries the normal load (a constant
// downward force, gravity off); a yaw actuator sets the slip angle (the
// wheel heading psi = -alpha: Motive's alpha is positive when the wheel
// moves to the left of its heading) and the camber tilts the spin axis; the
// wheel spins freely (slip-angle sweeps) or at a prescribed speed
// vx (1 + kappa) / r_e (slip-ratio sweeps), r_e = r0 - deflection / 3 from
// the tire's reported deflection (Rill, Road Vehicle Dynamics, sec. 3.2.3).
// Each sweep holds its first value for the settle time, then either ramps
// slowly to its last (quasi-steady against the tire's relaxation; the CSV
// rows are samples at the output rate) or, with "Mode: step and hold",
// steps through evenly spaced points: each ramped in over its step time,
// held, and averaged over the end of the hold, as steady-state test rigs
// measure (one CSV row per point).  The rows are the tire's own reported
// slips and forces in the contact frame K.  "Tire Side" mounts the wheel on
// the left or right of a vehicle frame placed beside it, which is all a
// tire with sided data (Pac02Tire's TYRESIDE) looks at.
#include "channel_table.h"
#include "cli.h"
#include "report_html.h"
#include "session.h"

#include "motive/registry/plugin_registry.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>

namespace motive::cli {

const char* const kTireRigHelp = R"(usage: motive tire-rig CONFIG [--data-root DIR]... [--plugin-dir DIR]... [--output FILE]
                          [--report FILE]

Runs a tire on a test rig (docs/cli.md, "motive tire-rig"): slip-ratio and
slip-angle sweeps at each normal load, and combined-slip sweeps (slip
ratio at fixed slip angles), writing Fx, Fy, Fz, Mx, My, Mz and the slips
as CSV (--output, or the config's "Output"/"File") and the standard curves
as an HTML page (--report, or "Output"/"Report").  A sweep ramps (default)
or, with "Mode: step and hold", holds each of its "Points" and averages
the end of the hold; "Tire Side" (left/right) mounts a tire with sided data.

Exit codes: 0 done, 1 invalid config, 2 bad usage, 4 output not writable,
5 the simulation failed.
)";

namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Range {
  double from = 0, to = 0;
};

// How a sweep moves from its first to its last value after the settle time.
struct Schedule {
  bool step_and_hold = false;
  double ramp = 4.0;            // s, ramp mode: the sweep time
  int points = 0;               // step and hold: points from From to To inclusive
  double step_time = 0.2;       // s, ramping in to each point
  double hold = 1.0;            // s, holding it
  double average = 0.25;        // s, averaged at the end of the hold

  double period() const { return step_time + hold; }
  double duration() const { return step_and_hold ? points * period() : ramp; }
  // (t, u) breakpoints of the fraction u in [0, 1] of the range, from t = 0
  std::vector<std::pair<double, double>> fraction(double settle) const {
    std::vector<std::pair<double, double>> f{{0, 0}};
    auto add = [&](double t, double u) {
      if (t > f.back().first + 1e-12) f.emplace_back(t, u);
    };
    add(settle, 0);
    if (!step_and_hold) {
      add(settle + ramp, 1);
    } else {
      for (int i = 1; i < points; ++i) {
        const double t = settle + i * period();
        add(t, static_cast<double>(i - 1) / (points - 1));
        add(t + step_time, static_cast<double>(i) / (points - 1));
      }
      add(settle + duration(), 1);
    }
    add(f.back().first + 1e3, 1);
    return f;
  }
};

struct SweepSpec {
  Range range;
  Schedule schedule;
};

struct RigSettings {
  std::vector<double> loads{4000, 6000, 8000};  // N
  double speed = 10;                             // m/s
  double camber = 0;                             // rad
  double step = 1e-3, tire_step = 1e-3;          // s
  double settle = 1.0, ramp = 4.0;               // s
  double rate = 100;                             // Hz
  std::optional<SweepSpec> slip_ratio;           // -
  std::optional<SweepSpec> slip_angle;           // rad
  std::vector<double> combined_angles;           // rad, with the slip-ratio sweep
  // the vehicle frame's y offset from the wheel: -1 m mounts it on the
  // left (y_V > 0, ISO 8855), +1 m on the right, 0 on the centre line
  double side_offset = 0;                        // m
  std::string output = "tire_rig.csv", report;
};

// {From, To} and, optionally, Mode "ramp" (default: over the rig's sweep
// time) or "step and hold" with Points, Step Time [s], Hold Time [s],
// Average Time [s].
SweepSpec read_sweep(const ConfigValue& node, const char* key, double scale, double ramp) {
  const ConfigValue& r = require(node, key);
  SweepSpec out;
  out.range = {read_number(r, "From") * scale, read_number(r, "To") * scale};
  const std::string name = std::string("\"") + key + "\": ";
  if (!(out.range.to > out.range.from)) throw ConfigError(r.where, name + "\"To\" must exceed \"From\"");
  Schedule& h = out.schedule;
  h.ramp = ramp;
  const std::string mode = read_string(r, "Mode", "ramp");
  if (mode == "step and hold") {
    h.step_and_hold = true;
    const ConfigValue& n = require(r, "Points");
    if (!n.is_number() || n.number != std::floor(n.number) || n.number < 2 || n.number > 1000)
      throw ConfigError(n.where, name + "\"Points\": expected an integer in 2..1000, got " + n.describe());
    h.points = static_cast<int>(n.number);
    h.step_time = read_number(r, "Step Time [s]", h.step_time);
    h.hold = read_number(r, "Hold Time [s]", h.hold);
    h.average = read_number(r, "Average Time [s]", std::min(h.average, h.hold));
    if (!(h.step_time >= 0) || !(h.hold > 0) || !(h.average > 0) || !(h.average <= h.hold))
      throw ConfigError(r.where, name + "expected Step Time >= 0 s, Hold Time > 0 s and 0 s < Average Time <= "
                                        "Hold Time, got " + std::to_string(h.step_time) + ", " +
                                        std::to_string(h.hold) + ", " + std::to_string(h.average));
  } else if (mode != "ramp") {
    throw ConfigError(require(r, "Mode").where, name + "\"Mode\": expected \"ramp\" or \"step and hold\", got \"" +
                                                    mode + "\"");
  }
  return out;
}

RigSettings read_rig(const ConfigValue& c, const Args& args) {
  RigSettings s;
  if (const ConfigValue* l = c.find("Normal Loads [N]")) {
    s.loads.clear();
    for (const ConfigValue& v : l->elements()) {
      if (!v.is_number() || !(v.number > 0)) throw ConfigError(v.where, "a normal load must be a number > 0 N");
      s.loads.push_back(v.number);
    }
  }
  s.speed = read_number(c, "Forward Speed [m/s]", s.speed);
  if (!(s.speed > 0)) throw ConfigError(require(c, "Forward Speed [m/s]").where, "the forward speed must be > 0 m/s");
  s.camber = read_number(c, "Camber (deg)", 0) * kDeg;
  s.step = read_number(c, "Step [s]", s.step);
  s.tire_step = read_number(c, "Tire Step [s]", s.step);
  s.settle = read_number(c, "Settle Time [s]", s.settle);
  s.ramp = read_number(c, "Sweep Time [s]", s.ramp);
  if (!(s.step > 0) || !(s.tire_step > 0) || !(s.settle >= 0) || !(s.ramp > 0))
    throw ConfigError(c.where, "steps and sweep time must be > 0 s, the settle time >= 0 s");
  if (c.find("Slip Ratio Sweep")) s.slip_ratio = read_sweep(c, "Slip Ratio Sweep", 1, s.ramp);
  if (c.find("Slip Angle Sweep (deg)")) s.slip_angle = read_sweep(c, "Slip Angle Sweep (deg)", kDeg, s.ramp);
  if (const ConfigValue* side = c.find("Tire Side")) {
    const std::string v = side->is_string() ? side->string() : "";
    if (v == "left") s.side_offset = -1;
    else if (v == "right") s.side_offset = 1;
    else throw ConfigError(side->where, "\"Tire Side\": expected \"left\" or \"right\", got " + side->describe());
  }
  if (const ConfigValue* a = c.find("Combined Slip Angles (deg)")) {
    if (!s.slip_ratio) throw ConfigError(a->where, "combined sweeps need a \"Slip Ratio Sweep\"");
    for (const ConfigValue& v : a->elements()) s.combined_angles.push_back(v.number * kDeg);
  }
  if (!s.slip_ratio && !s.slip_angle) throw ConfigError(c.where, "no sweep: give \"Slip Ratio Sweep\" or \"Slip Angle Sweep (deg)\"");
  if (const ConfigValue* o = c.find("Output")) {
    s.output = read_string(*o, "File", s.output);
    s.report = read_string(*o, "Report", "");
    s.rate = read_number(*o, "Rate [Hz]", s.rate);
  }
  if (!args.output.empty()) s.output = args.output;
  if (!args.report.empty()) s.report = args.report;
  return s;
}

// One sweep: the load, and the slip ratio and slip angle commanded over time.
struct Sweep {
  int id = 0;
  const char* kind = "";      // "slip_ratio", "slip_angle", "combined"
  double load = 0;            // N
  Range kappa{0, 0}, alpha{0, 0};
  bool free_rolling = false;  // slip-angle sweeps: the wheel spins freely
  Schedule schedule;
};

double at(const Range& r, double u) { return r.from + u * (r.to - r.from); }

// Writes a sweep's rows: each output sample after the settle time (ramp),
// or one row per step-and-hold point, the mean of the samples in the last
// "Average Time" of its hold, with the point's commanded slips.
class Recorder {
 public:
  Recorder(const Sweep& sw, double settle, long every, ChannelTable& table)
      : sw_(sw), plan_(sw.schedule), settle_(settle), every_(every), table_(table) {}

  // `row`: the table's columns at step `i`, time `time`
  void add(long i, double time, const std::vector<double>& row) {
    if (!plan_.step_and_hold) {
      if (time >= settle_ - 1e-9 && i % every_ == 0) table_.add_row(row);
      return;
    }
    if (point_ >= plan_.points) return;
    const double end = settle_ + (point_ + 1) * plan_.period();
    if (time < end - plan_.average - 1e-9) return;
    if (sum_.empty()) sum_.assign(row.size(), 0.0);
    for (std::size_t k = 0; k < row.size(); ++k) sum_[k] += row[k];
    ++n_;
    if (time < end - 1e-9) return;
    for (double& x : sum_) x /= n_;
    const double u = static_cast<double>(point_) / (plan_.points - 1);
    sum_[0] = sw_.id, sum_[1] = time, sum_[3] = at(sw_.kappa, u), sum_[4] = at(sw_.alpha, u);
    table_.add_row(sum_);
    sum_.clear(), n_ = 0, ++point_;
  }

 private:
  const Sweep& sw_;
  const Schedule& plan_;
  double settle_;
  long every_;
  ChannelTable& table_;
  std::vector<double> sum_;  // over the averaging window of the point being held
  int n_ = 0, point_ = 0;
};

void run_sweep(const Sweep& sw, const RigSettings& s, const ConfigNode& tire_node, PluginRegistry& registry,
               const DataPath& data, const ConfigTree& tree, TerrainSubsystem* terrain, ChannelTable& table) {
  Diagnostics d;
  SubsystemPtr t = instantiate_node(registry, tree, data, tire_node, d);
  if (!t) throw std::runtime_error(d.to_string());
  auto* tire = static_cast<TireSubsystem*>(t.get());
  const double r0 = tire->unloaded_radius();
  const double v = s.speed, settle = s.settle, duration = sw.schedule.duration();
  const Table1D fraction(sw.schedule.fraction(settle), "sweep schedule");
  System system;
  system.set_gravity(Vec3::Zero());
  if (terrain) {
    const Status st = terrain->initialize(BuildContext(system));
    if (!st.ok) throw std::runtime_error("terrain: " + st.message);
  }
  const Vec3 c0(0, 0, r0 - 0.01);  // the wheel centre, 1 cm in: it settles in the settle time
  auto body = [&](const char* name, double mass, const Vec3& inertia, const Vec3& w_B) {
    BodySpec b;
    b.name = name;
    b.mass = mass;
    b.inertia_B = inertia.asDiagonal();
    b.position_W = c0;
    b.velocity_W = Vec3(v, 0, 0);
    b.angular_velocity_B = w_B;
    return system.add_body(b);
  };
  const BodyId sled = body("sled", 100, Vec3::Ones(), Vec3::Zero());
  const BodyId slider = body("slider", 1, Vec3::Ones(), Vec3::Zero());
  const BodyId yaw = body("yaw", 1, Vec3::Ones(), Vec3::Zero());
  const double psi0 = -sw.alpha.from;  // the heading at assembly
  const Mat3 R_yaw0 = Eigen::AngleAxisd(psi0, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 R_spin = R_yaw0 * Eigen::AngleAxisd(s.camber, Vec3::UnitX()).toRotationMatrix();
  const double w0 = v * std::cos(sw.alpha.from) * (1 + sw.kappa.from) / r0;
  BodySpec wb;
  wb.name = "wheel";
  wb.mass = std::max(tire->mass(), 1.0);
  wb.inertia_B = tire->inertia().cwiseMax(0.1).asDiagonal();
  wb.position_W = c0;
  wb.orientation_WB = Quat(R_spin);
  wb.velocity_W = Vec3(v, 0, 0);
  wb.angular_velocity_B = Vec3(0, w0, 0);
  const BodyId wheel = system.add_body(wb);
  Frame along_x{c0, Mat3::Identity()};
  along_x.R_WF << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // z_F = world x
  system.add_linear_actuator("carriage", kGround, sled, along_x, TimeFunction::ramp(0, v));
  system.add_prismatic("vertical", sled, slider, Frame{c0, Mat3::Identity()});
  // the yaw relative to its start: 0 while settling, then the schedule
  const double dpsi = -(sw.alpha.to - sw.alpha.from);
  std::vector<std::pair<double, double>> yaw_table = sw.schedule.fraction(settle);
  for (auto& [t, u] : yaw_table) u *= dpsi;
  system.add_rotation_actuator("yaw", slider, yaw, Frame{c0, Mat3::Identity()},
                               TimeFunction::table(Table1D(yaw_table, "yaw schedule")));
  Frame spin{c0, R_spin * Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix()};  // z_F = y_S
  auto deflection = std::make_shared<double>(0.0);
  if (sw.free_rolling) {
    system.add_revolute("axle", yaw, wheel, spin);
  } else {
    TimeFunction w;
    w.value = [=](double t) {
      const double r_e = r0 - *deflection / 3;
      const double u = fraction(t);
      return v * std::cos(at(sw.alpha, u)) * (1 + at(sw.kappa, u)) / r_e;
    };
    w.rate = [f = w.value](double t) { return (f(t + 1e-6) - f(t - 1e-6)) / 2e-6; };
    w.rate2 = [](double) { return 0.0; };
    system.add_rotation_speed_actuator("axle", yaw, wheel, spin, w);
  }
  BuildContext tc(system);
  tc.attach_to = wheel;
  tc.X_WV.translation() = c0 + Vec3(0, s.side_offset, 0);  // "Tire Side": the wheel at y_V = -offset
  if (const Status st = tire->initialize(tc); !st.ok) throw std::runtime_error(tire->name() + ": " + st.message);
  tire->set_terrain(terrain);
  tire->set_step(s.tire_step);
  system.finalize();

  const long steps = std::lround((settle + duration) / s.step);
  const long every = std::max(1L, std::lround(1 / (s.rate * s.step)));
  Recorder record(sw, settle, every, table);
  for (long i = 0; i <= steps; ++i) {
    const double time = system.time();
    system.clear_external_loads();
    system.add_external_force(slider, Vec3(0, 0, -sw.load), system.body(slider).p_W);
    if (const Status st = tire->synchronize(time, {}); !st.ok) throw std::runtime_error(st.message);
    const TireSubsystem::Report r = tire->report();
    *deflection = r.deflection;
    const double u = fraction(time);
    record.add(i, time, {static_cast<double>(sw.id), time, sw.load, at(sw.kappa, u), at(sw.alpha, u),
                         r.longitudinal_slip, r.slip_angle, r.camber, r.force_K.x(), r.force_K.y(), r.force_K.z(),
                         r.moment_K.x(), r.moment_K.y(), r.moment_K.z()});
    if (i == steps) break;
    system.step(s.step);
    if (const Status st = tire->advance(s.step); !st.ok) throw std::runtime_error(st.message);
  }
}

// The standard curves of the sweeps written so far.
bool write_rig_report(const std::string& file, const std::string& title, const ChannelTable& c,
                      const std::vector<Sweep>& sweeps, const std::string& outcome) {
  std::ofstream out(file);
  if (!out) return false;
  const std::vector<double> id = c.column("sweep"), kappa = c.column("kappa"), alpha = c.column("alpha"),
                            fx = c.column("Fx"), fy = c.column("Fy"), mz = c.column("Mz");
  auto curves = [&](const char* kind, const std::vector<double>& x, double x_scale, const std::vector<double>& y) {
    std::vector<PlotSeries> s;
    for (const Sweep& sw : sweeps) {
      if (std::string(sw.kind) != kind) continue;
      PlotSeries p;
      char label[64];
      if (std::string(kind) == "combined")
        std::snprintf(label, sizeof label, "alpha %.1f deg", sw.alpha.from / kDeg);
      else
        std::snprintf(label, sizeof label, "Fz %.0f N", sw.load);
      p.label = label;
      p.colour = series_colour(s.size());
      for (std::size_t i = 0; i < id.size(); ++i)
        if (static_cast<int>(id[i]) == sw.id) p.x.push_back(x[i] * x_scale), p.y.push_back(y[i]);
      s.push_back(p);
    }
    return s;
  };
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << title
      << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:900px}</style></head><body>\n<h1>"
      << title << "</h1>\n<p>" << outcome << "; forces on the wheel in the contact frame K (ISO 8855), slips as the "
      << "tire reports them.</p>\n";
  out << svg_plot("Fx vs slip ratio", "slip ratio (-)", "Fx (N)", curves("slip_ratio", kappa, 1, fx));
  out << svg_plot("Fy vs slip angle", "slip angle (deg)", "Fy (N)", curves("slip_angle", alpha, 1 / kDeg, fy));
  out << svg_plot("Mz vs slip angle", "slip angle (deg)", "Mz (N m)", curves("slip_angle", alpha, 1 / kDeg, mz));
  out << svg_plot("Combined slip: Fy vs Fx (friction ellipse)", "Fx (N)", "Fy (N)", curves("combined", fx, 1, fy));
  out << "</body></html>\n";
  return static_cast<bool>(out);
}

}  // namespace

int run_tire_rig(const Args& args) {
  int status = kOk;
  const std::unique_ptr<Session> session = open_session(args, "tire-rig", "CONFIG", status);
  if (!session) return status;
  const ConfigTree& tree = session->tree;
  const DataPath& data = session->data;
  PluginRegistry& registry = *session->registry;
  Diagnostics& d = session->diagnostics;
  const ConfigValue& config = session->root();

  RigSettings s;
  const ConfigNode* tire_node = nullptr;
  SubsystemPtr terrain;
  try {
    s = read_rig(config, args);
    tire_node = node_named_by(tree, "Tire Input File");
    if (const ConfigNode* n = node_named_by(tree, "Terrain Input File")) terrain = instantiate_node(registry, tree, data, *n, d);
    if (!tire_node) throw ConfigError(config.where, "missing \"Tire Input File\"");
  } catch (const ConfigError& e) {
    d.error(config.where, e.what());
  }
  if (d.has_errors()) {
    std::cerr << d.to_string() << args.positional[0] << ": " << d.num_errors() << " error(s)\n";
    return kInvalid;
  }

  std::vector<Sweep> sweeps;
  for (double load : s.loads) {
    if (s.slip_ratio)
      sweeps.push_back({0, "slip_ratio", load, s.slip_ratio->range, {0, 0}, false, s.slip_ratio->schedule});
    if (s.slip_angle)
      sweeps.push_back({0, "slip_angle", load, {0, 0}, s.slip_angle->range, true, s.slip_angle->schedule});
  }
  const double mid_load = s.loads[s.loads.size() / 2];
  for (double a : s.combined_angles)
    sweeps.push_back({0, "combined", mid_load, s.slip_ratio->range, {a, a}, false, s.slip_ratio->schedule});
  for (std::size_t i = 0; i < sweeps.size(); ++i) sweeps[i].id = static_cast<int>(i);

  std::ofstream csv(s.output);
  if (!csv) {
    std::cerr << "motive tire-rig: cannot write '" << s.output << "'\n";
    return kIo;
  }
  ChannelTable table({"sweep", "t", "Fz_target", "kappa_command", "alpha_command", "kappa", "alpha", "camber", "Fx",
                      "Fy", "Fz", "Mx", "My", "Mz"},
                     csv);
  std::string outcome = "completed";
  for (const Sweep& sw : sweeps) {
    try {
      run_sweep(sw, s, *tire_node, registry, data, tree, static_cast<TerrainSubsystem*>(terrain.get()), table);
    } catch (const std::exception& e) {
      outcome = std::string("sweep ") + std::to_string(sw.id) + " (" + sw.kind + ") failed: " + e.what();
      std::cerr << "motive tire-rig: " << outcome << " (results so far in " << s.output << ")\n";
      status = kSimulation;
      break;
    }
  }
  const std::string title = read_string(config, "Name", "tire rig");
  if (!s.report.empty() && !write_rig_report(s.report, title, table, sweeps, outcome)) {
    std::cerr << "motive tire-rig: cannot write '" << s.report << "'\n";
    return kIo;
  }
  if (status == kOk)
    std::printf("%zu sweeps, %zu rows; results in %s%s%s\n", sweeps.size(), table.num_rows(), s.output.c_str(),
                s.report.empty() ? "" : ", curves in ", s.report.c_str());
  return status;
}

}  // namespace motive::cli
