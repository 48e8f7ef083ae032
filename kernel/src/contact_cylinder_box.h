// Cylinder against box when no face of the box holds a rim point of the
// cylinder nearest to it (contact_geometry.cpp's cylinder_vs_box covers that
// case): the minimum translation of the separating-axis test, in closed
// form, as one contact, or two where the cylinder's side lies along the box
// (both ends of its stretch over the box, each with the side's depth there).
#pragma once

#include "contact_geometry.h"

#include <vector>

namespace motive::detail {

enum class CylinderBoxResult {
  Apart,      // an axis separates them
  Touching,   // one or two contacts appended to `out`
  Undecided,  // no axis separates them, yet no box edge reaches into the
              // cylinder nor the cylinder's deepest point into the box (a
              // safeguard: the rim-against-edge axes are sampled)
};

// Cylinder A against box C by the separating-axis test over the axes where
// their features meet (contact_cylinder_box.cpp); the axis of least overlap
// (to a micron) is the contact normal (from C towards A), its overlap the
// depth, the point
// midway between the two solids' deepest points along it (or the pair
// above, the first the one at the stretch's lower end along the axis);
// curvature radii the cylinder's radius and the box's contact radius.
CylinderBoxResult cylinder_box_min_translation(const PlacedShape& cyl, const PlacedShape& box,
                                               std::vector<RawContact>& out);

}  // namespace motive::detail
