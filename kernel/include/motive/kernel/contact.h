// Smooth (penalty) contact between collision shapes on bodies: the SMC
// method of Tasora et al., "Chrono: An open source multi-physics dynamics
// engine" (HPCSE 2015, LNCS 9611, 2016), with the force laws collected by
// Fleischmann, "On the Hertzian contact", SBEL TR-2015-06 (U. Wisconsin).
//
// Shapes sit on bodies (a fixed body, the ground, carries static terrain).
// Each step the kernel finds the touching points of every pair of shapes whose
// filters allow contact and adds, per point, a normal force
//   f_n = max(0, k_n delta + g_n d(delta)/dt)
// (Hooke: k_n constant; Hertz: k_n ~ sqrt(delta)) and a Coulomb friction force
//   F_t = -mu f_n v_t / sqrt(|v_t|^2 + v_s^2)
// whose regularization speed v_s replaces stick by a slow creep, or, for a
// pair that asks for it (FrictionLaw::SmcOneStep), Chrono's SMC tangential
// law, a viscous force capped at mu f_n.  Forces enter the implicit
// integrator with their stiffness and damping (contact_force.h).
//
// Frames: W world, B body, S shape (placed at X_BS on its body).
#pragma once

#include "motive/kernel/types.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace motive {

// The tangential (friction) law of a pair of shapes.
enum class FrictionLaw {
  // F_t = -mu f_n v_t / sqrt(|v_t|^2 + v_s^2), v_s = ContactSettings::slip_speed:
  // a near-stick creep below v_s, full Coulomb friction above a few v_s.
  Regularized,
  // Chrono's SMC law with its default one-step tangential displacement
  // (Chrono ChDefaultContactForceTorqueSMC, ChSystemSMC::OneStep, release
  // 9/10; force laws of Fleischmann TR-2015-06):
  //   F_t = -min(k_t h + g_t, mu f_n / |v_t|) v_t,
  // h the step, k_t the Mindlin tangential stiffness 8 G* sqrt(R* delta)
  // (Hooke: k_n) and g_t its restitution damping (as g_n with k_t for S_n).
  // A viscous law up to the Coulomb cap: a rolling wheel's lateral force
  // grows with its slip angle over a range of the order of
  // mu f_n / ((k_t h + g_t) v) instead of saturating at v_s / v.
  SmcOneStep,
};

// Material of one shape; a pair combines its two materials (see
// ContactSettings).
struct ContactMaterial {
  double young_modulus = 2e7;  // Pa, > 0
  double poisson_ratio = 0.3;  // -, in [0, 0.5)
  double restitution = 0.4;    // -, in [0, 1] (0 is taken as 1e-6: the damping stays finite)
  double friction = 0.8;       // -, Coulomb coefficient, >= 0
  // a pair uses SmcOneStep when either of its materials asks for it
  FrictionLaw friction_law = FrictionLaw::Regularized;
};

enum class ShapeKind {
  Sphere,      // radius, centred on S's origin
  Box,         // half_extents along S's axes
  Cylinder,    // radius, half_length along z_S, centred on S's origin
  Capsule,     // radius, half_length of the segment along z_S
  ConvexHull,  // vertices_S (their convex hull)
  Mesh,        // vertices_S and triangles (a closed surface)
  Plane,       // static only: the plane through S's origin normal to z_S,
               // the solid below it; half_extents.x/.y > 0 bound it to a
               // rectangle (a box patch's top face), half_extents.z > 0 is the
               // depth below which a point is not in contact (the box's
               // thickness); zero means unbounded
  HeightField, // static only: heights over a regular grid in S's x-y plane,
               // the solid below the surface; see ContactShape::height_field
};

struct ContactShape {
  ShapeKind kind = ShapeKind::Sphere;
  Vec3 p_BS = Vec3::Zero();  // shape origin on the body, m
  Mat3 R_BS = Mat3::Identity();
  double radius = 0;              // m: sphere, cylinder, capsule
  double half_length = 0;         // m: cylinder, capsule (along z_S)
  Vec3 half_extents = Vec3::Zero();  // m: box; plane bounds
  std::vector<Vec3> vertices_S;   // m: convex hull, mesh
  std::vector<std::array<int, 3>> triangles;  // mesh
  // height field: rows x columns heights (m, along z_S), row-major with x
  // along a row: heights[iy * columns + ix] at x = -hx + ix dx,
  // y = -hy + iy dy, spanning [-hx, hx] x [-hy, hy] (half_extents.x/.y);
  // bilinear between the nodes; half_extents.z > 0 bounds the depth
  std::vector<double> heights;
  int rows = 0, columns = 0;
  // Radius of curvature at the contact (m) for the Hertz law on shapes
  // without a natural one (box and hull vertices, mesh vertices); > 0.
  double contact_radius = 0.1;

