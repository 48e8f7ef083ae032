// The contact broad phase's neighbour list (kernel/src/contact_broad_phase.h)
// against the exhaustive loop it replaces: along random trajectories (smooth
// motion at a few speeds, jumps, a plane that turns), the candidates must be
// exactly the pairs whose bounds overlap by bounds_overlap over every pair,
// in pair order, at every update.
#include "contact_broad_phase.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace motive::detail {
namespace {

struct Scene {
  std::vector<ContactShape> shapes;
  std::vector<PlacedShape> placed;
  std::vector<Vec3> velocity;  // m per update
  std::vector<double> bounds;
  std::vector<char> surface;
  std::vector<ContactBroadPhase::Pair> pairs;
};

// n bounded shapes (spheres, boxes, cylinders of 0.02 to 0.3 m) in a 3 m
// cube above a plane and a height field, every pair of a random half of the
// shape pairs (a collision filter), and every bounded shape against both
// surfaces
Scene make_scene(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  Scene s;
  s.shapes.reserve(n + 2);
  for (int i = 0; i < n; ++i) {
    ContactShape sh;
    const double size = 0.02 + 0.28 * unit(rng);
    switch (i % 3) {
      case 0: sh = ContactShape::sphere(size); break;
      case 1: sh = ContactShape::box(Vec3(size, 0.5 * size, 0.2 * size)); break;
      default: sh = ContactShape::cylinder(size, 0.3 * size); break;
    }
    s.shapes.push_back(sh);
  }
  s.shapes.push_back(ContactShape::plane());
  s.shapes.push_back(ContactShape::height_field(2, 2, 5, 5, {0.1, 0.3, 0.2, 0.0}));
  const int count = static_cast<int>(s.shapes.size());
  s.placed.resize(count);
  s.velocity.assign(count, Vec3::Zero());
  for (int i = 0; i < count; ++i) {
    s.placed[i].shape = &s.shapes[i];
    s.bounds.push_back(bounding_radius(s.shapes[i]));
    s.surface.push_back(i >= n);
    if (i < n) s.placed[i].p_WS = Vec3(3 * unit(rng), 3 * unit(rng), 3 * unit(rng) - 0.5);
  }
  s.placed[n + 1].p_WS = Vec3(0, 0, -0.4);
  for (int i = 0; i < count; ++i)
    for (int j = i + 1; j < count; ++j) {
      if (s.surface[i] && s.surface[j]) continue;
      if (!s.surface[i] && !s.surface[j] && unit(rng) < 0.5) continue;
      s.pairs.push_back({i, j});
    }
  return s;
}

std::vector<int> exhaustive(const Scene& s) {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(s.pairs.size()); ++k) {
    const auto& p = s.pairs[k];
    if (bounds_overlap(s.placed[p.shape_A], s.bounds[p.shape_A], s.placed[p.shape_C], s.bounds[p.shape_C]))
      out.push_back(k);
  }
  return out;
}

// Drives the scene for `updates` updates and compares at each; returns the
// broad phase (for its statistics) and the number of candidates seen.
void drive(Scene& s, double margin, int updates, double speed, std::mt19937& rng, ContactBroadPhase& broad,
           long& candidates_seen) {
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);
  broad.build(s.bounds, s.surface, s.pairs, margin);
  const int n = static_cast<int>(s.shapes.size()) - 2;
  std::vector<int> found;
  candidates_seen = 0;
  for (int u = 0; u < updates; ++u) {
    for (int i = 0; i < n; ++i) {
      // a random walk in velocity, kept inside the cube
      s.velocity[i] += 0.2 * speed * Vec3(gauss(rng), gauss(rng), gauss(rng));
      s.velocity[i] *= speed / std::max(speed, s.velocity[i].norm());
      Vec3& p = s.placed[i].p_WS;
      p += s.velocity[i];
      for (int d = 0; d < 3; ++d)
        if (p[d] < -0.5 || p[d] > 3) s.velocity[i][d] = -s.velocity[i][d];
      s.placed[i].R_WS = (Eigen::AngleAxisd(0.01 * u, Vec3::UnitX()) * Eigen::AngleAxisd(0.02 * i, Vec3::UnitZ()))
                             .toRotationMatrix();
    }
    // now and then a shape jumps (a checkpoint restored, a body reset)
    if (unit(rng) < 0.02) s.placed[static_cast<int>(unit(rng) * n)].p_WS = Vec3(3 * unit(rng), 3 * unit(rng), 2 * unit(rng));
    // and the plane tilts
    if (u % 97 == 50)
      s.placed[n].R_WS = Eigen::AngleAxisd(0.1 * unit(rng), Vec3(unit(rng), unit(rng), 0).normalized()).toRotationMatrix();
    broad.find(s.placed, found);
    const std::vector<int> expected = exhaustive(s);
    ASSERT_EQ(found, expected) << "update " << u;
    candidates_seen += static_cast<long>(expected.size());
  }
}

TEST(ContactBroadPhase, FindsExactlyTheOverlappingPairsAlongRandomTrajectories) {
  for (const double speed : {0.002, 0.01, 0.05}) {  // m per update, against a margin of 0.05 m
    std::mt19937 rng(7);
    Scene s = make_scene(120, rng);
    ContactBroadPhase broad;
    long seen = 0;
    const int updates = 600;
    drive(s, 0.05, updates, speed, rng, broad, seen);
    if (HasFatalFailure()) return;
    // not a vacuous comparison: pairs come into and out of overlap
    EXPECT_GT(seen, 5 * updates) << "speed " << speed;
    // and the list is reused while shapes move less than the margin's share
    if (speed < 0.01) {
      EXPECT_LT(broad.rebuilds(), updates / 2) << "speed " << speed;
      EXPECT_LT(broad.near_pairs(), static_cast<int>(s.pairs.size()) / 2);
    }
  }
}

TEST(ContactBroadPhase, AnyMarginGivesTheSameCandidates) {
  // a margin below the motion per update rebuilds at every update; one far
  // above it keeps (almost) every pair in the list: both stay exact
  for (const double margin : {1e-4, 0.02, 5.0}) {
    std::mt19937 rng(11);
    Scene s = make_scene(60, rng);
    ContactBroadPhase broad;
    long seen = 0;
    drive(s, margin, 300, 0.01, rng, broad, seen);
    if (HasFatalFailure()) return;
    EXPECT_GT(seen, 0);
  }
}

TEST(ContactBroadPhase, InvalidateAndNonFinitePlacementsFallBackToTheFullTest) {
  std::mt19937 rng(3);
  Scene s = make_scene(30, rng);
  ContactBroadPhase broad;
  broad.build(s.bounds, s.surface, s.pairs, 0.05);
  std::vector<int> found;
  broad.find(s.placed, found);
  EXPECT_EQ(found, exhaustive(s));
  EXPECT_EQ(broad.rebuilds(), 1);
  broad.find(s.placed, found);
  EXPECT_EQ(broad.rebuilds(), 1);  // nothing moved
  broad.invalidate();
  broad.find(s.placed, found);
  EXPECT_EQ(broad.rebuilds(), 2);
  // a diverged shape: the list is rebuilt and the shape's pairs fail the test
  s.placed[0].p_WS = Vec3(std::nan(""), 0, 0);
  broad.find(s.placed, found);
  EXPECT_EQ(found, exhaustive(s));
  EXPECT_EQ(broad.rebuilds(), 3);
}

}  // namespace
}  // namespace motive::detail
