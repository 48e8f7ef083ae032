// The HMMWV from Chrono's files (4WD vehicle, TMeasy tires) parked on
// Chrono's flat rigid plane, stepped by the Synchronize/Advance sequence of
// docs/vehicle_assembly.md: after settling, the tires' normal loads balance
// the weight (0.5 %), left equals right, and their moment about the lateral
// axis balances the weight's (2 %): statics, independent of the models.
#include "support/chrono_data.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kCorpus = motive_test::chrono_data_dir();

struct Loaded {
  ConfigTree tree;
  SubsystemPtr subsystem;
};

TEST(HmmwvStatic, ParkedOnFlatGroundTheTireLoadsBalanceTheWeight) {
  if (!fs::exists(kCorpus / "hmmwv/vehicle/HMMWV_Vehicle_4WD.json")) GTEST_SKIP() << "no Chrono corpus";
  PluginRegistry registry({MOTIVE_TEST_PLUGIN_DIR});
  Diagnostics d;
  registry.discover(d);
  const DataPath data = DataPath::standard({kCorpus}, false);
  auto load_file = [&](const std::string& file) {
    Loaded l;
    Diagnostics ld;
    l.tree = ConfigTree::load(file, data, ld);
    EXPECT_FALSE(ld.has_errors()) << ld.to_string();
    l.subsystem = registry.instantiate(l.tree.nodes().at(0), {}, data, ld, &l.tree);
    EXPECT_TRUE(l.subsystem) << ld.to_string();
    return l;
  };
  Loaded vehicle = load_file("hmmwv/vehicle/HMMWV_Vehicle_4WD.json");
  Loaded terrain = load_file("terrain/RigidPlane.json");
  std::vector<Loaded> tires;
  for (int i = 0; i < 4; ++i) tires.push_back(load_file("hmmwv/tire/HMMWV_TMeasyTire.json"));
  ASSERT_TRUE(vehicle.subsystem && terrain.subsystem);

  System system;
  IntegratorSettings settings;
  settings.rho_infinity = 0.7;
  system.set_integrator(settings);
  BuildContext ctx(system);
  ctx.X_VR.translation() = Vec3(0, 0, 0.5);
  ASSERT_TRUE(terrain.subsystem->initialize(BuildContext(system)).ok);
  const Status built = vehicle.subsystem->initialize(ctx);
  ASSERT_TRUE(built.ok) << built.message;
  auto* car = dynamic_cast<VehicleSubsystem*>(vehicle.subsystem.get());
  ASSERT_TRUE(car);
  auto* ground = static_cast<TerrainSubsystem*>(terrain.subsystem.get());
  // the tires go on the four spindles, front axle first, left then right
  std::vector<SuspensionSubsystem*> suspensions;
  for (int i = 0; i < car->num_children(); ++i)
    if (std::string(car->child(i)->category()) == "Suspension")
      suspensions.push_back(static_cast<SuspensionSubsystem*>(car->child(i)));
  ASSERT_EQ(suspensions.size(), 2u);
  std::vector<TireSubsystem*> tire;
  for (int k = 0; k < 4; ++k) {
    auto* t = static_cast<TireSubsystem*>(tires[k].subsystem.get());
    t->rename(t->name() + " " + std::to_string(k));
    BuildContext tc(system);
    tc.attach_to = suspensions[k / 2]->spindle(k % 2 ? Side::Right : Side::Left);
    ASSERT_TRUE(t->initialize(tc).ok);
    t->set_terrain(ground);
    t->set_step(1e-3);
    tire.push_back(t);
  }
  system.finalize();

  DriverInputs parked;
  parked.braking = 1;
  const double h = 1e-3;
  for (int i = 0; i < 4000; ++i) {
    system.clear_external_loads();
    ASSERT_TRUE(vehicle.subsystem->synchronize(system.time(), parked).ok);
    for (TireSubsystem* t : tire) ASSERT_TRUE(t->synchronize(system.time(), parked).ok);
    system.step(h);
    ASSERT_TRUE(vehicle.subsystem->advance(h).ok);
    for (TireSubsystem* t : tire) ASSERT_TRUE(t->advance(h).ok);
  }
  EXPECT_LT(system.kinetic_energy(), 1e-3);

  // statics: total vertical load = weight; moments about the y axis through the origin
  const double g = -system.gravity().z();
  double mass = 0, mass_x = 0;
  for (int b = 1; b < system.num_bodies(); ++b) {
    mass += system.body_mass(BodyId{b});
    mass_x += system.body_mass(BodyId{b}) * system.body(BodyId{b}).p_W.x();
  }
  double load = 0, fz[4], x[4];
  for (int k = 0; k < 4; ++k) {
    const TireSubsystem::Report r = tire[k]->report();
    ASSERT_TRUE(r.in_contact) << "tire " << k;
    fz[k] = (r.R_WK * r.force_K).z();
    x[k] = r.point_W.x();
    load += fz[k];
  }
  EXPECT_NEAR(load, mass * g, 5e-3 * mass * g);
  EXPECT_NEAR(fz[0], fz[1], 1e-2 * fz[0]);
  EXPECT_NEAR(fz[2], fz[3], 1e-2 * fz[2]);
  // front share of the load from the lever rule on the whole vehicle's centre of mass
  const double x_front = 0.5 * (x[0] + x[1]), x_rear = 0.5 * (x[2] + x[3]);
  const double expected_front = (mass_x / mass - x_rear) / (x_front - x_rear);
  EXPECT_NEAR((fz[0] + fz[1]) / load, expected_front, 2e-2 * expected_front);
  std::printf("HMMWV parked: mass %.1f kg, tire loads %.0f %.0f %.0f %.0f N (sum %.1f, weight %.1f)\n", mass,
              fz[0], fz[1], fz[2], fz[3], load, mass * g);
}

}  // namespace
}  // namespace motive
