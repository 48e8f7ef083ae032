#include "vertical_ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace motive::plugins::scm {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Interval [enter, exit] of the line parameter inside a solid.
struct Interval {
  double enter = -kInf, exit = kInf;
  bool empty() const { return !(enter <= exit); }
  void clip(double a, double b) { enter = std::max(enter, a), exit = std::min(exit, b); }
};

// The slab |o_k + t d_k| <= h along one axis (Ericson sec. 5.3.3).
void clip_slab(Interval& in, double o, double d, double h) {
  if (std::abs(d) < 1e-14) {
    if (std::abs(o) > h) in = {1, 0};
    return;
  }
  double t1 = (-h - o) / d, t2 = (h - o) / d;
  if (t1 > t2) std::swap(t1, t2);
  in.clip(t1, t2);
}

// The infinite cylinder x^2 + y^2 <= r^2 about z_S.
void clip_cylinder(Interval& in, const Vec3& o, const Vec3& d, double r) {
  const double a = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (a < 1e-14) {
    if (c > 0) in = {1, 0};
    return;
  }
  const double b = o.x() * d.x() + o.y() * d.y();
  const double disc = b * b - a * c;
  if (disc < 0) {
    in = {1, 0};
    return;
  }
  const double s = std::sqrt(disc);
  in.clip((-b - s) / a, (-b + s) / a);
}

// The ball |p - centre| <= r, d a unit vector.
Interval ball(const Vec3& o, const Vec3& d, const Vec3& centre, double r) {
  const Vec3 m = o - centre;
  const double b = m.dot(d);
  const double disc = b * b - (m.squaredNorm() - r * r);
  if (disc < 0) return {1, 0};
  const double s = std::sqrt(disc);
  return {-b - s, -b + s};
}

// Lowest parameter at which the line crosses a triangle of the (closed)
// mesh; for a closed surface the lowest crossing is where the line enters.
std::optional<double> mesh_entry(const ContactShape& m, const Vec3& o, const Vec3& d) {
  double best = kInf;
  for (const auto& tri : m.triangles) {
    const Vec3& a = m.vertices_S[static_cast<std::size_t>(tri[0])];
    const Vec3 e1 = m.vertices_S[static_cast<std::size_t>(tri[1])] - a;
    const Vec3 e2 = m.vertices_S[static_cast<std::size_t>(tri[2])] - a;
    const Vec3 pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-18) continue;
    const double inv = 1 / det;
    const Vec3 tv = o - a;
    const double u = tv.dot(pv) * inv;
    if (u < 0 || u > 1) continue;
    const Vec3 qv = tv.cross(e1);
    const double v = d.dot(qv) * inv;
    if (v < 0 || u + v > 1) continue;
    best = std::min(best, e2.dot(qv) * inv);
  }
  if (best == kInf) return std::nullopt;
  return best;
}

}  // namespace

bool ray_castable(ShapeKind kind) {
  return kind == ShapeKind::Sphere || kind == ShapeKind::Box || kind == ShapeKind::Cylinder ||
         kind == ShapeKind::Capsule || kind == ShapeKind::Mesh;
}

std::optional<double> lowest_entry_height(const ContactShape& shape, const Eigen::Isometry3d& X_WS, double x_W,
                                          double y_W) {
  // the line in S: o_S + t d_S
  const Mat3 R_SW = X_WS.linear().transpose();
  const Vec3 o = R_SW * (Vec3(x_W, y_W, 0) - X_WS.translation());
  const Vec3 d = R_SW.col(2);
  Interval in;
  switch (shape.kind) {
    case ShapeKind::Sphere:
      in = ball(o, d, Vec3::Zero(), shape.radius);
      break;
    case ShapeKind::Box:
      for (int k = 0; k < 3; ++k) clip_slab(in, o[k], d[k], shape.half_extents[k]);
      break;
    case ShapeKind::Cylinder:
      clip_slab(in, o.z(), d.z(), shape.half_length);
      clip_cylinder(in, o, d, shape.radius);
      break;
    case ShapeKind::Capsule: {
      // the union of the finite cylinder and the two end balls
      Interval body;
      clip_slab(body, o.z(), d.z(), shape.half_length);
      clip_cylinder(body, o, d, shape.radius);
      double enter = body.empty() ? kInf : body.enter;
      for (double z : {-shape.half_length, shape.half_length}) {
        const Interval b = ball(o, d, Vec3(0, 0, z), shape.radius);
        if (!b.empty()) enter = std::min(enter, b.enter);
      }
      if (enter == kInf) return std::nullopt;
      return enter;
    }
    case ShapeKind::Mesh:
      return mesh_entry(shape, o, d);
    default:
      return std::nullopt;
  }
  if (in.empty()) return std::nullopt;
  return in.enter;
}

