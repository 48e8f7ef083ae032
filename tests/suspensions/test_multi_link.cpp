// Suspension MultiLink: Chrono's generic, sedan and Audi files build,
// assemble and step; wheel travel follows an independent pose solution of
// the five links (upper arm on its pivot axis, lateral and trailing links
// keeping their lengths, tierod), camber and toe included; the wheel load
// balances the spring on the trailing link, whose roll the universal joint
// sets, through the motion ratio; the right side mirrors the left; bad
// input is a config error naming file and key.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "independent_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

struct MultiLinkPoints {
  Vec3 arm_front, arm_back, arm_ball, lat_chassis, lat_ball, tl_chassis, tl_ball, tierod_inner, tierod_outer,
      wheel_centre, spring_chassis, spring_link;
  Vec3 tl_axis_turning, tl_axis_fixed;  // the trailing link's universal joint: "Chassis" and "Link" keys
  static MultiLinkPoints read(const ConfigValue& n) {
    using test::vec3;
    MultiLinkPoints h{vec3(n, "Upper Arm", "Location Chassis Front"),
                      vec3(n, "Upper Arm", "Location Chassis Back"),
                      vec3(n, "Upper Arm", "Location Upright"),
                      vec3(n, "Lateral", "Location Chassis"),
                      vec3(n, "Lateral", "Location Upright"),
                      vec3(n, "Trailing Link", "Location Chassis"),
                      vec3(n, "Trailing Link", "Location Upright"),
                      vec3(n, "Tierod", "Location Chassis"),
                      vec3(n, "Tierod", "Location Upright"),
                      vec3(n, "Spindle", "COM"),
                      vec3(n, "Spring", "Location Chassis"),
                      vec3(n, "Spring", "Location Link"),
                      vec3(n, "Trailing Link", "Universal Joint Axis Chassis").normalized(),
                      vec3(n, "Trailing Link", "Universal Joint Axis Link")};
    // the documented meaning: the second axis made perpendicular to the first
    const Vec3& u = h.tl_axis_turning;
    h.tl_axis_fixed = (h.tl_axis_fixed - u * u.dot(h.tl_axis_fixed)).normalized();
    return h;
  }
};

struct MultiLinkGeometry {
  MultiLinkPoints h;

  // the upright's pose: the upper ball joint on its circle about the arm's
  // axis, the lateral link, the trailing link and the tierod at their
  // lengths, the wheel centre at the requested height
  test::Displacement upright(double travel) const {
    const double lat = (h.lat_ball - h.lat_chassis).norm(), tl = (h.tl_ball - h.tl_chassis).norm();
    const double tie = (h.tierod_outer - h.tierod_inner).norm();
    return test::solve_pose(
        h.arm_ball,
        [&](const test::Displacement& d) {
          Eigen::Matrix<double, 6, 1> r;
          r.head<2>() = test::on_arc(d.point(h.arm_ball), h.arm_ball, h.arm_back, h.arm_front);
          r[2] = (d.point(h.lat_ball) - h.lat_chassis).norm() - lat;
          r[3] = (d.point(h.tl_ball) - h.tl_chassis).norm() - tl;
          r[4] = (d.point(h.tierod_outer) - h.tierod_inner).norm() - tie;
          r[5] = d.point(h.wheel_centre).z() - h.wheel_centre.z() - travel;
          return r;
        },
        "multi-link at travel " + std::to_string(travel));
  }

  // The trailing link's rotation Q about its chassis end: it points at the
  // ball joint, and its universal joint keeps the turning axis Q u normal
  // to the fixed one v (Gauss-Newton on the rotation vector, 4 equations of
  // rank 3).
  Mat3 trailing_link(const Vec3& ball) const {
    const auto R = [](const Vec3& q) {
      const double a = q.norm();
      return a > 0 ? Mat3(Eigen::AngleAxisd(a, q / a)) : Mat3::Identity();
    };
    const auto f = [&](const Vec3& q) {
      Eigen::Vector4d r;
      r.head<3>() = R(q) * (h.tl_ball - h.tl_chassis) - (ball - h.tl_chassis);
      r[3] = (R(q) * h.tl_axis_turning).dot(h.tl_axis_fixed);
      return r;
    };
    Vec3 q = Vec3::Zero();
    for (int it = 0; it < 60 && f(q).norm() > 1e-14; ++it) {
      Eigen::Matrix<double, 4, 3> J;
      for (int j = 0; j < 3; ++j) {
        Vec3 dq = Vec3::Zero();
        dq[j] = 1e-7;
        J.col(j) = (f(q + dq) - f(q - dq)) / 2e-7;
      }
      q -= J.colPivHouseholderQr().solve(f(q));
    }
    EXPECT_LT(f(q).norm(), 1e-11) << "trailing link did not converge";
    return R(q);
  }

