// The sprockets (SprocketSinglePin, SprocketDoublePin, SprocketBand) through
// the registry, and their contact element (plugins/tracks/common/
// sprocket_contact), against independent references:
//   - the gear spins up freely on its joint: alpha = T / (J_gear_y + J_axle);
//   - a pin pressed into a tooth gap with force F settles at the Hertz depth
//     of F/2 per gear plate, delta = (3 F / (8 E* sqrt(R*)))^(2/3);
//   - a frictionless impact never gains energy (restitution 1: it keeps it;
//     0.75: the pin rebounds at about 0.75 of its impact speed);
//   - at a large axle torque against a fixed pin the gear stops within its
//     gap (no tooth jumped) and the contact's moment on the gear balances
//     the torque;
//   - the lateral stop's force is the Hertz force of Chrono's stop
//     material at the guide's depth past the backlash;
//   - every corpus sprocket file loads and builds; bad profiles are refused
//     naming file and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <tuple>

#include "drivelines/driveline_rig.h"
#include "sprocket_contact.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

constexpr double kPi = std::numbers::pi;

// M113_SprocketSinglePin_Left.json's numbers, with the friction, restitution
// and teeth made replaceable
const std::string kSinglePin = R"json({
  "Name": "S",
  "Type": "Sprocket",
  "Template": "SprocketSinglePin",
  "Number Teeth": TEETH,
  "Gear Mass": 27.68,
  "Gear Inertia": [0.646, 0.883, 0.646],
  "Axle Inertia": 0.4,
  "Gear Separation": 0.225,
  "Lateral Backlash": 0.02,
  "Profile": {
    "Addendum Radius": 0.2605,
    "Arc Radius": ARC,
    "Arc Centers Radius": 0.3,
    "Assembly Radius": 0.245
  },
  "Contact Material": {
    "Coefficient of Friction": MU,
    "Coefficient of Restitution": CR,
    "Properties": { "Young Modulus": 1e9, "Poisson Ratio": 0.3 }
  }
})json";

std::string single_pin(const std::string& teeth = "10", const std::string& arc = "0.089",
                       const std::string& mu = "0.4", const std::string& cr = "0.75") {
  std::string t = test::with(kSinglePin, "TEETH", teeth);
  t = test::with(t, "ARC", arc);
  t = test::with(t, "MU", mu);
  return test::with(t, "CR", cr);
}

// A sprocket on a fixed chassis at the origin (world = vehicle = chassis
// axes), no gravity; optionally a pin body to engage.
struct SprocketRig {
  TempFolder dir;
  std::unique_ptr<LoadedConfig> config;
  System system;
  SubsystemPtr subsystem;
  BodyId chassis, pin_body{-1};

  SprocketSubsystem& sprocket() const { return static_cast<SprocketSubsystem&>(*subsystem); }

  void build(const std::string& text) {
    dir.write("sprocket.json", text);
    config = std::make_unique<LoadedConfig>(dir.path(), "sprocket.json");
    build(*config);
  }
  void build(const LoadedConfig& c) {
    Diagnostics d;
    subsystem = test::registry().instantiate(c.node(), {}, c.data(), d);
    ASSERT_TRUE(subsystem) << d.to_string();
    ASSERT_STREQ(subsystem->category(), "Sprocket");
    system.set_gravity(Vec3::Zero());
    BodySpec ch;
    ch.name = "chassis";
    ch.fixed = true;
    chassis = system.add_body(ch);
    BuildContext ctx{system};
    ctx.attach_to = chassis;
    ctx.chassis = chassis;
    const Status st = subsystem->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
  }
  // A pin (radius r, along y, on its body's centre) at p_W, moving at v_W.
  // Pins of radius r along y: each at (0, y, 0) on the body, half length hl.
  std::vector<std::pair<double, double>> pins_y_hl = {{0.0, 0.15}};

  void add_pin(const Vec3& p_W, double r, const ContactMaterial& m, double mass = 2.0, bool fixed = false,
               const Vec3& v_W = Vec3::Zero()) {
    BodySpec b;
    b.name = "pin";
    b.mass = mass;
    b.inertia_B = Vec3(0.01, 0.002, 0.01).asDiagonal();
    b.position_W = p_W;
    b.velocity_W = v_W;
    b.fixed = fixed;
    pin_body = system.add_body(b);
    SprocketEngagement e;
    for (const auto& [y, hl] : pins_y_hl) e.pins.push_back({pin_body, Vec3(0, y, 0), r, hl});
    e.material = m;
    const Status st = sprocket().engage({e}, system);
    ASSERT_TRUE(st.ok) << st.message;
  }
  double gear_spin() const { return system.body(sprocket().gear()).w_B.y(); }
  double gear_angle() const {
    const Mat3& R = system.body(sprocket().gear()).R_WB;
    return std::atan2(R(0, 2), R(0, 0));
  }
};

ContactMaterial shoe_material(double mu = 0.8, double cr = 0.75) {
  // the M113 single-pin shoe's "Cylinder Material"
  ContactMaterial m;
  m.friction = mu;
  m.restitution = cr;
  m.young_modulus = 1e9;
  m.poisson_ratio = 0.3;
  return m;
}

// E* of two materials of E = 1e9 Pa, nu = 0.3: 1 / (2 (1 - 0.09) / 1e9)
constexpr double kEStar = 1e9 / (2 * 0.91);
constexpr double kRStar = 0.1;  // Chrono's default effective radius for these contacts