double bounding_radius(const ContactShape& shape) {
  switch (shape.kind) {
    case ShapeKind::Sphere:
      return shape.radius;
    case ShapeKind::Box:
      return shape.half_extents.norm();
    case ShapeKind::Cylinder:
      return std::hypot(shape.radius, shape.half_length);
    case ShapeKind::Capsule:
      return shape.radius + shape.half_length;
    case ShapeKind::Mesh:
    case ShapeKind::ConvexHull: {
      double r = 0;
      for (const Vec3& v : shape.vertices_S) r = std::max(r, v.norm());
      return r;
    }
    default:
      return 0;
  }
}

void PreparedMesh::prepare(const ContactShape& mesh, const Eigen::Isometry3d& X_WS, double z_max, double cell) {
  triangles_.clear();
  lo_ = Eigen::Vector2d::Constant(kInf), hi_ = Eigen::Vector2d::Constant(-kInf);
  for (const auto& t : mesh.triangles) {
    std::array<Vec3, 3> w;
    for (int k = 0; k < 3; ++k) w[k] = X_WS * mesh.vertices_S[static_cast<std::size_t>(t[k])];
    if (std::min({w[0].z(), w[1].z(), w[2].z()}) >= z_max) continue;
    triangles_.push_back(w);
    for (const Vec3& v : w) lo_ = lo_.cwiseMin(v.head<2>()), hi_ = hi_.cwiseMax(v.head<2>());
  }
  cell_ = cell;
  if (triangles_.empty()) {
    nbx_ = nby_ = 0;
    return;
  }
  nbx_ = static_cast<int>((hi_.x() - lo_.x()) / cell_) + 1;
  nby_ = static_cast<int>((hi_.y() - lo_.y()) / cell_) + 1;
  // counting sort of the triangles into the bins their x, y bounds overlap
  auto bins_of = [&](const std::array<Vec3, 3>& w, auto&& f) {
    const double x0 = std::min({w[0].x(), w[1].x(), w[2].x()}), x1 = std::max({w[0].x(), w[1].x(), w[2].x()});
    const double y0 = std::min({w[0].y(), w[1].y(), w[2].y()}), y1 = std::max({w[0].y(), w[1].y(), w[2].y()});
    const int i0 = static_cast<int>((x0 - lo_.x()) / cell_), i1 = std::min(nbx_ - 1, static_cast<int>((x1 - lo_.x()) / cell_));
    const int j0 = static_cast<int>((y0 - lo_.y()) / cell_), j1 = std::min(nby_ - 1, static_cast<int>((y1 - lo_.y()) / cell_));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) f(j * nbx_ + i);
  };
  bin_start_.assign(static_cast<std::size_t>(nbx_) * nby_ + 1, 0);
  for (const auto& w : triangles_) bins_of(w, [&](int b) { ++bin_start_[static_cast<std::size_t>(b) + 1]; });
  for (std::size_t b = 1; b < bin_start_.size(); ++b) bin_start_[b] += bin_start_[b - 1];
  bin_items_.assign(static_cast<std::size_t>(bin_start_.back()), 0);
  std::vector<int> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    bins_of(triangles_[t], [&](int b) { bin_items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = static_cast<int>(t); });
}

