#include "sprocket_profile.h"

#include "plane_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace motive::plugins::tracks {

namespace {

using plane::angle_of;
using plane::cross;
using plane::kTwoPi;
using plane::polar;
using plane::rotate;
using plane::wrap;
constexpr double kPi = std::numbers::pi;

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

ProfileFeature segment(const Vec2& a, const Vec2& b, bool engaging) {
  ProfileFeature f;
  f.kind = ProfileFeature::Kind::Segment;
  f.a = a;
  f.b = b;
  f.engaging = engaging;
  return f;
}

// the arc of `center` and `radius` from point p to point q, turning the
// given way (sweep sign), the shorter way round when `minor`
ProfileFeature arc(const Vec2& center, double radius, const Vec2& p, const Vec2& q, bool counter_clockwise,
                   bool engaging) {
  ProfileFeature f;
  f.kind = ProfileFeature::Kind::Arc;
  f.center = center;
  f.radius = radius;
  f.start = angle_of(p - center);
  const double end = angle_of(q - center);
  f.sweep = counter_clockwise ? wrap(end - f.start) : -wrap(f.start - end);
  f.engaging = engaging;
  return f;
}

// Closest point of a feature to c: the point, and whether it is inside the
// feature (not clamped to an end).
struct Closest {
  Vec2 point;
  bool interior = false;
};

Closest closest(const ProfileFeature& f, const Vec2& c) {
  if (f.kind == ProfileFeature::Kind::Segment) {
    const Vec2 d = f.b - f.a;
    const double L2 = d.squaredNorm();
    const double t = L2 > 0 ? (c - f.a).dot(d) / L2 : 0.0;
    // the ends count as interior: at a smooth join both features report the point
    if (t < 0) return {f.a, false};
    if (t > 1) return {f.b, false};
    return {f.a + t * d, true};
  }
  const Vec2 w = c - f.center;
  const double n = w.norm();
  // at the centre every point of the arc is as close: take its middle
  const double phi = n > 0 ? angle_of(w) : f.start + 0.5 * f.sweep;
  const double along = f.sweep >= 0 ? wrap(phi - f.start) : wrap(f.start - phi);
  if (along <= std::abs(f.sweep) + 1e-12 || along >= kTwoPi - 1e-12) return {f.center + polar(f.radius, phi), true};
  const Vec2 s = f.start_point(), e = f.end_point();
  return (c - s).squaredNorm() <= (c - e).squaredNorm() ? Closest{s, false} : Closest{e, false};
}

// outward unit normal of a feature at its interior point p
Vec2 outward(const ProfileFeature& f, const Vec2& p) {
  if (f.kind == ProfileFeature::Kind::Segment) {
    const Vec2 d = (f.b - f.a).normalized();
    return {d.y(), -d.x()};
  }
  const Vec2 r = (p - f.center) / f.radius;
  return f.sweep >= 0 ? r : Vec2(-r);
}

}  // namespace

Vec2 ProfileFeature::start_point() const { return kind == Kind::Segment ? a : center + polar(radius, start); }
Vec2 ProfileFeature::end_point() const { return kind == Kind::Segment ? b : center + polar(radius, start + sweep); }
Vec2 ProfileFeature::start_tangent() const {
  if (kind == Kind::Segment) return (b - a).normalized();
  const Vec2 t(-std::sin(start), std::cos(start));
  return sweep >= 0 ? t : Vec2(-t);
}
Vec2 ProfileFeature::end_tangent() const {
  if (kind == Kind::Segment) return (b - a).normalized();
  const Vec2 t(-std::sin(start + sweep), std::cos(start + sweep));
  return sweep >= 0 ? t : Vec2(-t);
}

void GearProfile::close(double phase, double outer_radius) {
  phase_ = phase;
  outer_radius_ = outer_radius;
  first_.push_back(static_cast<int>(features_.size()));
  for (std::size_t k = 0; k + 1 < first_.size(); ++k)
    if (first_[k + 1] - first_[k] > kMaxFeaturesPerPeriod)
      throw std::logic_error("GearProfile: a tooth period with more features than kMaxFeaturesPerPeriod");
  ends_.clear();
  for (const ProfileFeature& f : features_)
    ends_.push_back({f.start_point(), f.end_point(), f.start_tangent(), f.end_tangent()});
}

