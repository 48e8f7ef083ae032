// The LuGreTire plugin through the registry, on a wheel in a System, against
// references worked in the test: the closed-form steady LuGre force of a
// disc (Canudas de Wit et al., IEEE TAC 1995, sec. 2: z_ss = v g / (sigma0
// |v|), F_ss = (g sign v + sigma2 v) Fn), the first-order relaxation at rate
// sigma0 |v| / g, pre-sliding at rest (z = F / (sigma0 Fn), no creep), the
// overturning moment of unequal disc loads on a cambered wheel, the small-
// slip stiffnesses of Motive's HMMWV file against Chrono's HMMWV Fiala data,
// and errors that name file and pointer.
//
// "Frozen" tests never step the System: the wheel's kinematics stay as
// built, and synchronize()/advance() evolve the bristles alone.
#include "support/temp_dir.h"
#include "motive/kernel/system.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace motive {
namespace {

namespace fs = std::filesystem;

// Chrono's HMMWV LuGre numbers, written out again for the references
constexpr double kR0 = 0.46101, kK = 326332;
struct Dir {
  double sigma0, sigma1, sigma2, Fc, Fs, vs;
};
constexpr Dir kX{181, 1, 0.02, 0.75, 0.84, 0.035};
constexpr Dir kY{60, 0.1, 0.002, 0.75, 0.84, 0.035};
// g(v), alpha = 1/2 (Canudas de Wit & Tsiotras 1999)
double g(const Dir& d, double v) { return d.Fc + (d.Fs - d.Fc) * std::exp(-std::sqrt(std::fabs(v / d.vs))); }
double sign(double v) { return v > 0 ? 1 : -1; }

std::string tire_json(int discs, double damping, double kappa_y = 0) {
  return R"({"Name": "Rig Tire", "Type": "Tire", "Template": "LuGreTire",
  "Radius [m]": 0.46101, "Width [m]": 0.254, "Mass [kg]": 37.6, "Inertia [kg.m2]": [3.84, 6.69, 3.84],
  "Number Of Discs": )" + std::to_string(discs) + R"(, "Normal Stiffness [N/m]": 326332,
  "Normal Damping [N.s/m]": )" + std::to_string(damping) + R"(,
  "Friction": {
    "Longitudinal": {"sigma0 [1/m]": 181, "sigma1 [s/m]": 1, "sigma2 [s/m]": 0.02, "Fc": 0.75, "Fs": 0.84, "vs [m/s]": 0.035},
    "Lateral": {"sigma0 [1/m]": 60, "sigma1 [s/m]": 0.1, "sigma2 [s/m]": 0.002, "Fc": 0.75, "Fs": 0.84, "vs [m/s]": 0.035,
                "kappa [1/m]": )" + std::to_string(kappa_y) + "}}}";
}

class LuGreTirePlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test_support::process_temp_dir()) / "lugre_tire_plugin";
    fs::create_directories(dir_);
    data_ = DataPath::standard({dir_}, false);
    Diagnostics d;
    registry_.discover(d);
    ASSERT_FALSE(d.has_errors()) << d.to_string();
  }

  // The tire from `text` written to `file`; null (and the messages in
  // `errors`) when refused.
  SubsystemPtr make(const std::string& text, const std::string& file = "tire.json", std::string* errors = nullptr) {
    std::ofstream(dir_ / file) << text;
    Diagnostics d;
    tree_ = ConfigTree::load(file, data_, d, false);
    if (tree_.nodes().size() != 1) {
      if (errors) *errors = d.to_string();
      return nullptr;
    }
    Diagnostics v;
    SubsystemPtr t = registry_.instantiate(tree_.nodes()[0], {}, data_, v);
    if (errors) *errors = v.to_string();
    return t;
  }

  TireSubsystem& tire() { return *static_cast<TireSubsystem*>(tire_.get()); }

  // A free wheel body at p_W, rolled about x by `camber`, with velocity and spin.
  void build_frozen(int discs, const Vec3& p_W, const Vec3& v_W, double spin, double camber = 0,
                    double kappa_y = 0) {
    tire_ = make(tire_json(discs, 348, kappa_y));
    ASSERT_TRUE(tire_);
    attach_frozen(p_W, v_W, spin, camber);
  }

  // The wheel body for the tire already in tire_.
  void attach_frozen(const Vec3& p_W, const Vec3& v_W, double spin, double camber = 0) {
    BodySpec wheel;
    wheel.name = "wheel";
    wheel.mass = 37.6;
    wheel.inertia_B = Vec3(3.84, 6.69, 3.84).asDiagonal();
    wheel.position_W = p_W;
    wheel.orientation_WB = Quat(Eigen::AngleAxisd(camber, Vec3::UnitX()));
    wheel.velocity_W = v_W;
    wheel.angular_velocity_B = Vec3(0, spin, 0);
    wheel_ = system_.add_body(wheel);
    system_.finalize();
    BuildContext ctx{system_};
    ctx.attach_to = wheel_;
    ASSERT_TRUE(tire_->initialize(ctx).ok);
  }

  // synchronize and advance with the kinematics held
  void hold(double seconds, double h) {
    const int n = static_cast<int>(seconds / h + 0.5);
    for (int i = 0; i < n; ++i) {
      system_.clear_external_loads();
      ASSERT_TRUE(tire_->synchronize(0, {}).ok);
      ASSERT_TRUE(tire_->advance(h).ok);
    }
    system_.clear_external_loads();
    ASSERT_TRUE(tire_->synchronize(0, {}).ok);
  }

  fs::path dir_;
  DataPath data_;
  PluginRegistry registry_{{MOTIVE_TEST_PLUGIN_DIR}};
  ConfigTree tree_;
  SubsystemPtr tire_;
  System system_;
  BodyId wheel_;
};

