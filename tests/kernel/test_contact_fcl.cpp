// The general narrow phase through FCL (kernel/src/contact_fcl.*) against
// independent references: the normal and depth conventions for every pair
// kind against a slab (a shape a set depth into it: normal along the slab's
// outward normal, deepest depth the set overlap, both argument orders);
// round pairs with a set overlap; crossed box and hull edges (the fast path
// finds nothing; overlap along the common normal by construction); a mesh
// box tilted deep into a mesh slab (the depth of its lowest corner); a sphere
// against a mesh ball (two spheres: r1 + r2 - d within 2 %); a hull cube
// resting on a hull cube (Hooke: 4 k delta = m g, k from Fleischmann
// TR-2015-06 evaluated here, within 1 %); a mesh box resting on a mesh plate
// (Hertz over its four corners, then 2 s without drift or energy gain); a
// wheel on a mesh plate (Hertz over its two rim points) and rolling down a
// mesh slope without slip (a = g sin(theta) / 1.5, v = omega r); the serial
// and the TBB loop bitwise equal; a hull without volume refused by name.
#include "support/contact_test_util.h"
#include "contact_fcl.h"
#include "contact_geometry.h"
#include "support/test_meshes.h"
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <numbers>

namespace motive {
namespace {

using detail::PlacedShape;
using detail::RawContact;
using test::hull_box;
using test::icosphere;
using test::mesh_box;

constexpr double kG = 9.81;

// A shape with its FCL geometry, placed.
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

double deepest(const std::vector<RawContact>& k) {
  double d = 0;
  for (const RawContact& c : k) d = std::max(d, c.depth);
  return d;
}

// Every pair kind: a shape whose lowest point is `overlap` below the top
// face (z = 0) of a slab, in both orders: the normal is +z from slab to
// shape (-z with the roles swapped) and the deepest depth the overlap.
TEST(ContactFcl, NormalAndDepthConventionsForEveryPairKind) {
  const double overlap = 0.01;
  const Vec3 slab_h(1, 1, 0.1);
  const std::vector<std::pair<const char*, Placed>> slabs = {
      {"mesh slab", Placed(mesh_box(slab_h), Vec3(0, 0, -0.1))},
      {"hull slab", Placed(hull_box(slab_h), Vec3(0, 0, -0.1))},
      {"box slab", Placed(ContactShape::box(slab_h), Vec3(0, 0, -0.1))},
  };
  const Mat3 lying = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
  const std::vector<std::pair<const char*, Placed>> shapes = {
      {"sphere", Placed(ContactShape::sphere(0.1), Vec3(0.03, 0.02, 0.1 - overlap))},
      {"capsule", Placed(ContactShape::capsule(0.1, 0.1), Vec3(0.03, 0.02, 0.2 - overlap))},
      {"lying capsule", Placed(ContactShape::capsule(0.1, 0.1), Vec3(0.03, 0.02, 0.1 - overlap), lying)},
      {"cylinder", Placed(ContactShape::cylinder(0.1, 0.1), Vec3(0.03, 0.02, 0.1 - overlap))},
      {"lying cylinder", Placed(ContactShape::cylinder(0.1, 0.1), Vec3(0.03, 0.02, 0.1 - overlap), lying)},
      {"box", Placed(ContactShape::box(Vec3::Constant(0.1)), Vec3(0.03, 0.02, 0.1 - overlap))},
      {"hull", Placed(hull_box(Vec3::Constant(0.1)), Vec3(0.03, 0.02, 0.1 - overlap))},
      {"mesh", Placed(mesh_box(Vec3::Constant(0.1)), Vec3(0.03, 0.02, 0.1 - overlap))},
  };
  for (const auto& [slab_name, slab] : slabs)
    for (const auto& [name, shape] : shapes) {
      for (bool shape_first : {true, false}) {
        const std::vector<RawContact> k = shape_first ? collide(shape, slab) : collide(slab, shape);
        std::string what = name;
        what += " vs ";
        what += slab_name;
        if (!shape_first) what += " (swapped)";
        ASSERT_FALSE(k.empty()) << what;
        EXPECT_LE(k.size(), 8u) << what;
        for (const RawContact& c : k) {
          EXPECT_GT((shape_first ? 1 : -1) * c.normal_W.z(), 0.999) << what;
          EXPECT_GT(c.depth, 0) << what;
          EXPECT_NEAR(c.point_W.z(), -0.5 * c.depth, 0.5 * overlap + 1e-9) << what;  // between the surfaces
        }
        EXPECT_NEAR(deepest(k), overlap, 1e-6) << what;
      }
    }
}

// Two boxes, one turned 45 degrees about x (an edge along x at its bottom),
// the other 45 degrees about y (an edge along y at its top), crossed with
// their edges `overlap` into each other: no vertex of either is inside the
// other (the fast path finds nothing); the contact is the edge crossing,
// normal +z, depth the overlap.
TEST(ContactFcl, CrossedBoxEdgesTouchAlongTheCommonNormal) {
  const double h = 0.1, overlap = 0.004, reach = h * std::sqrt(2.0);
  const Mat3 about_x = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitX()).toRotationMatrix();
  const Mat3 about_y = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitY()).toRotationMatrix();
  for (bool hulls : {false, true}) {
    const ContactShape s = hulls ? hull_box(Vec3::Constant(h)) : ContactShape::box(Vec3::Constant(h));
    const Placed upper(s, Vec3(0, 0, reach - overlap), about_x);
    const Placed lower(s, Vec3(0, 0, -reach), about_y);
    std::vector<RawContact> fast;
    detail::collide_fast(upper.placed(), lower.placed(), fast);
    EXPECT_TRUE(fast.empty()) << "the vertex fast path does not see crossed edges";
    const std::vector<RawContact> k = collide(upper, lower);
    ASSERT_EQ(k.size(), 1u) << (hulls ? "hulls" : "boxes");
    EXPECT_NEAR(k[0].normal_W.z(), 1, 1e-6);
    EXPECT_NEAR(k[0].depth, overlap, 1e-6);
    EXPECT_NEAR(k[0].point_W.norm(), 0.5 * overlap, 1e-3);
    EXPECT_TRUE(detail::needs_fcl(s.kind, s.kind));
  }
}

