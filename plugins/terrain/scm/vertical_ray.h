// Vertical rays against the kernel's collision shapes (motive/kernel/contact.h):
// where the vertical line through a soil node first enters a body.
//
// The line through world (x, y) is p_W(t) = (x, y, t): its parameter is the
// world height, and since a rigid transform keeps lengths, the same t
// parametrizes it in the shape frame S.  Each shape returns the lowest t at
// which the line is inside its solid (the underside of the body over the node).
// Ray-slab and ray-quadric intersections after Ericson, "Real-Time Collision
// Detection" (2005), sec. 5.3; ray-triangle after Moeller & Trumbore,
// "Fast, minimum storage ray-triangle intersection" (J. Graphics Tools 2, 1997).
#pragma once

#include "motive/kernel/contact.h"

#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <utility>
#include <vector>

namespace motive::plugins::scm {

// Lowest world height at which the vertical line through (x_W, y_W) is
// inside the shape placed at X_WS; nullopt when the line misses it.  Planes
// and convex hulls are not handled (nullopt).
std::optional<double> lowest_entry_height(const ContactShape& shape, const Eigen::Isometry3d& X_WS, double x_W,
                                          double y_W);

// A mesh shape prepared for many vertical rays in one step: its triangles in
// world coordinates, only those reaching below z_max (a crossing above the
// soil's highest level never touches it), binned in a uniform grid over x, y.
// A ray then tests the triangles of its bin only, in 2-D (barycentric
// coordinates in x, y and the plane's height there).
class PreparedMesh {
 public:
  void prepare(const ContactShape& mesh, const Eigen::Isometry3d& X_WS, double z_max, double cell);
  // As lowest_entry_height for the mesh, for crossings below z_max; nullopt
  // when none.
  std::optional<double> lowest_entry_height(double x_W, double y_W) const;
  bool empty() const { return triangles_.empty(); }
  // Bounds in x, y of the kept triangles (valid when not empty).
  Eigen::Vector2d lower() const { return lo_; }
  Eigen::Vector2d upper() const { return hi_; }

 private:
  std::vector<std::array<Vec3, 3>> triangles_;
  std::vector<int> bin_start_, bin_items_;  // compressed bins: items of bin b in [start[b], start[b+1])
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero(), hi_ = Eigen::Vector2d::Zero();
  double cell_ = 1;
  int nbx_ = 0, nby_ = 0;
};

// A sphere, box, cylinder or capsule prepared for the vertical rays of one
// step: the shape-frame line direction and the rotation's columns are taken
// once, so that a row of rays at fixed y costs a few multiply-adds per node
// (the line's origin in S is affine in x) plus the shape's quadric or slabs.
class RowRayCaster {
 public:
  void prepare(const ContactShape& shape, const Eigen::Isometry3d& X_WS);
  // z_out[k] = lowest entry height of the vertical line through
  // (x_min + (i0 + k) dx, y_W) for k in [0, n), +inf where it misses; the
  // same as lowest_entry_height within round-off.
  void cast_row(double y_W, double x_min, double dx, int i0, int n, double* z_out) const;

 private:
  const ContactShape* shape_ = nullptr;
  Vec3 o_y_ = Vec3::Zero();  // the line's origin in S at x = 0 is o_y_ + y R_SW e_y
  Vec3 e_x_ = Vec3::Zero(), e_y_ = Vec3::Zero();  // R_SW e_x, R_SW e_y
  Vec3 d_ = Vec3::Zero();      // R_SW e_z, the line's direction in S
  Vec3 inv_d_ = Vec3::Zero();  // 1 / d_ (slabs), 0 where d_ vanishes
  double inv_a_ = 0;           // 1 / (d_x^2 + d_y^2) (cylinder, capsule), 0 for a vertical axis
};

// The region of the soil a shape can touch: the convex hull, in world x, y,
// of points that bound the part of the shape below height z_top (for a
// cylinder, a box around the slice below z_top: the footprint of a wheel
// instead of its whole side view; for a sphere, the cap's disc).  Rows of
// nodes then visit only the x interval the hull spans at their y.
class Footprint {
 public:
  // false when no part of the shape lies below z_top (meshes: use
  // set_box with PreparedMesh's bounds).
  bool prepare(const ContactShape& shape, const Eigen::Isometry3d& X_WS, double z_top);
  void set_box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper);
  double y_min() const { return y_lo_; }
  double y_max() const { return y_hi_; }
  // The hull's x extent (x_range gives no x outside it but by round-off).
  double x_min() const { return x_lo_; }
  double x_max() const { return x_hi_; }
  // The hull's x interval on the line y = y_W; false when the line misses it.
  bool x_range(double y_W, double& x_lo, double& x_hi) const;

 private:
  void clip_box(const Vec3& centre, const Mat3& half_axes, double z_top);
  void take_hull();
  std::array<Eigen::Vector2d, 16> points_{};  // candidates: a box's corners below z_top and its edges' crossings
  int num_points_ = 0;
  std::array<Eigen::Vector2d, 17> hull_{};  // counter-clockwise
  int hull_size_ = 0;
  std::array<std::pair<double, double>, 17> edge_y_{};  // edge e (hull_[e - 1] to hull_[e]): its y range
  double y_lo_ = 0, y_hi_ = -1, x_lo_ = 0, x_hi_ = -1;
};

// Radius of a sphere about the shape origin that holds the whole shape, m;
// 0 for planes.
double bounding_radius(const ContactShape& shape);

// Half extents along world x, y, z of a box about the shape origin that holds
// the shape placed with rotation R_WS (tight for spheres, boxes, cylinders and
// capsules; the bounding sphere's for meshes).
Vec3 world_half_extents(const ContactShape& shape, const Mat3& R_WS);

// Whether lowest_entry_height handles this kind.
bool ray_castable(ShapeKind kind);

}  // namespace motive::plugins::scm
