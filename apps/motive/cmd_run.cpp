// motive run SCENARIO: builds the scenario's vehicle, tires, powertrain,
// terrain and driver (run_assembly.h), and runs the Synchronize/Advance loop
// of docs/vehicle_assembly.md, writing the standard channels as CSV and, on
// request, an HTML report and where the time went.
#include "channel_table.h"
#include "cli.h"
#include "live_run.h"
#include "report_html.h"
#include "run_assembly.h"
#include "run_checkpoint.h"
#include "run_output.h"
#include "scene_output.h"
#include "session.h"

#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include <tbb/global_control.h>

namespace motive::cli {

const char* const kRunHelp = R"(usage: motive run SCENARIO [--data-root DIR]... [--plugin-dir DIR]... [--output FILE]
                          [--report FILE] [--profile] [--threads N] [--state-hash]
                          [--set KEY=VALUE]... [--trust-config-plugins] [--csv FILE]
                          [--replay FILE.html] [--povray DIR] [--live [PORT]] [--listen ADDR]
                          [--checkpoint-at T FILE] [--restart FILE]

Runs a scenario (YAML or JSON): the vehicle, its tires, engine and
transmission, the terrain and the driver it names, for its duration, and
writes the standard channels (time, pose, speed, accelerations at the driver,
driver inputs, engine speed, gear, per-wheel normal load and slips) as CSV to
the scenario's "Output" file or --output FILE.  Progress and the real-time
factor go to standard error.  An output file ending in .h5 or .hdf5 is
written as HDF5 instead (every channel with its unit and description, each
body's pose and velocity, each tire's force and moment, the scenario text;
docs/cli.md), and a CSV only when --csv FILE asks for one.

  --report FILE   also write an HTML page of plots (no network needed)
  --csv FILE      with an HDF5 output, also write the channels as CSV
  --replay FILE.html
                  also write a 3-D replay of the run: one page (no network
                  needed) with the bodies, terrain, path and tire forces,
                  a timeline, cameras and the channel plots
  --povray DIR    also write POV-Ray scenes, one per output row, for
                  scripts/render-povray.sh DIR
  --live [PORT]   run in real time and serve a live view on
                  http://127.0.0.1:PORT (default 8765, 0: any free port; the
                  URL with its token is printed at the start): the 3-D view,
                  scrolling plots, pause, resume, reset, stop, and the
                  keyboard or a gamepad driving an InteractiveDriver
                  (--set "Driver Input File=drivers/InteractiveDriver.json")
  --listen ADDR   with --live, serve on ADDR instead of 127.0.0.1 (the token
                  is still required)
  --profile       print where the wall time went (driver, tires, powertrain,
                  vehicle subsystems, the kernel's step and inside it force
                  elements, constraints, assembly, factorization, solves)
  --threads N     threads for the whole run: the kernel's step (the halves
                  of its factorization and solves) and TBB's loops (contact
                  pairs, soil nodes); default: the kernel on one thread, TBB
                  on all cores.  The results are the same for any N.
  --state-hash    print a hash of the whole state over every step (equal
                  hashes: bitwise equal runs, e.g. with --threads 1 and 2)
  --checkpoint-at T FILE
                  write the whole state (kernel, every subsystem's own
                  states, soil, driver, the output's position) at the first
                  output row at or after T s to FILE, and go on
  --restart FILE  continue from a checkpoint of this scenario and build:
                  the output (header, then the rows from the checkpoint's
                  time on) equals the uninterrupted run's, bit for bit; a
                  checkpoint of another scenario, config or build, or a
                  damaged file, is refused (exit code 1) naming the difference
  --set KEY=VALUE replace (or add) a top-level key of the scenario before it
                  is read, the value in YAML (repeatable): --set "Duration
                  [s]=2" --set "Vehicle Input File=uaz/vehicle/UAZBUS_Vehicle.json"
  --trust-config-plugins
                  use the scenario's "Plugin Folders" even where they lie
                  outside the trusted folders (the install's,
                  MOTIVE_PLUGIN_PATH, --plugin-dir)

Exit codes: 0 done, 1 invalid scenario, 2 bad usage, 4 output not writable,
5 the simulation failed (the output and report written so far stay
readable; the rows of a run-away before the failure are dropped, and the
message says when the last good state was).
)";

