// Issue 14, item 5: the HMMWV (Motive's configs, 4WD, TMeasy, shafts
// powertrain) braked from 17.5 m/s on flat ground of friction 0.9
// (configs/scenarios/hmmwv_brake.yaml; docs/braking.md), checked against:
//  - momentum balance: over the slide (12 to 4 m/s) the deceleration of the
//    vehicle's centre of mass, measured from its velocities, equals the mean
//    of the four tire forces and the drag over the mass (1 %);
//  - a hand calculation per wheel from the files: the brake's capacity at
//    the tire (Maximum Torque / dynamic radius) against the tire's peak force
//    at its load after the transfer m a h / L (TMeasy's estimate for the
//    load index, Chrono::Vehicle ChTMeasyTire::GuessTruck80Par, scaled by the
//    road's friction over the tire's "Coefficient of Friction"): a wheel whose
//    brake exceeds its peak locks, and a locked tire pushes with its sliding
//    force, so the deceleration is the sum of the sliding forces and the drag
//    over the mass (3 %); stopped, it stays put (1 mm over 2.5 s, from 2 s after);
//  - the same after accelerating from rest to 17.5 m/s at full throttle (the
//    wheels, driveline and engine turning as driving left them);
//  - the same with Chrono's BrakeShafts files in place of the BrakeSimple ones.
#include "support/chrono_data.h"
#include "run_assembly.h"
#include "session.h"

