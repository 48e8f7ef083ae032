// Narrow phase (contact_geometry.h).  Every path reduces to points of A that
// lie inside C, each with the depth and the outward normal of C's nearest
// surface there: the point-sampling that penalty methods use for
// polyhedra-vs-halfspace contact (e.g. Ericson, "Real-Time Collision
// Detection", 2005, sec. 5.2.3 for the box and 5.1.3 for the closest point of
// a box; sec. 5.1.2 for the closest point of a segment).
#include "contact_geometry.h"

#include "contact_cylinder_box.h"
#include "contact_fcl.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motive::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool uses_vertices(ShapeKind k) {
  return k == ShapeKind::Box || k == ShapeKind::ConvexHull || k == ShapeKind::Mesh;
}
bool is_round(ShapeKind k) { return k == ShapeKind::Sphere || k == ShapeKind::Capsule; }

// Calls f(p_W) for each vertex of a polyhedral shape.
template <class F>
void for_each_vertex(const PlacedShape& s, F&& f) {
  const ContactShape& sh = *s.shape;
  if (sh.kind == ShapeKind::Box) {
    for (int i = 0; i < 8; ++i) {
      const Vec3 v((i & 1) ? sh.half_extents.x() : -sh.half_extents.x(),
                   (i & 2) ? sh.half_extents.y() : -sh.half_extents.y(),
                   (i & 4) ? sh.half_extents.z() : -sh.half_extents.z());
      f(Vec3(s.p_WS + s.R_WS * v));
    }
    return;
  }
  for (const Vec3& v : sh.vertices_S) f(Vec3(s.p_WS + s.R_WS * v));
}

// A point p_W of A against the plane shape C (the solid below it).
void point_vs_plane(const Vec3& p_W, double radius_A, const PlacedShape& plane, std::vector<RawContact>& out) {
  const Vec3 n = plane.R_WS.col(2);
  const double depth = -n.dot(p_W - plane.p_WS);
  if (!(depth > 0)) return;
  const Vec3& h = plane.shape->half_extents;
  if (h.z() > 0 && depth > h.z()) return;
  if (h.x() > 0 || h.y() > 0) {
    const Vec3 local = plane.R_WS.transpose() * (p_W - plane.p_WS);
    if ((h.x() > 0 && std::abs(local.x()) > h.x()) || (h.y() > 0 && std::abs(local.y()) > h.y())) return;
  }
  out.push_back({p_W + 0.5 * depth * n, n, depth, radius_A, kInf});
}

// A sphere (centre c, radius r) of A against the plane: its deepest point.
void sphere_vs_plane(const Vec3& c_W, double r, const PlacedShape& plane, std::vector<RawContact>& out) {
  point_vs_plane(c_W - r * plane.R_WS.col(2), r, plane, out);
}

// The surface of a height field above local (x, y): height and unit normal
// (S axes) of the bilinear patch of its cell; false outside the grid.
bool height_field_surface(const ContactShape& hf, double x, double y, double& height, Vec3& normal) {
  const double hx = hf.half_extents.x(), hy = hf.half_extents.y();
  if (!(std::abs(x) <= hx && std::abs(y) <= hy)) return false;
  const double dx = 2 * hx / (hf.columns - 1), dy = 2 * hy / (hf.rows - 1);
  const int ix = std::clamp(static_cast<int>((x + hx) / dx), 0, hf.columns - 2);
  const int iy = std::clamp(static_cast<int>((y + hy) / dy), 0, hf.rows - 2);
  const double u = (x + hx) / dx - ix, v = (y + hy) / dy - iy;
  const double* row0 = hf.heights.data() + static_cast<std::size_t>(iy) * hf.columns + ix;
  const double* row1 = row0 + hf.columns;
  const double h00 = row0[0], h10 = row0[1], h01 = row1[0], h11 = row1[1];
  height = (1 - u) * (1 - v) * h00 + u * (1 - v) * h10 + (1 - u) * v * h01 + u * v * h11;
  const double dhdx = ((1 - v) * (h10 - h00) + v * (h11 - h01)) / dx;
  const double dhdy = ((1 - u) * (h01 - h00) + u * (h11 - h10)) / dy;
  normal = Vec3(-dhdx, -dhdy, 1).normalized();
  return true;
}

