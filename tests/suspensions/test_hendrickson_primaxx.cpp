// Suspension HendricksonPRIMAXX: the corpus file validates with every key
// known, builds on a rig with its joint equations satisfied at assembly and
// runs 1 s of wheel travel; the housing heaves on the two planar four-bars
// (torque rod, lower beam) and cannot roll, so driving the left wheel moves
// the right one the same and both mirror each other in camber and toe; the
// wheel centre, camber and toe follow an independent four-bar solution from
// the file's hardpoints; the transverse beam stays on the lower beams; the
// vertical rate, damping and preload at the wheel are the file's spring,
// damper and preloads through the motion ratios of the instant centre by
// hand; a rack steers the knuckles as the tierods give; a tierod body
// (Chrono's UseTierodBodies) moves as the distance constraint; bad
// hardpoints and laws are config errors naming file and key.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "axle_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;
using test::TempFolder;

constexpr const char* kFile = "generic/suspension/HendricksonPRIMAXX.json";

class PrimaxxCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

double number(const ConfigValue& v, const std::string& object, const std::string& key) {
  return v.find(object)->find(key)->number;
}

// Chrono's file with values replaced (each the first match).
std::string file_with(const std::vector<std::pair<std::string, std::string>>& replacements) {
  std::ifstream in(test::corpus_dir() / kFile);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const auto& [key, replacement] : replacements) {
    const std::size_t at = text.find(key);
    EXPECT_NE(at, std::string::npos) << key;
    if (at != std::string::npos) text.replace(at, key.size(), replacement);
  }
  return text;
}
std::string file_with(const std::string& key, const std::string& replacement) {
  return file_with({{key, replacement}});
}

// ---- the reference: the left four-bar and knuckle from the hardpoints ------
// The housing moves in the x-z plane (translation dx, dz, pitch b about y
// through its centre); the torque rod and lower beam keep their lengths to
// their chassis points, the wheel centre is at the requested height, and the
// knuckle turns about the kingpin (carried by the housing) by the angle that
// keeps the tierod's length to its fixed chassis point.
struct PrimaxxState {
  Eigen::Vector3d housing;  // dx, dz (m), pitch (rad)
  Vec3 wheel_centre, spin_axis;
  Mat3 R_housing;
  Vec3 housing_point(const Vec3& p0, const Vec3& c0, const Vec3& d) const { return c0 + d + R_housing * (p0 - c0); }
};

class PrimaxxGeometry {
 public:
  // One side's four-bar and knuckle (the right: every point mirrored), the
  // tierod's chassis end moved by `tierod_shift` (a rack's travel).
  explicit PrimaxxGeometry(const ConfigValue& v, Side s = Side::Left, const Vec3& tierod_shift = Vec3::Zero()) {
    const auto pt = [&](const char* object, const char* key) {
      const Vec3 p = test::vec3(v, object, key);
      return s == Side::Left ? p : test::mirrored(p);
    };
    c0_ = test::vec3(v, "Axle Housing", "COM");
    trc_ = pt("Torque Rod", "Chassis Attachment Point");
    tra_ = pt("Torque Rod", "Axle Housing Attachment Point");
    lbc_ = pt("Lower Beam", "Chassis Attachment Point");
    lba_ = pt("Lower Beam", "Axle Housing Attachment Point");
    ku_ = pt("Knuckle", "Upper Attachment Point");
    kl_ = pt("Knuckle", "Lower Attachment Point");
    tc_ = pt("Tierod", "Location Chassis");
    tk_ = pt("Tierod", "Location Knuckle");
    wc_ = pt("Spindle", "COM");
    shift_ = tierod_shift;
  }