namespace {

using Clock = std::chrono::steady_clock;

Vec3 euler_zyx(const Mat3& R) {  // roll, pitch, yaw (ISO 8855 intrinsic z-y-x)
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

// FNV-1a over the bytes of the whole state after every step: the kernel's
// (positions, velocities, accelerations, multipliers) and every subsystem's
// own (tire slip states, soil, controllers); equal hashes mean bitwise equal
// trajectories (a run's determinism, across thread counts).
struct StateHash {
  std::uint64_t value = 14695981039346656037ull;
  std::vector<double> buffer;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) value = (value ^ b[i]) * 1099511628211ull;
  }
  void subsystem(const Subsystem& s) {
    buffer.resize(static_cast<std::size_t>(s.num_states()));
    s.save_state(buffer.data());
    bytes(buffer.data(), buffer.size() * sizeof(double));
  }
  void add(const RunAssembly& a, const std::vector<Subsystem*>& loop, const Subsystem& driver) {
    const std::vector<double> kernel = a.system.save_state();
    bytes(kernel.data(), kernel.size() * sizeof(double));
    for (const Subsystem* s : loop) subsystem(*s);
    for (int i = 0; i < a.vehicle_sub->num_children(); ++i) subsystem(*a.vehicle_sub->child(i));
    subsystem(driver);
  }
};

// Wall time by phase of the loop, s.
struct Profile {
  enum Phase { Driver, Tires, Powertrain, Vehicle, Terrain, Kernel, Output, kCount };
  double seconds[kCount] = {};
  static constexpr const char* kNames[kCount] = {"driver", "tires", "powertrain", "vehicle subsystems",
                                                 "terrain", "kernel step", "output"};
};

// Times its scope into the profile when there is one (--profile): some 30
// clock reads a step cost about 2 % of a vehicle run otherwise.
class PhaseTimer {
 public:
  PhaseTimer(Profile* p, Profile::Phase phase) : p_(p), phase_(phase) {
    if (p_) start_ = Clock::now();
  }
  ~PhaseTimer() {
    if (p_) p_->seconds[phase_] += std::chrono::duration<double>(Clock::now() - start_).count();
  }

 private:
  Profile* p_;
  Profile::Phase phase_;
  Clock::time_point start_;
};

std::vector<std::string> channel_names(const std::vector<std::string>& wheels, const VehicleSubsystem* vehicle,
                                       const VehicleSubsystem* trailer) {
  std::vector<std::string> n{"t", "x", "y", "z", "roll", "pitch", "yaw", "forward_speed", "lateral_acceleration",
                             "longitudinal_acceleration", "steering", "throttle", "braking", "engine_speed_rpm",
                             "gear"};
  // per wheel, by its port's label ("0L", dual wheels "1LI", trailer "T0L")
  for (const std::string& w : wheels) n.push_back("Fz_" + w), n.push_back("slip_" + w), n.push_back("slip_angle_" + w);
  // after the per-wheel triples, so the columns before keep their places
  for (const std::string& w : wheels) n.push_back("Fx_" + w), n.push_back("spin_" + w);
  // the vehicle's own channels last (a tracked vehicle's sprockets and
  // tracks), then the trailer's (its speed, the hitch force)
  for (const VehicleSubsystem* v : {vehicle, trailer})
    if (v)
      for (const VehicleSubsystem::Channel& c : v->channels()) n.push_back(c.name);
  return n;
}

Profile::Phase phase_of(const Subsystem* s) {
  const std::string c = s->category();
  if (c == "Tire") return Profile::Tires;
  if (c == "Engine" || c == "Transmission") return Profile::Powertrain;
  if (c == "Terrain") return Profile::Terrain;
  return Profile::Vehicle;
}

// The state the driver observes.
VehicleState observe(const RunAssembly& a, const Vec3& com_R, const Eigen::Isometry3d& X_VD) {
  const BodyKinematics& c = a.system.body(a.chassis);
  VehicleState state;
  state.time = a.system.time();
  state.X_WV.linear() = c.R_WB;
  state.X_WV.translation() = c.p_W - c.R_WB * com_R;
  state.v_WV_W = c.v_W + c.w_W().cross(state.X_WV.translation() - c.p_W);
  state.w_WV_W = c.w_W();
  state.forward_speed = state.v_WV_W.dot(c.R_WB.col(0));
  state.X_VD = X_VD;
  if (a.crankshaft.index >= 0) state.engine_speed = a.system.shaft(a.crankshaft).speed;
  if (a.transmission) state.gear = static_cast<TransmissionSubsystem*>(a.transmission.get())->current_gear();
  return state;
}

