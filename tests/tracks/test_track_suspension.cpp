// TrackSuspension TranslationalDamperSuspension on a fixed chassis, its road
// wheel held by a post (the wheel centre on a horizontal plane the post
// carries, the post driven up and down): every corpus file (M113, M113_RS,
// Marder) builds; at each held wheel height the post carries what the
// moment balance about the arm's pivot gives by hand (the torsion spring's
// preload + k (angle - free angle), the arm's and the wheel's weights), at
// the arm angle the geometry gives by hand; while the post moves the
// damper's force is c times the damper's extension speed along its line and
// the spring torque adds the rotational damping, both from the rotation
// rate the geometry gives; bad input is refused naming file and key.
// RotationalDamperSuspension (no corpus file) the same, with its rotational
// damper's torque against -c times (or minus the curve of) the arm's rate.
#include <gtest/gtest.h>

#include <cmath>

#include "track_gear_test_util.h"

namespace motive {
namespace {

constexpr const char* kFiles[] = {
    "M113/suspension/M113_TranslationalDamperSuspension_Left.json",
    "M113/suspension/M113_TranslationalDamperSuspension_Right.json",
    "M113_RS/suspension/M113_TranslationalDamperSuspension_Left.json",
    "M113_RS/suspension/M113_TranslationalDamperSuspension_Right.json",
    "Marder/suspension/translationalDamper0.json",
    "Marder/suspension/translationalDamper1.json",
};

// The file's numbers and the arm's rigid turn about +y through the pivot,
// by hand: a point r from the pivot (x, z) goes to (x cos t + z sin t,
// -x sin t + z cos t).
struct Hand {
  Vec3 pivot, com, damper_chassis, damper_arm;  // suspension frame
  double m_arm, m_wheel, k, c_rot, c_damper, preload, free_angle;
  static Hand read(const test::Loaded& l, double m_wheel) {
    const ConfigValue& v = l.value;
    Hand h;
    h.pivot = test::vec3_at(v, "Suspension Arm", "Location Chassis");
    h.com = test::vec3_at(v, "Suspension Arm", "COM");
    if (v.find("Damper")->find("Location Chassis")) {
      h.damper_chassis = test::vec3_at(v, "Damper", "Location Chassis");
      h.damper_arm = test::vec3_at(v, "Damper", "Location Arm");
    }
    h.m_arm = test::number_at(v, "Suspension Arm", "Mass");
    h.m_wheel = m_wheel;
    h.k = test::number_at(v, "Torsional Spring", "Spring Constant");
    h.c_rot = test::number_or(v, "Torsional Spring", "Damping Coefficient", 0);
    h.c_damper = test::number_or(v, "Damper", "Damping Coefficient", 0);
    h.preload = test::number_at(v, "Torsional Spring", "Preload");
    h.free_angle = test::number_at(v, "Torsional Spring", "Free Angle");
    return h;
  }
  Vec3 turned(const Vec3& p, double t) const {
    const Vec3 r = p - pivot;
    return pivot + Vec3(r.x() * std::cos(t) + r.z() * std::sin(t), r.y(), -r.x() * std::sin(t) + r.z() * std::cos(t));
  }
  // the angle that lifts the wheel centre (the frame's origin) by dz, by Newton from 0
  double angle(double dz) const {
    double t = 0;
    for (int i = 0; i < 50; ++i) {
      const double f = turned(Vec3::Zero(), t).z() - dz;
      const double df = -(turned(Vec3::Zero(), t) - pivot).x();  // dz/dt = -x'
      t -= f / df;
    }
    return t;
  }
  // the post's vertical force on the wheel at rest at angle t: the moments
  // about the pivot's y axis of a vertical force F at lever x' are -x' F, so
  //   -x'_w (F - m_w g) + x'_c m_a g + T = 0,  T = preload - k (t - free)
  double post_force(double t) const {
    const double xw = (turned(Vec3::Zero(), t) - pivot).x(), xc = (turned(com, t) - pivot).x();
    const double T = preload - k * (t - free_angle);
    return m_wheel * test::kG + (T + xc * m_arm * test::kG) / xw;
  }
  // the damper's extension speed at angle t turning at rate w: the arm end
  // moves with w y x (a - pivot)
  double damper_speed(double t, double w) const {
    const Vec3 a = turned(damper_arm, t), d = a - damper_chassis;
    return d.normalized().dot(w * Vec3::UnitY().cross(a - pivot));
  }
};

// The suspension on a fixed chassis at the station X_VR, the post under the
// wheel driven through `levels` (ramp 0.5 s, hold 0.5 s each).
struct Rig {
  System sys;
  TrackSuspensionSubsystem* s = nullptr;
  ConstraintId plane{-1};
  BodyId wheel{-1};
  Vec3 station = Vec3(0.4, -0.6, 0.25);
  std::vector<double> levels{0.0, 0.06, 0.12, -0.05, -0.1};
  static constexpr double kRamp = 0.5, kHold = 0.5;

