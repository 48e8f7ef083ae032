// Suspensions SAELeafspringAxle and SAEToeBarLeafspringAxle (Chrono's UAZBUS
// rear and front axles on SAE three-link leaf springs): every corpus file
// that names them validates with every key known, assembles with its joint
// equations satisfied and runs 1 s of wheel travel; the axle's vertical rate
// per wheel is what the leaf's two rotational springs give through the
// side-view linkage worked out by hand below (and, within 2 %, the file's
// "Vertical Stiffness" plus its auxiliary spring); the rear axle's left and
// right wheels mirror each other in toe and camber, in parallel travel and
// in opposite travel against the mirrored run, and its camber is its roll;
// the front axle with its draglink moved to the right knuckle (Chrono's
// reader's y < 0) is the mirror image of the front axle; the front axle
// builds what Chrono's own "replica" of it
// (UAZBUS_FrontSAELeafspringAxle_replica.json, a GenericWheeledSuspension
// with the bodies, joints and rotational springs written out) builds, load
// for load; bad leaf data is refused naming file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "axle_test_util.h"

namespace motive {
namespace {

using test::AxleRig;
using test::LoadedConfig;

constexpr const char* kRear = "uaz/suspension/UAZBUS_RearSAELeafspringAxle.json";
constexpr const char* kFront = "uaz/suspension/UAZBUS_FrontSAELeafspringAxle.json";
constexpr const char* kFrontReplica = "uaz/suspension/UAZBUS_FrontSAELeafspringAxle_replica.json";

class SaeLeafCorpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(test::corpus_dir()))
      GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  }
};

double number(const ConfigValue& c, const char* object, const char* key) { return c.find(object)->find(key)->number; }

TimeFunction path(std::initializer_list<std::pair<double, double>> points) {
  return TimeFunction::table(Table1D(std::vector<std::pair<double, double>>(points)));
}

// a sin(2 pi t) sin^2(pi t) over one second: up, down and back, starting and
// ending at rest with no jump in acceleration (rates by central differences)
TimeFunction smooth_travel(double a) {
  TimeFunction f;
  f.value = [a](double t) {
    const double c = std::min(std::max(t, 0.0), 1.0) * std::numbers::pi;
    return a * std::sin(2 * c) * std::sin(c) * std::sin(c);
  };
  f.rate = [v = f.value](double t) { return (v(t + 1e-6) - v(t - 1e-6)) / 2e-6; };
  f.rate2 = [v = f.value](double t) { return (v(t + 1e-4) - 2 * v(t) + v(t - 1e-4)) / 1e-8; };
  return f;
}

TEST_F(SaeLeafCorpus, EveryFileValidatesAssemblesAndRunsOneSecond) {
  for (const auto& [file, bodies] : {std::pair{kRear, 13}, std::pair{kFront, 17}}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    AxleRig rig;
    rig.build(config, {path({{0, 0}, {0.3, 0.03}, {0.7, -0.02}, {1.0, 0}}),
                       path({{0, 0}, {0.3, -0.02}, {0.7, 0.03}, {1.0, 0}})});
    if (HasFatalFailure()) return;
    // tube, 2 x (spindle, front leaf, rear leaf, two clamp halves, shackle);
    // the toe-bar axle adds two knuckles, the toe bar and the draglink
    EXPECT_EQ(rig.subsystem->built().bodies, bodies);
    EXPECT_LT(rig.system.position_violation(), 1e-9);
    double worst = 0;
    for (int i = 0; i < 400; ++i) {
      rig.system.step(2.5e-3);
      worst = std::max(worst, rig.system.position_violation());
    }
    EXPECT_LT(worst, 1e-8);
    for (const BodyKinematics* b : {&rig.spindle(Side::Left), &rig.spindle(Side::Right)})
      EXPECT_TRUE(b->p_W.allFinite() && b->v_W.allFinite());
  }
}

