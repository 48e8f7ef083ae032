// Motive's own HMMWV (configs/vehicles/hmmwv/*.yaml) against Chrono's
// (../shared/chrono-vehicle-data/hmmwv/*.json): the 4WD vehicle with four
// TMeasy tires, the shafts engine and the automatic transmission on flat
// rigid ground, each tree built through the registry into its own System.
// The YAML files carry the JSON files' numbers, so every body's mass, inertia
// and initial pose, every count, and the state after a short drive must come
// out identical (within 1e-12; bitwise in practice).
// Without the shared folder only Motive's tree is built and its counts checked.
#include "support/chrono_data.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
const fs::path kCorpus = motive_test::chrono_data_dir();

// the four files a scenario names, relative to their data folder
struct Files {
  std::string vehicle, tire, engine, transmission;
};
const Files kMotive = {"vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml", "vehicles/hmmwv/HMMWV_TMeasyTire.yaml",
                       "vehicles/hmmwv/HMMWV_EngineShafts.yaml",
                       "vehicles/hmmwv/HMMWV_AutomaticTransmissionShafts.yaml"};
const Files kChrono = {"hmmwv/vehicle/HMMWV_Vehicle_4WD.json", "hmmwv/tire/HMMWV_TMeasyTire.json",
                       "hmmwv/powertrain/HMMWV_EngineShafts.json",
                       "hmmwv/powertrain/HMMWV_AutomaticTransmissionShafts.json"};

const PluginRegistry& registry() {
  static PluginRegistry* r = [] {
    auto* p = new PluginRegistry({MOTIVE_TEST_PLUGIN_DIR});
    Diagnostics d;
    p->discover(d);
    EXPECT_FALSE(d.has_errors()) << d.to_string();
    return p;
  }();
  return *r;
}

// the terrain the comparison drives on: both flat at z = 0 with friction 0.9
// and restitution 0.01 around the start point (only their extents differ)
const char* kMotiveTerrain = "terrain/flat_300x20.yaml";
const char* kChronoTerrain = "terrain/RigidPlane.json";

// One HMMWV built from one data folder: the trees stay alive as long as the
// subsystems made from them.
struct Hmmwv {
  DataPath data;
  std::vector<std::unique_ptr<ConfigTree>> trees;
  SubsystemPtr vehicle, engine, transmission, terrain;
  std::vector<SubsystemPtr> tires;
  System system;

  // Only `root` is searched (configs/ is set to it too), so neither tree can
  // borrow a file from the other.
  explicit Hmmwv(const fs::path& root) : data(DataPath::standard({root}, false)) { data.set_configs_dir(root); }

  SubsystemPtr load(const std::string& file) {
    Diagnostics d;
    trees.push_back(std::make_unique<ConfigTree>(ConfigTree::load(file, data, d)));
    EXPECT_FALSE(d.has_errors()) << d.to_string();
    if (trees.back()->nodes().empty()) return nullptr;
    SubsystemPtr s = registry().instantiate(trees.back()->nodes().at(0), {}, data, d, trees.back().get());
    EXPECT_TRUE(s) << d.to_string();
    EXPECT_TRUE(d.empty()) << file << ": " << d.to_string();  // no warnings (unknown keys) either
    return s;
  }

  // The vehicle at a scenario's start pose, tires on the four spindles (front
  // axle first, left then right), engine and transmission on the chassis
  // driving the driveline.
  void build(const Files& f, const char* terrain_file) {
    terrain = load(terrain_file);
    ASSERT_TRUE(terrain);
    ASSERT_TRUE(terrain->initialize(BuildContext(system)).ok);
    vehicle = load(f.vehicle);
    engine = load(f.engine);
    transmission = load(f.transmission);
    for (int k = 0; k < 4; ++k) tires.push_back(load(f.tire));
    ASSERT_TRUE(vehicle && engine && transmission);
    for (const SubsystemPtr& t : tires) ASSERT_TRUE(t);

    BuildContext ctx(system);
    ctx.X_VR.translation() = Vec3(-120, 0, 0.7);
    const Status built = vehicle->initialize(ctx);
    ASSERT_TRUE(built.ok) << built.message;
    auto* car = dynamic_cast<VehicleSubsystem*>(vehicle.get());
    ASSERT_TRUE(car);

    std::vector<SuspensionSubsystem*> suspensions;
    DrivelineSubsystem* driveline = nullptr;
    for (int i = 0; i < car->num_children(); ++i) {
      const std::string category = car->child(i)->category();
      if (category == "Suspension") suspensions.push_back(static_cast<SuspensionSubsystem*>(car->child(i)));
      if (category == "Driveline") driveline = static_cast<DrivelineSubsystem*>(car->child(i));
    }
    ASSERT_EQ(suspensions.size(), 2u);
    ASSERT_TRUE(driveline);

    for (int k = 0; k < 4; ++k) {
      tires[k]->rename(tires[k]->name() + " " + std::to_string(k));
      BuildContext tc(system);
      tc.attach_to = suspensions[k / 2]->spindle(k % 2 ? Side::Right : Side::Left);
      const Status st = tires[k]->initialize(tc);
      ASSERT_TRUE(st.ok) << st.message;
      tire(k)->set_terrain(static_cast<TerrainSubsystem*>(terrain.get()));
      tire(k)->set_step(1e-3);
    }

    BuildContext ec(system);
    ec.attach_to = ec.chassis = car->chassis_body();
    const Status es = engine->initialize(ec);
    ASSERT_TRUE(es.ok) << es.message;
    BuildContext xc = ec;
    xc.input_shaft = static_cast<EngineSubsystem*>(engine.get())->crankshaft();
    xc.output_shaft = driveline->driveshaft();
    const Status xs = transmission->initialize(xc);
    ASSERT_TRUE(xs.ok) << xs.message;
    system.finalize();
  }

