#include "band_tooth_contact.h"

#include "plane_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace motive::plugins::tracks {

namespace {

using plane::angle_of;
using plane::kTwoPi;
using plane::polar;
using plane::rotate;
using plane::wrap;

// The centre of the circle of radius r through a and b on the side of the
// chord a -> b that `side` points to (a vector off the chord).
Vec2 circle_center(const Vec2& a, const Vec2& b, double r, const Vec2& side) {
  const Vec2 m = (a + b) / 2, d = (b - a).normalized();
  Vec2 perp(-d.y(), d.x());
  if (perp.dot(side) < 0) perp = -perp;
  const double half = (b - a).norm() / 2;
  if (!(r >= half)) throw std::invalid_argument("flank arcs too small to join base and tip");
  return m + std::sqrt(r * r - half * half) * perp;
}

// The minor arc of centre c from p to q: its start angle and span.
void minor_arc(const Vec2& c, const Vec2& p, const Vec2& q, double& start, double& span) {
  const double a = angle_of(p - c), b = angle_of(q - c);
  const double ccw = wrap(b - a);
  if (ccw <= std::numbers::pi) {
    start = wrap(a);
    span = ccw;
  } else {
    start = wrap(b);
    span = kTwoPi - ccw;
  }
}

// Whether angle lies on the arc [start, start + span].
bool on_arc(double angle, double start, double span) { return wrap(angle - start) <= span; }

// A notch flank (concave: material outside its circle) against a tooth
// flank (convex: material inside its circle).
void arc_arc(const Vec2& gear_center, double gear_radius, double gear_start, double gear_span,
             const Vec2& tooth_center, double tooth_radius, double tooth_start, double tooth_span,
             ProfileContacts& out) {
  // the notch flank's point towards the tooth flank's centre, or its nearer end
  const double toward = angle_of(tooth_center - gear_center);
  Vec2 point = gear_center + polar(gear_radius, toward);
  if (!on_arc(toward, gear_start, gear_span)) {
    const Vec2 first = gear_center + polar(gear_radius, gear_start);
    const Vec2 last = gear_center + polar(gear_radius, gear_start + gear_span);
    point = (point - first).squaredNorm() <= (point - last).squaredNorm() ? first : last;
  }
  const Vec2 off = tooth_center - point;
  const double distance = off.norm();
  // the point must face the tooth's own flank, and lie within its circle
  if (!(distance > 0) || !on_arc(angle_of(-off), tooth_start, tooth_span)) return;
  const double depth = tooth_radius - distance;
  if (!(depth > 0)) return;
  out.push({point, off / distance, depth});
}

// The segment p1 - p2 against the gear's rim (the circle of radius r about
// the gear's centre).
void segment_rim(const Vec2& p1, const Vec2& p2, double r, ProfileContacts& out) {
  const Vec2 s = p2 - p1;
  const double ss = s.squaredNorm();
  const double t = ss > 0 ? std::clamp(-p1.dot(s) / ss, 0.0, 1.0) : 0.0;
  const Vec2 q = p1 + t * s;
  const double d = q.norm();
  if (!(d < r) || !(d > 0)) return;
  const Vec2 n = q / d;
  out.push({r * n, n, r - d});
}

// The parameter along p + alpha (q - p), clamped to [0, 1], where the line
// meets the ray from the centre at `angle`.
double clip_at(const Vec2& p, const Vec2& q, double angle) {
  const Vec2 v = q - p, u = polar(1, angle);
  const double det = v.y() * u.x() - v.x() * u.y();  // solves p + alpha v = s u
  if (det == 0) return 1;
  return std::clamp((p.x() * u.y() - p.y() * u.x()) / det, 0.0, 1.0);
}

}  // namespace

BandTooth2D BandTooth2D::from(const TrackTooth& t) {
  BandTooth2D o;
  const Vec2 base(t.base_center_B.x(), t.base_center_B.z());
  o.arc_radius = t.arc_radius;
  for (double side : {1.0, -1.0}) {
    const Vec2 b = base + Vec2(side * t.base_length / 2, 0), p = base + Vec2(side * t.tip_length / 2, t.height);
    // the flank's centre towards the tooth's inside: it bulges outwards
    const Vec2 c = circle_center(b, p, t.arc_radius, Vec2(-side, 0));
    double start = 0, span = 0;
    minor_arc(c, b, p, start, span);
    (side > 0 ? o.plus_center : o.minus_center) = c;
    (side > 0 ? o.plus_start : o.minus_start) = start;
    (side > 0 ? o.plus_span : o.minus_span) = span;
    // every flank point within the flank's chord end plus its bulge
    const double half = (p - b).norm() / 2;
    const double bulge = t.arc_radius - std::sqrt(t.arc_radius * t.arc_radius - half * half);
    o.reach = std::max({o.reach, b.norm() + bulge, p.norm() + bulge});
  }
  const double tip = t.tip_contact_height >= 0 ? t.tip_contact_height : t.height;
  o.tip_plus = base + Vec2(t.tip_length / 2, tip);
  o.tip_minus = base + Vec2(-t.tip_length / 2, tip);
  o.reach = std::max({o.reach, o.tip_plus.norm(), o.tip_minus.norm()});
  return o;
}