// Round pairs through GJK/EPA, each set up with a known overlap along z:
// crossed lying cylinders and capsules (their closest points on the common
// normal), a sphere on a cylinder's side and on its end face, a capsule on a
// hull.
TEST(ContactFcl, RoundPairsTouchWithTheSetOverlap) {
  const double r = 0.1, h = 0.2, overlap = 0.005;
  const Mat3 along_x = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
  const Mat3 along_y = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
  struct Case {
    const char* name;
    Placed upper, lower;
  };
  const std::vector<Case> cases = {
      {"cylinder x cylinder", Placed(ContactShape::cylinder(r, h), Vec3(0, 0, 2 * r - overlap), along_x),
       Placed(ContactShape::cylinder(r, h), Vec3::Zero(), along_y)},
      {"capsule x capsule", Placed(ContactShape::capsule(r, h), Vec3(0, 0, 2 * r - overlap), along_x),
       Placed(ContactShape::capsule(r, h), Vec3::Zero(), along_y)},
      {"capsule x cylinder", Placed(ContactShape::capsule(r, h), Vec3(0, 0, 2 * r - overlap), along_x),
       Placed(ContactShape::cylinder(r, h), Vec3::Zero(), along_y)},
      {"sphere on cylinder side", Placed(ContactShape::sphere(r), Vec3(0, 0.05, 2 * r - overlap)),
       Placed(ContactShape::cylinder(r, h), Vec3::Zero(), along_y)},
      {"sphere on cylinder end", Placed(ContactShape::sphere(r), Vec3(0.03, 0.02, h + r - overlap)),
       Placed(ContactShape::cylinder(r, h), Vec3::Zero())},
      {"capsule on hull", Placed(ContactShape::capsule(r, h), Vec3(0.03, 0, r + 0.1 - overlap), along_x),
       Placed(hull_box(Vec3(0.5, 0.5, 0.1)), Vec3::Zero())},
  };
  for (const Case& k : cases) {
    EXPECT_TRUE(detail::needs_fcl(k.upper.shape.kind, k.lower.shape.kind)) << k.name;
    const std::vector<RawContact> c = collide(k.upper, k.lower);
    ASSERT_FALSE(c.empty()) << k.name;
    EXPECT_NEAR(deepest(c), overlap, 1e-6) << k.name;
    for (const RawContact& p : c) EXPECT_GT(p.normal_W.z(), 0.999) << k.name;
    const std::vector<RawContact> swapped = collide(k.lower, k.upper);
    ASSERT_FALSE(swapped.empty()) << k.name;
    for (const RawContact& p : swapped) EXPECT_LT(p.normal_W.z(), -0.999) << k.name;
  }
}

