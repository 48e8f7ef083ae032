// Cylinder against box by the separating-axis test (contact_cylinder_box.h).
//
// What Motive's contact is here, and why.  The contact stage turns each
// touching point into a penalty (SMC) force from a depth and a normal.  A
// wheel (cylinder) on a track shoe (boxes) mostly presses a rim point into a
// face, which contact_geometry.cpp's cylinder_vs_box finds with the face's
// depth.  When it does not (the wheel over the gap between two shoes, on a
// plate's edge; an end face against a guide's side; a plate pressed deeper
// than half its thickness into an idler, where the rim point is nearer the
// plate's far face), the contact is the minimum translation that separates
// the two solids, as a general convex solver estimates it: one point a pair,
// the normal the direction of that translation, the depth its length (two
// points where the cylinder's side lies along the box: below).
//
// Chrono::Vehicle (release 9/10) collides a track wheel's cylinders with a
// shoe's boxes through Bullet's convex-convex algorithm (GJK, then EPA for
// the penetration: the minimum translation, approximated on a polytope of
// support points), one point a pair a step kept in a persistent manifold;
// Motive called libccd's MPR (through FCL) here before, whose depth is an
// approximation along its portal.  The separating-axis test computes it in
// closed form (Ericson, "Real-Time Collision Detection", 2005, sec. 5.2.1):
// a translation along a unit axis u that makes the projections of the two
// solids on u disjoint separates them, and its least length is the overlap
// of the projections, s_A(u) + s_C(u) - |u.d| (d between the centres; for a
// box s = sum_i h_i |u.u_i|, for a cylinder h |u.a| + r sqrt(1 - (u.a)^2)).
// The candidate axes are those where a feature of one meets a feature of
// the other: box faces (their normals), an end face (the axis), the side
// against a box edge (the axis crossed with the edge) or a vertex (the
// radial direction to it; to the centre as well), a rim circle against a
// vertex (from the vertex's nearest point on the circle) or an edge (square
// to the edge and to the circle's tangent: a family in one angle, sampled
// and refined; skipped for an edge within 0.01 rad of along or square to
// the axis, where the others bound it closely).  The least overlap over
// them is the minimum translation (to the refinement's precision, ~1e-9 m;
// checked against a brute-force search over all directions in
// tests/kernel/test_contact_cylinder_box.cpp).  For
// a plate deep in an M113 idler, MPR's normal was up to 0.2 rad off that
// direction and its depth ~1 % off.  When no box point is seen inside the
// cylinder nor the cylinder's deepest point inside the box, the caller asks
// the general solver (a safeguard for the sampled family).
//
// Motive keeps no manifold across steps: each step's points follow from the
// state alone, so a checkpoint restarts identically.
#include "contact_cylinder_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motive::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// below this angle (rad) from the axis or from square to it, a box edge's
// rim-against-edge axes are not searched (cylinder_box_min_translation)
constexpr double kSquare = 1e-2;

enum class AxisKind { BoxFace, CylinderAxis, SideAgainstBox, RimAgainstBox };

// Whether a segment of the box's edges reaches into the cylinder: for each
// edge, its stretch between the end faces' planes passes nearer the axis
// than r.
bool box_edges_reach_into_cylinder(const PlacedShape& cyl, const PlacedShape& box) {
  const double r = cyl.shape->radius, hl = cyl.shape->half_length;
  const Vec3 a = cyl.R_WS.col(2);
  const Vec3 d = box.p_WS - cyl.p_WS;
  double z[3];
  Vec3 w[3];
  const double z_d = a.dot(d);
  const Vec3 w_d = d - z_d * a;
  for (int i = 0; i < 3; ++i) {
    const Vec3 e = box.shape->half_extents[i] * box.R_WS.col(i);
    z[i] = a.dot(e);
    w[i] = e - z[i] * a;
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    for (int s = 0; s < 4; ++s) {
      const double sj = s & 1 ? 1.0 : -1.0, sk = s & 2 ? 1.0 : -1.0;
      // the edge t in [0, 1] from the vertex with -e_i: z0 + t dz, w0 + t dw
      const double z0 = z_d - z[i] + sj * z[j] + sk * z[k], dz = 2 * z[i];
      const Vec3 w0 = w_d - w[i] + sj * w[j] + sk * w[k], dw = 2 * w[i];
      double lo = 0, hi = 1;  // the stretch with |z| <= hl
      if (dz != 0) {
        const double t1 = (-hl - z0) / dz, t2 = (hl - z0) / dz;
        lo = std::max(lo, std::min(t1, t2)), hi = std::min(hi, std::max(t1, t2));
      } else if (std::abs(z0) > hl) {
        continue;
      }
      if (lo > hi) continue;
      const double A = dw.squaredNorm();
      const double t = A > 0 ? std::clamp(-w0.dot(dw) / A, lo, hi) : lo;
      if ((w0 + t * dw).squaredNorm() < r * r) return true;
    }
  }
  return false;
}

}  // namespace