  double spring_length(double travel) const {
    const Vec3 ball = upright(travel).point(h.tl_ball);
    const Vec3 end = h.tl_chassis + trailing_link(ball) * (h.spring_link - h.tl_chassis);
    return (end - h.spring_chassis).norm();
  }
  double motion_ratio(double travel) const {
    const double e = 1e-5;
    return (spring_length(travel + e) - spring_length(travel - e)) / (2 * e);
  }
};

void check_wheel_travel(const LoadedConfig& config, const Vec3& spin_axis0) {
  test::Rig rig;
  rig.build(config, test::staircase());
  if (::testing::Test::HasFatalFailure()) return;
  const MultiLinkGeometry geometry{MultiLinkPoints::read(config.value())};
  const MultiLinkPoints& h = geometry.h;
  const System& sys = rig.system;
  const BodyId upright = rig.suspension().upright(Side::Left);
  const BodyId link = rig.suspension().antiroll_body(Side::Left);  // the trailing link
  const test::BodyPoint spring_end(sys, link, h.spring_link), lat(sys, upright, h.lat_ball);
  const ConfigValue& spring = *config.value().find("Spring");
  std::vector<double> camber, toe;
  test::run_staircase(rig, [&](double level) {
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics& s = rig.spindle(Side::Left);
    const double travel = s.p_W.z() - h.wheel_centre.z();
    EXPECT_NEAR(travel, level, 1e-9);
    const test::Displacement ref = geometry.upright(travel);
    EXPECT_LT((s.p_W - ref.point(h.wheel_centre)).norm(), 1e-6) << s.p_W.transpose();
    EXPECT_NEAR((lat.now(sys) - h.lat_chassis).norm(), (h.lat_ball - h.lat_chassis).norm(), 1e-7);
    const Vec3 axis = s.R_WB.col(1), axis_ref = ref.vector(spin_axis0);
    EXPECT_NEAR(test::camber_left(axis), test::camber_left(axis_ref), 1e-6);
    EXPECT_NEAR(test::toe_left(axis), test::toe_left(axis_ref), 1e-6);
    camber.push_back(test::camber_left(axis));
    toe.push_back(test::toe_left(axis));
    // the spring's end on the trailing link where the universal joint puts it
    const Vec3 end_ref =
        h.tl_chassis + geometry.trailing_link(ref.point(h.tl_ball)) * (h.spring_link - h.tl_chassis);
    EXPECT_LT((spring_end.now(sys) - end_ref).norm(), 1e-6);
    const double expected = test::spring_tension(spring, geometry.spring_length(travel)) * geometry.motion_ratio(travel);
    EXPECT_NEAR(sys.reaction(rig.plane[0]).force_W.z(), expected, 1e-3 * std::abs(expected) + 1.0);
  });
  ASSERT_EQ(camber.size(), test::travel_levels().size());
  EXPECT_GT(std::abs(camber[1] - camber[4]) + std::abs(toe[1] - toe[4]), 1e-3);
}

class MultiLinkCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

constexpr const char* kFiles[] = {"generic/suspension/MultiLink.json", "sedan/suspension/Sedan_MultiLink.json",
                                  "audi/json/audi_MultiLink.json"};

TEST_F(MultiLinkCorpus, EveryFileBuildsAssemblesAndSteps) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    const BuildSummary b = test::check_builds_and_steps(config);
    if (HasFatalFailure()) return;
    EXPECT_EQ(b.bodies, 10);  // spindle, upright, upper arm, lateral, trailing link, per side
    EXPECT_EQ(b.shafts, 2);
    EXPECT_EQ(b.joints, 18);  // revolute, axle coupling, arm pivot and ball, 2 x (universal, ball), tierod
    EXPECT_EQ(b.forces, 4);
  }
}

TEST_F(MultiLinkCorpus, WheelTravelFollowsTheLinkGeometry) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    check_wheel_travel(LoadedConfig(test::corpus_dir(), file), Vec3::UnitY());
  }
}

TEST_F(MultiLinkCorpus, RightSideMirrorsLeft) {
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    test::check_left_right_agree(LoadedConfig(test::corpus_dir(), file));
  }
}

