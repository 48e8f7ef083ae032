// The cylinder-box separating-axis early-out of the narrow phase
// (kernel/src/contact_geometry.cpp, cylinder_box_apart) against an
// independent implementation: over random placements, whenever collide()
// finds nothing, FCL's GJK (libccd) finds no overlap deeper than 1e-6 m, so
// the early-out only ever skips pairs that are apart.  And the fast path's
// per-face rejection in the box's coordinates (cylinder_vs_box) drops no
// point: against the face-by-face rim-point test written out here without
// it (the rim points deepest along each face's inward normal, kept inside
// the box with that face the nearest), the points are bitwise the same.
// Without a rim point in a face, the separating-axis test's minimum
// translation (contact_cylinder_box.h) against the penetration depth by
// brute force, the least over sampled unit directions u of the overlap of
// the two solids' projections on u, from their support functions: for
// hand-made configurations (face, edge, rim on a face, end face on a face
// and on a guide's side, tilted, a vertex, a plate deep in an idler), whose
// depth and normal are also worked out by hand, and random placements.
#include "contact_cylinder_box.h"
#include "contact_fcl.h"
#include "contact_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <tuple>
#include <numbers>
#include <random>

namespace motive {
namespace {

using detail::PlacedShape;
using detail::RawContact;
constexpr double kPi = std::numbers::pi;

struct Placed {
  ContactShape shape;
  std::shared_ptr<const detail::FclGeometry> fcl;
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Placed(ContactShape s, const Vec3& p_WS, const Mat3& R_WS = Mat3::Identity())
      : shape(std::move(s)), fcl(detail::make_fcl_geometry(shape, "test")), p(p_WS), R(R_WS) {}
  PlacedShape placed() const { return {&shape, p, R, fcl.get()}; }
};

std::vector<RawContact> collide(const Placed& a, const Placed& c) {
  std::vector<RawContact> out;
  detail::collide(a.placed(), c.placed(), out);
  return out;
}

TEST(ContactCylinderBox, SeparatingAxisNeverHidesAnOverlap) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  auto rotation = [&] {
    return Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
  };
  int empty = 0, touching = 0;
  for (int i = 0; i < 4000; ++i) {
    const Placed cyl(ContactShape::cylinder(0.3, 0.09), Vec3::Zero(), rotation());
    const Placed box(ContactShape::box(Vec3(0.05, 0.09, 0.015)), Vec3(0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng)), rotation());
    const auto k = collide(cyl, box);
    if (!k.empty()) {
      ++touching;
      continue;
    }
    ++empty;
    std::vector<RawContact> fcl;
    detail::fcl_collide(cyl.placed(), box.placed(), fcl);
    for (const RawContact& c : fcl) EXPECT_LT(c.depth, 1e-6) << "placement " << i;
  }
  // both outcomes are sampled
  EXPECT_GT(empty, 500);
  EXPECT_GT(touching, 500);
}

// The fast path's rule (contact_geometry.h), face by face and without any
// early rejection, in world coordinates.
std::vector<RawContact> rim_points_in_box(const PlacedShape& cyl, const PlacedShape& box) {
  std::vector<RawContact> out;
  const Vec3& h = box.shape->half_extents;
  const double r = cyl.shape->radius, hl = cyl.shape->half_length, inf = std::numeric_limits<double>::infinity();
  const Vec3 a = cyl.R_WS.col(2);
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      const Vec3 n = side * box.R_WS.col(axis);
      const Vec3 face = box.p_WS + side * h[axis] * box.R_WS.col(axis);
      const Vec3 down = -(n - n.dot(a) * a);
      const double s = down.norm();
      for (double end : {-1.0, 1.0}) {
        const Vec3 centre = cyl.p_WS + end * hl * a;
        std::vector<std::pair<Vec3, double>> rims;
        if (s > 1e-9) rims.emplace_back(centre + (r / s) * down, r);
        else if (end * n.dot(a) < 0)
          for (int k = 0; k < 4; ++k) rims.emplace_back(centre + r * (k & 1 ? -1.0 : 1.0) * cyl.R_WS.col(k < 2 ? 0 : 1), inf);
        for (const auto& [p, radius] : rims) {
          const double depth = -n.dot(p - face);
          if (!(depth > 0)) continue;
          const Vec3 deep = (p + 0.5 * depth * n) - 0.5 * depth * n;
          const Vec3 local = box.R_WS.transpose() * (deep - box.p_WS);
          int nearest = -1;
          double best = inf;
          bool inside = true;
          for (int i = 0; i < 3; ++i) {
            const double d = h[i] - std::abs(local[i]);
            inside &= d > 0;
            if (d < best) best = d, nearest = i;
          }
          if (inside && nearest == axis && (local[axis] >= 0) == (side > 0))
            out.push_back({deep + 0.5 * best * n, n, best, radius, inf});
        }
      }
    }
  return out;
}

