// A tracked vehicle built as `motive run` builds it, from a scenario written
// to a temporary folder: the vehicle file (corpus or configs/), Motive's M113
// engine and transmission, a terrain file; files resolve against Chrono's
// corpus (../shared/chrono-vehicle-data) and configs/, or configs/ alone.
// Stepped as the run loop steps it, with the driver's inputs given directly;
// the ground's support on the shoes.  The one fixture of the tracked-vehicle
// tests: the track variants (test_tracked_variants.cpp), the M113 on SCM
// soil (test_tracked_scm.cpp), and Motive's M113 on flat rigid ground
// (m113::M113: test_tracked_vehicle*.cpp).
#pragma once

#include "support/chrono_data.h"
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "run_assembly.h"
#include "session.h"

namespace motive::test {

namespace fs = std::filesystem;

inline const fs::path kTrackConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
inline const fs::path kTrackCorpus = motive_test::chrono_data_dir();

inline bool track_corpus_present() { return fs::exists(kTrackCorpus / "M113" / "vehicle"); }

struct TrackedRun {
  fs::path dir;
  DataPath data;
  Diagnostics d;
  ConfigTree tree;
  cli::RunSettings settings;
  PluginRegistry registry{{MOTIVE_TEST_PLUGIN_DIR}};  // outlives the subsystems its plugins made
  cli::RunAssembly a;
  std::vector<Subsystem*> loop;
  std::vector<char> shoe_body;  // per body: part of a track shoe (tread, web, connector, shoe)
  std::set<int> shoes[2];       // the shoe bodies of each track (TrackAssemblySubsystem::shoe_body)
  double wall = 0;              // s spent in step()

  struct Scenario {
    std::string vehicle;  // relative to the corpus or configs/
    std::string engine = "vehicles/m113/M113_EngineSimple.yaml";
    std::string transmission = "vehicles/m113/M113_AutomaticTransmissionSimpleMap.yaml";
    std::string terrain = "terrain/flat_300x20.yaml";
    double x = 0, z = 0.6;  // chassis frame origin, m
    double step = 5e-4;     // s
    bool corpus = true;     // resolve against the corpus too; false: configs/ alone
  };

  bool load(const std::string& name, const Scenario& s) {
    dir = fs::temp_directory_path() / ("motive-tracked-" + name);
    fs::create_directories(dir);
    std::ofstream(dir / "scenario.yaml") << "Name: " << name << "\n"
                                         << "Vehicle Input File: " << s.vehicle << "\n"
                                         << "Engine Input File: " << s.engine << "\n"
                                         << "Transmission Input File: " << s.transmission << "\n"
                                         << "Terrain Input File: " << s.terrain << "\n"
                                         << "Driver Input File: drivers/DataDriver_Brake.json\n"
                                         << "Initial Location [m]: [" << s.x << ", 0, " << s.z << "]\n"
                                         << "Vehicle Step [s]: " << s.step << "\n";
    data = s.corpus ? DataPath::standard({kTrackCorpus, kTrackConfigs}, false)
                    : DataPath::standard({kTrackConfigs}, false);
    tree = ConfigTree::load((dir / "scenario.yaml").string(), data, d);
    registry.discover(d);
    settings = cli::read_run_settings(tree.files()[0]->root, "", d);
    return !d.has_errors() && cli::instantiate_subsystems(a, tree, registry, data, d);
  }
  void build() {
    cli::build_system(a, settings);
    loop = {a.vehicle.get(), a.engine.get(), a.transmission.get(), a.terrain.get()};
    shoe_body.assign(a.system.num_bodies(), 0);
    for (int b = 0; b < a.system.num_bodies(); ++b)
      shoe_body[b] = a.system.body_name(BodyId{b}).find(" shoe ") != std::string::npos;
    for (int side = 0; side < 2; ++side)
      if (const TrackAssemblySubsystem* t = track(side))
        for (int k = 0; k < t->num_shoes(); ++k) shoes[side].insert(t->shoe_body(k).index);
  }
  ~TrackedRun() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  const TrackAssemblySubsystem* track(int side) const {
    int seen = 0;
    for (int i = 0; i < a.vehicle_sub->num_children(); ++i)
      if (std::string(a.vehicle_sub->child(i)->category()) == TrackAssemblySubsystem::kCategory && seen++ == side)
        return static_cast<const TrackAssemblySubsystem*>(a.vehicle_sub->child(i));
    return nullptr;
  }
  void step(const DriverInputs& in) {
    System& sys = a.system;
    const auto t0 = std::chrono::steady_clock::now();
    sys.clear_external_loads();
    for (Subsystem* s : loop) ASSERT_TRUE(s->synchronize(sys.time(), in).ok) << s->name();
    sys.step(settings.step);
    for (Subsystem* s : loop) ASSERT_TRUE(s->advance(settings.step).ok) << s->name();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // The ground's vertical force (N) on the track shoes' bodies [0] and on
  // every other body [1]: the kernel's contacts with the fixed ground body,
  // plus what a deformable terrain itself put on each body
  // (TerrainSubsystem::load_on).
  std::array<double, 2> ground_support() const {
    const System& sys = a.system;
    std::array<double, 2> f{0, 0};
    for (const ContactPoint& c : sys.contacts()) {
      const int ba = sys.contact_shape(c.shape_A).body.index, bc = sys.contact_shape(c.shape_C).body.index;
      if (bc == kGround.index && ba != kGround.index) f[shoe_body[ba] ? 0 : 1] += c.force_W.z();
      if (ba == kGround.index && bc != kGround.index) f[shoe_body[bc] ? 0 : 1] -= c.force_W.z();
    }
    const auto* terrain = static_cast<const TerrainSubsystem*>(a.terrain.get());
    for (int b = 1; b < sys.num_bodies(); ++b) {
      ContactResultant r;
      if (terrain->load_on(BodyId{b}, r)) f[shoe_body[b] ? 0 : 1] += r.force_W.z();
    }
    return f;
  }
  // The ground's vertical force on each side's shoes (shoes[side]), N: the
  // kernel's contacts with the fixed ground body.
  std::array<double, 2> ground_normal_forces() const {
    const System& sys = a.system;
    std::array<double, 2> f{0, 0};
    for (const ContactPoint& c : sys.contacts()) {
      const int ba = sys.contact_shape(c.shape_A).body.index, bc = sys.contact_shape(c.shape_C).body.index;
      for (int side = 0; side < 2; ++side) {
        if (shoes[side].count(ba) && bc == kGround.index) f[side] += c.force_W.z();
        if (shoes[side].count(bc) && ba == kGround.index) f[side] -= c.force_W.z();
      }
    }
    return f;
  }
  double weight() const {
    double m = 0;
    for (int i = 0; i < a.system.num_bodies(); ++i)
      if (!a.system.body_fixed(BodyId{i})) m += a.system.body_mass(BodyId{i});
    return -m * a.system.gravity().z();
  }
  // The vertical momentum of all bodies, N s.
  double vertical_momentum() const {
    double p = 0;
    for (int i = 0; i < a.system.num_bodies(); ++i)
      if (!a.system.body_fixed(BodyId{i})) p += a.system.body_mass(BodyId{i}) * a.system.body(BodyId{i}).v_W.z();
    return p;
  }
  double forward_speed() const {
    const BodyKinematics& c = a.system.body(a.chassis);
    return c.v_W.dot(c.R_WB.col(0));
  }
};

// Braked for `settle` s, then the ground's support averaged over `measure` s.
// A parked tracked vehicle still heaves and pitches slowly on its lightly
// damped stations seconds after the drop (the M113's +-1-2 cm at ~0.8 Hz),
// so the mean support differs from the weight by the mean rate of change of
// the vertical momentum over the span (Newton's second law for the whole
// vehicle): `momentum_rate` is that rate, (P_z(end) - P_z(start)) / span.
struct Parked {
  double weight = 0, on_shoes = 0, on_others = 0;
  std::array<double, 2> on_side{0, 0};  // N, on each track's shoes (ground_normal_forces)
  double momentum_rate = 0;  // N
  double heave = 0;          // m, the chassis' largest minus smallest height over the span
  double creep = 0;          // m, the chassis' horizontal travel over the measured span
  void print() const {
    std::printf("weight %.1f N, ground on the shoes: left %.1f N, right %.1f N (others %.1f N); momentum rate "
                "%.1f N; the chassis moved %.4f m, heave %.4f m over the span\n",
                weight, on_side[0], on_side[1], on_others, momentum_rate, creep, heave);
  }
};
inline Parked park(TrackedRun& r, double settle, double measure) {
  Parked out;
  DriverInputs braked;
  braked.braking = 1;
  Vec3 start = Vec3::Zero();
  double p0 = 0, z_lo = INFINITY, z_hi = -INFINITY;
  int samples = 0;
  while (r.a.system.time() < settle + measure - 1e-9) {
    r.step(braked);
    if (::testing::Test::HasFatalFailure()) return out;
    if (std::abs(r.a.system.time() - settle) < 0.5 * r.settings.step) {
      start = r.a.system.body(r.a.chassis).p_W;
      p0 = r.vertical_momentum();
    }
    if (r.a.system.time() > settle + 0.5 * r.settings.step) {
      // the forces of each step, sampled at its end: the span's mean is the
      // trapezoid sum's, within a step's change
      const auto f = r.ground_support();
      out.on_shoes += f[0], out.on_others += f[1];
      const auto side = r.ground_normal_forces();
      out.on_side[0] += side[0], out.on_side[1] += side[1];
      ++samples;
      const double z = r.a.system.body(r.a.chassis).p_W.z();
      z_lo = std::min(z_lo, z), z_hi = std::max(z_hi, z);
    }
  }
  out.on_shoes /= samples, out.on_others /= samples;
  out.on_side[0] /= samples, out.on_side[1] /= samples;
  out.weight = r.weight();
  out.momentum_rate = (r.vertical_momentum() - p0) / (samples * r.settings.step);
  out.heave = z_hi - z_lo;
  out.creep = (r.a.system.body(r.a.chassis).p_W - start).head<2>().norm();
  return out;
}

// Braked until `braked` s, then `throttle` with zero steering until `end` s:
// the forward speed every 0.1 s.
struct Drive {
  std::vector<double> t, speed;
  double at(double when) const {
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= when - 1e-9) return speed[k];
    return speed.empty() ? NAN : speed.back();
  }
};
inline Drive drive(TrackedRun& r, double braked, double end, double throttle) {
  Drive out;
  const long every = std::lround(0.1 / r.settings.step);
  long i = 0;
  while (r.a.system.time() < end - 1e-9) {
    DriverInputs in;
    const double t = r.a.system.time();
    in.braking = t < braked ? 1 : 0;
    in.throttle = t < braked ? 0 : throttle;
    r.step(in);
    if (::testing::Test::HasFatalFailure()) return out;
    if (++i % every == 0) {
      out.t.push_back(r.a.system.time());
      out.speed.push_back(r.forward_speed());
    }
  }
  return out;
}

}  // namespace motive::test

namespace motive::m113 {

inline const std::filesystem::path kConfigs = test::kTrackConfigs;

// Motive's M113 (configs/vehicles/m113) in the scenario of m113_accel.yaml,
// with a chosen vehicle file (relative to configs/) and step; files resolve
// against configs/ alone.
struct M113 : test::TrackedRun {
  bool load(const std::string& name, const std::string& vehicle = "vehicles/m113/M113_Vehicle_SinglePin.yaml",
            double step = 5e-4) {
    Scenario s;
    s.vehicle = vehicle;
    s.step = step;
    s.corpus = false;
    return TrackedRun::load("m113-" + name, s);
  }
};

}  // namespace motive::m113
