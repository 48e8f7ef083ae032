#include "output_hdf5.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>

namespace motive::cli {

namespace {

// an HDF5 handle closed by its own close function
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id_, o.id_), std::swap(close_, o.close_);
    return *this;
  }
  ~Handle() {
    if (id_ >= 0 && close_) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// a variable-length UTF-8 string type: h5py reads it as str, HDFView shows it
Handle string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

bool string_attribute(hid_t object, const char* name, const std::string& value) {
  const Handle type = string_type();
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle a(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* p = value.c_str();
  return a.ok() && H5Awrite(a.get(), type.get(), &p) >= 0;
}

// a scalar string dataset, for text that may pass an attribute's 64 kB
bool string_dataset(hid_t group, const char* name, const std::string& value) {
  const Handle type = string_type();
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(props.get(), false);
  const Handle d(H5Dcreate2(group, name, type.get(), space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT), H5Dclose);
  const char* p = value.c_str();
  return d.ok() && H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) >= 0;
}

// a group or dataset name: HDF5 splits paths at '/'; a repeat gets " (2)"...
std::string unique_name(std::string name, std::map<std::string, int>& seen) {
  std::replace(name.begin(), name.end(), '/', '_');
  if (name.empty() || name == ".") name = "_";
  const int n = ++seen[name];
  return n == 1 ? name : name + " (" + std::to_string(n) + ")";
}

}  // namespace

// One extendible float64 dataset of N rows of `columns` values (1-D when one).
struct Series {
  Handle dataset;
  int columns = 1;
  std::vector<double> pending;  // rows not written yet, row-major
};

// One extendible 1-D dataset of a fixed-size type, written at once.
struct Column {
  Handle dataset;
  hid_t memory_type = H5I_INVALID_HID;
  hsize_t size = 0;

  bool open(hid_t parent, const char* name, hid_t file_type, hid_t memory, const char* unit, const char* description) {
    const hsize_t dims[1] = {0}, max_dims[1] = {H5S_UNLIMITED}, chunk[1] = {4096};
    const Handle space(H5Screate_simple(1, dims, max_dims), H5Sclose);
    const Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(props.get(), 1, chunk);
    H5Pset_obj_track_times(props.get(), false);
    dataset = Handle(H5Dcreate2(parent, name, file_type, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT), H5Dclose);
    memory_type = memory;
    return dataset.ok() && string_attribute(dataset.get(), "unit", unit) &&
           string_attribute(dataset.get(), "description", description);
  }
  bool append(const void* values, hsize_t count) {
    if (count == 0) return true;
    const hsize_t start[1] = {size}, n[1] = {count}, total[1] = {size + count};
    if (H5Dset_extent(dataset.get(), total) < 0) return false;
    const Handle file_space(H5Dget_space(dataset.get()), H5Sclose);
    const Handle memory(H5Screate_simple(1, n, nullptr), H5Sclose);
    if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, n, nullptr) < 0 ||
        H5Dwrite(dataset.get(), memory_type, memory.get(), file_space.get(), H5P_DEFAULT, values) < 0)
      return false;
    size += count;
    return true;
  }
  bool shrink(hsize_t to) {
    const hsize_t dims[1] = {to};
    size = to;
    return H5Dset_extent(dataset.get(), dims) >= 0;
  }
};

// /soil: the snapshots' index columns and the nodes' columns
struct SoilSnapshots {
  Column time, row, first;   // one entry a snapshot
  Column i, j, sinkage, pressure;  // one entry a node
  std::vector<std::size_t> rows, firsts;  // as written, for truncate()
};

struct Hdf5Output::Impl {
  Handle file;
  std::vector<Series> channels, bodies, tires;  // bodies: 4 a body; tires: 2 a tire
  std::size_t written = 0, pending = 0;
  bool failed = false;
  std::unique_ptr<SoilSnapshots> soil;

