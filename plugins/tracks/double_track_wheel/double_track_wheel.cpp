// TrackWheel DoubleTrackWheel: Chrono::Vehicle's double track wheel (road
// wheel, idler wheel or roller with a guide gap between two halves; Chrono
// ChDoubleTrackWheel and DoubleTrackWheel, release 9/10), read from Chrono's
// files as they are.  A body of the file's "Mass" and "Inertia" at the
// owner's frame, a revolute about its y axis to the body it turns on, and
// two contact cylinders of the file's "Radius", each (Width - Gap)/2 wide,
// centred at +-(Width + Gap)/4 along y, that touch the track shoes only.
#include "../common/track_wheel_common.h"

#include "motive/plugin_api/plugin_api.h"
#include "motive/plugin_api/visual_ports.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kWheel[] = {
    number("Radius", "m", "radius of the rolling circle the shoes wrap").greater_than(0),
    number("Width", "m", "overall width, both halves and the gap").greater_than(0),
    number("Gap", "m", "gap between the halves (the guide pins run in it), < Width").at_least(0),
    number("Mass", "kg", "wheel mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments about the centre, wheel axes (y: spin axis)").greater_than(0),
};

constexpr motive_param kParams[] = {
    object("Wheel", kWheel, "geometry and mass of the wheel"),
    object("Contact Material", tracks::kContactMaterialParams, "the wheel's contact material against the shoes"),
    any("Visualization", "for display: its \"Mesh\" (Chrono's vehicle data folder, the body's frame) is "
        "drawn beside the contact cylinders when the file exists").optional(),
};

constexpr const char* kContext = " [TrackWheel DoubleTrackWheel]";

class DoubleTrackWheel final : public TrackWheelSubsystem, public VisualShapesPort {
 public:
  static constexpr const char* kTemplate = "DoubleTrackWheel";
  static constexpr const char* kMeaning = "a double wheel (two halves and a guide gap) turning on its carrier";
  static std::span<const motive_param> parameters() { return kParams; }

  DoubleTrackWheel(const ConfigValue& config, const CreateContext& context)
      : TrackWheelSubsystem(read_string(config, "Name", "double_track_wheel")),
        p_(tracks::read_track_wheel(config, true, "")) {
    has_mesh_ = read_visual_mesh(config.find("Visualization"), "Mesh", context.data_path, mesh_);
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      summary_ = {};
      wheel_ = tracks::build_track_wheel(ctx, name_, p_, kContext, summary_).wheel;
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
  tracks::TrackWheelParams p_;
  BodyId wheel_{-1};
  bool has_mesh_ = false;  // "Visualization" names a "Mesh"
  VisualMesh mesh_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_double_track_wheel", "0.1.0", motive::plugins::DoubleTrackWheel)
