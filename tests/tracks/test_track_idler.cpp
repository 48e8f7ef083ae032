// Idler TranslationalIdler and DistanceIdler on a fixed chassis: every
// corpus file (M113, M113_RS, Marder) builds with its idler wheel; the
// tensioner's force at assembly is Preload + k (Free Length - l) by hand
// (the preload alone when the spring sits at its free length), and a wheel
// held against it carries that force; released, the carrier slides along
// the pitched slide (cos p, 0, -sin p) to where the spring balances the
// slide's share of its weight; the distance idler's actuator goes from its
// length at assembly to the file's "Extension distance" in the file's
// "Extension time", the carrier turning about its pin to the angle the
// geometry gives, and holds the carrier's and wheel's weight moment about
// the pin; bad input is refused naming file and key.
#include <gtest/gtest.h>

#include <cmath>

#include "track_gear_test_util.h"

namespace motive {
namespace {

constexpr const char* kTranslationalFiles[] = {
    "M113/idler/M113_DoubleIdler_Left.json",
    "M113/idler/M113_DoubleIdler_Right.json",
    "M113_RS/idler/M113_DoubleIdler_Translational_Left.json",
    "M113_RS/idler/M113_DoubleIdler_Translational_Right.json",
    "Marder/idler/idler0.json",
    "Marder/idler/idler1.json",
};
constexpr const char* kDistanceFiles[] = {
    "M113_RS/idler/M113_DoubleIdler_Distance_Left.json",
    "M113_RS/idler/M113_DoubleIdler_Distance_Right.json",
};

struct Rig {
  System sys;
  IdlerSubsystem* idler = nullptr;
  BodyId chassis{-1}, arm{-1};
  Vec3 location = Vec3(-2.0, 0.7, 0.1);  // the idler's frame in the chassis (= world) frame

