// Suspensions RigidPanhardAxle and ToeBarRigidPanhardAxle (Chrono's G500
// rear and front axles): each file validates with every key known, builds on
// a rig with its joint equations satisfied at assembly and runs 1 s of wheel
// travel; the wheel centres, camber and toe follow an independent solution
// of the linkage from the file's hardpoints (below); the unsteered axle's
// right wheel's camber and toe equal the left's; in opposite travel the
// camber is the axle's roll; bad hardpoints and a steering on the unsteered
// axle are errors naming file and key.
//
// The reference (PanhardGeometry) knows nothing of the plugins: the planar
// guide leaves the tube a sideways and a vertical shift and a roll about x;
// each knuckle turns about its kingpin (carried by the tube); Newton's
// method (numerical Jacobian) finds the unknowns for which the Panhard rod,
// the toe bar and the draglink keep their lengths and the wheel centres are
// at the requested heights.  The Panhard rod crosses the vehicle and the
// draglink is one-sided, so the toe bar axle's sides are each checked
// against that reference, not against each other.
#include <gtest/gtest.h>

#include <fstream>

#include "axle_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;
using test::mirrored;
using test::TempFolder;

constexpr const char* kRear = "gclass/suspension/G500_RearAxle.json";    // RigidPanhardAxle
constexpr const char* kFront = "gclass/suspension/G500_FrontAxle.json";  // ToeBarRigidPanhardAxle

class PanhardCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

struct PanhardState {
  Vec3 translation = Vec3::Zero();  // of the tube's centre
  Mat3 R_tube = Mat3::Identity();
  Vec3 wheel_centre[2], spin_axis[2];
};

class PanhardGeometry {
 public:
  explicit PanhardGeometry(const ConfigValue& n) : toebar_(n.find("Knuckle") != nullptr) {
    using test::vec3;
    com_ = vec3(n, "Axle Tube", "COM");
    wheel_ = vec3(n, "Spindle", "COM");
    rod_axle_ = vec3(n, "Panhard Rod", "Location Axle");
    rod_chassis_ = vec3(n, "Panhard Rod", "Location Chassis");
    if (toebar_) {
      kl_ = vec3(n, "Knuckle", "Location Lower"), ku_ = vec3(n, "Knuckle", "Location Upper");
      kd_ = vec3(n, "Knuckle", "Location Draglink");
      tk_ = vec3(n, "Tierod", "Location Knuckle");
      dc_ = vec3(n, "Draglink", "Location Chassis");
    }
  }
  int unknowns() const { return toebar_ ? 5 : 3; }
  static Vec3 side(const Vec3& p, int s) { return s == 0 ? p : mirrored(p); }

  // x: tube shift along y and z, roll about x, [knuckle angles (2)]
  PanhardState at(const Eigen::VectorXd& x) const {
    t_ = Vec3(0, x[0], x[1]);
    R_ = Eigen::AngleAxisd(x[2], Vec3::UnitX()).toRotationMatrix();
    PanhardState st;
    st.translation = t_;
    st.R_tube = R_;
    for (int s = 0; s < 2; ++s) {
      const double steer = toebar_ ? x[3 + s] : 0;
      st.wheel_centre[s] = knuckle_point(s, steer, side(wheel_, s));
      st.spin_axis[s] = knuckle_rotation(s, steer) * R_ * Vec3::UnitY();
    }
    return st;
  }
  Vec3 tube_point(const Vec3& p) const { return com_ + t_ + R_ * (p - com_); }
  Mat3 knuckle_rotation(int s, double steer) const {
    if (!toebar_) return Mat3::Identity();
    return Eigen::AngleAxisd(steer, R_ * (side(kl_, s) - side(ku_, s)).normalized()).toRotationMatrix();
  }
  Vec3 knuckle_point(int s, double steer, const Vec3& p) const {
    if (!toebar_) return tube_point(p);
    const Vec3 k = tube_point(side(ku_, s));
    return k + knuckle_rotation(s, steer) * (tube_point(p) - k);
  }

