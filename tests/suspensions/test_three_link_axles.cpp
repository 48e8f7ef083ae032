// Suspensions SolidThreeLinkAxle and SolidBellcrankThreeLinkAxle: every
// corpus file that names either template validates with every key known,
// builds on a rig with its joint equations satisfied at assembly and runs
// 1 s of wheel travel; the wheel centres, camber and toe follow an
// independent solution of the linkage from the file's hardpoints (below);
// the unsteered axle's right side mirrors its left; in opposite travel the
// camber is the axle's roll; bad hardpoints and a steering on the unsteered
// axle are errors naming file and key.
//
// The reference (ThreeLinkGeometry) knows nothing of the plugins: it moves
// the tube by a translation and a rotation vector, turns each knuckle about
// its kingpin (carried by the tube) and the bell crank about the tube's z
// through its pivot, and finds by Newton's method (numerical Jacobian) the
// unknowns for which the triangle's apex stays on its circle about the
// lateral pivot axis, the longitudinal links, tierods and draglink keep their
// lengths and the wheel centres are at the requested heights.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "../../plugins/suspensions/common/chrono_tsda.h"
#include "axle_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;
using test::TempFolder;

constexpr const char* kThreeLink[] = {
    "MAN_Kat1/suspension/MAN_5t_RearSolidThreeLinkAxle.json", "MAN_Kat1/suspension/MAN_7t_RearSolidThreeLinkAxle.json",
    "truck/json/truck_RearSolidThreeLinkAxle.json"};
// Chrono's MTV axles give their spindles the moments [0, 1.035, 0] (the COM
// copied): bodies without inertia about two axes until the wheel is added.
constexpr const char* kZeroInertia[] = {"mtv/suspension/MTV_SolidThreeLinkAxleF.json",
                                        "mtv/suspension/MTV_SolidThreeLinkAxleR.json"};
constexpr const char* kBellcrank[] = {"MAN_Kat1/suspension/MAN_5t_FrontSolidThreeLinkAxle.json",
                                      "MAN_Kat1/suspension/MAN_10t_Front1SolidThreeLinkAxle.json",
                                      "MAN_Kat1/suspension/MAN_10t_Front2SolidThreeLinkAxle.json",
                                      "truck/json/truck_FrontSolidThreeLinkAxle.json"};

constexpr const char* kRear = "MAN_Kat1/suspension/MAN_5t_RearSolidThreeLinkAxle.json";
constexpr const char* kFront = "MAN_Kat1/suspension/MAN_5t_FrontSolidThreeLinkAxle.json";

class ThreeLinkCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

using test::mirrored;

// ---- the reference geometry ---------------------------------------------------

struct ThreeLinkState {
  Mat3 R_tube = Mat3::Identity();
  Vec3 wheel_centre[2], spin_axis[2];
  double steer[2] = {0, 0};
};

class ThreeLinkGeometry {
 public:
  explicit ThreeLinkGeometry(const ConfigValue& n) : bellcrank_(n.find("Bellcrank") != nullptr) {
    using test::vec3;
    com_ = vec3(n, "Axle Tube", "COM");
    wheel_ = vec3(n, "Spindle", "COM");
    const Vec3 tc = vec3(n, "Triangular Link", "Location Chassis"), ta = vec3(n, "Triangular Link", "Location Axle");
    pivot_ = 0.5 * (tc + mirrored(tc));
    apex_ = 0.5 * (ta + mirrored(ta));
    link_axle_ = vec3(n, "Longitudinal Link", "Location Axle");
    link_chassis_ = vec3(n, "Longitudinal Link", "Location Chassis");
    if (bellcrank_) {
      kl_ = vec3(n, "Knuckle", "Location Lower"), ku_ = vec3(n, "Knuckle", "Location Upper");
      kt_ = vec3(n, "Knuckle", "Location Tierod");
      ba_ = vec3(n, "Bellcrank", "Location Axle"), bt_ = vec3(n, "Bellcrank", "Location Tierod");
      ds_ = vec3(n, "Draglink", "Location Steering"), db_ = vec3(n, "Draglink", "Location Bellcrank");
    }
  }
  int unknowns() const { return bellcrank_ ? 9 : 6; }
  static Vec3 side(const Vec3& p, int s) { return s == 0 ? p : mirrored(p); }