// ---- the vertical rate by hand ----------------------------------------------
//
// Side view (x forward, z up) of one leaf, small motions from design.  The
// clamp halves turn on the tube only about z, so in this view clamp and tube
// are one body T, moving by (u, w) at the wheel centre (the tube's centre,
// the origin) and pitching by t about +y: a point P of T moves by
// (u + t P_z, w - t P_x).  The front leaf turns about its hanger H by f:
// its clamp end A moves by f (r_z, -r_x), r = A - H, and must move with T:
//   f = -(w - t A_x) / r_x,   u = f r_z - t A_z.
// The rear leaf (turning by g) carries B with T and its shackle end S moves
// as the shackle's (turning by s about the rear hanger Q):
//   u + t B_z + g (S_z - B_z) = s (S_z - Q_z)
//   w - t B_x - g (S_x - B_x) = -s (S_x - Q_x).
// The springs twist by f - t and g - t, with Chrono's rates
// k_A = K / (1 + b) |A - H|^2 and k_B = b K / (1 + b) |B - S|^2 (K the file's
// "Vertical Stiffness", b its "Stiffness Bias").  With the wheel height w
// held and the windup t free, t settles where the energy
// E = k_A (f - t)^2 / 2 + k_B (g - t)^2 / 2 is least: the rate is the Schur
// complement E_ww - E_wt^2 / E_tt of the quadratic form.  The auxiliary
// spring stands vertical above the wheel centre's x: it adds its rate.
double leaf_rate_by_hand(const ConfigValue& v) {
  using test::vec3;
  const auto xz = [&](const char* key) {
    const Vec3 p = vec3(v, "Leafspring", key);
    return Eigen::Vector2d(p.x(), p.z());
  };
  const Eigen::Vector2d H = xz("Location Front Hanger"), A = xz("Location Clamp A"), B = xz("Location Clamp B"),
                        S = xz("Location Shackle"), Q = xz("Location Rear Hanger");
  const double K = number(v, "Leafspring", "Vertical Stiffness"), b = number(v, "Leafspring", "Stiffness Bias");
  const Eigen::Vector2d r = A - H;
  const double kA = K / (1 + b) * r.squaredNorm(), kB = b * K / (1 + b) * (B - S).squaredNorm();
  // the two twists for (w, t)
  const auto twists = [&](double w, double t) {
    const double f = -(w - t * A.x()) / r.x();
    const double u = f * r.y() - t * A.y();
    Eigen::Matrix2d M;
    M << S.y() - B.y(), -(S.y() - Q.y()), -(S.x() - B.x()), S.x() - Q.x();
    const Eigen::Vector2d gs = M.lu().solve(Eigen::Vector2d(-(u + t * B.y()), -(w - t * B.x())));
    return Eigen::Vector2d(f - t, gs[0] - t);
  };
  const Eigen::Vector2d ew = twists(1, 0), et = twists(0, 1);
  const double Eww = kA * ew[0] * ew[0] + kB * ew[1] * ew[1];
  const double Ewt = kA * ew[0] * et[0] + kB * ew[1] * et[1];
  const double Ett = kA * et[0] * et[0] + kB * et[1] * et[1];
  return Eww - Ewt * Ewt / Ett;
}