TEST_F(LuGreTirePlugin, IsATireWithTwoBristleStatesPerDisc) {
  tire_ = make(tire_json(3, 348));
  ASSERT_TRUE(tire_);
  EXPECT_STREQ(tire_->category(), "Tire");
  EXPECT_EQ(tire_->num_states(), 6);
  EXPECT_EQ(tire().unloaded_radius(), kR0);
  EXPECT_EQ(tire().width(), 0.254);
  EXPECT_EQ(tire().mass(), 37.6);
}

// One disc rolling at 5 m/s with a constant slip velocity, held long enough
// for the bristles to settle: the closed-form steady force.
TEST_F(LuGreTirePlugin, SteadyForceOfOneDiscIsTheClosedForm) {
  const double pen = 0.012;                          // m into the ground
  const double rho = kR0 - pen;                      // centre to contact point
  for (const double vr_x : {0.02, -0.4, 2.0}) {
    const double vr_y = -0.1;                        // the wheel drifts left at 0.1 m/s
    const double vx = 5, omega = (vx + vr_x) / rho;  // v_r = rho omega - vx
    system_ = System();
    build_frozen(1, Vec3(0, 0, kR0 - pen), Vec3(vx, -vr_y, 0), omega);
    hold(20.0, 1e-2);  // the slowest relaxation, at 0.02 m/s, takes 0.22 s
    const TireSubsystem::Report r = tire().report();
    ASSERT_TRUE(r.in_contact);
    const double Fn = kK * pen;
    EXPECT_NEAR(r.force_K.z(), Fn, 1e-9 * Fn);
    EXPECT_NEAR(r.force_K.x(), (g(kX, vr_x) * sign(vr_x) + kX.sigma2 * vr_x) * Fn, 1e-9 * Fn) << vr_x;
    EXPECT_NEAR(r.force_K.y(), (g(kY, vr_y) * sign(vr_y) + kY.sigma2 * vr_y) * Fn, 1e-9 * Fn) << vr_x;
    double z[2];
    tire_->save_state(z);
    EXPECT_NEAR(z[0], vr_x * g(kX, vr_x) / (kX.sigma0 * std::fabs(vr_x)), 1e-12);
    EXPECT_NEAR(z[1], vr_y * g(kY, vr_y) / (kY.sigma0 * std::fabs(vr_y)), 1e-12);
    // the report's slips are the practical ones of the wheel centre
    EXPECT_NEAR(r.longitudinal_slip, vr_x / vx, 1e-9);
    EXPECT_NEAR(r.slip_angle, std::atan(-vr_y / vx), 1e-9);
  }
}