GearProfile GearProfile::single_pin(int n, double RT, double R, double RC) {
  if (n < 1 || n > 1000) throw ProfileError("Number Teeth", "expected 1 to 1000 teeth, got " + std::to_string(n));
  if (!(RT > 0)) throw ProfileError("Profile/Addendum Radius", "expected a radius > 0 m, got " + num(RT));
  if (!(R > 0)) throw ProfileError("Profile/Arc Radius", "expected a radius > 0 m, got " + num(R));
  if (!(RC > 0)) throw ProfileError("Profile/Arc Centers Radius", "expected a radius > 0 m, got " + num(RC));
  // where a gap arc cuts the addendum circle: y0 along the gap's centre
  // line, x0 across it (the two circles' radical line)
  const double y0 = (RT * RT + RC * RC - R * R) / (2 * RC);
  const double x0_2 = RT * RT - y0 * y0;
  if (RT >= RC + R)
    throw ProfileError("Profile/Addendum Radius",
                       "the gap arcs (radius " + num(R) + " m, centres at " + num(RC) + " m) reach only " +
                           num(RC + R) + " m from the centre: an addendum radius of " + num(RT) +
                           " m leaves them no tooth gap to cut; expected a radius < " + num(RC + R) + " m");
  if (RT <= std::abs(RC - R)) {
    if (R > RC)
      throw ProfileError("Profile/Arc Radius", "a gap arc of radius " + num(R) + " m about centres " + num(RC) +
                                                   " m out holds the whole addendum circle (" + num(RT) +
                                                   " m): expected a radius < " + num(RC + RT) + " m");
    throw ProfileError("Profile/Addendum Radius",
                       "an addendum radius of " + num(RT) + " m lies inside the gaps' root circle (" + num(RC - R) +
                           " m = arc centres radius - arc radius): expected a radius > " + num(RC - R) + " m");
  }
  if (!(x0_2 > 0)) throw ProfileError("Profile/Arc Radius", "the gap arcs do not cut the addendum circle");
  const double x0 = std::sqrt(x0_2);
  const double beta = kTwoPi / n;
  const double half_gap = std::atan2(x0, y0);  // the gap's half angle on the addendum circle
  if (!(half_gap < beta / 2))
    throw ProfileError("Profile/Arc Radius",
                       "gap arcs of radius " + num(R) + " m open " + num(2 * half_gap * 180 / kPi) +
                           " deg of the addendum circle, more than the tooth pitch of " + num(360.0 / n) +
                           " deg (" + std::to_string(n) + " teeth): the profile does not close");
  GearProfile g;
  g.num_teeth_ = n;
  g.pitch_ = beta;
  const double phase = -kPi / 2;  // gap 0 straight below the centre (Chrono's arc at the lowest z)
  for (int k = 0; k < n; ++k) {
    g.first_.push_back(static_cast<int>(g.features_.size()));
    const double th = phase + k * beta;
    const Vec2 u(std::cos(th), std::sin(th)), t(-std::sin(th), std::cos(th));
    const Vec2 center = RC * u;
    const Vec2 q_in = y0 * u - x0 * t, q_out = y0 * u + x0 * t;
    // the gap arc, through the root RC - R: concave, clockwise about its centre
    ProfileFeature gap = arc(center, R, q_in, q_out, false, true);
    gap.sweep = -2 * std::atan2(x0, RC - y0);
    // the tooth top: two chords meeting on the addendum circle half a pitch on
    const Vec2 top = polar(RT, th + beta / 2);
    const double thn = th + beta;
    const Vec2 q_next = y0 * Vec2(std::cos(thn), std::sin(thn)) - x0 * Vec2(-std::sin(thn), std::cos(thn));
    for (ProfileFeature f : {gap, segment(q_out, top, false), segment(top, q_next, false)}) {
      f.period = k;
      g.features_.push_back(f);
    }
  }
  g.close(phase, RT);
  g.engage_radius_ = RC;  // Chrono tests a pin only when its centre is within the arc centres' circle
  return g;
}