std::optional<double> PreparedMesh::lowest_entry_height(double x, double y) const {
  if (triangles_.empty() || x < lo_.x() || x > hi_.x() || y < lo_.y() || y > hi_.y()) return std::nullopt;
  const int i = std::min(nbx_ - 1, static_cast<int>((x - lo_.x()) / cell_));
  const int j = std::min(nby_ - 1, static_cast<int>((y - lo_.y()) / cell_));
  const std::size_t b = static_cast<std::size_t>(j) * nbx_ + i;
  double best = kInf;
  for (int k = bin_start_[b]; k < bin_start_[b + 1]; ++k) {
    const auto& w = triangles_[static_cast<std::size_t>(bin_items_[static_cast<std::size_t>(k)])];
    // barycentric coordinates of (x, y) in the triangle's projection
    const double ax = w[1].x() - w[0].x(), ay = w[1].y() - w[0].y();
    const double bx = w[2].x() - w[0].x(), by = w[2].y() - w[0].y();
    const double det = ax * by - ay * bx;
    if (std::abs(det) < 1e-18) continue;  // seen edge-on from below
    const double px = x - w[0].x(), py = y - w[0].y();
    const double u = (px * by - py * bx) / det, v = (ax * py - ay * px) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    best = std::min(best, w[0].z() + u * (w[1].z() - w[0].z()) + v * (w[2].z() - w[0].z()));
  }
  if (best == kInf) return std::nullopt;
  return best;
}

void RowRayCaster::prepare(const ContactShape& shape, const Eigen::Isometry3d& X_WS) {
  shape_ = &shape;
  const Mat3 R_SW = X_WS.linear().transpose();
  e_x_ = R_SW.col(0), e_y_ = R_SW.col(1), d_ = R_SW.col(2);
  o_y_ = -(R_SW * X_WS.translation());
  for (int k = 0; k < 3; ++k) inv_d_[k] = std::abs(d_[k]) < 1e-14 ? 0.0 : 1 / d_[k];
  const double a = d_.x() * d_.x() + d_.y() * d_.y();
  inv_a_ = a < 1e-14 ? 0.0 : 1 / a;
}

namespace {

// The slab |o + t d| <= h with inv_d = 1/d (0: the line runs inside the slab's planes).
inline void clip_slab_fast(Interval& in, double o, double inv_d, double h) {
  if (inv_d == 0) {
    if (std::abs(o) > h) in = {1, 0};
    return;
  }
  const double t1 = (-h - o) * inv_d, t2 = (h - o) * inv_d;
  in.clip(std::min(t1, t2), std::max(t1, t2));
}

// The infinite cylinder x^2 + y^2 <= r^2 about z_S, a = 1 / inv_a.
inline void clip_cylinder_fast(Interval& in, const Vec3& o, const Vec3& d, double inv_a, double r) {
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  if (inv_a == 0) {
    if (c > 0) in = {1, 0};
    return;
  }
  const double b = o.x() * d.x() + o.y() * d.y();
  const double disc = b * b - c / inv_a;
  if (disc < 0) {
    in = {1, 0};
    return;
  }
  const double s = std::sqrt(disc);
  in.clip((-b - s) * inv_a, (-b + s) * inv_a);
}

}  // namespace

void RowRayCaster::cast_row(double y_W, double x_min, double dx, int i0, int n, double* z_out) const {
  const ContactShape& sh = *shape_;
  const Vec3 o_row = o_y_ + y_W * e_y_;
  const double r = sh.radius, h = sh.half_length;
  // one loop per kind, so that the kind is not tested per node
  const auto each_node = [&](auto&& entry) {
    for (int k = 0; k < n; ++k) {
      const Interval in = entry(Vec3(o_row + (x_min + (i0 + k) * dx) * e_x_));
      z_out[k] = in.empty() ? kInf : in.enter;
    }
  };
  switch (sh.kind) {
    case ShapeKind::Cylinder:
      each_node([&](const Vec3& o) {
        Interval in;
        clip_slab_fast(in, o.z(), inv_d_.z(), h);
        if (!in.empty()) clip_cylinder_fast(in, o, d_, inv_a_, r);
        return in;
      });
      break;
    case ShapeKind::Sphere:
      each_node([&](const Vec3& o) { return ball(o, d_, Vec3::Zero(), r); });
      break;
    case ShapeKind::Box:
      each_node([&](const Vec3& o) {
        Interval in;
        for (int a = 0; a < 3 && !in.empty(); ++a) clip_slab_fast(in, o[a], inv_d_[a], sh.half_extents[a]);
        return in;
      });
      break;
    case ShapeKind::Capsule:
      each_node([&](const Vec3& o) {
        Interval body;
        clip_slab_fast(body, o.z(), inv_d_.z(), h);
        if (!body.empty()) clip_cylinder_fast(body, o, d_, inv_a_, r);
        double enter = body.empty() ? kInf : body.enter;
        for (double zc : {-h, h}) {
          const Interval b = ball(o, d_, Vec3(0, 0, zc), r);
          if (!b.empty()) enter = std::min(enter, b.enter);
        }
        return Interval{enter, enter};
      });
      break;
    default:
      for (int k = 0; k < n; ++k) z_out[k] = kInf;
  }
}

