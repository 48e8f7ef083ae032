// Suspensions on a push bar's ball joint, DeDionAxle, ToeBarDeDionAxle,
// PushPipeAxle and ToeBarPushPipeAxle: every corpus file that names them
// validates with every key known, assembles (joint equations within 1e-9)
// and runs 1 s of wheel travel.  Their lateral guides (a Watt linkage, a
// Panhard rod) are one-sided, so the wheels' toe and camber are checked side
// by side against an independent solution of the geometry from the file's
// points (the tube turning about the ball joint, the Watt centre link about
// the tube's x, the knuckles about their kingpins; Newton on the side
// links', Panhard rod's, draglink's and toe bar's lengths and the wheel
// centres' heights), over parallel and opposite travel; the vertical rate
// per wheel is the spring rate times the squared motion ratio by hand (the
// tube pitching about the ball joint); on the Duro and the UAZBUS the
// RotaryArm steers the toe-bar axles to the wheel angles the arm geometry
// gives by hand (the Duro's draglink drives the right knuckle); the
// DeDionAxle and PushPipeAxle cannot be steered; a Watt side link or a
// Panhard rod of no length is refused naming file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "axle_test_util.h"
#include "steering/steering_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;
using test::mirrored;
using test::vec3;

constexpr const char* kDeDionFiles[] = {"duro/suspension/duro_dedion_axle.json", "generic/suspension/DeDionAxle.json"};
constexpr const char* kToeBarFiles[] = {"duro/suspension/duro_toebar_dedion.json",
                                        "generic/suspension/ToeBarDeDionAxle.json"};
constexpr const char* kPushPipeFile = "uaz/suspension/UAZBUS_RearPushPipeAxle.json";
constexpr const char* kToeBarPushPipeFile = "uaz/suspension/UAZBUS_FrontPushPipeAxle.json";

class BallAxleCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

Vec3 rotated(const Vec3& p, const Vec3& at, const Mat3& R) { return at + R * (p - at); }
Mat3 rotation(const Vec3& r) {
  return r.norm() > 0 ? Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix() : Mat3::Identity();
}

// The reference geometry.  Unknowns: the tube's rotation vector about the
// ball joint (3), with a Watt linkage its centre link's angle about the
// tube's x (1) and, with knuckles, the two knuckles' angles about their
// kingpins (2).
class BallAxleGeometry {
 public:
  BallAxleGeometry(const ConfigValue& n, bool chrono_pivot)
      : n_(n), toe_bar_(n.find("Knuckle") != nullptr), watt_(n.find("Watt Mechanism") != nullptr) {
    ball_ = vec3(n, "Axle Tube", "Location Connector Chassis");
    wheel_ = vec3(n, "Spindle", "COM");
    if (watt_) {
      lc_ = vec3(n, "Watt Mechanism", "Location Left Link to Center");
      rc_ = vec3(n, "Watt Mechanism", "Location Right Link to Center");
      lch_ = vec3(n, "Watt Mechanism", "Location Left Link to Chassis");
      rch_ = vec3(n, "Watt Mechanism", "Location Right Link to Chassis");
      pivot_ = chrono_pivot ? Vec3(lc_ + rc_ / 2) : Vec3((lc_ + rc_) / 2);
    } else {
      lc_ = vec3(n, "Panhard Rod", "Location Connector Axle");
      lch_ = vec3(n, "Panhard Rod", "Location Connector Chassis");
    }
    if (toe_bar_) {
      ku_ = vec3(n, "Knuckle", "Location Upper");
      kl_ = vec3(n, "Knuckle", "Location Lower");
      kd_ = vec3(n, "Knuckle", "Location Draglink");
      tk_ = vec3(n, "Tierod", "Location Knuckle");
      dc_ = vec3(n, "Draglink", "Location Chassis");
    }
  }
  int unknowns() const { return k0() + (toe_bar_ ? 2 : 0); }
  int k0() const { return watt_ ? 4 : 3; }  // the first knuckle angle's index

