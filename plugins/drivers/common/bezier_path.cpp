#include "bezier_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "text_table.h"

namespace motive::plugins::drivers {

namespace {

Vec3 horizontal(const Vec3& v) { return {v.x(), v.y(), 0}; }

}  // namespace

BezierPath::BezierPath(std::vector<Vec3> points, std::vector<Vec3> in_cp, std::vector<Vec3> out_cp)
    : points_(std::move(points)), in_(std::move(in_cp)), out_(std::move(out_cp)) {
  if (points_.size() < 2) throw std::invalid_argument("a Bezier path needs at least 2 points");
  if (in_.size() != points_.size() || out_.size() != points_.size())
    throw std::invalid_argument("a Bezier path needs one in- and one out-control point per point");
}

BezierPath BezierPath::interpolating(const std::vector<Vec3>& k) {
  if (k.size() < 2) throw std::invalid_argument("a Bezier path needs at least 2 points");
  const int n = static_cast<int>(k.size()) - 1;  // segments
  std::vector<Vec3> a(n), b(n);
  if (n == 1) {
    a[0] = (2 * k[0] + k[1]) / 3;
    b[0] = (k[0] + 2 * k[1]) / 3;
  } else {
    // C1 and C2 continuity at the inner points, zero second derivative at
    // the ends: a tridiagonal system in the first control points a_i
    // (Thomas algorithm)
    std::vector<double> lo(n), di(n), up(n);
    std::vector<Vec3> rhs(n);
    lo[0] = 0, di[0] = 2, up[0] = 1, rhs[0] = k[0] + 2 * k[1];
    for (int i = 1; i < n - 1; ++i) lo[i] = 1, di[i] = 4, up[i] = 1, rhs[i] = 4 * k[i] + 2 * k[i + 1];
    lo[n - 1] = 2, di[n - 1] = 7, up[n - 1] = 0, rhs[n - 1] = 8 * k[n - 1] + k[n];
    for (int i = 1; i < n; ++i) {
      const double m = lo[i] / di[i - 1];
      di[i] -= m * up[i - 1];
      rhs[i] -= m * rhs[i - 1];
    }
    a[n - 1] = rhs[n - 1] / di[n - 1];
    for (int i = n - 2; i >= 0; --i) a[i] = (rhs[i] - up[i] * a[i + 1]) / di[i];
    for (int i = 0; i < n - 1; ++i) b[i] = 2 * k[i + 1] - a[i + 1];
    b[n - 1] = (a[n - 1] + k[n]) / 2;
  }
  std::vector<Vec3> in(n + 1), out(n + 1);
  in[0] = k[0];
  out[n] = k[n];
  for (int i = 0; i < n; ++i) {
    out[i] = a[i];
    in[i + 1] = b[i];
  }
  return BezierPath(k, std::move(in), std::move(out));
}

Vec3 BezierPath::eval(int i, double t) const {
  const double s = 1 - t;
  return s * s * s * points_[i] + 3 * s * s * t * out_[i] + 3 * s * t * t * in_[i + 1] + t * t * t * points_[i + 1];
}

Vec3 BezierPath::tangent(int i, double t) const {
  const double s = 1 - t;
  return 3 * s * s * (out_[i] - points_[i]) + 6 * s * t * (in_[i + 1] - out_[i]) +
         3 * t * t * (points_[i + 1] - in_[i + 1]);
}

Vec3 BezierPath::second_derivative(int i, double t) const {
  const double s = 1 - t;
  return 6 * s * (in_[i + 1] - 2 * out_[i] + points_[i]) + 6 * t * (points_[i + 1] - 2 * in_[i + 1] + out_[i]);
}

BezierPath::Closest BezierPath::closest_on_segment(int i, const Vec3& p) const {
  const Vec3 q = horizontal(p);
  const auto dist = [&](double t) { return (horizontal(eval(i, t)) - q).norm(); };
  // coarse sampling finds the basin, Newton on (B - p) . B' = 0 polishes it
  constexpr int kSamples = 32;
  double best_t = 0, best_d = dist(0);
  for (int j = 1; j <= kSamples; ++j) {
    const double t = static_cast<double>(j) / kSamples;
    const double d = dist(t);
    if (d < best_d) best_t = t, best_d = d;
  }
  double t = best_t;
  for (int it = 0; it < 20; ++it) {
    const Vec3 r = horizontal(eval(i, t)) - q, d1 = horizontal(tangent(i, t)), d2 = horizontal(second_derivative(i, t));
    const double f = r.dot(d1), df = d1.dot(d1) + r.dot(d2);
    if (!(df > 0)) break;
    const double next = std::clamp(t - f / df, 0.0, 1.0);
    if (std::abs(next - t) < 1e-14) {
      t = next;
      break;
    }
    t = next;
  }
  if (dist(t) > best_d) t = best_t;  // Newton left the basin: keep the sample
  return {i, t, eval(i, t), dist(t)};
}

BezierPath::Closest BezierPath::closest(const Vec3& p) const {
  Closest best;
  best.distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < num_segments(); ++i) {
    const Closest c = closest_on_segment(i, p);
    if (c.distance < best.distance) best = c;
  }
  return best;
}