GearProfile GearProfile::double_pin(int n, double RT, double R, double C, double W) {
  if (n < 1 || n > 1000) throw ProfileError("Number Teeth", "expected 1 to 1000 teeth, got " + std::to_string(n));
  if (!(RT > 0)) throw ProfileError("Profile/Addendum Radius", "expected a radius > 0 m, got " + num(RT));
  if (!(R > 0)) throw ProfileError("Profile/Arc Radius", "expected a radius > 0 m, got " + num(R));
  if (!(C > 0)) throw ProfileError("Profile/Arc Center Height", "expected a height > 0 m, got " + num(C));
  const double D = W - R;  // half the tooth's width: the flanks' offset from the teeth's centre lines
  if (!(D > 0))
    throw ProfileError("Profile/Arc Center Offset", "expected an offset > the arc radius (" + num(R) +
                                                        " m) so that the teeth have a width, got " + num(W));
  if (!(D < RT))
    throw ProfileError("Profile/Arc Center Offset", "teeth of half width " + num(D) +
                                                        " m do not fit in an addendum radius of " + num(RT) + " m");
  if (!(C < RT - D))
    throw ProfileError("Profile/Arc Center Height",
                       "expected a height < " + num(RT - D) +
                           " m (addendum radius - tooth half width) so that the flanks have a length, got " + num(C));
  const double beta = kTwoPi / n;
  const double s = std::sin(beta / 2), c = std::cos(beta / 2);
  // the root fillets' centres must stay on their own side of the space
  if (!(C * s - W * c >= 0))
    throw ProfileError("Profile/Arc Center Offset",
                       "root fillets offset " + num(W) + " m from the space's centre line cross over at height " +
                           num(C) + " m with " + std::to_string(n) + " teeth: expected an offset <= " +
                           num(C * s / c) + " m; the profile does not close");
  if (!(C * c + W * s - R > 0))
    throw ProfileError("Profile/Arc Center Height", "the tooth space's root reaches the gear centre");
  // one tooth space, centred on +v (Chrono's points p0..p4, left and right)
  const Vec2 p0L = (RT - D) * Vec2(-s, c), p0R = (RT - D) * Vec2(s, c);
  const Vec2 p1L = p0L + D * Vec2(c, s), p1R = p0R + D * Vec2(-c, s);
  const Vec2 p2L = C * Vec2(-s, c) + D * Vec2(c, s), p2R = C * Vec2(s, c) + D * Vec2(-c, s);
  const Vec2 p3L = p2L + R * Vec2(c, s), p3R = p2R + R * Vec2(-c, s);
  const Vec2 p4L = p3L - Vec2(0, R), p4R = p3R - Vec2(0, R);
  const Vec2 tipR = RT * Vec2(s, c), tipL = RT * Vec2(-s, c);
  const std::vector<ProfileFeature> space = {
      arc(p0R, D, tipR, p1R, true, false),  // the right tooth's rounded tip
      segment(p1R, p2R, true),              // right flank, inwards
      // right root fillet (concave); Chrono's callback passes the fillet's
      // centre as its first end point (CheckCircleArc(..., p3R, R, p3R, p4R)),
      // so its test never fires: here it is the mirror of the left one
      arc(p3R, R, p2R, p4R, false, true),
      segment(p4R, p4L, true),              // flat root
      arc(p3L, R, p4L, p2L, false, true),   // left root fillet
      segment(p2L, p1L, true),              // left flank, outwards
      arc(p0L, D, p1L, tipL, true, false),  // the left tooth's rounded tip
  };
  GearProfile g;
  g.num_teeth_ = n;
  g.pitch_ = beta;
  const double phase = kPi / 2;  // space 0 straight above the centre (Chrono's +z)
  for (int k = 0; k < n; ++k) {
    g.first_.push_back(static_cast<int>(g.features_.size()));
    const double rot = k * beta;  // space k at phase + k beta
    for (ProfileFeature f : space) {
      f.period = k;
      f.a = rotate(f.a, rot);
      f.b = rotate(f.b, rot);
      f.center = rotate(f.center, rot);
      f.start += rot;
      g.features_.push_back(f);
    }
  }
  g.close(phase, RT);
  return g;
}

