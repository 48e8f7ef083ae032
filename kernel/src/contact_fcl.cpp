// FCL adapter (contact_fcl.h).  What FCL 0.7 gives, as measured (probes
// while writing this; the conventions are pinned by
// tests/kernel/test_contact_fcl.cpp through collide()):
//   - primitive/convex pairs (GJK/EPA of libccd, box-box by ODE's dBoxBox):
//     normal from o1 to o2, depth > 0.  GST_LIBCCD is used: FCL 0.7's
//     GST_INDEP EPA returns a negative depth for Convex pairs and a wrong
//     normal for crossed box edges.
//   - a shape against a BVH mesh (one GJK/EPA query per overlapping
//     triangle): normal out of the mesh triangle whichever of the two is o1,
//     depth negative for spheres; for capsules and cylinders the EPA result
//     against a (flat) triangle is wrong (a 0.01 m overlap reported as
//     0.05 m with the normal 80 degrees off), so only FCL's list of
//     overlapping triangles is used.  The triangle index is in b1 or b2.
//   - mesh-mesh (triangle-triangle intersection): depth and points right for
//     shallow overlaps, wrong past a triangle's edge (a box 0.3 m into a
//     0.2 m plate reports 0.9 m); again only the overlapping triangles are
//     used, except for crossed edges (below).
//
// Contact points, in the spirit of the fast paths (points of one shape inside
// the other, each with the depth and outward normal of the nearest face; the
// penalty point sampling of Ericson, "Real-Time Collision Detection", 2005,
// sec. 5.2.3, with the closest-point routines of sec. 5.1.2 and 5.1.5):
//   - two convex polyhedra (box, hull): the vertices of each inside the other
//     (the other's face planes); when none is inside (crossed edges), FCL's
//     single EPA point;
//   - a mesh against a polyhedron: the vertices of the overlapping triangles
//     of each side (against a convex side: the mesh's triangles near its
//     bounding sphere, and every vertex and face of the convex) that lie behind
//     the nearest of the other side's overlapping triangles whose normal
//     prism holds them and, against a mesh, behind the mesh's nearest
//     triangle overall (FCL distance query), depth the smaller of the two
//     distances; when none is, FCL's triangle-pair points while shallower
//     than kMaxEdgeDepth of the smaller shape;
//   - a sphere or capsule against a mesh: per overlapping triangle, the
//     closest point to the sphere centre (capsule: its two end spheres, and
//     the segment point closest to the triangle when that is deeper);
//   - a cylinder against a mesh: per overlapping triangle, the rim points of
//     the end circles deepest along its inward normal (as contact_geometry's
//     cylinder vs plane), each measured against the nearest overlapping
//     triangle whose prism holds it; a mesh edge meeting the cylinder's side
//     between the end circles is not seen (as in cylinder vs box);
//   - round shapes against each other or a hull: FCL's GJK/EPA point.
// Reduction (at most kMaxFclPoints): candidates sorted by depth; a candidate
// within the pair's merge distance (the radius of a sphere or capsule, else
// 1e-3 of the smaller shape's size) of a deeper kept one with a normal within
// 45 degrees of it is the same contact (a sphere on a fine mesh overlaps
// several triangles around one point, their normals up to ~30 degrees apart
// at a depth of a quarter of its radius: one force, not one per triangle; a
// sphere in a groove keeps one point per flank; a vertex found through two
// triangles is one point); beyond kMaxFclPoints the deepest is kept and then
// repeatedly the candidate farthest from those kept (a spread that keeps a
// face contact's corners), the contact reduction of Gregorius, "Robust
// Contact Creation for Physics Simulations", GDC 2015.
//
// Cost: FCL allocates inside each query (its result vectors, libccd's EPA
// polytope), so pairs through FCL are not allocation-free per step as the
// fast paths are.
#include "contact_fcl.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace motive::detail {

using Triangle = std::array<int, 3>;

