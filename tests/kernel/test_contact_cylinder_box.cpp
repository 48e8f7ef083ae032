// The cylinder-box separating-axis early-out of the narrow phase
// (kernel/src/contact_geometry.cpp, cylinder_box_apart) against an
// independent implementation: over random placements, whenever collide()
// finds nothing, FCL's GJK (libccd) finds no overlap deeper than 1e-6 m, so
// the early-out only ever skips pairs that are apart.
#include "contact_fcl.h"
#include "contact_geometry.h"

#include <gtest/gtest.h>

#include <random>

namespace motive {
namespace {

using detail::PlacedShape;
using detail::RawContact;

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

}  // namespace
}  // namespace motive