// With the transport term the rolling disc's steady lateral force at a small
// slip angle is the lumped model's (Canudas de Wit et al. 2003, sec. 4):
// z_ss = v / (sigma0 |v| / g + kappa r omega), F = (sigma0 z_ss + sigma2 v) Fn.
TEST_F(LuGreTirePlugin, TransportTermGivesAFiniteCorneringStiffness) {
  const double pen = 0.012, rho = kR0 - pen, vx = 12, vy = 12 * std::tan(0.01), kappa = 3;
  const double omega = vx / rho;  // free rolling
  build_frozen(1, Vec3(0, 0, kR0 - pen), Vec3(vx, vy, 0), omega, 0, kappa);
  hold(2.0, 1e-3);
  const double Fn = kK * pen, v = -vy;
  const double z_ss = v / (kY.sigma0 * std::fabs(v) / g(kY, v) + kappa * omega * rho);
  EXPECT_NEAR(tire().report().force_K.y(), (kY.sigma0 * z_ss + kY.sigma2 * v) * Fn, 1e-9 * Fn);
  // well inside the friction limit: about 20 % of g Fn at 0.01 rad, where
  // the point-contact law (kappa = 0) would give all of it
  EXPECT_LT(std::fabs(tire().report().force_K.y()), 0.3 * g(kY, v) * Fn);
  EXPECT_NEAR(tire().report().force_K.x(), 0, 1e-9 * Fn);
}

// Motive's HMMWV LuGre tire (configs/vehicles/hmmwv/HMMWV_LuGreTire.yaml)
// has the small-slip stiffnesses its file aims at: those of Chrono's HMMWV
// Fiala tire (hmmwv/tire/HMMWV_FialaTire.json: CSLIP 193929 N, CALPHA
// 50000 N/rad) at the 6.3 kN wheel load, within 5 % (the Stribeck term
// sigma0 |v| / g takes 1.5 % (y) and 4 % (x) off sigma0 Fz / kappa at 0.001).
TEST_F(LuGreTirePlugin, HmmwvFileHasTheSlipStiffnessesOfChronosFialaTire) {
  std::ifstream in(fs::path(MOTIVE_CONFIGS) / "vehicles/hmmwv/HMMWV_LuGreTire.yaml");
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  ASSERT_FALSE(text.empty());
  const double Fz = 6300, pen = Fz / (3 * kK), rho = kR0 - pen, vx = 12, slip = 0.001;
  for (int axis : {0, 1}) {
    system_ = System();
    std::string errors;
    tire_ = make(text, "HMMWV_LuGreTire.yaml", &errors);
    ASSERT_TRUE(tire_) << errors;
    // x: driven at v_r = slip vx; y: free rolling at the slip angle
    const double omega = (axis == 0 ? vx * (1 + slip) : vx) / rho;
    attach_frozen(Vec3(0, 0, kR0 - pen), Vec3(vx, axis == 1 ? -vx * std::tan(slip) : 0, 0), omega);
    hold(1.0, 1e-3);
    const TireSubsystem::Report r = tire().report();
    EXPECT_NEAR(r.force_K.z(), Fz, 1e-6 * Fz);
    if (axis == 0) EXPECT_NEAR(r.force_K.x() / slip, 193929, 0.05 * 193929);
    else EXPECT_NEAR(r.force_K.y() / slip, 50000, 0.05 * 50000);
  }
}

// From rest, at a small constant slip velocity, z(t) = z_ss (1 - exp(-t/tau))
// with tau = g / (sigma0 |v|), whatever the step; the force follows
// (sigma0 z + sigma1 dz/dt + sigma2 v) Fn with dz/dt = (z_ss - z) / tau.
TEST_F(LuGreTirePlugin, BristlesRelaxAtTheFirstOrderRate) {
  const double pen = 0.01, rho = kR0 - pen, vr = 0.005, vx = 3;
  build_frozen(1, Vec3(0, 0, kR0 - pen), Vec3(vx, 0, 0), (vx + vr) / rho);
  const double tau = g(kX, vr) / (kX.sigma0 * vr);  // about 0.9 s
  const double z_ss = g(kX, vr) / kX.sigma0;
  const double Fn = kK * pen;
  double t = 0;
  for (const double until : {0.1 * tau, 0.5 * tau, tau, 3 * tau}) {
    hold(until - t, (until - t) / 7);
    t = until;
    double z[2];
    tire_->save_state(z);
    const double expected = z_ss * (1 - std::exp(-t / tau));
    EXPECT_NEAR(z[0], expected, 1e-9 * z_ss) << t;
    const double rate = (z_ss - expected) / tau;
    EXPECT_NEAR(tire().report().force_K.x(), (kX.sigma0 * expected + kX.sigma1 * rate + kX.sigma2 * vr) * Fn,
                1e-6 * Fn)
        << t;
    EXPECT_EQ(z[1], 0);  // no lateral slip, no lateral bristle
  }
}