struct FclGeometry {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  ShapeKind kind = ShapeKind::Sphere;
  bool is_mesh = false;    // a BVH (triangle soup with outward winding)
  bool is_convex = false;  // box or hull: vertices and faces bound a convex solid
  // box, hull and mesh: vertices and outward triangles (S frame)
  std::vector<Vec3> vertices_S;
  std::vector<Triangle> triangles;
  std::vector<Vec3> normals_S;  // unit outward normal per triangle
  bool closed = false;          // mesh: every edge shared by two triangles
  double round_radius = 0;      // sphere, capsule, cylinder: the radius; else 0
  double contact_radius = 0.1;  // ContactShape::contact_radius
  double size = 0;              // bounding radius
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSameNormalCos = 0.7;  // ~45 degrees
// FCL's mesh-pair (edge crossing) depths beyond this fraction of the smaller
// shape's bounding radius are not used
constexpr double kMaxEdgeDepth = 0.05;

bool is_polyhedron(const FclGeometry& g) { return g.is_mesh || g.is_convex; }

void compute_normals(FclGeometry& g) {
  g.normals_S.clear();
  for (const Triangle& t : g.triangles) {
    const Vec3 n = (g.vertices_S[t[1]] - g.vertices_S[t[0]]).cross(g.vertices_S[t[2]] - g.vertices_S[t[0]]);
    const double l = n.norm();
    g.normals_S.push_back(l > 0 ? Vec3(n / l) : Vec3::Zero());
  }
}

// The eight corners and twelve outward triangles of a box.
void box_polyhedron(const Vec3& h, FclGeometry& g) {
  for (int i = 0; i < 8; ++i)
    g.vertices_S.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  g.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
}

// Convex hull by enumeration of supporting planes: every plane through three
// points with all points on one side is a face plane; its points, ordered
// about their centroid, are fanned into triangles.  O(n^4) worst case, done
// once at finalize, hence the vertex limit.
constexpr std::size_t kMaxHullVertices = 256;

void convex_hull(const std::vector<Vec3>& points, double size, const std::string& label, FclGeometry& g) {
  const std::size_t n = points.size();
  if (n > kMaxHullVertices)
    throw ModelError(label + ": a convex hull in contact with a shape other than a plane or height field takes at most " +
                     std::to_string(kMaxHullVertices) + " vertices, got " + std::to_string(n));
  const double eps = 1e-9 * std::max(size, 1e-12);
  std::vector<std::pair<Vec3, double>> planes;  // outward unit normal, offset
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 nrm = (points[j] - points[i]).cross(points[k] - points[i]);
        const double l = nrm.norm();
        if (!(l > eps * size)) continue;
        nrm /= l;
        bool above = false, below = false;
        for (std::size_t m = 0; m < n && !(above && below); ++m) {
          const double s = nrm.dot(points[m] - points[i]);
          above |= s > eps * 10, below |= s < -eps * 10;
        }
        if (above && below) continue;
        if (above) nrm = -nrm;
        const double d = nrm.dot(points[i]);
        bool known = false;
        for (const auto& [pn, pd] : planes) known |= pn.dot(nrm) > 1 - 1e-9 && std::abs(pd - d) < eps * 10;
        if (!known) planes.emplace_back(nrm, d);
      }
  if (planes.size() < 4) throw ModelError(label + ": the convex hull's vertices do not span a volume");
  std::vector<int> index(n, -1);
  for (const auto& [nrm, d] : planes) {
    std::vector<int> on;
    for (std::size_t m = 0; m < n; ++m)
      if (std::abs(nrm.dot(points[m]) - d) < eps * 10) on.push_back(static_cast<int>(m));
    // drop duplicates of a point
    std::vector<int> face;
    for (int m : on) {
      bool dup = false;
      for (int f : face) dup |= (points[m] - points[f]).norm() < eps * 10;
      if (!dup) face.push_back(m);
    }
    if (face.size() < 3) continue;
    Vec3 centre = Vec3::Zero();
    for (int m : face) centre += points[m];
    centre /= static_cast<double>(face.size());
    const Vec3 u = (points[face[0]] - centre).normalized(), v = nrm.cross(u);
    std::sort(face.begin(), face.end(), [&](int p, int q) {
      return std::atan2(v.dot(points[p] - centre), u.dot(points[p] - centre)) <
             std::atan2(v.dot(points[q] - centre), u.dot(points[q] - centre));
    });
    for (int m : face)
      if (index[m] < 0) index[m] = static_cast<int>(g.vertices_S.size()), g.vertices_S.push_back(points[m]);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      g.triangles.push_back({index[face[0]], index[face[k]], index[face[k + 1]]});
  }
}

// A closed mesh wound inwards (negative enclosed volume) is turned outwards.
void orient_outwards(FclGeometry& g) {
  double volume6 = 0;
  for (const Triangle& t : g.triangles)
    volume6 += g.vertices_S[t[0]].dot(g.vertices_S[t[1]].cross(g.vertices_S[t[2]]));
  if (volume6 < 0)
    for (Triangle& t : g.triangles) std::swap(t[1], t[2]);
}

fcl::Transform3d transform_of(const PlacedShape& s) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = s.R_WS;
  X.translation() = s.p_WS;
  return X;
}