  // level i is reached at level_start(i) (after a ramp of kRamp) and held for kHold
  double level_start(int i) const { return i * (kRamp + kHold); }
  void build(const test::Loaded& l, bool has_shock = true) {
    s = l.as<TrackSuspensionSubsystem>();
    ASSERT_NE(s, nullptr) << l.messages;
    ASSERT_NE(s->road_wheel(), nullptr);
    sys.set_gravity(Vec3(0, 0, -test::kG));
    const BodyId chassis = test::add_fixed_chassis(sys);
    s->set_has_shock(has_shock);
    BuildContext ctx(sys);
    ctx.attach_to = chassis;
    ctx.X_VR.translation() = station;
    const Status st = s->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
    wheel = s->road_wheel()->wheel();
    BodySpec post;
    post.name = "post";
    post.mass = 1;
    post.position_W = station;
    const BodyId p = sys.add_body(post);
    std::vector<std::pair<double, double>> table;
    for (std::size_t i = 0; i < levels.size(); ++i) {
      table.push_back({level_start(static_cast<int>(i)), levels[i]});
      table.push_back({level_start(static_cast<int>(i)) + kHold, levels[i]});
    }
    sys.add_linear_actuator("post_actuator", chassis, p, frame_from_z_axis(station, Vec3::UnitZ()),
                            TimeFunction::table(Table1D(table, "post")));
    plane = sys.add_point_on_plane("post_plane", p, wheel, frame_from_z_axis(station, Vec3::UnitZ()));
    sys.finalize();
  }
  void run_to(double t) {
    while (sys.time() < t - 1e-9) sys.step(1e-3);
  }
};

TEST(TranslationalDamperSuspension, EveryCorpusFileBuildsWithItsRoadWheel) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    for (bool shock : {true, false}) {
      const test::Loaded l = test::load_tree(test::corpus_dir(), file);
      ASSERT_FALSE(l.errors) << l.messages;
      Rig rig;
      rig.build(l, shock);
      if (HasFatalFailure()) return;
      const BuildSummary b = rig.s->built();
      EXPECT_EQ(b.bodies, 2);  // arm, road wheel
      EXPECT_EQ(b.joints, 2);  // arm pivot, wheel revolute
      EXPECT_EQ(b.forces, shock ? 2 : 1);
      // the wheel's centre at the station (Chrono: the suspension frame's origin)
      EXPECT_LT((rig.sys.body(rig.wheel).p_W - rig.station).norm(), 1e-12);
      EXPECT_LT((rig.sys.body(rig.s->carrier()).p_W - rig.station - test::vec3_at(l.value, "Suspension Arm", "COM")).norm(),
                1e-12);
      rig.run_to(0.05);
      EXPECT_LT(rig.sys.position_violation(), 1e-8);
    }
  }
}

