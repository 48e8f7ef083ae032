// Suspension MacPhersonStrut: Chrono's generic file builds, assembles and
// steps; wheel travel follows the strut and arm geometry (an independent
// pose solution from the hardpoints), camber and toe included; in a planar
// layout the camber change has a closed form from the strut and lower arm
// geometry; the wheel load balances the spring through the motion ratio;
// the right side mirrors the left; bad hardpoints are config errors naming
// file and key.
#include <gtest/gtest.h>

#include <cmath>

#include "independent_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

// The hardpoints a MacPherson strut's geometry needs (left side, R).
struct StrutPoints {
  Vec3 arm_front, arm_back, ball, top, strut_bottom, tierod_inner, tierod_outer, wheel_centre;
  static StrutPoints read(const ConfigValue& n) {
    using test::vec3;
    return {vec3(n, "Control Arm", "Location Chassis Front"), vec3(n, "Control Arm", "Location Chassis Back"),
            vec3(n, "Control Arm", "Location Upright"),       vec3(n, "Spring", "Location Chassis"),
            vec3(n, "Spring", "Location Upright"),            vec3(n, "Tierod", "Location Chassis"),
            vec3(n, "Tierod", "Location Upright"),            vec3(n, "Spindle", "COM")};
  }
};

// The upright's pose at a wheel travel, from the mechanism alone: the ball
// joint on its circle about the arm's pivot axis, the strut (fixed in the
// upright) passing through the top mount, the tierod keeping its length,
// the wheel centre at the requested height.
struct StrutGeometry {
  StrutPoints h;
  test::Displacement solve(double travel) const {
    const Vec3 d0 = (h.top - h.strut_bottom).normalized();
    const Vec3 b1 = d0.unitOrthogonal(), b2 = d0.cross(b1);
    const double tierod = (h.tierod_outer - h.tierod_inner).norm();
    return test::solve_pose(
        h.ball,
        [&](const test::Displacement& d) {
          Eigen::Matrix<double, 6, 1> r;
          r.head<2>() = test::on_arc(d.point(h.ball), h.ball, h.arm_back, h.arm_front);
          const Vec3 e = d.R().transpose() * (h.top - d.point(h.strut_bottom));  // upright axes
          r[2] = e.dot(b1), r[3] = e.dot(b2);
          r[4] = (d.point(h.tierod_outer) - h.tierod_inner).norm() - tierod;
          r[5] = d.point(h.wheel_centre).z() - h.wheel_centre.z() - travel;
          return r;
        },
        "strut at travel " + std::to_string(travel));
  }
  double spring_length(double travel) const { return (h.top - solve(travel).point(h.strut_bottom)).norm(); }
  double motion_ratio(double travel) const {
    const double e = 1e-5;
    return (spring_length(travel + e) - spring_length(travel - e)) / (2 * e);
  }
};