// Vertex p_W against the outward triangles `faces` of polyhedron `body`
// (world placement `placed`): convex: inside every face plane; mesh: behind
// the nearest face whose normal prism holds p.  Returns the depth (0 when
// outside) and the face's outward normal in W.
double vertex_depth(const Vec3& p_W, const PlacedShape& placed, const FclGeometry& body, const std::vector<int>& faces,
                    Vec3& normal_W) {
  const Vec3 p = placed.R_WS.transpose() * (p_W - placed.p_WS);
  double best = kInf, best_s = 0;
  int best_face = -1;
  for (int f : faces) {
    const Triangle& t = body.triangles[f];
    const Vec3& n = body.normals_S[f];
    const Vec3& t0 = body.vertices_S[t[0]];
    const double s = n.dot(p - t0);
    if (body.is_convex) {
      if (!(s < 0)) return 0;
      if (-s < best) best = -s, best_face = f, best_s = s;
      continue;
    }
    if (std::abs(s) >= best) continue;  // not nearer than a face found already
    // the projection of p inside the triangle (edges included)
    const Vec3 q = p - s * n;
    const Vec3 &t1 = body.vertices_S[t[1]], &t2 = body.vertices_S[t[2]];
    const double tol = -1e-12;
    if (n.dot((t1 - t0).cross(q - t0)) < tol || n.dot((t2 - t1).cross(q - t1)) < tol ||
        n.dot((t0 - t2).cross(q - t2)) < tol)
      continue;
    best = std::abs(s), best_face = f, best_s = s;
  }
  if (best_face < 0 || !(best_s < 0)) return 0;
  normal_W = placed.R_WS * body.normals_S[best_face];
  return -best_s;
}

// Closest point of triangle (a, b, c) to p (defined below).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// The triangles of mesh `g` whose bounding boxes (the OBBs of FCL's OBBRSS
// tree) come within `radius` of `centre_S` (mesh frame), appended to `faces`
// in tree order.  A descent of the prebuilt tree with a sphere: FCL's own
// shape-vs-mesh query refits an OBBRSS around the shape on every call (an
// eigen decomposition) and runs GJK per triangle, where the exact
// per-triangle tests below are cheaper.
void triangles_near(const FclGeometry& g, const Vec3& centre_S, double radius, std::vector<int>& faces) {
  const auto& bvh = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*g.geometry);
  thread_local std::vector<int> stack;
  stack.assign(1, 0);
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    const fcl::BVNode<fcl::OBBRSSd>& node = bvh.getBV(id);
    const fcl::OBBd& box = node.bv.obb;
    const Vec3 local = box.axis.transpose() * (centre_S - box.To);
    const Vec3 outside = (local.cwiseAbs() - box.extent).cwiseMax(0.0);
    if (outside.squaredNorm() > radius * radius) continue;
    if (node.isLeaf()) {
      faces.push_back(node.primitiveId());
    } else {
      stack.push_back(node.rightChild());
      stack.push_back(node.leftChild());
    }
  }
}

// Whether p_W, behind some overlapping triangle of mesh Y at distance
// `limit`, is inside Y: the triangle of all Y's nearest to p (it lies within
// `limit`) has p behind it.  Without this, a vertex behind an overlapping
// face but beyond one of Y's faces that overlaps nothing (two boxes side by
// side, a corner of one grazing the other) reads as deep inside.  Returns
// the distance to that nearest triangle (0 when outside).
double inside_mesh_depth(const Vec3& p_W, double limit, const PlacedShape& y, const FclGeometry& gy) {
  const Vec3 p = y.R_WS.transpose() * (p_W - y.p_WS);
  thread_local std::vector<int> near;
  near.clear();
  triangles_near(gy, p, limit * (1 + 1e-9), near);
  double best = kInf;
  int nearest = -1;
  Vec3 nearest_q = Vec3::Zero();
  for (int t : near) {
    const Triangle& tri = gy.triangles[t];
    const Vec3 q = closest_on_triangle(p, gy.vertices_S[tri[0]], gy.vertices_S[tri[1]], gy.vertices_S[tri[2]]);
    const double d2 = (p - q).squaredNorm();
    // on a shared edge or vertex, the face p is most in front of decides
    const bool tie = nearest >= 0 && std::abs(d2 - best) <= 1e-18 * (1 + best);
    if (d2 < best && !tie) best = d2, nearest = t, nearest_q = q;
    else if (tie && gy.normals_S[t].dot(p - q) > gy.normals_S[nearest].dot(p - nearest_q)) nearest = t, nearest_q = q;
  }
  if (nearest < 0 || !(gy.normals_S[nearest].dot(p - nearest_q) < 0)) return 0;
  return std::sqrt(best);
}

