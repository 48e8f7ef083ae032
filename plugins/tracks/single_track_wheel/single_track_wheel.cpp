// TrackWheel SingleTrackWheel: Chrono::Vehicle's single track wheel (road
// wheel, idler wheel or roller in one piece, for tracks whose guide sits
// outside it; Chrono ChSingleTrackWheel and SingleTrackWheel, release 9/10),
// read from Chrono's files as they are.  A body of the file's "Mass" and
// "Inertia" at the owner's frame, a revolute about its y axis to the body it
// turns on, and one contact cylinder of the file's "Radius" and "Width",
// centred on the wheel, that touches the track shoes only.
#include "../common/track_wheel_common.h"

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kWheel[] = {
    number("Radius", "m", "radius of the rolling circle the shoes wrap").greater_than(0),
    number("Width", "m", "width of the wheel").greater_than(0),
    number("Mass", "kg", "wheel mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments about the centre, wheel axes (y: spin axis)").greater_than(0),
};

constexpr motive_param kParams[] = {
    object("Wheel", kWheel, "geometry and mass of the wheel"),
    object("Contact Material", tracks::kContactMaterialParams, "the wheel's contact material against the shoes"),
    any("Visualization", "mesh for display only").optional(),
};

constexpr const char* kContext = " [TrackWheel SingleTrackWheel]";

class SingleTrackWheel final : public TrackWheelSubsystem {
 public:
  static constexpr const char* kTemplate = "SingleTrackWheel";
  static constexpr const char* kMeaning = "a single wheel turning on its carrier";
  static std::span<const motive_param> parameters() { return kParams; }

  SingleTrackWheel(const ConfigValue& config, const CreateContext&)
      : TrackWheelSubsystem(read_string(config, "Name", "single_track_wheel")),
        p_(tracks::read_track_wheel(config, false, "")) {}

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
  double radius() const noexcept override { return p_.radius; }
  double width() const noexcept override { return p_.width; }

 private:
  tracks::TrackWheelParams p_;
  BodyId wheel_{-1};
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_single_track_wheel", "0.1.0", motive::plugins::SingleTrackWheel)
