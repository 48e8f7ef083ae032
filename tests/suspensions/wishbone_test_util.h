// Helpers for the double wishbone tests: loading a suspension through the
// registry, a test rig that prescribes each wheel centre's height, and an
// independent solution of the wishbone geometry from the hardpoints.
//
// The reference geometry (WishboneGeometry) knows nothing of the plugin: it
// turns the lower ball joint about the lower arm's chassis axis by an angle,
// the upper ball joint about the upper arm's axis by another, and the
// upright about its kingpin (ball joint to ball joint) by a third, and finds
// the three angles (Newton, numerical Jacobian) for which the kingpin keeps
// its length, the tierod keeps its length and the wheel centre is at the
// requested height.  Camber and toe follow from the rotated spin axis.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "motive/registry/plugin_registry.h"
#include "support/plugin_test_util.h"

namespace motive::test {


// A config file written to a fresh temporary folder, or one of the corpus,
// loaded as a tree; `node()` is its single node.
class LoadedConfig {
 public:
  // `name` relative to `root`.
  LoadedConfig(const std::filesystem::path& root, const std::string& name) : data_(DataPath::standard({root}, false)) {
    tree_ = ConfigTree::load(name, data_, diagnostics_);
  }
  bool has_node() const { return !tree_.nodes().empty(); }
  const ConfigNode& node() const { return tree_.nodes().at(0); }
  const ConfigValue& value() const { return node().value(); }
  const Diagnostics& diagnostics() const { return diagnostics_; }
  const DataPath& data() const { return data_; }

 private:
  DataPath data_;
  Diagnostics diagnostics_;
  ConfigTree tree_;
};



inline Vec3 vec3(const ConfigValue& node, const std::string& object, const std::string& key) {
  const ConfigValue* o = node.find(object);
  const ConfigValue* v = o ? o->find(key) : nullptr;
  if (!v || v->elements().size() != 3) throw std::runtime_error("test: no " + object + "/" + key);
  return {v->elements()[0].number, v->elements()[1].number, v->elements()[2].number};
}

// ---- the reference geometry -------------------------------------------------

struct Hardpoints {
  Vec3 uca_front, uca_back, uca_ball, lca_front, lca_back, lca_ball, tierod_inner, tierod_outer, wheel_centre;
  Vec3 spring_chassis, spring_moving;  // spring ends
  bool spring_on_upright = false;      // else on the lower arm

  // From a DoubleWishbone ("Spring"/"Location Arm") or a
  // DoubleWishboneReduced ("Shock"/"Location Upright") node.
  static Hardpoints read(const ConfigValue& n) {
    Hardpoints h;
    h.uca_front = vec3(n, "Upper Control Arm", "Location Chassis Front");
    h.uca_back = vec3(n, "Upper Control Arm", "Location Chassis Back");
    h.uca_ball = vec3(n, "Upper Control Arm", "Location Upright");
    h.lca_front = vec3(n, "Lower Control Arm", "Location Chassis Front");
    h.lca_back = vec3(n, "Lower Control Arm", "Location Chassis Back");
    h.lca_ball = vec3(n, "Lower Control Arm", "Location Upright");
    h.tierod_inner = vec3(n, "Tierod", "Location Chassis");
    h.tierod_outer = vec3(n, "Tierod", "Location Upright");
    h.wheel_centre = vec3(n, "Spindle", "COM");
    if (n.find("Spring")) {
      h.spring_chassis = vec3(n, "Spring", "Location Chassis");
      h.spring_moving = vec3(n, "Spring", "Location Arm");
    } else {
      h.spring_chassis = vec3(n, "Shock", "Location Chassis");
      h.spring_moving = vec3(n, "Shock", "Location Upright");
      h.spring_on_upright = true;
    }
    return h;
  }
};

// p turned by angle about the line through a and b (Rodrigues).
inline Vec3 turn_about(const Vec3& p, const Vec3& a, const Vec3& b, double angle) {
  return a + Eigen::AngleAxisd(angle, (b - a).normalized()) * (p - a);
}

struct GeometryState {
  Vec3 lca_ball, uca_ball, wheel_centre, spin_axis, spring_moving;
  Mat3 R;  // upright rotation from design
  double lca_angle = 0, uca_angle = 0;
};

class WishboneGeometry {
 public:
  // `spin_axis0`: the spindle's spin axis at design (camber and toe applied).
  WishboneGeometry(const Hardpoints& h, const Vec3& spin_axis0) : h_(h), axis0_(spin_axis0) {
    kingpin_ = (h.uca_ball - h.lca_ball).norm();
    tierod_ = (h.tierod_outer - h.tierod_inner).norm();
  }