// Drives the left wheel through the staircase and checks the plugin against
// the reference pose: wheel centre, ball joint, strut line, tierod, camber,
// toe, and the wheel load against the spring (no gravity, shock at rest).
void check_wheel_travel(const LoadedConfig& config, const Vec3& spin_axis0) {
  test::Rig rig;
  rig.build(config, test::staircase());
  if (::testing::Test::HasFatalFailure()) return;
  const StrutGeometry geometry{StrutPoints::read(config.value())};
  const StrutPoints& h = geometry.h;
  const System& sys = rig.system;
  const BodyId upright = rig.suspension().upright(Side::Left);
  const test::BodyPoint ball(sys, upright, h.ball), bottom(sys, upright, h.strut_bottom),
      tie(sys, upright, h.tierod_outer);
  const ConfigValue& spring = *config.value().find("Spring");
  std::vector<double> camber;
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics& s = rig.spindle(Side::Left);
    const double travel = s.p_W.z() - h.wheel_centre.z();
    EXPECT_NEAR(travel, level, 1e-9);
    const test::Displacement ref = geometry.solve(travel);
    EXPECT_LT((s.p_W - ref.point(h.wheel_centre)).norm(), 1e-6) << s.p_W.transpose();
    EXPECT_LT((ball.now(sys) - ref.point(h.ball)).norm(), 1e-6);
    EXPECT_LT((bottom.now(sys) - ref.point(h.strut_bottom)).norm(), 1e-6);
    // the joints as the mechanism has them
    EXPECT_NEAR(test::distance_to_line(ball.now(sys), h.arm_back, h.arm_front),
                test::distance_to_line(h.ball, h.arm_back, h.arm_front), 1e-7);
    const Vec3 axis_W = sys.body(upright).R_WB * (h.top - h.strut_bottom).normalized();
    EXPECT_LT(test::distance_to_line(h.top, bottom.now(sys), bottom.now(sys) + axis_W), 1e-7);
    EXPECT_NEAR((tie.now(sys) - h.tierod_inner).norm(), (h.tierod_outer - h.tierod_inner).norm(), 1e-7);
    const Vec3 axis = s.R_WB.col(1), axis_ref = ref.vector(spin_axis0);
    EXPECT_NEAR(test::camber_left(axis), test::camber_left(axis_ref), 1e-6);
    EXPECT_NEAR(test::toe_left(axis), test::toe_left(axis_ref), 1e-6);
    camber.push_back(test::camber_left(axis));
    // virtual work: F_z dz = T dl
    const double expected = test::spring_tension(spring, geometry.spring_length(travel)) * geometry.motion_ratio(travel);
    const double load = sys.reaction(rig.plane[0]).force_W.z();
    EXPECT_NEAR(load, expected, 1e-3 * std::abs(expected) + 1.0);
  });
  // the camber changes visibly over the travel
  ASSERT_EQ(camber.size(), test::travel_levels().size());
  EXPECT_GT(std::abs(camber[1] - camber[4]), 1e-3);
}

class MacPhersonStrutCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

// Every MacPhersonStrut file of the corpus.
TEST_F(MacPhersonStrutCorpus, EveryFileBuildsAssemblesAndSteps) {
  int built = 0;
  for (const char* file : {"generic/suspension/MacPhersonStrut.json"}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    const BuildSummary b = test::check_builds_and_steps(config);
    if (HasFatalFailure()) return;
    EXPECT_EQ(b.bodies, 8);   // spindle, upright, strut, control arm, per side
    EXPECT_EQ(b.shafts, 2);   // axles
    EXPECT_EQ(b.joints, 14);  // revolute, axle coupling, cylindrical, universal, arm pivot, ball joint, tierod
    EXPECT_EQ(b.forces, 4);   // spring, shock
    ++built;
  }
  EXPECT_EQ(built, 1);
}

TEST_F(MacPhersonStrutCorpus, WheelTravelFollowsTheStrutGeometry) {
  const LoadedConfig config(test::corpus_dir(), "generic/suspension/MacPhersonStrut.json");
  check_wheel_travel(config, Vec3::UnitY());
}

TEST_F(MacPhersonStrutCorpus, RightSideMirrorsLeft) {
  const LoadedConfig config(test::corpus_dir(), "generic/suspension/MacPhersonStrut.json");
  test::check_left_right_agree(config);
}

// A planar layout: the ball joint, the strut and the wheel centre in the
// plane x = 0, the arm's pivot axis along x, and the tierod parallel to the
// arm (its inner end on the arm's axis, its outer end straight behind the
// ball joint), so the upright turns about x alone and the toe stays zero.
const std::string kPlanar = R"json({
  "Name": "MS",
  "Type": "Suspension",
  "Template": "MacPhersonStrut",
  "Camber Angle (deg)": 0,
  "Toe Angle (deg)": 0,
  "Spindle": { "Mass": 14.7, "COM": [0, 1.10, -0.03], "Inertia": [0.04, 0.07, 0.04], "Radius": 0.15, "Width": 0.06 },
  "Upright": { "Mass": 20.0, "COM": [0, 0.91, -0.03], "Inertia": [0.0138, 0.0146, 0.00283], "Radius": 0.025 },
  "Control Arm": { "Mass": 5.091, "COM": [-0.03, 0.70, -0.16], "Inertia": [0.0269, 0.06058, 0.03377],
                   "Radius": 0.02,
                   "Location Chassis Front": [0.22, 0.52, -0.15],
                   "Location Chassis Back": [-0.30, 0.52, -0.15],
                   "Location Upright": [0, 0.94, -0.17] },
  "Strut": { "Mass": 5.0, "Inertia": [0.01, 0.01, 0.005], "Radius": 0.02 },
  "Tierod": { "Location Chassis": [-0.15, 0.52, -0.15], "Location Upright": TIEROD_OUTER },
  "Spring": { "Location Chassis": [0, 0.80, 0.58], "Location Upright": SPRING_UPRIGHT,
              "Spring Coefficient": 50000.0, "Free Length": 0.40 },
  "Shock": { "Location Chassis": [0, 0.80, 0.58], "Location Upright": [0, 0.86, 0.25],
             "Damping Coefficient": 3000.0 },
  "Axle": { "Inertia": 0.4 }
})json";

