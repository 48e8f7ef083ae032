// The FialaTire and TMsimpleTire plugins through the registry, on a wheel in
// a System: the corpus's files build; bad input is refused naming file and
// pointer; the static load sits at the spring's deflection; after a step in
// slip angle the slip state (and the Fiala force) rises as a first-order lag
// with time constant sigma / v (Pacejka, "Tire and Vehicle Dynamics", 3rd ed.,
// sec. 7.1) on Fiala's opt-in relaxation model, while its default
// steady-state model (Chrono's) has no lag; and a locked wheel pushed below friction comes to rest on its
// carcass spring at the deflection the closed forms give and does not creep.
#include "support/chrono_data.h"
#include "support/temp_dir.h"
#include "tires/tmsimple_van.h"
#include "motive/kernel/system.h"
#include "motive/registry/config_tree.h"
#include "motive/registry/plugin_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace motive {
namespace {

namespace fs = std::filesystem;
constexpr double g = 9.81;

// the HMMWV file's numbers with a linear spring, constant friction and
// shorter relaxation lengths (a lag that settles within the test), on the
// opt-in transient model: the lag, stand-still and carcass tests are its own
const char* kFiala = R"({
  "Name": "Rig Fiala", "Type": "Tire", "Template": "FialaTire", "Slip Model": "relaxation",
  "Mass": 37.6, "Inertia": [3.84, 6.69, 3.84], "Coefficient of Friction": 0.8,
  "Fiala Parameters": {
    "Unloaded Radius": 0.47, "Width": 0.318, "Vertical Damping": 7500, "Vertical Stiffness": 326332,
    "Rolling Resistance": 0.015, "CSLIP": 193929.0, "CALPHA": 50000.0, "UMIN": 0.9, "UMAX": 0.9,
    "X Relaxation Length": 0.5, "Y Relaxation Length": 1.0
  }
})";

// the same tire on the default model (Chrono's steady-state ChFialaTire)
const char* kFialaSteady = R"({
  "Name": "Rig Fiala", "Type": "Tire", "Template": "FialaTire",
  "Mass": 37.6, "Inertia": [3.84, 6.69, 3.84], "Coefficient of Friction": 0.8,
  "Fiala Parameters": {
    "Unloaded Radius": 0.47, "Width": 0.318, "Vertical Damping": 7500, "Vertical Stiffness": 326332,
    "Rolling Resistance": 0.015, "CSLIP": 193929.0, "CALPHA": 50000.0, "UMIN": 0.9, "UMAX": 0.9,
    "X Relaxation Length": 2.0, "Y Relaxation Length": 2.0
  }
})";

const char* const kTMsimple = test::kTMsimpleVan;

class Rig {
 public:
  // Reads `text` as tire.json (or `name` from `root`) through the registry.
  bool load(const std::string& text, const std::string& name = "tire.json", fs::path root = {}) {
    if (root.empty()) {
      root = fs::path(test_support::process_temp_dir()) / "fiala_tmsimple_rig";
      fs::create_directories(root);
      std::ofstream(root / name) << text;
    }
    data_ = DataPath::standard({root}, false);
    registry_.discover(diagnostics);
    if (diagnostics.has_errors()) return false;
    tree_ = ConfigTree::load(name, data_, diagnostics, false);
    if (tree_.nodes().size() != 1) return false;
    subsystem_ = registry_.instantiate(tree_.nodes()[0], {}, data_, diagnostics);
    return subsystem_ != nullptr;
  }
  TireSubsystem& tire() { return *static_cast<TireSubsystem*>(subsystem_.get()); }