TEST(ContactCylinderBox, FaceRejectionDropsNoRimPoint) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1, 1);
  auto rotation = [&](double spread) {
    return Eigen::Quaterniond(Eigen::Vector4d(1, spread * u(rng), spread * u(rng), spread * u(rng)).normalized())
        .toRotationMatrix();
  };
  int with_points = 0;
  for (int i = 0; i < 20000; ++i) {
    // a wheel on a track shoe's plate, far from the origin as on a long
    // run, at every tilt from aligned to arbitrary; half of the cases with
    // the axis exactly along a box axis (the end faces' four-point rule)
    const Vec3 origin(300 * u(rng), 20 * u(rng), 0);
    const Mat3 R_box = rotation(i % 3 == 0 ? 1.0 : 0.05);
    const Mat3 R_cyl = i % 2 ? Mat3(R_box * Eigen::AngleAxisd(kPi / 2, Vec3::UnitX())) : Mat3(R_box * rotation(0.3));
    const Placed cyl(ContactShape::cylinder(0.305, 0.0325), origin + Vec3(0.1 * u(rng), 0.06 * u(rng), 0.31 + 0.015 * u(rng)), R_cyl);
    const Placed box(ContactShape::box(Vec3(0.05, 0.09, 0.015)), origin, R_box);
    std::vector<RawContact> fast;
    detail::collide_fast(cyl.placed(), box.placed(), fast);
    const std::vector<RawContact> expected = rim_points_in_box(cyl.placed(), box.placed());
    ASSERT_EQ(fast.size(), expected.size()) << "placement " << i;
    for (std::size_t k = 0; k < fast.size(); ++k) {
      EXPECT_EQ(fast[k].point_W, expected[k].point_W) << "placement " << i;
      EXPECT_EQ(fast[k].normal_W, expected[k].normal_W);
      EXPECT_EQ(fast[k].depth, expected[k].depth);
    }
    with_points += !fast.empty();
  }
  EXPECT_GT(with_points, 1000);  // not vacuous
}

TEST(ContactCylinderBox, AWheelSideAlongAPlatePastHalfItsThicknessTouchesAtBothEnds) {
  // a wheel half of the M113 (r 0.305 m, half length 0.0325 m, axis along y)
  // 17 mm into a shoe's plate 3 cm thick (the face path's rim points are
  // nearer the far face: the minimum translation decides), turned by a
  // roll angle t about x: two points, at the ends of its stretch over the
  // plate (y = -+0.0325), as deep as the side is there: 0.017 -+ 0.0325 t
  // (to first order in t), so the rolling moment changes smoothly with t
  const Vec3 h(0.05, 0.09, 0.015);
  const Placed box(ContactShape::box(h), Vec3::Zero());
  double last_moment = -std::numeric_limits<double>::infinity();
  for (double t : {-2e-3, -1e-3, 0.0, 1e-3, 2e-3}) {
    const Mat3 R = Eigen::AngleAxisd(t, Vec3::UnitX()).toRotationMatrix() *
                   Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
    const Vec3 centre(0, 0, h.z() + 0.305 - 0.017);
    const Placed cyl(ContactShape::cylinder(0.305, 0.0325), centre, R);
    std::vector<RawContact> out;
    ASSERT_EQ(detail::cylinder_box_min_translation(cyl.placed(), box.placed(), out), detail::CylinderBoxResult::Touching);
    ASSERT_EQ(out.size(), 2u) << t;
    // by hand: the axis a = (0, cos t, sin t), the side's lowest line
    // centre + s a + r (0, sin t, -cos t), s = -+0.0325: 0.017 - r (1 - cos t)
    // - s sin t below the plate's top
    const Vec3 a(0, std::cos(t), std::sin(t));
    double moment = 0;  // of the depths about x
    for (const RawContact& c : out) {
      EXPECT_LT((c.normal_W - Vec3::UnitZ()).norm(), 1e-9) << t;
      const Vec3 deep = c.point_W - 0.5 * c.depth * c.normal_W;  // on the cylinder
      const double s_axis = (deep - centre).dot(a);
      EXPECT_NEAR(std::abs(s_axis), 0.0325, 1e-12) << t;
      EXPECT_NEAR(c.depth, 0.017 - 0.305 * (1 - std::cos(t)) - s_axis * std::sin(t), 1e-12) << t;
      moment += c.point_W.y() * c.depth;
    }
    EXPECT_GT(moment, last_moment) << t;  // monotonic in t, through t = 0
    last_moment = moment;
  }
}

