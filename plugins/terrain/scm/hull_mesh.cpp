#include "hull_mesh.h"

#include <array>
#include <cmath>
#include <vector>

namespace motive::plugins::scm {

std::optional<ContactShape> hull_as_mesh(const ContactShape& hull) {
  const std::vector<Vec3>& v = hull.vertices_S;
  const int n = static_cast<int>(v.size());
  if (n < 4 || n > kMaxHullVertices) return std::nullopt;
  double size = 0;
  for (const Vec3& p : v) size = std::max(size, (p - v[0]).norm());
  const double eps = 1e-9 * std::max(size, 1e-12);
  std::vector<std::array<int, 3>> triangles;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Vec3 normal = (v[j] - v[i]).cross(v[k] - v[i]);
        const double area2 = normal.norm();
        if (!(area2 > eps * size)) continue;  // collinear
        normal /= area2;
        bool above = false, below = false;
        for (int m = 0; m < n && !(above && below); ++m) {
          const double d = normal.dot(v[m] - v[i]);
          above |= d > eps, below |= d < -eps;
        }
        if (above && below) continue;  // the plane cuts the hull: no face
        if (!above && !below) return std::nullopt;  // all coplanar: no volume
        // wound so that the normal points out (every vertex below it)
        if (above) triangles.push_back({i, k, j});
        else triangles.push_back({i, j, k});
      }
  if (triangles.size() < 4) return std::nullopt;
  ContactShape mesh = ContactShape::mesh(v, std::move(triangles));
  mesh.p_BS = hull.p_BS;
  mesh.R_BS = hull.R_BS;
  mesh.contact_radius = hull.contact_radius;
  return mesh;
}

}  // namespace motive::plugins::scm
