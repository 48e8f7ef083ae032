#include "scm_terrain.h"

#include "scm_output.h"
#include "hull_mesh.h"
#include "soil_element.h"
#include "vertical_ray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

namespace motive::plugins {

namespace {

// MOTIVE_SCM_THREADS, when set to a positive integer, overrides "Threads".
int thread_count(int configured) {
  if (const char* env = std::getenv("MOTIVE_SCM_THREADS")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  return configured;
}

}  // namespace

SCMTerrain::SCMTerrain(const ConfigValue& config, const CreateContext&) : SCMTerrain(scm::read_params(config)) {}

SCMTerrain::SCMTerrain(const scm::Params& params) : TerrainSubsystem(params.name), soil_(params) {
  soil_.set_threads(thread_count(params.threads));
  // MOTIVE_SCM_PARALLEL_MIN_NODES=N: the parallel tasks' threshold (SoilGrid::
  // set_parallel_min_nodes; 0: every update), to measure where threads pay
  if (const char* env = std::getenv("MOTIVE_SCM_PARALLEL_MIN_NODES"); env && *env) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end && *end == '\0' && n >= 0) soil_.set_parallel_min_nodes(n);
  }
  // MOTIVE_SCM_PROFILE=1: where the soil's time went, on stderr at the end
  if (const char* env = std::getenv("MOTIVE_SCM_PROFILE"); env && std::atoi(env) > 0) {
    timings_ = std::make_unique<scm::UpdateTimings>();
    // MOTIVE_SCM_PROFILE_FILE=path: each update's CPU times too (bench/scm_cpu.sh)
    if (const char* file = std::getenv("MOTIVE_SCM_PROFILE_FILE"); file && *file) {
      profile_file_ = file;
      timings_->record = true;
    }
    soil_.set_timings(timings_.get());
  }
}

void SCMTerrain::print_timings() const {
  const scm::UpdateTimings& t = *timings_;
  if (t.updates == 0) return;
  const double n = static_cast<double>(t.updates), us = 1e6 / n;
  std::fprintf(stderr,
               "SCMTerrain '%s': %ld updates on %d thread(s) (%ld parallel), %.0f nodes visited an update (%.0f slots); "
               "us an update: prepare %.2f (bodies' rows %.2f), tasks %.2f (their work %.2f), finish %.2f, total %.2f; "
               "tasks' CPU on the caller %.2f, on helpers %.2f, the busier thread's %.2f, the busiest as dealt %.2f\n",
               name_.c_str(), t.updates, soil_.threads(), t.parallel_updates, static_cast<double>(t.visited) / n,
               static_cast<double>(t.slots) / n,
               t.prepare * us, t.rows * us, t.tasks * us, t.task_work * us, t.finish * us, (t.prepare + t.tasks + t.finish) * us,
               t.task_cpu_caller * us, t.task_cpu_helpers * us, t.task_cpu_busier * us, t.task_cpu_dealt * us);
  // CPU times (thread clocks), which a loaded machine inflates far less than
  // wall times: the serial parts, and the tasks over the updates in which
  // every thread ran its own tasks; their sum is the critical path
  const double serial_cpu = (t.prepare_cpu + t.finish_cpu) * us;
  std::fprintf(stderr, "SCMTerrain '%s': CPU us an update: prepare %.2f, finish %.2f, tasks %.2f",
               name_.c_str(), t.prepare_cpu * us, t.finish_cpu * us, (t.task_cpu_caller + t.task_cpu_helpers) * us);
  if (t.clean_updates > 0) {
    const double c = 1e6 / static_cast<double>(t.clean_updates);
    std::fprintf(stderr, "; %ld updates with every thread on its own tasks: tasks %.2f in all, the busiest thread %.2f; "
                 "critical path (serial + busiest) %.2f",
                 t.clean_updates, t.clean_task_cpu * c, t.clean_task_cpu_busiest * c, serial_cpu + t.clean_task_cpu_busiest * c);
  } else {
    std::fprintf(stderr, "; critical path (serial + tasks) %.2f", serial_cpu + (t.task_cpu_caller + t.task_cpu_helpers) * us);
  }
  std::fprintf(stderr, "\n");
  if (!profile_file_.empty()) {
    // one line an update: prepare and finish CPU (us), clean (1/0), tasks,
    // then per task its CPU (us), body and dealt thread
    std::FILE* f = std::fopen(profile_file_.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "SCMTerrain '%s': cannot write %s\n", name_.c_str(), profile_file_.c_str());
      return;
    }
    const std::vector<double>& v = t.per_update;
    for (std::size_t k = 0; k + 4 <= v.size();) {
      const std::size_t tasks = static_cast<std::size_t>(v[k + 3]);
      std::fprintf(f, "%.3f %.3f %.0f %zu", 1e6 * v[k], 1e6 * v[k + 1], v[k + 2], tasks);
      for (std::size_t c = 0; c < tasks; ++c)
        std::fprintf(f, " %.3f %.0f %.0f", 1e6 * v[k + 4 + 3 * c], v[k + 5 + 3 * c], v[k + 6 + 3 * c]);
      std::fprintf(f, "\n");
      k += 4 + 3 * tasks;
    }
    std::fclose(f);
  }
}