TEST(TranslationalDamperSuspension, HeldWheelLoadBalancesTheTorsionSpringAtTheArmAngle) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const test::Loaded l = test::load_tree(test::corpus_dir(), file);
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    const Hand hand = Hand::read(l, rig.sys.body_mass(rig.wheel));
    for (std::size_t i = 0; i < rig.levels.size(); ++i) {
      const double dz = rig.levels[i];
      SCOPED_TRACE("wheel travel " + std::to_string(dz) + " m");
      rig.run_to(rig.level_start(static_cast<int>(i)) + 0.9 * Rig::kHold);
      EXPECT_NEAR(rig.sys.body(rig.wheel).p_W.z() - rig.station.z(), dz, 1e-9);
      const double t = hand.angle(dz);
      const TrackSuspensionSubsystem::Report r = rig.s->report();
      EXPECT_NEAR(r.arm_angle, t, 1e-7);  // these arms trail the pivot: +y lifts the wheel
      EXPECT_NEAR(r.spring_torque, hand.preload - hand.k * (t - hand.free_angle), 1e-3 * std::abs(hand.preload));
      EXPECT_NEAR(r.damper_force, 0, 1e-3);
      const double F = hand.post_force(t);
      EXPECT_NEAR(rig.sys.reaction(rig.plane).force_W.z(), F, 1e-4 * std::abs(F)) << "hand " << F;
    }
  }
}

TEST(TranslationalDamperSuspension, MovingDamperForceIsCTimesItsExtensionSpeed) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  for (const char* file : {kFiles[0], kFiles[4]}) {
    SCOPED_TRACE(file);
    const test::Loaded l = test::load_tree(test::corpus_dir(), file);
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    const Hand hand = Hand::read(l, rig.sys.body_mass(rig.wheel));
    for (int i = 1; i < static_cast<int>(rig.levels.size()); ++i) {
      // mid-ramp: the wheel rises at a constant v = step / ramp time
      const double t_mid = rig.level_start(i) - 0.5 * Rig::kRamp;
      rig.run_to(t_mid);
      const double v = (rig.levels[i] - rig.levels[i - 1]) / Rig::kRamp;
      const double dz = 0.5 * (rig.levels[i] + rig.levels[i - 1]);
      SCOPED_TRACE("wheel travel " + std::to_string(dz) + " m at " + std::to_string(v) + " m/s");
      EXPECT_NEAR(rig.sys.body(rig.wheel).p_W.z() - rig.station.z(), dz, 1e-6);
      const double t = hand.angle(dz);
      const double w = v / -(hand.turned(Vec3::Zero(), t) - hand.pivot).x();  // dz/dt = -x' dt/dt
      const TrackSuspensionSubsystem::Report r = rig.s->report();
      const double expected = -hand.c_damper * hand.damper_speed(t, w);  // Chrono: -c dl/dt, pushing apart
      EXPECT_GT(std::abs(expected), 1.0);
      EXPECT_NEAR(r.damper_force, expected, 0.01 * std::abs(expected));
      const double torque = hand.preload - hand.k * (t - hand.free_angle) - hand.c_rot * w;
      EXPECT_NEAR(r.spring_torque, torque, 0.01 * hand.c_rot * std::abs(w) + 1e-4 * std::abs(hand.preload));
    }
  }
}

TEST(TranslationalDamperSuspension, StationsSharingOneWheelFileBuildIntoOneSystem) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  // a track assembly renames each station; each names its wheel after itself
  System sys;
  const BodyId chassis = test::add_fixed_chassis(sys);
  std::vector<test::Loaded> stations;
  for (int k = 0; k < 3; ++k) {
    stations.push_back(test::load_tree(test::corpus_dir(), kFiles[0]));
    ASSERT_FALSE(stations.back().errors) << stations.back().messages;
    auto* s = stations.back().as<TrackSuspensionSubsystem>();
    s->rename("station " + std::to_string(k));
    BuildContext ctx(sys);
    ctx.attach_to = chassis;
    ctx.X_VR.translation() = Vec3(-0.7 * k, 0, 0);
    const Status st = s->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  // each wheel named apart from the others
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      EXPECT_NE(stations[a].as<TrackSuspensionSubsystem>()->road_wheel()->name(),
                stations[b].as<TrackSuspensionSubsystem>()->road_wheel()->name());
  sys.finalize();
  EXPECT_EQ(sys.num_bodies(), 1 + 1 + 3 * 2);
}