  using V4 = Eigen::Vector4d;
  Mat3 pitch(double b) const { return Eigen::AngleAxisd(b, Vec3::UnitY()).toRotationMatrix(); }
  Vec3 housing(const V4& x, const Vec3& p) const { return c0_ + Vec3(x[0], 0, x[1]) + pitch(x[2]) * (p - c0_); }
  Mat3 knuckle_rotation(const V4& x) const {
    return Eigen::AngleAxisd(x[3], (pitch(x[2]) * (ku_ - kl_)).normalized()).toRotationMatrix();
  }
  Vec3 knuckle(const V4& x, const Vec3& p) const {
    const Vec3 k = housing(x, ku_);
    return k + knuckle_rotation(x) * (housing(x, p) - k);
  }
  V4 residual(const V4& x, double h) const {
    return {(housing(x, tra_) - trc_).norm() - (tra_ - trc_).norm(),
            (housing(x, lba_) - lbc_).norm() - (lba_ - lbc_).norm(), knuckle(x, wc_).z() - (wc_.z() + h),
            (knuckle(x, tk_) - (tc_ + shift_)).norm() - (tk_ - tc_).norm()};
  }
  // The housing and knuckle with the wheel centre at height h; with
  // `housing` given (dx, dz, b from the other side's solution: the housing
  // moves as one), only the knuckle's angle, from the tierod.
  PrimaxxState solve(double h, std::optional<Eigen::Vector3d> housing = std::nullopt) const {
    V4 x = V4::Zero();
    if (housing) {
      x.head<3>() = *housing;
      for (int it = 0; it < 60; ++it) {
        const double r = residual(x, h)[3];
        V4 dx = V4::Zero();
        dx[3] = 1e-7;
        x[3] -= r / ((residual(x + dx, h)[3] - residual(x - dx, h)[3]) / 2e-7);
      }
      EXPECT_LT(std::abs(residual(x, h)[3]), 1e-12) << "reference knuckle did not converge";
      return state(x);
    }
    V4 r = residual(x, h);
    for (int it = 0; it < 60 && r.norm() > 1e-14; ++it) {
      Eigen::Matrix4d J;
      for (int j = 0; j < 4; ++j) {
        V4 dx = V4::Zero();
        dx[j] = 1e-7;
        J.col(j) = (residual(x + dx, h) - residual(x - dx, h)) / 2e-7;
      }
      x -= J.fullPivLu().solve(r);
      r = residual(x, h);
    }
    EXPECT_LT(r.norm(), 1e-12) << "reference four-bar did not converge";
    return state(x);
  }
  PrimaxxState state(const V4& x) const {
    PrimaxxState s;
    s.housing = x.head<3>();
    s.wheel_centre = knuckle(x, wc_);
    s.spin_axis = knuckle_rotation(x) * pitch(x[2]) * Vec3::UnitY();
    s.R_housing = pitch(x[2]);
    return s;
  }

 private:
  Vec3 c0_, trc_, tra_, lbc_, lba_, ku_, kl_, tc_, tk_, wc_, shift_;
};

// Wheel travel up to 0.06 m and down to -0.07 m and back over 1 s.
TimeFunction wave() { return TimeFunction::table(Table1D({{0, 0}, {0.1, 0}, {0.35, 0.06}, {0.7, -0.07}, {1.0, 0}})); }

TEST_F(PrimaxxCorpus, TheFileValidatesAssemblesAndRunsOneSecond) {
  const LoadedConfig config(test::corpus_dir(), kFile);
  ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
  EXPECT_TRUE(d.empty()) << d.to_string();  // every key known
  AxleRig rig;
  rig.build(config, {wave(), std::nullopt});  // one motion: the left wheel drives it
  if (HasFatalFailure()) return;
  // housing, transverse beam, 2 x (spindle, knuckle, torque rod, lower beam)
  EXPECT_EQ(rig.subsystem->built().bodies, 10);
  EXPECT_EQ(rig.subsystem->built().forces, 4);
  EXPECT_LT(rig.system.position_violation(), 1e-9);
  // at design every right-side body is its left twin's mirror image
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();
  int pairs = 0;
  for (int b = 1; b < rig.system.num_bodies(); ++b) {
    const std::string& n = rig.system.body_name(BodyId{b});
    if (n.size() < 2 || n.substr(n.size() - 2) != "_L" || n.rfind("slider", 0) == 0) continue;
    const auto r = rig.system.find_body(n.substr(0, n.size() - 2) + "_R");
    ASSERT_TRUE(r) << n;
    EXPECT_LT((rig.system.body(*r).p_W - M * rig.system.body(BodyId{b}).p_W).norm(), 1e-12) << n;
    EXPECT_EQ(rig.system.body_mass(*r), rig.system.body_mass(BodyId{b})) << n;
    ++pairs;
  }
  EXPECT_EQ(pairs, 4);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    rig.system.step(2.5e-3);
    worst = std::max(worst, rig.system.position_violation());
  }
  EXPECT_NEAR(rig.system.time(), 1.0, 1e-12);
  EXPECT_LT(worst, 1e-8);
  EXPECT_NEAR(rig.spindle(Side::Left).p_W.z(), test::vec3(config.value(), "Spindle", "COM").z(), 1e-9);
}