// The vertices `vertices` of X inside Y (faces `faces`); sign +1 when X is A,
// -1 when X is C (the normal then is Y's outward one reversed).
void vertices_inside(const PlacedShape& x, const FclGeometry& gx, const std::vector<int>& vertices,
                     const PlacedShape& y, const FclGeometry& gy, const std::vector<int>& faces, double sign,
                     std::vector<RawContact>& out) {
  // a closed mesh holds no point outside its outer box (an open surface,
  // terrain, is solid below however far)
  const fcl::OBBd* root = nullptr;
  if (gy.is_mesh && gy.closed) root = &static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*gy.geometry).getBV(0).bv.obb;
  for (int v : vertices) {
    const Vec3 p_W = x.p_WS + x.R_WS * gx.vertices_S[v];
    if (root) {
      const Vec3 local = root->axis.transpose() * (y.R_WS.transpose() * (p_W - y.p_WS) - root->To);
      if ((local.cwiseAbs() - root->extent).maxCoeff() > 0) continue;
    }
    Vec3 face_W;
    double depth = vertex_depth(p_W, y, gy, faces, face_W);
    if (!(depth > 0)) continue;
    if (gy.is_mesh) depth = std::min(depth, inside_mesh_depth(p_W, depth, y, gy));
    if (!(depth > 0)) continue;
    const double r_vertex = gx.contact_radius;
    out.push_back({p_W + 0.5 * depth * face_W, sign * face_W, depth, sign > 0 ? r_vertex : kInf,
                   sign > 0 ? kInf : r_vertex});
  }
}

// v = 0, 1, ..., n - 1 (keeping v's capacity)
void all_of(std::size_t n, std::vector<int>& v) {
  v.resize(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
}

// One FCL contact (point, normal, penetration depth), converted to a
// RawContact (normal C -> A) when it is usable.
void fcl_point(const FclGeometry& ga, const FclGeometry& gc, const Vec3& pos, const Vec3& normal, double penetration,
               std::vector<RawContact>& out) {
  const bool mesh_shape = ga.is_mesh != gc.is_mesh;
  // a shape vs a mesh: FCL's normal leaves the mesh; otherwise o1 (A) -> o2 (C)
  const double sign = mesh_shape ? (gc.is_mesh ? 1.0 : -1.0) : -1.0;
  const double ra = ga.round_radius > 0 ? ga.round_radius : (ga.is_mesh ? kInf : ga.contact_radius);
  const double rc = gc.round_radius > 0 ? gc.round_radius : (gc.is_mesh ? kInf : gc.contact_radius);
  const double depth = std::abs(penetration);
  const double l = normal.norm();
  if (!(depth > 0) || !(l > 0) || !std::isfinite(depth) || depth > 2 * std::min(ga.size, gc.size)) return;
  const Vec3 n = sign * normal / l;
  // against a mesh FCL's point lies on the triangle: move it half-way
  Vec3 p = pos;
  if (mesh_shape) p += (gc.is_mesh ? -0.5 : 0.5) * depth * n;
  out.push_back({p, n, depth, ra, rc});
}

// FCL's contacts of the pair, converted to RawContact (normal C -> A).
void fcl_points(const FclGeometry& ga, const FclGeometry& gc, const fcl::CollisionResultd& result, std::vector<RawContact>& out) {
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& k = result.getContact(i);
    fcl_point(ga, gc, k.pos, k.normal, k.penetration_depth, out);
  }
}

// Two primitive shapes (sphere, capsule, cylinder, box) through FCL's libccd
// solver directly: what fcl::collide computes for them with one contact
// asked (its shape-shape traversal calls this very shapeIntersect, with the
// request's GJK tolerance, and keeps the deepest of the points it returns),
// without the dispatch, the traversal node and the result's allocations.
// False when a shape is not a primitive (the caller then asks fcl::collide).
// True when the shapes intersect (`contacts` may hold a point either way:
// libccd's solver appends one before it knows).
template <class Shape1>
bool primitive_intersect_with(const Shape1& s1, const fcl::Transform3d& tf1, const FclGeometry& g2,
                              const fcl::Transform3d& tf2, std::vector<fcl::ContactPoint<double>>& contacts) {
  static const double tolerance = fcl::CollisionRequestd().gjk_tolerance;
  fcl::detail::GJKSolver_libccd<double> solver;
  solver.collision_tolerance = tolerance;
  const fcl::CollisionGeometryd* o2 = g2.geometry.get();
  switch (g2.kind) {
    case ShapeKind::Sphere: return solver.shapeIntersect(s1, tf1, *static_cast<const fcl::Sphered*>(o2), tf2, &contacts);
    case ShapeKind::Capsule: return solver.shapeIntersect(s1, tf1, *static_cast<const fcl::Capsuled*>(o2), tf2, &contacts);
    case ShapeKind::Cylinder: return solver.shapeIntersect(s1, tf1, *static_cast<const fcl::Cylinderd*>(o2), tf2, &contacts);
    case ShapeKind::Box: return solver.shapeIntersect(s1, tf1, *static_cast<const fcl::Boxd*>(o2), tf2, &contacts);
    default: return false;  // not reached: primitive_intersect checks the kinds
  }
}

