// The outline of a band track's tooth (TrackTooth, plugin_api/subsystem.h):
// what SprocketBand's contact tests against the gear's notches
// (sprocket_common.cpp) and what the replay draws (track_common.cpp).
#pragma once

#include "motive/plugin_api/subsystem.h"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace motive::plugins::tracks {

// Points along a band tooth's outline, in its body's frame: for each side
// (+x first, then -x) the flank from base to tip, flank_points + 1 points
// along its arc (the flanks bulge outwards, their centres inside the tooth:
// Chrono's ChTrackShoeBand tooth), then the tip's middle.
inline std::vector<Vec3> tooth_outline(const TrackTooth& t, int flank_points) {
  using V2 = Eigen::Vector2d;
  std::vector<Vec3> out;
  const Vec3& o = t.base_center_B;
  auto at = [&](double x, double z) { return Vec3(o.x() + x, o.y(), o.z() + z); };
  for (double side : {1.0, -1.0}) {
    const V2 base(side * t.base_length / 2, 0), tip(side * t.tip_length / 2, t.height);
    const V2 m = (base + tip) / 2;
    const double half = (tip - base).norm() / 2;
    V2 perp(-(tip - base).y(), (tip - base).x());
    perp.normalize();
    if (perp.x() * side > 0) perp = -perp;  // the centre towards the tooth's inside
    const bool arc = t.arc_radius > half;
    const V2 c = arc ? V2(m + std::sqrt(t.arc_radius * t.arc_radius - half * half) * perp) : m;
    for (int i = 0; i <= flank_points; ++i) {
      const double s = static_cast<double>(i) / flank_points;
      V2 p = base + s * (tip - base);
      if (arc) p = c + t.arc_radius * (p - c).normalized();
      out.push_back(at(p.x(), p.y()));
    }
  }
  out.push_back(at(0, t.height));
  return out;
}

}  // namespace motive::plugins::tracks
