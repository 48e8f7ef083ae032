#include "sprocket_visual.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace motive::plugins::tracks {

std::vector<Vec2> gear_outline(const GearProfile& profile, double max_step, double tolerance) {
  std::vector<Vec2> out;
  for (const ProfileFeature& f : profile.features()) {
    if (f.kind == ProfileFeature::Kind::Segment) {
      out.push_back(f.a);
      continue;
    }
    // a chord of angle phi strays r (1 - cos(phi / 2)) from its arc
    const double step =
        std::max(max_step, 2 * std::acos(std::clamp(1 - tolerance / std::max(f.radius, 1e-12), -1.0, 1.0)));
    const int n = std::max(2, static_cast<int>(std::ceil(std::abs(f.sweep) / step)));
    for (int i = 0; i < n; ++i) {
      const double a = f.start + f.sweep * i / n;
      out.push_back(f.center + f.radius * Vec2(std::cos(a), std::sin(a)));
    }
  }
  // a feature's end is the next one's start: drop points repeated at joins
  std::vector<Vec2> kept;
  for (const Vec2& p : out)
    if (kept.empty() || (p - kept.back()).norm() > 1e-9) kept.push_back(p);
  while (kept.size() > 1 && (kept.front() - kept.back()).norm() <= 1e-9) kept.pop_back();
  return kept;
}

GearPlateMesh gear_plate_mesh(const GearProfile& profile, double separation, double plate_width) {
  GearPlateMesh m;
  // 15 degrees a step, or more where the chord stays within 1 mm of the
  // arc: the corpus gears in 7 (band) to 15 (double pin) points a tooth
  const std::vector<Vec2> outline = gear_outline(profile, std::numbers::pi / 12, 1e-3);
  const int n = static_cast<int>(outline.size());
  if (n < 3) return m;
  double smallest = outline[0].norm();
  for (const Vec2& p : outline) smallest = std::min(smallest, p.norm());
  const double hub = kGearHubFraction * smallest;
  std::vector<Vec2> inner(outline.size());
  for (int i = 0; i < n; ++i) inner[i] = outline[i] * (hub / std::max(outline[i].norm(), 1e-12));

  // the plates' extents along y: two, or one spanning both when they would overlap
  std::vector<std::array<double, 2>> plates;
  if (separation >= plate_width)
    for (double c : {-0.5 * separation, 0.5 * separation}) plates.push_back({c - 0.5 * plate_width, c + 0.5 * plate_width});
  else
    plates.push_back({-0.5 * (separation + plate_width), 0.5 * (separation + plate_width)});

  // each face its own vertices, so that the viewer's normals keep the edges
  // sharp; (u, v) counter-clockwise is a turn about -y, so a face seen from
  // -y is counter-clockwise in (u, v) order
  auto ring = [&](const std::vector<Vec2>& pts, double y) {
    const int first = static_cast<int>(m.vertices_G.size());
    for (const Vec2& p : pts) m.vertices_G.emplace_back(p.x(), y, p.y());
    return first;
  };
  auto tri = [&](int a, int b, int c) { m.triangles.push_back({a, b, c}); };
  for (const auto& [lo, hi] : plates) {
    // the face towards -y, then towards +y: rings from the hub out
    for (int side = 0; side < 2; ++side) {
      const double y = side == 0 ? lo : hi;
      const int P = ring(outline, y), Q = ring(inner, y);
      for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        if (side == 0) tri(Q + i, P + i, P + j), tri(Q + i, P + j, Q + j);
        else tri(Q + i, P + j, P + i), tri(Q + i, Q + j, P + j);
      }
    }
    // the toothed rim (facing out of the material) and the hub's bore (facing the axis)
    const int Pl = ring(outline, lo), Ph = ring(outline, hi);
    const int Ql = ring(inner, lo), Qh = ring(inner, hi);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      tri(Pl + i, Ph + j, Pl + j), tri(Pl + i, Ph + i, Ph + j);
      tri(Ql + i, Ql + j, Qh + j), tri(Ql + i, Qh + j, Qh + i);
    }
  }
  return m;
}

}  // namespace motive::plugins::tracks