TEST(Sprocket, GearSpinsUpFreelyUnderAnAxleTorque) {
  SprocketRig rig;
  rig.build(single_pin());
  if (HasFatalFailure()) return;
  const double T = 100, t = 0.5, h = 1e-3;
  rig.system.add_shaft_torque(rig.sprocket().axle(), T);
  rig.system.finalize();
  for (int i = 0; i < static_cast<int>(std::lround(t / h)); ++i) rig.system.step(h);
  // the axle and gear turn together: J_gear_y + J_axle = 0.883 + 0.4
  const double w = T * t / (0.883 + 0.4);
  EXPECT_NEAR(rig.system.shaft(rig.sprocket().axle()).speed, w, 1e-6 * w);
  EXPECT_NEAR(rig.gear_spin(), -w, 1e-6 * w);  // the axle turns with the gear about minus y
  EXPECT_EQ(rig.sprocket().num_teeth(), 10);
  EXPECT_DOUBLE_EQ(rig.sprocket().assembly_radius(), 0.245);
}

TEST(Sprocket, PinPressedIntoAGapSettlesAtTheHertzDepth) {
  SprocketRig rig;
  rig.build(single_pin());
  if (HasFatalFailure()) return;
  // gap 0 is straight below the gear centre, its root at RC - R = 0.211 m:
  // a pin of radius 0.015 m centred at z = -0.226 m just touches it
  const double r = 0.015, z0 = -(0.3 - 0.089) - r;
  rig.add_pin(Vec3(0, 0, z0), r, shoe_material());
  if (HasFatalFailure()) return;
  const double F = 1000;
  rig.system.add_external_force(rig.pin_body, Vec3(0, 0, F), Vec3(0, 0, z0));
  rig.system.finalize();
  for (int i = 0; i < 3000; ++i) rig.system.step(1e-4);
  // each plate carries F/2 = 4/3 E* sqrt(R*) delta^1.5
  const double delta = std::pow(3 * F / (8 * kEStar * std::sqrt(kRStar)), 2.0 / 3.0);
  ASSERT_NEAR(delta, 1.67e-4, 1e-6);
  const BodyKinematics& pin = rig.system.body(rig.pin_body);
  EXPECT_NEAR(pin.p_W.z() - z0, delta, 0.01 * delta);
  EXPECT_LT(pin.v_W.norm(), 1e-4);
  EXPECT_NEAR(pin.p_W.x(), 0, 1e-9);
  EXPECT_NEAR(pin.p_W.y(), 0, 1e-9);
}

// A pin shot radially into gap 0 at 0.5 m/s, frictionless: kinetic energy
// after the rebound never exceeds the energy before.
double rebound_ratio(const std::string& cr) {
  SprocketRig rig;
  rig.build(single_pin("10", "0.089", "0", cr));
  if (testing::Test::HasFatalFailure()) return NAN;
  const double r = 0.015, z0 = -(0.3 - 0.089) - r - 0.002, v0 = 0.5;
  rig.add_pin(Vec3(0, 0, z0), r, shoe_material(0.0, std::stod(cr)), 2.0, false, Vec3(0, 0, v0));
  if (testing::Test::HasFatalFailure()) return NAN;
  rig.system.finalize();
  const double e0 = rig.system.kinetic_energy();
  for (int i = 0; i < 400; ++i) rig.system.step(2.5e-5);  // 10 ms: in, out and clear again
  const BodyKinematics& pin = rig.system.body(rig.pin_body);
  EXPECT_LT(pin.p_W.z(), z0 + 0.002 - 1e-4);  // back out of contact
  // the integrator's error over the impact is far below 1e-4 of the energy
  EXPECT_LE(rig.system.kinetic_energy(), e0 * (1 + 1e-4));
  EXPECT_NEAR(rig.gear_spin(), 0, 1e-9);  // a radial impact does not turn the gear
  return -pin.v_W.z() / v0;
}

TEST(Sprocket, FrictionlessImpactNeverGainsEnergy) {
  const double elastic = rebound_ratio("1");
  EXPECT_GT(elastic, 0.97);
  EXPECT_LE(elastic, 1 + 1e-4);
  const double damped = rebound_ratio("0.75");
  EXPECT_GT(damped, 0.75 - 0.1);
  EXPECT_LT(damped, 0.75 + 0.1);
}

// The equilibrium of a gear driven against a fixed pin, by hand: in the
// gear's frame the pin sits at psi off gap 0's centre line, 0.226 m from
// the gear centre; each plate pushes it towards the gap arc's centre C (0.3
// m out) with the Hertz force of its depth, d - (R - r); the force's line
// passes through C, so its moment about the gear axis is 0.3 f n_x.
double moment_by_hand(double psi) {
  const double rc = 0.3, rho = 0.226, R = 0.089, r = 0.015;
  const double cx = rho * std::sin(psi), cz = -rho * std::cos(psi);
  const double dx = 0 - cx, dz = -rc - cz;
  const double d = std::hypot(dx, dz);
  const double depth = d - (R - r);
  if (depth <= 0) return 0;
  const double f = 4.0 / 3.0 * kEStar * std::sqrt(kRStar) * std::pow(depth, 1.5);
  return 2 * rc * f * std::abs(dx / d);
}