  bool open_series(hid_t parent, const std::string& name, int columns, const char* unit, const char* description,
                   std::vector<Series>& into, const std::string& csv_column = {}) {
    const int rank = columns == 1 ? 1 : 2;
    const hsize_t dims[2] = {0, static_cast<hsize_t>(columns)};
    const hsize_t max_dims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(columns)};
    // 256 rows a chunk: some 5 s of 50 Hz rows, 2 kB a column
    const hsize_t chunk[2] = {256, static_cast<hsize_t>(columns)};
    const Handle space(H5Screate_simple(rank, dims, max_dims), H5Sclose);
    const Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_chunk(props.get(), rank, chunk);
    H5Pset_obj_track_times(props.get(), false);  // no clock in the file: equal runs, equal bytes
    Series s;
    s.columns = columns;
    s.dataset = Handle(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, props.get(),
                                  H5P_DEFAULT),
                       H5Dclose);
    if (!s.dataset.ok() || !string_attribute(s.dataset.get(), "unit", unit) ||
        !string_attribute(s.dataset.get(), "description", description) ||
        (!csv_column.empty() && !string_attribute(s.dataset.get(), "csv_column", csv_column)))
      return false;
    into.push_back(std::move(s));
    return true;
  }

  bool write_pending() {
    if (pending == 0) return !failed;
    const hsize_t rows = written + pending;
    for (auto* group : {&channels, &bodies, &tires})
      for (Series& s : *group) {
        const int rank = s.columns == 1 ? 1 : 2;
        const hsize_t size[2] = {rows, static_cast<hsize_t>(s.columns)};
        const hsize_t start[2] = {written, 0}, count[2] = {pending, static_cast<hsize_t>(s.columns)};
        if (H5Dset_extent(s.dataset.get(), size) < 0) {
          failed = true;
          continue;
        }
        const Handle file_space(H5Dget_space(s.dataset.get()), H5Sclose);
        const Handle memory(H5Screate_simple(rank, count, nullptr), H5Sclose);
        if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
            H5Dwrite(s.dataset.get(), H5T_NATIVE_DOUBLE, memory.get(), file_space.get(), H5P_DEFAULT,
                     s.pending.data()) < 0)
          failed = true;
        s.pending.clear();
      }
    written = rows;
    pending = 0;
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) failed = true;
    return !failed;
  }
};