bool BandTooth2D::same_outline(const BandTooth2D& b) const {
  return plus_center == b.plus_center && minus_center == b.minus_center && plus_start == b.plus_start &&
         plus_span == b.plus_span && minus_start == b.minus_start && minus_span == b.minus_span &&
         arc_radius == b.arc_radius && tip_plus == b.tip_plus && tip_minus == b.tip_minus;
}

BandGear2D BandGear2D::from(const GearProfile& profile) {
  const auto& shape = profile.band_shape();
  if (!shape) throw std::invalid_argument("not a band gear's profile");
  BandGear2D g;
  g.num_teeth = profile.num_teeth();
  g.pitch = profile.pitch_angle();
  g.phase = profile.phase();
  g.outer_radius = shape->outer_radius;
  g.arc_radius = shape->arc_radius;
  const double R = shape->outer_radius;
  g.half_angle = std::asin(shape->base_width / 2 / R);
  // notch 0 on +u: base corners on the rim, tip corners tooth_depth inwards
  // of the base's chord (ChSprocketBand::GetProfile's construction)
  const double u_tip = R * std::cos(g.half_angle) - shape->tooth_depth;
  for (double side : {1.0, -1.0}) {
    const Vec2 base = polar(R, side * g.half_angle), tip(u_tip, side * shape->tip_width / 2);
    // concave: the centre on the notch's open side of the chord, outwards
    const Vec2 c = circle_center(tip, base, shape->arc_radius, Vec2(1, 0));
    double start = 0, span = 0;
    minor_arc(c, base, tip, start, span);
    (side > 0 ? g.upper_center : g.lower_center) = c;
    (side > 0 ? g.upper_start : g.lower_start) = start;
    (side > 0 ? g.upper_span : g.lower_span) = span;
  }
  return g;
}

void band_tooth_contacts(const BandGear2D& g, const BandTooth2D& t, const Vec2& origin, const Vec2& x_axis,
                         const Vec2& z_axis, ProfileContacts& out) {
  out.size = 0;
  const double reach = g.outer_radius + t.reach;
  if (origin.squaredNorm() > reach * reach) return;
  auto place = [&](const Vec2& p_B) { return Vec2(origin + p_B.x() * x_axis + p_B.y() * z_axis); };

  // the tip against the rim, between the notches
  const Vec2 p = place(t.tip_plus), m = place(t.tip_minus);
  const double ap = angle_of(p) - g.phase, am = angle_of(m) - g.phase;
  const double kp = std::floor(ap / g.pitch), km = std::floor(am / g.pitch);
  auto over_rim = [&](double a, double k) {
    const double in_period = a - k * g.pitch;
    return in_period >= g.half_angle && in_period <= g.pitch - g.half_angle;
  };
  const bool p_on = over_rim(ap, kp), m_on = over_rim(am, km);
  if (p_on && m_on) {
    segment_rim(p, m, g.outer_radius, out);
  } else if (m_on) {
    // p leans into the notch after m's stretch of rim: cut it where the rim ends
    const double a = clip_at(m, p, g.phase + km * g.pitch + g.pitch - g.half_angle);
    segment_rim(m + a * (p - m), m, g.outer_radius, out);
  } else if (p_on) {
    const double a = clip_at(p, m, g.phase + kp * g.pitch + g.half_angle);
    segment_rim(p + a * (m - p), p, g.outer_radius, out);
  }

  // the flanks against the nearest notch's flanks
  const double notch = g.phase + g.pitch * std::round((angle_of(origin) - g.phase) / g.pitch);
  const double turn = angle_of(x_axis);
  arc_arc(rotate(g.upper_center, notch), g.arc_radius, g.upper_start + notch, g.upper_span, place(t.plus_center),
          t.arc_radius, t.plus_start + turn, t.plus_span, out);
  arc_arc(rotate(g.lower_center, notch), g.arc_radius, g.lower_start + notch, g.lower_span, place(t.minus_center),
          t.arc_radius, t.minus_start + turn, t.minus_span, out);
}

}  // namespace motive::plugins::tracks