// Unequal disc loads on a wheel cambered by gamma: disc i at s_i across the
// width sinks by r0 cos(gamma) - z_c - s_i sin(gamma) and its contact point
// sits at y = s_i cos(gamma) + r0 sin(gamma); about the report's point
// (below the centre, y = r0 sin(gamma)) the loads give
// Mx = -k cos(gamma) sin(gamma) sum s_i^2: it stands the wheel back up.
TEST_F(LuGreTirePlugin, CamberGivesTheOverturningMomentOfUnequalDiscLoads) {
  for (const double gamma : {0.03, -0.05, 0.0}) {
    system_ = System();
    const double zc = kR0 * std::cos(gamma) - 0.015;
    build_frozen(3, Vec3(1, 2, zc), Vec3::Zero(), 0, gamma);
    hold(0, 1e-3);
    const TireSubsystem::Report r = tire().report();
    ASSERT_TRUE(r.in_contact);
    const double s[3] = {-0.127, 0, 0.127};
    double Fz = 0, Mx = 0;
    for (double si : s) {
      const double load = kK * (kR0 * std::cos(gamma) - zc - si * std::sin(gamma));
      ASSERT_GT(load, 0);
      Fz += load;
      Mx += (si * std::cos(gamma) + kR0 * std::sin(gamma) - kR0 * std::sin(gamma)) * load;
    }
    EXPECT_NEAR(r.point_W.y(), 2 + kR0 * std::sin(gamma), 1e-9);
    EXPECT_NEAR(r.force_K.z(), Fz, 1e-9 * Fz);
    EXPECT_NEAR(r.force_K.x(), 0, 1e-9);
    EXPECT_NEAR(r.force_K.y(), 0, 1e-9);
    EXPECT_NEAR(r.moment_K.x(), Mx, 1e-6 * std::fabs(Mx) + 1e-9) << gamma;
    EXPECT_NEAR(r.moment_K.x(), -kK * std::cos(gamma) * std::sin(gamma) * 2 * 0.127 * 0.127, 1e-6 * Fz);
    if (gamma != 0) {
      EXPECT_LT(r.moment_K.x() * gamma, 0);  // against the camber
    }
    EXPECT_NEAR(r.camber, gamma, 1e-12);
  }
}

// A wheel that cannot turn (slides on prismatic joints in x and z, as a
// locked wheel on a sled) carries its weight on one disc and is pushed along
// x.  Below static friction it comes to rest with the bristle holding
// exactly F / (sigma0 Fn), and does not creep; loaded slowly, its pre-sliding
// displacement is the quasi-static solution of dz/dx = -1 + sigma0 |z| / g
// (z < 0 as the road pushes back): x = -(g / sigma0) ln(1 - sigma0 |z| / g),
// a few per cent above |z| = F / (sigma0 Fn).  Above static friction it
// slides away.
class LuGreSled : public LuGreTirePlugin {
 protected:
  // The sled's x after `seconds` with a push ramped up to `push` over
  // `ramp` s; x_before at 1 s before the end.
  void run_pushed(double push, double ramp, double seconds, double& x_before, double& x_end) {
    tire_ = make(tire_json(1, 8000));  // well-damped vertical mode
    ASSERT_TRUE(tire_);
    const double m_wheel = 400, m_sled = 50, Fn = m_wheel * 9.81;
    const Vec3 p0(0, 0, kR0 - Fn / kK);  // at its static sag
    BodySpec sled;
    sled.name = "sled";
    sled.mass = m_sled;
    sled.inertia_B = Mat3::Identity() * 10;
    sled.position_W = p0;
    sled_ = system_.add_body(sled);
    Frame along_x;
    along_x.origin_W = p0;
    along_x.R_WF = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY()).toRotationMatrix();  // z_F along world x
    system_.add_prismatic("sled x", kGround, sled_, JointFrames(along_x));
    BodySpec wheel;
    wheel.name = "wheel";
    wheel.mass = m_wheel;
    wheel.inertia_B = Mat3::Identity() * 10;
    wheel.position_W = p0;
    wheel_ = system_.add_body(wheel);
    Frame up;
    up.origin_W = p0;
    system_.add_prismatic("slide", sled_, wheel_, JointFrames(up));
    BuildContext ctx{system_};
    ctx.attach_to = wheel_;
    ASSERT_TRUE(tire_->initialize(ctx).ok);
    system_.finalize();
    const double h = 1e-3;
    const int n = static_cast<int>(seconds / h + 0.5);
    for (int i = 0; i < n; ++i) {
      if (i == n - static_cast<int>(1.0 / h)) x_before = system_.body(sled_).p_W.x();
      system_.clear_external_loads();
      ASSERT_TRUE(tire_->synchronize(system_.time(), {}).ok);
      const double F = push * std::min(1.0, system_.time() / ramp);
      system_.add_external_force(sled_, Vec3(F, 0, 0), system_.body(sled_).p_W);
      system_.step(h);
      ASSERT_TRUE(tire_->advance(h).ok);
    }
    x_end = system_.body(sled_).p_W.x();
  }
  BodyId sled_;
};

