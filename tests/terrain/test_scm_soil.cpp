// The SCM soil model (plugins/terrain/scm/scm_soil.h) against independent
// references: vertical rays against each shape kind (closed-form geometry);
// a plate pressed under a known load in a System sinks to Bekker's depth
// (Wong, Theory of Ground Vehicles, eq. 2.52); a dragged plate's shear
// follows Janosi-Hanamoto and saturates at c + p tan(phi) (Wong eq. 2.56);
// unloading and reloading follow the elastic stiffness; memory follows the
// touched area; 1 and 2 threads give bitwise identical results.
#include "hull_mesh.h"
#include "scm_soil.h"
#include "scm_terrain.h"
#include "vertical_ray.h"

#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <numbers>

namespace motive::plugins::scm {
namespace {

constexpr double kPi = std::numbers::pi;

Params soil_params() {
  Params p;
  p.length = 4, p.width = 4, p.spacing = 0.1;
  p.bekker_kphi = 1e6, p.bekker_kc = 2e4, p.bekker_n = 1.1;
  p.cohesion = 1000, p.friction_angle = 30 * kPi / 180, p.janosi_k = 0.005;
  p.elastic_stiffness = 2e8, p.damping = 3e4;
  return p;
}

Eigen::Isometry3d at(const Vec3& p, const Mat3& R = Mat3::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// ---- rays -----------------------------------------------------------------

TEST(ScmVerticalRay, SphereCylinderBoxCapsuleAgreeWithGeometry) {
  const Vec3 c(0.3, -0.2, 1.0);
  const ContactShape sphere = ContactShape::sphere(0.5);
  // sphere: the lower cap at horizontal distance rho
  const double rho = std::hypot(0.1, 0.2);
  EXPECT_NEAR(*lowest_entry_height(sphere, at(c), 0.4, -0.4), 1.0 - std::sqrt(0.25 - rho * rho), 1e-12);
  EXPECT_FALSE(lowest_entry_height(sphere, at(c), 0.9, -0.2));

  // a wheel: cylinder with its axis along world y (z_S -> y_W)
  const ContactShape wheel = ContactShape::cylinder(0.5, 0.1);
  const Mat3 R_WS = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
  EXPECT_NEAR(*lowest_entry_height(wheel, at(c, R_WS), 0.3 + 0.3, -0.2 + 0.05), 1.0 - 0.4, 1e-12);
  EXPECT_FALSE(lowest_entry_height(wheel, at(c, R_WS), 0.3, -0.2 + 0.11));  // beside the tread

  // box tilted by a about y: the underside is the plane through the lowest
  // edge, z = zc - hx sin a - hz cos a + (x - xc) tan a near the centre line
  const ContactShape box = ContactShape::box(Vec3(0.5, 0.3, 0.1));
  const double a = 0.3;
  const Mat3 R_tilt = Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix();
  // the bottom face z_S = -0.1: its points are c + R (x_S, y_S, -0.1); at x_W = xc
  // (x_S cos a - 0.1 sin a = 0 -> x_S = 0.1 tan a) the height is zc + (-x_S sin a - 0.1 cos a)
  const double xs = 0.1 * std::tan(a);
  EXPECT_NEAR(*lowest_entry_height(box, at(c, R_tilt), c.x(), c.y()), c.z() - xs * std::sin(a) - 0.1 * std::cos(a),
              1e-12);

  // capsule along x: a ball at its end
  const ContactShape capsule = ContactShape::capsule(0.2, 0.4);
  const Mat3 R_x = Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()).toRotationMatrix();
  EXPECT_NEAR(*lowest_entry_height(capsule, at(c, R_x), c.x() + 0.4 + 0.1, c.y()), 1.0 - std::sqrt(0.04 - 0.01),
              1e-12);
  EXPECT_NEAR(*lowest_entry_height(capsule, at(c, R_x), c.x() + 0.1, c.y()), 0.8, 1e-12);
}

// A shape that encloses the box of half extents (0.5, 0.3, 0.1) exactly
// (the box as a mesh, or a hull of its corners), tilted: the rays enter it
// where they enter the box primitive.
void expect_entry_heights_of_the_box(const ContactShape& mesh) {
  const ContactShape box = ContactShape::box(Vec3(0.5, 0.3, 0.1));
  const Mat3 R = (Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.2, Vec3::UnitX())).toRotationMatrix();
  const Eigen::Isometry3d X = at(Vec3(0, 0, 0.5), R);
  int hits = 0;
  for (double x = -0.6; x <= 0.6; x += 0.07)
    for (double y = -0.5; y <= 0.5; y += 0.07) {
      const auto m = lowest_entry_height(mesh, X, x, y), b = lowest_entry_height(box, X, x, y);
      ASSERT_EQ(m.has_value(), b.has_value()) << x << ", " << y;
      if (m) {
        EXPECT_NEAR(*m, *b, 1e-12);
        ++hits;
      }
    }
  EXPECT_GT(hits, 50);
}

TEST(ScmVerticalRay, ClosedMeshCubeMatchesTheBox) {
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 0.5 : -0.5, k & 2 ? 0.3 : -0.3, k & 4 ? 0.1 : -0.1);
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const ContactShape mesh = ContactShape::mesh(v, t);
  expect_entry_heights_of_the_box(mesh);
}