// A mesh box tilted about a horizontal axis, its lowest corner deep in a
// mesh slab 1 m thick (further than FCL's own triangle-pair depth is right
// for): the depth is that corner's depth below the slab's top.
TEST(ContactFcl, MeshPairDepthIsTheDeepestVertexDepth) {
  const double h = 0.1;
  const Placed slab(mesh_box(Vec3(1, 1, 0.5)), Vec3(0, 0, -0.5));
  for (double tilt : {0.0, 0.2, 0.5}) {
    const Mat3 R = Eigen::AngleAxisd(tilt, Vec3(1, 2, 0).normalized()).toRotationMatrix();
    double lowest = 0;
    for (int i = 0; i < 8; ++i)
      lowest = std::min(lowest, (R * Vec3(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h)).z());
    for (double depth : {0.01, 0.15}) {
      const Placed box(mesh_box(Vec3::Constant(h)), Vec3(0.1, 0.2, -lowest - depth), R);
      const std::vector<RawContact> k = collide(box, slab);
      ASSERT_FALSE(k.empty());
      EXPECT_NEAR(deepest(k), depth, 1e-9) << "tilt " << tilt;
      for (const RawContact& c : k) EXPECT_GT(c.normal_W.z(), 0.999);
    }
  }
}

// A sphere (r1) against an icosphere mesh (r2, 4 subdivisions: its faces
// lie within 0.1 % of r2 of the sphere) with centres d apart: the depth of
// two spheres, r1 + r2 - d (within 2 %), one point, normal along the line
// of centres.
TEST(ContactFcl, SphereAgainstMeshBallHasTheDepthOfTwoSpheres) {
  const double r1 = 0.2, r2 = 0.5;
  const Placed ball(icosphere(r2, 4), Vec3(0.1, -0.2, 0.3));
  for (const Vec3& dir : {Vec3(0, 0, 1), Vec3(1, 2, 3).normalized(), Vec3(-0.3, 0.9, -0.1).normalized()})
    for (double depth : {0.02, 0.05}) {
      const double d = r1 + r2 - depth;
      const Placed sphere(ContactShape::sphere(r1), ball.p + d * dir);
      const std::vector<RawContact> k = collide(sphere, ball);
      ASSERT_EQ(k.size(), 1u);
      EXPECT_NEAR(k[0].depth, depth, 0.02 * depth) << dir.transpose();
      EXPECT_GT(k[0].normal_W.dot(dir), 0.999);
      EXPECT_EQ(k[0].radius_A, r1);
      const std::vector<RawContact> swapped = collide(ball, sphere);
      ASSERT_EQ(swapped.size(), 1u);
      EXPECT_GT(-swapped[0].normal_W.dot(dir), 0.999);
    }
}

ContactMaterial material(double E, double nu, double e, double mu) {
  ContactMaterial m;
  m.young_modulus = E, m.poisson_ratio = nu, m.restitution = e, m.friction = mu;
  return m;
}

BodyId add_body(System& sys, const std::string& name, double mass, double inertia, const Vec3& p) {
  BodySpec b;
  b.name = name;
  b.mass = mass;
  b.inertia_B = Mat3::Identity() * inertia;
  b.position_W = p;
  return sys.add_body(b);
}

using test::shape_on;

