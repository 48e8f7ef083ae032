// Following Input File references: data root vs referring folder, JSON and
// YAML referring to each other, missing files and cycles naming the chain.
#include "motive/registry/config_tree.h"

#include "registry_test_util.h"

#include <gtest/gtest.h>

namespace motive {
namespace {

using test::TempDir;

TEST(ConfigTree, FollowsEveryReferenceSpelling) {
  TempDir dir;
  dir.write("car/vehicle/Car.json", R"({
    "Name": "car", "Type": "Vehicle", "Template": "WheeledVehicle",
    "Chassis": { "Input File": "car/chassis/Chassis.json" },
    "Axles": [ { "Suspension Input File": "car/suspension/Front.yaml",
                 "Left Brake Input File": "Brake.json",
                 "Right Brake Input File": "Brake.json" } ],
    "Driveline": { "Input_File": "car/driveline/Driveline.json" }
  })");
  dir.write("car/vehicle/Brake.json", R"({"Name": "brake", "Type": "Brake", "Template": "BrakeSimple"})");
  dir.write("car/chassis/Chassis.json", R"({"Name": "body", "Type": "Chassis", "Template": "RigidChassis"})");
  dir.write("car/suspension/Front.yaml", "Name: front\nType: Suspension\nTemplate: DoubleWishbone\n");
  dir.write("car/driveline/Driveline.json", R"({"Type": "Driveline", "Template": "ShaftsDriveline2WD"})");
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load("car/vehicle/Car.json", DataPath::standard({dir.path()}, false), d);
  EXPECT_TRUE(d.empty()) << d.to_string();
  ASSERT_EQ(tree.nodes().size(), 6u);
  EXPECT_EQ(tree.files().size(), 5u);  // Brake.json read once, used twice
  EXPECT_EQ(tree.nodes()[0].label(), "Vehicle WheeledVehicle");
  EXPECT_EQ(tree.nodes()[1].label(), "Chassis RigidChassis");
  EXPECT_EQ(tree.nodes()[1].file->display, "car/chassis/Chassis.json");
  EXPECT_EQ(tree.nodes()[2].label(), "Suspension DoubleWishbone");
  EXPECT_EQ(tree.nodes()[3].label(), "Brake BrakeSimple");
  EXPECT_TRUE(tree.nodes()[3].first_use);
  EXPECT_FALSE(tree.nodes()[4].first_use);
  EXPECT_EQ(tree.nodes()[5].label(), "Driveline ShaftsDriveline2WD");
  ASSERT_TRUE(tree.nodes()[1].reference);
  EXPECT_EQ(tree.nodes()[1].reference->where.pointer(), "/Chassis");
}

TEST(ConfigTree, YamlRefersToJson) {
  TempDir dir;
  dir.write("v.yaml", "Type: Vehicle\nTemplate: WheeledVehicle\nChassis:\n  Input File: c.json\n");
  dir.write("c.json", R"({"Type": "Chassis", "Template": "RigidChassis", "Name": "c"})");
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load((dir.path() / "v.yaml").string(), DataPath::standard({}, false), d);
  EXPECT_TRUE(d.empty()) << d.to_string();
  ASSERT_EQ(tree.nodes().size(), 2u);
  EXPECT_EQ(tree.nodes()[1].name, "c");
}

TEST(ConfigTree, DataPathEnvironmentIsSearched) {
  TempDir a, b;
  b.write("shared/c.json", R"({"Type": "Chassis", "Template": "RigidChassis"})");
  a.write("v.json", R"({"Type": "Vehicle", "Template": "WheeledVehicle", "Chassis": {"Input File": "shared/c.json"}})");
  test::ScopedEnv env("MOTIVE_DATA_PATH", "/nonexistent:" + b.path().string());
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load((a.path() / "v.json").string(), DataPath::standard({}), d);
  EXPECT_TRUE(d.empty()) << d.to_string();
  EXPECT_EQ(tree.nodes().size(), 2u);
}

TEST(ConfigTree, DataRootComesBeforeTheReferringFolder) {
  TempDir root, other;
  root.write("w.json", R"({"Type": "Wheel", "Template": "Wheel", "Name": "from the data root"})");
  other.write("w.json", R"({"Type": "Wheel", "Template": "Wheel", "Name": "next to the referrer"})");
  other.write("v.json", R"({"Type": "Vehicle", "Template": "WheeledVehicle", "Left Wheel Input File": "w.json"})");
  Diagnostics d;
  const ConfigTree a = ConfigTree::load((other.path() / "v.json").string(), DataPath::standard({root.path()}, false), d);
  ASSERT_EQ(a.nodes().size(), 2u) << d.to_string();
  EXPECT_EQ(a.nodes()[1].name, "from the data root");
  const ConfigTree b = ConfigTree::load((other.path() / "v.json").string(), DataPath::standard({}, false), d);
  ASSERT_EQ(b.nodes().size(), 2u) << d.to_string();
  EXPECT_EQ(b.nodes()[1].name, "next to the referrer");
}

TEST(ConfigTree, MissingFileNamesTheChain) {
  TempDir dir;
  dir.write("top.json", R"({"Type": "Vehicle", "Template": "WheeledVehicle",
  "Chassis": {"Input File": "mid.json"}})");
  dir.write("mid.json", R"({"Type": "Chassis", "Template": "RigidChassis",
  "Rear": {"Input File": "gone/missing.json"}})");
  Diagnostics d;
  ConfigTree::load("top.json", DataPath::standard({dir.path()}, false), d);
  ASSERT_EQ(d.num_errors(), 1) << d.to_string();
  const std::string m = d.items()[0].to_string();
  EXPECT_EQ(m.rfind("mid.json:2:26 /Rear/Input File: cannot find \"gone/missing.json\" (searched ", 0), 0u) << m;
  EXPECT_NE(m.find("referred to by top.json -> mid.json"), std::string::npos) << m;
}

TEST(ConfigTree, MissingTopFile) {
  Diagnostics d;
  ConfigTree::load("no/such/file.json", DataPath::standard({}, false), d);
  ASSERT_EQ(d.num_errors(), 1);
  EXPECT_TRUE(d.contains("no/such/file.json: cannot find the file (searched ")) << d.to_string();
}

TEST(ConfigTree, CycleNamesTheChain) {
  TempDir dir;
  dir.write("a.json", R"({"Type": "Vehicle", "Template": "WheeledVehicle", "Chassis": {"Input File": "b.json"}})");
  dir.write("b.json", R"({"Type": "Chassis", "Template": "RigidChassis",
    "Loop": {"Input File": "a.json"}})");
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load("a.json", DataPath::standard({dir.path()}, false), d);
  ASSERT_EQ(d.num_errors(), 1) << d.to_string();
  EXPECT_EQ(d.items()[0].to_string(),
            "b.json:2:28 /Loop/Input File: cyclic Input File reference: a.json -> b.json -> a.json");
  EXPECT_EQ(tree.nodes().size(), 2u);
}

TEST(ConfigTree, SyntaxErrorInAReferredFile) {
  TempDir dir;
  dir.write("a.json", R"({"Type": "Vehicle", "Template": "WheeledVehicle", "Chassis": {"Input File": "b.json"}})");
  dir.write("b.json", "{\n  \"Type\": \"Chassis\",,\n}");
  Diagnostics d;
  ConfigTree::load("a.json", DataPath::standard({dir.path()}, false), d);
  ASSERT_EQ(d.num_errors(), 1) << d.to_string();
  EXPECT_TRUE(d.contains("b.json:2:21: JSON syntax error: expected a key in double quotes, got ','")) << d.to_string();
}

}  // namespace
}  // namespace motive