// A convex hull of a box's corners (and its centre, inside) seen by the rays
// as the mesh of its faces: the same entry heights as the box primitive; a
// flat hull and one of too many vertices are refused.
TEST(ScmVerticalRay, ConvexHullMeshMatchesTheBox) {
  std::vector<Vec3> v{Vec3::Zero()};
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 0.5 : -0.5, k & 2 ? 0.3 : -0.3, k & 4 ? 0.1 : -0.1);
  const std::optional<ContactShape> mesh = plugins::scm::hull_as_mesh(ContactShape::convex_hull(v));
  ASSERT_TRUE(mesh.has_value());
  EXPECT_EQ(mesh->kind, ShapeKind::Mesh);
  expect_entry_heights_of_the_box(*mesh);
  std::vector<Vec3> flat;
  for (int k = 0; k < 6; ++k) flat.emplace_back(std::cos(k), std::sin(k), 0);
  EXPECT_FALSE(plugins::scm::hull_as_mesh(ContactShape::convex_hull(flat)).has_value());
  std::vector<Vec3> many;
  for (int k = 0; k <= plugins::scm::kMaxHullVertices; ++k)
    many.emplace_back(std::cos(0.7 * k) * std::sin(0.3 * k + 0.1), std::sin(0.7 * k) * std::sin(0.3 * k + 0.1), std::cos(0.3 * k + 0.1));
  EXPECT_FALSE(plugins::scm::hull_as_mesh(ContactShape::convex_hull(many)).has_value());
}

// The binned world-frame mesh gives the box's underside too (below z_max),
// and nothing where the box lies wholly above z_max.
TEST(ScmVerticalRay, PreparedMeshMatchesTheBoxBelowTheSoilTop) {
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 0.5 : -0.5, k & 2 ? 0.3 : -0.3, k & 4 ? 0.1 : -0.1);
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const ContactShape mesh = ContactShape::mesh(v, t);
  const ContactShape box = ContactShape::box(Vec3(0.5, 0.3, 0.1));
  const Mat3 R = (Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.2, Vec3::UnitX())).toRotationMatrix();
  const Eigen::Isometry3d X = at(Vec3(0, 0, 0.05), R);
  PreparedMesh prepared;
  prepared.prepare(mesh, X, 0.0, 0.05);
  int hits = 0;
  for (double x = -0.6; x <= 0.6; x += 0.031)
    for (double y = -0.5; y <= 0.5; y += 0.029) {
      const auto b = lowest_entry_height(box, X, x, y);
      const auto m = prepared.lowest_entry_height(x, y);
      if (b && *b < -1e-9) {
        ASSERT_TRUE(m) << x << ", " << y;
        EXPECT_NEAR(*m, *b, 1e-12);
        ++hits;
      }
    }
  EXPECT_GT(hits, 50);
  prepared.prepare(mesh, at(Vec3(0, 0, 0.5), R), 0.0, 0.05);
  EXPECT_TRUE(prepared.empty());
}

// The world bounding box of each shape holds points sampled on its surface
// and is touched by them (tight to 1 %).
TEST(ScmVerticalRay, WorldHalfExtentsBoundTheShapes) {
  const Mat3 R = (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.5, Vec3::UnitX())).toRotationMatrix();
  const ContactShape shapes[] = {ContactShape::box(Vec3(0.5, 0.3, 0.1)), ContactShape::cylinder(0.467, 0.127),
                                 ContactShape::capsule(0.2, 0.4), ContactShape::sphere(0.3)};
  for (const ContactShape& s : shapes) {
    const Vec3 e = world_half_extents(s, R);
    Vec3 reach = Vec3::Zero();
    for (int a = 0; a < 200; ++a)
      for (int b = 0; b <= 100; ++b) {
        const double th = 2 * kPi * a / 200, u = -1 + 2.0 * b / 100;
        Vec3 p_S;
        switch (s.kind) {
          case ShapeKind::Box: p_S = Vec3(std::cos(th), std::sin(th), u).cwiseMax(-1).cwiseMin(1).cwiseProduct(s.half_extents); break;
          case ShapeKind::Cylinder: p_S = Vec3(s.radius * std::cos(th), s.radius * std::sin(th), u * s.half_length); break;
          case ShapeKind::Capsule: {
            const double ph = kPi * b / 100 - kPi / 2;  // ball ends around the segment ends
            p_S = Vec3(s.radius * std::cos(ph) * std::cos(th), s.radius * std::cos(ph) * std::sin(th),
                       (ph >= 0 ? s.half_length : -s.half_length) + s.radius * std::sin(ph));
            break;
          }
          default: {
            const double ph = kPi * b / 100 - kPi / 2;
            p_S = s.radius * Vec3(std::cos(ph) * std::cos(th), std::cos(ph) * std::sin(th), std::sin(ph));
          }
        }
        if (s.kind == ShapeKind::Box) {  // the corners as well
          p_S = Vec3(a & 1 ? 1 : -1, a & 2 ? 1 : -1, a & 4 ? 1 : -1).cwiseProduct(s.half_extents);
        }
        const Vec3 p_W = R * p_S;
        for (int k = 0; k < 3; ++k) {
          EXPECT_LE(std::abs(p_W[k]), e[k] + 1e-12);
          reach[k] = std::max(reach[k], std::abs(p_W[k]));
        }
      }
    for (int k = 0; k < 3; ++k) EXPECT_GT(reach[k], 0.99 * e[k]) << static_cast<int>(s.kind) << " axis " << k;
  }
}