BezierPath::Closest PathTracker::closest(const Vec3& p) {
  if (segment_ < 0 || segment_ >= path_->num_segments()) {
    const BezierPath::Closest c = path_->closest(p);
    segment_ = c.segment;
    return c;
  }
  BezierPath::Closest best;
  best.distance = std::numeric_limits<double>::infinity();
  for (int i = std::max(0, segment_ - 1); i <= std::min(path_->num_segments() - 1, segment_ + 1); ++i) {
    const BezierPath::Closest c = path_->closest_on_segment(i, p);
    if (c.distance < best.distance) best = c;
  }
  segment_ = best.segment;
  return best;
}

BezierPath read_path_file(const std::string& path, const std::string& display_name) {
  const TextTable table = read_text_table(path, display_name);
  const auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error(display_name + ":" + std::to_string(line) + ": " + what);
  };
  if (table.rows.empty()) fail(0, "empty path file: expected a header line \"N C\" (points, columns)");
  const TextRow& header = table.rows[0];
  if (header.values.size() != 2 || header.values[0] != std::floor(header.values[0]) || header.values[0] < 2 ||
      (header.values[1] != 3 && header.values[1] != 9))
    fail(header.line, "expected a header \"N C\" with N >= 2 points and C = 9 (point, in-, out-control) or 3 "
                      "(points only) columns");
  // compared before the cast: a count beyond size_t (1e300) would be
  // undefined behaviour to convert
  if (header.values[0] != static_cast<double>(table.rows.size() - 1)) {
    char announced[32];
    std::snprintf(announced, sizeof announced, header.values[0] < 1e15 ? "%.0f" : "%g", header.values[0]);
    fail(table.rows.back().line, "the header announces " + std::string(announced) + " points, the file has " +
                                     std::to_string(table.rows.size() - 1));
  }
  const auto n = static_cast<std::size_t>(header.values[0]);
  const auto c = static_cast<std::size_t>(header.values[1]);
  std::vector<Vec3> p, in, out;
  for (std::size_t r = 1; r <= n; ++r) {
    const TextRow& row = table.rows[r];
    if (row.values.size() != c)
      fail(row.line, "expected " + std::to_string(c) + " numbers, got " + std::to_string(row.values.size()));
    const auto v = [&](std::size_t j) { return Vec3(row.values[j], row.values[j + 1], row.values[j + 2]); };
    p.push_back(v(0));
    if (c == 9) in.push_back(v(3)), out.push_back(v(6));
  }
  return c == 9 ? BezierPath(std::move(p), std::move(in), std::move(out)) : BezierPath::interpolating(p);
}

BezierPath double_lane_change(const DoubleLaneChange& d) {
  const double side = d.left ? 1 : -1;
  const Vec3 x = Vec3::UnitX(), y = side * d.width * Vec3::UnitY();
  std::vector<Vec3> p(6);
  p[0] = d.start;
  p[1] = p[0] + d.run_in * x;
  p[2] = p[1] + d.ramp * x + y;
  p[3] = p[2] + d.lane_length * x;
  p[4] = p[3] + d.ramp * x - y;
  p[5] = p[4] + d.run_out * x;
  std::vector<Vec3> in(6), out(6);
  in[0] = p[0];
  out[5] = p[5];
  for (int i = 0; i < 5; ++i) {
    const double third = (p[i + 1].x() - p[i].x()) / 3;
    out[i] = p[i] + third * x;
    in[i + 1] = p[i + 1] - third * x;
  }
  return BezierPath(std::move(p), std::move(in), std::move(out));
}

}  // namespace motive::plugins::drivers