// Hooke: a hull cube (half side h, mass m) on a larger static hull cube
// rests on its four bottom corners, 4 k delta = m g, with
// k = 16/15 sqrt(R) E* (15 m v_c^2 / (16 sqrt(R) E*))^(1/5) (Fleischmann,
// SBEL TR-2015-06), R the vertex contact radius, E* = E / (2 (1 - nu^2)).
TEST(ContactFcl, HullCubeOnHullCubeRestsAtTheHookePenetration) {
  System sys;
  ContactSettings cs;
  cs.model = ContactForceModel::Hooke;
  sys.set_contact_settings(cs);
  const ContactMaterial mat = material(1e7, 0.3, 0.2, 0.5);
  const double h = 0.1, mass = 2, base = 0.3;
  shape_on(sys, "base", kGround, hull_box(Vec3::Constant(base)), mat);
  const BodyId cube = add_body(sys, "cube", mass, mass * h * h * 2 / 3, Vec3(0.05, -0.03, base + h + 1e-3));
  shape_on(sys, "cube", cube, hull_box(Vec3::Constant(h)), mat);
  sys.finalize();
  for (int i = 0; i < 1500; ++i) sys.step(2e-3);
  const double E = mat.young_modulus / (2 * (1 - mat.poisson_ratio * mat.poisson_ratio));
  const double R = ContactShape().contact_radius, vc = cs.characteristic_speed;
  const double k = 16.0 / 15.0 * std::sqrt(R) * E * std::pow(15 * mass * vc * vc / (16 * std::sqrt(R) * E), 0.2);
  const double expected = mass * kG / (4 * k);
  EXPECT_EQ(sys.contacts().size(), 4u);
  EXPECT_NEAR(base + h - sys.body(cube).p_W.z(), expected, 0.01 * expected);
  EXPECT_LT(sys.body(cube).v_W.norm(), 1e-6);
}

// A mesh box dropped 5 mm onto a static mesh plate settles at the Hertz
// penetration of its four corners and then stays: over 2 s it moves less
// than 1 mm and the total energy does not grow.
TEST(ContactFcl, MeshBoxOnMeshPlateStaysAtRest) {
  System sys;
  const ContactMaterial mat = material(1e7, 0.3, 0.3, 0.6);
  const double h = 0.1, mass = 5;
  shape_on(sys, "plate", kGround, mesh_box(Vec3(1, 1, 0.05)), mat);
  const BodyId box = add_body(sys, "box", mass, mass * h * h * 2 / 3, Vec3(0.2, 0.1, 0.05 + h + 5e-3));
  shape_on(sys, "box", box, mesh_box(Vec3::Constant(h)), mat);
  sys.finalize();
  const double step = 2e-3;
  for (int i = 0; i < 500; ++i) sys.step(step);
  const Vec3 settled = sys.body(box).p_W;
  const double energy = sys.total_energy();
  // on its four corners: 4 * 4/3 E* sqrt(R) delta^(3/2) = m g (Johnson 1985,
  // eq. 4.23), R the vertex contact radius
  const double E = mat.young_modulus / (2 * (1 - mat.poisson_ratio * mat.poisson_ratio));
  const double hertz = std::pow(mass * kG / (4 * 4.0 / 3.0 * E * std::sqrt(ContactShape().contact_radius)), 2.0 / 3.0);
  EXPECT_NEAR(0.05 + h - settled.z(), hertz, 0.01 * hertz);
  double drift = 0, gain = -1e300;
  for (int i = 0; i < 1000; ++i) {
    sys.step(step);
    drift = std::max(drift, (sys.body(box).p_W - settled).norm());
    gain = std::max(gain, sys.total_energy() - energy);
  }
  EXPECT_LT(drift, 1e-3);
  EXPECT_LE(gain, 1e-9 * mass * kG * h);
  EXPECT_EQ(sys.contacts().size(), 4u);
}