// The left wheel driven through the staircase: the right wheel follows it
// (the housing cannot roll: Chrono's chassis pivots all turn about y), both
// sides mirror each other in camber and toe to 1e-6 rad, and the wheel
// centre, camber, toe and housing pitch are the reference four-bar's.
TEST_F(PrimaxxCorpus, WheelTravelFollowsTheFourBarAndBothSidesMirror) {
  const LoadedConfig config(test::corpus_dir(), kFile);
  AxleRig rig;
  rig.build(config, {test::staircase(), std::nullopt});
  if (HasFatalFailure()) return;
  const PrimaxxGeometry geometry(config.value());
  const double z0 = test::vec3(config.value(), "Spindle", "COM").z();
  const std::string housing = rig.subsystem->name() + "_axlehousing";
  // the transverse beam's ends, fixed in each lower beam at design, and in
  // the transverse beam itself: they must stay together (Chrono leaves the
  // beam unjointed; Motive carries it)
  const Vec3 tb = test::vec3(config.value(), "Lower Beam", "Transverse Beam Attachment Point");
  const std::string name = rig.subsystem->name();
  const auto in_body = [&](const std::string& body, const Vec3& p_W) {
    const BodyKinematics& b = rig.body(body);
    return Vec3(b.R_WB.transpose() * (p_W - b.p_W));
  };
  const Vec3 tbL_beam = in_body(name + "_lowerLink_L", tb),
             tbR_beam = in_body(name + "_lowerLink_R", test::mirrored(tb));
  const Vec3 tbL_tb = in_body(name + "_transversebeam", tb),
             tbR_tb = in_body(name + "_transversebeam", test::mirrored(tb));
  double worst_tb = 0;
  int steps = 0;
  double worst_mirror = 0, worst_roll = 0;
  for (std::size_t k = 0; k < test::travel_levels().size(); ++k) {
    const int end = static_cast<int>(std::lround((0.12 + 0.25 * k) / test::kRigStep));
    for (; steps < end; ++steps) {
      rig.system.step(test::kRigStep);
      // the whole travel, ramps included
      const Vec3 al = rig.spindle(Side::Left).R_WB.col(1), ar = rig.spindle(Side::Right).R_WB.col(1);
      worst_mirror = std::max({worst_mirror, std::abs(test::camber(al, Side::Left) - test::camber(ar, Side::Right)),
                               std::abs(test::toe(al, Side::Left) - test::toe(ar, Side::Right))});
      worst_roll = std::max(worst_roll, std::abs(test::roll(rig.body(housing).R_WB)));
      const BodyKinematics& t = rig.body(name + "_transversebeam");
      worst_tb = std::max({worst_tb, (t.point_W(tbL_tb) - rig.body(name + "_lowerLink_L").point_W(tbL_beam)).norm(),
                           (t.point_W(tbR_tb) - rig.body(name + "_lowerLink_R").point_W(tbR_beam)).norm()});
    }
    const double level = test::travel_levels()[k];
    SCOPED_TRACE("wheel travel " + std::to_string(level) + " m");
    const BodyKinematics &l = rig.spindle(Side::Left), &r = rig.spindle(Side::Right);
    EXPECT_NEAR(l.p_W.z() - z0, level, 1e-9);
    EXPECT_NEAR(r.p_W.z() - z0, level, 1e-9);
    EXPECT_LT((r.p_W - test::mirrored(l.p_W)).norm(), 1e-9);
    const PrimaxxState ref = geometry.solve(level);
    EXPECT_LT((l.p_W - ref.wheel_centre).norm(), 1e-6) << l.p_W.transpose() << " vs " << ref.wheel_centre.transpose();
    EXPECT_NEAR(test::camber(l.R_WB.col(1), Side::Left), test::camber(ref.spin_axis, Side::Left), 1e-6);
    EXPECT_NEAR(test::toe(l.R_WB.col(1), Side::Left), test::toe(ref.spin_axis, Side::Left), 1e-6);
    EXPECT_LT((rig.body(housing).R_WB - ref.R_housing).norm(), 1e-6);
    std::printf("travel %+.3f m: wheel x %+.6f m, camber %+.6f, toe %+.6f rad, housing pitch %+.6f rad\n", level,
                l.p_W.x(), test::camber(l.R_WB.col(1), Side::Left), test::toe(l.R_WB.col(1), Side::Left),
                std::atan2(rig.body(housing).R_WB(0, 2), rig.body(housing).R_WB(2, 2)));
  }
  EXPECT_LT(worst_mirror, 1e-6);
  // a beam axle's camber is its roll, plus the knuckle's turn about its
  // inclined kingpin (the reference has it); this one's roll is nil
  EXPECT_LT(worst_roll, 1e-9);
  EXPECT_LT(worst_tb, 1e-9);
  std::printf("worst mirror difference %.3e rad, worst housing roll %.3e rad, transverse beam off its beams %.3e m\n",
              worst_mirror, worst_roll, worst_tb);
}