  void build(const test::Loaded& l, bool gravity = true) {
    idler = l.as<IdlerSubsystem>();
    ASSERT_NE(idler, nullptr) << l.messages;
    ASSERT_NE(idler->idler_wheel(), nullptr);
    sys.set_gravity(gravity ? Vec3(0, 0, -test::kG) : Vec3::Zero());
    chassis = test::add_fixed_chassis(sys);
    // a fixed stand-in for the last road-wheel arm a distance idler pushes on
    BodySpec a;
    a.name = "last_arm";
    a.fixed = true;
    a.position_W = location + Vec3(-0.3, 0, 0);
    arm = sys.add_body(a);
    BuildContext ctx(sys);
    ctx.attach_to = chassis;
    ctx.reaction_body = arm;
    ctx.X_VR.translation() = location;
    const Status st = idler->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  void run_to(double t, double h = 1e-3) {
    while (sys.time() < t - 1e-9) sys.step(h);
  }
  double total_mass() const { return sys.body_mass(idler->carrier()) + sys.body_mass(idler->wheel()); }
};

TEST(TranslationalIdler, EveryCorpusFileBuildsWithItsWheel) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  for (const char* file : kTranslationalFiles) {
    SCOPED_TRACE(file);
    const test::Loaded l = test::load_tree(test::corpus_dir(), file);
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    const BuildSummary b = rig.idler->built();
    EXPECT_EQ(b.bodies, 2);  // carrier, wheel
    EXPECT_EQ(b.joints, 2);  // prismatic, wheel revolute
    EXPECT_EQ(b.forces, 1);  // tensioner
    EXPECT_LT((rig.sys.body(rig.idler->wheel()).p_W - rig.location).norm(), 1e-12);
    EXPECT_GT(rig.idler->idler_wheel()->radius(), 0.2);
    rig.sys.finalize();
    // at assembly: F = Preload - k (l - l0), l = |chassis end - carrier end|
    const ConfigValue& v = l.value;
    const double len = (test::vec3_at(v, "Tensioner", "Location Chassis") - test::vec3_at(v, "Tensioner", "Location Carrier")).norm();
    const double F = test::number_at(v, "Tensioner", "Preload") -
                     test::number_at(v, "Tensioner", "Spring Coefficient") * (len - test::number_at(v, "Tensioner", "Free Length"));
    EXPECT_NEAR(rig.idler->tension(), F, 1e-9 * std::abs(F));
  }
}

TEST(DistanceIdler, EveryCorpusFileBuildsWithItsWheel) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  for (const char* file : kDistanceFiles) {
    SCOPED_TRACE(file);
    const test::Loaded l = test::load_tree(test::corpus_dir(), file);
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    const BuildSummary b = rig.idler->built();
    EXPECT_EQ(b.bodies, 2);  // carrier, wheel
    EXPECT_EQ(b.joints, 3);  // carrier pin, tensioner actuator, wheel revolute
    EXPECT_EQ(b.forces, 0);
    rig.sys.finalize();
    rig.run_to(0.05);
    EXPECT_LT(rig.sys.position_violation(), 1e-8);
  }
}

// An M113 idler file with the slide pitched and the tensioner along it.
std::string idler_file(double pitch, double free_length, double chassis_end_x = 0.5,
                       const std::string& carrier_end = "[0, -0.2, 0]") {
  const double c = std::cos(pitch), s = std::sin(pitch);
  char chassis_end[96];
  std::snprintf(chassis_end, sizeof chassis_end, "[%.17g, -0.2, %.17g]", chassis_end_x * c, -chassis_end_x * s);
  return R"({ "Name": "test idler", "Type": "Idler", "Template": "TranslationalIdler",
  "Carrier": { "Mass": 10.0, "COM": [0, -0.1, 0], "Inertia": [0.04, 0.04, 0.04], "Location Wheel": [0, 0, 0],
               "Location Chassis": [0, -0.2, 0], "Visualization Radius": 0.02, "Pitch Angle": )" +
         std::to_string(pitch) + R"( },
  "Tensioner": { "Location Carrier": )" + carrier_end + R"(, "Location Chassis": )" + chassis_end +
         R"(, "Preload": 2e4, "Free Length": )" + std::to_string(free_length) +
         R"(, "Spring Coefficient": 1e6, "Damping Coefficient": 1.4e4 },
  "Idler Wheel Input File": "wheel.json" })";
}
const std::pair<std::string, std::string> kWheel{"wheel.json", R"({ "Type": "TrackWheel", "Template": "DoubleTrackWheel",
  "Wheel": { "Radius": 0.255, "Width": 0.181, "Gap": 0.051, "Mass": 25.76, "Inertia": [0.618, 1.12, 0.618] },
  "Contact Material": { "Coefficient of Friction": 0.4, "Coefficient of Restitution": 0.75 } })"};

test::Loaded load_inline(test::TempFolder& folder, const std::string& text) {
  folder.write("idler.json", text);
  folder.write(kWheel.first, kWheel.second);
  return test::load_tree(folder.path(), "idler.json");
}

TEST(TranslationalIdler, AWheelHeldAgainstTheTensionerAtItsFreeLengthCarriesThePreload) {
  for (double free_length : {0.5, 0.75}) {
    SCOPED_TRACE("free length " + std::to_string(free_length) + " m (the spring is 0.5 m long)");
    test::TempFolder folder;
    const test::Loaded l = load_inline(folder, idler_file(0, free_length));
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    // the track's pull stands in as a plane normal to the slide through the wheel centre
    const ConstraintId hold = rig.sys.add_point_on_plane("hold", rig.chassis, rig.idler->wheel(),
                                                         frame_from_z_axis(rig.location, Vec3::UnitX()));
    rig.sys.finalize();
    rig.run_to(0.5);
    const double expected = 2e4 + 1e6 * (free_length - 0.5);  // Preload - k (l - l0)
    EXPECT_NEAR(rig.idler->tension(), expected, 1e-6 * expected);
    // the plane pushes the wheel back towards the chassis end (+x) with it: within 2 %
    EXPECT_NEAR(rig.sys.reaction(hold).force_W.x(), expected, 0.02 * expected);
    EXPECT_NEAR(rig.sys.reaction(hold).force_W.x(), expected, 1e-6 * expected);
  }
}