  struct State {
    Mat3 R_tube, R_side[2];  // the spindles' rotations from design
    Vec3 wheel[2];
  };
  State at(const Eigen::VectorXd& x) const {
    State st;
    st.R_tube = rotation(x.segment<3>(0));
    for (int s = 0; s < 2; ++s) {
      st.R_side[s] = st.R_tube;
      Vec3 w = tube(st, side(wheel_, s));
      if (toe_bar_) {
        const Mat3 K = knuckle(st, s, x[k0() + s]);
        w = tube(st, side(ku_, s)) + K * (w - tube(st, side(ku_, s)));
        st.R_side[s] = K * st.R_tube;
      }
      st.wheel[s] = w;
    }
    return st;
  }
  std::vector<double> residual(const Eigen::VectorXd& x, const std::array<double, 2>& heights) const {
    const State st = at(x);
    std::vector<double> r;
    if (watt_) {
      const Vec3 p_W = tube(st, pivot_);
      const Mat3 C = Eigen::AngleAxisd(x[3], st.R_tube.col(0)).toRotationMatrix();
      for (const auto& [c, ch] : {std::pair{lc_, lch_}, std::pair{rc_, rch_}})
        r.push_back((rotated(tube(st, c), p_W, C) - ch).norm() - (c - ch).norm());
    } else {
      r.push_back((tube(st, lc_) - lch_).norm() - (lc_ - lch_).norm());  // the Panhard rod
    }
    for (int s = 0; s < 2; ++s) r.push_back(st.wheel[s].z() - wheel_.z() - heights[s]);
    if (toe_bar_) {
      // the draglink's knuckle point is where the file puts it: on the right
      // knuckle when its y is negative
      const int ds = kd_.y() < 0 ? 1 : 0;
      const Vec3 kd_now = knuckle_point(st, ds, x[k0() + ds], kd_);
      r.push_back((kd_now - dc_).norm() - (kd_ - dc_).norm());
      const Vec3 tl = knuckle_point(st, 0, x[k0()], tk_), tr = knuckle_point(st, 1, x[k0() + 1], mirrored(tk_));
      r.push_back((tl - tr).norm() - 2 * tk_.y());
    }
    return r;
  }
  State solve(const std::array<double, 2>& heights) const {
    const int m = unknowns();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m);
    const auto F = [&](const Eigen::VectorXd& y) {
      const std::vector<double> r = residual(y, heights);
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.data(), r.size()));
    };
    Eigen::VectorXd r = F(x);
    for (int it = 0; it < 60 && r.norm() > 1e-14; ++it) {
      Eigen::MatrixXd J(r.size(), m);
      for (int j = 0; j < m; ++j) {
        Eigen::VectorXd dx = Eigen::VectorXd::Zero(m);
        dx[j] = 1e-7;
        J.col(j) = (F(x + dx) - F(x - dx)) / 2e-7;
      }
      x -= J.fullPivLu().solve(r);
      r = F(x);
    }
    EXPECT_LT(r.norm(), 1e-11) << "reference geometry did not converge";
    return at(x);
  }

 private:
  static Vec3 side(const Vec3& p, int s) { return s == 0 ? p : mirrored(p); }
  Vec3 tube(const State& st, const Vec3& p) const { return rotated(p, ball_, st.R_tube); }
  Mat3 knuckle(const State& st, int s, double angle) const {
    const Vec3 a = st.R_tube * (side(kl_, s) - side(ku_, s)).normalized();
    return Eigen::AngleAxisd(angle, a).toRotationMatrix();
  }
  Vec3 knuckle_point(const State& st, int s, double angle, const Vec3& p) const {
    const Vec3 k = tube(st, side(ku_, s));
    return k + knuckle(st, s, angle) * (tube(st, p) - k);
  }
  const ConfigValue& n_;
  bool toe_bar_, watt_;
  Vec3 ball_, wheel_, lc_, rc_, lch_, rch_, pivot_, ku_, kl_, kd_, tk_, dc_;
};