bool primitive_intersect(const PlacedShape& a, const FclGeometry& ga, const PlacedShape& c, const FclGeometry& gc,
                         std::vector<RawContact>& out) {
  auto primitive = [](ShapeKind k) {
    return k == ShapeKind::Sphere || k == ShapeKind::Capsule || k == ShapeKind::Cylinder || k == ShapeKind::Box;
  };
  if (!primitive(ga.kind) || !primitive(gc.kind)) return false;
  thread_local std::vector<fcl::ContactPoint<double>> contacts;  // keeps its capacity
  contacts.clear();
  const fcl::Transform3d tf1 = transform_of(a), tf2 = transform_of(c);
  const fcl::CollisionGeometryd* o1 = ga.geometry.get();
  bool touching = false;
  switch (ga.kind) {
    case ShapeKind::Sphere: touching = primitive_intersect_with(*static_cast<const fcl::Sphered*>(o1), tf1, gc, tf2, contacts); break;
    case ShapeKind::Capsule: touching = primitive_intersect_with(*static_cast<const fcl::Capsuled*>(o1), tf1, gc, tf2, contacts); break;
    case ShapeKind::Cylinder: touching = primitive_intersect_with(*static_cast<const fcl::Cylinderd*>(o1), tf1, gc, tf2, contacts); break;
    default: touching = primitive_intersect_with(*static_cast<const fcl::Boxd*>(o1), tf1, gc, tf2, contacts); break;
  }
  if (!touching || contacts.empty()) return true;
  // one contact asked: the deepest, as FCL's traversal keeps it
  if (contacts.size() > 1)
    std::partial_sort(contacts.begin(), contacts.begin() + 1, contacts.end(),
                      [](const fcl::ContactPoint<double>& x, const fcl::ContactPoint<double>& y) {
                        return x.penetration_depth > y.penetration_depth;
                      });
  fcl_point(ga, gc, contacts[0].pos, contacts[0].normal, contacts[0].penetration_depth, out);
  return true;
}

// The triangles of a mesh side that FCL found overlapping (its index is in
// b1 or b2; for a mesh-mesh pair b1 is o1's).
void overlapping_triangles(const fcl::CollisionResultd& result, bool first, bool mesh_mesh, std::vector<int>& faces) {
  faces.clear();
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& k = result.getContact(i);
    int t = mesh_mesh ? (first ? k.b1 : k.b2) : (k.b1 >= 0 ? k.b1 : k.b2);
    if (t >= 0) faces.push_back(t);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
}

// The vertices of `faces`, each once, in order of first appearance.
void vertices_of(const FclGeometry& g, const std::vector<int>& faces, std::vector<int>& vertices) {
  thread_local std::vector<unsigned char> seen;
  seen.assign(g.vertices_S.size(), 0);
  vertices.clear();
  for (int f : faces)
    for (int v : g.triangles[f])
      if (!seen[v]) seen[v] = 1, vertices.push_back(v);
}

// Closest point of triangle (a, b, c) to p: Ericson, "Real-Time Collision
// Detection", 2005, sec. 5.1.5 (Voronoi regions of vertices, edges, face).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  return l2 > 0 ? Vec3(a + std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) * ab) : a;
}

// A sphere (centre s, radius r, mesh frame) against one triangle: depth and
// normal out of the triangle from its closest point; a centre behind the
// face with its projection on the face is pushed out along the face normal.
bool sphere_vs_triangle(const Vec3& s, double r, const Vec3& t0, const Vec3& t1, const Vec3& t2, const Vec3& n,
                        double& depth, Vec3& normal) {
  const Vec3 q = closest_on_triangle(s, t0, t1, t2);
  const double side = n.dot(s - t0), d = (s - q).norm();
  if (side > 0 && d > 1e-12 * r) depth = r - d, normal = (s - q) / d;
  else if (d <= std::abs(side) + 1e-12 * r) depth = r - side, normal = n;
  else return false;
  return depth > 0;
}

