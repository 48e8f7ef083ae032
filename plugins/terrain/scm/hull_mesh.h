// A convex hull shape as the closed triangle mesh of its boundary, so that the
// soil's vertical rays (vertical_ray.h, closed meshes) reach hulls too: the
// faces are the planes through three vertices with every other vertex on
// their inner side (brute force, O(n^4), done once per shape; hulls of more
// than kMaxHullVertices are refused).  Coplanar vertices give overlapping
// triangles in the face's plane, harmless to a ray's entry and exit heights.
#pragma once

#include "motive/kernel/contact.h"

#include <optional>

namespace motive::plugins::scm {

inline constexpr int kMaxHullVertices = 64;

// The hull's boundary as a mesh with the hull's pose in its body (p_BS,
// R_BS); none when it has more than kMaxHullVertices vertices or no volume.
std::optional<ContactShape> hull_as_mesh(const ContactShape& hull);

}  // namespace motive::plugins::scm