std::string suspension_file(const std::string& mass = "75.26", const std::string& damper_arm = "[0.184, -0.12, -0.106]",
                            const std::string& damper_law = "\"Damping Coefficient\": 1e2") {
  return R"({ "Name": "test suspension", "Type": "TrackSuspension", "Template": "TranslationalDamperSuspension",
  "Suspension Arm": { "Mass": )" + mass + R"(, "COM": [0.144, -0.12, 0.067], "Inertia": [0.37, 0.77, 0.77],
                      "Location Chassis": [0.288, -0.12, 0.134], "Location Wheel": [0, -0.12, 0], "Radius": 0.03 },
  "Torsional Spring": { "Free Angle": 0, "Spring Constant": 2.5e4, "Damping Coefficient": 5e2, "Preload": -1e4 },
  "Damper": { "Location Chassis": [0.184, -0.12, -0.106], "Location Arm": )" + damper_arm + ", " + damper_law + R"( },
  "Road Wheel Input File": "wheel.json" })";
}
const std::pair<std::string, std::string> kWheel{"wheel.json", R"({ "Type": "TrackWheel", "Template": "DoubleTrackWheel",
  "Wheel": { "Radius": 0.305, "Width": 0.181, "Gap": 0.051, "Mass": 35.56, "Inertia": [1.14, 2.16, 1.14] },
  "Contact Material": { "Coefficient of Friction": 0.4, "Coefficient of Restitution": 0.75 } })"};

TEST(TranslationalDamperSuspension, ADamperOfZeroLengthIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_susp.json", suspension_file(), {kWheel});
  EXPECT_EQ(m.rfind("bad_susp.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Damper/Location Arm: coincides with /Damper/Location Chassis"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackSuspension TranslationalDamperSuspension]"), std::string::npos) << m;
}

TEST(TranslationalDamperSuspension, NegativeArmMassIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_susp.json", suspension_file("-75.26", "[-0.3, -0.12, 0.3]"), {kWheel});
  EXPECT_EQ(m.rfind("bad_susp.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Suspension Arm/Mass: expected a number > 0 kg, got -75.26"), std::string::npos) << m;
}

TEST(TranslationalDamperSuspension, ADamperWithoutALawIsRefused) {
  const std::string m =
      test::refusal("bad_susp.json", suspension_file("75.26", "[-0.3, -0.12, 0.3]", "\"Radius\": 1"), {kWheel});
  EXPECT_NE(m.find("/Damper"), std::string::npos) << m;
  EXPECT_NE(m.find("Damping Coefficient"), std::string::npos) << m;
}

TEST(TranslationalDamperSuspension, ARoadWheelOfZeroRadiusIsRefusedInItsOwnFile) {
  auto wheel = kWheel;
  wheel.second = test::replaced(wheel.second, "\"Radius\": 0.305", "\"Radius\": 0");
  const std::string m = test::refusal("susp.json", suspension_file("75.26", "[-0.3, -0.12, 0.3]"), {wheel});
  EXPECT_NE(m.find("wheel.json:"), std::string::npos) << m;
  EXPECT_NE(m.find("/Wheel/Radius: expected a number > 0 m, got 0"), std::string::npos) << m;
}

// RotationalDamperSuspension (no corpus file): the M113's arm and spring
// with a free angle, and a rotational damper on the pivot.
std::string rotational_file(const std::string& damper_law) {
  return R"({ "Name": "rotational test", "Type": "TrackSuspension", "Template": "RotationalDamperSuspension",
  "Suspension Arm": { "Mass": 75.26, "COM": [0.144, -0.12, 0.067], "Inertia": [0.37, 0.77, 0.77],
                      "Location Chassis": [0.288, -0.12, 0.134], "Location Wheel": [0, -0.12, 0], "Radius": 0.03 },
  "Torsional Spring": { "Free Angle": 0.1, "Spring Constant": 2.5e4, "Preload": -1e4 },
  "Damper": { )" + damper_law + R"( },
  "Road Wheel Input File": "wheel.json" })";
}

