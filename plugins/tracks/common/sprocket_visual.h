// A sprocket's gear plates as a mesh for display, built from the tooth
// profile its contact uses (GearProfile, sprocket_profile.h): the profile's
// arcs and segments sampled into an outline, each plate the ring between
// that outline and a hub circle, extruded over the plate's width, one plate
// a side of the gear's mid-plane at +-separation/2 (one plate when the
// separation is under a plate's width).  Chrono draws the profile as two
// lines at +-separation/2 (ChSprocket::AddVisualizationAssets) and the
// gears of its M113 double-pin and Marder models as such rings, 0.03 m
// thick around a 0.15 m hub (ChSprocket::CreateVisualizationMesh, release
// 9/10); the JSON files give neither, so Motive draws those.
//
// Frame: the gear body's G, the profile's (u, v) = (x, z), the axis y.
#pragma once

#include "sprocket_profile.h"

#include "motive/kernel/types.h"

#include <array>
#include <vector>

namespace motive::plugins::tracks {

// Chrono's M113 gear plates (CreateVisualizationMesh(0.15, 0.03, ...)):
// 0.03 m thick; the hub's radius a fraction of the root's (0.15 m in the
// M113's 0.211 m single-pin root circle).
inline constexpr double kGearPlateWidth = 0.03;    // m
inline constexpr double kGearHubFraction = 0.7;    // of the outline's smallest radius

struct GearPlateMesh {
  std::vector<Vec3> vertices_G;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

// The outline of `profile`, counter-clockwise in (u, v): each feature's
// start point, and an arc's points `max_step` rad apart about its centre,
// or further while a chord stays within `tolerance` (m) of the arc (two
// chords an arc at least).
std::vector<Vec2> gear_outline(const GearProfile& profile, double max_step, double tolerance);

// The plates of a gear whose profile is `profile`, `separation` apart
// (their mid-planes at y = +-separation/2), each `plate_width` thick.
GearPlateMesh gear_plate_mesh(const GearProfile& profile, double separation, double plate_width = kGearPlateWidth);

}  // namespace motive::plugins::tracks