// A wheel (cylinder, axis y) resting on a static mesh plate as on a plane:
// its two rim points (the generator line's ends) carry m g by Hertz,
// 2 * 4/3 E* sqrt(r) delta^(3/2) = m g (Johnson 1985, eq. 4.23).
TEST(ContactFcl, CylinderRestsOnAMeshPlateAtTheHertzPenetration) {
  const ContactMaterial mat = material(2e7, 0.3, 0.3, 0.8);
  const double r = 0.3, mass = 20;
  for (bool fine : {false, true}) {
    System sys;
    // the plate: two triangles, or a 20 x 20 grid of them
    ContactShape plate = mesh_box(Vec3(2, 2, 0.1));
    if (fine) {
      std::vector<Vec3> v;
      std::vector<std::array<int, 3>> t;
      const int n = 20;
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) v.emplace_back(-2 + 4.0 * i / n, -2 + 4.0 * j / n, 0.1);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const int a = j * (n + 1) + i;
          t.push_back({a, a + 1, a + n + 2});
          t.push_back({a, a + n + 2, a + n + 1});
        }
      plate = ContactShape::mesh(v, t);  // an open surface, wound upwards
    }
    shape_on(sys, "plate", kGround, plate, mat);
    BodySpec b;
    b.name = "wheel";
    b.mass = mass;
    b.inertia_B = Vec3(1, 1.8, 1).asDiagonal();
    b.position_W = Vec3(0.13, 0.07, 0.1 + r + 1e-3);
    const BodyId wheel = sys.add_body(b);
    ContactShape cyl = ContactShape::cylinder(r, 0.12);
    cyl.R_BS = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
    shape_on(sys, "wheel", wheel, cyl, mat);
    sys.finalize();
    for (int i = 0; i < 1500; ++i) sys.step(2e-3);
    const double E = mat.young_modulus / (2 * (1 - mat.poisson_ratio * mat.poisson_ratio));
    const double expected = std::pow(mass * kG / (2 * 4.0 / 3.0 * E * std::sqrt(r)), 2.0 / 3.0);
    EXPECT_EQ(sys.contacts().size(), 2u) << (fine ? "grid" : "two triangles");
    EXPECT_NEAR(0.1 + r - sys.body(wheel).p_W.z(), expected, 0.01 * expected) << (fine ? "grid" : "two triangles");
  }
}

// A solid cylinder (I = m r^2 / 2) released on a static mesh slope (a grid
// of 0.25 m triangles tilted by theta = 10 degrees, mu = 0.8 > tan theta):
// it rolls without slip, a = g sin(theta) / (1 + I / (m r^2)) and
// v = omega r, across the triangles' edges.
TEST(ContactFcl, WheelRollsDownAMeshSlopeWithoutSlip) {
  const double theta = 10 * std::numbers::pi / 180;
  System sys;
  const ContactMaterial m = material(2e8, 0.3, 0.3, 0.8);
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  const int nx = 160, ny = 16;  // 40 m x 4 m
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) v.emplace_back(-20 + 0.25 * i, -2 + 0.25 * j, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i;
      t.push_back({a, a + 1, a + nx + 2});
      t.push_back({a, a + nx + 2, a + nx + 1});
    }
  ContactShape slope = ContactShape::mesh(v, t);
  slope.R_BS = Eigen::AngleAxisd(theta, Vec3::UnitY()).toRotationMatrix();
  shape_on(sys, "slope", kGround, slope, m);
  const double r = 0.3, mass = 20, I = 0.5 * mass * r * r;
  BodySpec b;
  b.name = "wheel";
  b.mass = mass;
  b.inertia_B = Vec3(I, I, I).asDiagonal();
  b.position_W = r * Vec3(std::sin(theta), 0, std::cos(theta));
  b.orientation_WB = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
  const BodyId wheel = sys.add_body(b);
  shape_on(sys, "tire", wheel, ContactShape::cylinder(r, 0.1), m);
  sys.finalize();
  const Vec3 down(std::cos(theta), 0, -std::sin(theta));
  for (int i = 0; i < 500; ++i) sys.step(2e-3);
  const double v0 = sys.body(wheel).v_W.dot(down);
  for (int i = 0; i < 500; ++i) sys.step(2e-3);
  const double v1 = sys.body(wheel).v_W.dot(down);
  const double a_expected = kG * std::sin(theta) / (1 + I / (mass * r * r));
  EXPECT_NEAR(v1 - v0, a_expected, 0.01 * a_expected);
  EXPECT_NEAR(std::abs(sys.body(wheel).w_W().y()) * r, v1, 0.01 * v1);
  EXPECT_EQ(sys.contacts().size(), 2u);
}