// Parallel travel to -5 mm and +5 mm (inside the band where the auxiliary
// springs' stops cancel: their minimum length exceeds their maximum, see
// test_leafspring_axle.cpp): the secant rate per wheel, symmetric about
// design so that the leaves' small geometric stiffening cancels.
TEST_F(SaeLeafCorpus, VerticalRateIsTheLeafsRateThroughItsLinkage) {
  for (const char* file : {kRear, kFront}) {
    SCOPED_TRACE(file);
    const LoadedConfig config(test::corpus_dir(), file);
    const double h = 0.005;
    const auto levels = [&] { return path({{0, 0}, {0.1, -h}, {0.4, -h}, {0.5, h}, {0.8, h}}); };
    AxleRig rig;
    rig.build(config, {levels(), levels()});
    if (HasFatalFailure()) return;
    const ConfigValue& v = config.value();
    const Vec3 sc = test::vec3(v, "Auxiliary Spring", "Location Chassis");
    const Vec3 sa = test::vec3(v, "Auxiliary Spring", "Location Axle");
    ASSERT_NEAR((sc - sa).normalized().z(), 1, 1e-12);
    ASSERT_NEAR(sa.x(), test::vec3(v, "Spindle", "COM").x(), 1e-12);
    const double k_aux = number(v, "Auxiliary Spring", "Spring Coefficient");
    double load[2];
    for (int j = 0; j < 2; ++j) {
      while (rig.system.time() < (j ? 0.78 : 0.38) - 1e-12) rig.system.step(2.5e-3);
      load[j] = rig.system.reaction(*rig.plane[0]).force_W.z();
      EXPECT_NEAR(rig.system.reaction(*rig.plane[1]).force_W.z(), load[j], 1e-3 * std::abs(load[j]) + 0.1);
    }
    const double rate = (load[1] - load[0]) / (2 * h);
    const double by_hand = leaf_rate_by_hand(v) + k_aux;
    const double nominal = number(v, "Leafspring", "Vertical Stiffness") + k_aux;
    EXPECT_NEAR(rate, by_hand, 5e-3 * by_hand);
    EXPECT_NEAR(rate, nominal, 0.02 * nominal);
    std::printf("%s: vertical rate %.1f N/m, by hand %.1f N/m, file %.1f N/m\n", file, rate, by_hand, nominal);
  }
}

// Chrono's preload torque M_y / k_rot is a few hundredths of a N m: at
// design the leaves hold almost nothing.  With Motive's opt-in "Hold Preload
// At Design" the springs hold |M_y| = F/2 |r_x| at design, each segment
// pressing its clamp down by F/2: the wheel load at design is F (the file's
// "Vertical Preload Force") within 1 % (the leaves' slope and the windup the
// two segments' slightly different torques cause).
TEST_F(SaeLeafCorpus, HoldPreloadAtDesignCarriesTheFilesPreload) {
  for (const char* file : {kRear, kFront}) {
    SCOPED_TRACE(file);
    std::ifstream in(test::corpus_dir() / file);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::string key = "\"Stiffness Bias\":";
    const std::size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos);
    for (bool opt_in : {false, true}) {
      std::string t = text;
      if (opt_in) t.insert(at, "\"Hold Preload At Design\": true,\n");
      test::TempFolder dir;
      dir.write("preloaded.json", t);
      const LoadedConfig config(dir.path(), "preloaded.json");
      AxleRig rig;
      rig.build(config, {TimeFunction::constant(0), TimeFunction::constant(0)});
      if (HasFatalFailure()) return;
      while (rig.system.time() < 0.2 - 1e-12) rig.system.step(2.5e-3);
      const double F = number(config.value(), "Leafspring", "Vertical Preload Force");
      const double load = rig.system.reaction(*rig.plane[0]).force_W.z();
      if (opt_in)
        EXPECT_NEAR(load, F, 1e-2 * F);
      else
        EXPECT_LT(std::abs(load), 1e-3 * F);
      std::printf("%s%s: wheel load at design %.2f N (Vertical Preload Force %.0f N)\n", file,
                  opt_in ? " with Hold Preload At Design" : "", load, F);
    }
  }
}