// The part of the oriented box {centre + half_axes u, |u_k| <= 1} below
// z_top: its corners below and the crossings of its edges with the plane.
void Footprint::clip_box(const Vec3& centre, const Mat3& half_axes, double z_top) {
  std::array<Vec3, 8> corner;
  for (int k = 0; k < 8; ++k)
    corner[k] = centre + half_axes * Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
  num_points_ = 0;
  for (const Vec3& c : corner)
    if (c.z() <= z_top) points_[static_cast<std::size_t>(num_points_++)] = c.head<2>();
  // edges join corners that differ in one bit
  for (int k = 0; k < 8; ++k)
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (k & bit) continue;
      const Vec3 &a = corner[k], &b = corner[k | bit];
      if ((a.z() - z_top) * (b.z() - z_top) >= 0 || num_points_ >= 16) continue;
      const double f = (z_top - a.z()) / (b.z() - a.z());
      points_[static_cast<std::size_t>(num_points_++)] = (a + f * (b - a)).head<2>();
    }
}

bool Footprint::prepare(const ContactShape& shape, const Eigen::Isometry3d& X_WS, double z_top) {
  const Vec3 c = X_WS.translation();
  const Mat3& R = X_WS.linear();
  Mat3 half_axes = Mat3::Zero();
  Vec3 centre = c;
  switch (shape.kind) {
    case ShapeKind::Sphere: {
      // the cap below z_top projects to a disc of radius rho
      const double r = shape.radius, above = c.z() - z_top;
      if (above >= r) return false;
      const double rho = above > 0 ? std::sqrt(r * r - above * above) : r;
      half_axes.diagonal() = Vec3(rho, rho, r);
      break;
    }
    case ShapeKind::Box:
      half_axes = R * shape.half_extents.asDiagonal();
      break;
    case ShapeKind::Cylinder: {
      // the cylinder as c + s a + q u + w v (s along the axis a, u horizontal,
      // v = a x u upward, q^2 + w^2 <= r^2, |s| <= h); below z_top,
      // s a_z + w v_z <= z_top - c_z bounds w and s, and |q| follows from w
      const Vec3 a = R.col(2);
      const double r = shape.radius, h = shape.half_length;
      const double horizontal = std::hypot(a.x(), a.y());
      const Vec3 u = horizontal > 1e-9 ? Vec3(Vec3(-a.y(), a.x(), 0) / horizontal) : Vec3(Vec3::UnitX());
      Vec3 v = a.cross(u);
      if (v.z() < 0) v = -v;
      const double m = z_top - c.z();
      double s_lo = -h, s_hi = h, w_hi = r;
      if (v.z() > 1e-12) w_hi = std::min(r, (m + h * std::abs(a.z())) / v.z());
      if (a.z() > 1e-12) s_hi = std::min(h, (m + r * v.z()) / a.z());
      if (a.z() < -1e-12) s_lo = std::max(-h, (m + r * v.z()) / a.z());
      if (w_hi < -r || s_lo > s_hi) return false;
      const double q = w_hi >= 0 ? r : std::sqrt(std::max(0.0, r * r - w_hi * w_hi));
      centre = c + 0.5 * (s_lo + s_hi) * a + 0.5 * (w_hi - r) * v;
      half_axes.col(0) = 0.5 * (s_hi - s_lo) * a;
      half_axes.col(1) = q * u;
      half_axes.col(2) = 0.5 * (w_hi + r) * v;
      break;
    }
    case ShapeKind::Capsule:
      half_axes.diagonal() = world_half_extents(shape, R);
      break;
    default:
      return false;
  }
  clip_box(centre, half_axes, z_top);
  if (num_points_ == 0) return false;
  take_hull();
  return true;
}

