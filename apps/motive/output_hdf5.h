// `motive run --output run.h5`: the run's results as one HDF5 file (libhdf5's
// C API), readable by h5py and HDFView.  Layout (docs/cli.md):
//   /channels/<name>              float64 [N], the CSV's columns, attributes
//                                 "unit", "description" and "csv_column"
//   /bodies/<name>/position       float64 [N x 3], m, centre of mass in W
//   /bodies/<name>/orientation    float64 [N x 4], quaternion w, x, y, z of R_WB
//   /bodies/<name>/velocity       float64 [N x 3], m/s, of the centre of mass in W
//   /bodies/<name>/angular_velocity float64 [N x 3], rad/s, in W
//   /tires/<wheel>/force, moment  float64 [N x 3], N and N m, on the wheel in
//                                 the contact frame K (x heading, z normal)
//   /soil                         a deformable soil's sinkage snapshots (a
//                                 terrain with SoilNodesPort): attributes
//                                 x_min, y_min, spacing (m) place node (i, j);
//                                 per snapshot k: time [M] (s), row [M] (its
//                                 /channels row), first [M] (its first node);
//                                 per node: i, j (int32), sinkage (float32, m),
//                                 pressure (float32, Pa); snapshot k holds the
//                                 nodes first[k] .. first[k+1] - 1 (the last to
//                                 the end), every node stored at its time
//   /metadata                     the scenario text; attributes: its file,
//                                 Motive version, command line, outcome
// Row k of every dataset is the state at /channels/t[k].  The datasets are
// chunked and extendible; rows are written and the file flushed every
// kFlushEvery rows and at the end, so a run that stops leaves a readable
// file, and truncate() drops rows (a diverged run's last ones).
// Uncompressed: byte shuffle and zlib level 1 saved 14 % of the DLC's file
// (2.9 MB, the bodies' doubles vary in every digit) at 3x the write time.
#pragma once

#include "motive/kernel/types.h"
#include "motive/plugin_api/terrain_ports.h"

#include <memory>
#include <string>
#include <vector>

namespace motive::cli {

struct Hdf5Channel {
  std::string name, unit, description;
  std::string column;  // the CSV's header, kept as the attribute "csv_column"
};

struct Hdf5Metadata {
  std::string scenario_file, scenario_text, motive_version, command_line;
};

// One body's state at one row (its centre of mass).
struct Hdf5BodyRow {
  Vec3 p_W = Vec3::Zero();
  Quat q_WB = Quat::Identity();
  Vec3 v_W = Vec3::Zero(), w_W = Vec3::Zero();
};

// One tire's loads at one row, in its contact frame.
struct Hdf5TireRow {
  Vec3 force_K = Vec3::Zero(), moment_K = Vec3::Zero();
};

class Hdf5Output {
 public:
  // nullptr, with `error` set, when `path` cannot be created.  Body and tire
  // names become group names ('/' replaced, repeats numbered).
  static std::unique_ptr<Hdf5Output> create(const std::string& path, const Hdf5Metadata& metadata,
                                            const std::vector<Hdf5Channel>& channels,
                                            const std::vector<std::string>& bodies,
                                            const std::vector<std::string>& tires, std::string& error);
  ~Hdf5Output();  // writes what is pending and closes the file
  Hdf5Output(const Hdf5Output&) = delete;
  Hdf5Output& operator=(const Hdf5Output&) = delete;

  // One row: the channels in the order given, each body and each tire.
  void add_row(const std::vector<double>& channels, const std::vector<Hdf5BodyRow>& bodies,
               const std::vector<Hdf5TireRow>& tires);
  // Creates /soil with the grid's frame; false on a write error.
  bool open_soil(const SoilGridFrame& grid);
  // One snapshot of the soil's stored nodes at the state of channel row
  // `row` (time `t`); written at once (snapshots are few).
  void add_soil_snapshot(double t, std::size_t row, const std::vector<SoilNodeState>& nodes);
  // Keeps the first `rows` rows (written or pending), drops the rest (and
  // the soil snapshots of the rows dropped).
  void truncate(std::size_t rows);
  // Writes the pending rows and flushes the file.  False on a write error.
  bool flush();
  // The run's outcome ("completed", "failed: ... last good state ..."), as
  // /metadata's attribute "outcome" (replaced when set again).
  void set_outcome(const std::string& outcome);
  std::size_t num_rows() const;

  static constexpr std::size_t kFlushEvery = 250;  // rows: 5 s at 50 Hz (a flush costs some 0.7 ms)

 private:
  struct Impl;
  explicit Hdf5Output(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The unit and description of a standard `motive run` channel (the CSV's
// column names); a vehicle's own channel carries its unit in brackets
// ("sprocket_speed_L [rad/s]").
Hdf5Channel describe_channel(const std::string& name);

// True when `path` names an HDF5 file (.h5 or .hdf5).
bool is_hdf5_path(const std::string& path);

}  // namespace motive::cli
