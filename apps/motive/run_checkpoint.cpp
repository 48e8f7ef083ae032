// Collecting a run's state into a checkpoint and restoring it
// (run_checkpoint.h).
#include "run_checkpoint.h"

#include "motive/plugin_api/fingerprint.h"
#include "motive/plugin_api/growing_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace motive::cli {

namespace {

std::string file_text(const std::filesystem::path& p) {
  std::ostringstream text;
  text << std::ifstream(p, std::ios::binary).rdbuf();
  return text.str();
}

std::string hex(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

// A section per subsystem, named "CATEGORY:NAME" ("#2" on a repeat).
std::vector<std::pair<std::string, Subsystem*>> named(const std::vector<Subsystem*>& loop, Subsystem* driver) {
  std::vector<std::pair<std::string, Subsystem*>> out;
  std::map<std::string, int> seen;
  std::vector<Subsystem*> all(loop);
  all.push_back(driver);
  for (Subsystem* s : all) {
    std::string name = std::string(s->category()) + ":" + s->name();
    if (const int k = ++seen[name]; k > 1) name += "#" + std::to_string(k);
    out.emplace_back(std::move(name), s);
  }
  return out;
}

// The subsystem's own state; throws when save_state() wrote past the
// num_states() it declared (a guard value after the block catches it).
std::vector<double> own_state(const Subsystem& s) {
  const auto n = static_cast<std::size_t>(std::max(0, s.num_states()));
  constexpr double kGuard = 0x1.b16b00b5p-1000;
  std::vector<double> v(n + 1, 0.0);
  v[n] = kGuard;
  s.save_state(v.data());
  if (v[n] != kGuard)
    throw std::runtime_error(std::string(s.category()) + " '" + s.name() + "' saved more than the " +
                             std::to_string(n) + " states it declares");
  v.pop_back();
  return v;
}

constexpr std::size_t kRunHead = 6;  // step, steering, throttle, braking, clutch, gear

}  // namespace

CheckpointHeader describe_run(const Session& session, const Args& args, double time, std::int64_t step) {
  CheckpointHeader h;
  // the build: what the fingerprint covers, and the code itself (a rebuilt
  // executable or plugin with other code hashes otherwise)
  std::uint64_t code = fnv1a(file_text("/proc/self/exe"));
  for (const PluginInfo& p : session.registry->plugins()) code = fnv1a(file_text(p.file), code);
  h.build = std::string(MOTIVE_BUILD_FINGERPRINT_TEXT) + "; motive " + MOTIVE_VERSION + "; code " + hex(code);
  h.scenario = args.positional.at(0);
  h.scenario_hash = fnv1a(file_text(args.positional[0]));
  for (const auto& [key, value] : args.sets) h.options += key + "=" + value + "\n";
  for (const auto& f : session.tree.files()) h.files.emplace_back(f->display, fnv1a(file_text(f->path)));
  h.time = time;
  h.step = step;
  return h;
}

Checkpoint collect_checkpoint(const RunAssembly& a, const std::vector<Subsystem*>& loop, const Subsystem& driver,
                              const RunPosition& position, CheckpointHeader header) {
  Checkpoint c;
  c.header = std::move(header);
  c.sections.push_back({"kernel", a.system.save_state()});
  for (const auto& [name, s] : named(loop, const_cast<Subsystem*>(&driver))) c.sections.push_back({name, own_state(*s)});
  const DriverInputs& in = position.inputs;
  std::vector<double> run{static_cast<double>(position.step), in.steering, in.throttle, in.braking, in.clutch,
                          static_cast<double>(in.gear)};
  run.insert(run.end(), position.row.begin(), position.row.end());
  c.sections.push_back({"run", std::move(run)});
  return c;
}

bool restore_checkpoint(const Checkpoint& c, RunAssembly& a, const std::vector<Subsystem*>& loop, Subsystem& driver,
                        RunPosition& position, std::string& error) {
  error.clear();
  const auto subsystems = named(loop, &driver);
  // every section first: nothing is restored from a checkpoint that does not fit
  std::vector<std::string> expected{"kernel", "run"};
  for (const auto& [name, s] : subsystems) {
    expected.push_back(name);
    const CheckpointSection* section = c.find(name);
    if (!section) continue;
    const std::vector<double> fresh = own_state(*s);
    const std::vector<double>& saved = section->values;
    if (is_growing_state(fresh.data(), fresh.size())) {
      if (!is_growing_state(saved.data(), saved.size()))
        error += "section '" + name + "': " + std::to_string(saved.size()) +
                 " values not in the growing form this run's subsystem saves\n";
    } else if (saved.size() != fresh.size()) {
      error += "section '" + name + "': " + std::to_string(saved.size()) + " values, this run's subsystem has " +
               std::to_string(fresh.size()) + "\n";
    }
  }
  for (const std::string& name : expected)
    if (!c.find(name)) error += "section '" + name + "' is missing\n";
  for (const CheckpointSection& s : c.sections)
    if (std::find(expected.begin(), expected.end(), s.name) == expected.end())
      error += "section '" + s.name + "' belongs to no subsystem of this run\n";
  const CheckpointSection* run = c.find("run");
  if (run && run->values.size() < kRunHead) error += "section 'run': too short\n";
  if (!error.empty()) return false;

  try {
    a.system.restore_state(c.find("kernel")->values);
  } catch (const std::exception& e) {
    error = std::string("section 'kernel': ") + e.what() + "\n";
    return false;
  }
  for (const auto& [name, s] : subsystems) {
    const std::vector<double>& saved = c.find(name)->values;
    s->restore_state(saved.data());
    // a growing state the subsystem found inconsistent it leaves alone
    if (is_growing_state(saved.data(), saved.size()) && static_cast<std::size_t>(s->num_states()) != saved.size())
      error += "section '" + name + "': the subsystem did not take its " + std::to_string(saved.size()) +
               " values (their counts do not fit)\n";
  }
  if (!error.empty()) return false;
  const std::vector<double>& r = run->values;
  position.step = static_cast<std::int64_t>(r[0]);
  position.inputs.steering = r[1], position.inputs.throttle = r[2], position.inputs.braking = r[3];
  position.inputs.clutch = r[4], position.inputs.gear = static_cast<int>(r[5]);
  position.row.assign(r.begin() + kRunHead, r.end());
  return true;
}

long checkpoint_step(double T, double h, long output_every) {
  const long first = static_cast<long>(std::ceil(T / h - 1e-9));
  return (first + output_every - 1) / output_every * output_every;
}

int restart_run(const Session& session, const Args& args, RunAssembly& a, const std::vector<Subsystem*>& loop,
                Subsystem& driver, RunPosition& position) {
  std::string error;
  const std::optional<Checkpoint> c = read_checkpoint(args.restart, error);
  if (!c) {
    std::cerr << "motive run: " << error << "\n";
    return kInvalid;
  }
  const std::string diff = compare_runs(c->header, describe_run(session, args, 0, 0));
  if (!diff.empty()) {
    std::cerr << "motive run: the checkpoint '" << args.restart << "' is not of this run:\n" << diff;
    return kInvalid;
  }
  bool restored = false;
  try {
    restored = restore_checkpoint(*c, a, loop, driver, position, error);
  } catch (const std::exception& e) {
    error = std::string(e.what()) + "\n";
  }
  if (!restored) {
    std::cerr << "motive run: the checkpoint '" << args.restart << "' does not fit this run:\n" << error;
    return kInvalid;
  }
  std::fprintf(stderr, "restarted from '%s' at t = %.6g s\n", args.restart.c_str(), c->header.time);
  return kOk;
}

bool position_fits(const RunPosition& p, long steps, long output_every, std::size_t channels, std::string& error) {
  if (p.step < 0 || p.step > steps || p.step % output_every != 0)
    error = "its step " + std::to_string(p.step) + " is no output row of this run's " + std::to_string(steps) +
            " steps (a row every " + std::to_string(output_every) + ")";
  else if (p.row.size() != channels)
    error = "its row has " + std::to_string(p.row.size()) + " channels, this run writes " + std::to_string(channels);
  return error.empty();
}

bool write_run_checkpoint(const Session& session, const Args& args, const RunAssembly& a,
                          const std::vector<Subsystem*>& loop, const Subsystem& driver, const RunPosition& position,
                          std::string& error) {
  const Checkpoint c = collect_checkpoint(a, loop, driver, position,
                                          describe_run(session, args, a.system.time(), position.step));
  if (!write_checkpoint(args.checkpoint_file, c, error)) return false;
  std::fprintf(stderr, "\ncheckpoint at t = %.6g s written to '%s'\n", a.system.time(), args.checkpoint_file.c_str());
  return true;
}

}  // namespace motive::cli
