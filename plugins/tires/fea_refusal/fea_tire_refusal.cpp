// Tires ANCFTire, FEATire and ReissnerTire: Chrono::Vehicle's finite element
// tires (ChANCFTire: ANCF 4- or 8-node shells; ChReissnerTire: Reissner
// 6-field shells; ChFEATire: 9-node brick continuum elements read from an
// Abaqus mesh; release 9/10), all under inflation pressure.  Motive has no
// flexible-body (shell or continuum finite element) module, so these
// templates know the files' keys (so that `motive validate` and `describe`
// read them) and refuse to build, naming the file and what is missing.  A
// force element tire (Pac02Tire, TMeasyTire, FialaTire ...) with the same
// size is what Motive can simulate instead.
#include "motive/plugin_api/plugin_api.h"

#include <stdexcept>
#include <string>

namespace motive::plugins {

namespace {

using namespace motive::param;

// The keys of the corpus's finite element tire files (ANCF and Reissner
// share the layered-shell description; FEATire names a mesh and one
// continuum material).
constexpr motive_param kShellParams[] = {
    number("Tire Radius", "m", "outer radius of the tread surface").optional(),
    number("Rim Radius", "m", "radius of the rim (bead)").optional(),
    number("Rim Width", "m", "width of the rim").optional(),
    any("8-Node Elements", "ANCF: 8-node (true) or 4-node shell elements").optional(),
    any("Contact Material", "contact material of the tread mesh").optional(),
    any("Materials", "orthotropic layer materials of the shells").optional(),
    number("Structural Damping Coefficient", "", "Rayleigh stiffness-proportional damping").optional(),
    number("Default Pressure", "Pa", "inflation pressure").optional(),
    any("Bead Section", "layers of the bead shells").optional(),
    any("Sidewall Section", "layers of the sidewall shells").optional(),
    any("Tread Section", "layers of the tread shells").optional(),
    any("Number Elements Circumference", "shell elements around the circumference").optional(),
    any("Profile", "cross-section profile of the shell mesh").optional(),
    any("Lugs", "lug geometry on the tread").optional(),
    any("Lugs Material", "material of the lugs").optional(),
    any("Number Lugs Copies", "copies of the lug pattern around the tire").optional(),
    any("Visualization", "meshes for display").optional(),
};
constexpr motive_param kContinuumParams[] = {
    number("Tire Radius", "m", "outer radius of the tread surface").optional(),
    number("Rim Radius", "m", "radius of the rim (bead)").optional(),
    number("Rim Width", "m", "width of the rim").optional(),
    any("Contact Material", "contact material of the tread mesh").optional(),
    any("Continuum Material", "the elastic material of the brick elements").optional(),
    number("Default Pressure", "Pa", "inflation pressure").optional(),
    string("Abaqus Mesh Filename", "the tire's brick-element mesh (Abaqus .INP)").optional(),
    any("Visualization", "meshes for display").optional(),
};

// What each template needs and Motive lacks.
struct AncfKind {
  static constexpr const char* kTemplate = "ANCFTire";
  static constexpr const char* kNeeds = "ANCF shell finite elements (4- or 8-node layered shells)";
  static constexpr const char* kMeaning = "ANCF shell finite element tire: refused until Motive has shell elements";
  static std::span<const motive_param> parameters() { return kShellParams; }
};
struct ReissnerKind {
  static constexpr const char* kTemplate = "ReissnerTire";
  static constexpr const char* kNeeds = "Reissner (6-field) shell finite elements";
  static constexpr const char* kMeaning =
      "Reissner shell finite element tire: refused until Motive has shell elements";
  static std::span<const motive_param> parameters() { return kShellParams; }
};
struct FeaKind {
  static constexpr const char* kTemplate = "FEATire";
  static constexpr const char* kNeeds = "continuum (9-node brick) finite elements and an Abaqus mesh reader";
  static constexpr const char* kMeaning =
      "continuum finite element tire: refused until Motive has a finite element module";
  static std::span<const motive_param> parameters() { return kContinuumParams; }
};

template <class Kind>
class FeaTireRefusal final : public TireSubsystem {
 public:
  static constexpr const char* kTemplate = Kind::kTemplate;
  static constexpr const char* kMeaning = Kind::kMeaning;
  static std::span<const motive_param> parameters() { return Kind::parameters(); }

  FeaTireRefusal(const ConfigValue& config, const CreateContext& context)
      : TireSubsystem(read_string(config, "Name", "tire")) {
    throw ConfigError(config.where, std::string(Kind::kTemplate) + " is a finite element tire and needs " +
                                        Kind::kNeeds + ", which Motive does not have yet (no flexible-body module); " +
                                        context.file +
                                        " cannot be simulated: use a force element tire (e.g. Pac02Tire, "
                                        "TMeasyTire) of the same size");
  }
  Status initialize(const BuildContext&) noexcept override { return Status::error(name_ + ": not supported"); }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }
  double unloaded_radius() const noexcept override { return 0; }
  double width() const noexcept override { return 0; }
  double mass() const noexcept override { return 0; }
  Vec3 inertia() const noexcept override { return Vec3::Zero(); }
  void set_terrain(const TerrainSubsystem*) noexcept override {}
  void set_step(double) noexcept override {}
  Report report() const noexcept override { return {}; }
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_fea_tire_refusal", "0.1.0", motive::plugins::FeaTireRefusal<motive::plugins::AncfKind>,
                       motive::plugins::FeaTireRefusal<motive::plugins::FeaKind>,
                       motive::plugins::FeaTireRefusal<motive::plugins::ReissnerKind>)