  // x: tube translation (3), rotation vector (3), [knuckle angles (2), crank angle]
  ThreeLinkState at(const Eigen::VectorXd& x) const {
    ThreeLinkState st;
    t_ = x.segment<3>(0);
    const Vec3 r = x.segment<3>(3);
    R_ = r.norm() > 0 ? Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix() : Mat3::Identity();
    st.R_tube = R_;
    for (int s = 0; s < 2; ++s) {
      const double steer = bellcrank_ ? x[6 + s] : 0;
      st.steer[s] = steer;
      st.wheel_centre[s] = knuckle_point(s, steer, side(wheel_, s));
      st.spin_axis[s] = knuckle_rotation(s, steer) * R_ * Vec3::UnitY();
    }
    return st;
  }
  Vec3 tube_point(const Vec3& p) const { return com_ + t_ + R_ * (p - com_); }
  Mat3 knuckle_rotation(int s, double steer) const {
    if (!bellcrank_) return Mat3::Identity();
    return Eigen::AngleAxisd(steer, R_ * (side(kl_, s) - side(ku_, s)).normalized()).toRotationMatrix();
  }
  Vec3 knuckle_point(int s, double steer, const Vec3& p) const {
    if (!bellcrank_) return tube_point(p);
    const Vec3 k = tube_point(side(ku_, s));
    return k + knuckle_rotation(s, steer) * (tube_point(p) - k);
  }
  Vec3 crank_point(double angle, const Vec3& p) const {
    const Vec3 c = tube_point(ba_);
    return c + Eigen::AngleAxisd(angle, R_.col(2)) * (tube_point(p) - c);
  }

  // draglink_shift: how far the draglink's steering end has moved
  Eigen::VectorXd residual(const Eigen::VectorXd& x, const std::array<double, 2>& heights,
                           const Vec3& draglink_shift = Vec3::Zero()) const {
    at(x);
    std::vector<double> r;
    const auto keep = [&](const Vec3& a0, const Vec3& a, const Vec3& c) { r.push_back((a - c).norm() - (a0 - c).norm()); };
    // the apex on its circle: in the plane y = const, at its distance from
    // the pivot axis (along y)
    const Vec3 apex = tube_point(apex_);
    r.push_back(apex.y() - apex_.y());
    r.push_back(std::hypot(apex.x() - pivot_.x(), apex.z() - pivot_.z()) -
                std::hypot(apex_.x() - pivot_.x(), apex_.z() - pivot_.z()));
    for (int s = 0; s < 2; ++s) {
      keep(side(link_axle_, s), tube_point(side(link_axle_, s)), side(link_chassis_, s));
      const double steer = bellcrank_ ? x[6 + s] : 0;
      r.push_back(knuckle_point(s, steer, side(wheel_, s)).z() - (wheel_.z() + heights[s]));
    }
    if (bellcrank_) {
      const double crank = x[8];
      for (int s = 0; s < 2; ++s) {
        const Vec3 k = knuckle_point(s, x[6 + s], side(kt_, s)), b = crank_point(crank, side(bt_, s));
        r.push_back((k - b).norm() - (side(kt_, s) - side(bt_, s)).norm());
      }
      r.push_back((crank_point(crank, db_) - (ds_ + draglink_shift)).norm() - (db_ - ds_).norm());
    }
    return Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
  }