// A point p_W of A against a height field C: the vertical depth below the
// surface, projected on the surface normal (exact on a plane).
void point_vs_height_field(const Vec3& p_W, double radius_A, const PlacedShape& hf, std::vector<RawContact>& out) {
  const Vec3 local = hf.R_WS.transpose() * (p_W - hf.p_WS);
  double h;
  Vec3 n_S;
  if (!height_field_surface(*hf.shape, local.x(), local.y(), h, n_S)) return;
  const double depth = (h - local.z()) * n_S.z();
  if (!(depth > 0)) return;
  if (hf.shape->half_extents.z() > 0 && depth > hf.shape->half_extents.z()) return;
  const Vec3 n = hf.R_WS * n_S;
  out.push_back({p_W + 0.5 * depth * n, n, depth, radius_A, kInf});
}

// Cylinder vs plane: the deepest rim point of each end circle (a rigid
// cylinder on a plane touches along a generator line, represented by its two
// ends); standing on an end face, four rim points of that face.
void cylinder_vs_plane(const PlacedShape& cyl, const PlacedShape& plane, std::vector<RawContact>& out) {
  const double r = cyl.shape->radius, h = cyl.shape->half_length;
  const Vec3 n = plane.R_WS.col(2);
  const Vec3 a = cyl.R_WS.col(2);
  const Vec3 down = -(n - n.dot(a) * a);
  const double s = down.norm();
  for (double side : {-1.0, 1.0}) {
    const Vec3 centre = cyl.p_WS + side * h * a;
    if (s > 1e-9) {
      point_vs_plane(centre + (r / s) * down, r, plane, out);
    } else if (side * n.dot(a) < 0) {  // the end face that faces the plane
      for (int k = 0; k < 4; ++k) {
        const Vec3 e = (k & 1 ? -1.0 : 1.0) * cyl.R_WS.col(k < 2 ? 0 : 1);
        point_vs_plane(centre + r * e, kInf, plane, out);
      }
    }
  }
}

// Point p_W against box C: inside, the nearest face gives depth and normal.
void point_in_box(const Vec3& p_W, double radius_A, const PlacedShape& box, double sign,
                  std::vector<RawContact>& out) {
  const Vec3 local = box.R_WS.transpose() * (p_W - box.p_WS);
  const Vec3& h = box.shape->half_extents;
  int axis = -1;
  double depth = kInf;
  for (int i = 0; i < 3; ++i) {
    const double d = h[i] - std::abs(local[i]);
    if (!(d > 0)) return;
    if (d < depth) depth = d, axis = i;
  }
  // outward normal of the box face: from C to A when the box is C (sign 1)
  const Vec3 face = box.R_WS.col(axis) * (local[axis] >= 0 ? 1.0 : -1.0);
  const Vec3 n = sign * face;
  out.push_back({p_W + 0.5 * depth * face, n, depth, sign > 0 ? radius_A : kInf, sign > 0 ? kInf : radius_A});
}

// Sphere of A (centre c, radius r) against box C, or (sign -1) the sphere is
// C's and the box A's.
void sphere_vs_box(const Vec3& c_W, double r, const PlacedShape& box, double sign, std::vector<RawContact>& out) {
  const Vec3 local = box.R_WS.transpose() * (c_W - box.p_WS);
  const Vec3& h = box.shape->half_extents;
  const Vec3 q = local.cwiseMax(-h).cwiseMin(h);
  Vec3 face_local;
  double depth;
  if ((local - q).squaredNorm() > 0) {
    const double d = (local - q).norm();
    depth = r - d;
    face_local = (local - q) / d;
  } else {
    int axis = 0;
    double best = kInf;
    for (int i = 0; i < 3; ++i)
      if (h[i] - std::abs(local[i]) < best) best = h[i] - std::abs(local[i]), axis = i;
    depth = r + best;
    face_local = Vec3::Zero();
    face_local[axis] = local[axis] >= 0 ? 1 : -1;
  }
  if (!(depth > 0)) return;
  const Vec3 face = box.R_WS * face_local;  // outward from the box towards the sphere
  const Vec3 deepest = c_W - r * face;      // the sphere's point inside the box
  out.push_back({deepest + 0.5 * depth * face, sign * face, depth, sign > 0 ? r : kInf, sign > 0 ? kInf : r});
}

