// The TrackWheel templates' subsystem (SingleTrackWheel, DoubleTrackWheel):
// the wheel of track_wheel_common.h, its file's "Visualization" "Mesh" on the
// wheel body for the replay.  `Kind` says which: its template name, meaning,
// default name, message context, parameters, and whether the wheel is double.
#pragma once

#include "track_wheel_common.h"

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

#include <span>
#include <vector>

namespace motive::plugins::tracks {

template <class Kind>
class TrackWheelPlugin final : public TrackWheelSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = Kind::kTemplate;
  static constexpr const char* kMeaning = Kind::kMeaning;
  static std::span<const motive_param> parameters() { return Kind::parameters(); }

  TrackWheelPlugin(const ConfigValue& config, const CreateContext& context)
      : TrackWheelSubsystem(read_string(config, "Name", Kind::kDefaultName)),
        p_(read_track_wheel(config, Kind::kDouble, "")) {
    has_mesh_ = read_visual_mesh(config.find("Visualization"), "Mesh", context.data_path, mesh_);
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      summary_ = {};
      wheel_ = build_track_wheel(ctx, name_, p_, Kind::kContext, summary_).wheel;
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  BodyId wheel() const noexcept override { return wheel_; }
  // the file's "Visualization" "Mesh" on the wheel body (Chrono draws it in the
  // body's frame); the replay skips it with a warning when the file is absent
  std::vector<VisualMesh> visual_meshes() const override {
    if (!has_mesh_ || wheel_.index < 0) return {};
    VisualMesh m = mesh_;
    m.body = wheel_;
    return {m};
  }
  double radius() const noexcept override { return p_.radius; }
  double width() const noexcept override { return p_.width; }

 private:
  TrackWheelParams p_;
  BodyId wheel_{-1};
  bool has_mesh_ = false;  // "Visualization" names a "Mesh"
  VisualMesh mesh_;
  BuildSummary summary_;
};

}  // namespace motive::plugins::tracks
