// The cylinder-box separating-axis early-out of the narrow phase
// (kernel/src/contact_geometry.cpp, cylinder_box_apart) against an
// independent implementation: over random placements, whenever collide()
// finds nothing, FCL's GJK (libccd) finds no overlap deeper than 1e-6 m, so
// the early-out only ever skips pairs that are apart.  And the fast path's
// per-face rejection in the box's coordinates (cylinder_vs_box) drops no
// point: against the face-by-face rim-point test written out here without
// it (the rim points deepest along each face's inward normal, kept inside
// the box with that face the nearest), the points are bitwise the same.
#include "contact_fcl.h"
#include "contact_geometry.h"

#include <gtest/gtest.h>

#include <limits>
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

}  // namespace
}  // namespace motive