// The sinkage files are written once, at the end of a run (not when the
// terrain was only built, as by `motive validate`).
SCMTerrain::~SCMTerrain() {
  if (!started_) return;
  if (timings_) print_timings();
  try {
    // the grid file and the images the terrain file's "Output" names (scm_output.h)
    for (const std::string& problem : scm::write_output_files(soil_))
      std::cerr << "SCMTerrain '" << name_ << "': " << problem << '\n';
  } catch (...) {
  }
}

bool SCMTerrain::load_on(BodyId body, ContactResultant& out) const noexcept {
  // summed over the body's shapes (one load each)
  ContactResultant sum;
  double weight = 0;
  for (const scm::SoilLoad& l : loads_) {
    if (l.body.index != body.index || l.nodes == 0) continue;
    sum.points += l.nodes;
    sum.depth = std::max(sum.depth, l.max_sinkage);
    sum.force_W += l.force_W;
    sum.torque_W += l.torque_W;
    sum.point_W += l.force_W.z() * l.point_W;
    weight += l.force_W.z();
  }
  if (sum.points == 0) return false;
  if (weight > 0) sum.point_W /= weight;
  out = sum;
  return true;
}

// The shapes exist once the vehicle and its tires are built: run assembly
// initializes the terrain after them, and then each body with shapes gets
// its soil element (soil_element.h) before the system is finalized.  Built
// earlier (a terrain made before its bodies), the shapes are found at the
// first synchronize() and the soil's loads stay explicit.
Status SCMTerrain::initialize(const BuildContext& ctx) noexcept {
  system_ = &ctx.system;
  return guarded([&] {
    if (ctx.system.num_contact_shapes() == 0) return;
    find_shapes();
    for (int s : shapes_) {
      const BodyId body = ctx.system.contact_shape(s).body;
      bool known = false;
      for (const auto& [b, e] : elements_) known |= b.index == body.index;
      if (known) continue;
      auto element = std::make_unique<scm::SoilElement>(name_ + " soil under '" + ctx.system.body_name(body) + "'", body);
      elements_.emplace_back(body, element.get());
      ctx.system.add_force_element(std::move(element));
    }
  });
}