// The row caster gives, node for node, the heights of lowest_entry_height
// (the per-ray reference) for every kind it handles, tilted and turned.
TEST(ScmVerticalRay, RowCasterMatchesTheSingleRays) {
  const ContactShape shapes[] = {ContactShape::box(Vec3(0.5, 0.3, 0.1)), ContactShape::cylinder(0.467, 0.127),
                                 ContactShape::capsule(0.2, 0.4), ContactShape::sphere(0.3)};
  const Mat3 rotations[] = {Mat3::Identity(), Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix(),
                            (Eigen::AngleAxisd(0.8, Vec3::UnitZ()) * Eigen::AngleAxisd(-1.4, Vec3::UnitX()))
                                .toRotationMatrix()};
  const double x_min = -1.0, dx = 0.013;
  int hits = 0;
  for (const ContactShape& s : shapes)
    for (const Mat3& R : rotations) {
      // off the grid's lines, so that no ray grazes a side (where round-off decides)
      const Eigen::Isometry3d X = at(Vec3(0.1037, -0.0513, 0.2), R);
      RowRayCaster caster;
      caster.prepare(s, X);
      for (double y = -0.7; y <= 0.7; y += 0.031) {
        std::vector<double> z(160);
        caster.cast_row(y, x_min, dx, 0, 160, z.data());
        for (int k = 0; k < 160; ++k) {
          const auto ref = lowest_entry_height(s, X, x_min + k * dx, y);
          ASSERT_EQ(ref.has_value(), z[k] < std::numeric_limits<double>::infinity())
              << static_cast<int>(s.kind) << " " << k << ", " << y << " " << (ref ? *ref : 0.0);
          if (ref) {
            EXPECT_NEAR(z[k], *ref, 1e-12);
            ++hits;
          }
        }
      }
    }
  EXPECT_GT(hits, 5000);
}

// Every node whose ray enters a shape below z_top lies in the footprint's
// rows (brute force over a grid around the shape's whole bounding box), for
// wheels steered, cambered and sunk to various depths, tilted boxes,
// capsules and spheres; and the footprint of a level wheel is the contact
// rectangle (chord 2 sqrt(2 r d) by the width), much smaller than its side view.
TEST(ScmFootprint, HoldsEveryNodeTheShapeReachesBelowTheTop) {
  const ContactShape shapes[] = {ContactShape::cylinder(0.467, 0.127), ContactShape::box(Vec3(0.5, 0.3, 0.1)),
                                 ContactShape::capsule(0.2, 0.4), ContactShape::sphere(0.3)};
  const double dx = 0.01, z_top = 0.0;
  int inside = 0;
  for (const ContactShape& s : shapes)
    for (double yaw : {0.0, 0.4, kPi / 4, 1.3})
      for (double tilt : {0.0, 0.1, 0.7, kPi / 2})
        for (double depth : {0.001, 0.03, 0.2}) {
          const Mat3 R = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(tilt, Vec3::UnitX()) *
                          Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()))
                             .toRotationMatrix();
          const Vec3 e = world_half_extents(s, R);
          const Eigen::Isometry3d X = at(Vec3(0.0031, -0.0017, z_top + e.z() - depth), R);
          Footprint fp;
          ASSERT_TRUE(fp.prepare(s, X, z_top));
          for (double y = -e.y() - 2 * dx; y <= e.y() + 2 * dx; y += dx)
            for (double x = -e.x() - 2 * dx; x <= e.x() + 2 * dx; x += dx) {
              const auto z = lowest_entry_height(s, X, x, y);
              if (!z || !(*z < z_top)) continue;
              double lo = 0, hi = 0;
              ASSERT_TRUE(fp.x_range(y, lo, hi)) << "yaw " << yaw << " tilt " << tilt << " depth " << depth;
              EXPECT_LE(lo, x + 1e-12) << "yaw " << yaw << " tilt " << tilt << " depth " << depth << " y " << y;
              EXPECT_GE(hi, x - 1e-12) << "yaw " << yaw << " tilt " << tilt << " depth " << depth << " y " << y;
              ++inside;
            }
          const Eigen::Isometry3d above = at(Vec3(0, 0, z_top + e.z() + 0.01), R);
          EXPECT_FALSE(fp.prepare(s, above, z_top));
        }
  EXPECT_GT(inside, 10000);
  // a level wheel 2 cm deep, axis along y: a rectangle 2 sqrt(2 r d - d^2) long, 2 h wide
  const double r = 0.467, h = 0.127, d = 0.02, chord = std::sqrt(2 * r * d - d * d);
  Footprint fp;
  ASSERT_TRUE(fp.prepare(ContactShape::cylinder(r, h), at(Vec3(0, 0, r - d), Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix()), 0.0));
  EXPECT_NEAR(fp.y_min(), -h, 1e-12);
  EXPECT_NEAR(fp.y_max(), h, 1e-12);
  double lo = 0, hi = 0;
  ASSERT_TRUE(fp.x_range(0.05, lo, hi));
  EXPECT_NEAR(lo, -chord, 1e-12);
  EXPECT_NEAR(hi, chord, 1e-12);
}

