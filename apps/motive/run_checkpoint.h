// What `motive run --checkpoint-at T FILE` saves of a run and `--restart
// FILE` restores (issue 17), in the sections of checkpoint_file.h:
//   "kernel"           the system's state block (System::save_state: poses,
//                      velocities, accelerations, multipliers, clutch modes,
//                      time, the contacts of the last force evaluation);
//   "CATEGORY:NAME"    each subsystem of the loop (the vehicle with all its
//                      children, the trailer, each tire, engine,
//                      transmission, terrain) and the driver: its own states
//                      (Subsystem::save_state), in the fixed or the growing
//                      form (motive/plugin_api/growing_state.h);
//   "run"              the loop's position: the step index, the driver
//                      inputs applied at it and the output row written at it.
// The checkpoint is taken at an output row, after the driver's synchronize
// and the row, before the subsystems' synchronize: the restarted run writes
// that row again, then takes the step the interrupted one took.
#pragma once

#include "checkpoint_file.h"
#include "cli.h"
#include "run_assembly.h"
#include "session.h"

#include <cstdint>
#include <string>
#include <vector>

namespace motive::cli {

struct RunPosition {
  std::int64_t step = 0;     // the loop's step index
  DriverInputs inputs;       // applied at that step (after the rate limits)
  std::vector<double> row;   // the output row written at it
};

// This run's header at (time, step): the build (compiler and libraries,
// Motive's version, a hash of the executable and of every plugin library
// found), the scenario's text and --set options, every config file read.
CheckpointHeader describe_run(const Session& session, const Args& args, double time, std::int64_t step);

// The run's whole state.
Checkpoint collect_checkpoint(const RunAssembly& a, const std::vector<Subsystem*>& loop, const Subsystem& driver,
                              const RunPosition& position, CheckpointHeader header);

// Restores the run from `c`, whose header compare_runs() accepted; false
// with `error` naming each section that is missing, left over, or of
// another size than this run's subsystem (nothing is restored then).
bool restore_checkpoint(const Checkpoint& c, RunAssembly& a, const std::vector<Subsystem*>& loop, Subsystem& driver,
                        RunPosition& position, std::string& error);

// The step at which --checkpoint-at T writes: the first output row at or
// after T (rows every `output_every` steps of `h`).
long checkpoint_step(double T, double h, long output_every);

// --restart FILE: reads the file, checks it against this run and restores
// it; kOk, or kInvalid with the reasons printed.
int restart_run(const Session& session, const Args& args, RunAssembly& a, const std::vector<Subsystem*>& loop,
                Subsystem& driver, RunPosition& position);

// Whether a restored position lies on an output row of a run of `steps`
// steps with a row every `output_every`, with a row of `channels` values;
// else `error` says why.
bool position_fits(const RunPosition& p, long steps, long output_every, std::size_t channels, std::string& error);

// --checkpoint-at T FILE: writes the run's state at `position`; false with
// `error` when the file cannot be written.
bool write_run_checkpoint(const Session& session, const Args& args, const RunAssembly& a,
                          const std::vector<Subsystem*>& loop, const Subsystem& driver, const RunPosition& position,
                          std::string& error);

}  // namespace motive::cli
