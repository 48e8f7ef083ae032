// Sprocket SprocketSinglePin: Chrono::Vehicle's sprocket for single-pin
// track shoes, read from Chrono's files as they are (ChSprocketSinglePin and
// SprocketSinglePin, release 9/10, for the keys' meaning):
//   "Number Teeth", "Gear Mass", "Gear Inertia", "Axle Inertia",
//   "Gear Separation" (between the two gear plates), "Lateral Backlash",
//   "Profile": { "Addendum Radius" (the tooth tips' circle), "Arc Radius"
//   (the tooth gaps' arcs), "Arc Centers Radius" (where their centres sit),
//   "Assembly Radius" (where the wrapped shoes' pins are placed) },
//   "Contact Material".
// The gear and its axle: sprocket_common.h; the profile's construction and
// checks: GearProfile::single_pin (sprocket_profile.h); the contact of each
// shoe's pin cylinders with the two plates' profiles: sprocket_contact.h.
#include "sprocket_common.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [Sprocket SprocketSinglePin]";

constexpr motive_param kProfile[] = {
    number("Addendum Radius", "m", "radius of the tooth tips' circle").greater_than(0),
    number("Arc Radius", "m", "radius of the tooth gaps' arcs").greater_than(0),
    number("Arc Centers Radius", "m", "radius of the circle the gap arcs' centres sit on").greater_than(0),
    number("Assembly Radius", "m", "where the wrapped shoes' pins are placed").greater_than(0),
};

constexpr motive_param kParams[] = {
    MOTIVE_SPROCKET_COMMON_PARAMS,
    object("Profile", kProfile, "the tooth profile: circular gaps cut out of the addendum circle"),
};

class SprocketSinglePin final : public tracks::SprocketBase {
 public:
  static constexpr const char* kTemplate = "SprocketSinglePin";
  static constexpr const char* kMeaning =
      "drive sprocket for single-pin shoes: gear on the chassis, axle shaft, circular-arc tooth gaps against the "
      "shoes' pins";
  static std::span<const motive_param> parameters() { return kParams; }

  SprocketSinglePin(const ConfigValue& config, const CreateContext& context)
      : SprocketBase(read_string(config, "Name", "sprocket_single_pin"), tracks::read_sprocket_params(config, "", context.data_path),
                     make_profile(config), kContext) {}

 private:
  static std::shared_ptr<const tracks::GearProfile> make_profile(const ConfigValue& config) {
    const ConfigValue& p = require(config, "Profile");
    const int n = static_cast<int>(read_number(config, "Number Teeth"));
    const double RT = read_number(p, "Addendum Radius"), R = read_number(p, "Arc Radius");
    const double RC = read_number(p, "Arc Centers Radius");
    return tracks::build_profile(config, "", [&] { return tracks::GearProfile::single_pin(n, RT, R, RC); });
  }
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_sprocket_single_pin", "0.1.0", motive::plugins::SprocketSinglePin)