// ---- plate pressed into the soil -------------------------------------------

// Bekker's depth for pressure p on a square plate of side L: b = 2A/P = L/2
// (Chrono's choice, scm_soil.h), z = (p / (k_c/b + k_phi))^(1/n).
double bekker_depth(const Params& s, double pressure, double b) {
  return std::pow(pressure / (s.bekker_kc / b + s.bekker_kphi), 1 / s.bekker_n);
}

TEST(ScmPlate, SinksToTheBekkerDepthUnderAKnownLoad) {
  const Params s = soil_params();
  SCMTerrain terrain(s);
  System system;
  system.set_gravity(Vec3::Zero());
  // a 1 m x 1 m plate whose edges lie midway between node lines: 10 x 10 nodes,
  // exactly its area
  BodySpec plate;
  plate.name = "plate";
  plate.mass = 100;
  plate.inertia_B = Vec3(10, 10, 20).asDiagonal();
  plate.position_W = Vec3(0.05, 0.05, 0.05 + 1e-4);
  const BodyId id = system.add_body(plate);
  ContactShapeSpec shape;
  shape.name = "plate box";
  shape.body = id;
  shape.shape = ContactShape::box(Vec3(0.5, 0.5, 0.05));
  system.add_contact_shape(shape);
  terrain.initialize(BuildContext(system));
  system.finalize();

  const double load = 20000;  // N, ramped over 0.5 s, then held
  const double h = 2e-4;
  for (int k = 0; k < 10000; ++k) {
    const double t = system.time();
    system.clear_external_loads();
    ASSERT_TRUE(terrain.synchronize(t, {}).ok);
    system.add_external_force(id, Vec3(0, 0, -load * std::min(1.0, t / 0.5)), system.body(id).p_W);
    system.step(h);
  }
  ASSERT_EQ(terrain.last_loads().size(), 1u);
  EXPECT_EQ(terrain.last_loads()[0].nodes, 100);
  EXPECT_NEAR(terrain.last_loads()[0].b, 0.5, 1e-12);
  const double depth = -(system.body(id).p_W.z() - 0.05);
  const double expected = bekker_depth(s, load / 1.0, 0.5);
  EXPECT_NEAR(depth, expected, 0.02 * expected) << "depth " << depth << " m, Bekker " << expected << " m";
  std::cout << "plate depth " << depth << " m, Bekker " << expected << " m\n";
  // and the soil carries the load
  EXPECT_NEAR(terrain.last_loads()[0].force_W.z(), load, 0.01 * load);
}

// ---- prescribed plate: shear and unloading -----------------------------------

struct PrescribedPlate {
  ContactShape box = ContactShape::box(Vec3(0.5, 0.5, 0.05));
  SoilContactBody body(double x, double bottom_z, const Vec3& v_W) const {
    SoilContactBody b;
    b.body = BodyId{1};
    b.shape = &box;
    b.X_WS = at(Vec3(0.05 + x, 0.05, bottom_z + 0.05));
    b.p_W = b.X_WS.translation();
    b.v_W = v_W;
    return b;
  }
};