  // A body `sled` on a prismatic along `heading_W` (horizontal), a carrier on
  // a vertical prismatic on it, the wheel on a revolute about world y (or
  // locked) on the carrier; all move with `velocity_W`, the wheel spins at `spin`.
  void build(double z0, double sled_mass, const Vec3& heading_W, const Vec3& velocity_W, double spin,
             bool locked = false) {
    const Vec3 p(0, 0, z0);
    BodySpec sled{"sled", sled_mass, Mat3::Identity() * 10, p};
    sled.velocity_W = velocity_W;
    sled_ = system.add_body(sled);
    Frame along;
    along.origin_W = p;
    along.R_WF.col(2) = heading_W.normalized();                 // z_F along the heading
    along.R_WF.col(0) = Vec3::UnitZ().cross(along.R_WF.col(2)); // horizontal
    along.R_WF.col(1) = along.R_WF.col(2).cross(along.R_WF.col(0));
    system.add_prismatic("sled", kGround, sled_, JointFrames(along));
    BodySpec carrier{"carrier", 400, Mat3::Identity() * 10, p};
    carrier.velocity_W = velocity_W;
    carrier_ = system.add_body(carrier);
    system.add_prismatic("slide", sled_, carrier_, JointFrames(Frame{p, Mat3::Identity()}));
    BodySpec wheel{"wheel", tire().mass(), tire().inertia().asDiagonal(), p};
    wheel.velocity_W = velocity_W;
    wheel.angular_velocity_B = Vec3(0, spin, 0);
    wheel_ = system.add_body(wheel);
    if (locked) {
      system.add_lock("braked axle", carrier_, wheel_, JointFrames(Frame{p, Mat3::Identity()}));
    } else {
      Frame axle;
      axle.origin_W = p;
      axle.R_WF = Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()).toRotationMatrix();
      system.add_revolute("axle", carrier_, wheel_, JointFrames(axle));
    }
    BuildContext ctx{system};
    ctx.attach_to = wheel_;
    ASSERT_TRUE(tire().initialize(ctx).ok);
    tire().set_step(1e-3);
    system.finalize();
  }

  // Steps h with `push` (world) on the sled; `each` sees the tire's report
  // after each synchronize, with its time.
  template <class Each>
  void run(double seconds, double h, const Vec3& push, Each each, double wheel_torque = 0) {
    for (int i = 0; i < static_cast<int>(seconds / h + 0.5); ++i) {
      system.clear_external_loads();
      const double t = system.time();
      const Status s = tire().synchronize(t, {});
      ASSERT_TRUE(s.ok) << s.message;
      each(t, tire().report());
      system.add_external_force(sled_, push, system.body(sled_).p_W);
      system.add_external_torque(wheel_, Vec3(0, wheel_torque, 0));
      system.step(h);
      ASSERT_TRUE(tire().advance(h).ok);
    }
  }
  void run(double seconds, double h, const Vec3& push = Vec3::Zero()) {
    run(seconds, h, push, [](double, const TireSubsystem::Report&) {});
  }

  System system;
  Diagnostics diagnostics;
  BodyId sled_, carrier_, wheel_;

 private:
  DataPath data_;
  PluginRegistry registry_{{MOTIVE_TEST_PLUGIN_DIR}};
  ConfigTree tree_;
  SubsystemPtr subsystem_;
};

constexpr double kLoad = (400 + 0) * g;  // the carrier; the wheel's own weight is added per tire

TEST(FialaTirePlugin, CarriesTheStaticLoadAtTheSpringsDeflection) {
  Rig rig;
  ASSERT_TRUE(rig.load(kFiala)) << rig.diagnostics.to_string();
  EXPECT_STREQ(rig.tire().category(), "Tire");
  EXPECT_EQ(rig.tire().num_states(), 3);  // the two slips, the vehicle step
  rig.build(0.46, 100, Vec3::UnitX(), Vec3::Zero(), 0);
  rig.run(2.0, 2e-3);
  const double dz = (kLoad + 37.6 * g) / 326332;
  EXPECT_NEAR(rig.system.body(rig.wheel_).p_W.z(), 0.47 - dz, 0.005 * dz);
}

TEST(TMsimpleTirePlugin, CarriesTheStaticLoadAtTheSpringsDeflection) {
  Rig rig;
  ASSERT_TRUE(rig.load(kTMsimple)) << rig.diagnostics.to_string();
  EXPECT_EQ(rig.tire().num_states(), 3);  // the two slips, the vehicle step
  rig.build(0.36, 100, Vec3::UnitX(), Vec3::Zero(), 0);
  rig.run(2.0, 2e-3);
  const double dz = (kLoad + 19.8 * g) / 163954;
  EXPECT_NEAR(rig.system.body(rig.wheel_).p_W.z(), 0.376 - dz, 0.005 * dz);
}