std::vector<double> channel_row(const RunAssembly& a, const VehicleState& state, const DriverInputs& in,
                                const Vec3& com_R) {
  const BodyKinematics& c = a.system.body(a.chassis);
  // acceleration of the driver point, in the chassis axes
  const Vec3 r_W = c.R_WB * (state.X_VD.translation() - com_R);
  const Vec3 w = c.w_W(), alpha = c.R_WB * a.system.body_angular_acceleration_B(a.chassis);
  const Vec3 a_W = a.system.body_acceleration_W(a.chassis) + alpha.cross(r_W) + w.cross(w.cross(r_W));
  const Vec3 a_V = c.R_WB.transpose() * a_W;
  const Vec3 e = euler_zyx(c.R_WB);
  const Vec3& p = state.X_WV.translation();
  std::vector<double> row{state.time, p.x(), p.y(), p.z(), e.x(), e.y(), e.z(), state.forward_speed, a_V.y(),
                          a_V.x(), in.steering, in.throttle, in.braking,
                          state.engine_speed * 60 / (2 * std::numbers::pi), static_cast<double>(state.gear)};
  for (const auto& t : a.tires) {
    const TireSubsystem::Report r = static_cast<const TireSubsystem*>(t.get())->report();
    row.push_back(r.force_K.z()), row.push_back(r.longitudinal_slip), row.push_back(r.slip_angle);
  }
  // the longitudinal tire force (contact frame) and the wheel's spin about
  // its spindle's y axis, for momentum balances and drive ratios
  for (std::size_t k = 0; k < a.tires.size(); ++k) {
    const TireSubsystem::Report r = static_cast<const TireSubsystem*>(a.tires[k].get())->report();
    row.push_back(r.force_K.x());
    row.push_back(k < a.spindles.size() ? a.system.body(a.spindles[k]).w_B.y() : 0.0);
  }
  for (const VehicleSubsystem* v : {static_cast<const VehicleSubsystem*>(a.vehicle_sub),
                                    static_cast<const VehicleSubsystem*>(a.trailer_sub)})
    if (v)
      for (const VehicleSubsystem::Channel& c : v->channels()) row.push_back(c.value);
  return row;
}

void print_profile(const Profile& p, const KernelTimings& k, const SolverStatistics& solver, double wall,
                   double simulated, long steps) {
  std::printf("where the time went (%ld steps, %.3f s wall):\n", steps, wall);
  double accounted = 0;
  for (int i = 0; i < Profile::kCount; ++i) {
    accounted += p.seconds[i];
    std::printf("  %-20s %8.3f s  %5.1f %%  %7.2f us a step  RTF %.5f\n", Profile::kNames[i], p.seconds[i],
                100 * p.seconds[i] / wall, 1e6 * p.seconds[i] / std::max(steps, 1L), p.seconds[i] / simulated);
  }
  std::printf("  %-20s %8.3f s  %5.1f %%\n", "rest of the loop", wall - accounted, 100 * (wall - accounted) / wall);
  std::printf("inside the kernel step (KKT matrix %d x %d, %ld nonzeros in L):\n", solver.kkt_size, solver.kkt_size,
              solver.factor_nonzeros);
  const std::pair<const char*, double> phases[] = {{"force elements", k.forces},     {"constraints", k.constraints},
                                                   {"matrix assembly", k.assembly}, {"factorization", k.factorization},
                                                   {"solves", k.solves}};
  double inner = 0;
  for (const auto& [name, t] : phases) {
    inner += t;
    std::printf("  %-20s %8.3f s  %5.1f %%  %7.2f us a step  RTF %.5f\n", name, t, 100 * t / wall,
                1e6 * t / std::max(steps, 1L), t / simulated);
  }
  const double step = p.seconds[Profile::Kernel];
  std::printf("  %-20s %8.3f s  %5.1f %%\n", "integrator rest", step - inner, 100 * (step - inner) / wall);
}

}  // namespace