  ThreeLinkState solve(const std::array<double, 2>& heights, const Vec3& draglink_shift = Vec3::Zero()) const {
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
  bool bellcrank_;
  Vec3 com_, wheel_, pivot_, apex_, link_axle_, link_chassis_, kl_, ku_, kt_, ba_, bt_, ds_, db_;
  mutable Vec3 t_ = Vec3::Zero();
  mutable Mat3 R_ = Mat3::Identity();
};

// Wheel-centre travel: up 0.06 m, down 0.07 m and back over 1 s.
TimeFunction wave(double sign = 1) {
  return TimeFunction::table(
      Table1D({{0, 0}, {0.1, 0}, {0.35, 0.06 * sign}, {0.7, -0.07 * sign}, {1.0, 0}}));
}

std::vector<const char*> all_files() {
  std::vector<const char*> v(std::begin(kThreeLink), std::end(kThreeLink));
  v.insert(v.end(), std::begin(kBellcrank), std::end(kBellcrank));
  return v;
}

TEST_F(ThreeLinkCorpus, EveryFileValidatesAssemblesAndRunsOneSecond) {
  for (const char* file : all_files()) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();  // every key known
    AxleRig rig;
    rig.build(config, {wave(), wave(-1)});
    if (HasFatalFailure()) return;
    // tube, triangle, two links, two spindles; the bell-crank axle adds two
    // knuckles, two tierods, the crank and the draglink
    const bool crank = config.value().find("Bellcrank") != nullptr;
    EXPECT_EQ(rig.subsystem->built().bodies, crank ? 12 : 6);
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      rig.system.step(2.5e-3);
      worst = std::max(worst, rig.system.position_violation());
    }
    EXPECT_NEAR(rig.system.time(), 1.0, 1e-12);
    EXPECT_LT(worst, 1e-8);
    EXPECT_NEAR(rig.spindle(Side::Left).p_W.z(), test::vec3(config.value(), "Spindle", "COM").z(), 1e-9);
  }
}

// Both wheels together, then in opposite travel: the plugin's wheel centres,
// camber and toe are the reference linkage's, side by side.
TEST_F(ThreeLinkCorpus, WheelTravelFollowsTheLinkageGeometry) {
  for (const char* file : all_files()) {
    for (double sign : {1.0, -1.0}) {
      SCOPED_TRACE(std::string(file) + (sign > 0 ? " together" : " opposite"));
      const LoadedConfig config(test::corpus_dir(), file);
      AxleRig rig;
      const std::vector<double>& levels = test::travel_levels();
      std::vector<std::pair<double, double>> right = {{0, 0}};
      {
        double t = 0.15;
        right.push_back({t, 0});
        for (std::size_t i = 1; i < levels.size(); ++i) {
          right.push_back({t += 0.1, sign * levels[i]});
          right.push_back({t += 0.15, sign * levels[i]});
        }
      }
      rig.build(config, {test::staircase(), TimeFunction::table(Table1D(right))});
      if (HasFatalFailure()) return;
      const ThreeLinkGeometry geometry(config.value());
      const double z0 = test::vec3(config.value(), "Spindle", "COM").z();
      const std::string tube = rig.subsystem->name() + "_axleTube";
      int steps = 0;
      for (std::size_t k = 0; k < levels.size(); ++k) {
        const int end = static_cast<int>(std::lround((0.12 + 0.25 * k) / test::kRigStep));
        for (; steps < end; ++steps) rig.system.step(test::kRigStep);
        SCOPED_TRACE("wheel travel " + std::to_string(levels[k]) + " m");
        const double zl = rig.spindle(Side::Left).p_W.z() - z0, zr = rig.spindle(Side::Right).p_W.z() - z0;
        EXPECT_NEAR(zl, levels[k], 1e-9);
        EXPECT_NEAR(zr, sign * levels[k], 1e-9);
        const ThreeLinkState ref = geometry.solve({zl, zr});
        for (Side s : {Side::Left, Side::Right}) {
          const int i = static_cast<int>(s);
          const BodyKinematics& sp = rig.spindle(s);
          EXPECT_LT((sp.p_W - ref.wheel_centre[i]).norm(), 1e-6) << i;
          EXPECT_NEAR(test::camber(sp.R_WB.col(1), s), test::camber(ref.spin_axis[i], s), 1e-6) << i;
          EXPECT_NEAR(test::toe(sp.R_WB.col(1), s), test::toe(ref.spin_axis[i], s), 1e-6) << i;
        }
        EXPECT_LT((rig.body(tube).R_WB - ref.R_tube).norm(), 1e-6);
      }
    }
  }
}