  GeometryState at(const Vec3& x) const {
    GeometryState s;
    s.lca_angle = x[0], s.uca_angle = x[1];
    s.lca_ball = turn_about(h_.lca_ball, h_.lca_back, h_.lca_front, x[0]);
    s.uca_ball = turn_about(h_.uca_ball, h_.uca_back, h_.uca_front, x[1]);
    const Vec3 k0 = (h_.uca_ball - h_.lca_ball).normalized();
    const Vec3 k = (s.uca_ball - s.lca_ball).normalized();
    s.R = (Eigen::AngleAxisd(x[2], k) * Quat::FromTwoVectors(k0, k)).toRotationMatrix();
    s.wheel_centre = upright_point(s, h_.wheel_centre);
    s.spin_axis = s.R * axis0_;
    s.spring_moving = h_.spring_on_upright ? upright_point(s, h_.spring_moving)
                                           : turn_about(h_.spring_moving, h_.lca_back, h_.lca_front, x[0]);
    return s;
  }
  Vec3 upright_point(const GeometryState& s, const Vec3& p0) const { return s.lca_ball + s.R * (p0 - h_.lca_ball); }

  Vec3 residual(const Vec3& x, double travel) const {
    const GeometryState s = at(x);
    return {(s.uca_ball - s.lca_ball).norm() - kingpin_,
            (upright_point(s, h_.tierod_outer) - h_.tierod_inner).norm() - tierod_,
            s.wheel_centre.z() - (h_.wheel_centre.z() + travel)};
  }

  // The state with the wheel centre `travel` (m) above its design height.
  GeometryState solve(double travel) const {
    Vec3 x = Vec3::Zero();
    for (int it = 0; it < 50; ++it) {
      const Vec3 r = residual(x, travel);
      if (r.norm() < 1e-14) break;
      Mat3 J;
      for (int j = 0; j < 3; ++j) {
        Vec3 dx = Vec3::Zero();
        dx[j] = 1e-7;
        J.col(j) = (residual(x + dx, travel) - residual(x - dx, travel)) / 2e-7;
      }
      x -= J.fullPivLu().solve(r);
    }
    EXPECT_LT(residual(x, travel).norm(), 1e-11) << "reference geometry did not converge at travel " << travel;
    return at(x);
  }

  double spring_length(double travel) const { return (solve(travel).spring_moving - h_.spring_chassis).norm(); }
  // d(spring length)/d(wheel centre height), central differences.
  double motion_ratio(double travel) const {
    const double e = 1e-5;
    return (spring_length(travel + e) - spring_length(travel - e)) / (2 * e);
  }

  const Hardpoints& hardpoints() const { return h_; }

 private:
  Hardpoints h_;
  Vec3 axis0_;
  double kingpin_ = 0, tierod_ = 0;
};

// Camber (positive: top outward) and toe (positive: front inward) of a
// left-side wheel from its spin axis (pointing outward, +y).
inline double camber_left(const Vec3& axis) { return std::asin(-axis.z() / axis.norm()); }
inline double toe_left(const Vec3& axis) { return std::atan2(axis.x(), axis.y()); }

// ---- the rig ----------------------------------------------------------------

// A fixed chassis at the world origin, the suspension's frame on it, and per
// side a slider driven along world z by `travel(t)` carrying a plane that
// the wheel centre must stay in.  No gravity.
struct Rig {
  System system;
  SubsystemPtr subsystem;
  BodyId chassis;
  BodyId slider[2];
  ConstraintId plane[2];

