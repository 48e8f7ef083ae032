// Sprocket SprocketDoublePin: Chrono::Vehicle's sprocket for double-pin
// track shoes, read from Chrono's files as they are (ChSprocketDoublePin and
// SprocketDoublePin, release 9/10, for the keys' meaning):
//   the common sprocket keys (sprocket_common.h), and
//   "Profile": { "Addendum Radius" (the tooth tips' circle), "Arc Radius"
//   (the root fillets), "Arc Center Height" (their centres' height along
//   the tooth space's centre line), "Arc Center Offset" (their offset
//   across it), "Assembly Radius" }.
// The tooth space: straight flanks offset (offset - arc radius) from the
// teeth's centre lines, root fillets, a flat root; tips rounded to the
// addendum circle (GearProfile::double_pin).  Each connector's two ends
// (TrackPin circles) engage the two plates' profiles.
#include "sprocket_common.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [Sprocket SprocketDoublePin]";

constexpr motive_param kProfile[] = {
    number("Addendum Radius", "m", "radius of the tooth tips' circle").greater_than(0),
    number("Arc Radius", "m", "radius of the root fillets").greater_than(0),
    number("Arc Center Height", "m", "height of the fillets' centres along the tooth space's centre line")
        .greater_than(0),
    number("Arc Center Offset", "m", "offset of the fillets' centres from the tooth space's centre line")
        .greater_than(0),
    number("Assembly Radius", "m", "where the wrapped shoes' pins are placed").greater_than(0),
};

constexpr motive_param kParams[] = {
    MOTIVE_SPROCKET_COMMON_PARAMS,
    object("Profile", kProfile, "the tooth profile: straight flanks, root fillets, flat root"),
};

class SprocketDoublePin final : public tracks::SprocketBase {
 public:
  static constexpr const char* kTemplate = "SprocketDoublePin";
  static constexpr const char* kMeaning =
      "drive sprocket for double-pin shoes: gear on the chassis, axle shaft, flank-fillet-root tooth spaces against "
      "the connectors' ends";
  static std::span<const motive_param> parameters() { return kParams; }

  SprocketDoublePin(const ConfigValue& config, const CreateContext& context)
      : SprocketBase(read_string(config, "Name", "sprocket_double_pin"), tracks::read_sprocket_params(config, "", context.data_path),
                     make_profile(config), kContext) {}

 private:
  static std::shared_ptr<const tracks::GearProfile> make_profile(const ConfigValue& config) {
    const ConfigValue& p = require(config, "Profile");
    const int n = static_cast<int>(read_number(config, "Number Teeth"));
    const double RT = read_number(p, "Addendum Radius"), R = read_number(p, "Arc Radius");
    const double C = read_number(p, "Arc Center Height"), W = read_number(p, "Arc Center Offset");
    return tracks::build_profile(config, "", [&] { return tracks::GearProfile::double_pin(n, RT, R, C, W); });
  }
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_sprocket_double_pin", "0.1.0", motive::plugins::SprocketDoublePin)
