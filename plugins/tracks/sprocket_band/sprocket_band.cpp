// Sprocket SprocketBand: Chrono::Vehicle's sprocket for band tracks
// (continuous bands with teeth on their inner face), read from Chrono's
// files as they are (ChSprocketBand and SprocketBand, release 9/10, for the
// keys' meaning):
//   the common sprocket keys (sprocket_common.h), and
//   "Profile": { "Outer Radius" (the rim), "Base Width" (a notch's width on
//   the rim), "Tip Width" (its flat bottom), "Tooth Depth" (its depth),
//   "Arc Radius" (its flanks), "Assembly Radius", "Addendum Radius" (the
//   mean engagement radius Chrono uses to estimate slip) }.
// The band's teeth (TrackTooth) engage the notches in the gear's mid-plane:
// sprocket_contact.h.
#include "sprocket_common.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [Sprocket SprocketBand]";

constexpr motive_param kProfile[] = {
    number("Outer Radius", "m", "radius of the gear's rim").greater_than(0),
    number("Base Width", "m", "a notch's width on the rim").greater_than(0),
    number("Tip Width", "m", "width of a notch's flat bottom").at_least(0),
    number("Tooth Depth", "m", "depth of a notch below the rim").greater_than(0),
    number("Arc Radius", "m", "radius of a notch's flanks").greater_than(0),
    number("Assembly Radius", "m", "where the wrapped band's segments are placed").greater_than(0),
    number("Addendum Radius", "m", "mean engagement radius (Chrono's slip estimate)").greater_than(0),
};

constexpr motive_param kParams[] = {
    MOTIVE_SPROCKET_COMMON_PARAMS,
    object("Profile", kProfile, "the notch profile the band's teeth engage"),
};

class SprocketBand final : public tracks::SprocketBase {
 public:
  static constexpr const char* kTemplate = "SprocketBand";
  static constexpr const char* kMeaning =
      "drive sprocket for band tracks: gear on the chassis, axle shaft, notches in the rim against the band's teeth";
  static std::span<const motive_param> parameters() { return kParams; }

  SprocketBand(const ConfigValue& config, const CreateContext& context)
      : SprocketBase(read_string(config, "Name", "sprocket_band"), tracks::read_sprocket_params(config, "", context.data_path),
                     make_profile(config), kContext) {}

 private:
  static std::shared_ptr<const tracks::GearProfile> make_profile(const ConfigValue& config) {
    const ConfigValue& p = require(config, "Profile");
    const int n = static_cast<int>(read_number(config, "Number Teeth"));
    const double OR = read_number(p, "Outer Radius"), BW = read_number(p, "Base Width");
    const double TW = read_number(p, "Tip Width"), depth = read_number(p, "Tooth Depth");
    const double AR = read_number(p, "Arc Radius");
    return tracks::build_profile(config, "", [&] { return tracks::GearProfile::band(n, OR, BW, TW, depth, AR); });
  }
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_sprocket_band", "0.1.0", motive::plugins::SprocketBand)