TEST(ContactCylinderBox, AWheelOverAPlatesEndTouchesItsEdgeAtBothEnds) {
  // the same wheel half, its lowest line 1 cm beyond the plate's end (x =
  // 0.05 m) and 4 mm below its top: no rim point in the top face; the end's
  // edge, along the axis, lies sqrt(0.01^2 + 0.301^2) = 0.301166 m from it,
  // 3.834 mm inside the side, along its whole length: the two ends of that
  // stretch (y = -+0.0325 m), each that deep, pushed along the radial
  // direction from the edge
  const Vec3 h(0.05, 0.09, 0.015);
  const Placed box(ContactShape::box(h), Vec3::Zero());
  const Vec3 centre(0.06, 0, h.z() + 0.305 - 0.004);
  const Placed cyl(ContactShape::cylinder(0.305, 0.0325), centre,
                   Mat3(Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX())));
  std::vector<RawContact> none;
  detail::collide_fast(cyl.placed(), box.placed(), none);
  EXPECT_TRUE(none.empty());
  std::vector<RawContact> out;
  ASSERT_EQ(detail::cylinder_box_min_translation(cyl.placed(), box.placed(), out), detail::CylinderBoxResult::Touching);
  ASSERT_EQ(out.size(), 2u);
  const double dist = std::hypot(0.01, 0.301), depth = 0.305 - dist;
  const Vec3 radial = Vec3(0.01, 0, 0.301) / dist;
  for (const RawContact& c : out) {
    EXPECT_NEAR(c.depth, depth, 1e-9);
    EXPECT_LT((c.normal_W - radial).norm(), 1e-6);
    const Vec3 on_edge = c.point_W + 0.5 * c.depth * c.normal_W;  // the box's point
    EXPECT_NEAR(on_edge.x(), 0.05, 1e-9);
    EXPECT_NEAR(on_edge.z(), h.z(), 1e-9);
    EXPECT_NEAR(std::abs(on_edge.y()), 0.0325, 1e-9);
  }
}

// --- the minimum translation against brute force ---

// The overlap of the projections of cylinder A and box C on the unit
// direction u, for moving A along u: h_C(u) + h_A(-u) from the support
// functions (box: sum_i h_i |u.u_i|; cylinder: h |u.a| + r sqrt(1 - (u.a)^2)
// about the centres).
double overlap_along(const PlacedShape& cyl, const PlacedShape& box, const Vec3& u) {
  const Vec3 a = cyl.R_WS.col(2);
  const double ua = std::abs(u.dot(a));
  const double s_cyl = cyl.shape->half_length * ua + cyl.shape->radius * std::sqrt(std::max(0.0, 1 - ua * ua));
  double s_box = 0;
  for (int i = 0; i < 3; ++i) s_box += box.shape->half_extents[i] * std::abs(u.dot(box.R_WS.col(i)));
  return s_cyl + s_box - u.dot(cyl.p_WS - box.p_WS);
}

struct Penetration {
  double depth;  // the least overlap (> 0: the solids overlap)
  Vec3 normal;   // its direction, from the box towards the cylinder
};