// The motion ratios by hand: the housing turns about the instant centre of
// each side's four-bar, the intersection (in x-z) of the torque rod's line
// and the lower beam's; a housing point X moves at w x (X - I), so a
// spring-damper from X to its chassis point C shortens at rate
// u_XC . (w x (X - I)) and the wheel centre rises at w (I_x - W_x).
struct MotionRatios {
  double beam_spring, housing_shock;  // spring-damper shortening per unit wheel rise
};
MotionRatios motion_ratios(const ConfigValue& v) {
  const auto xz = [](const Vec3& p) { return Eigen::Vector2d(p.x(), p.z()); };
  const Eigen::Vector2d a = xz(test::vec3(v, "Torque Rod", "Chassis Attachment Point")),
                        b = xz(test::vec3(v, "Torque Rod", "Axle Housing Attachment Point")),
                        c = xz(test::vec3(v, "Lower Beam", "Chassis Attachment Point")),
                        d = xz(test::vec3(v, "Lower Beam", "Axle Housing Attachment Point"));
  // a + s (b - a) = c + t (d - c)
  Eigen::Matrix2d A;
  A << b - a, c - d;
  const Eigen::Vector2d st = A.lu().solve(c - a);
  const Eigen::Vector2d I = a + st[0] * (b - a);
  const double wheel_rise = I.x() - test::vec3(v, "Spindle", "COM").x();  // per unit w
  const auto shortening = [&](const std::string& key, const std::string& other) {
    const Eigen::Vector2d X = xz(test::vec3(v, key, other)), C = xz(test::vec3(v, key, "Location Chassis"));
    const Eigen::Vector2d r = X - I, vel(r.y(), -r.x());  // w x r about y, in (x, z)
    return (C - X).normalized().dot(vel);
  };
  return {shortening("Shock Lower Beam", "Location Lower Beam") / wheel_rise,
          shortening("Shock Axle Housing", "Location Axle Housing") / wheel_rise};
}