// The rear file with stiff "Shackle", "Clamp" and "Leafspring Bushing Data":
// the five revolutes of each side become bushings (force elements, not
// joints), and the axle's vertical rate stays the linkage's by hand within
// 0.5 %: the bushings' locked directions act in series with the leaves (the
// clamps' pitch, 1e8 N m/rad, behind the leaves' 1e4 N m/rad; the ends'
// 1e8 N/m behind loads a few times the wheel's).
TEST_F(SaeLeafCorpus, StiffBushingsKeepTheLinkagesRate) {
  std::ifstream in(test::corpus_dir() / kRear);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string bushing =
      R"({"Stiffness Linear": 1e8, "Damping Linear": 1e4, "Stiffness Rotational": 1e8, "Damping Rotational": 1e3,
          "DOF": {"Stiffness Linear": 0, "Damping Linear": 0, "Stiffness Rotational": 0, "Damping Rotational": 0}})";
  const std::string key = "\"Stiffness Bias\":";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"Shackle Bushing Data\": " + bushing + ",\n\"Clamp Bushing Data\": " + bushing +
                      ",\n\"Leafspring Bushing Data\": " + bushing + ",\n");
  test::TempFolder dir;
  dir.write("bushed_rear.json", text);
  const LoadedConfig config(dir.path(), "bushed_rear.json");
  ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
  const double h = 0.005;
  const auto levels = [&] { return path({{0, 0}, {0.1, -h}, {0.4, -h}, {0.5, h}, {0.8, h}}); };
  AxleRig rig;
  rig.build(config, {levels(), levels()});
  if (HasFatalFailure()) return;
  // per side: the spindle's revolute and axle coupling, the two leaves'
  // spheres; 4 rotational springs, 5 bushings, the spring and the shock
  EXPECT_EQ(rig.subsystem->built().joints, 8);
  EXPECT_EQ(rig.subsystem->built().forces, 22);
  double load[2];
  for (int j = 0; j < 2; ++j) {
    while (rig.system.time() < (j ? 0.78 : 0.38) - 1e-12) rig.system.step(2.5e-3);
    load[j] = rig.system.reaction(*rig.plane[0]).force_W.z();
  }
  const double rate = (load[1] - load[0]) / (2 * h), by_hand = leaf_rate_by_hand(config.value());
  EXPECT_NEAR(rate, by_hand, 5e-3 * by_hand);
  EXPECT_LT(rate, by_hand) << "compliance in series can only soften";
  std::printf("bushed rear axle: vertical rate %.1f N/m, linkage by hand %.1f N/m\n", rate, by_hand);
}

// The rear axle: in parallel travel the wheels agree in toe and camber; in
// opposite travel each wheel is the mirror image of the other wheel of the
// mirrored run (the leaf arcs yaw the axle: roll steer), and each camber is
// the tube's roll from the wheel centres.
TEST_F(SaeLeafCorpus, TheSidesMirrorAndTheCamberIsTheRoll) {
  const LoadedConfig config(test::corpus_dir(), kRear);
  const auto up = [] { return path({{0, 0}, {0.4, 0.04}, {0.8, -0.04}, {1.0, -0.04}}); };
  const auto down = [] { return path({{0, 0}, {0.4, -0.04}, {0.8, 0.04}, {1.0, 0.04}}); };
  AxleRig parallel, a, b;
  parallel.build(config, {up(), up()});
  a.build(config, {up(), down()});
  b.build(config, {down(), up()});
  if (HasFatalFailure()) return;
  double worst_toe = 0, worst_camber = 0, worst_roll = 0, max_toe = 0;
  for (int i = 0; i < 400; ++i) {
    for (AxleRig* r : {&parallel, &a, &b}) r->system.step(2.5e-3);
    const auto axis = [](const AxleRig& r, Side s) { return Vec3(r.spindle(s).R_WB.col(1)); };
    const Vec3 pl = axis(parallel, Side::Left), pr = axis(parallel, Side::Right);
    worst_toe = std::max(worst_toe, std::abs(test::toe(pl, Side::Left) - test::toe(pr, Side::Right)));
    worst_camber = std::max(worst_camber, std::abs(test::camber(pl, Side::Left) - test::camber(pr, Side::Right)));
    for (Side s : {Side::Left, Side::Right}) {
      const Side o = s == Side::Left ? Side::Right : Side::Left;
      worst_toe = std::max(worst_toe, std::abs(test::toe(axis(a, s), s) - test::toe(axis(b, o), o)));
      worst_camber = std::max(worst_camber, std::abs(test::camber(axis(a, s), s) - test::camber(axis(b, o), o)));
      max_toe = std::max(max_toe, std::abs(test::toe(axis(a, s), s)));
    }
    const Vec3 l = a.spindle(Side::Left).p_W, r = a.spindle(Side::Right).p_W;
    // the roll from the line through the wheel centres (which the roll
    // steer turns out of the y-z plane)
    const double roll = std::asin((l - r).normalized().z());
    worst_roll = std::max({worst_roll, std::abs(test::camber(axis(a, Side::Left), Side::Left) + roll),
                           std::abs(test::camber(axis(a, Side::Right), Side::Right) - roll)});
  }
  EXPECT_LT(worst_toe, 1e-6);
  EXPECT_LT(worst_camber, 1e-6);
  EXPECT_LT(worst_roll, 1e-9);
  EXPECT_GT(max_toe, 1e-4) << "the roll steer the test means to mirror";
  std::printf("rear SAE axle: largest roll steer %.3e rad; mirror error toe %.1e, camber %.1e rad\n", max_toe,
              worst_toe, worst_camber);
}