  SuspensionSubsystem& suspension() const { return static_cast<SuspensionSubsystem&>(*subsystem); }
  const BodyKinematics& spindle(Side s) const { return system.body(suspension().spindle(s)); }

  // Builds and finalizes; failures are test failures.
  void build(const LoadedConfig& config, const TimeFunction& travel) {
    Diagnostics d;
    subsystem = registry().instantiate(config.node(), {}, config.data(), d);
    ASSERT_TRUE(subsystem) << d.to_string();
    ASSERT_EQ(d.num_errors(), 0) << d.to_string();
    ASSERT_STREQ(subsystem->category(), "Suspension");
    system.set_gravity(Vec3::Zero());
    BodySpec c;
    c.name = "chassis";
    c.mass = 2000;
    c.inertia_B = Vec3(1000, 3000, 3500).asDiagonal();
    c.fixed = true;
    chassis = system.add_body(c);
    BuildContext ctx{system};
    ctx.attach_to = chassis;
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
    for (Side s : {Side::Left, Side::Right}) {
      const int i = static_cast<int>(s);
      const Vec3 p = spindle(s).p_W;
      BodySpec b;
      b.name = std::string("slider") + (i ? "_R" : "_L");
      b.position_W = p;
      slider[i] = system.add_body(b);
      Frame f;
      f.origin_W = p;
      system.add_linear_actuator(b.name + "_drive", kGround, slider[i], f, travel);
      plane[i] = system.add_point_on_plane(b.name + "_plane", slider[i], suspension().spindle(s), f);
    }
    system.finalize();
  }
};

// ---- shared checks ----------------------------------------------------------

// Tension (N) of the file's spring at length l, computed here from the keys
// (linear or curve, free length), for the equilibrium check.
inline double spring_tension(const ConfigValue& spring, double l) {
  const double x = l - spring.find("Free Length")->number;
  if (const ConfigValue* k = spring.find("Spring Coefficient")) return k->number * x;
  const ConfigValue& c = *spring.find("Spring Curve Data");
  for (std::size_t i = 1; i < c.elements().size(); ++i) {
    const double x0 = c.elements()[i - 1].elements()[0].number, x1 = c.elements()[i].elements()[0].number;
    if (x <= x1 || i + 1 == c.elements().size()) {
      const double y0 = c.elements()[i - 1].elements()[1].number, y1 = c.elements()[i].elements()[1].number;
      return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
  }
  return 0;
}

// Wheel-centre heights the rig visits, each reached by a 0.1 s ramp and held
// for 0.15 s; a check runs 0.12 s into each hold, once the integrator's
// transient from the ramp's kinks has died out (rho_inf^48 ~ 2e-5).
inline const std::vector<double>& travel_levels() {
  static const std::vector<double> levels = {0.0, 0.06, 0.03, -0.03, -0.07};
  return levels;
}
inline TimeFunction staircase() {
  std::vector<std::pair<double, double>> pts = {{0, 0}};
  double t = 0.15;
  pts.push_back({t, 0});
  for (std::size_t i = 1; i < travel_levels().size(); ++i) {
    pts.push_back({t += 0.1, travel_levels()[i]});
    pts.push_back({t += 0.15, travel_levels()[i]});
  }
  return TimeFunction::table(Table1D(pts));
}
constexpr double kRigStep = 2.5e-3;
// Runs the rig through the staircase, calling check(level) at each hold's end.
inline void run_staircase(Rig& rig, const std::function<void(double)>& check) {
  int steps = 0;
  for (std::size_t i = 0; i < travel_levels().size(); ++i) {
    const int end = static_cast<int>(std::lround((0.12 + 0.25 * i) / kRigStep));
    for (; steps < end; ++steps) rig.system.step(kRigStep);
    check(travel_levels()[i]);
  }
}

// A point of `body` given in world coordinates at assembly, followed.
struct BodyPoint {
  BodyId body;
  Vec3 s_B;
  BodyPoint(const System& sys, BodyId b, const Vec3& p_W)
      : body(b), s_B(sys.body(b).R_WB.transpose() * (p_W - sys.body(b).p_W)) {}
  Vec3 now(const System& sys) const { return sys.body(body).point_W(s_B); }
};

// Distance of p from the line through a and b, and its coordinate along it.
inline double distance_to_line(const Vec3& p, const Vec3& a, const Vec3& b) {
  return (p - a).cross((b - a).normalized()).norm();
}
inline double along_line(const Vec3& p, const Vec3& a, const Vec3& b) { return (p - a).dot((b - a).normalized()); }

// Drives the left wheel through the staircase and checks the plugin's
// kinematics against the reference geometry, the arcs of the ball joints,
// camber and toe and their trend, and the static balance of the wheel load
// against the spring.  `spin_axis0`: the design spin axis from camber and toe.
inline void check_wheel_travel(const LoadedConfig& config, const ConfigValue& spring_node, const Vec3& spin_axis0) {
  Rig rig;
  rig.build(config, staircase());
  if (::testing::Test::HasFatalFailure()) return;
  const Hardpoints h = Hardpoints::read(config.value());
  const WishboneGeometry geometry(h, spin_axis0);
  const std::string name = config.value().find("Name")->string();
  const System& sys = rig.system;
  const auto upright = sys.find_body(name + "_upright_L");
  ASSERT_TRUE(upright);
  const BodyPoint lbj(sys, *upright, h.lca_ball), ubj(sys, *upright, h.uca_ball), tie(sys, *upright, h.tierod_outer);
  const double r_lbj = distance_to_line(h.lca_ball, h.lca_back, h.lca_front);
  const double a_lbj = along_line(h.lca_ball, h.lca_back, h.lca_front);
  const double r_ubj = distance_to_line(h.uca_ball, h.uca_back, h.uca_front);
  const double a_ubj = along_line(h.uca_ball, h.uca_back, h.uca_front);
  const double tierod = (h.tierod_outer - h.tierod_inner).norm();
  const double spindle_to_lbj = (h.wheel_centre - h.lca_ball).norm();

  std::vector<double> camber_sim, camber_ref;
  run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics& s = rig.spindle(Side::Left);
    const double travel = s.p_W.z() - h.wheel_centre.z();
    EXPECT_NEAR(travel, level, 1e-9);
    const GeometryState ref = geometry.solve(travel);
    // the wheel centre on the path the arms allow
    EXPECT_LT((s.p_W - ref.wheel_centre).norm(), 1e-6) << s.p_W.transpose() << " vs " << ref.wheel_centre.transpose();
    // ball joints on their arcs about the arms' chassis axes
    const Vec3 l = lbj.now(sys), u = ubj.now(sys);
    EXPECT_NEAR(distance_to_line(l, h.lca_back, h.lca_front), r_lbj, 1e-7);
    EXPECT_NEAR(along_line(l, h.lca_back, h.lca_front), a_lbj, 1e-7);
    EXPECT_NEAR(distance_to_line(u, h.uca_back, h.uca_front), r_ubj, 1e-7);
    EXPECT_NEAR(along_line(u, h.uca_back, h.uca_front), a_ubj, 1e-7);
    EXPECT_NEAR((tie.now(sys) - h.tierod_inner).norm(), tierod, 1e-7);
    EXPECT_NEAR((s.p_W - l).norm(), spindle_to_lbj, 1e-9);
    EXPECT_LT((l - ref.lca_ball).norm(), 1e-6);
    EXPECT_LT((u - ref.uca_ball).norm(), 1e-6);
    // camber and toe as the geometry gives them
    const Vec3 axis = s.R_WB.col(1);
    EXPECT_NEAR(camber_left(axis), camber_left(ref.spin_axis), 1e-6);
    EXPECT_NEAR(toe_left(axis), toe_left(ref.spin_axis), 1e-6);
    camber_sim.push_back(camber_left(axis));
    camber_ref.push_back(camber_left(ref.spin_axis));
    // static balance: the wheel load times the wheel's travel does the
    // spring's work, F_z = T dl/dz (no gravity, the shock is at rest)
    const double l_spring = geometry.spring_length(travel);
    // the balance below leaves the bump and rebound stops out
    if (const ConfigValue* lo = spring_node.find("Minimum Length")) {
      ASSERT_GT(l_spring, lo->number);
    }
    if (const ConfigValue* hi = spring_node.find("Maximum Length")) {
      ASSERT_LT(l_spring, hi->number);
    }
    const double expected = spring_tension(spring_node, l_spring) * geometry.motion_ratio(travel);
    const double load = rig.system.reaction(rig.plane[0]).force_W.z();
    EXPECT_NEAR(load, expected, 1e-3 * std::abs(expected) + 1.0)
        << "spring length " << l_spring << " m, motion ratio " << geometry.motion_ratio(travel);
  });
  // trend: camber from full bump (level 0.06) to full rebound (-0.07) changes
  // with the sign the geometry gives, and visibly
  ASSERT_EQ(camber_sim.size(), travel_levels().size());
  const double d_sim = camber_sim[1] - camber_sim[4], d_ref = camber_ref[1] - camber_ref[4];
  EXPECT_GT(std::abs(d_ref), 1e-3);
  EXPECT_EQ(d_sim > 0, d_ref > 0);
}