#include "support/temp_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace motive {
namespace {

const fs::path kConfigs = fs::path(MOTIVE_SOURCE_DIR) / "configs";
const fs::path kCorpus = motive_test::chrono_data_dir();

// TMeasy's longitudinal peak and sliding force at load Fz, N, for the
// HMMWV's tire file (Load Index 108: 1000 kg; Truck): Rill's quadratic
// load law through the nominal load pn = 0.5 x 1000 kg x 9.81 and its
// double, the force coefficients of Chrono::Vehicle's GuessTruck80Par
// (release 9/10), times the road's friction over the file's 0.8.
struct TireByHand {
  double pn = 0.5 * 1000 * 9.81;
  double mu_scale = 0.9 / 0.8;
  double quadratic(double Fz, double y1, double y2) const {
    const double q = Fz / pn;
    return q * (2 * y1 - 0.5 * y2 - (y1 - 0.5 * y2) * q);
  }
  double peak(double Fz) const { return mu_scale * quadratic(Fz, 0.89965 * pn, 0.77751 * 2 * pn); }
  double sliding(double Fz) const { return mu_scale * quadratic(Fz, 0.46183 * pn, 0.42349 * 2 * pn); }
  // radial stiffness of the estimate: the payload at 16 % of the section height
  double stiffness() const { return 1000 * 9.81 / (0.16 * (0.4699 - 0.2095)); }
  double dynamic_radius(double Fz) const { return 0.4699 - Fz / stiffness() / 3; }  // Rill: r0 - dz/3
};

struct Sample {
  double t, v, Px, force_x;  // s, m/s (chassis, forward), kg m/s, N (tires + drag)
  double Fz[4], slip[4];
};

struct BrakingRun {
  double mass = 0, com_height = 0, com_x = 0;  // kg, m above ground, m (world x)
  double x_front = 0, x_rear = 0;              // contact points' x at the start, m
  double brake_start_x = 0, stop_x = 0;        // m
  double brake_start_v = 0;                    // m/s
  std::size_t brake_start_sample = 0;
  double stop_t = 0, settled_t = 0, settled_x = 0, end_t = 0, end_x = 0;  // s, m
  std::vector<Sample> samples;
};

// Runs the scenario; `brake_file` replaces the vehicle's four brake files
// when given (a copy of the vehicle file in a temporary folder).
// With `accelerate_to` > 0 the vehicle starts at rest, accelerates at full
// throttle to that speed, then brakes at `braking` (the driver file unused).
BrakingRun run_braking(const std::string& brake_file = "", double braking = 1, double accelerate_to = 0) {
  BrakingRun out;
  fs::path scenario = kConfigs / "scenarios/hmmwv_brake.yaml";
  if (!brake_file.empty() || braking != 1 || accelerate_to > 0) {
    const fs::path dir = fs::path(test_support::process_temp_dir()) /
                         ("hmmwv_brake_" + std::to_string(std::lround(100 * braking)) + (brake_file.empty() ? "" : "_shafts") +
                          (accelerate_to > 0 ? "_from_rest" : ""));
    fs::create_directories(dir);
    std::ofstream(dir / "inputs.txt") << "0 0 0 0\n0.1 0 0 " << braking << "\n60 0 0 " << braking << "\n";
    std::ofstream(dir / "driver.json") << R"({ "Name": "brakes", "Type": "Driver", "Template": "DataDriver",
  "Data File": "inputs.txt" })";
    std::ifstream vin(kConfigs / "vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml");
    std::string vehicle{std::istreambuf_iterator<char>(vin), {}};
    for (const char* axle : {"Front", "Rear"}) {
      if (brake_file.empty()) break;
      const std::string from = std::string("vehicles/hmmwv/HMMWV_BrakeSimple_") + axle + ".yaml";
      for (std::string::size_type at; (at = vehicle.find(from)) != std::string::npos;)
        vehicle.replace(at, from.size(), brake_file);
    }
    std::ofstream(dir / "vehicle.yaml") << vehicle;
    std::ifstream sin(scenario);
    std::string s{std::istreambuf_iterator<char>(sin), {}};
    const std::string key = "vehicles/hmmwv/HMMWV_Vehicle_4WD.yaml";
    s.replace(s.find(key), key.size(), (dir / "vehicle.yaml").string());
    if (accelerate_to > 0) {
      const std::string speed = "Initial Forward Speed [m/s]: 17.5", duration = "Duration [s]: 9";
      s.replace(s.find(speed), speed.size(), "Initial Forward Speed [m/s]: 0");
      s.replace(s.find(duration), duration.size(), "Duration [s]: 40");
    }
    const std::string driver = "drivers/DataDriver_Brake.json";
    s.replace(s.find(driver), driver.size(), (dir / "driver.json").string());
    scenario = dir / "scenario.yaml";
    std::ofstream(scenario) << s;
  }
  const DataPath data = DataPath::standard({kConfigs, kCorpus}, false);
  Diagnostics d;
  const ConfigTree tree = ConfigTree::load(scenario.string(), data, d);
  EXPECT_FALSE(d.has_errors()) << d.to_string();
  PluginRegistry registry({MOTIVE_TEST_PLUGIN_DIR});
  registry.discover(d);
  const cli::RunSettings settings = cli::read_run_settings(tree.files()[0]->root, "", d);
  cli::RunAssembly a;
  EXPECT_TRUE(cli::instantiate_subsystems(a, tree, registry, data, d)) << d.to_string();
  if (d.has_errors()) return out;
  cli::build_system(a, settings);
  System& system = a.system;

  std::vector<Subsystem*> loop{a.vehicle.get()};
  for (auto& t : a.tires) loop.push_back(t.get());
  if (a.engine) loop.push_back(a.engine.get());
  if (a.transmission) loop.push_back(a.transmission.get());
  loop.push_back(a.terrain.get());
  auto* driver = static_cast<DriverSubsystem*>(a.driver.get());
  const double h = settings.step;
  const long steps = std::lround(settings.duration / h);
  bool braking_on = false;
  for (long i = 0; i <= steps; ++i) {
    const BodyKinematics& c = system.body(a.chassis);
    VehicleState state;
    state.time = system.time();
    state.forward_speed = c.v_W.dot(c.R_WB.col(0));
    driver->observe(state);
    EXPECT_TRUE(driver->synchronize(state.time, {}).ok);
    DriverInputs in = driver->inputs();
    if (accelerate_to > 0) {
      if (!braking_on && state.forward_speed < accelerate_to) in = DriverInputs{0, 1, 0, 0};
      else in = DriverInputs{0, 0, braking, 0};
    }
    if (!braking_on && in.braking > 0) {
      // the vehicle's mass, centre of mass and wheelbase as the brakes come on
      braking_on = true;
      out.brake_start_x = c.p_W.x();
      out.brake_start_v = state.forward_speed;
      out.brake_start_sample = out.samples.size();
      Vec3 mp = Vec3::Zero();
      for (int b = 1; b < system.num_bodies(); ++b) {
        out.mass += system.body_mass(BodyId{b});
        mp += system.body_mass(BodyId{b}) * system.body(BodyId{b}).p_W;
      }
      out.com_height = mp.z() / out.mass;  // the ground is at z = 0
      out.com_x = mp.x() / out.mass;
      for (int k = 0; k < 4; ++k) (k < 2 ? out.x_front : out.x_rear) += 0.5 * system.body(a.spindles[k]).p_W.x();
    }
    if (i == steps) break;
    system.clear_external_loads();
    for (Subsystem* s : loop) EXPECT_TRUE(s->synchronize(state.time, in).ok) << s->name();
    const Vec3 v = system.body(a.chassis).v_W;
    const Vec3 drag = -settings.drag * v.norm() * v;
    system.add_external_force(a.chassis, drag, system.body(a.chassis).p_W);
    Sample smp{};
    smp.t = state.time;
    smp.v = state.forward_speed;
    smp.Px = system.linear_momentum_W().x();
    smp.force_x = drag.x();
    for (int k = 0; k < 4; ++k) {
      const TireSubsystem::Report r = static_cast<const TireSubsystem*>(a.tires[k].get())->report();
      smp.force_x += (r.R_WK * r.force_K).x();
      smp.Fz[k] = r.force_K.z();
      smp.slip[k] = r.longitudinal_slip;
    }
    out.samples.push_back(smp);
    system.step(h);
    for (Subsystem* s : loop) EXPECT_TRUE(s->advance(h).ok) << s->name();
    if (braking_on && out.stop_x == 0 && system.body(a.chassis).v_W.x() <= 0) {
      out.stop_x = system.body(a.chassis).p_W.x();
      out.stop_t = system.time();
    }
    // where it stands 2 s after the stop (the pitch has settled)
    if (out.stop_t > 0 && out.settled_t == 0 && system.time() >= out.stop_t + 2) {
      out.settled_t = system.time();
      out.settled_x = system.body(a.chassis).p_W.x();
    }
    // and 2.5 s later
    if (out.settled_t > 0 && out.end_t == 0 && system.time() >= out.settled_t + 2.5) {
      out.end_t = system.time();
      out.end_x = system.body(a.chassis).p_W.x();
      break;
    }
  }
  return out;
}