// The unsteered axle is symmetric: in equal travel the right wheel's camber
// and toe equal the left's (each positive outward / inward) to 1e-6 rad over
// the whole travel, and its centre is the left's mirror image.
TEST_F(ThreeLinkCorpus, TheUnsteeredAxleMirrorsLeftAndRight) {
  for (const char* file : kThreeLink) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    AxleRig rig;
    rig.build(config, {wave(), wave()});
    if (HasFatalFailure()) return;
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      rig.system.step(2.5e-3);
      const Vec3 al = rig.spindle(Side::Left).R_WB.col(1), ar = rig.spindle(Side::Right).R_WB.col(1);
      worst = std::max(worst, std::abs(test::camber(al, Side::Left) - test::camber(ar, Side::Right)));
      worst = std::max(worst, std::abs(test::toe(al, Side::Left) - test::toe(ar, Side::Right)));
      worst = std::max(worst, (rig.spindle(Side::Right).p_W - mirrored(rig.spindle(Side::Left).p_W)).norm());
    }
    EXPECT_LT(worst, 1e-6);
  }
}

// Opposite travel: the spindles turn with the tube, so each wheel's camber is
// the axle's roll, the angle of the line between the wheel centres
// (atan(dz / track), left top inward as the left rises).
TEST_F(ThreeLinkCorpus, OppositeTravelCambersTheWheelsByTheRoll) {
  for (const char* file : kThreeLink) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    AxleRig rig;
    const double h = 0.05;
    rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.2, h}, {0.5, h}})),
                       TimeFunction::table(Table1D({{0, 0}, {0.2, -h}, {0.5, -h}}))});
    if (HasFatalFailure()) return;
    for (int i = 0; i < 160; ++i) rig.system.step(2.5e-3);
    const Vec3 l = rig.spindle(Side::Left).p_W, r = rig.spindle(Side::Right).p_W;
    const double roll = std::asin((l.z() - r.z()) / (l - r).norm());
    const double track = 2 * test::vec3(config.value(), "Spindle", "COM").y();
    EXPECT_NEAR(roll, std::asin(2 * h / track), 1e-9);  // the centres stay a track apart
    EXPECT_NEAR(test::camber(rig.spindle(Side::Left).R_WB.col(1), Side::Left), -roll, 1e-9);
    EXPECT_NEAR(test::camber(rig.spindle(Side::Right).R_WB.col(1), Side::Right), roll, 1e-9);
  }
}

// The MAN files' spring and shock are curves with Chrono's stops: the law
// equals the file's table interpolated by hand (tension vs extension from the
// free length, vs rate), plus Chrono's ADAMS stop table by hand (1000 N at
// 10 mm past a stop, 2500 N at 20 mm) beyond "Minimum Length" / "Maximum
// Length".
TEST_F(ThreeLinkCorpus, SpringAndShockCurvesWithChronosStops) {
  const LoadedConfig config(test::corpus_dir(), "MAN_Kat1/suspension/MAN_5t_FrontSolidThreeLinkAxle.json");
  const ConfigValue& spring = *config.value().find("Spring");
  const ConfigValue& shock = *config.value().find("Shock");
  const plugins::axle::ChronoTsdaParams k = plugins::axle::read_chrono_tsda(spring, "Location Axle", true, false);
  const plugins::axle::ChronoTsdaParams c = plugins::axle::read_chrono_tsda(shock, "Location Axle", false, true);
  // between the stops (0.38 .. 0.649925 m): the curve alone; -29182.584 N at
  // 0.5 m by hand from the rows at -0.2 and -0.1 m
  EXPECT_NEAR(plugins::axle::evaluate(k, 0.5, 0).tension, -29182.584, 1e-6);
  EXPECT_NEAR(plugins::axle::evaluate(k, 0.45, 0).tension, test::spring_tension(spring, 0.45), 1e-6);
  // 10 mm into the bump stop: 1000 N more pushing apart
  EXPECT_NEAR(plugins::axle::evaluate(k, 0.37, 0).tension, test::spring_tension(spring, 0.37) - 1000, 1e-6);
  // 10.075 mm past the rebound stop: 1000 + 0.0075 * 1500 N pulling together
  EXPECT_NEAR(plugins::axle::evaluate(k, 0.66, 0).tension, test::spring_tension(spring, 0.66) + 1011.25, 1e-6);
  // the shock's curve: 8387.72 N at 0.15 m/s, -7429.745 N at -0.25 m/s
  EXPECT_NEAR(plugins::axle::evaluate(c, 0.5, 0.15).tension, 8387.72, 1e-6);
  EXPECT_NEAR(plugins::axle::evaluate(c, 0.5, -0.25).tension, -7429.745, 1e-6);
  // held at the table's ends beyond it
  EXPECT_NEAR(plugins::axle::evaluate(c, 0.5, 3.0).tension, 17082.3, 1e-6);
}