// The wheel rolls at v = 10 m/s along a heading turned by beta from its own
// (a step in slip angle at t = 0); `each` sees every report.
template <class Each>
void roll_at_slip_angle(const char* config, double r0, double stiffness, double beta_deg, double seconds,
                        Each each) {
  Rig rig;
  ASSERT_TRUE(rig.load(config)) << rig.diagnostics.to_string();
  const double beta = beta_deg * std::numbers::pi / 180, v = 10;
  const double dz = (kLoad + rig.tire().mass() * g) / stiffness;
  const Vec3 heading(std::cos(beta), std::sin(beta), 0);
  rig.build(r0 - dz, 1e6, heading, v * heading, v * std::cos(beta) / (r0 - dz / 3));
  rig.run(seconds, 1e-3, Vec3::Zero(), each);
}

// In the linear range the slip state is Pacejka's first-order lag,
// tan(alpha') = tan(beta) (1 - exp(-t / tau)) with tau = sigma / vx.
void expect_first_order_lag(const char* config, double r0, double stiffness, double sigma_alpha, bool fiala_force) {
  const double beta = 0.02, vx = 10 * std::cos(beta * std::numbers::pi / 180);  // deg, m/s
  const double tan_beta = std::tan(beta * std::numbers::pi / 180), tau = sigma_alpha / vx;
  int checked = 0;
  roll_at_slip_angle(config, r0, stiffness, beta, 4 * tau, [&](double t, const TireSubsystem::Report& r) {
    EXPECT_NEAR(std::tan(r.slip_angle), tan_beta * (1 - std::exp(-t / tau)), 5e-3 * tan_beta) << "t = " << t;
    if (fiala_force && t > 0) {
      // the brush model at the reported slips and load (constant mu = 0.9)
      const double mu_Fz = 0.9 * r.force_K.z();
      const double px = 193929.0 * r.longitudinal_slip / (3 * mu_Fz);
      const double py = -50000.0 * std::tan(r.slip_angle) / (3 * mu_Fz);
      const double psi = std::hypot(px, py);
      EXPECT_NEAR(r.force_K.y(), mu_Fz * (1 - std::pow(1 - psi, 3)) * py / psi, 1e-6 * mu_Fz) << "t = " << t;
      // rolling resistance opposes the spin: -fr Fz r_e
      EXPECT_NEAR(r.moment_K.y(), -0.015 * r.force_K.z() * (r0 - r.deflection / 3), 1e-9 * r.force_K.z());
    }
    ++checked;
  });
  EXPECT_GT(checked, 100);
}

TEST(FialaTirePlugin, SlipAngleStepRisesAsFirstOrderLagOfSigmaOverV) {
  expect_first_order_lag(kFiala, 0.47, 326332, 1.0, true);
}

// The default model has no lag despite the file's 2 m: from the first step
// the slip angle is the kinematic atan(vy / vx) and the forces are the
// ADAMS-style Fiala's at it (Chrono::Vehicle ChFialaTire, written out here:
// H = 1 - CALPHA |tan alpha| / (3 U Fz), Fy = -U Fz (1 - H^3),
// Mz = U Fz W (1 - H) H^3, U = 0.9 on a road of the file's friction,
// My = -RR Fz with the "Rolling Resistance" RR a lever arm, m).
TEST(FialaTirePlugin, SteadyStateModelHasNoSlipLag) {
  const double beta_deg = 2.0, beta = beta_deg * std::numbers::pi / 180;
  int checked = 0;
  double worst_lag = 0;
  roll_at_slip_angle(kFialaSteady, 0.47, 326332, beta_deg, 0.2, [&](double t, const TireSubsystem::Report& r) {
    worst_lag = std::max(worst_lag, std::fabs(r.slip_angle - beta));
    if (t < 0.05) return;  // the wheel's spin and the load settle in a few ms
    const double U_Fz = 0.9 * r.force_K.z();
    const double H = 1 - 50000.0 * std::tan(r.slip_angle) / (3 * U_Fz);
    EXPECT_NEAR(r.force_K.y(), -U_Fz * (1 - H * H * H), 1e-6 * U_Fz) << "t = " << t;
    EXPECT_NEAR(r.moment_K.z(), U_Fz * 0.318 * (1 - H) * H * H * H, 1e-6 * U_Fz) << "t = " << t;
    // ADAMS's rolling resistance: "Rolling Resistance" a lever arm, My = -RR Fz
    EXPECT_NEAR(r.moment_K.y(), -0.015 * r.force_K.z(), 1e-9 * r.force_K.z()) << "t = " << t;
    ++checked;
  });
  EXPECT_GT(checked, 100);
  EXPECT_LT(worst_lag, 1e-3 * beta);  // the kinematic slip angle from t = 0
}

