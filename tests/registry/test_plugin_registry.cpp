// Discovery, handshake and instantiation of plugins: the real RigidChassis
// and the test plugins built wrong on purpose.
#include "motive/registry/plugin_registry.h"

#include "motive/plugin_api/fingerprint.h"

#include "registry_test_util.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace motive {
namespace {

using test::TempDir;

const std::string kPlugins = MOTIVE_TEST_PLUGIN_DIR;
const std::string kRefused = MOTIVE_TEST_REFUSED_DIR;
const std::string kDuplicate = MOTIVE_TEST_DUPLICATE_DIR;
const std::string kComposite = MOTIVE_TEST_COMPOSITE_DIR;
const std::string kNonsense = MOTIVE_TEST_NONSENSE_DIR;

constexpr const char* kHmmwvChassis = R"({
  "Name":     "HMMWV chassis",
  "Type":     "Chassis",
  "Template": "RigidChassis",
  "Components": [ {
     "Centroidal Frame": { "Location": [0.056, 0, 0.213], "Orientation": [1, 0, 0, 0] },
     "Mass": 2086.52,
     "Moments of Inertia":  [1078.52, 2955.66, 3570.20],
     "Products of Inertia": [0, 0, 0],
     "Void": false
  } ],
  "Driver Position": { "Location": [0.87, 0.7, 1.05], "Orientation": [1, 0, 0, 0] },
  "Rear Connector Location": [ -2.5, 0, -0.25 ],
  "Visualization": { "Mesh": "vehicle/hmmwv/hmmwv_chassis.obj" }
})";

// Loads one file as a tree and returns its single node.
struct OneNode {
  TempDir dir;
  Diagnostics diagnostics;
  DataPath data;
  ConfigTree tree;
  explicit OneNode(const std::string& text, const std::string& name = "chassis.json")
      : data(DataPath::standard({dir.path()}, false)) {
    dir.write(name, text);
    tree = ConfigTree::load(name, data, diagnostics);
  }
  const ConfigNode& node() const { return tree.nodes().at(0); }
};

TEST(PluginRegistry, DiscoversRigidChassis) {
  PluginRegistry registry({kPlugins});
  Diagnostics d;
  registry.discover(d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  const TemplateInfo* t = registry.find("Chassis", "RigidChassis");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->plugin, "motive_rigid_chassis 0.1.0");
  EXPECT_NE(t->library.find("libmotive_rigid_chassis.so"), std::string::npos);
  ASSERT_GE(t->params.size(), 2u);
  EXPECT_STREQ(t->params[0].key, "Components");
  bool listed = false;
  for (const PluginInfo& p : registry.plugins())
    for (const std::string& name : p.templates) listed |= name == "Chassis RigidChassis";
  EXPECT_TRUE(listed);
  EXPECT_EQ(registry.find_by_name("RigidChassis").size(), 1u);
}

TEST(PluginRegistry, InstantiatesRigidChassisAndBuildsOneBody) {
  PluginRegistry registry({kPlugins});
  Diagnostics d;
  registry.discover(d);
  OneNode one(kHmmwvChassis);
  ASSERT_TRUE(one.diagnostics.empty()) << one.diagnostics.to_string();
  SubsystemPtr s = registry.instantiate(one.node(), {}, one.data, d);
  ASSERT_TRUE(s) << d.to_string();
  EXPECT_EQ(d.num_warnings(), 0) << d.to_string();
  EXPECT_STREQ(s->category(), "Chassis");
  EXPECT_EQ(s->name(), "HMMWV chassis");
  auto& chassis = static_cast<ChassisSubsystem&>(*s);
  EXPECT_DOUBLE_EQ(chassis.mass(), 2086.52);
  EXPECT_TRUE(chassis.com_R().isApprox(Vec3(0.056, 0, 0.213)));
  EXPECT_TRUE(chassis.driver_position_R().translation().isApprox(Vec3(0.87, 0.7, 1.05)));

  System system;
  BuildContext ctx{system};
  ctx.X_VR.translation() = Vec3(1, 2, 0.5);
  const Status st = s->initialize(ctx);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_EQ(s->built().bodies, 1);
  EXPECT_EQ(system.num_bodies(), 2);  // ground + chassis
  const BodyId b = chassis.body();
  EXPECT_DOUBLE_EQ(system.body_mass(b), 2086.52);
  EXPECT_TRUE(system.body(b).p_W.isApprox(Vec3(1.056, 2, 0.713)));
  EXPECT_TRUE(system.body_inertia(b).isApprox(Vec3(1078.52, 2955.66, 3570.20).asDiagonal().toDenseMatrix()));
  EXPECT_EQ(system.body_name(b), "HMMWV chassis");
}