TEST(RotationalDamperSuspension, HeldLoadBalancesTheSpringAndTheMovingDamperTorqueFollowsItsLaw) {
  // linear c, and a curve [[rad/s, N m]] with different slopes each way
  auto curve = [](double w) { return w < 0 ? 2000 * w : 5000 * w; };
  for (bool linear : {true, false}) {
    SCOPED_TRACE(linear ? "Damping Coefficient 3000" : "Curve Data");
    test::TempFolder folder;
    folder.write("susp.json", rotational_file(linear ? "\"Damping Coefficient\": 3000"
                                                     : "\"Curve Data\": [[-1, -2000], [0, 0], [1, 5000]]"));
    folder.write(kWheel.first, kWheel.second);
    const test::Loaded l = test::load_tree(folder.path(), "susp.json");
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    EXPECT_EQ(rig.s->built().forces, 2);
    const Hand hand = Hand::read(l, rig.sys.body_mass(rig.wheel));
    EXPECT_EQ(hand.free_angle, 0.1);
    for (int i = 0; i < static_cast<int>(rig.levels.size()); ++i) {
      if (i > 0) {
        rig.run_to(rig.level_start(i) - 0.5 * Rig::kRamp);
        const double v = (rig.levels[i] - rig.levels[i - 1]) / Rig::kRamp;
        const double t = hand.angle(0.5 * (rig.levels[i] + rig.levels[i - 1]));
        const double w = v / -(hand.turned(Vec3::Zero(), t) - hand.pivot).x();
        const double expected = linear ? -3000 * w : -curve(w);  // Chrono: T = -c w (or -curve(w)) on the arm
        EXPECT_NEAR(rig.s->report().damper_force, expected, 0.01 * std::abs(expected)) << "w " << w;
        EXPECT_NEAR(rig.s->report().spring_torque, hand.preload - hand.k * (t - 0.1), 1e-2);
      }
      rig.run_to(rig.level_start(i) + 0.9 * Rig::kHold);
      const double t = hand.angle(rig.levels[i]);
      EXPECT_NEAR(rig.s->report().arm_angle, t, 1e-7);
      EXPECT_NEAR(rig.s->report().damper_force, 0, 1e-3);
      const double F = hand.post_force(t);
      EXPECT_NEAR(rig.sys.reaction(rig.plane).force_W.z(), F, 1e-4 * std::abs(F)) << "hand " << F;
    }
  }
}

TEST(RotationalDamperSuspension, WithoutAShockOnlyTheSpringActs) {
  test::TempFolder folder;
  folder.write("susp.json", rotational_file("\"Damping Coefficient\": 3000"));
  folder.write(kWheel.first, kWheel.second);
  const test::Loaded l = test::load_tree(folder.path(), "susp.json");
  ASSERT_FALSE(l.errors) << l.messages;
  Rig rig;
  rig.build(l, false);
  if (HasFatalFailure()) return;
  EXPECT_EQ(rig.s->built().forces, 1);
  rig.run_to(rig.level_start(1) - 0.5 * Rig::kRamp);
  EXPECT_EQ(rig.s->report().damper_force, 0);
}

TEST(RotationalDamperSuspension, ADamperWithoutALawIsRefused) {
  const std::string m = test::refusal("bad_susp.json", rotational_file(""), {kWheel});
  EXPECT_EQ(m.rfind("bad_susp.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Damper: expected \"Damping Coefficient\" or \"Curve Data\""), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackSuspension RotationalDamperSuspension]"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
