// The belt hull and the shoe walk of track_wrap.h.
#include "track_wrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motive::plugins::tracks {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGeometryTolerance = 1e-9;  // m, circles touching one tangent line

// The outward side of a direction of travel: the loop runs with its inside
// on the left in (x, z), so outward is the direction turned by -90 degrees.
Vec2 right_of(const Vec2& d) { return {d.y(), -d.x()}; }

Vec2 on_circle(const WrapCircle& c, double angle) { return c.center + c.radius * Vec2(std::cos(angle), std::sin(angle)); }

std::string format_m(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g m", v);
  return buf;
}

}  // namespace

Hull belt_hull(const std::vector<WrapCircle>& circles) {
  const int n = static_cast<int>(circles.size());
  if (n < 2) throw std::invalid_argument("a track needs at least two wheels to wrap (a sprocket and an idler)");
  for (const WrapCircle& c : circles)
    if (!(c.radius > 0) || !c.center.allFinite()) throw std::invalid_argument("a wheel circle has a radius that is not > 0");

  // outgoing hull tangent of each circle: the nearest circle j such that
  // the outer tangent i -> j keeps every circle on its inner (left) side
  struct Tangent {
    int to = -1;
    Vec2 normal = Vec2::Zero();  // outward
    double distance = std::numeric_limits<double>::infinity();
  };
  auto tangent = [&](int i, int j, Vec2& normal) {
    const Vec2 d = circles[j].center - circles[i].center;
    const double L = d.norm();
    const double s = (circles[i].radius - circles[j].radius) / L;
    if (!(L > 0) || std::abs(s) >= 1) return false;  // one circle inside the other
    const Vec2 u = d / L;
    normal = std::sqrt(1 - s * s) * right_of(u) + s * u;
    const double support = normal.dot(circles[i].center) + circles[i].radius;
    for (int k = 0; k < n; ++k)
      if (k != i && k != j && normal.dot(circles[k].center) + circles[k].radius > support + kGeometryTolerance)
        return false;
    return true;
  };
  std::vector<Tangent> out(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Vec2 normal;
      if (i == j || !tangent(i, j, normal)) continue;
      const double L = (circles[j].center - circles[i].center).norm();
      if (L < out[i].distance) out[i] = {j, normal, L};
    }

  // start on the lowest circle, the rearmost among equally low ones (where
  // the bottom run begins, as the bottom run is traversed forward)
  int start = 0;
  for (int i = 1; i < n; ++i) {
    const double zi = circles[i].center.y() - circles[i].radius, zs = circles[start].center.y() - circles[start].radius;
    if (zi < zs - kGeometryTolerance || (std::abs(zi - zs) <= kGeometryTolerance && circles[i].center.x() < circles[start].center.x()))
      start = i;
  }
  std::vector<int> loop{start};
  while (true) {
    const int next = out[loop.back()].to;
    if (next < 0) throw std::invalid_argument("the wheel circles have no convex hull (coincident wheels?)");
    if (next == start) break;
    if (std::find(loop.begin(), loop.end(), next) != loop.end() || static_cast<int>(loop.size()) > n)
      throw std::invalid_argument("the wheel circles' hull does not close (degenerate wheel layout)");
    loop.push_back(next);
  }

  Hull hull;
  hull.circles = circles;
  const int m = static_cast<int>(loop.size());
  for (int k = 0; k < m; ++k) {
    const int i = loop[k], j = loop[(k + 1) % m], h = loop[(k + m - 1) % m];
    const Vec2 n_in = out[h].normal, n_out = out[i].normal;
    Hull::Piece arc;
    arc.arc = true;
    arc.circle = i;
    arc.angle0 = std::atan2(n_in.y(), n_in.x());
    double sweep = std::atan2(n_out.y(), n_out.x()) - arc.angle0;
    sweep = std::fmod(sweep + 4 * kPi, 2 * kPi);
    if (sweep > 2 * kPi - 1e-12) sweep = 0;  // collinear tangents: a point, not a full turn
    arc.angle1 = arc.angle0 + sweep;
    arc.length = circles[i].radius * sweep;
    hull.pieces.push_back(arc);
    Hull::Piece seg;
    seg.a = circles[i].center + circles[i].radius * n_out;
    seg.b = circles[j].center + circles[j].radius * n_out;
    seg.from = i;
    seg.to = j;
    seg.length = (seg.b - seg.a).norm();
    hull.pieces.push_back(seg);
  }
  for (const Hull::Piece& p : hull.pieces) hull.perimeter += p.length;
  return hull;
}

Vec2 Hull::point(double s) const {
  s = std::fmod(s, perimeter);
  if (s < 0) s += perimeter;
  for (const Piece& p : pieces) {
    if (s <= p.length) {
      if (p.arc) return on_circle(circles[p.circle], p.angle0 + s / circles[p.circle].radius);
      return p.a + (p.length > 0 ? s / p.length : 0.0) * (p.b - p.a);
    }
    s -= p.length;
  }
  return pieces.front().arc ? on_circle(circles[pieces.front().circle], pieces.front().angle0) : pieces.front().a;
}