TEST(PluginRegistry, RigidChassisIsPlacedByVehicleAndReferenceFrames) {
  PluginRegistry registry({kPlugins});
  Diagnostics d;
  registry.discover(d);
  OneNode one(kHmmwvChassis);
  SubsystemPtr s = registry.instantiate(one.node(), {}, one.data, d);
  ASSERT_TRUE(s) << d.to_string();
  System system;
  BuildContext ctx{system};
  // vehicle turned 90 degrees about z and lifted; chassis frame 1 m ahead in V
  ctx.X_WV = Eigen::Translation3d(0, 0, 0.5) * Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ());
  ctx.X_VR = Eigen::Translation3d(1, 0, 0) * Eigen::Isometry3d::Identity();
  ASSERT_TRUE(s->initialize(ctx).ok);
  const BodyKinematics& b = system.body(static_cast<ChassisSubsystem&>(*s).body());
  // X_WB = X_WV X_VR (com): the centre (1.056, 0, 0.213) in V lands at (0, 1.056, 0.713) in W
  EXPECT_TRUE(b.p_W.isApprox(Vec3(0, 1.056, 0.713), 1e-12)) << b.p_W.transpose();
  EXPECT_TRUE(b.R_WB.isApprox(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix(), 1e-12));
}

TEST(PluginRegistry, RigidChassisCombinesComponentsAndVoids) {
  PluginRegistry registry({kPlugins});
  Diagnostics d;
  registry.discover(d);
  // two 100 kg blocks 2 m apart along x (the second turned 90 degrees about
  // z) and a 50 kg void at the first: 150 kg with its centre at x = 4/3
  OneNode one(R"({"Type": "Chassis", "Template": "RigidChassis",
    "Components": [
      {"Centroidal Frame": {"Location": [0, 0, 0]}, "Mass": 100, "Moments of Inertia": [1, 1, 1]},
      {"Centroidal Frame": {"Location": [2, 0, 0], "Orientation": [0.70710678, 0, 0, 0.70710678]},
       "Mass": 100, "Moments of Inertia": [1, 2, 3]},
      {"Centroidal Frame": {"Location": [0, 0, 0]}, "Mass": 50, "Moments of Inertia": [0.5, 0.5, 0.5], "Void": true}
    ],
    "Driver Position": {"Location": [0, 0, 0]}})");
  SubsystemPtr s = registry.instantiate(one.node(), {}, one.data, d);
  ASSERT_TRUE(s) << d.to_string();
  auto& chassis = static_cast<ChassisSubsystem&>(*s);
  EXPECT_DOUBLE_EQ(chassis.mass(), 150);
  const double xc = 200.0 / 150.0;
  EXPECT_NEAR(chassis.com_R().x(), xc, 1e-12);
  System system;
  ASSERT_TRUE(s->initialize(BuildContext{system}).ok);
  const Mat3 J = system.body_inertia(chassis.body());
  // about x: 1 + 2 (the rotated block's y moment) - 0.5
  EXPECT_NEAR(J(0, 0), 2.5, 1e-6);
  // about y: the rotated block's x moment (1), plus the parallel-axis terms
  const double transfer = 100 * xc * xc + 100 * (2 - xc) * (2 - xc) - 50 * xc * xc;
  EXPECT_NEAR(J(1, 1), 1 + 1 - 0.5 + transfer, 1e-6);
  // about z: its z moment (3)
  EXPECT_NEAR(J(2, 2), 1 + 3 - 0.5 + transfer, 1e-6);
  EXPECT_NEAR(J(0, 1), 0, 1e-9);
}