// The front axle's file mirrored (the draglink's two points to the right
// side: Chrono's SAE reader then joins it to the right knuckle) is the
// mirror image of the front axle: in opposite travel each wheel of one run
// mirrors the other wheel of the other run, in toe and camber, though the
// draglink steers the wheels as the leaves' arcs move the axle.  The travel
// is smooth (the toe bar's spherical and universal ends do not mirror, so a
// kink in the travel, an impulse, would excite the two runs differently).
TEST_F(SaeLeafCorpus, TheFrontAxleWithItsDraglinkOnTheRightIsItsMirrorImage) {
  std::ifstream in(test::corpus_dir() / kFront);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const std::string from : {"[0.0, 0.5325, 0.2]", "[0.6, 0.5325, 0.2]"}) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    std::string to = from;
    to.replace(to.find("0.5325"), 6, "-0.5325");
    text.replace(at, from.size(), to);
  }
  test::TempFolder dir;
  dir.write("mirrored_front.json", text);
  const LoadedConfig left(test::corpus_dir(), kFront), right(dir.path(), "mirrored_front.json");
  const auto up = [] { return smooth_travel(0.06); };
  const auto down = [] { return smooth_travel(-0.045); };
  AxleRig a, b;
  a.build(left, {up(), down()});
  b.build(right, {down(), up()});
  if (HasFatalFailure()) return;
  EXPECT_LT(b.system.position_violation(), 1e-9);
  double worst_toe = 0, worst_camber = 0, max_toe = 0;
  for (int i = 0; i < 400; ++i) {
    a.system.step(2.5e-3);
    b.system.step(2.5e-3);
    for (Side s : {Side::Left, Side::Right}) {
      const Side o = s == Side::Left ? Side::Right : Side::Left;
      const Vec3 as = a.spindle(s).R_WB.col(1), bo = b.spindle(o).R_WB.col(1);
      worst_toe = std::max(worst_toe, std::abs(test::toe(as, s) - test::toe(bo, o)));
      worst_camber = std::max(worst_camber, std::abs(test::camber(as, s) - test::camber(bo, o)));
      max_toe = std::max(max_toe, std::abs(test::toe(as, s)));
    }
  }
  EXPECT_LT(worst_toe, 1e-6);
  EXPECT_LT(worst_camber, 1e-6);
  EXPECT_GT(max_toe, 1e-3) << "the steer the test means to mirror";
  std::printf("front SAE axle: largest toe %.3e rad; mirror error toe %.1e, camber %.1e rad\n", max_toe, worst_toe,
              worst_camber);
}

