// The contact of a band track's tooth with a band sprocket's notches, in the
// gear's x-z plane (coordinates (u, v) = (x_G, z_G), as sprocket_profile.h).
//
// The test is Chrono::Vehicle's (SprocketBandContactCB in ChSprocketBand.cpp,
// release 9/10), written from its description of the geometry:
//   - the tooth is a trapezoid on its tread with circular flanks that bulge
//     outwards (ChTrackShoeBand::Construct), the gear's notches have concave
//     flanks (ChSprocketBand::GetProfile);
//   - each flank of the tooth meets the flank on its side of the notch
//     nearest the tread's centre: the point of the notch's flank arc in the
//     direction of the tooth flank's centre (its nearer end when that
//     direction is off the arc) touches when it lies within the tooth
//     flank's circle and in the direction of the tooth flank's own arc;
//     depth r_tooth - |c_tooth - point|, pushing the tooth's flank centre
//     away from the point;
//   - the tooth's tip, a segment at Chrono's tip height, meets the rim (the
//     gear's outer circle) where its ends lie over the rim between two
//     notches, clipped at the notch it leans into;
//   - one tooth outline per tread (the test is 2-D: two teeth side by side
//     meet the notches at the same points; Chrono tests the tread once).
// The returned points lie on the gear, with the normal out of the gear onto
// the tooth.
#pragma once

#include "sprocket_profile.h"

#include "motive/plugin_api/subsystem.h"

namespace motive::plugins::tracks {

// A tooth's outline in its body's x-z plane (x along the belt, z into the
// loop), as the contact uses it.
struct BandTooth2D {
  // the flanks' circles: the +x flank and the -x flank; each arc's angles
  // about its centre run from `start` through `span` (> 0) counter-clockwise
  Vec2 plus_center = Vec2::Zero(), minus_center = Vec2::Zero();
  double plus_start = 0, plus_span = 0, minus_start = 0, minus_span = 0;
  double arc_radius = 0;
  // the tip's two ends (+x first), at the tip contact height
  Vec2 tip_plus = Vec2::Zero(), tip_minus = Vec2::Zero();
  // every point of the tooth lies within this distance of the body's origin
  double reach = 0;

  // Throws std::invalid_argument for flanks that cannot join base and tip.
  static BandTooth2D from(const TrackTooth& tooth);
  // The same outline in the same place (one contact for both)?
  bool same_outline(const BandTooth2D& other) const;
};

// A band gear's notches, notch k centred at angle phase + k pitch.
struct BandGear2D {
  int num_teeth = 0;
  double pitch = 0, phase = 0, outer_radius = 0;
  double half_angle = 0;  // rad, half a notch's angle on the rim
  // notch 0's flanks at phase 0: the upper (v > 0) and the lower
  Vec2 upper_center = Vec2::Zero(), lower_center = Vec2::Zero();
  double upper_start = 0, upper_span = 0, lower_start = 0, lower_span = 0;
  double arc_radius = 0;

  // From a band profile (GearProfile::band, turned or not); throws
  // std::invalid_argument for another profile.
  static BandGear2D from(const GearProfile& profile);
};

// The contacts of `tooth` on a body whose origin is at `origin` and whose x
// and z axes project onto the gear's plane as `x_axis` and `z_axis` (the
// projections as they are: the tooth's centres and tip ends are placed with
// both, the arcs' directions turned with x_axis's direction alone, as Chrono
// does).  At most 3.
void band_tooth_contacts(const BandGear2D& gear, const BandTooth2D& tooth, const Vec2& origin, const Vec2& x_axis,
                         const Vec2& z_axis, ProfileContacts& out);

}  // namespace motive::plugins::tracks