TEST(TranslationalIdler, ReleasedCarrierSlidesAlongThePitchedSlideToTheSpringsBalance) {
  for (double pitch : {0.0, 0.3, -0.2}) {
    SCOPED_TRACE("pitch " + std::to_string(pitch) + " rad");
    test::TempFolder folder;
    const test::Loaded l = load_inline(folder, idler_file(pitch, 0.75));
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    rig.sys.finalize();
    const Vec3 p0 = rig.sys.body(rig.idler->carrier()).p_W;
    rig.run_to(1.0);
    // s points from the carrier end to the chassis end, along the slide; the
    // spring pushes the carrier along -s, gravity along +s with m g sin p:
    //   Preload - k (l - l0) = m g sin p
    const Vec3 s(std::cos(pitch), 0, -std::sin(pitch));
    const double l_eq = 0.75 + (2e4 - rig.total_mass() * test::kG * std::sin(pitch)) / 1e6;
    const Vec3 p_expected = p0 - (l_eq - 0.5) * s;
    EXPECT_LT((rig.sys.body(rig.idler->carrier()).p_W - p_expected).norm(), 1e-6)
        << rig.sys.body(rig.idler->carrier()).p_W.transpose() << " vs " << p_expected.transpose();
    EXPECT_NEAR(rig.idler->tension(), rig.total_mass() * test::kG * std::sin(pitch), 1.0);
    // the wheel went with it
    EXPECT_LT((rig.sys.body(rig.idler->wheel()).p_W - (rig.location - (l_eq - 0.5) * s)).norm(), 1e-6);
  }
}

TEST(DistanceIdler, ExtendsToTheFilesDistanceInTheFilesTime) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  for (const char* file : kDistanceFiles) {
    SCOPED_TRACE(file);
    const test::Loaded l = test::load_tree(test::corpus_dir(), file);
    ASSERT_FALSE(l.errors) << l.messages;
    Rig rig;
    rig.build(l);
    if (HasFatalFailure()) return;
    rig.sys.finalize();
    const ConfigValue& v = l.value;
    const Vec3 pin = rig.location + test::vec3_at(v, "Carrier", "Location Chassis");
    const Vec3 arm_end = rig.location + test::vec3_at(v, "Tensioner", "Location Arm");
    const Vec3 c0 = rig.location + test::vec3_at(v, "Tensioner", "Location Carrier");
    const double T = test::number_at(v, "Tensioner", "Extension time");
    const double d1 = test::number_at(v, "Tensioner", "Extension distance");
    const double d0 = (c0 - arm_end).norm();
    const BodyKinematics start = rig.sys.body(rig.idler->carrier());
    const Vec3 c0_B = start.R_WB.transpose() * (c0 - start.p_W);
    auto distance_now = [&] { return (rig.sys.body(rig.idler->carrier()).point_W(c0_B) - arm_end).norm(); };
    EXPECT_NEAR(distance_now(), d0, 1e-12);
    rig.run_to(0.5 * T);
    EXPECT_NEAR(distance_now(), 0.5 * (d0 + d1), 1e-6);
    rig.run_to(T);
    EXPECT_NEAR(distance_now(), d1, 1e-6);
    rig.run_to(T + 0.5);
    EXPECT_NEAR(distance_now(), d1, 1e-6);
    // the carrier turned about its pin (y) by the angle that puts its end at
    // d1 from the arm's end: Newton from 0 on |pin + R_y(a)(c0 - pin) - arm_end| = d1
    auto end_at = [&](double a) {
      const Vec3 r = c0 - pin;
      return Vec3(pin + Vec3(r.x() * std::cos(a) + r.z() * std::sin(a), r.y(), -r.x() * std::sin(a) + r.z() * std::cos(a)));
    };
    double a = 0;
    for (int i = 0; i < 60; ++i) {
      const double e = 1e-7, f = (end_at(a) - arm_end).norm() - d1;
      a -= f * 2 * e / ((end_at(a + e) - arm_end).norm() - (end_at(a - e) - arm_end).norm());
    }
    const Mat3 R_rel = start.R_WB.transpose() * rig.sys.body(rig.idler->carrier()).R_WB;
    EXPECT_NEAR(std::atan2(R_rel(0, 2), R_rel(0, 0)), a, 1e-6);
    // at rest the actuator's force f (pushing apart along n) holds the
    // weights' moment about the pin: (r_c x f n)_y + sum (r_i x m_i g)_y = 0
    const BodyKinematics& C = rig.sys.body(rig.idler->carrier());
    const BodyKinematics& Wh = rig.sys.body(rig.idler->wheel());
    const Vec3 n = (C.point_W(c0_B) - arm_end).normalized();
    const Vec3 g(0, 0, -test::kG);
    const double weight_moment = (C.p_W - pin).cross(rig.sys.body_mass(rig.idler->carrier()) * g).y() +
                                 (Wh.p_W - pin).cross(rig.sys.body_mass(rig.idler->wheel()) * g).y();
    const double f = -weight_moment / (C.point_W(c0_B) - pin).cross(n).y();
    EXPECT_NEAR(rig.idler->tension(), f, 1e-3 * std::abs(f) + 1e-6);
  }
}

