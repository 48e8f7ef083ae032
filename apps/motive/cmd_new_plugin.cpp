// motive new-plugin: writes an out-of-tree plugin project built with
// find_package(Motive).
#include "cli.h"

#include "motive/registry/text.h"

#include <cctype>
#include <fstream>
#include <iostream>
#include <map>

namespace fs = std::filesystem;

namespace motive::cli {

const char* const kNewPluginHelp = R"(usage: motive new-plugin NAME --category CATEGORY --dir DIR

Writes a ready-to-build plugin project into DIR (created; must be empty):
  CMakeLists.txt          find_package(Motive) and motive_add_plugin(NAME ...)
  src/NAME.cpp            the template NAME of type CATEGORY, with its
                          parameter description and a stub of every method
  data/NAME.json          a config node using it
  test/NAME_test.cpp      loads the built plugin and validates data/NAME.json
Build it with
  cmake -S DIR -B DIR/build -DCMAKE_PREFIX_PATH=<Motive's install prefix>
  cmake --build DIR/build && ctest --test-dir DIR/build
NAME is the template name (a C++ identifier, e.g. ThermalBrake).  CATEGORY is
a config "Type": Chassis, ChassisRear, ChassisConnector, Subchassis,
Suspension, Steering, Driveline, Wheel, Brake, Antirollbar, Tire, Terrain,
Engine, Transmission, Driver, TrackAssembly, TrackShoe, Sprocket, Idler, TrackWheel,
TrackSuspension, Roller, TrackDriveline, TrackBrake.

Exit codes: 0 written, 2 bad usage, 4 DIR not empty or not writable.
)";