  // draglink_shift: how far the draglink's steering end has moved
  Eigen::VectorXd residual(const Eigen::VectorXd& x, const std::array<double, 2>& heights,
                           const Vec3& draglink_shift = Vec3::Zero()) const {
    at(x);
    std::vector<double> r;
    r.push_back((tube_point(rod_axle_) - rod_chassis_).norm() - (rod_axle_ - rod_chassis_).norm());
    for (int s = 0; s < 2; ++s) {
      const double steer = toebar_ ? x[3 + s] : 0;
      r.push_back(knuckle_point(s, steer, side(wheel_, s)).z() - (wheel_.z() + heights[s]));
    }
    if (toebar_) {
      const Vec3 tl = knuckle_point(0, x[3], tk_), tr = knuckle_point(1, x[4], mirrored(tk_));
      r.push_back((tl - tr).norm() - (tk_ - mirrored(tk_)).norm());
      r.push_back((knuckle_point(0, x[3], kd_) - (dc_ + draglink_shift)).norm() - (kd_ - dc_).norm());
    }
    return Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
  }

  PanhardState solve(const std::array<double, 2>& heights, const Vec3& draglink_shift = Vec3::Zero()) const {
    const int n = unknowns();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd r = residual(x, heights, draglink_shift);
    EXPECT_EQ(r.size(), n) << "the reference needs as many conditions as unknowns";
    for (int it = 0; it < 60 && r.norm() > 1e-14; ++it) {
      Eigen::MatrixXd J(r.size(), n);
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd dx = Eigen::VectorXd::Zero(n);
        dx[j] = 1e-7;
        J.col(j) = (residual(x + dx, heights, draglink_shift) - residual(x - dx, heights, draglink_shift)) / 2e-7;
      }
      x -= J.fullPivLu().solve(r);
      r = residual(x, heights, draglink_shift);
    }
    EXPECT_LT(r.norm(), 1e-11) << "reference geometry did not converge";
    return at(x);
  }

 private:
  bool toebar_;
  Vec3 com_, wheel_, rod_axle_, rod_chassis_, kl_, ku_, kd_, tk_, dc_;
  mutable Vec3 t_ = Vec3::Zero();
  mutable Mat3 R_ = Mat3::Identity();
};

TimeFunction wave(double sign = 1) {
  return TimeFunction::table(Table1D({{0, 0}, {0.1, 0}, {0.35, 0.06 * sign}, {0.7, -0.07 * sign}, {1.0, 0}}));
}

TEST_F(PanhardCorpus, EveryFileValidatesAssemblesAndRunsOneSecond) {
  for (const char* file : {kRear, kFront}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();  // every key known
    AxleRig rig;
    rig.build(config, {wave(), wave(-1)});
    if (HasFatalFailure()) return;
    // tube, rod, two bar halves, two spindles; the toe-bar axle adds two
    // knuckles, the toe bar and the draglink
    const bool toebar = config.value().find("Knuckle") != nullptr;
    EXPECT_EQ(rig.subsystem->built().bodies, toebar ? 10 : 6);
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      rig.system.step(2.5e-3);
      worst = std::max(worst, rig.system.position_violation());
    }
    EXPECT_NEAR(rig.system.time(), 1.0, 1e-12);
    EXPECT_LT(worst, 1e-8);
  }
}