bool Hull::inside(const Vec2& p, double tolerance) const {
  // nearest boundary point and its outward normal (exact for a convex region)
  double best = std::numeric_limits<double>::infinity();
  Vec2 q = Vec2::Zero(), normal = Vec2::UnitY();
  for (const Piece& piece : pieces) {
    Vec2 c, nrm;
    if (piece.arc) {
      const WrapCircle& circle = circles[piece.circle];
      double a = std::atan2(p.y() - circle.center.y(), p.x() - circle.center.x());
      while (a < piece.angle0) a += 2 * kPi;
      while (a > piece.angle0 + 2 * kPi) a -= 2 * kPi;
      if (a > piece.angle1) {
        const double d0 = piece.angle0 + 2 * kPi - a, d1 = a - piece.angle1;
        a = d0 < d1 ? piece.angle0 : piece.angle1;
      }
      c = on_circle(circle, a);
      nrm = Vec2(std::cos(a), std::sin(a));
    } else {
      const Vec2 d = piece.b - piece.a;
      const double t = piece.length > 0 ? std::clamp((p - piece.a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      c = piece.a + t * d;
      nrm = piece.length > 0 ? right_of(d / piece.length) : Vec2::UnitY();
    }
    const double dist = (p - c).norm();
    if (dist < best) best = dist, q = c, normal = nrm;
  }
  return (p - q).dot(normal) < 0 && best > tolerance;
}

WrapResult wrap_track(const std::vector<WrapCircle>& circles, int num_shoes, double pitch) {
  if (!(pitch > 0)) throw std::invalid_argument("the shoe pitch must be > 0 m");
  const Hull hull = belt_hull(circles);
  const double P = hull.perimeter;
  if (num_shoes < 3 || num_shoes * pitch < P)
    throw std::invalid_argument(std::to_string(num_shoes) + " shoes of pitch " + format_m(pitch) + " make a chain of " +
                                format_m(num_shoes * pitch) + ", shorter than the " + format_m(P) +
                                " around the wheels; at least " + std::to_string(static_cast<int>(std::ceil(P / pitch))) +
                                " shoes are needed");

  // the slack span: a segment at the sprocket whose other end is a road
  // wheel (Chrono closes the loop there), the longest such; else the longest
  // segment at the sprocket; else the longest segment
  int slack = -1;
  auto longer = [&](int k) { return slack < 0 || hull.pieces[k].length > hull.pieces[slack].length; };
  for (int pass = 0; pass < 3 && slack < 0; ++pass)
    for (int k = 0; k < static_cast<int>(hull.pieces.size()); ++k) {
      const Hull::Piece& p = hull.pieces[k];
      if (p.arc) continue;
      const WheelRole rf = circles[p.from].role, rt = circles[p.to].role;
      const bool at_sprocket = rf == WheelRole::Sprocket || rt == WheelRole::Sprocket;
      const bool to_wheel = rf == WheelRole::RoadWheel || rt == WheelRole::RoadWheel;
      if ((pass == 0 && at_sprocket && to_wheel) || (pass == 1 && at_sprocket) || pass == 2)
        if (longer(k)) slack = k;
    }

  // arc length where the slack span ends (the walk's start) and begins
  double s_start = 0;
  for (int k = 0; k <= slack; ++k) s_start += hull.pieces[k].length;
  const double s_slack = s_start + P - hull.pieces[slack].length;

  WrapResult result;
  result.hull_perimeter = P;
  result.slack_piece = slack;
  std::vector<Vec2>& pins = result.pins;
  std::vector<double> arc_at{s_start};
  pins.push_back(hull.point(s_start));
  const double s_end = s_start + P;
  // chord walk: the next pin is the hull point at distance `pitch` ahead
  while (arc_at.back() < s_slack && static_cast<int>(pins.size()) < num_shoes) {
    const double s = arc_at.back();
    const Vec2 q = pins.back();
    double lo = s, hi = s + pitch;  // a chord is never longer than its arc
    while ((hull.point(hi) - q).norm() < pitch && hi < s_end) lo = hi, hi += 0.25 * pitch;
    if (hi >= s_end) break;  // within a pitch of the first pin: close from here
    for (int it = 0; it < 200 && hi - lo > 1e-15 * (1 + std::abs(hi)); ++it) {
      const double mid = 0.5 * (lo + hi);
      ((hull.point(mid) - q).norm() < pitch ? lo : hi) = mid;
    }
    arc_at.push_back(hi);
    pins.push_back(hull.point(hi));
  }

  // close the gap with two straight legs meeting outside the hull
  auto legs = [&](int n) { return std::pair<int, int>{(n + 1) / 2, n / 2}; };
  while (true) {
    const int n_left = num_shoes - (static_cast<int>(pins.size()) - 1);
    const double g = (pins.front() - pins.back()).norm();
    const auto [a, b] = legs(n_left);
    const bool feasible = n_left >= 1 && (a - b) * pitch <= g + 1e-12 && g <= n_left * pitch + 1e-12 &&
                          (b > 0 || std::abs(g - pitch) < 1e-12);
    if (feasible) break;
    if (pins.size() <= 2) throw std::invalid_argument("the track cannot be closed around these wheels");
    pins.pop_back();
    arc_at.pop_back();
  }
  const int n_left = num_shoes - (static_cast<int>(pins.size()) - 1);
  const auto [a, b] = legs(n_left);
  if (b == 0) return result;  // the last chord closes exactly on the first pin
  const Vec2 A = pins.back(), B = pins.front();
  const double g = (B - A).norm();
  const Hull::Piece& sp = hull.pieces[slack];
  const Vec2 u = g > 1e-12 ? Vec2((B - A) / g) : Vec2((sp.b - sp.a).normalized());
  const double la = a * pitch, lb = b * pitch;
  const double x = g > 1e-12 ? (la * la - lb * lb + g * g) / (2 * g) : 0.0;
  const double h = std::sqrt(std::max(0.0, la * la - x * x));
  const Vec2 C = A + x * u + h * right_of(u);
  result.sag_depth = h;
  for (int k = 1; k <= a; ++k) pins.push_back(A + (static_cast<double>(k) / a) * (C - A));
  for (int k = 1; k < b; ++k) pins.push_back(C + (static_cast<double>(k) / b) * (B - C));
  return result;
}

}  // namespace motive::plugins::tracks