namespace {

struct CategoryStub {
  const char* interface;
  const char* methods;  // overrides of the category's own pure virtuals
};

const std::map<std::string, CategoryStub>& categories() {
  static const std::map<std::string, CategoryStub> m = {
      {"Vehicle", {"VehicleSubsystem",
                   "  int num_children() const noexcept override { return 0; }\n"
                   "  motive::Subsystem* child(int) const noexcept override { return nullptr; }\n"
                   "  motive::BodyId chassis_body() const noexcept override { return {}; }\n"}},
      {"Chassis", {"ChassisSubsystem",
                   "  motive::BodyId body() const noexcept override { return body_; }\n"
                   "  double mass() const noexcept override { return 0; }\n"
                   "  motive::Vec3 com_R() const noexcept override { return motive::Vec3::Zero(); }\n"
                   "  Eigen::Isometry3d driver_position_R() const noexcept override { return Eigen::Isometry3d::Identity(); }\n"}},
      {"ChassisRear", {"ChassisRearSubsystem",
                       "  motive::BodyId body() const noexcept override { return body_; }\n"
                       "  double mass() const noexcept override { return 0; }\n"
                       "  motive::Vec3 com_R() const noexcept override { return motive::Vec3::Zero(); }\n"
                       "  motive::Vec3 front_connector_R() const noexcept override { return motive::Vec3::Zero(); }\n"}},
      {"ChassisConnector", {"ChassisConnectorSubsystem", ""}},
      {"Subchassis", {"SubchassisSubsystem", "  motive::BodyId beam(motive::Side) const noexcept override { return body_; }\n"}},
      {"Suspension", {"SuspensionSubsystem",
                      "  motive::BodyId spindle(motive::Side) const noexcept override { return body_; }\n"
                      "  motive::ShaftId axle(motive::Side) const noexcept override { return {}; }\n"}},
      {"Steering", {"SteeringSubsystem", "  motive::BodyId steering_link() const noexcept override { return body_; }\n"}},
      {"Driveline", {"DrivelineSubsystem", "  motive::ShaftId driveshaft() const noexcept override { return {}; }\n"}},
      {"Wheel", {"WheelSubsystem",
                 "  double mass() const noexcept override { return 0; }\n"
                 "  motive::Vec3 inertia() const noexcept override { return motive::Vec3::Zero(); }\n"}},
      {"Brake", {"BrakeSubsystem", "  double torque() const noexcept override { return 0; }\n"}},
      {"Antirollbar", {"AntiRollBarSubsystem", ""}},
      {"Tire", {"TireSubsystem",
                "  double unloaded_radius() const noexcept override { return 0; }\n"
                "  double width() const noexcept override { return 0; }\n"
                "  double mass() const noexcept override { return 0; }\n"
                "  motive::Vec3 inertia() const noexcept override { return motive::Vec3::Zero(); }\n"
                "  void set_terrain(const motive::TerrainSubsystem*) noexcept override {}\n"
                "  void set_step(double) noexcept override {}\n"
                "  Report report() const noexcept override { return {}; }\n"}},
      {"Terrain", {"TerrainSubsystem",
                   "  double height(double, double) const noexcept override { return 0; }\n"
                   "  motive::Vec3 normal(double, double) const noexcept override { return motive::Vec3::UnitZ(); }\n"
                   "  double friction(double, double) const noexcept override { return 0.8; }\n"}},
      {"Engine", {"EngineSubsystem",
                  "  motive::ShaftId crankshaft() const noexcept override { return {}; }\n"
                  "  double output_torque() const noexcept override { return 0; }\n"}},
      {"Transmission", {"TransmissionSubsystem",
                        "  int current_gear() const noexcept override { return 0; }\n"
                        "  double current_ratio() const noexcept override { return 1; }\n"}},
      {"Driver", {"DriverSubsystem",
                  "  void observe(const motive::VehicleState&) noexcept override {}\n"
                  "  motive::DriverInputs inputs() const noexcept override { return {}; }\n"}},
      {"TrackAssembly", {"TrackAssemblySubsystem", "  int num_shoes() const noexcept override { return 0; }\n"}},
      {"TrackShoe", {"TrackShoeSubsystem", "  double pitch() const noexcept override { return 0; }\n"}},
      {"Sprocket", {"SprocketSubsystem",
                    "  motive::BodyId gear() const noexcept override { return body_; }\n"
                    "  motive::ShaftId axle() const noexcept override { return {}; }\n"}},
      {"Idler", {"IdlerSubsystem", "  motive::BodyId wheel() const noexcept override { return body_; }\n"}},
      {"TrackWheel", {"TrackWheelSubsystem", "  motive::BodyId wheel() const noexcept override { return body_; }\n"}},
      {"TrackSuspension", {"TrackSuspensionSubsystem", "  motive::BodyId carrier() const noexcept override { return body_; }\n"}},
      {"Roller", {"RollerSubsystem", "  motive::BodyId wheel() const noexcept override { return body_; }\n"}},
      {"TrackDriveline", {"TrackDrivelineSubsystem", "  motive::ShaftId driveshaft() const noexcept override { return {}; }\n"}},
      {"TrackBrake", {"TrackBrakeSubsystem", "  double torque() const noexcept override { return 0; }\n"}},
  };
  return m;
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
    text.replace(p, from.size(), to);
  return text;
}

constexpr const char* kCMake = R"(cmake_minimum_required(VERSION 3.25)
project(@NAME@ LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Motive's install prefix on CMAKE_PREFIX_PATH
find_package(Motive REQUIRED)

# A MODULE library with hidden visibility, linked to Motive::plugin_api.
motive_add_plugin(@NAME@ src/@NAME@.cpp)

enable_testing()
add_executable(@NAME@_test test/@NAME@_test.cpp)
target_link_libraries(@NAME@_test PRIVATE Motive::registry)
target_compile_definitions(@NAME@_test PRIVATE
  PLUGIN_DIR="$<TARGET_FILE_DIR:@NAME@>"
  EXAMPLE="${CMAKE_CURRENT_SOURCE_DIR}/data/@NAME@.json")
add_dependencies(@NAME@_test @NAME@)
add_test(NAME @NAME@_test COMMAND @NAME@_test)

# Install next to Motive's plugins, or anywhere on MOTIVE_PLUGIN_PATH.
install(TARGETS @NAME@ LIBRARY DESTINATION lib/motive/plugins)
)";

constexpr const char* kSource = R"(// @CATEGORY@ @NAME@: describe the model here, with its source (book, paper, section).
#include "motive/plugin_api/plugin_api.h"

namespace {

using namespace motive::param;

// The parameters as they are written in config files, with units.
constexpr motive_param kParams[] = {
    number("Example Value", "m", "replace with the template's parameters").greater_than(0),
    vector3("Location", "m", "where it sits, in the subsystem's reference frame").optional("[0, 0, 0]"),
};

class @NAME@ final : public motive::@INTERFACE@ {
 public:
  static constexpr const char* kTemplate = "@NAME@";
  static constexpr const char* kMeaning = "one line saying what this template models";
  static std::span<const motive_param> parameters() { return kParams; }

  // Parameters are parsed once, into a plain struct, in SI units.
  struct Params {
    double example_value = 0;     // m
    motive::Vec3 location_R = motive::Vec3::Zero();
  };

  // `config` is validated against kParams already; may throw (the factory catches).
  @NAME@(const motive::ConfigValue& config, const motive::CreateContext&)
      : @INTERFACE@(motive::read_string(config, "Name", "@NAME@")) {
    params_.example_value = motive::read_number(config, "Example Value");
    params_.location_R = motive::read_vec3(config, "Location", motive::Vec3::Zero());
  }