// Round shape X (sphere, capsule: spheres along its segment; cylinder: the
// rim points of its end circles deepest along each face's inward normal, as
// in contact_geometry.cpp's cylinder vs plane) against the overlapping
// triangles `faces` of mesh Y; sign +1 when X is A.  A capsule is tested at
// its segment's ends and at the segment point closest to each triangle
// (alternating projections between the two convex sets).
void round_vs_mesh(const PlacedShape& x, const FclGeometry& gx, const PlacedShape& y, const FclGeometry& gy,
                   const std::vector<int>& faces, double sign, std::vector<RawContact>& out) {
  const ContactShape& sh = *x.shape;
  const double r = gx.round_radius;
  const Mat3 R_YW = y.R_WS.transpose();
  const Vec3 centre = R_YW * (x.p_WS - y.p_WS), axis = R_YW * x.R_WS.col(2);
  const double h = sh.kind == ShapeKind::Sphere ? 0.0 : sh.half_length;
  const Vec3 e0 = centre - h * axis, e1 = centre + h * axis;
  auto emit = [&](const Vec3& deep_S, const Vec3& n_S, double depth, double radius_x) {
    const Vec3 n_W = y.R_WS * n_S;
    const Vec3 p_W = y.p_WS + y.R_WS * (deep_S + 0.5 * depth * n_S);
    out.push_back({p_W, sign * n_W, depth, sign > 0 ? radius_x : kInf, sign > 0 ? kInf : radius_x});
  };
  // rim points already measured (coplanar triangles give the same ones)
  thread_local std::vector<Vec3> rim_seen;
  rim_seen.clear();
  auto first_time = [&](const Vec3& p) {
    for (const Vec3& q : rim_seen)
      if ((p - q).squaredNorm() <= 1e-24 * (1 + p.squaredNorm())) return false;
    rim_seen.push_back(p);
    return true;
  };
  for (int f : faces) {
    const Triangle& t = gy.triangles[f];
    const Vec3 &t0 = gy.vertices_S[t[0]], &t1 = gy.vertices_S[t[1]], &t2 = gy.vertices_S[t[2]];
    const Vec3& n = gy.normals_S[f];
    if (sh.kind == ShapeKind::Cylinder) {
      Vec3 normal;
      const Vec3 down = -(n - n.dot(axis) * axis);
      const double s = down.norm();
      for (double end : {-1.0, 1.0}) {
        const Vec3 c_end = centre + end * h * axis;
        if (s > 1e-9) {
          const Vec3 p_S = c_end + (r / s) * down;
          if (!(n.dot(p_S - t0) < 0) || !first_time(p_S)) continue;  // in front of this face, or measured
          const double depth = vertex_depth(y.p_WS + y.R_WS * p_S, y, gy, faces, normal);
          if (depth > 0) emit(p_S, R_YW * normal, depth, r);
        } else if (end * n.dot(axis) < 0) {  // the end face towards the triangle
          const Vec3 u = std::abs(axis.x()) < 0.9 ? axis.cross(Vec3::UnitX()).normalized()
                                                   : axis.cross(Vec3::UnitY()).normalized();
          const Vec3 v = axis.cross(u);
          for (const Vec3& e : {u, Vec3(-u), v, Vec3(-v)}) {
            const Vec3 p_S = c_end + r * e;
            if (!(n.dot(p_S - t0) < 0) || !first_time(p_S)) continue;
            const double depth = vertex_depth(y.p_WS + y.R_WS * p_S, y, gy, faces, normal);
            if (depth > 0) emit(p_S, R_YW * normal, depth, kInf);
          }
        }
      }
      continue;
    }
    double depth, deepest_end = 0;
    Vec3 normal;
    for (const Vec3& c : {e0, e1}) {
      if (sphere_vs_triangle(c, r, t0, t1, t2, n, depth, normal)) {
        emit(Vec3(c - r * normal), normal, depth, r);
        deepest_end = std::max(deepest_end, depth);
      }
      if (h == 0) break;
    }
    if (h == 0) continue;
    // a capsule's inner point, when deeper than its ends (across an edge;
    // lying flat, the ends carry it as against a plane)
    Vec3 s = closest_on_segment((t0 + t1 + t2) / 3, e0, e1);
    for (int k = 0; k < 8; ++k) s = closest_on_segment(closest_on_triangle(s, t0, t1, t2), e0, e1);
    if (sphere_vs_triangle(s, r, t0, t1, t2, n, depth, normal) && depth > deepest_end + 1e-9 * r)
      emit(Vec3(s - r * normal), normal, depth, r);
  }
}