// Cylinder A against box C, face by face: for each face, the rim points of
// the end circles deepest along the face's inward normal (as against a
// plane), kept when they lie inside the box with that face the nearest.
// Covers a wheel on a block's top and against its sides; a box edge
// meeting the rim between the end circles is not seen.
// Whether the rim point q_L (box coordinates, computed there: within
// `slack` of the world-frame computation's) is certainly rejected for the
// face (axis, side): outside the box, on the other half, or nearer another
// face, each by more than the slack.
bool surely_rejected(const Vec3& q_L, const Vec3& h, int axis, double side, double slack) {
  if (side * q_L[axis] < -slack) return true;
  const double own = h[axis] - std::abs(q_L[axis]);
  for (int i = 0; i < 3; ++i) {
    const double d = h[i] - std::abs(q_L[i]);
    if (d < -slack || (i != axis && d < own - 2 * slack)) return true;
  }
  return false;
}

void cylinder_vs_box(const PlacedShape& cyl, const PlacedShape& box, std::vector<RawContact>& out) {
  const Vec3& h = box.shape->half_extents;
  const double r = cyl.shape->radius, hl = cyl.shape->half_length;
  const Vec3 a = cyl.R_WS.col(2);
  // the cylinder in box coordinates, for a cheap rejection of each face's
  // rim points before the world-frame computation below decides
  const Vec3 c_L = box.R_WS.transpose() * (cyl.p_WS - box.p_WS);
  const Vec3 a_L = box.R_WS.transpose() * a;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      {
        // the face's rim points in box coordinates: the end circles'
        // deepest points along -n, n = side e_axis
        Vec3 down_L = side * a_L[axis] * a_L;
        down_L[axis] -= side;
        const double s_L = down_L.norm();
        // the two computations differ by rounding: ~1e-16 of the
        // coordinates, and of r / s for the direction down / s (a slack
        // ten thousand times that and more)
        const double slack = 1e-9 * (1 + c_L.lpNorm<Eigen::Infinity>() + hl) + 1e-12 * r / s_L;
        if (s_L > 1e-7 && surely_rejected(c_L - hl * a_L + (r / s_L) * down_L, h, axis, side, slack) &&
            surely_rejected(c_L + hl * a_L + (r / s_L) * down_L, h, axis, side, slack))
          continue;
      }
      // the face's plane (outward normal n through face_W), and on it
      // cylinder_vs_plane's rim points with point_vs_plane's depth, inline
      // (the same operations in the same order, without building a plane
      // shape and a list per face)
      const Vec3 n = side * box.R_WS.col(axis);
      const Vec3 face_W = box.p_WS + side * h[axis] * box.R_WS.col(axis);
      auto rim_point = [&](const Vec3& p, double radius_A) {
        const double depth = -n.dot(p - face_W);
        if (!(depth > 0)) return;
        const Vec3 point_W = p + 0.5 * depth * n;       // as point_vs_plane reports it
        const Vec3 deep = point_W - 0.5 * depth * n;    // the rim point itself
        const Vec3 local = box.R_WS.transpose() * (deep - box.p_WS);
        int nearest = -1;
        double best = std::numeric_limits<double>::infinity();
        bool inside = true;
        for (int i = 0; i < 3; ++i) {
          const double d = h[i] - std::abs(local[i]);
          inside &= d > 0;
          if (d < best) best = d, nearest = i;
        }
        if (inside && nearest == axis && (local[axis] >= 0) == (side > 0))
          out.push_back({deep + 0.5 * best * n, n, best, radius_A, std::numeric_limits<double>::infinity()});
      };
      const Vec3 down = -(n - n.dot(a) * a);
      const double s = down.norm();
      for (double end : {-1.0, 1.0}) {
        const Vec3 centre = cyl.p_WS + end * hl * a;
        if (s > 1e-9) {
          rim_point(centre + (r / s) * down, r);
        } else if (end * n.dot(a) < 0) {  // the end face that faces the plane
          for (int k = 0; k < 4; ++k) {
            const Vec3 e = (k & 1 ? -1.0 : 1.0) * cyl.R_WS.col(k < 2 ? 0 : 1);
            rim_point(centre + r * e, kInf);
          }
        }
      }
    }
}

// Closest point to p on the segment [a, b].
Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (l2 == 0) return a;
  return a + std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) * ab;
}

// Two spheres (or a sphere and a capsule's nearest segment point).
void sphere_vs_sphere(const Vec3& ca, double ra, const Vec3& cc, double rc, std::vector<RawContact>& out) {
  const Vec3 d = ca - cc;
  const double dist = d.norm();
  const double depth = ra + rc - dist;
  if (!(depth > 0) || dist == 0) return;
  const Vec3 n = d / dist;
  out.push_back({ca - (ra - 0.5 * depth) * n, n, depth, ra, rc});
}