// Both wheels through the staircase: every right-side body stays the mirror
// image of its left twin.
inline void check_mirror_symmetry(const LoadedConfig& config) {
  Rig rig;
  rig.build(config, staircase());
  if (::testing::Test::HasFatalFailure()) return;
  const System& sys = rig.system;
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  struct Pair {
    BodyId l, r;
    Mat3 C;  // R_WR = M R_WL C for all time
  };
  std::vector<Pair> pairs;
  for (int i = 1; i < sys.num_bodies(); ++i) {
    const std::string& n = sys.body_name(BodyId{i});
    if (n.size() < 2 || n.substr(n.size() - 2) != "_L") continue;
    const auto r = sys.find_body(n.substr(0, n.size() - 2) + "_R");
    ASSERT_TRUE(r) << n;
    const BodyKinematics &bl = sys.body(BodyId{i}), &br = sys.body(*r);
    EXPECT_LT((br.p_W - M * bl.p_W).norm(), 1e-12) << n;
    EXPECT_NEAR(sys.body_mass(BodyId{i}), sys.body_mass(*r), 0) << n;
    pairs.push_back({BodyId{i}, *r, bl.R_WB.transpose() * M * br.R_WB});
  }
  EXPECT_GE(pairs.size(), 3u);  // spindle, upright, slider at least
  run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    for (const Pair& p : pairs) {
      const BodyKinematics &bl = sys.body(p.l), &br = sys.body(p.r);
      EXPECT_LT((br.p_W - M * bl.p_W).norm(), 1e-8) << sys.body_name(p.l);
      EXPECT_LT((br.R_WB - M * bl.R_WB * p.C).norm(), 1e-8) << sys.body_name(p.l);
    }
    // the wheel loads are equal
    EXPECT_NEAR(sys.reaction(rig.plane[0]).force_W.z(), sys.reaction(rig.plane[1]).force_W.z(),
                1e-6 * std::abs(sys.reaction(rig.plane[0]).force_W.z()) + 1e-6);
  });
}

}  // namespace motive::test
