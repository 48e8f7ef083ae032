// The general narrow phase: shape pairs that contact_geometry.cpp's fast
// paths do not handle (mesh-mesh, hull-hull, round shapes vs meshes and
// hulls, polyhedron edge-edge), through the Flexible Collision Library
// (Pan, Chitta & Manocha, "FCL: a general purpose library for collision and
// proximity queries", ICRA 2012; Debian's libfcl 0.7).
//
// FCL stays behind this header: a shape's collision geometry is an opaque
// FclGeometry built once at finalize (ContactStage::build) and only read
// afterwards, so the pair loop may query it from several threads.  The pose
// of a shape is passed with each query (FCL's geometry + transform overload
// of collide()), not stored in a shared collision object.
#pragma once

#include "contact_geometry.h"

#include <memory>

namespace motive::detail {

struct FclGeometry;

// Builds the collision geometry of a sphere, box, cylinder, capsule, convex
// hull or mesh (null for a plane or a height field).  Throws ModelError
// naming `label` when a convex hull cannot be built (fewer than four
// non-coplanar vertices, or more vertices than the hull builder takes).
std::shared_ptr<const FclGeometry> make_fcl_geometry(const ContactShape& shape, const std::string& label);

// Appends the touching points of A and C (normal from C towards A) found
// through the shapes' FclGeometry (both must be set); at most
// kMaxFclPoints per pair (see contact_fcl.cpp for the reduction).
void fcl_collide(const PlacedShape& a, const PlacedShape& c, std::vector<RawContact>& out);

inline constexpr int kMaxFclPoints = 8;

}  // namespace motive::detail
