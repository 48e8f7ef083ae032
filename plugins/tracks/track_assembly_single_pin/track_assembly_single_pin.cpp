// TrackAssembly TrackAssemblySinglePin: Chrono::Vehicle's TrackAssemblySinglePin (ChTrackAssemblySinglePin and TrackAssemblySinglePin, release 9/10),
// read from Chrono's files as they are: sprocket, brake, idler with its
// tensioner, road-wheel suspensions, optional rollers and single-pin shoes wrapped
// around them (plugins/tracks/common/track_common.h for the keys and the
// build; track_wrap.h for the wrap).
#include "../common/track_common.h"

namespace motive::plugins {

namespace {

class TrackAssemblySinglePin final : public tracks::SegmentedTrackAssembly {
 public:
  static constexpr const char* kTemplate = "TrackAssemblySinglePin";
  static constexpr const char* kMeaning = "running gear and a closed chain of single-pin shoes wrapped around it";
  static std::span<const motive_param> parameters() { return tracks::kTrackAssemblyParams; }

  TrackAssemblySinglePin(const ConfigValue& config, const CreateContext& context)
      : SegmentedTrackAssembly(config, context, " [TrackAssembly TrackAssemblySinglePin]") {}
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_assembly_single_pin", "0.1.0", motive::plugins::TrackAssemblySinglePin)
