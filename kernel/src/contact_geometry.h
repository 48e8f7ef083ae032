// Narrow phase of the contact stage: the touching points of two placed
// shapes.  Hand-written paths for what vehicles need and what has a closed
// form: any shape against a (bounded) plane or a height field, sphere/capsule pairs, the
// vertices of a box, hull or mesh inside a box (which covers box stacking and
// obstacle blocks), and a cylinder (wheel) against a box's faces.  Edge-edge contacts between polyhedra and general
// pairs (mesh-mesh, hull-hull, round shapes vs meshes and hulls) go to FCL
// (contact_fcl.h).
#pragma once

#include "motive/kernel/contact.h"

#include <vector>

namespace motive::detail {

struct FclGeometry;  // contact_fcl.h

// A shape placed in the world: origin p_WS and axes R_WS; `fcl`, the shape's
// collision geometry for the pairs the fast paths do not handle (set by the
// contact stage for the shapes of such pairs, else null).
struct PlacedShape {
  const ContactShape* shape = nullptr;
  Vec3 p_WS = Vec3::Zero();
  Mat3 R_WS = Mat3::Identity();
  const FclGeometry* fcl = nullptr;
};

// One touching point between shape A and shape C.
struct RawContact {
  Vec3 point_W;     // midway between the two surfaces
  Vec3 normal_W;    // unit, from C towards A
  double depth;     // m, > 0
  double radius_A;  // m, curvature radii for the Hertz law (infinity: flat)
  double radius_C;
};

// Radius about the shape's origin that bounds it (infinity for a plane; for
// a height field, its highest node above its x-y plane).
double bounding_radius(const ContactShape& s);
// Whether collide() handles the pair (in either order): every pair but two
// static surfaces (plane, height field).
bool pair_supported(ShapeKind a, ShapeKind c);
// Whether a hand-written fast path handles the pair; the others (and
// polyhedron pairs whose fast path finds no point: crossed edges) go to FCL
// (contact_fcl.h), for which both shapes need their FclGeometry.
bool fast_path_pair(ShapeKind a, ShapeKind c);
bool needs_fcl(ShapeKind a, ShapeKind c);
// Whether the two shapes' bounds overlap (a cheap broad phase).
bool bounds_overlap(const PlacedShape& a, double radius_a, const PlacedShape& c, double radius_c);
// Appends the touching points of A and C to `out` (nothing when apart).
void collide(const PlacedShape& a, const PlacedShape& c, std::vector<RawContact>& out);
// The fast paths alone (bench, tests): nothing for a pair they do not handle.
void collide_fast(const PlacedShape& a, const PlacedShape& c, std::vector<RawContact>& out);

}  // namespace motive::detail