void SCMTerrain::find_shapes() {
  System& system = *system_;
  for (int s = 0; s < system.num_contact_shapes(); ++s) {
    const ContactShapeSpec& spec = system.contact_shape(s);
    if (spec.body.index <= 0 || system.body_fixed(spec.body)) continue;
    // the soil is terrain, in the default contact group (contact.h): a shape
    // whose mask leaves that group out never touches it (a tracked vehicle's
    // road wheels and the shoes' wheel-side boxes: only the shoes' pads do)
    if (!(spec.mask & kContactGroupDefault)) continue;
    const ContactShape* ray_shape = &spec.shape;
    if (spec.shape.kind == ShapeKind::ConvexHull) {
      // the rays see a hull as the closed mesh of its faces (hull_mesh.h)
      std::optional<ContactShape> mesh = scm::hull_as_mesh(spec.shape);
      if (!mesh) {
        std::cerr << "warning: SCMTerrain '" << name_ << "': convex hull '" << spec.name << "' has more than "
                  << scm::kMaxHullVertices << " vertices or no volume; the soil ignores it\n";
        continue;
      }
      hull_meshes_.push_back(std::move(*mesh));
      ray_shape = &hull_meshes_.back();
    } else if (!scm::ray_castable(spec.shape.kind)) {
      continue;  // planes and height fields are static
    }
    shapes_.push_back(s);
    ray_shapes_.push_back(ray_shape);
    radii_.push_back(scm::bounding_radius(*ray_shape));  // once: a mesh's is a loop over its vertices
  }
  shapes_found_ = true;
}



Vec3 SCMTerrain::normal(double x, double y) const noexcept {
  if (!soil_.on_patch(x, y)) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  return Vec3::UnitZ();
}

double SCMTerrain::friction(double x, double y) const noexcept {
  if (!soil_.on_patch(x, y)) return std::numeric_limits<double>::quiet_NaN();
  return std::tan(soil_.params().friction_angle);
}

Status SCMTerrain::synchronize(double time, const DriverInputs&) noexcept {
  if (!system_) return Status::error("SCMTerrain '" + name_ + "': synchronize() before initialize()");
  return guarded([&] {
    System& system = *system_;
    // the shapes exist once the vehicle and its tires are built, after the terrain
    if (!shapes_found_) find_shapes();
    const double dt = started_ ? time - last_time_ : 0.0;
    started_ = true;
    last_time_ = time;

    const double z0 = soil_.params().center_W.z();
    bodies_.resize(shapes_.size());
    for (std::size_t k = 0; k < shapes_.size(); ++k) {
      const ContactShapeSpec& spec = system.contact_shape(shapes_[k]);
      const BodyKinematics& kin = system.body(spec.body);
      scm::SoilContactBody& b = bodies_[k];
      b.body = spec.body;
      b.shape = ray_shapes_[k];
      b.X_WS.linear() = kin.R_WB * spec.shape.R_BS;
      b.X_WS.translation() = kin.point_W(spec.shape.p_BS);
      b.p_W = kin.p_W, b.v_W = kin.v_W, b.w_W = kin.w_W();
      // a shape down at the soil's level but off the patch would fall through
      const Vec3& c = b.X_WS.translation();
      if (c.z() - radii_[k] <= z0 && !soil_.on_patch(c.x(), c.y())) {
        std::ostringstream m;
        m << "SCMTerrain '" << name_ << "': shape '" << spec.name << "' on body '" << system.body_name(spec.body)
          << "' left the soil patch at t = " << time << " s, (x, y) = (" << c.x() << ", " << c.y()
          << ") m; the patch spans x in [" << soil_.x_of(0) << ", " << soil_.x_of(soil_.nx()) << "], y in ["
          << soil_.y_of(0) << ", " << soil_.y_of(soil_.ny()) << "] m";
        throw std::runtime_error(m.str());
      }
    }
    soil_.update(bodies_, dt, loads_);
    for (std::size_t k = 0; k < loads_.size(); ++k) {
      const scm::SoilLoad& l = loads_[k];
      if (l.nodes == 0) continue;
      system.add_external_force(l.body, l.force_W, bodies_[k].p_W);
      system.add_external_torque(l.body, l.torque_W);
    }
    // the loads' change over the step, in the iteration matrix
    for (auto& [body, element] : elements_) {
      double k = 0, c = 0;
      for (const scm::SoilLoad& l : loads_)
        if (l.body.index == body.index && l.nodes > 0) k += l.stiffness_z, c += l.damping_z;
      if (k > 0 || c > 0) element->set(system.body(body), k, c);
      else element->clear();
    }
  });
}

}  // namespace motive::plugins