TEST(Sprocket, FullTorqueAgainstAFixedPinStopsWithinTheGapAndBalances) {
  SprocketRig rig;
  rig.build(single_pin("10", "0.089", "0"));  // frictionless, so that the gear comes to rest at the balance
  if (HasFatalFailure()) return;
  const double r = 0.015, z0 = -(0.3 - 0.089) - r;
  rig.add_pin(Vec3(0, 0, z0), r, shoe_material(0.0), 2.0, true);
  if (HasFatalFailure()) return;
  // 10 kN m on the axle, about what the M113's driveline gives a sprocket
  // in first gear at full throttle
  const double T = 1e4;
  rig.system.add_shaft_torque(rig.sprocket().axle(), T);
  rig.system.finalize();
  for (int i = 0; i < 2000; ++i) rig.system.step(5e-4);
  EXPECT_LT(std::abs(rig.gear_spin()), 1e-3);
  // the angle where the moment by hand balances T (bisection)
  double lo = 0, hi = 0.25;
  for (int i = 0; i < 100; ++i) (moment_by_hand(0.5 * (lo + hi)) < T ? lo : hi) = 0.5 * (lo + hi);
  const double psi = 0.5 * (lo + hi);
  EXPECT_NEAR(std::abs(rig.gear_angle()), psi, 1e-3 * psi);
  // within the gap: short of its half angle on the addendum circle, past
  // which the pin would climb onto a tooth (atan(x0 / y0), 16.3 deg)
  const double y0 = (0.2605 * 0.2605 + 0.09 - 0.089 * 0.089) / 0.6;
  EXPECT_LT(psi, 0.5 * std::atan2(std::sqrt(0.2605 * 0.2605 - y0 * y0), y0));
  // the contact's moment on the gear about its axis balances the axle's -T
  const auto f = rig.system.find_force_element("S_contact_0_pin");
  ASSERT_TRUE(f);
  const Eigen::VectorXd on_gear = rig.system.force_on_node(*f, 0);
  EXPECT_NEAR(on_gear[4], T, 1e-3 * T);
  EXPECT_NEAR(rig.sprocket().contact_torque(), T, 1e-3 * T);
}

TEST(Sprocket, DoublePinConnectorEndSettlesOnTheRootAtTheHertzDepth) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  const LoadedConfig config(test::corpus_dir(), "M113/sprocket/M113_SprocketDoublePin_Left.json");
  SprocketRig rig;
  rig.build(config);
  if (HasFatalFailure()) return;
  // tooth space 0 straight up; its flat root at C cos(b/2) + W sin(b/2) - R
  // (10 teeth, C = 0.2371, W = 0.0464, R = 0.0223): a connector end of
  // radius 0.02 m centred above it just touches it, clear of fillets and flanks
  const double b2 = std::numbers::pi / 10;
  const double root = 0.2371 * std::cos(b2) + 0.0464 * std::sin(b2) - 0.0223;
  ASSERT_NEAR(root, 0.217534, 1e-6);
  const double r = 0.02, z0 = root + r;
  // a one-connector double-pin shoe's end: pins at +-W/2 = +-0.139 m (the
  // M113 shoe's width, 0.2781 m), 0.01 m half long; each meets its own
  // plate only, so the two carry F/2 each as one pin across both plates would
  rig.pins_y_hl = {{0.13905, 0.01}, {-0.13905, 0.01}};
  rig.add_pin(Vec3(0, 0, z0), r, shoe_material());
  if (HasFatalFailure()) return;
  const double F = 2000;
  rig.system.add_external_force(rig.pin_body, Vec3(0, 0, -F), Vec3(0, 0, z0));
  rig.system.finalize();
  for (int i = 0; i < 3000; ++i) rig.system.step(1e-4);
  const double delta = std::pow(3 * F / (8 * kEStar * std::sqrt(kRStar)), 2.0 / 3.0);
  const BodyKinematics& pin = rig.system.body(rig.pin_body);
  EXPECT_NEAR(z0 - pin.p_W.z(), delta, 0.01 * delta);
  EXPECT_LT(pin.v_W.norm(), 1e-4);
}

// A fixed tread over the M113 band gear's notch 0 (along +x), its origin
// (the teeth's base) 5 mm outside the notch's mouth: its frame's z points
// to the gear centre (-x), its x along the belt (+z).
BodyId add_tread_over_notch_0(System& sys) {
  BodySpec b;
  b.name = "tread";
  b.fixed = true;
  const double h = std::asin(0.0275 / 0.24);
  b.position_W = Vec3(0.24 * std::cos(h) + 0.005, 0, 0);
  Mat3 R;
  R.col(0) = Vec3(0, 0, 1);
  R.col(1) = Vec3(0, 1, 0);
  R.col(2) = Vec3(-1, 0, 0);
  b.orientation_WB = Quat(R);
  return sys.add_body(b);
}