  TireSubsystem* tire(int k) const { return static_cast<TireSubsystem*>(tires[k].get()); }

  // One vehicle step of the Synchronize/Advance sequence (docs/vehicle_assembly.md).
  void step(double h, const DriverInputs& in) {
    system.clear_external_loads();
    std::vector<Subsystem*> all = {vehicle.get(), engine.get(), transmission.get()};
    for (const SubsystemPtr& t : tires) all.push_back(t.get());
    for (Subsystem* s : all) ASSERT_TRUE(s->synchronize(system.time(), in).ok) << s->name();
    system.step(h);
    for (Subsystem* s : all) ASSERT_TRUE(s->advance(h).ok) << s->name();
  }
};

// Counts of `motive validate` on Chrono's HMMWV_Vehicle_4WD.json (19 bodies:
// the wheels ride on the spindles; 11 shafts), plus the ground, the engine's 2
// shafts and the transmission's 2 (turbine and block: its pump and
// driveshaft are the engine's crankshaft and the driveline's driveshaft).
void expect_hmmwv_counts(const System& s) {
  EXPECT_EQ(s.num_bodies(), 1 + 19);
  EXPECT_EQ(s.num_shafts(), 11 + 2 + 2);
  EXPECT_LT(s.position_violation(), 1e-9);
  double mass = 0;
  for (int b = 1; b < s.num_bodies(); ++b) mass += s.body_mass(BodyId{b});
  EXPECT_GT(mass, 2000);
  EXPECT_TRUE(std::isfinite(mass));
}

TEST(MotiveHmmwvConfigs, MotivesYamlTreeBuildsFromConfigsAlone) {
  Hmmwv motive(kConfigs);
  ASSERT_NO_FATAL_FAILURE(motive.build(kMotive, kMotiveTerrain));
  // every file read is one of Motive's, none from the shared corpus
  for (const auto& tree : motive.trees)
    for (const auto& file : tree->files()) {
      const std::string rel = fs::relative(file->path, kConfigs).generic_string();
      EXPECT_TRUE(rel.rfind("vehicles/hmmwv/", 0) == 0 || rel == kMotiveTerrain) << file->path;
      EXPECT_EQ(file->path.extension(), ".yaml") << file->path;
    }
  expect_hmmwv_counts(motive.system);
}