  motive::Status initialize(const motive::BuildContext& ctx) noexcept override {
    return motive::guarded([&] {
      // build bodies, joints and forces into ctx.system, placed by ctx.X_WR()
      (void)ctx;
    });
  }
  motive::Status synchronize(double, const motive::DriverInputs&) noexcept override { return {}; }
  motive::Status advance(double) noexcept override { return {}; }
  motive::BuildSummary built() const noexcept override { return {}; }

@METHODS@
 private:
  Params params_;
  motive::BodyId body_;
};

}  // namespace

MOTIVE_REGISTER_PLUGIN("@NAME@", "0.1.0", @NAME@)
)";

constexpr const char* kData = R"({
  // a config node using the template; "Type" and "Template" select it
  "Name": "example @NAME@",
  "Type": "@CATEGORY@",
  "Template": "@NAME@",
  "Example Value": 1.5,
  "Location": [0, 0, 0]
}
)";

constexpr const char* kTest = R"(// Loads the plugin built next to this test and validates data/@NAME@.json.
#include "motive/registry/plugin_registry.h"

#include <iostream>

int main() {
  motive::PluginRegistry registry({PLUGIN_DIR});
  motive::Diagnostics d;
  registry.discover(d);
  if (!registry.find("@CATEGORY@", "@NAME@")) {
    std::cerr << d.to_string() << "the plugin does not provide @CATEGORY@ @NAME@\n";
    return 1;
  }
  const motive::DataPath data = motive::DataPath::standard({}, false);
  const motive::ConfigTree tree = motive::ConfigTree::load(EXAMPLE, data, d);
  if (tree.nodes().size() != 1) {
    std::cerr << d.to_string() << "expected one node in " << EXAMPLE << "\n";
    return 1;
  }
  motive::SubsystemPtr s = registry.instantiate(tree.nodes()[0], {}, data, d);
  std::cerr << d.to_string();
  if (!s) return 1;
  motive::System system;
  const motive::Status st = s->initialize(motive::BuildContext{system});
  if (!st.ok) {
    std::cerr << st.message << "\n";
    return 1;
  }
  std::cout << "@CATEGORY@ @NAME@ created and initialized\n";
  return 0;
}
)";

}  // namespace

int run_new_plugin(const Args& args) {
  if (args.positional.size() != 1 || args.category.empty() || args.dir.empty()) {
    std::cerr << "motive new-plugin: expected NAME --category CATEGORY --dir DIR (see motive new-plugin --help)\n";
    return kUsage;
  }
  const std::string name = args.positional[0];
  if (!is_identifier(name)) {
    std::cerr << "motive new-plugin: NAME must be a C++ identifier (letters, digits, _), got '" << name << "'\n";
    return kUsage;
  }
  const auto it = categories().find(args.category);
  if (it == categories().end()) {
    std::vector<std::string> names;
    for (const auto& [k, v] : categories()) names.push_back(k);
    const auto near = closest_names(args.category, names, 3);
    std::cerr << "motive new-plugin: unknown category '" << args.category << "'"
              << (near.empty() ? "" : "; closest: " + join(near)) << "; categories: " << join(names) << "\n";
    return kUsage;
  }
  const fs::path dir(args.dir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    std::cerr << "motive new-plugin: " << dir.string() << " exists and is not empty\n";
    return kIo;
  }
  auto fill = [&](const char* text) {
    std::string s = replace_all(text, "@NAME@", name);
    s = replace_all(s, "@CATEGORY@", args.category);
    s = replace_all(s, "@INTERFACE@", it->second.interface);
    return replace_all(s, "@METHODS@", it->second.methods);
  };
  const std::pair<fs::path, const char*> files[] = {{"CMakeLists.txt", kCMake},
                                                    {fs::path("src") / (name + ".cpp"), kSource},
                                                    {fs::path("data") / (name + ".json"), kData},
                                                    {fs::path("test") / (name + "_test.cpp"), kTest}};
  for (const auto& [relative, text] : files) {
    const fs::path p = dir / relative;
    fs::create_directories(p.parent_path(), ec);
    std::ofstream out(p);
    out << fill(text);
    if (!out) {
      std::cerr << "motive new-plugin: cannot write " << p.string() << "\n";
      return kIo;
    }
    std::cout << "wrote " << p.string() << "\n";
  }
  std::cout << "build with: cmake -S " << dir.string() << " -B " << (dir / "build").string()
            << " -DCMAKE_PREFIX_PATH=<Motive's install prefix> && cmake --build " << (dir / "build").string()
            << "\n";
  return kOk;
}

}  // namespace motive::cli