std::string planar(const std::string& tierod_outer = "[-0.15, 0.94, -0.17]",
                   const std::string& spring_upright = "[0, 0.86, 0.25]") {
  return test::replaced(test::replaced(kPlanar, "TIEROD_OUTER", tierod_outer), "SPRING_UPRIGHT", spring_upright);
}

// The planar layout's closed form, in the front view (y, z): the ball joint
// B turns on a circle about the arm's axis; the strut line, fixed in the
// upright at signed distance h from B, passes through the top mount C, so
// its direction angle is theta = beta - asin(h / |B - C|), beta the angle
// of B - C.  The upright turns by theta - theta0 about x and the left
// wheel's camber changes by minus that.
struct PlanarStrut {
  Eigen::Vector2d pivot{0.52, -0.15}, ball0{0.94, -0.17}, top{0.80, 0.58}, bottom0{0.86, 0.25}, wheel0{1.10, -0.03};
  static double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }
  static Eigen::Vector2d turn(const Eigen::Vector2d& v, double a) {
    return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
  }
  Eigen::Vector2d ball(double a) const { return pivot + turn(ball0 - pivot, a); }
  double theta(double a) const {
    const Eigen::Vector2d d0 = (bottom0 - top).normalized();  // down the strut
    const double h = cross(d0, ball0 - top);
    const Eigen::Vector2d v = ball(a) - top;
    return std::atan2(v.y(), v.x()) - std::asin(h / v.norm());
  }
  double turn_angle(double a) const { return theta(a) - theta(0); }
  Eigen::Vector2d upright_point(double a, const Eigen::Vector2d& p0) const {
    return ball(a) + turn(p0 - ball0, turn_angle(a));
  }
  // the arm angle at which the wheel centre is `travel` above design
  double arm_angle(double travel) const {
    double a = 0;
    for (int i = 0; i < 50; ++i) {
      const double f = upright_point(a, wheel0).y() - wheel0.y() - travel;
      if (std::abs(f) < 1e-15) break;
      const double df = (upright_point(a + 1e-7, wheel0).y() - upright_point(a - 1e-7, wheel0).y()) / 2e-7;
      a -= f / df;
    }
    return a;
  }
  double spring_length(double travel) const { return (top - upright_point(arm_angle(travel), bottom0)).norm(); }
};

TEST(MacPhersonStrut, PlanarCamberChangeFollowsTheClosedForm) {
  TempFolder dir;
  dir.write("ms.json", planar());
  const LoadedConfig config(dir.path(), "ms.json");
  test::Rig rig;
  rig.build(config, test::staircase());
  if (HasFatalFailure()) return;
  const PlanarStrut ref;
  const ConfigValue& spring = *config.value().find("Spring");
  std::vector<double> camber;
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics& s = rig.spindle(Side::Left);
    const double travel = s.p_W.z() - (-0.03);
    const double a = ref.arm_angle(travel);
    const Eigen::Vector2d w = ref.upright_point(a, ref.wheel0);
    EXPECT_NEAR(s.p_W.y(), w.x(), 1e-7);
    EXPECT_NEAR(s.p_W.x(), 0, 1e-9);
    const Vec3 axis = s.R_WB.col(1);
    EXPECT_NEAR(test::camber_left(axis), -ref.turn_angle(a), 1e-7);
    EXPECT_NEAR(test::toe_left(axis), 0, 1e-9);
    camber.push_back(test::camber_left(axis));
    const double e = 1e-5;
    const double ratio = (ref.spring_length(travel + e) - ref.spring_length(travel - e)) / (2 * e);
    const double expected = test::spring_tension(spring, ref.spring_length(travel)) * ratio;
    EXPECT_NEAR(rig.system.reaction(rig.plane[0]).force_W.z(), expected, 1e-3 * std::abs(expected) + 0.5);
  });
  // with this layout the top leans in on bump (negative camber gain)
  EXPECT_LT(camber[1], camber[0] - 1e-3);
  EXPECT_GT(camber[4], camber[0] + 1e-3);
}