TEST(Sprocket, BandToothInANotchTakesTheAxleTorqueAndBalances) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  const LoadedConfig config(test::corpus_dir(), "M113/sprocket/M113_SprocketBand_Left.json");
  SprocketRig rig;
  rig.build(config);
  if (HasFatalFailure()) return;
  // a fixed tread tooth (the M113 band shoe's: base 0.055016, tip 0.013104,
  // height 0.04004, flank radius 0.05616) standing in notch 0
  const BodyId tread = add_tread_over_notch_0(rig.system);
  SprocketEngagement e;
  e.teeth.push_back({tread, Vec3::Zero(), 0.055016, 0.013104, 0.04004, 0.0508, 0.05616});
  e.material = shoe_material(0.0);
  ASSERT_TRUE(rig.sprocket().engage({e}, rig.system).ok);
  const double T = 2000;
  rig.system.add_shaft_torque(rig.sprocket().axle(), T);
  rig.system.finalize();
  for (int i = 0; i < 4000; ++i) rig.system.step(2.5e-4);
  // the gear turned until a notch flank met the tooth, and rests there,
  // well short of the half pitch (10.6 deg) that would pass the tooth
  EXPECT_LT(std::abs(rig.gear_spin()), 1e-3);
  EXPECT_GT(std::abs(rig.gear_angle()), 1e-4);
  EXPECT_LT(std::abs(rig.gear_angle()), 0.5 * std::numbers::pi / 17);
  EXPECT_NEAR(rig.sprocket().contact_torque(), T, 1e-3 * T);
}

TEST(Sprocket, BandTeethSideBySideTouchTheNotchesAsOne) {
  // Chrono's band contact is 2-D, in the gear's mid-plane, and tests a
  // tread once: the M113 tread's two teeth (at y = +-0.1334 m) must load
  // the gear as its one outline does
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  const LoadedConfig config(test::corpus_dir(), "M113/sprocket/M113_SprocketBand_Left.json");
  auto settle = [&](int teeth) {
    SprocketRig rig;
    rig.build(config);
    const BodyId tread = add_tread_over_notch_0(rig.system);
    SprocketEngagement e;
    for (int i = 0; i < teeth; ++i)
      e.teeth.push_back({tread, Vec3(0, teeth == 1 ? 0.0 : (i ? -0.1334 : 0.1334), 0), 0.055016, 0.013104, 0.04004,
                         0.0508, 0.05616});
    e.material = shoe_material(0.0);
    EXPECT_TRUE(rig.sprocket().engage({e}, rig.system).ok);
    rig.system.add_shaft_torque(rig.sprocket().axle(), 2000);
    rig.system.finalize();
    for (int i = 0; i < 2000; ++i) rig.system.step(2.5e-4);
    return rig.gear_angle();
  };
  const double one = settle(1), two = settle(2);
  EXPECT_GT(std::abs(one), 1e-4);  // the flank met the tooth
  EXPECT_EQ(one, two);
}

TEST(Sprocket, EngageTurnsTheTeethSoThatWrappedPinsSitInTheGaps) {
  SprocketRig rig;
  rig.build(single_pin());
  if (HasFatalFailure()) return;
  // a pin at the assembly radius 15 deg off gap 0's centre line: against the
  // file's phase it would sit 0.0897 m from the gap arc's centre, 0.0157 m
  // into the tooth (R - r = 0.074 m); with the teeth turned to it, 0.055 m
  // from the centre, clear
  const double a = -kPi / 2 + 15 * kPi / 180, RA = 0.245;
  const Vec3 p(RA * std::cos(a), 0, RA * std::sin(a));
  ASSERT_NEAR(std::hypot(p.x(), p.z() + 0.3) - 0.074, 0.0157, 1e-4);
  rig.add_pin(p, 0.015, shoe_material(), 2.0, true);
  if (HasFatalFailure()) return;
  rig.system.finalize();
  const auto f = rig.system.find_force_element("S_contact_0_pin");
  ASSERT_TRUE(f);
  EXPECT_EQ(rig.system.force_on_node(*f, 0).norm(), 0.0);
  // pushed 1 mm beyond the root along its gap's (turned) centre line, it touches
  SprocketRig deep;
  deep.build(single_pin());
  if (HasFatalFailure()) return;
  const double rho = 0.3 - 0.074 - 0.001;
  deep.add_pin(Vec3(rho * std::cos(a), 0, rho * std::sin(a)), 0.015, shoe_material(), 2.0, true);
  if (HasFatalFailure()) return;
  deep.system.finalize();
  const auto g = deep.system.find_force_element("S_contact_0_pin");
  ASSERT_TRUE(g);
  // each plate: 4/3 E* sqrt(R*) (1 mm)^1.5, radially outwards from the gear
  const double fn = 4.0 / 3.0 * kEStar * std::sqrt(kRStar) * std::pow(1e-3, 1.5);
  const Eigen::VectorXd on_pin = deep.system.force_on_node(*g, 1);
  EXPECT_NEAR((on_pin.head<3>() - 2 * fn * Vec3(std::cos(a), 0, std::sin(a))).norm(), 0, 1e-6 * fn);
}

// A free, weightless gear of the M113's sprocket mass and one shoe pin
// (radius 0.015 m, half length 0.15 m) at pin_W, and the single-pin contact
// spec between them (10 teeth, Chrono's M113 profile, plates 0.225 m apart).
struct GearAndPin {
  System sys;
  BodyId gear, pin;
  plugins::tracks::SprocketContactSpec spec;
  explicit GearAndPin(const Vec3& pin_W, const Quat& pin_orientation_W = Quat::Identity(), double radius = 0.015,
                      double half_length = 0.15, const Vec3& pin_velocity_W = Vec3::Zero()) {
    using namespace plugins::tracks;
    sys.set_gravity(Vec3::Zero());
    BodySpec g;
    g.name = "gear";
    g.mass = 27.68;
    g.inertia_B = Vec3(0.646, 0.883, 0.646).asDiagonal();
    gear = sys.add_body(g);
    BodySpec s;
    s.name = "pin";
    s.mass = 2;
    s.inertia_B = Vec3(0.01, 0.002, 0.01).asDiagonal();
    s.position_W = pin_W;
    s.orientation_WB = pin_orientation_W;
    s.velocity_W = pin_velocity_W;
    pin = sys.add_body(s);
    spec.name = "c";
    spec.gear = gear;
    spec.body = pin;
    spec.pins.push_back({pin, Vec3::Zero(), radius, half_length});
    spec.profile = std::make_shared<const GearProfile>(GearProfile::single_pin(10, 0.2605, 0.089, 0.3));
    spec.separation = 0.225;
    spec.material = detail::combine(shoe_material(), shoe_material());
  }
};