// Presses the plate at 1 cm/s from just above the soil to depth s0 and holds it.
void press(SoilGrid& soil, const PrescribedPlate& plate, double s0, double dt) {
  for (double z = 1e-3; z > -s0; z -= 0.01 * dt) {
    const SoilContactBody b = plate.body(0, std::max(z, -s0), Vec3(0, 0, -0.01));
    soil.update({&b, 1}, dt);
  }
  const SoilContactBody b = plate.body(0, -s0, Vec3::Zero());
  soil.update({&b, 1}, dt);
}

TEST(ScmPlate, DraggedPlateShearFollowsJanosiAndSaturatesAtMohrCoulomb) {
  const Params s = soil_params();
  SoilGrid soil(s);
  PrescribedPlate plate;
  const double s0 = 0.02, dt = 1e-3, v = 0.05;
  press(soil, plate, s0, dt);
  const double p = (s.bekker_kc / 0.5 + s.bekker_kphi) * std::pow(s0, s.bekker_n);  // Bekker at s0, b = 0.5 m
  const double tau_max = s.cohesion + p * std::tan(s.friction_angle);
  double last = 0;
  // 0.9 s at 5 cm/s: 4.5 cm, less than the 5 cm margin of the plate's edges
  // to the next node line, so the same 100 nodes stay in contact
  for (int k = 1; k <= 900; ++k) {
    const SoilContactBody b = plate.body(v * k * dt, -s0, Vec3(v, 0, 0));
    const SoilLoad l = soil.update({&b, 1}, dt)[0];
    ASSERT_EQ(l.nodes, 100);
    const double j = v * k * dt;  // shear displacement since the drag began
    const double tau = tau_max * (1 - std::exp(-j / s.janosi_k));
    EXPECT_NEAR(l.force_W.z(), p * 1.0, 1e-9 * p);
    EXPECT_NEAR(l.force_W.x(), -tau * 1.0, 1e-9 * tau_max) << "j = " << j;
    EXPECT_NEAR(l.force_W.y(), 0, 1e-9);
    last = -l.force_W.x();
  }
  // saturated: j = 9 K
  EXPECT_NEAR(last, tau_max, 2e-4 * tau_max);
}

TEST(ScmPlate, UnloadingAndReloadingFollowTheElasticStiffness) {
  const Params s = soil_params();
  SoilGrid soil(s);
  PrescribedPlate plate;
  const double s0 = 0.02, dt = 1e-3;
  press(soil, plate, s0, dt);
  const double p0 = (s.bekker_kc / 0.5 + s.bekker_kphi) * std::pow(s0, s.bekker_n);
  const double rebound = p0 / s.elastic_stiffness;  // elastic sinkage at s0
  const double plastic = soil.node(20, 20)->plastic_sinkage;  // a node under the plate
  EXPECT_NEAR(plastic, s0 - rebound, 1e-12);
  // lift by fractions of the rebound (at rest: no damping): p = p0 - K_e d
  for (double f : {0.1, 0.4, 0.8, 0.95, 0.4, 0.0}) {
    const SoilContactBody b = plate.body(0, -s0 + f * rebound, Vec3::Zero());
    const SoilLoad l = soil.update({&b, 1}, dt)[0];
    EXPECT_NEAR(l.force_W.z(), (p0 - s.elastic_stiffness * f * rebound) * 1.0, 1e-6 * p0) << f;
    EXPECT_NEAR(soil.node(20, 20)->plastic_sinkage, plastic, 1e-15);
  }
  // lifted past the rebound: out of contact, the surface stays at the plastic sinkage
  const SoilContactBody up = plate.body(0, -s0 + 1.5 * rebound, Vec3::Zero());
  EXPECT_EQ(soil.update({&up, 1}, dt)[0].nodes, 0);
  EXPECT_NEAR(soil.height(0.0, 0.0), -plastic, 1e-12);
  // pressed deeper than before: back on Bekker's curve
  const SoilContactBody deep = plate.body(0, -1.5 * s0, Vec3::Zero());
  const double p_deep = (s.bekker_kc / 0.5 + s.bekker_kphi) * std::pow(1.5 * s0, s.bekker_n);
  EXPECT_NEAR(soil.update({&deep, 1}, dt)[0].force_W.z(), p_deep, 1e-9 * p_deep);
}

// A 1 m x 1 m plate of the given shape pressed 2 cm in carries Bekker's
// pressure over its 100 nodes.
void expect_bekker_pressure(const ContactShape& shape) {
  const Params s = soil_params();
  SoilGrid soil(s);
  PrescribedPlate plate;
  plate.box = shape;
  const double s0 = 0.02;
  press(soil, plate, s0, 1e-3);
  const SoilContactBody b = plate.body(0, -s0, Vec3::Zero());
  const SoilLoad l = soil.update({&b, 1}, 1e-3)[0];
  const double p = (s.bekker_kc / 0.5 + s.bekker_kphi) * std::pow(s0, s.bekker_n);
  EXPECT_EQ(l.nodes, 100);
  EXPECT_NEAR(l.force_W.z(), p * 1.0, 1e-9 * p);
}