void Footprint::set_box(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  points_[0] = lower, points_[1] = Eigen::Vector2d(upper.x(), lower.y());
  points_[2] = upper, points_[3] = Eigen::Vector2d(lower.x(), upper.y());
  num_points_ = 4;
  take_hull();
}

// Andrew's monotone chain (de Berg et al., "Computational Geometry", 3rd
// ed., sec. 1.1), on at most 16 points.
void Footprint::take_hull() {
  auto* first = points_.begin();
  auto* last = first + num_points_;
  std::sort(first, last, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto turn = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  int k = 0;
  for (int i = 0; i < num_points_; ++i) {
    while (k >= 2 && turn(hull_[k - 2], hull_[k - 1], points_[i]) <= 0) --k;
    hull_[k++] = points_[i];
  }
  for (int i = num_points_ - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && turn(hull_[k - 2], hull_[k - 1], points_[i]) <= 0) --k;
    hull_[k++] = points_[i];
  }
  hull_size_ = std::max(1, k - 1);  // the last point repeats the first
  // each edge's y interval, once (x_range is called for every row)
  for (int e = 0, prev = hull_size_ - 1; e < hull_size_; prev = e++)
    edge_y_[static_cast<std::size_t>(e)] = {std::min(hull_[prev].y(), hull_[e].y()), std::max(hull_[prev].y(), hull_[e].y())};
  y_lo_ = kInf, y_hi_ = -kInf, x_lo_ = kInf, x_hi_ = -kInf;
  for (int i = 0; i < num_points_; ++i) {
    y_lo_ = std::min(y_lo_, points_[i].y()), y_hi_ = std::max(y_hi_, points_[i].y());
    x_lo_ = std::min(x_lo_, points_[i].x()), x_hi_ = std::max(x_hi_, points_[i].x());
  }
}

bool Footprint::x_range(double y, double& x_lo, double& x_hi) const {
  if (y < y_lo_ || y > y_hi_) return false;
  x_lo = kInf, x_hi = -kInf;
  for (int e = 0, prev = hull_size_ - 1; e < hull_size_; prev = e++) {
    const auto& [ylo, yhi] = edge_y_[static_cast<std::size_t>(e)];
    if (y < ylo || y > yhi) continue;
    const Eigen::Vector2d& a = hull_[prev];
    const Eigen::Vector2d& b = hull_[e];
    if (a.y() == b.y()) {
      x_lo = std::min({x_lo, a.x(), b.x()}), x_hi = std::max({x_hi, a.x(), b.x()});
      continue;
    }
    const double x = a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
  }
  return x_lo <= x_hi;
}

Vec3 world_half_extents(const ContactShape& shape, const Mat3& R_WS) {
  switch (shape.kind) {
    case ShapeKind::Sphere:
      return Vec3::Constant(shape.radius);
    case ShapeKind::Box:
      return R_WS.cwiseAbs() * shape.half_extents;
    case ShapeKind::Cylinder:
    case ShapeKind::Capsule: {
      // a disc of radius r normal to the axis a reaches r sqrt(1 - a_k^2)
      // along world axis k; the axis adds half_length |a_k|
      const Vec3 a = R_WS.col(2);
      Vec3 e;
      for (int k = 0; k < 3; ++k) {
        const double disc = shape.kind == ShapeKind::Cylinder ? std::sqrt(std::max(0.0, 1 - a[k] * a[k])) : 1.0;
        e[k] = shape.radius * disc + shape.half_length * std::abs(a[k]);
      }
      return e;
    }
    default:
      return Vec3::Constant(bounding_radius(shape));
  }
}

}  // namespace motive::plugins::scm