// Keeps at most kMaxFclPoints of `candidates` (see the file comment).
void reduce(std::vector<RawContact>& candidates, double merge_distance, std::vector<RawContact>& out) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const RawContact& x, const RawContact& y) { return x.depth > y.depth; });
  thread_local std::vector<RawContact> kept;
  kept.clear();
  const double merge2 = merge_distance * merge_distance;
  for (const RawContact& k : candidates) {
    bool merged = false;
    for (const RawContact& q : kept)
      if ((k.point_W - q.point_W).squaredNorm() <= merge2 && k.normal_W.dot(q.normal_W) > kSameNormalCos) {
        merged = true;
        break;
      }
    if (!merged) kept.push_back(k);
  }
  if (kept.size() <= static_cast<std::size_t>(kMaxFclPoints)) {
    out.insert(out.end(), kept.begin(), kept.end());
    return;
  }
  // farthest-point spread from the deepest
  thread_local std::vector<double> distance;
  distance.assign(kept.size(), kInf);
  std::size_t chosen = 0;
  for (int count = 0; count < kMaxFclPoints; ++count) {
    out.push_back(kept[chosen]);
    distance[chosen] = -1;
    std::size_t next = 0;
    double far = -1;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      if (distance[i] < 0) continue;
      distance[i] = std::min(distance[i], (kept[i].point_W - kept[chosen].point_W).squaredNorm());
      if (distance[i] > far) far = distance[i], next = i;
    }
    chosen = next;
  }
}

}  // namespace

std::shared_ptr<const FclGeometry> make_fcl_geometry(const ContactShape& shape, const std::string& label) {
  auto g = std::make_shared<FclGeometry>();
  g->kind = shape.kind;
  g->contact_radius = shape.contact_radius;
  g->size = bounding_radius(shape);
  switch (shape.kind) {
    case ShapeKind::Sphere:
      g->geometry = std::make_shared<fcl::Sphered>(shape.radius);
      g->round_radius = shape.radius;
      break;
    case ShapeKind::Cylinder:
      g->geometry = std::make_shared<fcl::Cylinderd>(shape.radius, 2 * shape.half_length);
      g->round_radius = shape.radius;
      break;
    case ShapeKind::Capsule:
      g->geometry = std::make_shared<fcl::Capsuled>(shape.radius, 2 * shape.half_length);
      g->round_radius = shape.radius;
      break;
    case ShapeKind::Box:
      g->geometry = std::make_shared<fcl::Boxd>(2 * shape.half_extents);
      g->is_convex = true;
      box_polyhedron(shape.half_extents, *g);
      break;
    case ShapeKind::ConvexHull: {
      g->is_convex = true;
      convex_hull(shape.vertices_S, g->size, label, *g);
      auto vertices = std::make_shared<std::vector<Vec3>>(g->vertices_S);
      auto faces = std::make_shared<std::vector<int>>();
      for (const Triangle& t : g->triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
      g->geometry = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(g->triangles.size()), faces);
      break;
    }
    case ShapeKind::Mesh: {
      g->is_mesh = true;
      g->vertices_S = shape.vertices_S;
      g->triangles = shape.triangles;
      orient_outwards(*g);
      {
        std::vector<std::pair<int, int>> edges;
        for (const Triangle& t : g->triangles)
          for (int e = 0; e < 3; ++e) edges.emplace_back(std::minmax(t[e], t[(e + 1) % 3]));
        std::sort(edges.begin(), edges.end());
        g->closed = !edges.empty();
        for (std::size_t i = 0; i < edges.size() && g->closed;) {
          std::size_t j = i;
          while (j < edges.size() && edges[j] == edges[i]) ++j;
          g->closed = j - i == 2;
          i = j;
        }
      }
      auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> tris;
      tris.reserve(g->triangles.size());
      for (const Triangle& t : g->triangles) tris.emplace_back(t[0], t[1], t[2]);
      bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(g->vertices_S.size()));
      bvh->addSubModel(g->vertices_S, tris);
      bvh->endModel();
      g->geometry = bvh;
      break;
    }
    case ShapeKind::Plane:
    case ShapeKind::HeightField: return nullptr;
  }
  compute_normals(*g);
  return g;
}

