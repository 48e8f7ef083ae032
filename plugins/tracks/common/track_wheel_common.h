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

#include <string>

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
// when `double_wheel`, then checked 0 <= Gap < Width.  `context` names the
// template in messages (" [TrackWheel DoubleTrackWheel]").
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

}  // namespace motive::plugins::tracks