TEST_F(PanhardCorpus, WheelTravelFollowsTheLinkageGeometry) {
  for (const char* file : {kRear, kFront}) {
    for (double sign : {1.0, -1.0}) {
      SCOPED_TRACE(std::string(file) + (sign > 0 ? " together" : " opposite"));
      const LoadedConfig config(test::corpus_dir(), file);
      AxleRig rig;
      const std::vector<double>& levels = test::travel_levels();
      std::vector<std::pair<double, double>> right = {{0, 0}};
      double t = 0.15;
      right.push_back({t, 0});
      for (std::size_t i = 1; i < levels.size(); ++i) {
        right.push_back({t += 0.1, sign * levels[i]});
        right.push_back({t += 0.15, sign * levels[i]});
      }
      rig.build(config, {test::staircase(), TimeFunction::table(Table1D(right))});
      if (HasFatalFailure()) return;
      const PanhardGeometry geometry(config.value());
      const double z0 = test::vec3(config.value(), "Spindle", "COM").z();
      const std::string tube = rig.subsystem->name() + "_axleTube";
      int steps = 0;
      double largest_shift = 0;
      for (std::size_t k = 0; k < levels.size(); ++k) {
        const int end = static_cast<int>(std::lround((0.12 + 0.25 * k) / test::kRigStep));
        for (; steps < end; ++steps) rig.system.step(test::kRigStep);
        SCOPED_TRACE("wheel travel " + std::to_string(levels[k]) + " m");
        const double zl = rig.spindle(Side::Left).p_W.z() - z0, zr = rig.spindle(Side::Right).p_W.z() - z0;
        EXPECT_NEAR(zl, levels[k], 1e-9);
        EXPECT_NEAR(zr, sign * levels[k], 1e-9);
        const PanhardState ref = geometry.solve({zl, zr});
        for (Side s : {Side::Left, Side::Right}) {
          const int i = static_cast<int>(s);
          const BodyKinematics& sp = rig.spindle(s);
          EXPECT_LT((sp.p_W - ref.wheel_centre[i]).norm(), 1e-6) << i;
          EXPECT_NEAR(test::camber(sp.R_WB.col(1), s), test::camber(ref.spin_axis[i], s), 1e-6) << i;
          EXPECT_NEAR(test::toe(sp.R_WB.col(1), s), test::toe(ref.spin_axis[i], s), 1e-6) << i;
        }
        EXPECT_LT((rig.body(tube).R_WB - ref.R_tube).norm(), 1e-6);
        largest_shift = std::max(largest_shift, std::abs(rig.body(tube).p_W.y()));
      }
      // the Panhard rod's arc moves the axle sideways as it travels
      EXPECT_GT(largest_shift, 1e-3);
    }
  }
}

// The unsteered axle: in equal travel the right wheel's camber and toe equal
// the left's (each positive outward / inward) to 1e-6 rad over the whole
// travel; the Panhard rod shifts both wheels sideways alike, so the centres
// are mirror images but for that common shift.
TEST_F(PanhardCorpus, TheUnsteeredAxleMirrorsLeftAndRight) {
  const LoadedConfig config(test::corpus_dir(), kRear);
  AxleRig rig;
  rig.build(config, {wave(), wave()});
  if (HasFatalFailure()) return;
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    rig.system.step(2.5e-3);
    const Vec3 al = rig.spindle(Side::Left).R_WB.col(1), ar = rig.spindle(Side::Right).R_WB.col(1);
    worst = std::max(worst, std::abs(test::camber(al, Side::Left) - test::camber(ar, Side::Right)));
    worst = std::max(worst, std::abs(test::toe(al, Side::Left) - test::toe(ar, Side::Right)));
    const Vec3 l = rig.spindle(Side::Left).p_W, r = rig.spindle(Side::Right).p_W;
    worst = std::max(worst, std::abs((l.y() + r.y()) / 2 - rig.body(rig.subsystem->name() + "_axleTube").p_W.y()));
    worst = std::max(worst, std::abs(l.x() - r.x()) + std::abs(l.z() - r.z()));
  }
  EXPECT_LT(worst, 1e-6);
}

// Opposite travel: the spindles turn with the tube, which only rolls, so
// each wheel's camber is the roll of the line between the wheel centres.
TEST_F(PanhardCorpus, OppositeTravelCambersTheWheelsByTheRoll) {
  const LoadedConfig config(test::corpus_dir(), kRear);
  AxleRig rig;
  const double h = 0.05;
  rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.2, h}, {0.5, h}})),
                     TimeFunction::table(Table1D({{0, 0}, {0.2, -h}, {0.5, -h}}))});
  if (HasFatalFailure()) return;
  for (int i = 0; i < 160; ++i) rig.system.step(2.5e-3);
  const Vec3 l = rig.spindle(Side::Left).p_W, r = rig.spindle(Side::Right).p_W;
  const double roll = std::asin((l.z() - r.z()) / (l - r).norm());
  const double track = 2 * test::vec3(config.value(), "Spindle", "COM").y();
  EXPECT_NEAR(roll, std::asin(2 * h / track), 1e-9);
  EXPECT_NEAR(test::camber(rig.spindle(Side::Left).R_WB.col(1), Side::Left), -roll, 1e-9);
  EXPECT_NEAR(test::camber(rig.spindle(Side::Right).R_WB.col(1), Side::Right), roll, 1e-9);
  EXPECT_NEAR(test::toe(rig.spindle(Side::Left).R_WB.col(1), Side::Left), 0, 1e-9);
}