std::vector<Vec3> plate_corners() {
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.05 : -0.05);
  return v;
}

TEST(ScmPlate, MeshPlateCarriesBekkersPressure) {
  expect_bekker_pressure(ContactShape::mesh(plate_corners(), {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4},
                                                              {1, 5, 4}, {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6},
                                                              {1, 3, 5}, {3, 7, 5}}));
}

TEST(ScmPlate, HullPlateCarriesBekkersPressure) {
  expect_bekker_pressure(*plugins::scm::hull_as_mesh(ContactShape::convex_hull(plate_corners())));
}

// Bulldozing moves soil, it neither makes nor destroys it: after a plate is
// pressed in, the volume under the plastic surface equals the volume heaped
// on the rim (flow factor 1); erosion spreads the heap lower.
double heap_after_press(int erosion_iterations, double* net_volume, double* displaced) {
  Params s = soil_params();
  s.bulldozing = true, s.flow_factor = 1, s.erosion_angle = 30 * kPi / 180;
  s.erosion_iterations = erosion_iterations;
  SoilGrid soil(s);
  PrescribedPlate plate;
  press(soil, plate, 0.03, 1e-3);
  const SoilContactBody up = plate.body(0, 0.2, Vec3::Zero());  // lifted off
  soil.update({&up, 1}, 1e-3);
  double net = 0, pushed = 0, heap = 0;
  soil.for_each_node([&](int, int, const SoilNode& n) {
    net += n.plastic_sinkage * s.spacing * s.spacing;
    pushed += std::max(0.0, n.plastic_sinkage) * s.spacing * s.spacing;
    heap = std::max(heap, -n.plastic_sinkage);
  });
  *net_volume = net, *displaced = pushed;
  return heap;
}

TEST(ScmBulldozing, ConservesVolumeAndHeapsTheRim) {
  double net = 0, pushed = 0;
  const double heap_1 = heap_after_press(1, &net, &pushed);
  EXPECT_GT(pushed, 0.02);  // 1 m^2 pressed ~3 cm
  EXPECT_NEAR(net, 0, 1e-12 * pushed);
  EXPECT_GT(heap_1, 0.01);
  const double heap_30 = heap_after_press(30, &net, &pushed);
  EXPECT_NEAR(net, 0, 1e-12 * pushed);
  EXPECT_LT(heap_30, heap_1);
  EXPECT_GT(heap_30, 0);
}

// ---- storage and determinism -------------------------------------------------

TEST(ScmGrid, StoresOnlyTheTouchedNodes) {
  Params s = soil_params();
  s.length = s.width = 100, s.spacing = 0.02;  // 25 million nodes on the patch
  SoilGrid soil(s);
  const ContactShape ball = ContactShape::sphere(0.3);
  for (int k = 0; k <= 1000; ++k) {
    SoilContactBody b;
    b.shape = &ball;
    b.X_WS = at(Vec3(-10 + 0.01 * k, 0.0, 0.28));  // 2 cm deep
    b.p_W = b.X_WS.translation();
    b.v_W = Vec3(1, 0, 0);
    soil.update({&b, 1}, 1e-2);
  }
  // a 10 m track about 2 sqrt(2 r d) = 0.22 m wide: ~ 500 x 11 nodes
  EXPECT_GT(soil.num_stored_nodes(), 4000u);
  EXPECT_LT(soil.num_stored_nodes(), 8000u);
  EXPECT_LT(soil.last_visited(), 31L * 31L + 1);  // the ball's bounding box alone
}