Hdf5Output::Hdf5Output(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Hdf5Output::~Hdf5Output() {
  if (impl_) impl_->write_pending();
}

std::unique_ptr<Hdf5Output> Hdf5Output::create(const std::string& path, const Hdf5Metadata& metadata,
                                               const std::vector<Hdf5Channel>& channels,
                                               const std::vector<std::string>& bodies,
                                               const std::vector<std::string>& tires, std::string& error) {
  // the library's own error stack would go to stderr: the caller reports
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  auto impl = std::make_unique<Impl>();
  impl->file = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!impl->file.ok()) {
    error = "cannot create the HDF5 file (no such folder, or not writable)";
    return nullptr;
  }
  const hid_t f = impl->file.get();
  const Handle group_props(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(group_props.get(), false);
  auto group = [&](hid_t parent, const std::string& name) {
    return Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, group_props.get(), H5P_DEFAULT), H5Gclose);
  };
  bool ok = true;
  {
    const Handle m = group(f, "metadata");
    ok = m.ok() && string_dataset(m.get(), "scenario", metadata.scenario_text) &&
         string_attribute(m.get(), "scenario_file", metadata.scenario_file) &&
         string_attribute(m.get(), "motive_version", metadata.motive_version) &&
         string_attribute(m.get(), "command_line", metadata.command_line) &&
         string_attribute(m.get(), "outcome", "running");
  }
  {
    const Handle g = group(f, "channels");
    std::map<std::string, int> seen;
    ok = ok && g.ok();
    for (const Hdf5Channel& c : channels) {
      ok = ok && impl->open_series(g.get(), unique_name(c.name, seen), 1, c.unit.c_str(), c.description.c_str(),
                                   impl->channels, c.column);
    }
  }
  {
    const Handle g = group(f, "bodies");
    std::map<std::string, int> seen;
    ok = ok && g.ok();
    for (const std::string& name : bodies) {
      const Handle b = group(g.get(), unique_name(name, seen));
      ok = ok && b.ok() &&
           impl->open_series(b.get(), "position", 3, "m", "centre of mass in the world frame (x, y, z)",
                             impl->bodies) &&
           impl->open_series(b.get(), "orientation", 4, "-",
                             "unit quaternion (w, x, y, z) of the body's rotation into the world frame",
                             impl->bodies) &&
           impl->open_series(b.get(), "velocity", 3, "m/s", "velocity of the centre of mass in the world frame",
                             impl->bodies) &&
           impl->open_series(b.get(), "angular_velocity", 3, "rad/s", "angular velocity in the world frame",
                             impl->bodies);
    }
  }
  {
    const Handle g = group(f, "tires");
    std::map<std::string, int> seen;
    ok = ok && g.ok();
    for (const std::string& name : tires) {
      const Handle t = group(g.get(), unique_name(name, seen));
      ok = ok && t.ok() &&
           impl->open_series(t.get(), "force", 3, "N",
                             "force on the wheel (Fx, Fy, Fz) in the contact frame: x the wheel's heading on "
                             "the ground, z the terrain normal",
                             impl->tires) &&
           impl->open_series(t.get(), "moment", 3, "N m",
                             "moment on the wheel about the contact point (Mx, My, Mz) in the contact frame",
                             impl->tires);
    }
  }
  if (!ok || H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) {
    error = "cannot write the HDF5 file's layout";
    return nullptr;
  }
  return std::unique_ptr<Hdf5Output>(new Hdf5Output(std::move(impl)));
}

void Hdf5Output::add_row(const std::vector<double>& channels, const std::vector<Hdf5BodyRow>& bodies,
                         const std::vector<Hdf5TireRow>& tires) {
  Impl& m = *impl_;
  for (std::size_t i = 0; i < m.channels.size(); ++i) m.channels[i].pending.push_back(i < channels.size() ? channels[i] : 0);
  for (std::size_t b = 0; b < bodies.size() && 4 * b + 3 < m.bodies.size(); ++b) {
    const Hdf5BodyRow& r = bodies[b];
    const Quat q = r.q_WB.normalized();
    m.bodies[4 * b].pending.insert(m.bodies[4 * b].pending.end(), r.p_W.data(), r.p_W.data() + 3);
    for (double v : {q.w(), q.x(), q.y(), q.z()}) m.bodies[4 * b + 1].pending.push_back(v);
    m.bodies[4 * b + 2].pending.insert(m.bodies[4 * b + 2].pending.end(), r.v_W.data(), r.v_W.data() + 3);
    m.bodies[4 * b + 3].pending.insert(m.bodies[4 * b + 3].pending.end(), r.w_W.data(), r.w_W.data() + 3);
  }
  for (std::size_t t = 0; t < tires.size() && 2 * t + 1 < m.tires.size(); ++t) {
    const Hdf5TireRow& r = tires[t];
    m.tires[2 * t].pending.insert(m.tires[2 * t].pending.end(), r.force_K.data(), r.force_K.data() + 3);
    m.tires[2 * t + 1].pending.insert(m.tires[2 * t + 1].pending.end(), r.moment_K.data(), r.moment_K.data() + 3);
  }
  if (++m.pending >= kFlushEvery) m.write_pending();
}