TEST(PluginRegistry, InstantiatesRigidChassisRear) {
  PluginRegistry registry({kPlugins});
  Diagnostics d;
  registry.discover(d);
  OneNode one(R"({"Name": "MTV rear chassis", "Type": "ChassisRear", "Template": "RigidChassisRear",
    "Components": [ {"Centroidal Frame": {"Location": [-3.4919, 0, 0.8404], "Orientation": [1, 0, 0, 0]},
                     "Mass": 3338.33, "Moments of Inertia": [2861, 2861, 3630], "Products of Inertia": [0, -106, 0]} ],
    "Front Connector Location": [-1.85, 0, 0.45],
    "Rear Connector Location": [-3.85, 0, 0.45]})");
  SubsystemPtr s = registry.instantiate(one.node(), {}, one.data, d);
  ASSERT_TRUE(s) << d.to_string();
  EXPECT_STREQ(s->category(), "ChassisRear");
  auto& rear = static_cast<ChassisRearSubsystem&>(*s);
  EXPECT_TRUE(rear.front_connector_R().isApprox(Vec3(-1.85, 0, 0.45)));
  System system;
  ASSERT_TRUE(s->initialize(BuildContext{system}).ok);
  EXPECT_NEAR(system.body_inertia(rear.body())(0, 2), -106, 1e-9);  // Ixz as given
  EXPECT_EQ(s->built().bodies, 1);
}

TEST(PluginRegistry, ValidatesParametersBeforeCreating) {
  PluginRegistry registry({kPlugins});
  Diagnostics d;
  registry.discover(d);
  OneNode one(R"({"Type": "Chassis", "Template": "RigidChassis",
  "Components": [ {"Centroidal Frame": {"Location": [0, 0]}, "Mass": -5.8,
                   "Moments of Inertia": [1, 1, 1], "Viod": true} ]
})");
  EXPECT_FALSE(registry.instantiate(one.node(), {}, one.data, d));
  EXPECT_EQ(d.num_errors(), 3) << d.to_string();
  EXPECT_TRUE(d.contains("chassis.json:1:1: missing required key \"Driver Position\" (an object: the driver's eye frame, in the chassis reference frame) [Chassis RigidChassis]")) << d.to_string();
  EXPECT_TRUE(d.contains("chassis.json:2:53 /Components/0/Centroidal Frame/Location: expected a vector3 [x, y, z] in m, got [0, 0] [Chassis RigidChassis]")) << d.to_string();
  EXPECT_TRUE(d.contains("chassis.json:2:70 /Components/0/Mass: expected a number > 0 kg, got -5.8 [Chassis RigidChassis]")) << d.to_string();
  EXPECT_TRUE(d.contains("warning: chassis.json:3:61 /Components/0/Viod: unknown key \"Viod\" (did you mean \"Void\"?); ignored")) << d.to_string();
}

TEST(PluginRegistry, ZeroTotalMassIsReportedByTheFactoryNotThrown) {
  PluginRegistry registry({kPlugins});
  Diagnostics d;
  registry.discover(d);
  OneNode one(R"({"Type": "Chassis", "Template": "RigidChassis",
    "Components": [
      {"Centroidal Frame": {"Location": [0, 0, 0]}, "Mass": 10, "Moments of Inertia": [1, 1, 1]},
      {"Centroidal Frame": {"Location": [0, 0, 0]}, "Mass": 10, "Moments of Inertia": [1, 1, 1], "Void": true}],
    "Driver Position": {"Location": [0, 0, 0]}})");
  EXPECT_FALSE(registry.instantiate(one.node(), {}, one.data, d));
  EXPECT_TRUE(d.contains("chassis.json:2:19 /Components: the components' total mass is 0 kg; expected > 0 (void components are subtracted) [Chassis RigidChassis]")) << d.to_string();
}

TEST(PluginRegistry, RefusesWrongApiVersion) {
  PluginRegistry registry({kRefused});
  Diagnostics d;
  registry.discover(d);
  EXPECT_TRUE(d.contains(std::string("libwrong_api_plugin.so: refused: built against plugin API version 999, this Motive needs version ") + std::to_string(MOTIVE_PLUGIN_API_VERSION) + "; rebuild the plugin against this Motive")) << d.to_string();
  EXPECT_TRUE(registry.plugins().empty());
}

TEST(PluginRegistry, RefusesWrongBuildFingerprint) {
  PluginRegistry registry({kRefused});
  Diagnostics d;
  registry.discover(d);
  EXPECT_TRUE(d.contains("libwrong_fingerprint_plugin.so: refused: build fingerprint mismatch: the plugin was built with \"gcc 4.8; libstdc++ 4 cxx11-abi=0; eigen 3.2.0 max-align=32 static-align=32 align vec; plugin_api 1\", this Motive needs \"" + std::string(kBuildFingerprintText) + "\"")) << d.to_string();
}