  static ContactShape sphere(double radius);
  static ContactShape box(const Vec3& half_extents);
  static ContactShape cylinder(double radius, double half_length);
  static ContactShape capsule(double radius, double half_length);
  static ContactShape convex_hull(std::vector<Vec3> vertices_S);
  static ContactShape mesh(std::vector<Vec3> vertices_S, std::vector<std::array<int, 3>> triangles);
  static ContactShape plane();
  static ContactShape height_field(int rows, int columns, double half_length_x, double half_width_y,
                                   std::vector<double> heights);
};

// Reads a Wavefront OBJ file's vertices ("v") and faces ("f", polygons fanned
// into triangles); throws ModelError naming the file when it cannot be read
// or holds no triangle.
ContactShape read_obj_mesh(const std::string& path);

// Collision groups by convention: terrain and obstacles in the default
// group; the parts of one vehicle (its tires) in kContactGroupVehicle with a
// mask that leaves that group out, so they never collide with each other.
inline constexpr std::uint32_t kContactGroupDefault = 1u;
inline constexpr std::uint32_t kContactGroupVehicle = 2u;

// How a contact between two free bodies enters the implicit integrator's
// iteration matrix.  Full: the pair's whole 12 x 12 Jacobian, which reserves
// the two bodies' coupling blocks in the fixed KKT pattern whether they touch
// or not.  BodyBlocks: only each body's own 6 x 6 diagonal blocks (the force
// itself stays exact); the cross terms are treated explicitly, as in a
// block-Jacobi splitting, so a long chain of bodies that may touch many
// others (track shoes against every wheel of their track) keeps a pattern
// linear in its length.  A pair is BodyBlocks when either shape asks for it.
enum class ContactMatrixCoupling { Full, BodyBlocks };

struct ContactShapeSpec {
  std::string name;
  BodyId body = kGround;
  ContactShape shape;
  ContactMaterial material;
  // A pair collides when (group_A & mask_C) and (group_C & mask_A) are both
  // non-zero; shapes on one body never collide.
  std::uint32_t group = 1;
  std::uint32_t mask = 0xffffffffu;
  ContactMatrixCoupling matrix_coupling = ContactMatrixCoupling::Full;
};

enum class ContactForceModel {
  // k_n = 4/3 E* sqrt(R* delta), damping from restitution after Tsuji,
  // Tanaka & Ishida (Powder Technol. 71, 1992), as in Fleischmann TR-2015-06.
  Hertz,
  // k_n from E*, R*, the pair's mass and a characteristic impact speed
  // (Fleischmann TR-2015-06, sec. on Hooke); damping of the linear
  // oscillator with restitution e.
  Hooke,
};

struct ContactSettings {
  ContactForceModel model = ContactForceModel::Hertz;
  double characteristic_speed = 1.0;  // m/s, Hooke's k_n; > 0
  double slip_speed = 0.01;           // m/s, friction regularization v_s; > 0
  // Pair materials combine as E* = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2) (and, for
  // SmcOneStep, G* = 1/((2-nu1)/G1 + (2-nu2)/G2), G = E/(2(1+nu))), friction
  // and restitution as the minimum of the two (as Chrono's default).
  // The pair loop runs on TBB when it has at least this many pairs; the
  // result is bitwise identical to the serial loop either way.
  bool parallel = true;
  int parallel_min_pairs = 16;
};

// One touching point as of the last force evaluation.
struct ContactPoint {
  int shape_A = -1, shape_C = -1;   // indices in the order shapes were added
  Vec3 point_W = Vec3::Zero();      // midway between the two surfaces
  Vec3 normal_W = Vec3::UnitZ();    // unit, from C towards A
  double depth = 0;                 // m, > 0 when touching
  Vec3 force_W = Vec3::Zero();      // on A (C gets the opposite)
};

// Resultant of all contact forces on one body.
struct ContactResultant {
  int points = 0;                   // touching points
  double depth = 0;                 // m, the largest penetration among them
  Vec3 force_W = Vec3::Zero();      // N
  Vec3 torque_W = Vec3::Zero();     // N m, about the centre of mass
  // normal-force weighted mean of the contact points (a centre of pressure)
  Vec3 point_W = Vec3::Zero();
};

}  // namespace motive