// A deterministic scene: three wheels and a sphere moving over the soil.
// With `nodes`, every stored node's state at the end too, sorted by (i, j),
// and the tile count last.
std::vector<double> run_scene(int threads, long parallel_min_nodes = 0, double bekker_kc = 2e4,
                              std::size_t piece_nodes = 0, std::vector<double>* nodes = nullptr) {
  Params s = soil_params();
  s.spacing = 0.02;
  s.bekker_kc = bekker_kc;
  SoilGrid soil(s);
  soil.set_threads(threads);
  soil.set_parallel_min_nodes(parallel_min_nodes);  // 0: parallel loops whatever the domains' size
  soil.set_piece_nodes(piece_nodes);                // 1: every body cut into rows, each with its halo
  const ContactShape wheel = ContactShape::cylinder(0.45, 0.12);
  const ContactShape ball = ContactShape::sphere(0.3);
  const Mat3 R_axle = Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix();
  std::vector<double> out;
  for (int k = 0; k < 200; ++k) {
    const double t = k * 2e-3;
    std::vector<SoilContactBody> bodies(4);
    for (int w = 0; w < 3; ++w) {
      SoilContactBody& b = bodies[w];
      b.body = BodyId{w + 1};
      b.shape = &wheel;
      b.X_WS = at(Vec3(-1 + 2 * t + 0.01 * w, -1.2 + 1.0 * w, 0.43 - 0.02 * std::sin(5 * t + w)),
                  Eigen::AngleAxisd(0.2 * w, Vec3::UnitZ()).toRotationMatrix() * R_axle);
      b.p_W = b.X_WS.translation();
      b.v_W = Vec3(2, 0, -0.1 * std::cos(5 * t + w));
      b.w_W = Vec3(0.1, 2 / 0.45 * 0.9, 0.05 * w);
    }
    bodies[3].body = BodyId{4};
    bodies[3].shape = &ball;
    bodies[3].X_WS = at(Vec3(1.0 - t, 1.0, 0.28));
    bodies[3].p_W = bodies[3].X_WS.translation();
    bodies[3].v_W = Vec3(-1, 0.3, 0);
    for (const SoilLoad& l : soil.update(bodies, 2e-3)) {
      out.insert(out.end(), {l.force_W.x(), l.force_W.y(), l.force_W.z(), l.torque_W.x(), l.torque_W.y(),
                             l.torque_W.z(), static_cast<double>(l.nodes), l.b});
    }
  }
  for (int i = 0; i <= soil.nx(); i += 7)
    for (int j = 0; j <= soil.ny(); j += 3) out.push_back(soil.height(soil.x_of(i) + 0.003, soil.y_of(j) + 0.007));
  if (nodes) {
    std::vector<std::array<double, 11>> all;
    soil.for_each_node([&](int i, int j, const SoilNode& n) {
      all.push_back({double(i), double(j), n.plastic_sinkage, n.level, n.shear_displacement, n.pressure, n.shear,
                     n.peak_pressure, double(n.update), double(n.in_contact), double(n.stored)});
    });
    std::sort(all.begin(), all.end());
    nodes->clear();
    for (const auto& a : all) nodes->insert(nodes->end(), a.begin(), a.end());
    nodes->push_back(static_cast<double>(soil.num_stored_nodes()));
    nodes->push_back(static_cast<double>(soil.num_tiles()));
  }
  return out;
}

TEST(ScmGrid, OneAndTwoThreadsGiveBitwiseIdenticalResults) {
  const std::vector<double> one = run_scene(1), two = run_scene(2), again = run_scene(2);
  const std::vector<double> serial = run_scene(2, 1L << 40);  // the loops without TBB
  ASSERT_EQ(one.size(), two.size());
  double total = 0;
  for (double v : one) total += std::abs(v);
  EXPECT_GT(total, 1e5);  // the scene does load the soil
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(two.data(), again.data(), two.size() * sizeof(double)), 0);
  ASSERT_EQ(serial.size(), one.size());
  EXPECT_EQ(std::memcmp(one.data(), serial.data(), one.size() * sizeof(double)), 0);
}