TEST(FialaTirePlugin, SteadyStateModelHasNoStates) {
  Rig rig;
  ASSERT_TRUE(rig.load(kFialaSteady)) << rig.diagnostics.to_string();
  EXPECT_EQ(rig.tire().num_states(), 1);  // the vehicle step
}

TEST(TMsimpleTirePlugin, SlipAngleStepRisesAsFirstOrderLagOfSigmaOverV) {
  expect_first_order_lag(kTMsimple, 0.376, 163954, 0.6, false);
}

// Beyond the linear range: Pacejka's carcass spring k = C / sigma in series
// with the contact patch's characteristic F (sec. 7.1), integrated here by
// RK4 in its own variables: the carcass deflection q carries F = k q, the
// patch slips at tan(alpha') = F^-1(k q), and dq/dt = vy - vx tan(alpha').
// `inverse(Fz, F)` is the pure-slip characteristic inverted in closed form.
template <class Inverse>
void expect_carcass_model(const char* config, double r0, double stiffness, double tire_mass, double C_alpha_at,
                          double sigma_alpha, Inverse inverse) {
  const double Fz = kLoad + tire_mass * g;  // the static load
  const double beta = 3.0 * std::numbers::pi / 180;
  const double vx = 10 * std::cos(beta), vy = 10 * std::sin(beta);
  double q = 0, t_ref = 0, worst = 0, final_F = 0;
  const double tau = sigma_alpha / vx;
  roll_at_slip_angle(config, r0, stiffness, 3.0, 3 * tau, [&](double t, const TireSubsystem::Report& r) {
    const double k = C_alpha_at / sigma_alpha;
    const auto rate = [&](double qq) { return vy - vx * inverse(Fz, k * qq); };
    for (const double dt = 1e-5; t_ref < t - 1e-12; t_ref += dt) {
      const double k1 = rate(q), k2 = rate(q + dt / 2 * k1), k3 = rate(q + dt / 2 * k2), k4 = rate(q + dt * k3);
      q += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    worst = std::max(worst, std::fabs(-r.force_K.y() - k * q));
    final_F = k * q;
  });
  EXPECT_GT(final_F, 0);
  EXPECT_LT(worst, 0.01 * final_F);
}

TEST(FialaTirePlugin, LargeSlipAngleStepFollowsTheCarcassSpringModel) {
  // brush model: F = mu Fz (1 - (1 - psi)^3), tan(alpha) = 3 mu Fz psi / CALPHA
  expect_carcass_model(kFiala, 0.47, 326332, 37.6, 50000.0, 1.0, [](double Fz, double F) {
    const double mu_Fz = 0.9 * Fz;
    return 3 * mu_Fz * (1 - std::cbrt(1 - std::min(F / mu_Fz, 1.0))) / 50000.0;
  });
}

TEST(TMsimpleTirePlugin, LargeSlipAngleStepFollowsTheCarcassSpringModel) {
  const double Fz = kLoad + 19.8 * g, q = Fz / 2599.65;
  const auto quad = [&](double X1, double X2) { return (2 * X1 - X2 / 2) * q + (X2 / 2 - X1) * q * q; };
  const double dF0 = quad(38957.8, 52255.6), FM = quad(2621.49, 4679.53), FS = quad(2182.17, 3992.13);
  const double K = FM, B = std::numbers::pi - std::asin(FS / FM), A = K * B / dF0;
  expect_carcass_model(kTMsimple, 0.376, 163954, 19.8, dF0, 0.6, [=](double, double F) {
    return -A * std::log(1 - std::asin(std::min(F / K, 1.0)) / B);
  });
}

// A locked wheel pushed forward by a quarter of friction comes to rest on its
// carcass spring and stays: the sled moves push / k with k = C / sigma
// (Pacejka's carcass spring, sec. 7.1), and the slip state u = sigma kappa'
// holds the kappa' at which the characteristic gives the push.
void expect_no_creep(const char* config, double r0, double stiffness, double expected_state, double expected_x) {
  Rig rig;
  ASSERT_TRUE(rig.load(config)) << rig.diagnostics.to_string();
  const double dz = (kLoad + rig.tire().mass() * g) / stiffness;
  rig.build(r0 - dz, 50, Vec3::UnitX(), Vec3::Zero(), 0, true);
  const Vec3 push(1000, 0, 0);
  rig.run(3.0, 2e-3, push);
  const double x3 = rig.system.body(rig.sled_).p_W.x();
  double state[3];
  rig.tire().save_state(state);
  rig.run(7.0, 2e-3, push);
  const double x10 = rig.system.body(rig.sled_).p_W.x();
  EXPECT_NEAR(-state[0], expected_state, 1e-3 * expected_state);
  // (the sled's travel adds the locked wheel's small pitch in the kernel's joints)
  EXPECT_NEAR(x3, expected_x, 0.03 * expected_x);
  EXPECT_NEAR(x10, x3, 1e-6);  // no creep
  EXPECT_LT(std::fabs(rig.system.body(rig.sled_).v_W.x()), 1e-6);
}

TEST(FialaTirePlugin, LockedWheelPushedBelowFrictionDoesNotCreep) {
  // brush model: push = mu Fz (1 - (1 - psi)^3), kappa' = 3 mu Fz psi / CSLIP
  const double mu_Fz = 0.9 * (kLoad + 37.6 * g);
  const double psi = 1 - std::cbrt(1 - 1000 / mu_Fz);
  expect_no_creep(kFiala, 0.47, 326332, 0.5 * 3 * mu_Fz * psi / 193929.0, 1000 * 0.5 / 193929.0);
}

TEST(TMsimpleTirePlugin, LockedWheelPushedBelowFrictionDoesNotCreep) {
  // TMsimple at the load: the two-load quadratic, then K, B, A; push = F(s)
  const double Fz = kLoad + 19.8 * g, q = Fz / 2599.65;
  const auto quad = [&](double X1, double X2) { return (2 * X1 - X2 / 2) * q + (X2 / 2 - X1) * q * q; };
  const double dF0 = quad(48550.5, 104900), FM = quad(2912.91, 5573.65), FS = quad(2278.85, 4286.82);
  const double K = FM, B = std::numbers::pi - std::asin(FS / FM), A = K * B / dF0;
  const double s = -A * std::log(1 - std::asin(1000 / K) / B);
  expect_no_creep(kTMsimple, 0.376, 163954, 0.2 * s, 1000 * 0.2 / dF0);
}

// A wheel rolling at 10 m/s and driven by a torque T settles, without
// ringing, at the slip where the tire's force balances it about the axle:
// Fx (r0 - deflection) = T - fr Fz r_e.  `kappa_of(Fz, Fx)` is the model's
// pure-slip characteristic inverted in closed form.
template <class KappaOf>
void expect_steady_drive_slip(const char* config, double r0, double stiffness, double fr, KappaOf kappa_of) {
  Rig rig;
  ASSERT_TRUE(rig.load(config)) << rig.diagnostics.to_string();
  const double v = 10, T = 800;  // N m
  const double dz = (kLoad + rig.tire().mass() * g) / stiffness;
  rig.build(r0 - dz, 1e6, Vec3::UnitX(), Vec3(v, 0, 0), v / (r0 - dz / 3));
  double lo = 1e9, hi = -1e9;
  TireSubsystem::Report last;
  rig.run(3.0, 2e-3, Vec3::Zero(), [&](double t, const TireSubsystem::Report& r) {
    if (t > 2.5) lo = std::min(lo, r.longitudinal_slip), hi = std::max(hi, r.longitudinal_slip);
    last = r;
  }, T);
  const double Fz = last.force_K.z(), rho = r0 - last.deflection;
  const double Fx = (T - fr * Fz * (r0 - last.deflection / 3)) / rho;
  EXPECT_NEAR(last.force_K.x(), Fx, 2e-3 * Fx);
  const double kappa = kappa_of(Fz, Fx);
  EXPECT_NEAR(last.longitudinal_slip, kappa, 5e-3 * kappa);
  EXPECT_LT(hi - lo, 1e-3 * kappa);  // settled: no ringing of the spin on the carcass spring
}

TEST(FialaTirePlugin, DrivenWheelSettlesAtTheClosedFormSlip) {
  expect_steady_drive_slip(kFiala, 0.47, 326332, 0.015, [](double Fz, double Fx) {
    const double mu_Fz = 0.9 * Fz;
    return 3 * mu_Fz * (1 - std::cbrt(1 - Fx / mu_Fz)) / 193929.0;
  });
}

TEST(TMsimpleTirePlugin, DrivenWheelSettlesAtTheClosedFormSlip) {
  expect_steady_drive_slip(kTMsimple, 0.376, 163954, 0.015, [](double Fz, double Fx) {
    const double q = Fz / 2599.65;
    const auto quad = [&](double X1, double X2) { return (2 * X1 - X2 / 2) * q + (X2 / 2 - X1) * q * q; };
    const double dF0 = quad(48550.5, 104900), FM = quad(2912.91, 5573.65), FS = quad(2278.85, 4286.82);
    const double K = FM, B = std::numbers::pi - std::asin(FS / FM), A = K * B / dF0;
    return -A * std::log(1 - std::asin(Fx / K) / B);
  });
}

TEST(FialaAndTMsimpleTires, WheelsAtRestStayAtRest) {
  for (const char* config : {kFiala, kTMsimple}) {
    Rig rig;
    ASSERT_TRUE(rig.load(config)) << rig.diagnostics.to_string();
    const double r0 = rig.tire().unloaded_radius();
    rig.build(r0 - 0.01, 50, Vec3::UnitX(), Vec3::Zero(), 0);
    rig.run(5.0, 2e-3);
    EXPECT_LT(std::fabs(rig.system.body(rig.sled_).p_W.x()), 1e-9);
    EXPECT_LT(std::fabs(rig.system.body(rig.wheel_).w_B.y()), 1e-9);
  }
}

TEST(FialaTirePlugin, BadInputIsRefusedWithFileAndPointer) {
  Rig rig;
  std::string text = kFiala;
  text.replace(text.find("\"CALPHA\": 50000.0"), 17, "\"CALPHA\": -5");
  EXPECT_FALSE(rig.load(text, "bad_fiala.json"));
  const std::string d = rig.diagnostics.to_string();
  EXPECT_NE(d.find("bad_fiala.json"), std::string::npos) << d;
  EXPECT_NE(d.find("/Fiala Parameters/CALPHA"), std::string::npos) << d;
}

TEST(TMsimpleTirePlugin, BadInputIsRefusedWithFileAndPointer) {
  Rig rig;
  std::string text = kTMsimple;
  text.replace(text.find("\"Unloaded Radius [m]\": 0.376"), 28, "\"Unloaded Radius [m]\": 0");
  EXPECT_FALSE(rig.load(text, "bad_tmsimple.json"));
  const std::string d = rig.diagnostics.to_string();
  EXPECT_NE(d.find("bad_tmsimple.json"), std::string::npos) << d;
  EXPECT_NE(d.find("/Design/Unloaded Radius [m]"), std::string::npos) << d;
}

TEST(FialaAndTMsimpleTires, EveryCorpusFileBuildsAndCarriesItsLoad) {
  const fs::path corpus = motive_test::chrono_data_dir();
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "no Chrono vehicle data at " << corpus;
  for (const char* name : {"hmmwv/tire/HMMWV_FialaTire.json", "hmmwv/tire/HMMWV_Fiala_converted.json",
                           "generic/tire/FialaTire.json", "hmmwv/tire/HMMWV_TMsimpleTire.json",
                           "VW_microbus/json/van_TMsimpleTire.json", "VW_microbus/json/van_TMsimpleTireFull.json"}) {
    Rig rig;
    ASSERT_TRUE(rig.load("", name, corpus)) << name << "\n" << rig.diagnostics.to_string();
    EXPECT_EQ(rig.diagnostics.num_errors() + rig.diagnostics.num_warnings(), 0) << rig.diagnostics.to_string();
    // each carries a wheel at rest under load
    const double r0 = rig.tire().unloaded_radius();
    rig.build(r0 - 0.02, 100, Vec3::UnitX(), Vec3::Zero(), 0);
    // (the converted file's damping is light: the load's mean over 2 s to 4 s)
    double Fz_sum = 0;
    int n = 0;
    rig.run(4.0, 2e-3, Vec3::Zero(), [&](double t, const TireSubsystem::Report& r) {
      if (t >= 2) Fz_sum += r.force_K.z(), ++n;
    });
    const double z = rig.system.body(rig.wheel_).p_W.z();
    EXPECT_LT(z, r0) << name;
    EXPECT_GT(z, r0 - 0.1) << name;
    EXPECT_NEAR(Fz_sum / n, kLoad + rig.tire().mass() * g, 0.02 * kLoad) << name;
  }
}

}  // namespace
}  // namespace motive