// The least overlap over the unit sphere: a 1-degree grid, then the sixteen
// best grid points each refined by a random search (perturbations of
// scale sigma, kept when better; sigma halved after 40 failures in a row,
// down to 1e-11 rad).
Penetration brute_force_penetration(const PlacedShape& cyl, const PlacedShape& box) {
  auto dir = [](double theta, double phi) {
    return Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  std::vector<std::tuple<double, double, double>> grid;  // overlap, theta, phi
  const double step = kPi / 180;
  for (int i = 0; i <= 180; ++i)
    for (int j = 0; j < 360; ++j) grid.emplace_back(overlap_along(cyl, box, dir(i * step, j * step)), i * step, j * step);
  std::partial_sort(grid.begin(), grid.begin() + 16, grid.end());
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss;
  Penetration best{std::numeric_limits<double>::infinity(), Vec3::Zero()};
  for (int k = 0; k < 16; ++k) {
    Vec3 u = dir(std::get<1>(grid[k]), std::get<2>(grid[k]));
    double o = std::get<0>(grid[k]);
    for (double sigma = step; sigma > 1e-11;) {
      int failures = 0;
      while (failures < 40) {
        const Vec3 v = (u + sigma * Vec3(gauss(rng), gauss(rng), gauss(rng))).normalized();
        const double ov = overlap_along(cyl, box, v);
        if (ov < o) o = ov, u = v, failures = 0;
        else ++failures;
      }
      sigma /= 2;
    }
    if (o < best.depth) best = {o, u};
  }
  return best;
}

// A wheel half of the M113 (r 0.305 m, half length 0.0325 m) and a shoe's
// plate (half extents 0.05 x 0.09 x 0.015 m) or guide (0.0142 x 0.0057 x
// 0.0375 m) at the origin, in configurations worked out by hand.
struct HandCase {
  const char* name;
  Placed cyl, box;
  double depth;  // m, by hand (0: brute force only)
  Vec3 normal;   // box towards cylinder, by hand
};

TEST(ContactCylinderBox, HandConfigurationsMatchBruteForcePenetration) {
  const double r = 0.305, hl = 0.0325;
  const Vec3 plate(0.05, 0.09, 0.015), guide(0.0142, 0.0057, 0.0375);
  const Mat3 along_y = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();  // z_S onto y
  const double tilt = 10 * kPi / 180;
  const Mat3 tilted = Eigen::AngleAxisd(tilt, Vec3::UnitX()).toRotationMatrix() * along_y;
  // edge: the plate's top +x edge 2 mm inside the side, 0.1 m ahead of the axis
  const double edge_z = 0.015 + std::sqrt((r - 0.002) * (r - 0.002) - 0.1 * 0.1);
  const Mat3 skew = (Eigen::AngleAxisd(0.2, Vec3::UnitZ()) * Eigen::AngleAxisd(0.1, Vec3::UnitY())).toRotationMatrix();
  const Mat3 corner = (Eigen::AngleAxisd(kPi / 4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.6, Vec3::UnitX())).toRotationMatrix();
  // a plate pressed 20 mm into an idler (r 0.255 m) from below, deeper than
  // its half thickness: the rim point is nearer its far face
  const double idler = 0.255;
  const std::vector<HandCase> cases = {
      // rim on the top face: the inner end circle's lowest point 3 mm in
      // (the outer end, at y = 0.0905, is past the plate's 0.09)
      {"face", Placed(ContactShape::cylinder(r, hl), Vec3(0.01, 0.058, 0.015 + r - 0.003), along_y),
       Placed(ContactShape::box(plate), Vec3::Zero()), 0.003, Vec3::UnitZ()},
      // the side across the top +x edge: depth r - distance of the edge
      // from the axis, normal from the edge to the axis
      {"edge", Placed(ContactShape::cylinder(r, hl), Vec3(0.15, 0.058, edge_z), along_y),
       Placed(ContactShape::box(plate), Vec3::Zero()), 0.002, Vec3(0.1, 0, edge_z - 0.015).normalized()},
      // tilted 10 degrees about x: the lower end circle's lowest point at
      // z_c - h sin(t) - r cos(t), 4 mm below the top face
      {"rim on face",
       Placed(ContactShape::cylinder(r, hl), Vec3(0, 0, 0.015 - 0.004 + hl * std::sin(tilt) + r * std::cos(tilt)), tilted),
       Placed(ContactShape::box(plate), Vec3::Zero()), 0.004, Vec3::UnitZ()},
      // standing on its end face, the plate wholly under it: 3 mm
      {"end face on face", Placed(ContactShape::cylinder(r, hl), Vec3(0.1, 0, 0.015 - 0.003 + hl)),
       Placed(ContactShape::box(plate), Vec3::Zero()), 0.003, Vec3::UnitZ()},
      // the inner end face 1 mm into the guide's +y side
      {"end face on a guide's side", Placed(ContactShape::cylinder(r, hl), Vec3(0.02, 0.0057 + hl - 0.001, 0.1), along_y),
       Placed(ContactShape::box(guide), Vec3::Zero()), 0.001, Vec3::UnitY()},
      {"plate deep in an idler", Placed(ContactShape::cylinder(idler, hl), Vec3(0.01, 0.058, 0.015 + idler - 0.02), along_y),
       Placed(ContactShape::box(plate), Vec3::Zero()), 0.02, Vec3::UnitZ()},
      // the plate turned and tilted under the wheel, over an edge
      {"tilted edge", Placed(ContactShape::cylinder(r, hl), Vec3(0.13, 0.04, edge_z + 0.001), along_y),
       Placed(ContactShape::box(plate), Vec3::Zero(), skew), 0, Vec3::Zero()},
      // the plate on a corner under the wheel's side
      {"vertex", Placed(ContactShape::cylinder(r, hl), Vec3(0.03, 0.05, 0.06 + r), along_y),
       Placed(ContactShape::box(plate), Vec3::Zero(), corner), 0, Vec3::Zero()},
  };
  for (const HandCase& k : cases) {
    SCOPED_TRACE(k.name);
    const Penetration ref = brute_force_penetration(k.cyl.placed(), k.box.placed());
    ASSERT_GT(ref.depth, 1e-4);  // touching
    // the face path's rim points, else the minimum translation
    std::vector<RawContact> out;
    detail::collide_fast(k.cyl.placed(), k.box.placed(), out);
    if (out.empty()) {
      ASSERT_EQ(detail::cylinder_box_min_translation(k.cyl.placed(), k.box.placed(), out),
                detail::CylinderBoxResult::Touching);
    }
    {
      ASSERT_FALSE(out.empty());
      const RawContact* deepest = &out[0];
      for (const RawContact& c : out)
        if (c.depth > deepest->depth) deepest = &c;
      const Vec3 normal = deepest->normal_W;
      EXPECT_NEAR(deepest->depth, ref.depth, 1e-8);
      EXPECT_LT((normal - ref.normal).norm(), 1e-3);
      if (k.depth > 0) {
        EXPECT_NEAR(deepest->depth, k.depth, 1e-12);
        EXPECT_LT((normal - k.normal).norm(), 1e-12);
      }
    }
  }
}

TEST(ContactCylinderBox, MinTranslationMatchesBruteForceOnRandomPlacements) {
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> u(-1, 1);
  int touching = 0, apart = 0, undecided = 0, exact = 0;
  for (int i = 0; i < 300; ++i) {
    // a wheel half near a plate or a guide at small and large tilts, as on a
    // track around its wheels
    const double spread = i % 2 ? 0.1 : 1.0;
    auto rotation = [&] {
      return Eigen::Quaterniond(Eigen::Vector4d(1, spread * u(rng), spread * u(rng), spread * u(rng)).normalized())
          .toRotationMatrix();
    };
    const Mat3 along_y = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
    const Placed cyl(ContactShape::cylinder(0.305, 0.0325), Vec3::Zero(), Mat3(rotation() * along_y));
    const Vec3 h = i % 3 ? Vec3(0.05, 0.09, 0.015) : Vec3(0.0142, 0.0057, 0.0375);
    const Vec3 dir = Vec3(u(rng), 0.3 * u(rng), u(rng)).normalized();
    const Placed box(ContactShape::box(h), (0.29 + 0.04 * u(rng)) * dir + Vec3(0, 0.058 * u(rng), 0), rotation());
    std::vector<RawContact> out;
    const detail::CylinderBoxResult result = detail::cylinder_box_min_translation(cyl.placed(), box.placed(), out);
    const Penetration ref = brute_force_penetration(cyl.placed(), box.placed());
    if (result == detail::CylinderBoxResult::Apart) {
      ++apart;
      EXPECT_LT(ref.depth, 1e-9) << "placement " << i;  // a separating direction exists
      continue;
    }
    if (result == detail::CylinderBoxResult::Undecided) {
      ++undecided;
      continue;
    }
    ++touching;
    ASSERT_GE(out.size(), 1u);
    ASSERT_LE(out.size(), 2u);
    if (out.size() == 2 && out[1].depth > out[0].depth) std::swap(out[0], out[1]);  // the deeper first
    // never shallower than the least overlap over all directions (its axis
    // is one of them), and equal to it within the micron by which a later
    // axis must beat an earlier one
    EXPECT_GT(out[0].depth, ref.depth - 1e-6) << "placement " << i;  // (the search's own precision)
    // a box edge within 0.01 rad of along or square to the axis: an upper
    // bound within (r + h) sin(angle) (contact_cylinder_box.cpp)
    double square = 1;
    for (int k = 0; k < 3; ++k) {
      const double ea = std::abs(box.R.col(k).dot(cyl.R.col(2)));
      square = std::min(square, std::min(ea, std::sqrt(1 - ea * ea)));
    }
    if (square < 1e-2) {
      EXPECT_LT(out[0].depth, ref.depth + 2e-6 + (0.305 + 0.0325) * square) << "placement " << i;
      ++exact;
    } else if (std::abs(out[0].depth - ref.depth) < 2e-6) {
      ++exact;
      // (the least overlap can lie in a shallow valley of directions: the
      // sampled direction is the less precise)
      EXPECT_LT((out[0].normal_W - ref.normal).norm(), 5e-3) << "placement " << i;
    }
  }
  EXPECT_EQ(exact, touching);
  EXPECT_LE(undecided, 3);
  EXPECT_GT(touching, 50);
  EXPECT_GT(apart, 50);
}

}  // namespace
}  // namespace motive