// Held at +-2 mm (no gravity, so nothing loads the springs at design: Chrono's
// springs rest at their design length), the left wheel's plane carries both
// sides' springs: rate 2 k MR^2 (k the lower-beam spring, "Spring
// Coefficient"; the housing shock's rate is 0).  Then moved at 0.05 m/s
// through design: the dampers add 2 (c_LB MR_LB^2 + c_AH MR_AH^2) u.
TEST_F(PrimaxxCorpus, RateAndDampingAtTheWheelAreTheFilesThroughTheMotionRatios) {
  const LoadedConfig config(test::corpus_dir(), kFile);
  const ConfigValue& v = config.value();
  const MotionRatios mr = motion_ratios(v);
  const double k_lb = number(v, "Shock Lower Beam", "Spring Coefficient");
  const double k_ah = number(v, "Shock Axle Housing", "Spring Coefficient");
  const double c_lb = number(v, "Shock Lower Beam", "Damping Coefficient");
  const double c_ah = number(v, "Shock Axle Housing", "Damping Coefficient");
  const double rate_by_hand = 2 * (k_lb * mr.beam_spring * mr.beam_spring + k_ah * mr.housing_shock * mr.housing_shock);
  std::printf("motion ratios by hand: lower-beam spring %.6f, housing shock %.6f; wheel rate %.1f N/m\n",
              mr.beam_spring, mr.housing_shock, rate_by_hand);
  {
    const double h = 0.002;
    AxleRig rig;
    rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.1, -h}, {0.5, -h}, {0.6, h}, {1.0, h}})), std::nullopt});
    if (HasFatalFailure()) return;
    double load[2];
    for (int j = 0; j < 2; ++j) {
      while (rig.system.time() < (j ? 0.98 : 0.48) - 1e-12) rig.system.step(1e-3);
      load[j] = rig.system.reaction(*rig.plane[0]).force_W.z();
    }
    const double rate = (load[1] - load[0]) / (2 * h);
    EXPECT_NEAR(rate, rate_by_hand, 1e-3 * rate_by_hand) << load[0] << " " << load[1];
    std::printf("wheel rate: %.1f N/m in the rig, %.1f by hand\n", rate, rate_by_hand);
  }
  {
    const double u = 0.05;
    AxleRig rig;
    rig.build(config, {TimeFunction::table(Table1D({{0, 0}, {0.2, 0}, {0.4, -0.01}, {0.8, 0.01}})), std::nullopt});
    if (HasFatalFailure()) return;
    while (rig.system.time() < 0.6 - 1e-12) rig.system.step(5e-4);  // at design, rising at u
    const double load = rig.system.reaction(*rig.plane[0]).force_W.z();
    const double by_hand =
        2 * (c_lb * mr.beam_spring * mr.beam_spring + c_ah * mr.housing_shock * mr.housing_shock) * u;
    EXPECT_NEAR(load, by_hand, 1e-3 * by_hand);
    std::printf("damping at the wheel, rising at %.2f m/s: %.1f N in the rig, %.1f by hand\n", u, load, by_hand);
  }
  {
    // preloads (the file's are 0): P_LB = 4000 N, P_AH = 1500 N push each
    // spring-damper's ends apart; held at design, the left wheel's plane
    // carries 2 (P_LB MR_LB + P_AH MR_AH) upward
    TempFolder dir;
    dir.write(
        "primaxx_preload.json",
        file_with({{"\"Free Length\": 0.3948", "\"Free Length\": 0.3948, \"Preload\": 1500.0"},
                   {"\"Spring Coefficient\": 267062.0,", "\"Spring Coefficient\": 267062.0, \"Preload\": 4000.0,"}}));
    const LoadedConfig preloaded(dir.path(), "primaxx_preload.json");
    AxleRig rig;
    rig.build(preloaded, {TimeFunction::constant(0), std::nullopt});
    if (HasFatalFailure()) return;
    for (int i = 0; i < 100; ++i) rig.system.step(1e-3);
    const double load = rig.system.reaction(*rig.plane[0]).force_W.z();
    const double by_hand = 2 * (4000.0 * mr.beam_spring + 1500.0 * mr.housing_shock);
    EXPECT_NEAR(load, by_hand, 1e-6 * by_hand);
    std::printf("preloads held at design: %.3f N in the rig, %.3f by hand\n", load, by_hand);
  }
}