GearProfile GearProfile::band(int n, double OR, double BW, double TW, double depth, double AR) {
  if (n < 1 || n > 1000) throw ProfileError("Number Teeth", "expected 1 to 1000 teeth, got " + std::to_string(n));
  if (!(OR > 0)) throw ProfileError("Profile/Outer Radius", "expected a radius > 0 m, got " + num(OR));
  if (!(BW > 0 && BW < 2 * OR))
    throw ProfileError("Profile/Base Width", "expected a width in (0, " + num(2 * OR) + ") m, got " + num(BW));
  const double beta = kTwoPi / n;
  const double h = std::asin(BW / 2 / OR);  // the notch's half angle on the outer circle
  if (!(h < beta / 2))
    throw ProfileError("Profile/Base Width", "notches " + num(BW) + " m wide take " + num(2 * h * 180 / kPi) +
                                                 " deg of the outer circle, more than the tooth pitch of " +
                                                 num(360.0 / n) + " deg: the profile does not close");
  if (!(TW >= 0 && TW < BW))
    throw ProfileError("Profile/Tip Width", "expected a width in [0, " + num(BW) + ") m, got " + num(TW));
  if (!(depth > 0 && depth < OR * std::cos(h)))
    throw ProfileError("Profile/Tooth Depth",
                       "expected a depth in (0, " + num(OR * std::cos(h)) + ") m, got " + num(depth));
  // one notch, centred on +u
  const Vec2 Au = polar(OR, h), Al = polar(OR, -h);
  const Vec2 Bu(OR * std::cos(h) - depth, TW / 2), Bl(OR * std::cos(h) - depth, -TW / 2);
  const double half_chord = (Au - Bu).norm() / 2;
  if (!(AR >= half_chord))
    throw ProfileError("Profile/Arc Radius", "flank arcs of radius " + num(AR) + " m cannot join the notch's base and tip " +
                                                 num(2 * half_chord) + " m apart: expected a radius >= " +
                                                 num(half_chord) + " m");
  // each flank's centre on the notch's side of its chord (+u), as Chrono's
  // CalcCircleCenter places it: material outside the circle, concave
  auto flank_center = [&](const Vec2& a, const Vec2& b) {
    const Vec2 m = (a + b) / 2, d = (b - a).normalized();
    Vec2 perp(-d.y(), d.x());
    if (perp.x() < 0) perp = -perp;
    return Vec2(m + std::sqrt(std::max(0.0, AR * AR - half_chord * half_chord)) * perp);
  };
  const std::vector<ProfileFeature> notch = {
      arc(flank_center(Al, Bl), AR, Al, Bl, false, true),  // lower flank, inwards
      segment(Bl, Bu, true),                               // the notch's bottom
      arc(flank_center(Bu, Au), AR, Bu, Au, false, true),  // upper flank, outwards
      arc(Vec2::Zero(), OR, Au, polar(OR, beta - h), true, true),  // the rim up to the next notch
  };
  GearProfile g;
  g.num_teeth_ = n;
  g.pitch_ = beta;
  g.band_shape_ = BandShape{OR, BW, TW, depth, AR};
  for (int k = 0; k < n; ++k) {
    g.first_.push_back(static_cast<int>(g.features_.size()));
    const double rot = k * beta;
    for (ProfileFeature f : notch) {
      f.period = k;
      f.a = rotate(f.a, rot);
      f.b = rotate(f.b, rot);
      f.center = rotate(f.center, rot);
      f.start += rot;
      g.features_.push_back(f);
    }
  }
  g.close(0.0, OR);
  return g;
}

GearProfile GearProfile::rotated(double angle) const {
  GearProfile g = *this;
  for (ProfileFeature& f : g.features_) {
    f.a = rotate(f.a, angle);
    f.b = rotate(f.b, angle);
    f.center = rotate(f.center, angle);
    f.start += angle;
  }
  g.first_.pop_back();
  g.close(phase_ + angle, outer_radius_);
  return g;
}

int GearProfile::candidate_periods(const Vec2& c, std::array<int, 3>& out) const {
  const int n = num_teeth_;
  const long k = std::lround((angle_of(c) - phase_) / pitch_);
  int count = 0;
  for (long d = -1; d <= 1; ++d) {
    const int p = static_cast<int>(((k + d) % n + n) % n);
    if (std::find(out.begin(), out.begin() + count, p) == out.begin() + count) out[count++] = p;
  }
  return count;
}

std::vector<ProfileContact> GearProfile::contacts(const Vec2& c, double r, bool full) const {
  ProfileContacts found;
  contacts(c, r, full, found);
  return {found.begin(), found.end()};
}