// Chrono's SMC one-step tangential law, by hand (Fleischmann, SBEL
// TR-2015-06; Chrono's ChDefaultContactForceTorqueSMC): for two M113
// cylinder materials (E = 1e9 Pa, nu = 0.3, restitution 0.75) at depth
// delta, with Chrono's R* = 0.1 m and mass m*, the viscous coefficient of the
// tangential force below the Coulomb cap over a displacement time h:
// G = E / (2 (1 + nu)), G* = 1 / (2 (2 - nu) / G), k_t = 8 G* sqrt(R* delta),
// g_t = -2 sqrt(5/6) beta sqrt(k_t m*), beta = ln e / sqrt(ln^2 e + pi^2).
double smc_tangential_by_hand(double delta, double mass, double h) {
  const double G = 1e9 / (2 * 1.3), Gstar = 1 / (2 * (2 - 0.3) / G);
  const double kt = 8 * Gstar * std::sqrt(kRStar * delta);
  const double beta = std::log(0.75) / std::sqrt(std::pow(std::log(0.75), 2) + kPi * kPi);
  const double gt = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * mass);
  return kt * h + gt;
}

// The pin-gear friction is Chrono's SMC one-step law when the materials ask
// for it (the tracked-vehicle files' do): a pin 1 mm into the bottom of gap
// 0, sliding along x at 0.01 m/s, feels on each plate the viscous force of
// the law below the Coulomb cap.
TEST(SprocketContact, FrictionIsChronosSmcOneStepLaw) {
  const double delta = 0.001, v = 0.01, h = 5e-4;
  GearAndPin rig(Vec3(0, 0, -(0.3 - 0.089) - 0.015 + delta), Quat::Identity(), 0.015, 0.15, Vec3(v, 0, 0));
  ContactMaterial m = shoe_material(0.4);
  m.friction_law = FrictionLaw::SmcOneStep;
  rig.spec.material = detail::combine(m, m);
  rig.spec.effective_mass = 27.68 * 2 / (27.68 + 2);
  rig.spec.step = std::make_shared<const double>(h);
  const plugins::tracks::SprocketContact c(rig.spec);
  rig.sys.finalize();
  const auto points = c.points(rig.sys.kinematics());
  ASSERT_EQ(points.size(), 2u);  // one a plate
  const double ft = smc_tangential_by_hand(delta, rig.spec.effective_mass, h) * v;
  const double fn = 4.0 / 3.0 * kEStar * std::sqrt(kRStar) * std::pow(delta, 1.5);
  ASSERT_LT(ft, 0.4 * fn);  // below the cap: the viscous branch
  for (const auto& p : points) {
    EXPECT_NEAR(p.depth, delta, 1e-9);
    EXPECT_NEAR(p.force_W.x(), -ft, 1e-6 * ft);
    EXPECT_NEAR(-p.force_W.z(), fn, 1e-6 * fn);  // out of the gear: down
  }
  // without a step only the damping acts (the first step of a run)
  rig.spec.step = nullptr;
  const auto damped = plugins::tracks::SprocketContact(rig.spec).points(rig.sys.kinematics());
  ASSERT_EQ(damped.size(), 2u);
  const double gt_v = smc_tangential_by_hand(delta, rig.spec.effective_mass, 0) * v;
  EXPECT_NEAR(damped[0].force_W.x(), -gt_v, 1e-6 * gt_v);
  // past the cap, Coulomb: mu f_n against the sliding
  GearAndPin fast(Vec3(0, 0, -(0.3 - 0.089) - 0.015 + delta), Quat::Identity(), 0.015, 0.15, Vec3(100, 0, 0));
  fast.spec = rig.spec;
  fast.spec.gear = fast.gear;
  fast.spec.body = fast.pin;
  fast.spec.pins.front().body = fast.pin;
  fast.spec.step = std::make_shared<const double>(h);
  fast.sys.finalize();
  const auto sliding = plugins::tracks::SprocketContact(fast.spec).points(fast.sys.kinematics());
  ASSERT_EQ(sliding.size(), 2u);
  EXPECT_NEAR(sliding[0].force_W.x(), -0.4 * fn, 1e-6 * fn);
}