TEST(MacPhersonStrut, GeneralGeometryOfAPlanarLayout) {
  TempFolder dir;
  dir.write("ms.json", planar());
  check_wheel_travel(LoadedConfig(dir.path(), "ms.json"), Vec3::UnitY());
}

TEST(MacPhersonStrut, CamberAndToeTurnTheSpindle) {
  TempFolder dir;
  dir.write("ms.json", test::replaced(test::replaced(planar(), "\"Camber Angle (deg)\": 0", "\"Camber Angle (deg)\": 1.5"),
                                      "\"Toe Angle (deg)\": 0", "\"Toe Angle (deg)\": -0.4"));
  const LoadedConfig config(dir.path(), "ms.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  constexpr double kDeg = 3.14159265358979323846 / 180;
  const Vec3 left = rig.spindle(Side::Left).R_WB.col(1);
  EXPECT_NEAR(test::camber_left(left), 1.5 * kDeg, 1e-12);
  EXPECT_NEAR(test::toe_left(left), -0.4 * kDeg, 1e-12);
  EXPECT_LT((test::as_left(rig.spindle(Side::Right).R_WB.col(1)) - left).norm(), 1e-12);
  check_wheel_travel(config, test::design_spin_axis(1.5, -0.4));
  test::check_left_right_agree(config);
}

// With the tierod's "Mass" the tierod is a body (spherical to the upright,
// universal to the anchor): the same kinematics as the distance constraint.
TEST(MacPhersonStrut, TierodBodyKeepsTheKinematics) {
  TempFolder dir;
  dir.write("ms.json", test::replaced(planar(), "\"Location Upright\": [-0.15, 0.94, -0.17] }",
                                      "\"Location Upright\": [-0.15, 0.94, -0.17], \"Mass\": 1.5, "
                                      "\"Inertia\": [0.01, 0.01, 0.0005], \"Radius\": 0.01 }"));
  const LoadedConfig config(dir.path(), "ms.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  EXPECT_EQ(rig.subsystem->built().bodies, 10);
  EXPECT_TRUE(rig.system.find_body("MS_tierodBody_L"));
  check_wheel_travel(config, Vec3::UnitY());
}

// Tierod bushings (Chrono's tierod "Bushing Data"): both of the tierod
// body's joints become bushings, and without a tierod body they are refused.
TEST(MacPhersonStrut, TierodBushingsNeedATierodBody) {
  const std::string bushing =
      "\"Bushing Data\": { \"Stiffness Linear\": 5e6, \"Damping Linear\": 5e3, \"Stiffness Rotational\": 1e4, "
      "\"Damping Rotational\": 10 }";
  TempFolder dir;
  dir.write("ms.json", test::replaced(planar(), "\"Location Upright\": [-0.15, 0.94, -0.17] }",
                                      "\"Location Upright\": [-0.15, 0.94, -0.17], \"Mass\": 1.5, "
                                      "\"Inertia\": [0.01, 0.01, 0.0005], " + bushing + " }"));
  const LoadedConfig config(dir.path(), "ms.json");
  test::Rig rig;
  rig.build(config, test::staircase());
  if (HasFatalFailure()) return;
  const BuildSummary b = rig.subsystem->built();
  EXPECT_EQ(b.joints, 12);  // 14 less the tierod distance constraints: the tierod bodies'
  EXPECT_EQ(b.forces, 8);   // joints are bushings (2 a side) next to spring and shock
  // the toe stays within the bushings' give of the rigid tierod's (zero here)
  test::run_staircase(rig, [&](double) { EXPECT_LT(std::abs(test::toe_left(rig.spindle(Side::Left).R_WB.col(1))), 2e-3); });
  const std::string m = test::refusal(
      "bad_ms.json", test::replaced(planar(), "\"Location Upright\": [-0.15, 0.94, -0.17] }",
                                    "\"Location Upright\": [-0.15, 0.94, -0.17], " + bushing + " }"));
  EXPECT_NE(m.find("/Tierod/Bushing Data: tierod bushings need a tierod body"), std::string::npos) << m;
}

// The vehicle places the suspension: X_WV and X_VR move every hardpoint; the
// joints stay consistent, and hold while the whole falls with its chassis.
TEST(MacPhersonStrut, PlacedWhereTheVehicleFrameSaysAndConsistent) {
  TempFolder dir;
  dir.write("ms.json", planar());
  const LoadedConfig config(dir.path(), "ms.json");
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(s) << d.to_string();
  System system;
  BuildContext ctx{system};
  ctx.X_WV = Eigen::Translation3d(10, -3, 0.5) * Eigen::AngleAxisd(0.6, Vec3(0.1, 0.2, 1).normalized());
  ctx.X_VR = Eigen::Isometry3d(Eigen::Translation3d(1.25, 0, -0.21));
  BodySpec c;
  c.name = "chassis";
  c.mass = 1500;
  c.inertia_B = Vec3(400, 1600, 1800).asDiagonal();
  c.position_W = ctx.X_WV.translation();
  c.orientation_WB = Quat(ctx.X_WV.rotation());
  ctx.attach_to = system.add_body(c);
  ASSERT_TRUE(s->initialize(ctx).ok);
  EXPECT_NO_THROW(system.finalize());
  EXPECT_LT(system.position_violation(), 1e-12);
  auto& suspension = static_cast<SuspensionSubsystem&>(*s);
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  EXPECT_LT((system.body(suspension.spindle(Side::Left)).p_W - X_WR * Vec3(0, 1.10, -0.03)).norm(), 1e-12);
  EXPECT_LT((system.body(suspension.spindle(Side::Right)).p_W - X_WR * Vec3(0, -1.10, -0.03)).norm(), 1e-12);
  EXPECT_EQ(suspension.antiroll_body(Side::Left), *system.find_body("MS_LCA_L"));
  for (int i = 0; i < 50; ++i) system.step(2e-3);
  EXPECT_LT(system.position_violation(), 1e-8);
}

TEST(MacPhersonStrut, CoincidentSpringEndsNameFileAndKey) {
  const std::string m = test::refusal("bad_ms.json", planar("[-0.15, 0.94, -0.17]", "[0, 0.80, 0.58]"));
  EXPECT_EQ(m.rfind("bad_ms.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Spring/Location Upright: coincides with /Spring/Location Chassis"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension MacPhersonStrut]"), std::string::npos) << m;
}

TEST(MacPhersonStrut, TierodOnTheSteeringAxisIsRefused) {
  // on the line from the ball joint [0, 0.94, -0.17] to the top mount [0, 0.80, 0.58]
  const std::string m = test::refusal("bad_ms.json", planar("[0, 0.87, 0.205]"));
  EXPECT_NE(m.find("/Tierod/Location Upright: lies on the line"), std::string::npos) << m;
}

TEST(MacPhersonStrut, CoincidentArmPivotsAreRefused) {
  const std::string m = test::refusal("bad_ms.json", test::replaced(planar(), "[-0.30, 0.52, -0.15]", "[0.22, 0.52, -0.15]"));
  EXPECT_NE(m.find("/Control Arm/Location Chassis Back: coincides with /Control Arm/Location Chassis Front"),
            std::string::npos)
      << m;
}

TEST(MacPhersonStrut, MissingStrutMassIsRefusedWithItsPointer) {
  const std::string m = test::refusal("bad_ms.json", test::replaced(planar(), "\"Mass\": 5.0, ", ""));
  EXPECT_EQ(m.rfind("bad_ms.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Strut"), std::string::npos) << m;
  EXPECT_NE(m.find("Mass"), std::string::npos) << m;
}

TEST(MacPhersonStrut, RightSideOfTheCentrePlaneIsRefused) {
  const std::string m = test::refusal("bad_ms.json", test::replaced(planar(), "[0, 1.10, -0.03]", "[0, -1.10, -0.03]"));
  EXPECT_NE(m.find("/Spindle/COM: expected a left-side point"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