void GearProfile::contacts(const Vec2& c, double r, bool full, ProfileContacts& out) const {
  out.size = 0;
  const double c_norm = c.norm();
  if (num_teeth_ == 0 || c_norm > outer_radius_ + r) return;
  if (!full && engage_radius_ > 0 && c_norm > engage_radius_) return;
  const int total = static_cast<int>(features_.size());
  struct Candidate {
    int feature;
    Closest at;
    double dist;
  };
  // the builders give at most 7 features a period: 3 periods fit
  std::array<Candidate, 3 * kMaxFeaturesPerPeriod> candidates;
  int num_candidates = 0;
  std::array<int, 3> periods;
  const int num_periods = candidate_periods(c, periods);
  for (int k = 0; k < num_periods; ++k)
    for (int i = first_[periods[k]]; i < first_[periods[k] + 1]; ++i) {
      if (!full && !features_[i].engaging) continue;
      const Closest at = closest(features_[i], c);
      candidates[num_candidates++] = {i, at, (c - at.point).norm()};
    }
  if (num_candidates == 0) return;
  const Candidate* nearest =
      std::min_element(candidates.begin(), candidates.begin() + num_candidates,
                       [](const Candidate& a, const Candidate& b) { return a.dist < b.dist; });
  // inside or outside the material, from the nearest feature: its outward
  // normal for an interior point; at a corner (full profile only) whether
  // the corner is convex (c then outside) or concave (inside)
  bool inside = false;
  ProfileContact deepest;
  if (nearest->at.interior) {
    const Vec2 n = outward(features_[nearest->feature], nearest->at.point);
    const double s = (c - nearest->at.point).dot(n);
    inside = s < 0;
    deepest = {nearest->at.point, n, r - s};
  } else if (full) {
    // the corner the nearest point is: the start of this feature or of the next
    int i = nearest->feature;
    if ((nearest->at.point - ends_[i].start).squaredNorm() > (nearest->at.point - ends_[i].end).squaredNorm())
      i = (i + 1) % total;
    const int prev = (i + total - 1) % total;
    const double turn = cross(ends_[prev].end_tangent, ends_[i].start_tangent);
    if (turn < 0 && nearest->dist > 0) {
      inside = true;
      deepest = {nearest->at.point, (nearest->at.point - c) / nearest->dist, r + nearest->dist};
    }
  } else {
    return;  // Chrono's test: no contact beyond the ends of the engaging features
  }
  if (inside) {
    out.push(deepest);
    return;
  }
  // outside: every feature within r, touched at an interior point
  for (int k = 0; k < num_candidates; ++k) {
    const Candidate& cand = candidates[k];
    if (!cand.at.interior || !(cand.dist < r)) continue;
    const Vec2 n = outward(features_[cand.feature], cand.at.point);
    const double s = (c - cand.at.point).dot(n);
    if (!(s >= 0 && s < r)) continue;
    // a smooth join's point, found by both features, counts once
    const bool seen = std::any_of(out.begin(), out.end(), [&](const ProfileContact& o) {
      return (o.point - cand.at.point).squaredNorm() < 1e-20 && o.normal.dot(n) > 1 - 1e-9;
    });
    if (!seen) out.push({cand.at.point, n, r - s});
  }
  if (!full) return;
  // and every convex corner within r whose normal cone holds c
  for (int k = 0; k < num_periods; ++k)
    for (int i = first_[periods[k]]; i < first_[periods[k] + 1]; ++i) {
      const Vec2& v = ends_[i].start;
      const Vec2 w = c - v;
      const double d = w.norm();
      if (!(d > 0 && d < r)) continue;
      const int prev = (i + total - 1) % total;
      const Vec2 &t_in = ends_[prev].end_tangent, &t_out = ends_[i].start_tangent;
      if (!(cross(t_in, t_out) > 1e-9) || !(w.dot(t_in) > 0) || !(w.dot(t_out) < 0)) continue;
      out.push({v, w / d, r - d});
    }
}

double GearProfile::signed_distance(const Vec2& p) const {
  // the depth of a zero-radius circle, with every feature, and its sign
  double best = std::numeric_limits<double>::infinity();
  int best_i = -1;
  Closest best_at;
  for (int i = 0; i < static_cast<int>(features_.size()); ++i) {
    const Closest at = closest(features_[i], p);
    const double d = (p - at.point).norm();
    if (d < best) best = d, best_i = i, best_at = at;
  }
  if (best_i < 0) return best;
  if (best_at.interior) {
    const double s = (p - best_at.point).dot(outward(features_[best_i], best_at.point));
    return s < 0 ? -best : best;
  }
  const int total = static_cast<int>(features_.size());
  int i = best_i;
  if ((best_at.point - features_[i].start_point()).squaredNorm() >
      (best_at.point - features_[i].end_point()).squaredNorm())
    i = (i + 1) % total;
  const int prev = (i + total - 1) % total;
  return cross(features_[prev].end_tangent(), features_[i].start_tangent()) < 0 ? -best : best;
}

}  // namespace motive::plugins::tracks