double max_speed(const System& sys, int bodies) {
  double v = 0;
  for (int b = 1; b <= bodies; ++b) v = std::max(v, sys.body(BodyId{b}).v_W.norm());
  return v;
}

// A pile of hulls, mesh boxes, capsules and cylinders on a mesh plate and a
// second layer of hulls and mesh boxes on them (every pair through FCL),
// with the serial and the TBB pair loop.
std::vector<double> pile_state(bool parallel, int steps) {
  System sys;
  ContactSettings cs;
  cs.parallel = parallel;
  cs.parallel_min_pairs = 1;
  sys.set_contact_settings(cs);
  const ContactMaterial m = material(1e7, 0.3, 0.3, 0.5);
  shape_on(sys, "plate", kGround, mesh_box(Vec3(1, 1, 0.05)), m);
  int k = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j, ++k) {
      const Vec3 p(0.19 * i + 0.01 * j, 0.19 * j, 0.05 + 0.135 + 0.005 * ((i + j) % 3));
      const BodyId b = add_body(sys, "b" + std::to_string(k), 1, 0.004, p);
      const ContactShape s = k % 4 == 0   ? hull_box(Vec3::Constant(0.09))
                             : k % 4 == 1 ? mesh_box(Vec3::Constant(0.09))
                             : k % 4 == 2 ? ContactShape::capsule(0.08, 0.05)
                                          : ContactShape::cylinder(0.09, 0.06);
      shape_on(sys, "b" + std::to_string(k), b, s, m);
    }
  // a second layer dropped across the first's gaps: body-body pairs, edges
  // on edges
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j, ++k) {
      const Vec3 p(0.095 + 0.19 * i, 0.095 + 0.19 * j, 0.05 + 0.27 + 0.09 + 0.01 + 0.005 * i);
      const BodyId b = add_body(sys, "b" + std::to_string(k), 1, 0.004, p);
      shape_on(sys, "b" + std::to_string(k), b, k % 2 ? hull_box(Vec3::Constant(0.09)) : mesh_box(Vec3::Constant(0.09)),
               m);
    }
  sys.finalize();
  int body_body = 0;
  double fastest = 0;
  for (int i = 0; i < steps; ++i) {
    sys.step(2e-3);
    fastest = std::max(fastest, max_speed(sys, k));
    for (const ContactPoint& c : sys.contacts()) body_body += c.shape_C != 0;
  }
  // a sane pile: nothing thrown (the drop reaches 1.1 m/s), bodies on bodies
  EXPECT_LT(fastest, 2.0);
  EXPECT_GT(body_body, 100);
  return test::state_and_contact_forces(sys);
}

TEST(ContactFcl, SerialAndParallelLoopsAreBitwiseIdentical) {
  test::expect_bitwise_equal(pile_state(false, 200), pile_state(true, 200));
}

// Every pair of body shapes is now supported; what remains refused is a
// shape FCL cannot be given: a flat "hull", named at finalize.
TEST(ContactFcl, AHullWithoutVolumeIsRefusedNamingTheShape) {
  for (ShapeKind a : {ShapeKind::Sphere, ShapeKind::Box, ShapeKind::Cylinder, ShapeKind::Capsule, ShapeKind::ConvexHull,
                      ShapeKind::Mesh})
    for (ShapeKind c : {ShapeKind::Sphere, ShapeKind::Box, ShapeKind::Cylinder, ShapeKind::Capsule,
                        ShapeKind::ConvexHull, ShapeKind::Mesh, ShapeKind::Plane, ShapeKind::HeightField})
      EXPECT_TRUE(detail::pair_supported(a, c));
  System sys;
  const BodyId b = add_body(sys, "ball", 1, 0.01, Vec3(0, 0, 1));
  shape_on(sys, "ball", b, ContactShape::sphere(0.1), ContactMaterial{});
  shape_on(sys, "flat hull", kGround, ContactShape::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}),
           ContactMaterial{});
  try {
    sys.finalize();
    FAIL() << "a flat hull was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("contact shape 'flat hull'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("volume"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace motive
