// The 2-D tooth profile of a sprocket gear and its contact with circles (the
// cross-sections of track pins in a gear plate's plane).
//
// Frame: the profile lies in the gear body's x-z plane; a point is
// (x, z) = (u, v) and angles are atan2(v, u).  The profile is a closed
// chain of circular arcs and straight segments around the gear centre,
// traversed counter-clockwise in (u, v) with the gear's material on the left,
// so that every feature knows its outward side:
//   - a segment a -> b: outward normal (d_v, -d_u), d = (b - a)/|b - a|;
//   - an arc with sweep > 0 (counter-clockwise about its centre, convex:
//     the material inside its circle): outward away from the centre;
//   - an arc with sweep < 0 (clockwise, concave: a tooth gap, the material
//     outside its circle): outward towards the centre.
// The geometry is exact (no mesh): closest points on arcs and segments in
// closed form.
//
// The three builders follow the profiles of Chrono::Vehicle's sprockets
// (ChSprocketSinglePin, ChSprocketDoublePin, ChSprocketBand ::GetProfile,
// release 9/10), with their phase (where gap 0 sits) so that track shoes
// wrapped as Chrono wraps them engage: they check that the profile closes
// and say what is wrong otherwise (ProfileError).
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace motive::plugins::tracks {

using Vec2 = Eigen::Vector2d;

// A profile that does not close (arcs that miss the addendum circle, gaps
// wider than the tooth pitch...): `key` names the config key at fault.
class ProfileError : public std::runtime_error {
 public:
  ProfileError(std::string key, const std::string& message) : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

struct ProfileFeature {
  enum class Kind { Segment, Arc } kind = Kind::Segment;
  // Whether Chrono's collision callback for this sprocket tests the feature
  // (the gap arcs of a single-pin gear, the whole tooth space of a
  // double-pin gear); the others (tooth tops) are tested only when a
  // sprocket asks for the full profile.
  bool engaging = true;
  int period = 0;  // the tooth gap it belongs to, 0..num_teeth-1
  // segment
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();
  // arc: centre, radius, start angle, signed sweep (rad)
  Vec2 center = Vec2::Zero();
  double radius = 0;
  double start = 0;
  double sweep = 0;

  Vec2 start_point() const;
  Vec2 end_point() const;
  // unit tangent along the traversal at the start / the end
  Vec2 start_tangent() const;
  Vec2 end_tangent() const;
};

// One touching point of a circle and the profile.
struct ProfileContact {
  Vec2 point = Vec2::Zero();   // on the profile
  Vec2 normal = Vec2::UnitX(); // unit, out of the gear's material: the direction the circle is pushed
  double depth = 0;            // m, > 0: how far the circle reaches into the material
};

// The contacts of one circle, without allocating: a circle touches a few
// features at most (the three gears' tooth spaces have at most 7; a
// contact beyond the capacity would be dropped).
struct ProfileContacts {
  static constexpr int kCapacity = 8;
  std::array<ProfileContact, kCapacity> items;
  int size = 0;

  void push(const ProfileContact& c) {
    if (size < kCapacity) items[size++] = c;
  }
  const ProfileContact* begin() const { return items.data(); }
  const ProfileContact* end() const { return items.data() + size; }
};

class GearProfile {
 public:
  static constexpr int kMaxFeaturesPerPeriod = 8;

  // Chrono's single-pin gear: num_teeth gaps, each an arc of radius
  // `arc_radius` centred on the circle of radius `arc_centers_radius`, cut
  // out of the addendum circle (radius `addendum_radius`); between gaps a
  // tooth top of two chords meeting on the addendum circle half a pitch
  // from the gaps.  Gap k is centred at angle -pi/2 + k 2 pi / num_teeth
  // (gap 0 straight below the centre).
  static GearProfile single_pin(int num_teeth, double addendum_radius, double arc_radius, double arc_centers_radius);
  // Chrono's double-pin gear: each tooth space has straight flanks offset
  // D = W - R from the teeth's centre lines, root fillets of radius R
  // centred at height C and offset W from the space's centre line, and a
  // flat root between them; tooth tips are rounded with radius D up to
  // the addendum circle.  Space k is centred at angle pi/2 + k 2 pi / n.
  static GearProfile double_pin(int num_teeth, double addendum_radius, double arc_radius, double arc_center_height,
                                double arc_center_offset);
  // Chrono's band gear: notches cut into the outer circle (radius
  // `outer_radius`), `base_width` wide on it and `tooth_depth` deep, with a
  // flat bottom `tip_width` wide and flanks of radius `arc_radius`.  Notch k
  // is centred at angle k 2 pi / n.
  static GearProfile band(int num_teeth, double outer_radius, double base_width, double tip_width,
                          double tooth_depth, double arc_radius);

  // A band gear's dimensions, as its builder got them (empty for the other
  // gears): band_tooth_contact.h tests a band's teeth against the notches
  // as Chrono's SprocketBandContactCB does, from these.
  struct BandShape {
    double outer_radius = 0, base_width = 0, tip_width = 0, tooth_depth = 0, arc_radius = 0;  // m
  };
  const std::optional<BandShape>& band_shape() const { return band_shape_; }

  // The same profile turned by `angle` (rad) about the gear's centre,
  // counter-clockwise in (u, v): gap k then centred at phase + angle + k pitch.
  GearProfile rotated(double angle) const;
  // Angle of gap (space, notch) 0's centre, rad.
  double phase() const { return phase_; }

  int num_teeth() const { return num_teeth_; }
  double pitch_angle() const { return pitch_; }
  double outer_radius() const { return outer_radius_; }
  const std::vector<ProfileFeature>& features() const { return features_; }

  // Contacts of the circle of centre c and radius r >= 0 with the profile.
  // Only the engaging features when `full` is false (Chrono's test, which
  // for a single-pin gear also skips circles centred beyond the arc
  // centres' circle), all
  // of them and the convex corners between them when true.  When c lies
  // outside the material: every feature and convex corner within r of c
  // touches (a pin in a gap may touch both flanks); when inside: the
  // nearest feature alone, with depth r + distance.
  void contacts(const Vec2& c, double r, bool full, ProfileContacts& out) const;
  std::vector<ProfileContact> contacts(const Vec2& c, double r, bool full) const;
  // Signed distance of a point to the whole profile: > 0 outside the
  // material, < 0 inside.
  double signed_distance(const Vec2& p) const;

 private:
  int num_teeth_ = 0;
  double pitch_ = 0;
  double phase_ = 0;         // angle of gap 0's centre
  double outer_radius_ = 0;  // no contact beyond it plus the circle's radius
  std::optional<BandShape> band_shape_;
  double engage_radius_ = 0; // Chrono's test only: no contact for a centre beyond it (0: none)
  // features in traversal order, period by period (the features of period
  // k are [first_[k], first_[k + 1]))
  std::vector<ProfileFeature> features_;
  std::vector<int> first_;

  // the features' end points and tangents, computed once (close())
  struct Ends {
    Vec2 start, end, start_tangent, end_tangent;
  };
  std::vector<Ends> ends_;

  void close(double phase, double outer_radius);
  // the period holding c's angle and its neighbours (fewer when n < 3)
  int candidate_periods(const Vec2& c, std::array<int, 3>& out) const;
};

}  // namespace motive::plugins::tracks