// The anti-roll bar in opposite travel: each half turns about the lateral
// axis through the bar's centre until its arm's axle point lies in the
// tube's plane (normal to the tube's z) through the tube's own point there;
// a one-unknown Newton solution per side, from the reference tube pose,
// gives each half's angle, and the twist between them is what the torsion
// spring sees.
TEST_F(PanhardCorpus, TheAntiRollBarTwistsAsItsArmsGeometryGives) {
  const LoadedConfig config(test::corpus_dir(), kRear);
  AxleRig rig;
  const double h = 0.05;
  rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.2, h}, {0.5, h}})),
                     TimeFunction::table(Table1D({{0, 0}, {0.2, -h}, {0.5, -h}}))});
  if (HasFatalFailure()) return;
  for (int i = 0; i < 160; ++i) rig.system.step(2.5e-3);
  const double z0 = test::vec3(config.value(), "Spindle", "COM").z();
  const PanhardState ref = PanhardGeometry(config.value())
                               .solve({rig.spindle(Side::Left).p_W.z() - z0, rig.spindle(Side::Right).p_W.z() - z0});
  const Vec3 com = test::vec3(config.value(), "Axle Tube", "COM");
  const Vec3 ac = test::vec3(config.value(), "Anti Roll Bar", "Location Chassis");
  const Vec3 aa = test::vec3(config.value(), "Anti Roll Bar", "Location Axle");
  const Vec3 centre(ac.x(), 0, ac.z());
  const auto about_y = [](double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); };
  double angle[2];
  for (int s = 0; s < 2; ++s) {
    const Vec3 a0 = s == 0 ? aa : mirrored(aa);
    const Vec3 a_tube = com + ref.translation + ref.R_tube * (a0 - com);
    const Vec3 n = ref.R_tube.col(2);
    const auto f = [&](double t) { return (centre + about_y(t) * (a0 - centre) - a_tube).dot(n); };
    double t = 0;
    for (int it = 0; it < 50 && std::abs(f(t)) > 1e-15; ++it) t -= f(t) / ((f(t + 1e-7) - f(t - 1e-7)) / 2e-7);
    angle[s] = t;
    const Mat3 R = rig.body(rig.subsystem->name() + (s == 0 ? "_arb_L" : "_arb_R")).R_WB;
    EXPECT_NEAR(std::atan2(R(0, 2), R(0, 0)), t, 1e-6) << s;
    EXPECT_LT((R - about_y(t)).norm(), 1e-6) << s;  // a turn about the lateral axis only
  }
  // the halves turn opposite ways: the bar twists
  EXPECT_LT(angle[0] * angle[1], 0);
  EXPECT_GT(std::abs(angle[1] - angle[0]), 0.1);
  std::printf("anti-roll bar at +-%.2f m: halves %+.5f / %+.5f rad, twist %.5f rad\n", h, angle[0], angle[1],
              angle[1] - angle[0]);
}