// Chrono's generic vehicle puts the front PRIMAXX at [1.25, 0, -0.21]; on
// the generic rack (RackPinion.json at [1.1, 0, -0.4]) the input moves the
// tierods' chassis ends by minus the input times 30 deg times 0.1 m along y,
// and each knuckle turns about its kingpin as the reference gives for that
// shift (left wheel held at design, the housing with it).
TEST_F(PrimaxxCorpus, TheRackSteersTheKnucklesAsTheTierodsGive) {
  const LoadedConfig axle(test::corpus_dir(), kFile);
  const LoadedConfig rack(test::corpus_dir(), "generic/steering/RackPinion.json");
  for (double input : {1.0, -0.5}) {
    SCOPED_TRACE("input " + std::to_string(input));
    AxleRig rig;
    rig.X_VS.translation() = Vec3(1.25, 0, -0.21);
    rig.X_VR.translation() = Vec3(1.1, 0, -0.4);
    rig.build(axle, {TimeFunction::constant(0), std::nullopt}, &rack);
    if (HasFatalFailure()) return;
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    rig.run(0.6, 1e-3, [&](double t) { return input * std::min(1.0, t / 0.4); });
    const Vec3 shift(0, -input * 30 * std::numbers::pi / 180 * 0.1, 0);
    double steer[2];
    // the left wheel held at design height fixes the housing; the right
    // knuckle turns on the same housing
    const PrimaxxState left = PrimaxxGeometry(axle.value(), Side::Left, shift).solve(0);
    for (Side s : {Side::Left, Side::Right}) {
      const int i = static_cast<int>(s);
      const PrimaxxState ref = s == Side::Left ? left : PrimaxxGeometry(axle.value(), s, shift).solve(0, left.housing);
      const Vec3 a = rig.spindle(s).R_WB.col(1);
      EXPECT_NEAR(test::toe(a, s), test::toe(ref.spin_axis, s), 1e-6) << i;
      EXPECT_NEAR(test::camber(a, s), test::camber(ref.spin_axis, s), 1e-6) << i;
      EXPECT_LT((rig.spindle(s).p_W - (ref.wheel_centre + rig.X_VS.translation())).norm(), 1e-6) << i;
      steer[i] = std::atan2(-a.x(), a.y());  // the wheel's turn about z (positive: left), both sides alike
    }
    // both wheels turn the same way, left for a positive input
    EXPECT_GT(steer[0] * steer[1], 0);
    EXPECT_GT(steer[0] * input, 0);
    std::printf("input %+.1f: rack shift %+.4f m, wheels turned L %+.5f R %+.5f rad\n", input, shift.y(), steer[0],
                steer[1]);
  }
}

// Chrono's UseTierodBodies: a "Tierod" with "Mass" and "Inertia" is a body,
// spherical on the knuckle and universal on the chassis; the kinematics are
// those of the distance constraint (the reference's).
TEST_F(PrimaxxCorpus, ATierodBodyGivesTheSameKinematics) {
  TempFolder dir;
  std::ifstream in(test::corpus_dir() / kFile);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string key = "\"Location Knuckle\": [ -0.091, 0.825, -0.079 ]";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), key + ", \"Mass\": 0.5, \"Inertia\": [0.01, 0.01, 0.0001]");
  dir.write("primaxx_tierod_body.json", text);
  const LoadedConfig config(dir.path(), "primaxx_tierod_body.json");
  Diagnostics d;
  EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
  AxleRig rig;
  rig.build(config, {test::staircase(), std::nullopt});
  if (HasFatalFailure()) return;
  EXPECT_EQ(rig.subsystem->built().bodies, 12);
  EXPECT_LT(rig.system.position_violation(), 1e-9);
  const PrimaxxGeometry geometry(config.value());
  int steps = 0;
  for (std::size_t k = 0; k < test::travel_levels().size(); ++k) {
    const int end = static_cast<int>(std::lround((0.12 + 0.25 * k) / test::kRigStep));
    for (; steps < end; ++steps) rig.system.step(test::kRigStep);
    const PrimaxxState ref = geometry.solve(test::travel_levels()[k]);
    EXPECT_LT((rig.spindle(Side::Left).p_W - ref.wheel_centre).norm(), 1e-6) << k;
    EXPECT_NEAR(test::toe(rig.spindle(Side::Left).R_WB.col(1), Side::Left), test::toe(ref.spin_axis, Side::Left), 1e-6)
        << k;
    EXPECT_NEAR(test::toe(rig.spindle(Side::Right).R_WB.col(1), Side::Right), test::toe(ref.spin_axis, Side::Left),
                1e-6)
        << k;
  }
}