void validates(const LoadedConfig& config) {
  ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
  EXPECT_TRUE(d.empty()) << d.to_string();
}

// Runs the rig through `left(t)`, `right(t)` and compares each wheel's toe
// and camber with the reference at every 10th step.
void follows_reference(const char* file, bool chrono_pivot, int bodies,
                       const std::filesystem::path& folder = test::corpus_dir()) {
  SCOPED_TRACE(file);
  const LoadedConfig config(folder, file);
  validates(config);
  const auto left = [] { return TimeFunction::table(Table1D({{0, 0}, {0.3, 0.04}, {0.7, -0.04}, {1.0, 0}})); };
  const auto right = [] { return TimeFunction::table(Table1D({{0, 0}, {0.3, 0.04}, {0.7, 0.04}, {1.0, -0.03}})); };
  AxleRig rig;
  rig.build(config, {left(), right()});
  if (::testing::Test::HasFatalFailure()) return;
  EXPECT_EQ(rig.subsystem->built().bodies, bodies);
  EXPECT_LT(rig.system.position_violation(), 1e-9);
  const BallAxleGeometry ref(config.value(), chrono_pivot);
  const TimeFunction l = left(), r = right();
  double worst = 0, worst_angle = 0, moved = 0;
  for (int i = 1; i <= 400; ++i) {
    rig.system.step(2.5e-3);
    worst = std::max(worst, rig.system.position_violation());
    if (i % 10) continue;
    const double t = rig.system.time();
    const auto st = ref.solve({l.value(t), r.value(t)});
    for (Side s : {Side::Left, Side::Right}) {
      const int k = static_cast<int>(s);
      const Vec3 axis = rig.spindle(s).R_WB.col(1);
      const Vec3 ref_axis = st.R_side[k] * Vec3::UnitY();
      worst_angle = std::max({worst_angle, std::abs(test::camber(axis, s) - test::camber(ref_axis, s)),
                              std::abs(test::toe(axis, s) - test::toe(ref_axis, s))});
      moved = std::max(moved, std::abs(test::camber(ref_axis, s)));
      EXPECT_NEAR((rig.spindle(s).p_W - st.wheel[k]).norm(), 0, 1e-6);
    }
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(worst_angle, 1e-6);
  EXPECT_GT(moved, 0.02);  // the opposite travel rolled the axle
  std::printf("%s: worst toe/camber difference from the reference %.2e rad (camber up to %.3f rad)\n", file,
              worst_angle, moved);
}

TEST_F(BallAxleCorpus, DeDionFilesAssembleRunAndFollowTheReferenceGeometry) {
  // tube, Watt centre and side links, 2 spindles
  for (const char* f : kDeDionFiles) follows_reference(f, true, 6);
}

// Motive's opt-in "Watt Pivot At Midpoint" moves the centre link's pivot
// (and the reference with it): the wheels follow the midpoint geometry, and
// not Chrono's.
TEST_F(BallAxleCorpus, TheOptInWattPivotAtMidpointMovesThePivot) {
  std::ifstream in(test::corpus_dir() / kDeDionFiles[0]);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find('{');
  text.insert(at + 1, "\n  \"Watt Pivot At Midpoint\": true,");
  test::TempFolder dir;
  dir.write("midpoint_dedion.json", text);
  follows_reference("midpoint_dedion.json", false, 6, dir.path());
  // the two pivots give different axles in opposite travel
  const LoadedConfig config(dir.path(), "midpoint_dedion.json");
  const auto a = BallAxleGeometry(config.value(), true).solve({0.04, -0.04});
  const auto b = BallAxleGeometry(config.value(), false).solve({0.04, -0.04});
  EXPECT_GT((a.R_side[0] * Vec3::UnitY() - b.R_side[0] * Vec3::UnitY()).norm(), 1e-4);
}

TEST_F(BallAxleCorpus, ToeBarDeDionFilesAssembleRunAndFollowTheReferenceGeometry) {
  // the above, 2 knuckles, toe bar, draglink
  for (const char* f : kToeBarFiles) follows_reference(f, false, 10);
}

TEST_F(BallAxleCorpus, PushPipeFilesAssembleRunAndFollowTheReferenceGeometry) {
  // tube, Panhard rod, 2 spindles; with the toe bar 2 knuckles, toe bar,
  // draglink more
  follows_reference(kPushPipeFile, false, 4);
  follows_reference(kToeBarPushPipeFile, false, 8);
}

// Parallel travel of +-10 mm: the load on a wheel changes by k (dl/dz)^2 per
// metre, dl/dz the spring's stretch per wheel travel with the tube pitching
// about the ball joint (the Watt linkage and the steering adding none).
TEST_F(BallAxleCorpus, VerticalRateIsTheSpringRateTimesTheMotionRatioSquared) {
  for (const char* file : {kDeDionFiles[0], kToeBarFiles[0], kPushPipeFile, kToeBarPushPipeFile}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    const ConfigValue& n = config.value();
    const auto levels = [] {
      return TimeFunction::table(Table1D({{0, 0}, {0.1, -0.01}, {0.4, -0.01}, {0.5, 0.01}, {0.8, 0.01}}));
    };
    AxleRig rig;
    rig.build(config, {levels(), levels()});
    if (HasFatalFailure()) return;
    double load[2];
    for (int j = 0; j < 2; ++j) {
      while (rig.system.time() < (j ? 0.78 : 0.38) - 1e-12) rig.system.step(2.5e-3);
      load[j] = rig.system.reaction(*rig.plane[0]).force_W.z();
    }
    const Vec3 c = vec3(n, "Axle Tube", "Location Connector Chassis"), w = vec3(n, "Spindle", "COM");
    const Vec3 sc = vec3(n, "Spring", "Location Chassis"), sa = vec3(n, "Spring", "Location Axle");
    // pitch about y through the ball joint: a point p moves by y x (p - c)
    const auto velocity = [&](const Vec3& p) { return Vec3(Vec3::UnitY().cross(p - c)); };
    const double ratio = (sa - sc).normalized().dot(velocity(sa)) / velocity(w).z();
    const double k = n.find("Spring")->find("Spring Coefficient")->number;
    const double expected = k * ratio * ratio;
    const double rate = std::abs(load[1] - load[0]) / 0.02;
    EXPECT_NEAR(rate, expected, 0.02 * expected);
    std::printf("%s: rate %.0f N/m, by hand %.0f N/m (k %.0f, motion ratio %.4f)\n", file, rate, expected, k, ratio);
  }
}

// p turned by `angle` about the unit axis through `at`.
Vec3 turned(const Vec3& p, const Vec3& at, const Vec3& axis, double angle) {
  return at + Eigen::AngleAxisd(angle, axis) * (p - at);
}

// The root of f near 0 (Newton, numerical slope).
double root(const std::function<double(double)>& f) {
  double x = 0;
  for (int i = 0; i < 50 && std::abs(f(x)) > 1e-15; ++i) x -= f(x) / ((f(x + 1e-7) - f(x - 1e-7)) / 2e-7);
  EXPECT_LT(std::abs(f(x)), 1e-12);
  return x;
}

// The wheels' steer angles (left, right) for a steering input by hand from
// the two files (both frames at the vehicle's origin, as the vehicle files
// put them): the arm turned by minus the input times its maximum angle; the
// knuckle the draglink drives (the right one when its point's y is negative)
// turned about its kingpin until the draglink has its length again, the
// other until the toe bar has.
std::pair<double, double> by_hand(const ConfigValue& axle, const ConfigValue& arm, double input) {
  const Vec3 c = vec3(arm, "Pitman Arm", "Point of Rotation");
  const Vec3 axis = vec3(arm, "Pitman Arm", "Axis of Rotation").normalized();
  const double max_angle = arm.find("Pitman Arm")->find("Maximum Angle (deg)")->number * test::kDeg;
  const Vec3 dc = vec3(axle, "Draglink", "Location Chassis");
  const Vec3 dc_now = turned(dc, c, axis, -input * max_angle);
  const Vec3 kd = vec3(axle, "Knuckle", "Location Draglink"), tk = vec3(axle, "Tierod", "Location Knuckle");
  const int driven = kd.y() < 0 ? 1 : 0;
  Vec3 ku[2], a[2], t[2];
  ku[0] = vec3(axle, "Knuckle", "Location Upper"), ku[1] = mirrored(ku[0]);
  a[0] = (vec3(axle, "Knuckle", "Location Lower") - ku[0]).normalized();
  a[1] = (mirrored(vec3(axle, "Knuckle", "Location Lower")) - ku[1]).normalized();
  t[0] = tk, t[1] = mirrored(tk);
  const double draglink = (dc - kd).norm(), toe_bar = (t[0] - t[1]).norm();
  double angle[2];
  const int d = driven, o = 1 - driven;
  angle[d] = root([&](double x) { return (dc_now - turned(kd, ku[d], a[d], x)).norm() - draglink; });
  const Vec3 t_d = turned(t[d], ku[d], a[d], angle[d]);
  angle[o] = root([&](double x) { return (t_d - turned(t[o], ku[o], a[o], x)).norm() - toe_bar; });
  return {test::steer_angle(Eigen::AngleAxisd(angle[0], a[0]) * Vec3::UnitY()),
          test::steer_angle(Eigen::AngleAxisd(angle[1], a[1]) * Vec3::UnitY())};
}

TEST_F(BallAxleCorpus, TheRotaryArmsSteerTheToeBarAxlesAsTheArmGeometryGivesByHand) {
  for (const auto& [suspension, steering] :
       {std::pair{kToeBarFiles[0], "duro/steering/duro_steering.json"},
        std::pair{kToeBarPushPipeFile, "uaz/steering/UAZBUS_RotaryArm.json"}}) {
    for (double input : {1.0, -1.0, 0.5}) {
      SCOPED_TRACE(std::string(suspension) + ", input " + std::to_string(input));
      const LoadedConfig axle(test::corpus_dir(), suspension), arm(test::corpus_dir(), steering);
      Diagnostics d;
      const SubsystemPtr st = test::registry().instantiate(arm.node(), {}, arm.data(), d);
      const SubsystemPtr su = test::registry().instantiate(axle.node(), {}, axle.data(), d);
      ASSERT_TRUE(st && su) << d.to_string();
      System system;
      system.set_gravity(Vec3::Zero());
      BodySpec c;
      c.name = "chassis";
      c.fixed = true;
      const BodyId chassis = system.add_body(c);
      BuildContext sc{system};
      sc.attach_to = sc.chassis = chassis;
      ASSERT_TRUE(st->initialize(sc).ok);
      BuildContext ac{system};
      ac.attach_to = ac.chassis = chassis;
      ac.steering_link = static_cast<SteeringSubsystem&>(*st).steering_link();
      const Status built = su->initialize(ac);
      ASSERT_TRUE(built.ok) << built.message;
      // the axle held: its centre's height and its roll
      const BodyId tube = *system.find_body(su->name() + "_axleTube");
      int k = 0;
      for (const Vec3& p : {system.body(tube).p_W, Vec3(system.body(tube).p_W + Vec3(0, 0.5, 0))}) {
        Frame f;
        f.origin_W = p;
        system.add_point_on_plane("hold" + std::to_string(k++), chassis, tube, f);
      }
      system.finalize();
      EXPECT_LT(system.position_violation(), 1e-9);
      while (system.time() < 0.6 - 1e-12) {
        DriverInputs in;
        in.steering = input * std::min(1.0, system.time() / 0.4);
        ASSERT_TRUE(st->synchronize(system.time(), in).ok);
        system.step(1e-3);
      }
      auto& s = static_cast<SuspensionSubsystem&>(*su);
      const double left = test::steer_angle(system.body(s.spindle(Side::Left)).R_WB.col(1));
      const double right = test::steer_angle(system.body(s.spindle(Side::Right)).R_WB.col(1));
      const auto [hand_left, hand_right] = by_hand(axle.value(), arm.value(), input);
      EXPECT_NEAR(left, hand_left, 1e-6);
      EXPECT_NEAR(right, hand_right, 1e-6);
      EXPECT_GT(std::abs(hand_left), 0.05 * std::abs(input));
      // ISO 8855: a positive input turns both wheels left
      EXPECT_GT(left * input, 0);
      EXPECT_GT(right * input, 0);
      std::printf("%s input %+.1f: wheels L %+.4f R %+.4f rad (by hand %+.4f %+.4f)\n", suspension, input, left, right,
                  hand_left, hand_right);
    }
  }
}

TEST_F(BallAxleCorpus, DeDionAndPushPipeAxlesRefuseASteeringLink) {
  for (const char* file : {kDeDionFiles[0], kPushPipeFile}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    const LoadedConfig steering(test::corpus_dir(), "duro/steering/duro_steering.json");
    Diagnostics d;
    SubsystemPtr su = test::registry().instantiate(config.node(), {}, config.data(), d);
    SubsystemPtr st = test::registry().instantiate(steering.node(), {}, steering.data(), d);
    ASSERT_TRUE(su && st) << d.to_string();
    System system;
    BodySpec c;
    c.name = "chassis";
    c.fixed = true;
    const BodyId chassis = system.add_body(c);
    BuildContext sc{system};
    sc.attach_to = sc.chassis = chassis;
    ASSERT_TRUE(st->initialize(sc).ok);
    BuildContext ac{system};
    ac.attach_to = ac.chassis = chassis;
    ac.steering_link = static_cast<SteeringSubsystem&>(*st).steering_link();
    const Status built = su->initialize(ac);
    EXPECT_FALSE(built.ok);
    EXPECT_NE(built.message.find("cannot be steered"), std::string::npos) << built.message;
  }
}

TEST_F(BallAxleCorpus, AWattSideLinkOfNoLengthIsRefusedNamingFileAndKey) {
  std::ifstream in(test::corpus_dir() / kDeDionFiles[0]);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string chassis_end = "[-0.2, 0.44, 0.05]";
  const std::size_t at = text.find(chassis_end);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, chassis_end.size(), "[-0.2, 0.0, 0.05]");
  test::TempFolder dir;
  dir.write("bad_dedion.json", text);
  const LoadedConfig config(dir.path(), "bad_dedion.json");
  Diagnostics d;
  EXPECT_FALSE(test::registry().instantiate(config.node(), {}, config.data(), d));
  const std::string m = d.to_string();
  EXPECT_EQ(m.rfind("bad_dedion.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Watt Mechanism/Location Right Link to Chassis: coincides with /Watt Mechanism/Location Right "
                   "Link to Center"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension DeDionAxle]"), std::string::npos) << m;
}

TEST_F(BallAxleCorpus, APanhardRodOfNoLengthIsRefusedNamingFileAndKey) {
  std::ifstream in(test::corpus_dir() / kToeBarPushPipeFile);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string axle_end = "[0.1, -0.5, 0]";
  const std::size_t at = text.find(axle_end);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, axle_end.size(), "[0.1, 0.5, 0]");
  test::TempFolder dir;
  dir.write("bad_push_pipe.json", text);
  const LoadedConfig config(dir.path(), "bad_push_pipe.json");
  Diagnostics d;
  EXPECT_FALSE(test::registry().instantiate(config.node(), {}, config.data(), d));
  const std::string m = d.to_string();
  EXPECT_EQ(m.rfind("bad_push_pipe.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Panhard Rod/Location Connector Axle: coincides with /Panhard Rod/Location Connector Chassis"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension ToeBarPushPipeAxle]"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