std::string distance_file(const std::string& distance) {
  return R"({ "Name": "test idler", "Type": "Idler", "Template": "DistanceIdler",
  "Carrier": { "Mass": 10.0, "COM": [0, -0.1, 0], "Inertia": [0.04, 0.04, 0.04], "Location Wheel": [0, 0, 0],
               "Location Chassis": [0, -0.1, 0.1275], "Visualization Radius": 0.02, "Pitch Angle": 0 },
  "Tensioner": { "Location Carrier": [-0.09, -0.1, -0.09], "Location Arm": [-0.22, -0.1, 0.1],
                 "Extension time": 0.3, "Extension distance": )" + distance + R"( },
  "Idler Wheel Input File": "wheel.json" })";
}

TEST(DistanceIdler, AnActuatorThatWouldShortenIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_idler.json", distance_file("0.2"), {kWheel});
  EXPECT_EQ(m.rfind("bad_idler.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Tensioner/Extension distance: expected more than the actuator's length at assembly"),
            std::string::npos) << m;
  EXPECT_NE(m.find("[Idler DistanceIdler]"), std::string::npos) << m;
  const std::string z = test::refusal("bad_idler.json", distance_file("0"), {kWheel});
  EXPECT_NE(z.find("/Tensioner/Extension distance: expected a number > 0"), std::string::npos) << z;
}

TEST(TranslationalIdler, ATensionerOfZeroLengthIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_idler.json", idler_file(0, 0.75, 0.0), {kWheel});
  EXPECT_EQ(m.rfind("bad_idler.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Tensioner/Location Carrier: coincides with /Tensioner/Location Chassis"), std::string::npos) << m;
  EXPECT_NE(m.find("[Idler TranslationalIdler]"), std::string::npos) << m;
}

TEST(TranslationalIdler, NegativeCarrierMassAndZeroFreeLengthAreRefused) {
  std::string text = test::replaced(idler_file(0, 0.75), "\"Mass\": 10.0", "\"Mass\": -10");
  std::string m = test::refusal("bad_idler.json", text, {kWheel});
  EXPECT_NE(m.find("/Carrier/Mass: expected a number > 0 kg, got -10"), std::string::npos) << m;
  m = test::refusal("bad_idler.json", idler_file(0, 0), {kWheel});
  EXPECT_NE(m.find("/Tensioner/Free Length: expected a number > 0 m"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