TEST_F(LuGreSled, HoldsAForceBelowFrictionWithPreSlidingDisplacement) {
  const double Fn = 400 * 9.81, push = 0.05 * Fn;
  double x2 = 0, x3 = 0;
  run_pushed(push, 2.0, 4.0, x2, x3);
  const double z_hold = push / (kX.sigma0 * Fn);  // 0.28 mm
  double z[2];
  tire_->save_state(z);
  EXPECT_NEAR(z[0], -z_hold, 1e-3 * z_hold);  // the road pushes back: -z
  // g at the creeping speed (~0.1 mm/s) is Fs to within 0.5 %
  const double x_qs = -(kX.Fs / kX.sigma0) * std::log(1 - kX.sigma0 * z_hold / kX.Fs);
  EXPECT_NEAR(x3, x_qs, 0.02 * x_qs);
  EXPECT_GT(x3, 1.02 * z_hold);  // the bristle alone would give z_hold
  EXPECT_NEAR(x3, x2, 1e-3 * z_hold);  // no creep over the last second
  EXPECT_LT(std::fabs(system_.body(sled_).v_W.x()), 1e-5);
}

TEST_F(LuGreSled, SlidesAboveStaticFriction) {
  const double Fn = 400 * 9.81, push = 0.9 * Fn;  // > Fs Fn = 0.84 Fn
  double x1 = 0, x2 = 0;
  run_pushed(push, 1e-9, 2.0, x1, x2);
  // accelerates at about (0.9 - 0.75) Fn / 450 kg once sliding
  EXPECT_GT(x2 - x1, 0.5 * 0.5 * (0.9 - 0.84) * Fn / 450);
  EXPECT_GT(system_.body(sled_).v_W.x(), 0.5);
}

TEST_F(LuGreTirePlugin, StateSaveRestoreReproducesTheForce) {
  build_frozen(3, Vec3(0, 0, kR0 - 0.01), Vec3(4, 0.2, 0), 4 / (kR0 - 0.01));
  hold(0.05, 1e-3);
  std::vector<double> s(tire_->num_states());
  tire_->save_state(s.data());
  const Vec3 F = tire().report().force_K;
  hold(0.2, 1e-3);
  EXPECT_FALSE(tire().report().force_K.isApprox(F, 1e-6));
  tire_->restore_state(s.data());
  hold(0, 1e-3);
  EXPECT_TRUE(tire().report().force_K.isApprox(F, 1e-14));
}

TEST_F(LuGreTirePlugin, AirborneDiscsCarryNothingAndForgetTheirBristles) {
  build_frozen(3, Vec3(0, 0, kR0 + 0.01), Vec3(4, 0.2, 0), 0);
  hold(0.1, 1e-3);
  EXPECT_FALSE(tire().report().in_contact);
  std::vector<double> s(tire_->num_states(), 1.0);
  tire_->save_state(s.data());
  for (double v : s) EXPECT_EQ(v, 0);
}

TEST_F(LuGreTirePlugin, BadInputIsRefusedNamingFileAndPointer) {
  std::string errors;
  std::string text = tire_json(3, 348);
  text.replace(text.find("\"Fs\": 0.84"), 10, "\"Fs\": 0.5");  // longitudinal Fs below Fc
  EXPECT_FALSE(make(text, "bad_lugre.json", &errors));
  EXPECT_NE(errors.find("bad_lugre.json"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/Friction/Longitudinal/Fs"), std::string::npos) << errors;

  text = tire_json(0, 348);  // no disc
  EXPECT_FALSE(make(text, "bad_discs.json", &errors));
  EXPECT_NE(errors.find("bad_discs.json"), std::string::npos) << errors;
  EXPECT_NE(errors.find("/Number Of Discs"), std::string::npos) << errors;

  text = tire_json(3, -1);  // negative damping
  EXPECT_FALSE(make(text, "bad_damping.json", &errors));
  EXPECT_NE(errors.find("/Normal Damping [N.s~1m]"), std::string::npos) << errors;
}

}  // namespace
}  // namespace motive