int run_run(const Args& args) {
  int status = kOk;
  if (!args.listen.empty() && args.live_port < 0) {
    std::cerr << "motive run: --listen goes with --live\n";
    return kUsage;
  }
  const std::unique_ptr<Session> session = open_session(args, "run", "SCENARIO", status);
  if (!session) return status;
  const ConfigTree& tree = session->tree;
  const DataPath& data = session->data;
  PluginRegistry& registry = *session->registry;
  Diagnostics& d = session->diagnostics;
  const ConfigValue& scenario = session->root();

  RunSettings settings = read_run_settings(scenario, args.output, d);
  settings.integrator.collect_timings = args.profile;
  std::optional<tbb::global_control> tbb_threads;
  if (args.threads > 0) {
    settings.integrator.threads = args.threads;
    tbb_threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(args.threads));
  }
  RunAssembly a;
  if (!instantiate_subsystems(a, tree, registry, data, d) || d.has_errors()) {
    std::cerr << d.to_string() << args.positional[0] << ": " << d.num_errors() << " error(s)\n";
    return kInvalid;
  }
  std::cerr << d.to_string();  // warnings (a vehicle bundle replacing the scenario's tire...)
  try {
    build_system(a, settings);
  } catch (const std::exception& e) {
    std::cerr << "motive run: " << args.positional[0] << ": " << e.what() << "\n";
    return kInvalid;
  }
  {
    // what the ground carries at rest: every moving body with the tires on it
    double mass = 0;
    for (int i = 0; i < a.system.num_bodies(); ++i)
      if (!a.system.body_fixed(BodyId{i})) mass += a.system.body_mass(BodyId{i});
    std::fprintf(stderr, "moving mass: %.2f kg\n", mass);
  }

  std::vector<Subsystem*> loop{a.vehicle.get()};
  if (a.trailer) loop.push_back(a.trailer.get());
  for (auto& t : a.tires) loop.push_back(t.get());
  if (a.engine) loop.push_back(a.engine.get());
  if (a.transmission) loop.push_back(a.transmission.get());
  // a deformable terrain (SCMTerrain) adds its loads on the bodies over it
  loop.push_back(a.terrain.get());
  auto* driver = static_cast<DriverSubsystem*>(a.driver.get());
  const double h = settings.step;
  const long steps = static_cast<long>(std::ceil(settings.duration / h - 1e-9));
  const long output_every = std::max(1L, std::lround(1 / (settings.output_rate * h)));
  // --restart: the loop resumes at the checkpoint's step, whose driver
  // inputs and output row it saved (run_checkpoint.h)
  RunPosition resumed;
  if (!args.restart.empty()) {
    if (const int r = restart_run(*session, args, a, loop, *driver, resumed); r != kOk) return r;
    const std::size_t channels = channel_names(a.tire_labels, a.vehicle_sub, a.trailer_sub).size();
    if (std::string error; !position_fits(resumed, steps, output_every, channels, error)) {
      std::cerr << "motive run: the checkpoint '" << args.restart << "' does not fit this run: " << error << "\n";
      return kInvalid;
    }
  }
  // --checkpoint-at: written at the first output row at or after T
  const long checkpoint_at = args.checkpoint_at >= 0 ? checkpoint_step(args.checkpoint_at, h, output_every) : -1;
  if (checkpoint_at > steps || (checkpoint_at >= 0 && checkpoint_at < resumed.step)) {
    std::cerr << "motive run: --checkpoint-at " << args.checkpoint_at << " s lies outside the run\n";
    return kUsage;
  }
  if (std::string error; checkpoint_at >= 0 && !checkpoint_writable(args.checkpoint_file, error)) {
    std::cerr << "motive run: " << error << "\n";
    return kIo;
  }

  if (!args.csv.empty() && !is_hdf5_path(settings.output)) {
    std::cerr << "motive run: --csv goes with an HDF5 output (.h5, .hdf5); '" << settings.output
              << "' is a CSV already\n";
    return kUsage;
  }
  RunOutput output;
  {
    std::ostringstream text;
    text << std::ifstream(args.positional[0]).rdbuf();
    const Hdf5Metadata metadata{args.positional[0], text.str(), MOTIVE_VERSION, args.command_line};
    std::string error;
    output.set_soil_snapshot_interval(settings.soil_snapshot_interval);
    std::vector<std::string> names = channel_names(a.tire_labels, a.vehicle_sub, a.trailer_sub);
    if (args.live_port >= 0) names.push_back("segment");  // --live: a reset starts a new segment (docs/cli.md)
    if (!output.open(settings.output, args.csv, names, a, metadata, error)) {
      std::cerr << "motive run: " << error << "\n";
      return kIo;
    }
  }
  const ChannelTable& channels = output.table();
  SceneOutput scene_output(args.replay, args.povray);
  if (std::string error; !scene_output.open(a, driver->path_W(), error)) {
    std::cerr << "motive run: " << error << "\n";
    return kIo;
  }
  auto* terrain = static_cast<TerrainSubsystem*>(a.terrain.get());
  // the live view (--live): the driver's command port and reset's state
  LiveRun live(args.live_port, args.listen.empty() ? "127.0.0.1" : args.listen);
  {
    std::vector<Subsystem*> stateful = loop;
    for (int k = 0; k < a.vehicle_sub->num_children(); ++k) stateful.push_back(a.vehicle_sub->child(k));
    stateful.push_back(driver);
    if (std::string error; !live.open(a, stateful, driver->path_W(), channels.names(),
                                      read_string(scenario, "Name", args.positional[0]), settings.duration, error)) {
      std::cerr << "motive run: --live: " << error << "\n";
      return kIo;
    }
  }
  const Vec3 com_R = a.chassis_sub ? a.chassis_sub->com_R() : Vec3::Zero();
  const Eigen::Isometry3d X_VD = a.chassis_sub ? a.chassis_sub->driver_position_R() : Eigen::Isometry3d::Identity();
  Profile profile;
  Profile* const timing = args.profile ? &profile : nullptr;
  long iterations = 0;
  std::string outcome = "completed";
  const auto start = Clock::now();
  const double start_time = a.system.time();  // s, the checkpoint's on --restart
  int next_report = 1 + static_cast<int>(10 * resumed.step / std::max(steps, 1L));
  auto check = [](const Status& s, const std::string& what) {
    if (!s.ok) throw std::runtime_error(what + ": " + s.message);
  };
  DriverInputs applied;  // what reached the vehicle last step
  std::vector<double> start_row;  // --live: the first output row, for a reset's
  StateHash state_hash;
  try {
    for (long i = resumed.step; i <= steps; ++i) {
      const VehicleState state = observe(a, com_R, X_VD);
      DriverInputs in;
      const bool resuming = !args.restart.empty() && i == resumed.step;
      if (resuming) {
        in = applied = resumed.inputs;
      } else {
        PhaseTimer t(timing, Profile::Driver);
        driver->observe(state);
        check(driver->synchronize(state.time, live.command()), "driver");
        in = driver->inputs();
        // the first step takes the driver's inputs as they are
        if (i > 0) in = limit_rates(in, applied, settings.input_rate_limits, h);
        applied = in;
      }
      if (i % output_every == 0) {
        PhaseTimer t(timing, Profile::Output);
        // a live reset's first row is the start's: the state is restored bit
        // for bit, but the tires report their last step's contact, which is
        // not state (as a checkpoint keeps its row, run_checkpoint.h)
        std::vector<double> row = resuming                         ? resumed.row
                                  : i == 0 && !start_row.empty() ? start_row
                                                                 : channel_row(a, state, in, com_R);
        if (i == 0 && live.active() && start_row.empty()) start_row = row;
        if (live.active()) {
          std::vector<double> with_segment = row;  // the checkpoint keeps the row without it
          with_segment.push_back(live.segment());
          output.add_row(a, with_segment);
        } else {
          output.add_row(a, row);
        }
        scene_output.add_frame(a);
        if (i == checkpoint_at)
          if (std::string error; !write_run_checkpoint(*session, args, a, loop, *driver, {i, in, row}, error))
            throw std::runtime_error(error);
      }
      if (live.due(state.time)) {
        std::vector<double> row = channel_row(a, state, in, com_R);
        row.push_back(live.segment());
        const LiveRun::Action act = live.frame(a, row);
        if (act == LiveRun::Action::Stop) break;
        if (act == LiveRun::Action::Reset) {
          live.reset(a);
          output.restart_time();
          i = -1;  // the loop starts again at step 0, in the next segment
          continue;
        }
      }
      if (i == steps) break;
      System& system = a.system;
      system.clear_external_loads();
      for (Subsystem* s : loop) {
        PhaseTimer t(timing, phase_of(s));
        check(s->synchronize(state.time, in), s->name());
      }
      if (settings.drag > 0) {
        const Vec3 v = system.body(a.chassis).v_W;
        system.add_external_force(a.chassis, -settings.drag * v.norm() * v, system.body(a.chassis).p_W);
      }
      {
        PhaseTimer t(timing, Profile::Kernel);
        system.step(h);
      }
      iterations += system.last_iterations();
      for (Subsystem* s : loop) {
        PhaseTimer t(timing, phase_of(s));
        check(s->advance(h), s->name());
      }
      if (args.state_hash) state_hash.add(a, loop, *driver);
      const Vec3& p = state.X_WV.translation();
      if (std::isnan(terrain->height(p.x(), p.y())))
        throw SimulationError("the vehicle left the terrain at t = " + std::to_string(system.time()) +
                              " s, (x, y) = (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")");
      if (i + 1 >= next_report * steps / 10) {
        const double wall = std::chrono::duration<double>(Clock::now() - start).count();
        std::cerr << "\r[" << std::string(next_report, '#') << std::string(10 - next_report, ' ') << "] t = "
                  << system.time() << " s, " << state.forward_speed << " m/s, real-time factor "
                  << wall / (system.time() - start_time) << std::flush;
        ++next_report;
      }
    }
  } catch (const std::exception& e) {
    outcome = std::string("failed: ") + e.what();
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const double simulated = std::max(a.system.time() - start_time, 1e-12);
  std::cerr << "\n";
  live.finish(a, outcome, a.system.time());
  // a failed run's run-away rows are garbage: cut them before the report
  RunOutput::Cut cut;
  if (outcome != "completed") {
    double mass = 0;
    for (int b = 0; b < a.system.num_bodies(); ++b)
      if (!a.system.body_fixed(BodyId{b})) mass += a.system.body_mass(BodyId{b});
    cut = output.drop_run_away(0.5 * mass * 1.0 * 1.0);  // the whole mass at 1 m/s, J
  }
  std::string written = outcome;
  if (cut.dropped > 0)
    written += "; the last good state was at t = " + std::to_string(cut.last_good_time) + " s, the " +
               std::to_string(cut.dropped) + " rows after it were dropped";
  if (!output.finish(written)) {
    std::cerr << "motive run: cannot write '" << output.files() << "'\n";
    status = kIo;
  }
  if (!args.report.empty()) {
    ReportInfo info{read_string(scenario, "Name", args.positional[0]), args.positional[0], outcome, wall / simulated,
                    driver->path_W()};
    if (!write_html_report(args.report, channels, info)) {
      std::cerr << "motive run: cannot write '" << args.report << "'\n";
      status = kIo;
    }
  }
  if (std::string error; !scene_output.finish(
          channels, {read_string(scenario, "Name", args.positional[0]), args.positional[0], outcome}, error)) {
    std::cerr << "motive run: " << error << "\n";
    status = kIo;
  }
  // steps the kernel had to take again (System::step): a count that is not
  // zero says where the run needed shorter steps than it was given
  const StepStatistics retried = a.system.step_statistics();
  if (retried.fast_fallbacks + retried.halvings + retried.unconverged_steps > 0)
    std::fprintf(outcome == "completed" ? stdout : stderr,
                 "step control: %ld of %ld steps retried with Newton's iterations, %ld halved, %ld kept unconverged\n",
                 retried.fast_fallbacks, retried.steps, retried.halvings, retried.unconverged_steps);
  if (outcome != "completed") {
    std::cerr << "motive run: the simulation " << outcome << "\n";
    if (cut.dropped > 0)
      std::fprintf(stderr,
                   "motive run: the last good state was at t = %.6g s (kinetic energy %.4g J); the %zu rows after "
                   "it ran away (to %.4g J) and were dropped\n",
                   cut.last_good_time, cut.energy_before, cut.dropped, cut.energy_last);
    else if (cut.kept > 0)
      std::fprintf(stderr, "motive run: the last state written was at t = %.6g s\n", cut.last_good_time);
    std::cerr << "motive run: results up to it in " << output.files() << "\n";
    return kSimulation;
  }
  std::printf("simulated %.3f s in %.3f s wall: real-time factor %.4f, %.2f iterations a step; results in %s\n",
              simulated, wall, wall / simulated, static_cast<double>(iterations) / std::max(steps - resumed.step, 1L),
              output.files().c_str());
  if (args.state_hash) std::printf("state hash: %016llx over %ld steps\n", static_cast<unsigned long long>(state_hash.value), steps);
  if (args.profile) print_profile(profile, a.system.kernel_timings(), a.system.solver_statistics(), wall, simulated, steps);
  return status;
}

}  // namespace motive::cli