CylinderBoxResult cylinder_box_min_translation(const PlacedShape& cyl, const PlacedShape& box,
                                               std::vector<RawContact>& out) {
  const double r = cyl.shape->radius, hl = cyl.shape->half_length;
  const Vec3& h = box.shape->half_extents;
  const Vec3 a = cyl.R_WS.col(2);
  const Vec3 d = cyl.p_WS - box.p_WS;  // from the box's centre to the cylinder's
  double least = kInf;
  Vec3 normal = Vec3::Zero();  // from the box towards the cylinder
  AxisKind kind = AxisKind::BoxFace;
  bool apart = false;
  // the overlap along the unit axis u; the least one (the first of equals,
  // in the order below: box faces first) is kept
  auto overlap_along = [&](const Vec3& u) {
    const double ua = std::abs(u.dot(a));
    const double cyl_half = hl * ua + r * std::sqrt(std::max(0.0, 1 - ua * ua));
    const double box_half = h.x() * std::abs(u.dot(box.R_WS.col(0))) + h.y() * std::abs(u.dot(box.R_WS.col(1))) +
                            h.z() * std::abs(u.dot(box.R_WS.col(2)));
    return cyl_half + box_half - std::abs(u.dot(d));
  };
  // (an axis replaces the least so far only when less by more than a
  // micron: of nearly equal axes the first, a box face before the
  // cylinder's features and those before the rim's; where a wheel sinks
  // deep into a plate, a rim axis a hair less than the face's would move
  // the point to the rim and tilt the normal from step to step)
  const double tie = 1e-6;
  auto test = [&](const Vec3& u, AxisKind k) {
    const double overlap = overlap_along(u);
    if (!(overlap > 0)) apart = true;
    if (overlap < least - tie) least = overlap, normal = u.dot(d) >= 0 ? u : Vec3(-u), kind = k;
  };
  for (int i = 0; i < 3 && !apart; ++i) test(box.R_WS.col(i), AxisKind::BoxFace);
  if (!apart) test(a, AxisKind::CylinderAxis);
  for (int i = 0; i < 3 && !apart; ++i) {
    const Vec3 c = a.cross(box.R_WS.col(i));
    const double l = c.norm();
    if (l > 1e-9) test(c / l, AxisKind::SideAgainstBox);
  }
  // radial directions from the axis to the box's centre and its vertices
  for (int v = -1; v < 8 && !apart; ++v) {
    Vec3 p = -d;
    if (v >= 0)
      for (int i = 0; i < 3; ++i) p += ((v >> i) & 1 ? 1.0 : -1.0) * h[i] * box.R_WS.col(i);
    const Vec3 w = p - p.dot(a) * a;
    const double l = w.norm();
    if (l > 1e-12) test(w / l, AxisKind::SideAgainstBox);
  }
  // a rim circle against a vertex: the direction from the vertex's nearest
  // point on the circle
  for (int v = 0; v < 8 && !apart; ++v) {
    Vec3 p = -d;
    for (int i = 0; i < 3; ++i) p += ((v >> i) & 1 ? 1.0 : -1.0) * h[i] * box.R_WS.col(i);
    const Vec3 w = p - p.dot(a) * a;
    const double l = w.norm();
    if (!(l > 1e-12)) continue;
    for (double end : {-1.0, 1.0}) {
      const Vec3 g = p - (end * hl * a + (r / l) * w);
      const double gl = g.norm();
      if (gl > 1e-12) test(g / gl, AxisKind::RimAgainstBox);
    }
  }
  // a rim circle against an edge: the axes square to the edge e and to the
  // circle's tangent, u(phi) = e x (cos(phi) b_2 - sin(phi) b_1) = cos(phi) P
  // - sin(phi) Q (u(phi + pi) = -u(phi)), whose overlap is a trigonometric
  // expression in phi through the dot products of P and Q with a, the box
  // axes and d; sampled every 7.5 degrees, then refined about its least
  // sample by golden section (it is smooth between the kinks where a
  // support changes)
  if (!apart) {
    const Vec3 b1 = cyl.R_WS.col(0), b2 = cyl.R_WS.col(1);
    constexpr int kSamples = 24;
    constexpr double kPi = 3.14159265358979323846;
    for (int i = 0; i < 3 && !apart; ++i) {
      const Vec3 e = box.R_WS.col(i);
      // an edge along the axis or square to it: the family's least overlap
      // is one of the axes above (the projection along e is a circle and
      // rectangles, or two rectangles); within kSquare of that, they bound
      // it from above within (r + h) sin(angle): on m113_accel's first
      // 0.3 s every shoe edge is within 2e-4 rad of a wheel's axis or square
      // to it, and the search would deepen no contact by more than 1.5e-5 m
      const double ea = std::abs(e.dot(a));
      if (std::min(ea, std::sqrt(std::max(0.0, 1 - ea * ea))) < kSquare) continue;
      const Vec3 P = e.cross(b2), Q = e.cross(b1);
      // dot products with a, the two other box axes (scaled by their half
      // extents) and d; |u|^2
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const double pa = P.dot(a), qa = Q.dot(a), pj = h[j] * P.dot(box.R_WS.col(j)), qj = h[j] * Q.dot(box.R_WS.col(j)),
                   pk = h[k] * P.dot(box.R_WS.col(k)), qk = h[k] * Q.dot(box.R_WS.col(k)), pd = P.dot(d), qd = Q.dot(d),
                   pp = P.squaredNorm(), pq = P.dot(Q), qq = Q.squaredNorm();
      // the overlap along u(phi) (c, s: its cosine and sine), inf where u
      // vanishes (e along the circle's tangent)
      auto family = [&](double c, double s) {
        const double l2 = c * c * pp - 2 * c * s * pq + s * s * qq;
        if (!(l2 > 1e-18)) return kInf;
        const double inv = 1 / std::sqrt(l2);
        const double ua = std::abs(c * pa - s * qa) * inv;
        return hl * ua + r * std::sqrt(std::max(0.0, 1 - ua * ua)) +
               (std::abs(c * pj - s * qj) + std::abs(c * pk - s * qk) - std::abs(c * pd - s * qd)) * inv;
      };
      double best_phi = 0, best = kInf;
      const double dc = std::cos(kPi / kSamples), ds = std::sin(kPi / kSamples);
      double c = 1, s = 0;
      for (int m = 0; m < kSamples; ++m) {
        const double o = family(c, s);
        if (o < best) best = o, best_phi = kPi * m / kSamples;
        const double c_next = c * dc - s * ds;
        s = s * dc + c * ds, c = c_next;
      }
      if (!(best < kInf)) continue;
      if (!(best > 0)) {
        apart = true;
        break;
      }
      double lo = best_phi - kPi / kSamples, hi = best_phi + kPi / kSamples;
      const double ratio = 0.6180339887498949;
      auto value = [&](double phi) { return family(std::cos(phi), std::sin(phi)); };
      double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
      double f1 = value(x1), f2 = value(x2);
      for (int it = 0; it < 28; ++it) {
        if (f1 < f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - ratio * (hi - lo), f1 = value(x1);
        else lo = x1, x1 = x2, f1 = f2, x2 = lo + ratio * (hi - lo), f2 = value(x2);
      }
      const double phi = f1 < f2 ? x1 : x2;
      if (std::min(f1, f2) < least - tie) {
        const Vec3 u = std::cos(phi) * P - std::sin(phi) * Q;
        test(u.normalized(), AxisKind::RimAgainstBox);
      }
    }
  }
  if (apart) return CylinderBoxResult::Apart;
  const Vec3& n = normal;
  bool witnessed = false;
  Vec3 point;
  // where the cylinder's side lies along the box (a wheel on a plate): the
  // two ends of the generator line's stretch over the box, each as deep as
  // the line is there
  bool pair = false;
  Vec3 second;
  double first_depth = 0, second_depth = 0;
  if (kind == AxisKind::BoxFace || kind == AxisKind::RimAgainstBox) {
    // the cylinder's deepest point along -n: on an end circle, or where a
    // generator line lies flat on the face, the middle of its stretch over
    // the box; where an end face does, the point of it nearest the box's
    // centre
    const double va = -n.dot(a);
    const Vec3 v_perp = -n - va * a;
    double z = va > 0 ? hl : -hl;
    // the stretch of the axis over which the box lies: the box spans
    // -a.d -+ its half width along a
    const double c = -a.dot(d), half = h.x() * std::abs(a.dot(box.R_WS.col(0))) +
                                       h.y() * std::abs(a.dot(box.R_WS.col(1))) + h.z() * std::abs(a.dot(box.R_WS.col(2)));
    const double lo = std::max(-hl, c - half), hi = std::min(hl, c + half);
    if (std::abs(va) <= 1e-9) z = 0.5 * (lo + hi);
    Vec3 p = cyl.p_WS + z * a;
    Vec3 side = Vec3::Zero();
    if (v_perp.norm() > 1e-9) {
      side = (r / v_perp.norm()) * v_perp;
      p += side;
    } else {
      const Vec3 w = -d - a.dot(-d) * a;  // towards the box's centre
      p += w.norm() > r ? Vec3((r / w.norm()) * w) : w;
    }
    const Vec3 local = box.R_WS.transpose() * (p - box.p_WS);
    witnessed = (local.cwiseAbs() - h).maxCoeff() <= 1e-12 * (1 + h.maxCoeff());
    point = p + 0.5 * least * n;
    // A generator line near square to n (its tilt |va| below the stretch's
    // depth over its length) meets the box along its stretch: one point,
    // which jumped from one end of the stretch to the other as the tilt
    // changed sign, gave a wheel on a plate a rolling moment that flipped
    // with it (a band track's treads and webs, pressed past half their
    // thickness into the wheels, chattered in roll and Newton stalled).
    // Instead both ends of the stretch, each with its own depth along n:
    // the rim points' model (contact_geometry.cpp's cylinder_vs_box), into
    // which the pair passes continuously where a rim point enters a face.
    if (side.squaredNorm() > 0 && hi > lo) {
      // the line's height along n above its deepest point (at z) grows as
      // va (z - z'): its depth at z' is least minus that
      const double d_lo = least - va * (z - lo), d_hi = least - va * (z - hi);
      if (d_lo > 0 && d_hi > 0) {
        pair = true;
        first_depth = d_lo;
        point = cyl.p_WS + lo * a + side + 0.5 * d_lo * n;
        second_depth = d_hi;
        second = cyl.p_WS + hi * a + side + 0.5 * d_hi * n;
      }
    }
  } else {
    // the box's deepest point along n: a vertex, or where an edge or a
    // face is square to n, the middle of its stretch over the cylinder
    Vec3 q = box.p_WS;
    int square = -1, squares = 0;  // the box axes square to n
    double lo = 0, hi = 0;         // the stretch along the square one
    for (int i = 0; i < 3; ++i) {
      const Vec3 u = box.R_WS.col(i);
      const double un = u.dot(n);
      double x = un > 0 ? h[i] : -h[i];
      if (std::abs(un) <= 1e-9) {
        // the middle of the stretch of the box's axis over which the
        // cylinder lies: it spans u.d -+ its half width along u
        const double ua = std::abs(u.dot(a));
        const double half = hl * ua + r * std::sqrt(std::max(0.0, 1 - ua * ua));
        lo = std::max(-h[i], u.dot(d) - half), hi = std::min(h[i], u.dot(d) + half);
        x = 0.5 * (lo + hi);
        square = i, ++squares;
      }
      q += x * u;
    }
    const double z = a.dot(q - cyl.p_WS);
    witnessed = std::abs(z) <= hl && (q - cyl.p_WS - z * a).squaredNorm() <= r * r;
    point = q - 0.5 * least * n;
    // A box edge along the cylinder's side (a plate's end under a wheel)
    // meets it along a stretch: as for the side on a face above, both ends
    // of the stretch, each as deep as it lies inside the cylinder (its
    // distance in from the side), where both are inside; the single middle
    // point had no rolling moment where the rim points on the face next to
    // it had one.
    if (squares == 1 && hi > lo) {
      const Vec3 u = box.R_WS.col(square);
      auto inside_by = [&](const Vec3& p) {
        const Vec3 rel = p - cyl.p_WS;
        const double along = a.dot(rel);
        if (std::abs(along) > hl * (1 + 1e-9) + 1e-12) return 0.0;  // (the stretch ends on the end faces)
        return r - (rel - along * a).norm();
      };
      const Vec3 q_lo = q + (lo - 0.5 * (lo + hi)) * u, q_hi = q + (hi - 0.5 * (lo + hi)) * u;
      const double d_lo = inside_by(q_lo), d_hi = inside_by(q_hi);
      if (d_lo > 0 && d_hi > 0) {
        pair = true;
        first_depth = d_lo;
        point = q_lo - 0.5 * d_lo * n;
        second_depth = d_hi;
        second = q_hi - 0.5 * d_hi * n;
      }
    }
  }
  if (!witnessed && !box_edges_reach_into_cylinder(cyl, box)) return CylinderBoxResult::Undecided;
  // the curvature radii for the Hertz law as the general solver's points
  // had them here (contact_fcl.cpp): the cylinder's radius and the box's
  // contact radius
  out.push_back({point, n, pair ? first_depth : least, r, box.shape->contact_radius});
  if (pair) out.push_back({second, n, second_depth, r, box.shape->contact_radius});
  return CylinderBoxResult::Touching;
}

}  // namespace motive::detail
