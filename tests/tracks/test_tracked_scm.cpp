// The single-pin M113 (configs/vehicles/m113) on configs/scenarios/m113_scm.yaml's
// soil (terrain/scm_50x50.yaml: the hmmwv_scm soil, 5 cm grid; here without
// its output files), built as `motive run` builds it (tracked_run_util.h):
//   - parked and braked 2.5 s: the soil's vertical loads on the shoes
//     (SCMTerrain::load_on) carry the weight within 0.5 % once the rate of
//     change of the still sinking and heaving vehicle's vertical momentum is
//     taken off (Newton's second law for the whole vehicle), that rate under
//     3 % of the weight, and the soil pushes on nothing else (the shapes
//     whose contact mask leaves out the terrain's group, the road wheels and
//     the shoes' wheel-side boxes, are not the soil's);
//   - the sinkage against Bekker's pressure-sinkage law, a hand calculation
//     from the soil's numbers (k_phi = 2e6 Pa/m^n, k_c = 0, n = 1.1, so b
//     drops out; Bekker 1969, Wong "Theory of Ground Vehicles" 4th ed.
//     eq. 2.52): with N shoes loaded, each carries W / N on its central pad
//     (A_c = 0.11 x 0.19 m, bottom 3 cm below the pins) and its two side
//     pads (A_s = 2 x 0.1315 x 0.0542 m, 2 cm higher), so its sinkage z
//     solves W / N = k_phi (A_c z^n + A_s (z - 0.02)^n).  The shoes' mean
//     sinkage (each shoe's deepest node) is within a factor 0.7..2 of it: the
//     pressure peaks under the road wheels and a shoe's deepest node lies
//     below its mean (figures printed);
//   - then half throttle 2.5 s: it drives forward.
// The 8 s scenario itself is bench/m113_scm.sh's run.
#include "tracks/tracked_run_util.h"

#include <cstdio>
#include <sstream>

namespace motive {
namespace {

using test::TrackedRun;
namespace fs = std::filesystem;

// The scenario's soil file without its "Output" (the field files).
fs::path soil_without_output(const fs::path& dir) {
  std::ifstream in(test::kTrackConfigs / "terrain/scm_50x50.yaml");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const std::string::size_type at = text.find("\nOutput:");
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) text.erase(at + 1);
  fs::create_directories(dir);
  std::ofstream(dir / "soil.yaml") << text;
  return dir / "soil.yaml";
}

// z (m) with W / N = k_phi (A_c z^n + A_s (z - dz)^n), by bisection.
double bekker_shoe_sinkage(double load, double kphi, double n, double A_c, double A_s, double dz) {
  auto f = [&](double z) {
    return kphi * (A_c * std::pow(z, n) + A_s * std::pow(std::max(0.0, z - dz), n)) - load;
  };
  double lo = 0, hi = 1;
  for (int i = 0; i < 100; ++i) (f(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST(TrackedScm, ParkedTheSoilCarriesItsShoesAtBekkersSinkageThenItDrives) {
  const fs::path files = fs::temp_directory_path() / "motive-tracked-scm-files";
  TrackedRun r;
  TrackedRun::Scenario s;
  s.vehicle = "vehicles/m113/M113_Vehicle_SinglePin.yaml";
  s.terrain = soil_without_output(files).string();
  s.x = 0;
  ASSERT_TRUE(r.load("scm", s)) << r.d.to_string();
  r.settings.integrator.fast_mode = true;  // as m113_scm.yaml
  r.build();
  const test::Parked p = test::park(r, 2.0, 0.5);
  if (HasFatalFailure()) return;
  // the shoes the soil pushes on, and their deepest nodes
  const auto* terrain = static_cast<const TerrainSubsystem*>(r.a.terrain.get());
  int loaded = 0;
  double depth_sum = 0, deepest = 0;
  for (int b = 1; b < r.a.system.num_bodies(); ++b) {
    ContactResultant c;
    if (!r.shoe_body[b] || !terrain->load_on(BodyId{b}, c) || c.force_W.z() <= 0) continue;
    ++loaded;
    depth_sum += c.depth;
    deepest = std::max(deepest, c.depth);
  }
  ASSERT_GT(loaded, 20);
  const double mean_depth = depth_sum / loaded;
  // Bekker's z for W / N on each loaded shoe's pads (the shoe file's boxes)
  const double kphi = 2e6, n = 1.1, A_c = 0.11 * 0.19, A_s = 2 * 0.1315 * 0.0542;
  const double z_shoe = bekker_shoe_sinkage(p.weight / loaded, kphi, n, A_c, A_s, 0.02);
  // the nominal figure: the weight over the loaded shoes' footprint
  // at the track's full width b = 0.379 m (pitch 0.154 m)
  const double p_nominal = p.weight / (loaded * 0.154 * 0.379);
  const double z_nominal = std::pow(p_nominal / kphi, 1 / n);
  std::printf("weight %.1f N, soil on the shoes %.1f N (%+.3f %%), on other bodies %.1f N; vertical momentum rate "
              "%.1f N (support - rate: %+.3f %% of the weight); heave %.4f m, creep %.4f m over 0.5 s\n",
              p.weight, p.on_shoes, 100 * (p.on_shoes / p.weight - 1), p.on_others, p.momentum_rate,
              100 * ((p.on_shoes - p.momentum_rate) / p.weight - 1), p.heave, p.creep);
  std::printf("%d shoes loaded; sinkage mean %.4f m, deepest %.4f m; Bekker: %.4f m for W/N on a shoe's pads, "
              "%.4f m at the nominal %.0f Pa over the full width\n",
              loaded, mean_depth, deepest, z_shoe, z_nominal, p_nominal);
  EXPECT_NEAR(p.on_shoes - p.momentum_rate, p.weight, 0.005 * p.weight);
  EXPECT_LT(std::abs(p.momentum_rate), 0.03 * p.weight);
  // only the shoes' pads touch the soil (the road wheels, 6 cm above the
  // pads' bottom, would reach it between the shoes at this sinkage)
  EXPECT_EQ(p.on_others, 0);
  EXPECT_GT(mean_depth, 0.7 * z_shoe);
  EXPECT_LT(mean_depth, 2.0 * z_shoe);

  // half throttle from rest: it drives forward out of its ruts
  const double x0 = r.a.system.body(r.a.chassis).p_W.x();
  const test::Drive d = test::drive(r, 2.5, 5.0, 0.5);
  if (HasFatalFailure()) return;
  const double travelled = r.a.system.body(r.a.chassis).p_W.x() - x0;
  std::printf("half throttle: %.3f m forward in 2.5 s, %.2f m/s at the end; %.1f s wall for %.1f s\n", travelled,
              d.speed.back(), r.wall, r.a.system.time());
  EXPECT_GT(travelled, 0.2);
  EXPECT_GT(d.speed.back(), 0.1);
  std::error_code ec;
  fs::remove_all(files, ec);
}

}  // namespace
}  // namespace motive
