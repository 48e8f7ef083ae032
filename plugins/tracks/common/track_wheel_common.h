// What SingleTrackWheel and DoubleTrackWheel share (Chrono::Vehicle
// ChTrackWheel, ChSingleTrackWheel, ChDoubleTrackWheel, release 9/10): a
// wheel body at the frame the owner gives (BuildContext::X_VR, y the spin
// axis, the owner's axes), a revolute about y to the body it turns on
// (attach_to: a suspension arm, an idler carrier, the chassis for a roller),
// and cylinders as contact shapes on the running gear's contact filter (they
// touch the shoes only).
#pragma once

#include "contact_material.h"

#include "motive/plugin_api/subsystem.h"

#include <memory>
#include <string>
#include <vector>

namespace motive::plugins::tracks {

struct TrackWheelParams {
  double radius = 0;           // m, "Radius"
  double width = 0;            // m, "Width" (overall, both halves and the gap)
  double gap = 0;              // m, "Gap" between the halves (0 for a single wheel)
  double mass = 0;             // kg
  Vec3 inertia = Vec3::Ones(); // kg m^2, principal, wheel axes (y: spin)
  ContactMaterialData material;
  bool double_wheel = false;
};

// Reads "Wheel" and "Contact Material" of a track wheel file; Gap only
// when `double_wheel`, then checked 0 <= Gap < Width.  `context` is
// appended to the messages ("" from a factory: the registry adds the
// template's label to a factory's ConfigError).
TrackWheelParams read_track_wheel(const ConfigValue& config, bool double_wheel, const std::string& context);

// The contact cylinders of a wheel in its own frame: one of the full width
// (single), or two of (Width - Gap)/2 centred at +-(Width + Gap)/4 along y
// (double; Chrono ChDoubleTrackWheel::Construct).
std::vector<ContactShape> track_wheel_cylinders(const TrackWheelParams& p);

struct BuiltTrackWheel {
  BodyId wheel{-1};
  ConstraintId revolute{-1};
};

// Builds the wheel body, its revolute to ctx.attach_to and its contact
// shapes; throws with `context` when attach_to is not a body of the system.
BuiltTrackWheel build_track_wheel(const BuildContext& ctx, const std::string& name, const TrackWheelParams& p,
                                  const std::string& context, BuildSummary& summary);

// For the templates that own a wheel (suspensions, idlers): the TrackWheel
// named by config[key] ("Road Wheel Input File"), created through the config
// tree's factory; null without a factory (a file validated alone: the
// wheel's file is then checked as its own node).  `template_context` names
// the owner in messages.
std::shared_ptr<TrackWheelSubsystem> create_owned_wheel(const ConfigValue& config, const std::string& key,
                                                        const CreateContext& context,
                                                        const std::string& template_context);

// Names an owned wheel after the body it turns on (one wheel file serves
// every station and both sides, and the kernel's names must be unique),
// initializes it on `body` at the owner's frame (ctx.X_VR) and adds what it
// built to `summary`.
void build_owned_wheel(TrackWheelSubsystem& wheel, const BuildContext& ctx, BodyId body, BuildSummary& summary);

}  // namespace motive::plugins::tracks
