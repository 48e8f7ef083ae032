#include "run_output.h"
#include "run_divergence.h"

#include <cmath>
#include <filesystem>

namespace motive::cli {

bool RunOutput::open(const std::string& output, const std::string& csv, const std::vector<std::string>& names,
                     const RunAssembly& a, const Hdf5Metadata& metadata, std::string& error) {
  // an HDF5 --output writes HDF5 only, and the CSV only when --csv asks
  if (is_hdf5_path(output)) {
    hdf5_path_ = output;
    csv_path_ = csv;
  } else {
    csv_path_ = output;
  }
  if (!csv_path_.empty()) {
    csv_.open(csv_path_, std::ios::binary);
    if (!csv_) {
      error = "cannot write '" + csv_path_ + "'";
      return false;
    }
    table_.emplace(names, csv_);
  } else {
    table_.emplace(names);
  }
  if (hdf5_path_.empty()) return true;
  std::vector<Hdf5Channel> channels;
  for (const std::string& n : names) channels.push_back(describe_channel(n));
  std::vector<std::string> body_names;
  for (int i = 0; i < a.system.num_bodies(); ++i)
    if (!a.system.body_fixed(BodyId{i})) {
      bodies_.push_back(BodyId{i});
      body_names.push_back(a.system.body_name(BodyId{i}));
    }
  // as the per-wheel channels: axle from the front, left then right
  std::vector<std::string> tires;
  for (std::size_t k = 0; k < a.tires.size(); ++k) tires.push_back(std::to_string(k / 2) + (k % 2 ? "R" : "L"));
  std::string why;
  hdf5_ = Hdf5Output::create(hdf5_path_, metadata, channels, body_names, tires, why);
  if (!hdf5_) {
    error = "cannot write '" + hdf5_path_ + "': " + why;
    return false;
  }
  if (const auto* soil = dynamic_cast<const SoilNodesPort*>(a.terrain.get()); soil && soil_interval_ > 0) {
    if (!hdf5_->open_soil(soil->soil_grid())) {
      error = "cannot write '" + hdf5_path_ + "': cannot create its /soil group";
      return false;
    }
    soil_ = soil;
  }
  return true;
}

void RunOutput::soil_snapshot(double t) {
  std::vector<SoilNodeState> nodes;
  soil_->stored_soil_nodes(nodes);
  hdf5_->add_soil_snapshot(t, hdf5_->num_rows() - 1, nodes);
}

void RunOutput::add_row(const RunAssembly& a, const std::vector<double>& row) {
  table_->add_row(row);
  kinetic_energy_.push_back(a.system.kinetic_energy());
  if (!hdf5_) return;
  std::vector<Hdf5BodyRow> bodies;
  bodies.reserve(bodies_.size());
  for (BodyId b : bodies_) {
    const BodyKinematics& k = a.system.body(b);
    bodies.push_back({k.p_W, k.q_WB, k.v_W, k.w_W()});
  }
  std::vector<Hdf5TireRow> tires;
  for (const auto& t : a.tires) {
    const TireSubsystem::Report r = static_cast<const TireSubsystem*>(t.get())->report();
    tires.push_back({r.force_K, r.moment_K});
  }
  hdf5_->add_row(row, bodies, tires);
  // the rows' times carry rounding: 1e-9 s early counts as on time
  const double t = row.empty() ? 0 : row[0];
  if (soil_ && t >= next_soil_t_ - 1e-9) {
    soil_snapshot(t);
    next_soil_t_ += soil_interval_ * std::max(1.0, std::floor((t - next_soil_t_) / soil_interval_ + 1 + 1e-9));
  }
}

RunOutput::Cut RunOutput::drop_run_away(double energy_floor) {
  Cut cut;
  const std::size_t n = kinetic_energy_.size();
  if (n == 0) return cut;
  const std::size_t last = last_good_row(kinetic_energy_, energy_floor);
  cut.kept = last + 1;
  cut.dropped = n - cut.kept;
  cut.energy_before = kinetic_energy_[last];
  cut.energy_last = kinetic_energy_[n - 1];
  const std::vector<double> t = table_->column("t");
  cut.last_good_time = t.empty() ? 0 : t[last];
  if (cut.dropped == 0) return cut;
  kinetic_energy_.resize(cut.kept);
  const long long bytes = table_->truncate(cut.kept);
  if (bytes >= 0) {
    // the CSV was flushed up to here: cut it at the first dropped row
    csv_.close();
    std::error_code ec;
    std::filesystem::resize_file(csv_path_, static_cast<std::uintmax_t>(bytes), ec);
    if (ec) failed_ = true;
  }
  if (hdf5_) hdf5_->truncate(cut.kept);
  return cut;
}

bool RunOutput::finish(const std::string& outcome) {
  if (hdf5_) hdf5_->set_outcome(outcome);
  if (csv_.is_open()) {
    csv_.flush();
    if (!csv_) failed_ = true;
  }
  if (hdf5_ && !hdf5_->flush()) failed_ = true;
  return !failed_;
}

std::string RunOutput::files() const {
  if (!hdf5_path_.empty() && !csv_path_.empty()) return hdf5_path_ + " and " + csv_path_;
  return hdf5_path_.empty() ? csv_path_ : hdf5_path_;
}

}  // namespace motive::cli