void segment(const PlacedShape& s, Vec3& a, Vec3& b) {
  const Vec3 axis = s.R_WS.col(2) * s.shape->half_length;
  a = s.p_WS - axis;
  b = s.p_WS + axis;
  if (s.shape->kind == ShapeKind::Sphere) a = b = s.p_WS;
}

void ordered(const PlacedShape& a, const PlacedShape& c, std::vector<RawContact>& out) {
  const ShapeKind ka = a.shape->kind, kc = c.shape->kind;
  const double ra = a.shape->radius;
  if (kc == ShapeKind::Plane) {
    switch (ka) {
      case ShapeKind::Sphere: sphere_vs_plane(a.p_WS, ra, c, out); return;
      case ShapeKind::Capsule:
        for (double side : {-1.0, 1.0}) sphere_vs_plane(a.p_WS + side * a.shape->half_length * a.R_WS.col(2), ra, c, out);
        return;
      case ShapeKind::Cylinder: cylinder_vs_plane(a, c, out); return;
      default: {
        // the height of every vertex above the plane from its S coordinates
        // (one dot product), the world point only for those below it: most
        // of a tire mesh's vertices are far above the ground
        const Vec3 n = c.R_WS.col(2);
        const Vec3 n_S = a.R_WS.transpose() * n;
        const double h0 = n.dot(a.p_WS - c.p_WS);
        const double r = a.shape->contact_radius;
        if (a.shape->kind == ShapeKind::Box) {
          // no vertex below the plane when the centre is higher than the
          // box's half width along the normal, sum_i h_i |n.u_i| (with a
          // micron to spare for the rounding of each vertex's own depth):
          // a track's shoes near the ground but not on it
          const Vec3& he = a.shape->half_extents;
          const double support = he.x() * std::abs(n_S.x()) + he.y() * std::abs(n_S.y()) + he.z() * std::abs(n_S.z());
          if (h0 - support > 1e-6) return;
          for_each_vertex(a, [&](const Vec3& p) { point_vs_plane(p, r, c, out); });
          return;
        }
        for (const Vec3& v : a.shape->vertices_S)
          if (h0 + n_S.dot(v) < 0) point_vs_plane(a.p_WS + a.R_WS * v, r, c, out);
        return;
      }
    }
  }
  if (kc == ShapeKind::HeightField) {
    // the tangent plane of the surface below the shape's origin places round
    // shapes' and cylinders' deepest points; each is then measured against
    // the surface itself
    const Vec3 local = c.R_WS.transpose() * (a.p_WS - c.p_WS);
    double h;
    Vec3 n_S;
    if (!height_field_surface(*c.shape, local.x(), local.y(), h, n_S)) return;
    const Vec3 n = c.R_WS * n_S;
    auto probe = [&](const Vec3& p, double radius) { point_vs_height_field(p, radius, c, out); };
    switch (ka) {
      case ShapeKind::Sphere: probe(a.p_WS - ra * n, ra); return;
      case ShapeKind::Capsule:
        for (double side : {-1.0, 1.0}) probe(a.p_WS + side * a.shape->half_length * a.R_WS.col(2) - ra * n, ra);
        return;
      case ShapeKind::Cylinder: {
        ContactShape tangent = ContactShape::plane();
        Mat3 R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), n).toRotationMatrix();
        const PlacedShape plane{&tangent, c.p_WS + c.R_WS * Vec3(local.x(), local.y(), h), R};
        thread_local std::vector<RawContact> candidates;
        candidates.clear();
        cylinder_vs_plane(a, plane, candidates);
        // a rim point just above the tangent plane may still be below a
        // curved surface: probe the rim points whatever their plane depth
        for (const RawContact& k : candidates) probe(k.point_W - 0.5 * k.depth * n, ra);
        return;
      }
      default:
        for_each_vertex(a, [&](const Vec3& p) { probe(p, a.shape->contact_radius); });
        return;
    }
  }
  if (is_round(ka) && is_round(kc)) {
    Vec3 a0, a1, c0, c1;
    segment(a, a0, a1);
    segment(c, c0, c1);
    // a sphere against a segment: its closest point (a capsule pair is
    // refused by pair_supported)
    if (ka == ShapeKind::Sphere) sphere_vs_sphere(a0, ra, closest_on_segment(a0, c0, c1), c.shape->radius, out);
    else sphere_vs_sphere(closest_on_segment(c0, a0, a1), ra, c0, c.shape->radius, out);
    return;
  }
  if (kc == ShapeKind::Box) {
    if (is_round(ka)) {
      Vec3 a0, a1;
      segment(a, a0, a1);
      sphere_vs_box(a0, ra, c, 1, out);
      if (ka == ShapeKind::Capsule) sphere_vs_box(a1, ra, c, 1, out);
      return;
    }
    if (ka == ShapeKind::Cylinder) {
      cylinder_vs_box(a, c, out);
      return;
    }
    if (uses_vertices(ka)) {
      for_each_vertex(a, [&](const Vec3& p) { point_in_box(p, a.shape->contact_radius, c, 1, out); });
      // a box's vertices inside the other box as well (the box A and C roles swapped)
      if (ka == ShapeKind::Box)
        for_each_vertex(c, [&](const Vec3& p) { point_in_box(p, c.shape->contact_radius, a, -1, out); });
      return;
    }
  }
}

}  // namespace