// Checks one run against the momentum balance and the hand calculation.
// A wheel whose brake exceeds its tire's peak locks and pushes with the
// sliding force; one whose brake stays below rolls with the force that
// balances its torques: brake and rolling resistance (fr Fz r_D) against the
// tire's force, less what the slowing wheel's spin inertia gives back
// (J a / r_D^2; J: tire 6.69, rim 0.62, spindle 0.07, axle 0.4 kg m^2).
void check_against_hand_calculation(const BrakingRun& r, double max_brake_torque, double braking = 1,
                                    double hold_tolerance = 1e-3) {
  ASSERT_GT(r.samples.size(), 1000u);
  ASSERT_GT(r.mass, 2000);
  // the slide: from 12 m/s down to 4 m/s (the brakes full, the pitch settled)
  std::size_t i0 = 0, i1 = 0;
  for (std::size_t i = r.brake_start_sample; i < r.samples.size(); ++i) {
    if (!i0 && r.samples[i].v < 12) i0 = i;
    if (!i1 && r.samples[i].v < 4) i1 = i;
  }
  ASSERT_TRUE(i0 && i1 > i0 + 100) << "the vehicle did not brake from 12 to 4 m/s";
  const Sample &a = r.samples[i0], &b = r.samples[i1];
  // impulse of the tire forces and drag (trapezoidal over the steps)
  double impulse = 0, mean_force = 0, Fz_mean[4] = {0, 0, 0, 0}, locked[4] = {0, 0, 0, 0};
  for (std::size_t i = i0; i < i1; ++i) {
    const double dt = r.samples[i + 1].t - r.samples[i].t;
    impulse += 0.5 * (r.samples[i].force_x + r.samples[i + 1].force_x) * dt;
    for (int k = 0; k < 4; ++k) {
      Fz_mean[k] += r.samples[i].Fz[k] / (i1 - i0);
      locked[k] += (r.samples[i].slip[k] < -0.9) / double(i1 - i0);
    }
  }
  const double duration = b.t - a.t;
  mean_force = impulse / duration;
  // the deceleration of the centre of mass, measured from the velocities (the
  // chassis' own speed carries its pitch oscillation on top)
  const double decel = (a.Px - b.Px) / (r.mass * duration);
  EXPECT_NEAR(decel, -mean_force / r.mass, 0.01 * decel) << "deceleration = (tire forces + drag) / mass";
  EXPECT_NEAR((a.v - b.v) / duration, decel, 0.03 * decel) << "the chassis' deceleration";

  // the hand calculation, per wheel, at the loads after the transfer
  const TireByHand tire;
  const double g = 9.81, L = r.x_front - r.x_rear;
  const double front_share = (r.com_x - r.x_rear) / L;
  const double v_mid = 0.5 * (a.v + b.v);
  const double drag = 0.5 * 0.5 * 5.0 * 1.2 * v_mid * v_mid;  // the scenario's drag at the mean speed
  const double spin_inertia = 6.69 + 0.6243 + 0.07352 + 0.4, rolling_resistance = 0.015;
  double a_hand = decel, Fz[4], force[4];
  bool locks[4];
  for (int it = 0; it < 20; ++it) {
    const double transfer = r.mass * a_hand * r.com_height / L;  // N, from the rear axle to the front
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      const double axle = (k < 2 ? front_share : 1 - front_share) * r.mass * g + (k < 2 ? transfer : -transfer);
      Fz[k] = 0.5 * axle;
      const double rd = tire.dynamic_radius(Fz[k]);
      locks[k] = braking * max_brake_torque / rd > tire.peak(Fz[k]);
      force[k] = locks[k] ? tire.sliding(Fz[k])
                          : braking * max_brake_torque / rd + rolling_resistance * Fz[k] - spin_inertia * a_hand / (rd * rd);
      sum += force[k];
    }
    a_hand = (sum + drag) / r.mass;
  }
  for (int k = 0; k < 4; ++k) {
    const double capacity = braking * max_brake_torque / tire.dynamic_radius(Fz[k]);
    std::printf("wheel %d: Fz %.0f N by hand (%.0f simulated), brake %.0f N vs tire peak %.0f N: %s by hand "
                "(force %.0f N), locked %.0f %% of the slide\n",
                k, Fz[k], Fz_mean[k], capacity, tire.peak(Fz[k]), locks[k] ? "locks" : "rolls", force[k],
                100 * locked[k]);
    EXPECT_EQ(locks[k], locked[k] > 0.99) << "wheel " << k;
    if (!locks[k]) {
      EXPECT_LT(locked[k], 0.01) << "wheel " << k;
    }
  }
  // the axles' loads after the transfer (left and right may differ: the
  // engine's reaction rolls the chassis a little)
  for (int k = 0; k < 4; k += 2)
    EXPECT_NEAR(Fz_mean[k] + Fz_mean[k + 1], Fz[k] + Fz[k + 1], 0.03 * (Fz[k] + Fz[k + 1]))
        << (k ? "rear" : "front") << " axle: load after transfer";
  EXPECT_NEAR(decel, a_hand, 0.03 * a_hand) << "deceleration by hand: sliding forces and drag over the mass";
  // stopped, the brakes hold it without creep (statics: the brakes and tires
  // hold at rest)
  ASSERT_GT(r.settled_t, 0) << "it did not stop";
  ASSERT_GT(r.end_t, r.settled_t + 2) << "the run ended too soon after the stop";
  EXPECT_LT(std::abs(r.end_x - r.settled_x), hold_tolerance)
      << "moved after the stop, in " << r.end_t - r.settled_t << " s";
  std::printf("HMMWV braking: mass %.1f kg, centre of mass %.3f m high, wheelbase %.3f m; deceleration %.3f m/s^2 "
              "(hand %.3f); from %.2f m/s, stopped %.2f m after the brakes came on\n",
              r.mass, r.com_height, L, decel, a_hand, r.brake_start_v, r.stop_x - r.brake_start_x);
}