// Steering through Chrono's MAN 5t RotaryArm: wherever the arm carries the
// draglink's steering end (followed as a point of the steering link), the
// knuckles turn as the linkage reference gives for that end (both wheel
// centres held at design height), and the two tierods turn both wheels the
// same way.
TEST_F(ThreeLinkCorpus, TheRotaryArmSteersTheKnucklesAsTheLinkageGives) {
  const LoadedConfig axle(test::corpus_dir(), kFront);
  const LoadedConfig arm(test::corpus_dir(), "MAN_Kat1/steering/MAN_5t_RotaryArm.json");
  for (double input : {1.0, -1.0, 0.5}) {
    SCOPED_TRACE("input " + std::to_string(input));
    AxleRig rig;
    rig.build(axle, {TimeFunction::constant(0), TimeFunction::constant(0)}, &arm);
    if (HasFatalFailure()) return;
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    const BodyId link = static_cast<SteeringSubsystem&>(*rig.steering).steering_link();
    const Vec3 ds = test::vec3(axle.value(), "Draglink", "Location Steering");
    const Vec3 ds_L = rig.system.body(link).R_WB.transpose() * (ds - rig.system.body(link).p_W);
    rig.run(0.6, 1e-3, [&](double t) { return input * std::min(1.0, t / 0.4); });
    const Vec3 shift = rig.system.body(link).point_W(ds_L) - ds;
    EXPECT_GT(shift.norm(), 0.01);  // the arm has moved the draglink's end
    const ThreeLinkState ref = ThreeLinkGeometry(axle.value()).solve({0.0, 0.0}, shift);
    for (Side s : {Side::Left, Side::Right}) {
      const int i = static_cast<int>(s);
      const Vec3 a = rig.spindle(s).R_WB.col(1);
      EXPECT_NEAR(test::toe(a, s), test::toe(ref.spin_axis[i], s), 1e-6) << i;
      EXPECT_NEAR(test::camber(a, s), test::camber(ref.spin_axis[i], s), 1e-6) << i;
      EXPECT_LT((rig.spindle(s).p_W - ref.wheel_centre[i]).norm(), 1e-6) << i;
    }
    EXPECT_GT(ref.steer[0] * ref.steer[1], 0);
    EXPECT_GT(std::abs(ref.steer[0]), 0.05);
    std::printf("input %+.1f: draglink end moved %.4f m, knuckles L %+.4f R %+.4f rad\n", input, shift.norm(),
                ref.steer[0], ref.steer[1]);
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


TEST_F(ThreeLinkCorpus, ALinkWithoutLengthNamesFileAndKey) {
  // the longitudinal link's chassis end moved onto its axle end
  const std::string m = refusal(corpus_with(kRear, "[ 1.139, 0.400, 0.100 ]", "[ 0.115, 0.688, -0.090 ]"));
  EXPECT_EQ(m.rfind("bad_axle.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Longitudinal Link/Location Chassis: coincides with /Longitudinal Link/Location Axle"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension SolidThreeLinkAxle]"), std::string::npos) << m;
}

TEST_F(ThreeLinkCorpus, ATriangleApexOnItsPivotAxisIsRefused) {
  const std::string m = refusal(corpus_with(kRear, "[ 0.000, 0.000, 0.260 ]", "[ -0.762, 0.000, 0.100 ]"));
  EXPECT_NE(m.find("/Triangular Link/Location Axle: lies on the triangular link's pivot axis"), std::string::npos)
      << m;
}

TEST_F(ThreeLinkCorpus, ACoincidentKingpinOrTierodIsRefused) {
  std::string m = refusal(corpus_with(kFront, "[ 0.000, 0.853748866, -0.10 ]", "[ 0.000, 0.836251134, 0.10 ]"));
  EXPECT_NE(m.find("/Knuckle/Location Lower: coincides with /Knuckle/Location Upper"), std::string::npos) << m;
  EXPECT_NE(m.find("[Suspension SolidBellcrankThreeLinkAxle]"), std::string::npos) << m;
  m = refusal(corpus_with(kFront, "[ -0.273, 0.042, 0.153 ]", "[ -0.236, 0.800, 0.153 ]"));
  EXPECT_NE(m.find("coincides with /Knuckle/Location Tierod"), std::string::npos) << m;
}

TEST_F(ThreeLinkCorpus, AWheelOnTheCentrePlaneIsRefused) {
  const std::string m = refusal(corpus_with(kRear, "[ 0, 1.035, 0 ]", "[ 0, 0, 0 ]"));
  EXPECT_NE(m.find("/Spindle/COM: expected a left-side point (y > 0 m)"), std::string::npos) << m;
}

// The corpus files with a spindle of zero moments validate and build: the
// wheel added to the spindle (as Chrono's ChWheel::Initialize adds its mass
// and inertia) completes the body; without it the kernel refuses the spindle
// by name before the first step.
TEST_F(ThreeLinkCorpus, TheMtvSpindlesWithoutInertiaNeedTheirWheel) {
  for (const char* file : kZeroInertia) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    for (bool wheel : {true, false}) {
      SubsystemPtr axle = test::registry().instantiate(config.node(), {}, config.data(), d);
      ASSERT_TRUE(axle) << d.to_string();
      System system;
      BodySpec c;
      c.name = "chassis";
      c.mass = 1000;
      c.inertia_B = Mat3::Identity() * 100;
      c.fixed = true;
      BuildContext ctx{system};
      ctx.attach_to = ctx.chassis = system.add_body(c);
      const Status st = axle->initialize(ctx);
      ASSERT_TRUE(st.ok) << st.message;
      const auto& s = static_cast<const SuspensionSubsystem&>(*axle);
      // Chrono's FMTV wheel: 30 kg, [0.6, 0.63, 0.6] kg m^2
      if (wheel)
        for (Side side : {Side::Left, Side::Right})
          system.add_body_mass(s.spindle(side), 30, Vec3(0.6, 0.63, 0.6).asDiagonal());
      if (wheel) {
        EXPECT_NO_THROW(system.finalize());
        // the sum, by hand: [0.6, 1.035 + 0.63, 0.6]
        EXPECT_NEAR(system.body_inertia(s.spindle(Side::Left))(1, 1), 1.665, 1e-12);
      } else {
        try {
          system.finalize();
          ADD_FAILURE() << "a spindle without inertia about x and z was accepted";
        } catch (const ModelError& e) {
          const std::string m = e.what();
          EXPECT_NE(m.find("_spindle_L': inertia with the masses added to it must be positive definite"),
                    std::string::npos)
              << m;
        }
      }
    }
  }
}

// Chrono's SolidThreeLinkAxle cannot be steered: given a steering link, it
// refuses at build time, before any step.
TEST_F(ThreeLinkCorpus, TheUnsteeredAxleRefusesASteering) {
  const LoadedConfig config(test::corpus_dir(), kRear);
  const LoadedConfig arm(test::corpus_dir(), "MAN_Kat1/steering/MAN_5t_RotaryArm.json");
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
