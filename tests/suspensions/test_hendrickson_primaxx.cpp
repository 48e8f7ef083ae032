// Suspension HendricksonPRIMAXX: the corpus file validates with every key
// known, builds on a rig with its joint equations satisfied at assembly and
// runs 1 s of wheel travel; the housing heaves on the two planar four-bars
// (torque rod, lower beam) and cannot roll, so driving the left wheel moves
// the right one the same and both mirror each other in camber and toe; the
// wheel centre, camber and toe follow an independent four-bar solution from
// the file's hardpoints; the vertical rate and damping at the wheel are the
// file's spring and damper through the motion ratios of the instant centre
// by hand; bad hardpoints are config errors naming file and key.
#include <gtest/gtest.h>

#include <fstream>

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

// ---- the reference: the left four-bar and knuckle from the hardpoints ------
// The housing moves in the x-z plane (translation dx, dz, pitch b about y
// through its centre); the torque rod and lower beam keep their lengths to
// their chassis points, the wheel centre is at the requested height, and the
// knuckle turns about the kingpin (carried by the housing) by the angle that
// keeps the tierod's length to its fixed chassis point.
struct PrimaxxState {
  Vec3 wheel_centre, spin_axis;
  Mat3 R_housing;
  Vec3 housing_point(const Vec3& p0, const Vec3& c0, const Vec3& d) const { return c0 + d + R_housing * (p0 - c0); }
};

class PrimaxxGeometry {
 public:
  explicit PrimaxxGeometry(const ConfigValue& v)
      : c0_(test::vec3(v, "Axle Housing", "COM")),
        trc_(test::vec3(v, "Torque Rod", "Chassis Attachment Point")),
        tra_(test::vec3(v, "Torque Rod", "Axle Housing Attachment Point")),
        lbc_(test::vec3(v, "Lower Beam", "Chassis Attachment Point")),
        lba_(test::vec3(v, "Lower Beam", "Axle Housing Attachment Point")),
        ku_(test::vec3(v, "Knuckle", "Upper Attachment Point")),
        kl_(test::vec3(v, "Knuckle", "Lower Attachment Point")),
        tc_(test::vec3(v, "Tierod", "Location Chassis")),
        tk_(test::vec3(v, "Tierod", "Location Knuckle")),
        wc_(test::vec3(v, "Spindle", "COM")) {}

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
            (knuckle(x, tk_) - tc_).norm() - (tk_ - tc_).norm()};
  }
  PrimaxxState solve(double h) const {
    V4 x = V4::Zero();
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
    PrimaxxState s;
    s.wheel_centre = knuckle(x, wc_);
    s.spin_axis = knuckle_rotation(x) * pitch(x[2]) * Vec3::UnitY();
    s.R_housing = pitch(x[2]);
    return s;
  }

 private:
  Vec3 c0_, trc_, tra_, lbc_, lba_, ku_, kl_, tc_, tk_, wc_;
};

// Wheel travel up to 0.06 m and down to -0.07 m and back over 1 s.
TimeFunction wave() {
  return TimeFunction::table(Table1D({{0, 0}, {0.1, 0}, {0.35, 0.06}, {0.7, -0.07}, {1.0, 0}}));
}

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
  std::printf("worst mirror difference %.3e rad, worst housing roll %.3e rad\n", worst_mirror, worst_roll);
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
    const double by_hand = 2 * (c_lb * mr.beam_spring * mr.beam_spring + c_ah * mr.housing_shock * mr.housing_shock) * u;
    EXPECT_NEAR(load, by_hand, 1e-3 * by_hand);
    std::printf("damping at the wheel, rising at %.2f m/s: %.1f N in the rig, %.1f by hand\n", u, load, by_hand);
  }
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
}

TEST_F(PrimaxxCorpus, ASpringDamperWithNoLawOrNoLengthIsRefused) {
  std::string m = refusal(file_with({{"\"Spring Coefficient\": 0.0,", ""}, {"\"Damping Coefficient\":  22459.0,", ""}}));
  EXPECT_NE(m.find("/Shock Axle Housing: expected a spring"), std::string::npos) << m;
  m = refusal(file_with("\"Location Lower Beam\": [ -0.376, 0.65, -0.197 ]", "\"Location Lower Beam\": [ -0.376, 0.65, 0.15 ]"));
  EXPECT_NE(m.find("/Shock Lower Beam/Location Lower Beam: coincides with \"Location Chassis\""), std::string::npos)
      << m;
}

}  // namespace
}  // namespace motive
