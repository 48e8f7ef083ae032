// Where `motive run` writes its rows: the CSV (a .csv or any other --output,
// or --csv next to an HDF5 file), the HDF5 file (an --output or "Output"
// file ending in .h5 or .hdf5; output_hdf5.h) and the in-memory table the
// HTML report plots.  On a failed run it drops the rows of the run-away
// (run_divergence.h) from all three.
#pragma once

#include "channel_table.h"
#include "output_hdf5.h"
#include "run_assembly.h"
#include "motive/plugin_api/terrain_ports.h"

#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace motive::cli {

class RunOutput {
 public:
  // Opens the files; false, with `error` naming the file, when one cannot be
  // written.  `csv` is the extra CSV asked for next to an HDF5 `output`.
  bool open(const std::string& output, const std::string& csv, const std::vector<std::string>& names,
            const RunAssembly& a, const Hdf5Metadata& metadata, std::string& error);
  // The soil's sinkage snapshots in an HDF5 file (a terrain with
  // SoilNodesPort): one at the first row, then at the first row at or past
  // every `interval` s of simulated time; 0 writes none.  Before open().
  void set_soil_snapshot_interval(double interval) { soil_interval_ = interval; }
  // The run's time starts again (a reset from the live page): so does the
  // soil snapshots' schedule.
  void restart_time() { next_soil_t_ = 0; }
  // One row of channels (in the order of the names) at the system's state.
  void add_row(const RunAssembly& a, const std::vector<double>& row);

  struct Cut {
    std::size_t kept = 0, dropped = 0;
    double last_good_time = 0;       // s, the last row kept
    double energy_before = 0;        // J, kinetic energy at the last row kept
    double energy_last = 0;          // J, at the last row dropped
  };
  // After a failure: drops the rows after the last good one (none when the
  // run did not run away) from every output.
  Cut drop_run_away(double energy_floor);
  // Writes what is pending and the run's outcome (HDF5 metadata); false
  // when a file could not be written.
  bool finish(const std::string& outcome);

  const ChannelTable& table() const { return *table_; }
  // The files written, for messages ("a.h5 and a.csv").
  std::string files() const;

 private:
  std::string csv_path_, hdf5_path_;
  std::ofstream csv_;
  std::optional<ChannelTable> table_;
  std::unique_ptr<Hdf5Output> hdf5_;
  std::vector<double> kinetic_energy_;  // J, at each row
  std::vector<BodyId> bodies_;          // the moving bodies, in the HDF5 file
  bool failed_ = false;
  const SoilNodesPort* soil_ = nullptr;  // the terrain's, with an HDF5 file
  double soil_interval_ = 1.0;           // s
  double next_soil_t_ = 0;               // s
  void soil_snapshot(double t);
};

}  // namespace motive::cli