// With k_c = 0 Bekker's b leaves the pressure alone and the update counts the
// patch and evaluates the forces in one pass: still one result for 1, 2 and
// 3 threads and the serial loops (and a different one from k_c > 0's, so
// that the scene does take that path).
TEST(ScmGrid, OnePassPathGivesBitwiseIdenticalResultsToo) {
  const std::vector<double> one = run_scene(1, 0, 0.0), two = run_scene(2, 0, 0.0), three = run_scene(3, 0, 0.0);
  const std::vector<double> serial = run_scene(2, 1L << 40, 0.0), with_kc = run_scene(2, 0, 2e4);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(one.size(), three.size());
  ASSERT_EQ(one.size(), serial.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(one.data(), three.data(), one.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(one.data(), serial.data(), one.size() * sizeof(double)), 0);
  ASSERT_EQ(one.size(), with_kc.size());
  EXPECT_NE(std::memcmp(one.data(), with_kc.data(), one.size() * sizeof(double)), 0);
}

// Two balls whose contact patches overlap (their new states meet on the
// shared nodes, written back in body order) next to a wheel alone: one
// result for 1 and 2 threads and the serial loops.
std::vector<double> run_overlap(int threads, long parallel_min_nodes) {
  Params s = soil_params();
  s.spacing = 0.02;
  SoilGrid soil(s);
  soil.set_threads(threads);
  soil.set_parallel_min_nodes(parallel_min_nodes);
  const ContactShape ball = ContactShape::sphere(0.3), wheel = ContactShape::cylinder(0.45, 0.12);
  std::vector<double> out;
  for (int k = 0; k < 100; ++k) {
    std::vector<SoilContactBody> bodies(3);
    bodies[0].shape = bodies[1].shape = &ball;
    bodies[0].X_WS = at(Vec3(-0.5 + 0.004 * k, 0.0, 0.27));  // deeper, in the second ball's rut
    bodies[1].X_WS = at(Vec3(-0.42 + 0.004 * k, 0.05, 0.28));
    bodies[2].shape = &wheel;
    bodies[2].X_WS = at(Vec3(0.0 + 0.004 * k, -1.0, 0.44), Eigen::AngleAxisd(-kPi / 2, Vec3::UnitX()).toRotationMatrix());
    for (int b = 0; b < 3; ++b) {
      bodies[b].body = BodyId{b + 1};
      bodies[b].p_W = bodies[b].X_WS.translation();
      bodies[b].v_W = Vec3(2, 0, -0.01 * b);
    }
    for (const SoilLoad& l : soil.update(bodies, 2e-3))
      out.insert(out.end(), {l.force_W.x(), l.force_W.z(), l.torque_W.y(), static_cast<double>(l.nodes)});
  }
  // the balls' nodes in contact, counted once each (fewer than the two
  // patches' sizes when they share nodes)
  long shared_patch = 0;
  soil.for_each_node([&](int, int j, const SoilNode& n) { shared_patch += n.in_contact && soil.y_of(j) > -0.5; });
  out.push_back(static_cast<double>(shared_patch));
  for (int i = 0; i <= soil.nx(); i += 3)
    for (int j = 0; j <= soil.ny(); j += 3) out.push_back(soil.height(soil.x_of(i) + 0.003, soil.y_of(j) + 0.007));
  return out;
}

TEST(ScmGrid, OverlappingFootprintsGiveBitwiseIdenticalResults) {
  const std::vector<double> one = run_overlap(1, 0), two = run_overlap(2, 0), serial = run_overlap(2, 1L << 40);
  ASSERT_EQ(one.size(), two.size());
  ASSERT_EQ(one.size(), serial.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(one.data(), serial.data(), one.size() * sizeof(double)), 0);
  // both balls and the wheel touch the soil at the end, and the balls share nodes
  const std::size_t last = 4 * 3 * 99;
  EXPECT_GT(one[last + 3], 0);
  EXPECT_GT(one[last + 7], 0);
  EXPECT_GT(one[last + 11], 0);
  EXPECT_LT(one[last + 12], one[last + 3] + one[last + 7]);
}

// Bodies cut into pieces (down to a row each, every piece casting its
// neighbour rows again for the patch's perimeter; with k_c > 0 a second pass
// after the whole patch's b) give the result of whole bodies on one thread.
TEST(ScmGrid, CuttingBodiesIntoPiecesChangesNoBit) {
  for (double kc : {0.0, 2e4}) {
    const std::vector<double> whole = run_scene(1, 1L << 40, kc);
    for (std::size_t piece : {std::size_t{1}, std::size_t{7}, std::size_t{60}})
      for (int threads : {1, 2}) {
        const std::vector<double> cut = run_scene(threads, 0, kc, piece);
        ASSERT_EQ(cut.size(), whole.size());
        EXPECT_EQ(std::memcmp(cut.data(), whole.data(), whole.size() * sizeof(double)), 0)
            << "k_c " << kc << ", pieces of " << piece << " nodes, " << threads << " threads";
      }
  }
}

// A body not cut into pieces finds its rows and tiles in its own task, and
// the nodes it meets in tiles not made yet are written back after the
// tasks, once the tiles are made; pieces (or any piece size asked for)
// find their rows before the tasks.  Both ways, on 1 and 2 threads, the
// soil ends with the same nodes in the same states and the same tiles (the
// wheels and the ball cross tile boundaries every few steps, so tiles are
// made after the tasks all along).
TEST(ScmGrid, RowsFoundInTheTasksLeaveTheSameSoilAsRowsFoundBefore) {
  std::vector<double> in_task_1, in_task_2, before_whole, before_pieces;
  const std::vector<double> a = run_scene(1, 0, 2e4, 0, &in_task_1);
  const std::vector<double> b = run_scene(2, 0, 2e4, 0, &in_task_2);
  const std::vector<double> c = run_scene(1, 0, 2e4, 1000000, &before_whole);  // one piece each, rows before
  const std::vector<double> d = run_scene(2, 0, 2e4, 7, &before_pieces);
  ASSERT_GT(in_task_1.size(), 11u * 1000);  // a thousand nodes and more touched
  for (const std::vector<double>* other : {&in_task_2, &before_whole, &before_pieces}) {
    ASSERT_EQ(other->size(), in_task_1.size());
    EXPECT_EQ(std::memcmp(other->data(), in_task_1.data(), in_task_1.size() * sizeof(double)), 0);
  }
  for (const std::vector<double>* other : {&b, &c, &d}) {
    ASSERT_EQ(other->size(), a.size());
    EXPECT_EQ(std::memcmp(other->data(), a.data(), a.size() * sizeof(double)), 0);
  }
}

}  // namespace
}  // namespace motive::plugins::scm