// Chrono's replica of the front axle: the same travel on both builds gives
// the same wheel loads and the same wheel centres (the replica's rotational
// rates and preloads are Chrono's numbers rounded to five digits).
TEST_F(SaeLeafCorpus, TheFrontAxleBuildsWhatChronosReplicaOfItBuilds) {
  const LoadedConfig sae(test::corpus_dir(), kFront), replica(test::corpus_dir(), kFrontReplica);
  const auto travel = [](double a) { return path({{0, 0}, {0.3, a}, {0.6, a}, {0.9, -a}, {1.2, -a}}); };
  AxleRig x, y;
  x.build(sae, {travel(0.02), travel(-0.01)});
  y.build(replica, {travel(0.02), travel(-0.01)});
  if (HasFatalFailure()) return;
  for (double t_check : {0.58, 1.18}) {
    while (x.system.time() < t_check - 1e-12) {
      x.system.step(2.5e-3);
      y.system.step(2.5e-3);
    }
    for (int i = 0; i < 2; ++i) {
      const double fx = x.system.reaction(*x.plane[i]).force_W.z(), fy = y.system.reaction(*y.plane[i]).force_W.z();
      EXPECT_NEAR(fx, fy, 2e-3 * std::abs(fy) + 1.0) << "t " << t_check << " side " << i;
      std::printf("t %.2f side %d: wheel load %.2f N, replica %.2f N\n", t_check, i, fx, fy);
      const Side s = i ? Side::Right : Side::Left;
      EXPECT_NEAR((x.spindle(s).p_W - y.spindle(s).p_W).norm(), 0, 1e-5) << "t " << t_check << " side " << i;
    }
  }
}

TEST_F(SaeLeafCorpus, TheRearAxleCannotBeSteered) {
  const LoadedConfig config(test::corpus_dir(), kRear);
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(s) << d.to_string();
  System system;
  BodySpec c;
  c.name = "chassis";
  c.fixed = true;
  BuildContext ctx{system};
  ctx.attach_to = system.add_body(c);
  ctx.steering_link = ctx.attach_to;
  const Status st = s->initialize(ctx);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("an SAELeafspringAxle cannot be steered"), std::string::npos) << st.message;
}

// The rear file with `from` replaced by `to`: the registry's message.
std::string refusal_of(const char* file, const std::string& from, const std::string& to) {
  std::ifstream in(test::corpus_dir() / file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return {};
  text.replace(at, from.size(), to);
  test::TempFolder dir;
  dir.write("bad_sae.json", text);
  const LoadedConfig config(dir.path(), "bad_sae.json");
  Diagnostics d;
  EXPECT_FALSE(test::registry().instantiate(config.node(), {}, config.data(), d));
  return d.to_string();
}

TEST_F(SaeLeafCorpus, BadLeafDataIsRefusedNamingFileAndKey) {
  // a front leaf of no length: its clamp end on its hanger
  std::string m = refusal_of(kRear, "[0.044697881113434, 0.5142, 0.102479751287605]",
                             "[0.494081171752993, 0.5142, 0.1260]");
  EXPECT_EQ(m.rfind("bad_sae.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Leafspring/Location Clamp A: coincides with /Leafspring/Location Front Hanger"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension SAELeafspringAxle]"), std::string::npos) << m;
  // a shackle of no length
  m = refusal_of(kFront, "[-0.445529598035440, 0.3824, 0.189525823498473]",
                 "[-0.504548363001581, 0.3824, 0.073694975353985]");
  EXPECT_NE(m.find("/Leafspring/Location Shackle: coincides with /Leafspring/Location Rear Hanger"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("[Suspension SAEToeBarLeafspringAxle]"), std::string::npos) << m;
  // no leaf spring at all
  m = refusal_of(kRear, "\"Leafspring\":", "\"Leaf spring\":");
  EXPECT_NE(m.find("missing required key \"Leafspring\""), std::string::npos) << m;
  // no rear segment: a bias of 0 leaves the rear leaf without a rate
  m = refusal_of(kRear, "\"Stiffness Bias\":                             1",
                 "\"Stiffness Bias\":                             0");
  EXPECT_NE(m.find("/Leafspring/Stiffness Bias"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;
  // a leaf on the right side
  m = refusal_of(kRear, "[-0.504548363001581, 0.5142,", "[-0.504548363001581, -0.5142,");
  EXPECT_NE(m.find("/Leafspring/Location Shackle"), std::string::npos) << m;
  EXPECT_NE(m.find("left-side point"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive
