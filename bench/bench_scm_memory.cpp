// Memory of the SCM soil (plugins/terrain/scm) after a long drive: four
// HMMWV-size wheels (rigid cylinders, radius 0.47 m, width 0.254 m, track
// 1.8 m, wheelbase 3.3 m) rolling at 10 m/s along the diagonal of a
// 1 km x 1 km patch at 2 cm resolution (50 000 x 50 000 nodes), sunk 3 cm,
// one soil update every 2 ms (2 cm of travel, one node), for the distance of
// the argument (m).  The wheels' motion is prescribed: what is measured is
// the soil's storage, not the vehicle.
//
// Counters: touched (stored) nodes, the process's resident set before and
// after the drive (/proc/self/statm) and its peak (getrusage), the growth per
// stored node.  MOTIVE_SCM_BENCH_OUTPUT=<prefix> also writes the output
// files at the end (scm_output.h) and reports the peak after them.
// Run: build/<dir>/bin/bench_scm_memory (or /usr/bin/time -v for the
// whole process).
#include "scm_output.h"
#include "scm_soil.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

namespace {

using namespace motive;
using namespace motive::plugins::scm;

double resident_mb() {
  long pages_total = 0, pages_resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages_total, &pages_resident) != 2) pages_resident = 0;
    std::fclose(f);
  }
  return pages_resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

Params patch_1km() {
  Params p;
  p.length = 1000, p.width = 1000, p.spacing = 0.02;
  p.bekker_kphi = 2e6, p.bekker_kc = 0, p.bekker_n = 1.1;
  p.cohesion = 0, p.friction_angle = 30 * std::numbers::pi / 180, p.janosi_k = 0.01;
  p.elastic_stiffness = 2e8, p.damping = 3e4;
  p.threads = 1;
  return p;
}

void BM_ScmMemoryLongDrive(benchmark::State& state) {
  const double distance = static_cast<double>(state.range(0));
  const double radius = 0.47, half_width = 0.127, sinkage = 0.03, speed = 10, dt = 2e-3;
  const double yaw = std::numbers::pi / 4;
  const Vec3 heading(std::cos(yaw), std::sin(yaw), 0), lateral(-std::sin(yaw), std::cos(yaw), 0);
  // the cylinder's axis z_S along the wheel's axle (lateral)
  const Mat3 R_WS = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()))
                        .toRotationMatrix();
  const ContactShape wheel = ContactShape::cylinder(radius, half_width);
  const Vec3 start(-400, -400, radius - sinkage);
  const Vec3 corners[4] = {1.65 * heading + 0.9 * lateral, 1.65 * heading - 0.9 * lateral,
                           -1.65 * heading + 0.9 * lateral, -1.65 * heading - 0.9 * lateral};
  const long steps = std::lround(distance / (speed * dt));
  for (auto _ : state) {
    const double before = resident_mb();
    SoilGrid soil(patch_1km());
    std::vector<SoilContactBody> bodies(4);
    long in_contact = 0;
    for (long n = 0; n <= steps; ++n) {
      const Vec3 centre = start + (speed * dt * n) * heading;
      for (int k = 0; k < 4; ++k) {
        SoilContactBody& b = bodies[static_cast<std::size_t>(k)];
        b.body = BodyId{k + 1};
        b.shape = &wheel;
        b.X_WS.linear() = R_WS;
        b.X_WS.translation() = centre + corners[k];
        b.p_W = b.X_WS.translation();
        b.v_W = speed * heading;
        b.w_W = (speed / radius) * lateral;  // rolling without slip
      }
      const std::vector<SoilLoad> loads = soil.update(bodies, n == 0 ? 0.0 : dt);
      if (n == steps)
        for (const SoilLoad& l : loads) in_contact += l.nodes;
    }
    const double after = resident_mb();
    const double nodes = static_cast<double>(soil.num_stored_nodes());
    state.counters["stored_nodes"] = nodes;
    state.counters["nodes_in_contact_at_end"] = static_cast<double>(in_contact);
    state.counters["rss_before_MB"] = before;
    state.counters["rss_after_MB"] = after;
    state.counters["peak_rss_MB"] = peak_mb();
    state.counters["bytes_per_node"] = nodes > 0 ? (after - before) * 1024 * 1024 / nodes : 0;
    // tiles of 8 x 8 nodes (node_store.h): their share of the nodes that are stored
    const double tiles = static_cast<double>(soil.num_tiles());
    state.counters["tiles"] = tiles;
    state.counters["tile_fill"] = tiles > 0 ? nodes / (tiles * 64) : 0;
    if (const char* prefix = std::getenv("MOTIVE_SCM_BENCH_OUTPUT")) {
      const Params& p = soil.params();
      const std::vector<std::string> problems = write_field_files(node_samples(soil), GridFrame{soil.x_of(0), soil.y_of(0), p.spacing},
                                                                  prefix, p.image_max_side);
      for (const std::string& e : problems) std::fprintf(stderr, "%s\n", e.c_str());
      state.counters["peak_rss_with_output_MB"] = peak_mb();
    }
  }
}
BENCHMARK(BM_ScmMemoryLongDrive)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