// Steering through Chrono's G500 RotaryArm: wherever the arm carries the
// draglink's steering end (followed as a point of the steering link), the
// knuckles turn as the linkage reference gives for that end (wheel centres
// held at design height); the toe bar turns both wheels the same way.
TEST_F(PanhardCorpus, TheRotaryArmSteersTheKnucklesAsTheLinkageGives) {
  const LoadedConfig axle(test::corpus_dir(), kFront);
  const LoadedConfig arm(test::corpus_dir(), "gclass/steering/G500_RotaryArm.json");
  for (double input : {1.0, -1.0, 0.5}) {
    SCOPED_TRACE("input " + std::to_string(input));
    AxleRig rig;
    rig.build(axle, {TimeFunction::constant(0), TimeFunction::constant(0)}, &arm);
    if (HasFatalFailure()) return;
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    const BodyId link = static_cast<SteeringSubsystem&>(*rig.steering).steering_link();
    const Vec3 dc = test::vec3(axle.value(), "Draglink", "Location Chassis");
    const Vec3 dc_L = rig.system.body(link).R_WB.transpose() * (dc - rig.system.body(link).p_W);
    rig.run(0.6, 1e-3, [&](double t) { return input * std::min(1.0, t / 0.4); });
    const Vec3 shift = rig.system.body(link).point_W(dc_L) - dc;
    EXPECT_GT(shift.norm(), 0.01);
    const PanhardState ref = PanhardGeometry(axle.value()).solve({0.0, 0.0}, shift);
    double toe_l = 0, toe_r = 0;
    for (Side s : {Side::Left, Side::Right}) {
      const int i = static_cast<int>(s);
      const Vec3 a = rig.spindle(s).R_WB.col(1);
      EXPECT_NEAR(test::toe(a, s), test::toe(ref.spin_axis[i], s), 1e-6) << i;
      EXPECT_NEAR(test::camber(a, s), test::camber(ref.spin_axis[i], s), 1e-6) << i;
      EXPECT_LT((rig.spindle(s).p_W - ref.wheel_centre[i]).norm(), 1e-6) << i;
      (s == Side::Left ? toe_l : toe_r) = test::toe(a, s);
    }
    // both wheels turn the same way: toe (positive inward) of opposite signs
    EXPECT_LT(toe_l * toe_r, 0);
    EXPECT_GT(std::abs(toe_l), 0.05);
    std::printf("input %+.1f: draglink end moved %.4f m, toe L %+.4f R %+.4f rad\n", input, shift.norm(), toe_l,
                toe_r);
  }
}

// ---- bad input -----------------------------------------------------------------

std::string corpus_with(const char* file, const std::string& key, const std::string& replacement) {
  std::ifstream in(test::corpus_dir() / file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  text.replace(at, key.size(), replacement);
  return text;
}

std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad_axle.json", text);
  const LoadedConfig config(dir.path(), "bad_axle.json");
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.has_errors());
  return d.to_string();
}

TEST_F(PanhardCorpus, APanhardRodWithoutLengthNamesFileAndKey) {
  std::ifstream in(test::corpus_dir() / kRear);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t rod = text.find("\"Panhard Rod\"");
  ASSERT_NE(rod, std::string::npos);
  const std::size_t at = text.find("[-0.1, -0.5142, 0.0]", rod);
  ASSERT_NE(at, std::string::npos) << text.substr(rod, 300);
  text.replace(at, std::string("[-0.1, -0.5142, 0.0]").size(), "[-0.1, 0.5142, 0.0]");
  const std::string m = refusal(text);
  EXPECT_EQ(m.rfind("bad_axle.json:", 0), 0u) << m;
  EXPECT_NE(m.find("coincides with /Panhard Rod/"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension RigidPanhardAxle]"), std::string::npos) << m;
}

TEST_F(PanhardCorpus, ACoincidentKingpinIsRefused) {
  const std::string m = refusal(corpus_with(kFront, "[0.0, 0.672305806756909, -0.1]", "[0.0, 0.652694193243091, 0.1]"));
  EXPECT_NE(m.find("/Knuckle/Location Lower: coincides with /Knuckle/Location Upper"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension ToeBarRigidPanhardAxle]"), std::string::npos) << m;
}

TEST_F(PanhardCorpus, TheUnsteeredAxleRefusesASteering) {
  const LoadedConfig config(test::corpus_dir(), kRear);
  const LoadedConfig arm(test::corpus_dir(), "gclass/steering/G500_RotaryArm.json");
  Diagnostics d;
  SubsystemPtr axle = test::registry().instantiate(config.node(), {}, config.data(), d);
  SubsystemPtr steering = test::registry().instantiate(arm.node(), {}, arm.data(), d);
  ASSERT_TRUE(axle && steering) << d.to_string();
  System system;
  BodySpec c;
  c.name = "chassis";
  c.mass = 1000;
  c.inertia_B = Mat3::Identity() * 100;
  c.fixed = true;
  BuildContext ctx{system};
  ctx.attach_to = ctx.chassis = system.add_body(c);
  ASSERT_TRUE(steering->initialize(ctx).ok);
  ctx.steering_link = static_cast<SteeringSubsystem&>(*steering).steering_link();
  const Status st = axle->initialize(ctx);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("cannot be steered"), std::string::npos) << st.message;
}

}  // namespace
}  // namespace motive