bool Hdf5Output::open_soil(const SoilGridFrame& grid) {
  Impl& m = *impl_;
  auto soil = std::make_unique<SoilSnapshots>();
  const Handle g(H5Gcreate2(m.file.get(), "soil", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  bool ok = g.ok();
  const Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
  for (auto [name, value] : {std::pair{"x_min", grid.x_min}, std::pair{"y_min", grid.y_min},
                             std::pair{"spacing", grid.spacing}}) {
    const Handle a(H5Acreate2(g.get(), name, H5T_IEEE_F64LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    ok = ok && a.ok() && H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value) >= 0;
  }
  ok = ok && string_attribute(g.get(), "unit", "m") &&
       string_attribute(g.get(), "description", "node (i, j) at (x_min + i spacing, y_min + j spacing) in W");
  ok = ok && soil->time.open(g.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, "s", "the snapshot's time");
  ok = ok && soil->row.open(g.get(), "row", H5T_STD_U64LE, H5T_NATIVE_UINT64, "-", "the snapshot's row of /channels");
  ok = ok && soil->first.open(g.get(), "first", H5T_STD_U64LE, H5T_NATIVE_UINT64, "-",
                              "the index of the snapshot's first node in i, j, sinkage, pressure");
  ok = ok && soil->i.open(g.get(), "i", H5T_STD_I32LE, H5T_NATIVE_INT32, "-", "the node's index along x");
  ok = ok && soil->j.open(g.get(), "j", H5T_STD_I32LE, H5T_NATIVE_INT32, "-", "the node's index along y");
  ok = ok && soil->sinkage.open(g.get(), "sinkage", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, "m",
                                "below the undisturbed surface (negative on a bulldozed rim)");
  ok = ok && soil->pressure.open(g.get(), "pressure", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, "Pa",
                                 "the normal pressure of the last step");
  if (!ok) {
    m.failed = true;
    return false;
  }
  m.soil = std::move(soil);
  return true;
}

void Hdf5Output::add_soil_snapshot(double t, std::size_t row, const std::vector<SoilNodeState>& nodes) {
  Impl& m = *impl_;
  if (!m.soil) return;
  SoilSnapshots& s = *m.soil;
  const std::uint64_t r = row, first = s.i.size;
  std::vector<std::int32_t> i(nodes.size()), j(nodes.size());
  std::vector<float> sinkage(nodes.size()), pressure(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    i[k] = nodes[k].i, j[k] = nodes[k].j;
    sinkage[k] = static_cast<float>(nodes[k].sinkage), pressure[k] = static_cast<float>(nodes[k].pressure);
  }
  const hsize_t n = nodes.size();
  const bool ok = s.time.append(&t, 1) && s.row.append(&r, 1) && s.first.append(&first, 1) &&
                  s.i.append(i.data(), n) && s.j.append(j.data(), n) && s.sinkage.append(sinkage.data(), n) &&
                  s.pressure.append(pressure.data(), n);
  if (!ok) m.failed = true;
  s.rows.push_back(row);
  s.firsts.push_back(first);
}

void Hdf5Output::truncate(std::size_t rows) {
  Impl& m = *impl_;
  if (m.soil) {
    // the snapshots taken at the rows dropped go with them
    SoilSnapshots& s = *m.soil;
    std::size_t keep = 0;
    while (keep < s.rows.size() && s.rows[keep] < rows) ++keep;
    if (keep < s.rows.size()) {
      const hsize_t nodes = s.firsts[keep];
      bool ok = s.time.shrink(keep) && s.row.shrink(keep) && s.first.shrink(keep);
      for (Column* c : {&s.i, &s.j, &s.sinkage, &s.pressure}) ok = c->shrink(nodes) && ok;
      if (!ok) m.failed = true;
      s.rows.resize(keep);
      s.firsts.resize(keep);
    }
  }
  if (rows >= m.written + m.pending) return;
  if (rows >= m.written) {
    const std::size_t keep = rows - m.written;
    for (auto* group : {&m.channels, &m.bodies, &m.tires})
      for (Series& s : *group) s.pending.resize(keep * static_cast<std::size_t>(s.columns));
    m.pending = keep;
    return;
  }
  // rows already in the file: shrink every dataset (chunked datasets can)
  for (auto* group : {&m.channels, &m.bodies, &m.tires})
    for (Series& s : *group) {
      s.pending.clear();
      const hsize_t size[2] = {rows, static_cast<hsize_t>(s.columns)};
      if (H5Dset_extent(s.dataset.get(), size) < 0) m.failed = true;
    }
  m.written = rows;
  m.pending = 0;
  if (H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL) < 0) m.failed = true;
}

bool Hdf5Output::flush() { return impl_->write_pending(); }

void Hdf5Output::set_outcome(const std::string& outcome) {
  const Handle m(H5Gopen2(impl_->file.get(), "metadata", H5P_DEFAULT), H5Gclose);
  if (!m.ok()) {
    impl_->failed = true;
    return;
  }
  if (H5Aexists(m.get(), "outcome") > 0) H5Adelete(m.get(), "outcome");
  if (!string_attribute(m.get(), "outcome", outcome)) impl_->failed = true;
}

std::size_t Hdf5Output::num_rows() const { return impl_->written + impl_->pending; }

Hdf5Channel describe_channel(const std::string& name) {
  // the standard channels of cmd_run.cpp's channel_row
  static const std::map<std::string, std::pair<const char*, const char*>> fixed = {
      {"t", {"s", "simulated time"}},
      {"x", {"m", "vehicle reference frame's origin, world x"}},
      {"y", {"m", "vehicle reference frame's origin, world y"}},
      {"z", {"m", "vehicle reference frame's origin, world z"}},
      {"roll", {"rad", "chassis roll (ISO 8855 intrinsic z-y-x angles)"}},
      {"pitch", {"rad", "chassis pitch (ISO 8855 intrinsic z-y-x angles)"}},
      {"yaw", {"rad", "chassis yaw (ISO 8855 intrinsic z-y-x angles)"}},
      {"forward_speed", {"m/s", "speed of the vehicle frame's origin along the chassis x axis"}},
      {"lateral_acceleration", {"m/s^2", "acceleration of the driver point along the chassis y axis"}},
      {"longitudinal_acceleration", {"m/s^2", "acceleration of the driver point along the chassis x axis"}},
      {"steering", {"-", "driver's steering input, [-1, 1], positive left"}},
      {"throttle", {"-", "driver's throttle input, [0, 1]"}},
      {"braking", {"-", "driver's braking input, [0, 1]"}},
      {"engine_speed_rpm", {"rpm", "crankshaft speed"}},
      {"gear", {"-", "transmission's current gear (0 neutral, negative reverse)"}},
      // --live only (cmd_run.cpp)
      {"segment", {"-", "live view: the run's segment, 0 from the start, one more at each reset from the page"}},
  };
  if (auto it = fixed.find(name); it != fixed.end()) return {name, it->second.first, it->second.second, name};
  // per wheel: <quantity>_<axle><L|R>
  static const std::pair<const char*, std::pair<const char*, const char*>> wheel[] = {
      {"Fz_", {"N", "tire normal load (contact frame z)"}},
      {"slip_angle_", {"rad", "tire slip angle"}},
      {"slip_", {"-", "tire longitudinal slip"}},
      {"Fx_", {"N", "tire longitudinal force (contact frame x)"}},
      {"spin_", {"rad/s", "wheel spin about the spindle's y axis"}},
  };
  for (const auto& [prefix, info] : wheel)
    if (name.rfind(prefix, 0) == 0)
      return {name, info.first, std::string(info.second) + ", wheel " + name.substr(std::string(prefix).size()) +
                                    " (axle from the front, L/R)",
              name};
  // a vehicle's own channel: "name [unit]"
  const std::size_t open = name.rfind(" ["), close = name.rfind(']');
  if (open != std::string::npos && close == name.size() - 1 && close > open)
    return {name.substr(0, open), name.substr(open + 2, close - open - 2), "the vehicle's channel '" + name + "'",
            name};
  return {name, "", "the vehicle's channel '" + name + "'", name};
}

bool is_hdf5_path(const std::string& path) {
  auto ends_with = [&](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  return ends_with(".h5") || ends_with(".hdf5");
}

}  // namespace motive::cli