void fcl_collide(const PlacedShape& a, const PlacedShape& c, std::vector<RawContact>& out) {
  const FclGeometry& ga = *a.fcl;
  const FclGeometry& gc = *c.fcl;
  thread_local std::vector<RawContact> candidates;
  thread_local std::vector<int> faces_A, faces_C, vertices_A, vertices_C;
  candidates.clear();
  // spheres and capsules: the lens of triangles around one point is one
  // contact; cylinder rim points and polyhedron vertices are distinct points
  // (the same one found through two triangles merges)
  auto sphere_like = [](const FclGeometry& g) {
    return g.kind == ShapeKind::Sphere || g.kind == ShapeKind::Capsule ? g.round_radius : 0.0;
  };
  const double merge_distance = std::max(sphere_like(ga), sphere_like(gc)) > 0
                                    ? std::max(sphere_like(ga), sphere_like(gc))
                                    : 1e-3 * std::min(ga.size, gc.size);
  // contact details (EPA, triangle-pair depths) only where they are used;
  // finding the overlapping triangles needs only FCL's boolean tests
  auto query = [&](std::size_t max_contacts, fcl::CollisionResultd& result, bool details = true) {
    fcl::CollisionRequestd request(max_contacts, details);
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::collide(ga.geometry.get(), transform_of(a), gc.geometry.get(), transform_of(c), request, result);
  };
  if (ga.is_convex && gc.is_convex) {
    // vertices of each inside the other; crossed edges through EPA
    all_of(ga.triangles.size(), faces_A);
    all_of(gc.triangles.size(), faces_C);
    all_of(ga.vertices_S.size(), vertices_A);
    all_of(gc.vertices_S.size(), vertices_C);
    vertices_inside(a, ga, vertices_A, c, gc, faces_C, 1, candidates);
    vertices_inside(c, gc, vertices_C, a, ga, faces_A, -1, candidates);
    if (candidates.empty()) {
      fcl::CollisionResultd result;
      query(1, result);
      fcl_points(ga, gc, result, candidates);
    }
  } else if (is_polyhedron(ga) && is_polyhedron(gc)) {
    // at least one mesh: FCL finds the overlapping triangles of two meshes;
    // against a convex side, the mesh's triangles near its bounding sphere
    fcl::CollisionResultd result;
    if (ga.is_mesh && gc.is_mesh) {
      query(1024, result, false);
      if (result.numContacts() == 0) return;
      overlapping_triangles(result, true, true, faces_A);
      overlapping_triangles(result, false, true, faces_C);
    } else {
      const PlacedShape& mesh = ga.is_mesh ? a : c;
      const PlacedShape& convex = ga.is_mesh ? c : a;
      std::vector<int>& mesh_faces = ga.is_mesh ? faces_A : faces_C;
      mesh_faces.clear();
      triangles_near(ga.is_mesh ? ga : gc, mesh.R_WS.transpose() * (convex.p_WS - mesh.p_WS),
                     (ga.is_mesh ? gc : ga).size, mesh_faces);
      if (mesh_faces.empty()) return;
      if (ga.is_mesh) all_of(gc.triangles.size(), faces_C);
      else all_of(ga.triangles.size(), faces_A);
    }
    vertices_of(ga, faces_A, vertices_A);
    vertices_of(gc, faces_C, vertices_C);
    vertices_inside(a, ga, vertices_A, c, gc, faces_C, 1, candidates);
    vertices_inside(c, gc, vertices_C, a, ga, faces_A, -1, candidates);
    if (candidates.empty()) {
      // crossed edges: FCL's triangle-pair points, trusted only while
      // shallow (its depth is that of one triangle against the other's
      // plane, which grows without bound past the triangle's edge)
      result.clear();
      query(1024, result);
      fcl_points(ga, gc, result, candidates);
      const double limit = kMaxEdgeDepth * std::min(ga.size, gc.size);
      std::erase_if(candidates, [&](const RawContact& k) { return k.depth > limit; });
    }
  } else if (ga.is_mesh != gc.is_mesh) {
    // a round shape and a mesh: the triangles near its bounding sphere (FCL's
    // per-triangle EPA depths and normals for capsules and cylinders are
    // wrong: a 0.01 m overlap reported as 0.05 m at 80 degrees)
    const PlacedShape& mesh = ga.is_mesh ? a : c;
    const PlacedShape& round = ga.is_mesh ? c : a;
    const FclGeometry& gm = ga.is_mesh ? ga : gc;
    std::vector<int>& faces = ga.is_mesh ? faces_A : faces_C;
    faces.clear();
    triangles_near(gm, mesh.R_WS.transpose() * (round.p_WS - mesh.p_WS), (ga.is_mesh ? gc : ga).size, faces);
    if (faces.empty()) return;
    if (gc.is_mesh) round_vs_mesh(a, ga, c, gc, faces, 1, candidates);
    else round_vs_mesh(c, gc, a, ga, faces, -1, candidates);
  } else {
    // round shapes against each other, a box or a hull: GJK/EPA (libccd's
    // MPR); a single point, which needs no reduction
    if (primitive_intersect(a, ga, c, gc, out)) return;
    fcl::CollisionResultd result;
    query(1, result);
    fcl_points(ga, gc, result, candidates);
  }
  reduce(candidates, merge_distance, out);
}

}  // namespace motive::detail
