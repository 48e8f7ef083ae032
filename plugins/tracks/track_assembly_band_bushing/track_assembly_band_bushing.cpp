// TrackAssembly TrackAssemblyBandBushing: Chrono::Vehicle's TrackAssemblyBandBushing (ChTrackAssemblyBandBushing and TrackAssemblyBandBushing, release 9/10),
// read from Chrono's files as they are: sprocket, brake, idler with its
// tensioner, road-wheel suspensions, optional rollers and band-bushing shoes (treads with web segments) wrapped
// around them (plugins/tracks/common/track_common.h for the keys and the
// build; track_wrap.h for the wrap).
#include "../common/track_common.h"

namespace motive::plugins {

namespace {

class TrackAssemblyBandBushing final : public tracks::SegmentedTrackAssembly {
 public:
  static constexpr const char* kTemplate = "TrackAssemblyBandBushing";
  static constexpr const char* kMeaning = "running gear and a segmented band track (treads and bushed web segments) wrapped around it";
  static std::span<const motive_param> parameters() { return tracks::kTrackAssemblyParams; }

  TrackAssemblyBandBushing(const ConfigValue& config, const CreateContext& context)
      : SegmentedTrackAssembly(config, context, " [TrackAssembly TrackAssemblyBandBushing]") {}
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_assembly_band_bushing", "0.1.0", motive::plugins::TrackAssemblyBandBushing)