// The sprocket file's law over the vehicle's step (advance(h), Chrono's
// ChSystem::GetStep), or over Motive's opt-in "Tangential Displacement
// Time" whatever the step: the pin's contact force on a rig built from the
// file, against the hand law.
TEST(Sprocket, TangentialDisplacementTimeHoldsThePinFrictionAtEveryStep) {
  const double delta = 0.001, v = 0.01, T = 5e-4;
  // step: the one advance(step) before; restored: the state saved by a rig
  // that took that step instead (a checkpoint's restart)
  auto pin_force_x = [&](const std::string& extra, double step, bool restored = false) {
    SprocketRig rig;
    std::string text = single_pin();
    text.insert(text.rfind('}'), extra);
    rig.build(text);
    ContactMaterial m = shoe_material(0.8);
    m.friction_law = FrictionLaw::SmcOneStep;
    rig.add_pin(Vec3(0, 0, -(0.3 - 0.089) - 0.015 + delta), 0.015, m, 2.0, false, Vec3(v, 0, 0));
    rig.system.finalize();
    if (restored) {
      SprocketRig before;
      before.build(text);
      EXPECT_TRUE(before.subsystem->advance(step).ok);
      std::vector<double> state(before.subsystem->num_states());
      EXPECT_EQ(state.size(), 1u);
      before.subsystem->save_state(state.data());
      rig.subsystem->restore_state(state.data());
    } else {
      EXPECT_TRUE(rig.subsystem->advance(step).ok);
    }
    for (int f = 0; f < rig.system.num_force_elements(); ++f)
      if (std::string(rig.system.force_element(ForceId{f}).kind()) == "SprocketContact")
        return rig.system.force_on_node(ForceId{f}, 1)[0];
    ADD_FAILURE() << "no SprocketContact";
    return 0.0;
  };
  const double m_star = 27.68 * 2 / (27.68 + 2);
  // two plates, each below the cap (mu 0.4 of the file against the pin's 0.8)
  const double at_T = -2 * smc_tangential_by_hand(delta, m_star, T) * v;
  const double at_1ms = -2 * smc_tangential_by_hand(delta, m_star, 1e-3) * v;
  EXPECT_NEAR(pin_force_x("", 1e-3), at_1ms, 1e-6 * std::abs(at_1ms));
  EXPECT_NEAR(pin_force_x("", 1e-3, true), at_1ms, 1e-6 * std::abs(at_1ms));
  EXPECT_NEAR(pin_force_x("", T), at_T, 1e-6 * std::abs(at_T));
  const std::string fixed = ", \"Tangential Displacement Time\": 5e-4\n";
  EXPECT_NEAR(pin_force_x(fixed, 1e-3), at_T, 1e-6 * std::abs(at_T));
  EXPECT_NEAR(pin_force_x(fixed, 1.25e-4), at_T, 1e-6 * std::abs(at_T));
}

TEST(Sprocket, NonPositiveTangentialDisplacementTimeIsRefusedNamingFileAndKey) {
  std::string text = single_pin();
  text.insert(text.rfind('}'), ", \"Tangential Displacement Time\": 0\n");
  const std::string m = test::refusal("zero_time.json", text);
  EXPECT_EQ(m.rfind("zero_time.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Tangential Displacement Time: expected a number > 0"), std::string::npos) << m;
}

TEST(SprocketContact, LateralStopIsTheHertzForceOfChronosStopMaterial) {
  using namespace plugins::tracks;
  System sys;
  sys.set_gravity(Vec3::Zero());
  BodySpec g;
  g.name = "gear";
  g.mass = 27.68;
  const BodyId gear = sys.add_body(g);
  BodySpec s;
  s.name = "shoe";
  s.mass = 18.02;
  s.position_W = Vec3(0, 0, -0.3);
  const BodyId shoe = sys.add_body(s);
  SprocketContactSpec spec;
  spec.name = "c";
  spec.gear = gear;
  spec.body = shoe;
  spec.profile = std::make_shared<const GearProfile>(GearProfile::single_pin(10, 0.2605, 0.089, 0.3));
  spec.separation = 0.225;
  spec.material = detail::combine(shoe_material(), shoe_material());
  spec.lateral = true;
  spec.backlash = 0.02;
  spec.outer_radius = 0.2605;
  spec.lateral_material = detail::combine(lateral_stop_material(), lateral_stop_material());
  spec.effective_mass = 27.68 * 18.02 / (27.68 + 18.02);
  // the guide 0.1 m up from the shoe (0.2 m from the gear centre, inside
  // its outer radius), 0.023 m to the left: 0.003 m past the backlash
  spec.guide_point_B = Vec3(0, 0.023, 0.1);
  const double depth = 0.003;
  auto element = std::make_unique<SprocketContact>(spec);
  const SprocketContact* c = element.get();
  sys.add_force_element(std::move(element));
  sys.finalize();
  const auto points = c->points(sys.kinematics());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_TRUE(points[0].lateral);
  EXPECT_NEAR(points[0].depth, depth, 1e-12);
  // E* = 1 / (2 (1 - 0.3^2) / 1e7), f = 4/3 E* sqrt(0.1) depth^1.5, along -y
  const double E = 1e7 / (2 * 0.91);
  const double f = 4.0 / 3.0 * E * std::sqrt(0.1) * std::pow(depth, 1.5);
  EXPECT_NEAR((points[0].force_W - Vec3(0, -f, 0)).norm(), 0, 1e-9 * f);
  // inside the backlash: nothing
  spec.guide_point_B = Vec3(0, 0.019, 0.1);
  EXPECT_TRUE(SprocketContact(spec).points(sys.kinematics()).empty());
}