TEST(PluginRegistry, SkipsNonPluginLibraryWithAWarning) {
  PluginRegistry registry({kRefused});
  Diagnostics d;
  registry.discover(d);
  EXPECT_TRUE(d.contains("warning: " + kRefused + "/libnot_a_plugin.so: not a Motive plugin (no motive_plugin_entry symbol); skipped")) << d.to_string();
  EXPECT_EQ(d.num_warnings(), 1);
  EXPECT_EQ(d.num_errors(), 2);  // the wrong API and the wrong fingerprint
}

// A copy of a real plugin, changed by `damage`, alone in a folder.
std::filesystem::path damaged_plugin(const TempDir& dir, void (*damage)(std::string& bytes)) {
  std::ifstream in(kPlugins + "/libmotive_rigid_chassis.so", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  damage(bytes);
  const std::filesystem::path p = dir.path() / "libdamaged.so";
  std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

TEST(PluginRegistry, RefusesATruncatedLibraryNamingIt) {
  TempDir dir;
  const auto file = damaged_plugin(dir, [](std::string& b) { b.resize(4096); });
  PluginRegistry registry({dir.path()});
  Diagnostics d;
  registry.discover(d);
  EXPECT_TRUE(d.contains(file.generic_string() + ": refused: cannot be loaded (")) << d.to_string();
  EXPECT_EQ(d.num_errors(), 1);
  EXPECT_TRUE(registry.plugins().empty());
}

TEST(PluginRegistry, RefusesAnotherArchitecturesLibraryNamingIt) {
  TempDir dir;
  // ELF e_machine (bytes 18-19, little endian): 183, AArch64
  const auto file = damaged_plugin(dir, [](std::string& b) { b[18] = static_cast<char>(183), b[19] = 0; });
  PluginRegistry registry({dir.path()});
  Diagnostics d;
  registry.discover(d);
  EXPECT_TRUE(d.contains(file.generic_string() + ": refused: cannot be loaded (")) << d.to_string();
  EXPECT_EQ(d.num_errors(), 1);
}

TEST(PluginRegistry, RefusesAManifestThatListsNonsense) {
  PluginRegistry registry({kNonsense});
  Diagnostics d;
  registry.discover(d);
  EXPECT_TRUE(d.contains(kNonsense + "/libnonsense_manifest_plugin.so: refused: its manifest lists 100000 templates (at most 4096)")) << d.to_string();
  EXPECT_TRUE(registry.plugins().empty());
}

TEST(PluginRegistry, RefusesDuplicateTemplateNamingBothFiles) {
  PluginRegistry registry({kPlugins, kDuplicate});
  Diagnostics d;
  registry.discover(d);
  EXPECT_TRUE(d.contains("duplicate template Chassis RigidChassis: provided by both " + kPlugins +
                         "/libmotive_rigid_chassis.so and " + kDuplicate +
                         "/libduplicate_chassis_plugin.so; neither is used")) << d.to_string();
  EXPECT_FALSE(registry.find("Chassis", "RigidChassis"));
  OneNode one(kHmmwvChassis);
  Diagnostics v;
  EXPECT_FALSE(registry.instantiate(one.node(), {}, one.data, v));
  EXPECT_TRUE(v.contains("template Chassis RigidChassis is provided by more than one library")) << v.to_string();
}

TEST(PluginRegistry, UnknownTemplateListsClosestNamesAndFolders) {
  PluginRegistry registry({kPlugins, "/no/such/folder"});
  Diagnostics d;
  registry.discover(d);
  OneNode one(R"({"Type": "Chassis", "Template": "RigidChasis"})");
  Diagnostics v;
  EXPECT_FALSE(registry.instantiate(one.node(), {}, one.data, v));
  ASSERT_EQ(v.num_errors(), 1);
  EXPECT_EQ(v.items()[0].to_string(), "chassis.json:1:33 /Template: no plugin provides Chassis RigidChasis; closest: Chassis "
                                      "RigidChassis; folders searched: " + kPlugins + ", /no/such/folder");
}

TEST(PluginRegistry, ExceptionInAFactoryIsReportedNotPropagated) {
  PluginRegistry registry({kDuplicate});
  Diagnostics d;
  registry.discover(d);
  OneNode one(R"({"Type": "Brake", "Template": "ThrowingBrake"})");
  SubsystemPtr s;
  EXPECT_NO_THROW(s = registry.instantiate(one.node(), {}, one.data, d));
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.contains("chassis.json:1:1: cannot create: ThrowingBrake always throws [Brake ThrowingBrake]")) << d.to_string();
}

TEST(PluginRegistry, LibraryStaysLoadedWhileAnInstanceLives) {
  SubsystemPtr s;
  {
    PluginRegistry registry({kPlugins});
    Diagnostics d;
    registry.discover(d);
    OneNode one(kHmmwvChassis);
    s = registry.instantiate(one.node(), {}, one.data, d);
    ASSERT_TRUE(s) << d.to_string();
  }
  // the registry and the config are gone; the plugin's code must still be there
  EXPECT_DOUBLE_EQ(static_cast<ChassisSubsystem&>(*s).mass(), 2086.52);
  System system;
  EXPECT_TRUE(s->initialize(BuildContext{system}).ok);
  s.reset();
}

TEST(PluginRegistry, DefaultFoldersIncludeBuildTreeAndEnvironment) {
  test::ScopedEnv env("MOTIVE_PLUGIN_PATH", "/opt/a:/opt/b");
  const auto folders = PluginRegistry::default_folders();
  ASSERT_EQ(folders.size(), 3u);
  EXPECT_EQ(folders[0], kPlugins);
  EXPECT_EQ(folders[1], "/opt/a");
  EXPECT_EQ(folders[2], "/opt/b");
}

// A composite template creates the subsystems its file refers to through
// the factory the registry hands it, and a child's config error is reported
// with the child's file and pointer.
TEST(PluginRegistry, CompositeTemplateCreatesItsChildrenThroughTheFactory) {
  PluginRegistry registry({kPlugins, kComposite});
  Diagnostics d;
  registry.discover(d);
  ASSERT_TRUE(registry.find("Vehicle", "TestAssembly")) << d.to_string();
  TempDir dir;
  dir.write("vehicle.json", R"({"Name": "car", "Type": "Vehicle", "Template": "TestAssembly",
    "Chassis": {"Input File": "parts/chassis.json"}})");
  dir.write("parts/chassis.json", kHmmwvChassis);
  const DataPath data = DataPath::standard({dir.path()}, false);
  Diagnostics load;
  const ConfigTree tree = ConfigTree::load("vehicle.json", data, load);
  ASSERT_FALSE(load.has_errors()) << load.to_string();
  Diagnostics v;
  SubsystemPtr vehicle = registry.instantiate(tree.nodes().at(0), {}, data, v, &tree);
  ASSERT_TRUE(vehicle) << v.to_string();
  System system;
  ASSERT_TRUE(vehicle->initialize(BuildContext{system}).ok);
  auto* composite = dynamic_cast<VehicleSubsystem*>(vehicle.get());
  ASSERT_TRUE(composite);
  EXPECT_EQ(composite->num_children(), 1);
  EXPECT_EQ(system.body_name(composite->chassis_body()), "HMMWV chassis");
  EXPECT_NEAR(system.body_mass(composite->chassis_body()), 2086.52, 1e-9);

  // a bad child: its own file and pointer are named, and the vehicle fails cleanly
  std::string bad = kHmmwvChassis;
  bad.replace(bad.find("2086.52"), 7, "-5.8");
  dir.write("parts/chassis.json", bad);
  Diagnostics load2;
  const ConfigTree tree2 = ConfigTree::load("vehicle.json", data, load2);
  Diagnostics v2;
  EXPECT_FALSE(registry.instantiate(tree2.nodes().at(0), {}, data, v2, &tree2));
  EXPECT_TRUE(v2.contains("parts/chassis.json:")) << v2.to_string();
  EXPECT_TRUE(v2.contains("/Components/0/Mass: expected a number > 0 kg, got -5.8")) << v2.to_string();

  // without a tree there is no factory, and the template says so
  Diagnostics v3;
  EXPECT_FALSE(registry.instantiate(tree.nodes().at(0), {}, data, v3));
  EXPECT_TRUE(v3.contains("needs a subsystem factory")) << v3.to_string();
}

}  // namespace
}  // namespace motive
