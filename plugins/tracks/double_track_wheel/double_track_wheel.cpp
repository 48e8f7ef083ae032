// TrackWheel DoubleTrackWheel: Chrono::Vehicle's double track wheel (road
// wheel, idler wheel or roller with a guide gap between two halves; Chrono
// ChDoubleTrackWheel and DoubleTrackWheel, release 9/10), read from Chrono's
// files as they are.  A body of the file's "Mass" and "Inertia" at the
// owner's frame, a revolute about its y axis to the body it turns on, and
// two contact cylinders of the file's "Radius", each (Width - Gap)/2 wide,
// centred at +-(Width + Gap)/4 along y, that touch the track shoes only.
#include "../common/track_wheel_plugin.h"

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

struct DoubleTrackWheelKind {
  static constexpr const char* kTemplate = "DoubleTrackWheel";
  static constexpr const char* kMeaning = "a double wheel (two halves and a guide gap) turning on its carrier";
  static constexpr const char* kDefaultName = "double_track_wheel";
  static constexpr const char* kContext = " [TrackWheel DoubleTrackWheel]";
  static constexpr bool kDouble = true;
  static std::span<const motive_param> parameters() { return kParams; }
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_double_track_wheel", "0.1.0", motive::plugins::tracks::TrackWheelPlugin<motive::plugins::DoubleTrackWheelKind>)