TEST(HmmwvBraking, LockedWheelsSlideAtTheHandCalculatedDeceleration) {
  const BrakingRun r = run_braking();
  check_against_hand_calculation(r, 4000);  // HMMWV_BrakeSimple_*: "Maximum Torque" 4000 N m
}

// The same stop from a driven state: from rest at full throttle to 17.5 m/s,
// then full brakes (the wheels, driveline and engine all turning as driving
// left them, where "Initial Forward Speed" starts the driveline's shafts at
// rest and the wheels much slower than rolling).
TEST(HmmwvBraking, AfterAcceleratingFromRestTo17_5) {
  const BrakingRun r = run_braking("", 1.0, 17.5);
  // stopped with the engine turning against its converter, the chassis still
  // settles by about 1.4 mm over those 2.5 s (and 0.6 mm over the next 6 s)
  check_against_hand_calculation(r, 4000, 1.0, 3e-3);
}

TEST(HmmwvBraking, WithChronosBrakeShaftsFiles) {
  if (!fs::exists(kCorpus / "hmmwv/brake/HMMWV_BrakeShafts_Front.json")) GTEST_SKIP() << "no Chrono corpus";
  // front and rear files are the same (4000 N m, 0.4 kg m^2)
  const BrakingRun r = run_braking("hmmwv/brake/HMMWV_BrakeShafts_Front.json");
  check_against_hand_calculation(r, 4000);
}

}  // namespace
}  // namespace motive
