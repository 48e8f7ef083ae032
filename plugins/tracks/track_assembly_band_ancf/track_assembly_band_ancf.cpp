// TrackAssembly TrackAssemblyBandANCF: Chrono::Vehicle's band track whose
// web is a mesh of ANCF shell finite elements (ChTrackAssemblyBandANCF,
// release 9/10).  Motive has no flexible-body module yet, so the template
// knows the file's keys (so that `motive validate` and `describe` read it)
// and refuses to build it, naming the file: it is not simulated.
#include "motive/plugin_api/plugin_api.h"

#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    any("Sprocket", "the drive sprocket (Input File, Location)"),
    any("Brake", "the brake (Input File)"),
    any("Idler", "the idler (Input File, Location)"),
    any("Suspension Subsystems", "the road-wheel stations"),
    any("Rollers", "support rollers").optional(),
    any("Track Shoes", "the band's treads (Input File, Number Shoes, ...)"),
    any("Layer Materials", "the shell layers' elastic materials (ANCF)").optional(),
    any("Mesh Contact Material", "the shell mesh's contact material (ANCF)").optional(),
};

class TrackAssemblyBandANCF final : public TrackAssemblySubsystem {
 public:
  static constexpr const char* kTemplate = "TrackAssemblyBandANCF";
  static constexpr const char* kMeaning =
      "band track with an ANCF shell web: refused until Motive has shell finite elements";
  static std::span<const motive_param> parameters() { return kParams; }

  TrackAssemblyBandANCF(const ConfigValue& config, const CreateContext& context)
      : TrackAssemblySubsystem(read_string(config, "Name", "track_assembly_band_ancf")) {
    throw ConfigError(config.where, "TrackAssemblyBandANCF needs ANCF shell finite elements, which Motive does not "
                                    "have yet (no flexible-body module); " + context.file +
                                    " cannot be simulated");
  }
  Status initialize(const BuildContext&) noexcept override { return Status::error(name_ + ": not supported"); }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {}; }
  int num_shoes() const noexcept override { return 0; }
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_assembly_band_ancf", "0.1.0", motive::plugins::TrackAssemblyBandANCF)