// Chrono's generic file, with camber and toe, and the keys the refusals
// break.
const std::string kInline = R"json({
  "Name": "ML",
  "Type": "Suspension",
  "Template": "MultiLink",
  "Camber Angle (deg)": -0.8,
  "Toe Angle (deg)": 0.2,
  "Spindle": { "Mass": 1.103, "COM": [0.000, 0.950, 0.000], "Inertia": [0.000478, 0.000478, 0.000496],
               "Radius": 0.15, "Width": 0.03 },
  "Upright": { "Mass": 3.201, "COM": [0.000, 0.910, 0.000], "Inertia": [0.0250, 0.00653, 0.0284], "Radius": 0.02 },
  "Upper Arm": { "Mass": 4.744, "COM": [-0.014, 0.640, 0.098], "Inertia": [0.0237, 0.0294, 0.00612], "Radius": 0.02,
                 "Location Chassis Front": [0.060, 0.547, 0.082],
                 "Location Chassis Back": [-0.157, 0.508, 0.062],
                 "Location Upright": [0.056, 0.864, 0.151] },
  "Lateral": { "Mass": 1.910, "COM": [0.033, 0.590, -0.113], "Inertia": [0.0543, 0.0541, 0.000279], "Radius": 0.02,
               "Location Chassis": LATERAL_CHASSIS,
               "Location Upright": [0.029, 0.842, -0.093],
               "Universal Joint Axis Link": LATERAL_AXIS,
               "Universal Joint Axis Chassis": [-0.021990, -0.105472, 0.994179] },
  "Trailing Link": { "Mass": 15.204, "COM": [0.279, 0.693, -0.132], "Inertia": [0.0762, 0.527, 0.567], "Radius": 0.03,
                     "Location Chassis": [0.723, 0.599, -0.072],
                     "Location Upright": [-0.000, 0.864, -0.156],
                     "Universal Joint Axis Link": [0.0, 0.0, 1.0],
                     "Universal Joint Axis Chassis": [-0.272, 0.962, 0.0] },
  "Tierod": { "Location Chassis": [-0.257, 0.320, -0.116], "Location Upright": [-0.144, 0.862, -0.056] },
  "Spring": { "Location Chassis": [0.181, 0.641, 0.110], "Location Link": [0.181, 0.669, -0.164],
              "Spring Coefficient": 120000.0, "Free Length": 0.339 },
  "Shock": { "Location Chassis": [0.171, 0.628, 0.315], "Location Link": [0.181, 0.669, -0.162],
             "Damping Coefficient": 12000.0 },
  "Axle": { "Inertia": 0.166 }
})json";

std::string inline_config(const std::string& lateral_chassis = "[0.036, 0.338, -0.133]",
                          const std::string& lateral_axis = "[-0.978950, 0.204099, 0.0]") {
  return test::replaced(test::replaced(kInline, "LATERAL_CHASSIS", lateral_chassis), "LATERAL_AXIS", lateral_axis);
}

TEST(MultiLink, CamberAndToeTurnTheSpindleAndFollowTheLinks) {
  TempFolder dir;
  dir.write("ml.json", inline_config());
  const LoadedConfig config(dir.path(), "ml.json");
  check_wheel_travel(config, test::design_spin_axis(-0.8, 0.2));
  test::check_left_right_agree(config);
}

// The trailing link carries the spring and the anti-roll bar; the universal
// joint's frame has x along the "Chassis" axis and y along the "Link" axis.
TEST(MultiLink, TrailingLinkAndUniversalJointFrames) {
  TempFolder dir;
  dir.write("ml.json", inline_config());
  const LoadedConfig config(dir.path(), "ml.json");
  test::Rig rig;
  rig.build(config, TimeFunction::constant(0));
  if (HasFatalFailure()) return;
  const BodyId tl = *rig.system.find_body("ML_trailingLink_L");
  EXPECT_EQ(rig.suspension().antiroll_body(Side::Left), tl);
  // the link's z runs from its ball joint to its chassis end
  const Vec3 z = rig.system.body(tl).R_WB.col(2);
  EXPECT_LT((z - (Vec3(0.723, 0.599, -0.072) - Vec3(0, 0.864, -0.156)).normalized()).norm(), 1e-12);
  EXPECT_NEAR(rig.system.body_mass(tl), 15.204, 0);
  EXPECT_NEAR(rig.system.body_mass(*rig.system.find_body("ML_lateral_R")), 1.910, 0);
}

TEST(MultiLink, SkewUniversalJointAxesAreRefused) {
  const std::string m = test::refusal("bad_ml.json", inline_config("[0.036, 0.338, -0.133]", "[-0.9, 0.2, 0.3]"));
  EXPECT_EQ(m.rfind("bad_ml.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Lateral/Universal Joint Axis Link: the universal joint's axes must be perpendicular"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension MultiLink]"), std::string::npos) << m;
}

TEST(MultiLink, ZeroLengthLateralLinkIsRefused) {
  const std::string m = test::refusal("bad_ml.json", inline_config("[0.029, 0.842, -0.093]"));
  EXPECT_NE(m.find("/Lateral/Location Upright: coincides with /Lateral/Location Chassis"), std::string::npos) << m;
}

TEST(MultiLink, ZeroAxisIsRefused) {
  const std::string m = test::refusal("bad_ml.json", inline_config("[0.036, 0.338, -0.133]", "[0, 0, 0]"));
  EXPECT_NE(m.find("/Lateral/Universal Joint Axis Link: expected a direction"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