double bounding_radius(const ContactShape& s) {
  switch (s.kind) {
    case ShapeKind::Sphere: return s.radius;
    case ShapeKind::Box: return s.half_extents.norm();
    case ShapeKind::Cylinder:
    case ShapeKind::Capsule: return std::hypot(s.radius, s.half_length) + (s.kind == ShapeKind::Capsule ? s.radius : 0);
    case ShapeKind::ConvexHull:
    case ShapeKind::Mesh: {
      double r = 0;
      for (const Vec3& v : s.vertices_S) r = std::max(r, v.norm());
      return r;
    }
    case ShapeKind::Plane: return kInf;
    case ShapeKind::HeightField: {  // the highest node above the x-y plane
      double top = 0;
      for (double h : s.heights) top = std::max(top, h);
      return top;
    }
  }
  return kInf;
}

bool fast_path_pair(ShapeKind a, ShapeKind c) {
  auto one_way = [](ShapeKind x, ShapeKind y) {
    if (y == ShapeKind::Plane || y == ShapeKind::HeightField)
      return x != ShapeKind::Plane && x != ShapeKind::HeightField;
    if (x == ShapeKind::Sphere && is_round(y)) return true;
    if (y == ShapeKind::Box) return is_round(x) || uses_vertices(x) || x == ShapeKind::Cylinder;
    return false;
  };
  return one_way(a, c) || one_way(c, a);
}

namespace {
bool is_surface(ShapeKind k) { return k == ShapeKind::Plane || k == ShapeKind::HeightField; }
// fast-path pairs that can miss a contact: a polyhedron's or a cylinder's
// edge across a box's edge or face finds no vertex or rim point inside
bool fcl_fallback_pair(ShapeKind a, ShapeKind c) {
  auto one_way = [](ShapeKind x, ShapeKind y) {
    return y == ShapeKind::Box && (uses_vertices(x) || x == ShapeKind::Cylinder);
  };
  return one_way(a, c) || one_way(c, a);
}
}  // namespace

bool pair_supported(ShapeKind a, ShapeKind c) { return !(is_surface(a) && is_surface(c)); }

bool needs_fcl(ShapeKind a, ShapeKind c) {
  if (is_surface(a) || is_surface(c)) return false;
  return !fast_path_pair(a, c) || fcl_fallback_pair(a, c);
}

bool bounds_overlap(const PlacedShape& a, double radius_a, const PlacedShape& c, double radius_c) {
  auto vs_plane = [](const PlacedShape& plane, double plane_bound, const PlacedShape& x, double r) {
    // a height field reaches up to its bound above its x-y plane
    const double top = plane.shape->kind == ShapeKind::HeightField ? plane_bound : 0.0;
    return plane.R_WS.col(2).dot(x.p_WS - plane.p_WS) < r + top;
  };
  auto is_surface = [](const PlacedShape& s) {
    return s.shape->kind == ShapeKind::Plane || s.shape->kind == ShapeKind::HeightField;
  };
  if (is_surface(c)) return vs_plane(c, radius_c, a, radius_a);
  if (is_surface(a)) return vs_plane(a, radius_a, c, radius_c);
  return (a.p_WS - c.p_WS).squaredNorm() < (radius_a + radius_c) * (radius_a + radius_c);
}