TEST(MotiveHmmwvConfigs, BuildsTheSameBodiesAsChronosJsonTree) {
  if (!fs::exists(kCorpus / kChrono.vehicle)) GTEST_SKIP() << "no Chrono corpus at " << kCorpus;
  Hmmwv motive(kConfigs), chrono(kCorpus);
  ASSERT_NO_FATAL_FAILURE(motive.build(kMotive, kMotiveTerrain));
  ASSERT_NO_FATAL_FAILURE(chrono.build(kChrono, kChronoTerrain));
  const System& a = motive.system;
  const System& b = chrono.system;
  expect_hmmwv_counts(b);
  ASSERT_EQ(a.num_bodies(), b.num_bodies());
  ASSERT_EQ(a.num_shafts(), b.num_shafts());
  EXPECT_EQ(a.num_constraints(), b.num_constraints());
  EXPECT_EQ(a.num_constraint_equations(), b.num_constraint_equations());
  EXPECT_EQ(a.num_force_elements(), b.num_force_elements());
  EXPECT_EQ(a.num_coordinates(), b.num_coordinates());

  // same numbers in, same doubles out: 1e-12 only guards against a reader
  // that rounds a decimal differently
  constexpr double kTol = 1e-12;
  int bitwise = 0, compared = 0;
  for (int i = 0; i < a.num_bodies(); ++i) {
    const BodyId id{i};
    SCOPED_TRACE("body " + std::to_string(i) + " '" + a.body_name(id) + "' / '" + b.body_name(id) + "'");
    EXPECT_EQ(a.body_name(id), b.body_name(id));
    EXPECT_NEAR(a.body_mass(id), b.body_mass(id), kTol);
    EXPECT_LE((a.body_inertia(id) - b.body_inertia(id)).cwiseAbs().maxCoeff(), kTol);
    EXPECT_LE((a.body(id).p_W - b.body(id).p_W).cwiseAbs().maxCoeff(), kTol);
    EXPECT_LE((a.body(id).q_WB.coeffs() - b.body(id).q_WB.coeffs()).cwiseAbs().maxCoeff(), kTol);
    ++compared;
    bitwise += a.body_mass(id) == b.body_mass(id) && a.body_inertia(id) == b.body_inertia(id) &&
               a.body(id).p_W == b.body(id).p_W && a.body(id).q_WB.coeffs() == b.body(id).q_WB.coeffs();
  }
  for (int i = 0; i < a.num_shafts(); ++i) {
    const ShaftId id{i};
    SCOPED_TRACE("shaft " + std::to_string(i) + " '" + a.shaft_name(id) + "'");
    EXPECT_EQ(a.shaft_name(id), b.shaft_name(id));
    EXPECT_EQ(a.shaft(id).angle, b.shaft(id).angle);
    EXPECT_EQ(a.shaft(id).speed, b.shaft(id).speed);
  }
  std::printf("Motive vs Chrono HMMWV: %d bodies compared, %d bitwise identical\n", compared, bitwise);

  // the tire's design figures (its mass is not on a body at assembly)
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(motive.tire(k)->unloaded_radius(), chrono.tire(k)->unloaded_radius());
    EXPECT_EQ(motive.tire(k)->width(), chrono.tire(k)->width());
    EXPECT_EQ(motive.tire(k)->mass(), chrono.tire(k)->mass());
    EXPECT_EQ(motive.tire(k)->inertia(), chrono.tire(k)->inertia());
  }

  // springs, shocks, brakes, steering, driveline, engine and transmission
  // maps and the tire's estimated coefficients only show in motion: drop,
  // steer and drive both for 2 s and the states must stay identical
  const DriverInputs in{0.2, 1.0, 0, 0};
  bool touched[4] = {false, false, false, false};
  for (int i = 0; i < 2000; ++i) {
    ASSERT_NO_FATAL_FAILURE(motive.step(1e-3, in));
    ASSERT_NO_FATAL_FAILURE(chrono.step(1e-3, in));
    for (int k = 0; k < 4; ++k) touched[k] = touched[k] || motive.tire(k)->report().in_contact;
  }
  double worst = 0;
  for (int i = 0; i < a.num_bodies(); ++i) {
    const BodyKinematics &x = a.body(BodyId{i}), &y = b.body(BodyId{i});
    worst = std::max({worst, (x.p_W - y.p_W).cwiseAbs().maxCoeff(), (x.v_W - y.v_W).cwiseAbs().maxCoeff(),
                      (x.w_B - y.w_B).cwiseAbs().maxCoeff()});
  }
  for (int i = 0; i < a.num_shafts(); ++i)
    worst = std::max(worst, std::abs(a.shaft(ShaftId{i}).speed - b.shaft(ShaftId{i}).speed));
  EXPECT_LE(worst, kTol) << "largest state difference after 2 s";
  std::printf("after 2 s: engine %.0f rpm, gear %d, chassis x %.4f m, largest difference %g\n",
              a.shaft(static_cast<EngineSubsystem*>(motive.engine.get())->crankshaft()).speed * 30 / std::numbers::pi,
              static_cast<TransmissionSubsystem*>(motive.transmission.get())->current_gear(),
              a.body(static_cast<VehicleSubsystem*>(motive.vehicle.get())->chassis_body()).p_W.x(), worst);
  EXPECT_GT(std::abs(a.shaft(static_cast<EngineSubsystem*>(motive.engine.get())->crankshaft()).speed), 10.0);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(touched[k]) << "tire " << k << " never reached the ground";
}

}  // namespace
}  // namespace motive