TEST(SprocketContact, JacobianMatchesFiniteDifferences) {
  using namespace plugins::tracks;
  GearAndPin rig(Vec3(0.01, 0, -(0.3 - 0.089) - 0.015 + 0.001));  // 1 mm into gap 0, off centre
  System& sys = rig.sys;
  const BodyId pin = rig.pin;
  SprocketContactSpec& spec = rig.spec;
  spec.effective_mass = 1.86;
  const SprocketContact c(spec);
  sys.finalize();
  const KinematicsView base = sys.kinematics();
  std::vector<BodyKinematics> bodies(base.bodies.begin(), base.bodies.end());
  auto forces = [&](const std::vector<BodyKinematics>& b) {
    KinematicsView k{b, base.shafts, 0};
    std::vector<double> f(12, 0), K(144, 0), C(144, 0);
    ForceOutput out{f.data(), K.data(), C.data(), 12};
    c.evaluate(k, out);
    return std::make_tuple(f, K);
  };
  const auto [f0, K0] = forces(bodies);
  ASSERT_GT(std::abs(f0[8]), 1.0);  // the pin is pushed
  // the contact normal at the pin: from its centre towards gap 0's arc
  // centre (0, 0, -0.3); moving the pin along it keeps the normal, so
  // -dF/dx along n is the normal stiffness alone, which the block holds
  // (the normal's turning under sideways motion is left out of the
  // iteration matrix, as the kernel's contact does)
  const Vec3 n = (Vec3(0, 0, -0.3) - sys.body(pin).p_W).normalized();
  const double eps = 1e-9;
  std::vector<BodyKinematics> moved = bodies;
  moved[pin.index].p_W += eps * n;
  const auto [f1, K1] = forces(moved);
  for (int row = 0; row < 3; ++row) {
    const double fd = -(f1[6 + row] - f0[6 + row]) / eps;
    double k = 0;
    for (int col = 0; col < 3; ++col) k += K0[(6 + row) * 12 + 6 + col] * n[col];
    EXPECT_NEAR(k, fd, 1e-4 * std::abs(K0[8 * 12 + 8])) << "row " << row;
  }
  // and the block is symmetric
  for (int r = 0; r < 12; ++r)
    for (int c2 = 0; c2 < 12; ++c2) EXPECT_NEAR(K0[r * 12 + c2], K0[c2 * 12 + r], 1e-9 * std::abs(K0[8 * 12 + 8]));
}

// The element zeroes its blocks only when its last evaluation into them
// wrote a contact (writes_every_output): blocks of garbage are zeroed on the
// first call; a contact that ends leaves zero blocks, not its last values;
// the blocks of a contact equal those written into fresh zero blocks.
TEST(SprocketContact, BlocksAreZeroOutOfContactWhateverTheyHeldBefore) {
  using namespace plugins::tracks;
  GearAndPin rig(Vec3(0.01, 0, -(0.3 - 0.089) - 0.015 + 0.001));  // 1 mm into gap 0
  System& sys = rig.sys;
  const BodyId pin = rig.pin;
  SprocketContactSpec& spec = rig.spec;
  spec.effective_mass = 1.86;
  const SprocketContact c(spec);
  ASSERT_TRUE(c.writes_every_output());
  sys.finalize();
  const KinematicsView base = sys.kinematics();
  std::vector<BodyKinematics> touching(base.bodies.begin(), base.bodies.end()), apart = touching;
  apart[pin.index].p_W.z() -= 0.05;  // 5 cm out of the gap, below the gear
  std::vector<double> block(12 + 2 * 144, std::nan(""));
  ForceOutput out{block.data(), block.data() + 12, block.data() + 156, 12};
  auto all_zero = [&] { return std::all_of(block.begin(), block.end(), [](double x) { return x == 0.0; }); };
  c.evaluate(KinematicsView{apart, base.shafts, 0}, out);
  EXPECT_TRUE(all_zero()) << "garbage blocks out of contact";
  c.evaluate(KinematicsView{apart, base.shafts, 0}, out);
  EXPECT_TRUE(all_zero()) << "out of contact twice";
  c.evaluate(KinematicsView{touching, base.shafts, 0}, out);
  std::vector<double> fresh(12 + 2 * 144, 0.0);
  ForceOutput fresh_out{fresh.data(), fresh.data() + 12, fresh.data() + 156, 12};
  SprocketContact(spec).evaluate(KinematicsView{touching, base.shafts, 0}, fresh_out);
  ASSERT_GT(std::abs(fresh[8]), 1.0);
  EXPECT_EQ(block, fresh) << "a contact after a zero evaluation";
  c.evaluate(KinematicsView{apart, base.shafts, 0}, out);
  EXPECT_TRUE(all_zero()) << "the contact ended";
}