namespace {
// Whether an axis separates a cylinder and a box: the separating-axis test
// (Ericson, "Real-Time Collision Detection", 2005, sec. 5.2.1) on the box's
// three face normals, the cylinder's axis and the direction from the axis to
// the box's centre, with each shape's support (half width) along the axis:
// the box's sum_i h_i |d.u_i|, the cylinder's h |d.a| + r sqrt(1 - (d.a)^2).
// Only ever true for shapes apart, so it may skip the narrow phase (and its
// FCL fallback) without changing a contact: a wheel's bounding sphere meets
// many track shoes it does not touch.
bool cylinder_box_apart(const PlacedShape& cyl, const PlacedShape& box) {
  const double r = cyl.shape->radius, hl = cyl.shape->half_length;
  const Vec3& h = box.shape->half_extents;
  const Vec3 a = cyl.R_WS.col(2);
  const Vec3 d = box.p_WS - cyl.p_WS;
  auto apart_along = [&](const Vec3& u) {  // u unit
    const double ua = std::abs(u.dot(a));
    const double cyl_half = hl * ua + r * std::sqrt(std::max(0.0, 1 - ua * ua));
    const double box_half = h.x() * std::abs(u.dot(box.R_WS.col(0))) + h.y() * std::abs(u.dot(box.R_WS.col(1))) +
                            h.z() * std::abs(u.dot(box.R_WS.col(2)));
    return std::abs(u.dot(d)) > cyl_half + box_half;
  };
  if (apart_along(a)) return true;
  for (int i = 0; i < 3; ++i)
    if (apart_along(box.R_WS.col(i))) return true;
  const Vec3 radial = d - d.dot(a) * a;
  const double n = radial.norm();
  return n > 1e-12 && apart_along(radial / n);
}
}  // namespace

void collide(const PlacedShape& a, const PlacedShape& c, std::vector<RawContact>& out) {
  const ShapeKind ka = a.shape->kind, kc = c.shape->kind;
  if ((ka == ShapeKind::Cylinder && kc == ShapeKind::Box && cylinder_box_apart(a, c)) ||
      (ka == ShapeKind::Box && kc == ShapeKind::Cylinder && cylinder_box_apart(c, a)))
    return;
  if (!fast_path_pair(ka, kc)) {
    if (a.fcl && c.fcl) fcl_collide(a, c, out);
    return;
  }
  const std::size_t before = out.size();
  collide_fast(a, c, out);
  if (out.size() != before) return;
  // a cylinder and a box with no rim point in a face: the separating-axis
  // test's minimum translation, the general solver only where it cannot
  // decide (contact_cylinder_box.h)
  if (ka == ShapeKind::Cylinder && kc == ShapeKind::Box) {
    if (cylinder_box_min_translation(a, c, out) != CylinderBoxResult::Undecided) return;
  } else if (ka == ShapeKind::Box && kc == ShapeKind::Cylinder) {
    const CylinderBoxResult result = cylinder_box_min_translation(c, a, out);
    if (result == CylinderBoxResult::Touching)
      for (std::size_t k = before; k < out.size(); ++k) {
        out[k].normal_W = -out[k].normal_W;
        std::swap(out[k].radius_A, out[k].radius_C);
      }
    if (result != CylinderBoxResult::Undecided) return;
  }
  if (a.fcl && c.fcl && fcl_fallback_pair(ka, kc)) fcl_collide(a, c, out);
}

void collide_fast(const PlacedShape& a, const PlacedShape& c, std::vector<RawContact>& out) {
  const ShapeKind ka = a.shape->kind, kc = c.shape->kind;
  // canonical order: the plane second; a box second against a non-box;
  // a sphere first against a capsule
  const bool swap = ka == ShapeKind::Plane || ka == ShapeKind::HeightField || (ka == ShapeKind::Box && kc != ShapeKind::Box && kc != ShapeKind::Plane) ||
                    (ka == ShapeKind::Capsule && kc == ShapeKind::Sphere);
  if (!swap) {
    ordered(a, c, out);
    return;
  }
  const std::size_t first = out.size();
  ordered(c, a, out);
  for (std::size_t i = first; i < out.size(); ++i) {
    out[i].normal_W = -out[i].normal_W;
    std::swap(out[i].radius_A, out[i].radius_C);
  }
}

}  // namespace motive::detail