std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad_primaxx.json", text);
  const LoadedConfig config(dir.path(), "bad_primaxx.json");
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.has_errors());
  return d.to_string();
}

TEST_F(PrimaxxCorpus, ACoincidentTorqueRodIsRefusedNamingFileAndKey) {
  const std::string m = refusal(file_with("[ 0.629, 0.65, 0.1 ]", "[ -0.0, 0.65, 0.1 ]"));
  EXPECT_EQ(m.rfind("bad_primaxx.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Torque Rod/Axle Housing Attachment Point: coincides with /Torque Rod/Chassis Attachment Point"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension HendricksonPRIMAXX]"), std::string::npos) << m;
}

TEST_F(PrimaxxCorpus, ABeamWithNoLengthAboutItsPivotOrACoincidentKingpinIsRefused) {
  // the lower beam's ends level in x-z (apart only in y): it cannot turn about y
  std::string m = refusal(file_with("[ 0.629, 0.65, -0.0 ]", "[ -0.0, 0.60, -0.197 ]"));
  EXPECT_NE(m.find("/Lower Beam/Axle Housing Attachment Point: lies level with /Lower Beam/Chassis Attachment Point"),
            std::string::npos)
      << m;
  m = refusal(file_with("[ 0.006, 0.849, -0.061 ]", "[ -0.018, 0.819, 0.091 ]"));
  EXPECT_NE(m.find("/Knuckle/Lower Attachment Point: coincides with /Knuckle/Upper Attachment Point"),
            std::string::npos)
      << m;
  m = refusal(file_with("[ -0.091, 0.400, -0.079 ]", "[ -0.091, 0.825, -0.079 ]"));
  EXPECT_NE(m.find("/Tierod/Location Knuckle: coincides with /Tierod/Location Chassis"), std::string::npos) << m;
  // Chrono's tierod bushings are refused, not silently made rigid
  m = refusal(file_with("\"Location Knuckle\": [ -0.091, 0.825, -0.079 ]",
                        "\"Location Knuckle\": [ -0.091, 0.825, -0.079 ], \"Mass\": 0.5, \"Inertia\": [0.01, 0.01, "
                        "0.0001], \"Bushing Data\": {}"));
  EXPECT_NE(m.find("/Tierod/Bushing Data: a tierod bushing is not supported by this template yet"), std::string::npos)
      << m;
}

TEST_F(PrimaxxCorpus, ASpringDamperWithNoLawOrNoLengthIsRefused) {
  std::string m =
      refusal(file_with({{"\"Spring Coefficient\": 0.0,", ""}, {"\"Damping Coefficient\":  22459.0,", ""}}));
  EXPECT_NE(m.find("/Shock Axle Housing: expected a spring"), std::string::npos) << m;
  m = refusal(file_with("\"Location Lower Beam\": [ -0.376, 0.65, -0.197 ]",
                        "\"Location Lower Beam\": [ -0.376, 0.65, 0.15 ]"));
  EXPECT_NE(m.find("/Shock Lower Beam/Location Lower Beam: coincides with \"Location Chassis\""), std::string::npos)
      << m;
}

}  // namespace
}  // namespace motive
