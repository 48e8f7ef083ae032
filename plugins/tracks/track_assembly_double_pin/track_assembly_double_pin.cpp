// TrackAssembly TrackAssemblyDoublePin: Chrono::Vehicle's TrackAssemblyDoublePin (ChTrackAssemblyDoublePin and TrackAssemblyDoublePin, release 9/10),
// read from Chrono's files as they are: sprocket, brake, idler with its
// tensioner, road-wheel suspensions, optional rollers and double-pin shoes (shoe bodies with their connectors) wrapped
// around them (plugins/tracks/common/track_common.h for the keys and the
// build; track_wrap.h for the wrap).
#include "../common/track_common.h"

namespace motive::plugins {

namespace {

class TrackAssemblyDoublePin final : public tracks::SegmentedTrackAssembly {
 public:
  static constexpr const char* kTemplate = "TrackAssemblyDoublePin";
  static constexpr const char* kMeaning = "running gear and a closed chain of double-pin shoes wrapped around it";
  static std::span<const motive_param> parameters() { return tracks::kTrackAssemblyParams; }

  TrackAssemblyDoublePin(const ConfigValue& config, const CreateContext& context)
      : SegmentedTrackAssembly(config, context, " [TrackAssembly TrackAssemblyDoublePin]") {}
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_assembly_double_pin", "0.1.0", motive::plugins::TrackAssemblyDoublePin)