// The skip of far pins (their centre beyond outer + r + half_length +
// separation of the gear's centre) drops no contact: pins placed at random
// around the gear, tilted up to 60 degrees, touch exactly where the
// profile's own test, applied in both plates without any bound, finds them
// touching.
TEST(SprocketContact, FarPinsAreSkippedOnlyWhereNoPlateCanTouch) {
  using namespace plugins::tracks;
  const auto profile = std::make_shared<const GearProfile>(GearProfile::single_pin(10, 0.2605, 0.089, 0.3));
  const double separation = 0.225, radius = 0.015, half_length = 0.15;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int touching = 0, near_but_apart = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    // centres up to 0.7 m from the gear's (the bound is 0.65 m), axes
    // tilted about x and z
    const Vec3 a = 0.4 * Vec3(unit(rng), unit(rng), unit(rng));
    const Mat3 R = (Eigen::AngleAxisd(0.5 * unit(rng), Vec3::UnitX()) * Eigen::AngleAxisd(0.5 * unit(rng), Vec3::UnitZ()))
                       .toRotationMatrix();
    GearAndPin rig(a, Quat(R), radius, half_length);
    System& sys = rig.sys;
    SprocketContactSpec& spec = rig.spec;
    spec.profile = profile;
    spec.full_profile = true;
    spec.separation = separation;
    const SprocketContact c(spec);
    sys.finalize();
    // the reference: the pin's axis cut with each plate y = +-s/2 (gear
    // frame = world), kept where the cut lies on the pin, then the profile
    const Vec3 d = R.col(1);
    int expected = 0;
    for (double y : {0.5 * separation, -0.5 * separation}) {
      const double along = (y - a.y()) / d.y();
      if (std::abs(along) - half_length > 0.5 * separation) continue;
      const Vec3 cut = a + along * d;
      expected += static_cast<int>(profile->contacts(Vec2(cut.x(), cut.z()), radius, true).size());
    }
    const int found = static_cast<int>(c.points(sys.kinematics()).size());
    EXPECT_EQ(found, expected) << "pin at " << a.transpose();
    touching += expected > 0;
    near_but_apart += expected == 0 && a.norm() < 0.65;
  }
  // not vacuous: both sides of the bound are visited
  EXPECT_GT(touching, 20);
  EXPECT_GT(near_but_apart, 100);
}

TEST(SprocketCorpus, EverySprocketFileLoadsAndBuilds) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const char* t : {"SprocketSinglePin", "SprocketDoublePin", "SprocketBand"}) {
    for (const std::string& rel : test::corpus_files(t)) {
      SCOPED_TRACE(rel);
      const LoadedConfig config(test::corpus_dir(), rel);
      Diagnostics d;
      EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
      EXPECT_TRUE(d.empty()) << d.to_string();
      SprocketRig rig;
      rig.build(config);
      if (HasFatalFailure()) return;
      EXPECT_EQ(rig.sprocket().num_teeth(), static_cast<int>(config.value().find("Number Teeth")->number));
      EXPECT_DOUBLE_EQ(rig.sprocket().assembly_radius(),
                       config.value().find("Profile")->find("Assembly Radius")->number);
      EXPECT_DOUBLE_EQ(rig.system.body_mass(rig.sprocket().gear()), config.value().find("Gear Mass")->number);
      const BuildSummary b = rig.subsystem->built();
      EXPECT_EQ(b.bodies, 1);
      EXPECT_EQ(b.shafts, 1);
      EXPECT_EQ(b.joints, 2);
      ++built;
    }
  }
  EXPECT_GE(built, 10);  // M113 (3 templates x 2 sides), M113_RS (2), Marder (2)
}

TEST(Sprocket, ZeroTeethAreRefusedNamingFileAndKey) {
  const std::string m = test::refusal("no_teeth.json", single_pin("0"));
  EXPECT_EQ(m.rfind("no_teeth.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Number Teeth: expected an integer >= 1, got 0"), std::string::npos) << m;
  EXPECT_NE(m.find("[Sprocket SprocketSinglePin]"), std::string::npos) << m;
}

TEST(Sprocket, AProfileThatDoesNotCloseIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("wide_gaps.json", single_pin("10", "0.2"));
  EXPECT_EQ(m.rfind("wide_gaps.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Profile/Arc Radius: gap arcs of radius 0.2 m"), std::string::npos) << m;
  EXPECT_NE(m.find("the profile does not close"), std::string::npos) << m;
  EXPECT_NE(m.find("[Sprocket SprocketSinglePin]"), std::string::npos) << m;
  // the M113's gaps on 20 teeth do not fit either
  const std::string m20 = test::refusal("many_teeth.json", single_pin("20"));
  EXPECT_NE(m20.find("/Profile/Arc Radius:"), std::string::npos) << m20;
  EXPECT_NE(m20.find("(20 teeth)"), std::string::npos) << m20;
}

TEST(Sprocket, DoublePinAndBandProfilesAreCheckedToo) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  std::ifstream in(test::corpus_dir() / "M113/sprocket/M113_SprocketDoublePin_Left.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string m = test::refusal("dp.json", test::with(text, "0.0464", "0.02"));
  EXPECT_NE(m.find("/Profile/Arc Center Offset:"), std::string::npos) << m;
  EXPECT_NE(m.find("[Sprocket SprocketDoublePin]"), std::string::npos) << m;
  std::ifstream in2(test::corpus_dir() / "M113/sprocket/M113_SprocketBand_Left.json");
  std::string band((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  const std::string mb = test::refusal("band.json", test::with(band, "0.055", "0.1"));
  EXPECT_NE(mb.find("/Profile/Base Width:"), std::string::npos) << mb;
  EXPECT_NE(mb.find("[Sprocket SprocketBand]"), std::string::npos) << mb;
}

TEST(Sprocket, EngageRefusesAShoeWithNothingToEngage) {
  SprocketRig rig;
  rig.build(single_pin());
  if (HasFatalFailure()) return;
  const Status st = rig.sprocket().engage({SprocketEngagement{}}, rig.system);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("neither pins nor teeth"), std::string::npos) << st.message;
}

}  // namespace
}  // namespace motive
