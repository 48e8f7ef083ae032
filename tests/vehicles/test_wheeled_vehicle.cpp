// The WheeledVehicle assembly through the registry: Chrono's HMMWV chassis
// and double-wishbone files as two axles, placed at their suspension
// locations (positions checked against the files' numbers), and the config
// errors an assembly must report.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <cstdio>
#include <fstream>

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kCorpus = motive_test::chrono_data_dir();

class WheeledVehicleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kCorpus / "hmmwv/chassis/HMMWV_Chassis.json")) GTEST_SKIP() << "no Chrono corpus at " << kCorpus;
    dir_ = fs::path(test_support::process_temp_dir()) / "wheeled_vehicle_test";
    fs::create_directories(dir_);
    registry_.discover(diagnostics_);
    ASSERT_TRUE(registry_.find("Vehicle", "WheeledVehicle")) << diagnostics_.to_string();
  }
  // Writes `text` as vehicle.json and instantiates it; null on failure (diagnostics in `v`).
  SubsystemPtr load(const std::string& text, Diagnostics& v) {
    std::ofstream(dir_ / "vehicle.json") << text;
    data_ = DataPath::standard({dir_, kCorpus}, false);
    Diagnostics d;
    tree_ = ConfigTree::load("vehicle.json", data_, d);
    EXPECT_FALSE(d.has_errors()) << d.to_string();
    return registry_.instantiate(tree_.nodes().at(0), {}, data_, v, &tree_);
  }

  fs::path dir_;
  PluginRegistry registry_{{MOTIVE_TEST_PLUGIN_DIR}};
  Diagnostics diagnostics_;
  DataPath data_ = DataPath::standard({}, false);
  ConfigTree tree_;
};

// The HMMWV's two axles: 17 bodies as Chrono's file name says
const char* kTwoAxles = R"({
  "Name": "HMMWV two axles", "Type": "Vehicle", "Template": "WheeledVehicle",
  "Chassis": { "Input File": "hmmwv/chassis/HMMWV_Chassis.json" },
  "Axles": [
    { "Suspension Input File": "hmmwv/suspension/HMMWV_DoubleWishboneFront.json",
      "Suspension Location": [ 1.688965, 0, 0 ] },
    { "Suspension Input File": "hmmwv/suspension/HMMWV_DoubleWishboneRear.json",
      "Suspension Location": [ -1.688965, 0, 0 ] } ],
  "Wheelbase": 3.378
})";

TEST_F(WheeledVehicleTest, AssemblesChassisAndAxlesAtTheirLocations) {
  Diagnostics v;
  SubsystemPtr vehicle = load(kTwoAxles, v);
  ASSERT_TRUE(vehicle) << v.to_string();
  System system;
  BuildContext ctx(system);
  ctx.X_VR.translation() = Vec3(10, 2, 0.5);  // the vehicle placed in the world
  const Status st = vehicle->initialize(ctx);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_EQ(system.num_bodies(), 1 + 17);  // ground + chassis + 2 x 2 x (spindle, upright, arms)
  auto* composite = dynamic_cast<VehicleSubsystem*>(vehicle.get());
  ASSERT_TRUE(composite);
  EXPECT_EQ(composite->num_children(), 3);
  // the chassis centre of mass from the file, (0.056, 0, 0.213), moved with the vehicle
  EXPECT_LT((system.body(composite->chassis_body()).p_W - Vec3(10.056, 2, 0.713)).norm(), 1e-9);
  // every spindle sits at its axle's location plus the "Spindle" "COM" of its
  // file, read here independently of the plugin
  auto spindle_com = [](const char* file) {
    std::ifstream f(kCorpus / file);
    const std::string text((std::istreambuf_iterator<char>(f)), {});
    const auto at = text.find("\"COM\"", text.find("\"Spindle\""));
    Vec3 p;
    std::sscanf(text.c_str() + text.find('[', at), "[ %lf , %lf , %lf", &p.x(), &p.y(), &p.z());
    return p;
  };
  const Vec3 front_com = spindle_com("hmmwv/suspension/HMMWV_DoubleWishboneFront.json");
  const Vec3 rear_com = spindle_com("hmmwv/suspension/HMMWV_DoubleWishboneRear.json");
  auto* front = static_cast<SuspensionSubsystem*>(composite->child(1));
  auto* rear = static_cast<SuspensionSubsystem*>(composite->child(2));
  const Vec3 fl = system.body(front->spindle(Side::Left)).p_W, fr = system.body(front->spindle(Side::Right)).p_W;
  const Vec3 rl = system.body(rear->spindle(Side::Left)).p_W;
  EXPECT_NEAR(fl.y() - 2, -(fr.y() - 2), 1e-9);  // mirrored about the vehicle's x-z plane
  EXPECT_GT(fl.y(), 2.5);                          // the left wheel is on +y (ISO 8855)
  EXPECT_LT((fl - (Vec3(10 + 1.688965, 2, 0.5) + front_com)).norm(), 1e-9);
  EXPECT_LT((rl - (Vec3(10 - 1.688965, 2, 0.5) + rear_com)).norm(), 1e-9);
  // the whole vehicle is consistent at assembly and steps under gravity
  system.finalize();
  EXPECT_LT(system.position_violation(), 1e-9);
  for (int i = 0; i < 10; ++i) system.step(1e-3);
  EXPECT_TRUE(system.body(composite->chassis_body()).p_W.allFinite());
}

TEST_F(WheeledVehicleTest, ReportsAssemblyErrorsWithFileAndPointer) {
  std::string bad = kTwoAxles;
  bad.replace(bad.find("\"Suspension Location\": [ 1.688965, 0, 0 ]"), 0, "\"Steering Index\": 0, ");
  Diagnostics v;
  EXPECT_FALSE(load(bad, v));
  EXPECT_TRUE(v.contains("vehicle.json")) << v.to_string();
  EXPECT_TRUE(v.contains("/Axles/0/Steering Index")) << v.to_string();
  EXPECT_TRUE(v.contains("steering index 0 is past the 0 steering subsystem(s)")) << v.to_string();

  std::string no_axle = kTwoAxles;
  no_axle.replace(no_axle.find("\"Wheelbase\""), 0,
                  "\"Driveline\": {\"Input File\": \"hmmwv/driveline/HMMWV_Driveline2WD.json\", \"Suspension Indexes\": [1, 2]},\n  ");
  Diagnostics v2;
  EXPECT_FALSE(load(no_axle, v2));
  // either the driveline template is missing, or axle 2 is
  EXPECT_TRUE(v2.contains("does not exist (the vehicle has 2 axle(s))") || v2.contains("no plugin provides Driveline"))
      << v2.to_string();

  std::string wrong_type = kTwoAxles;
  const std::string chassis_file = "hmmwv/chassis/HMMWV_Chassis.json";
  wrong_type.replace(wrong_type.find(chassis_file), chassis_file.size(), "hmmwv/suspension/HMMWV_DoubleWishboneRear.json");
  Diagnostics v3;
  EXPECT_FALSE(load(wrong_type, v3));
  EXPECT_TRUE(v3.contains("expected a Chassis file, got a Suspension")) << v3.to_string();
}

}  // namespace
}  // namespace motive
