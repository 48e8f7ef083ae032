// Vehicle TrackedVehicle with TrackAssemblySinglePin: Motive's M113
// (configs/vehicles/m113, the numbers of Chrono's single-pin M113 files)
// built as `motive run` builds it, on flat rigid ground.
//   - assembly: each wrapped track closes (every shoe's front pin on the
//     next shoe's rear pin within 1e-6 m, the last shoe's on the first's);
//   - parked and braked: the ground's normal forces on the shoes sum to the
//     vehicle's weight (sum of the body masses x g) within 0.5 %, and the
//     right side carries the left's plus its extra shoe within 1 %;
//   - full throttle: the speed rises, gears only shift up one at a time, the
//     shoes' torque on each sprocket is the engine's through the gear box
//     and the even split (hand calculation from the files);
//   - steering 0.5 yaws it left against the same run unsteered;
//   - 1 and 2 threads give bitwise the same state after 0.2 s;
//   - bad input (a chain too short for its wheels) is refused before the
//     run starts, naming the file and "Number Shoes".
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <tbb/global_control.h>

#include "tracks/tracked_run_util.h"

namespace motive {
namespace {

namespace fs = std::filesystem;
using m113::kConfigs;
using m113::M113;

TEST(TrackedVehicle, WrappedTracksCloseAtAssembly) {
  M113 m;
  ASSERT_TRUE(m.load("closure")) << m.d.to_string();
  m.build();
  const System& sys = m.a.system;
  for (int side = 0; side < 2; ++side) {
    const TrackAssemblySubsystem* t = m.track(side);
    ASSERT_TRUE(t);
    const int n = t->num_shoes();
    ASSERT_EQ(n, side == 0 ? 63 : 64);  // the files' numbers: the right running gear is 8.5 cm longer
    const double p = 0.154;
    double worst = 0;
    for (int k = 0; k < n; ++k) {
      const BodyKinematics& a = sys.body(t->shoe_body(k));
      const BodyKinematics& b = sys.body(t->shoe_body((k + 1) % n));
      const Vec3 front = a.point_W(Vec3(p / 2, 0, 0)), rear_of_next = b.point_W(Vec3(-p / 2, 0, 0));
      worst = std::max(worst, (front - rear_of_next).norm());
    }
    EXPECT_LT(worst, 1e-6) << "side " << side;
  }
  EXPECT_LT(sys.position_violation(), 1e-6);
}

TEST(TrackedVehicle, ParkedItsShoesCarryItsWeight) {
  M113 m;
  ASSERT_TRUE(m.load("parked")) << m.d.to_string();
  m.settings.integrator.fast_mode = true;
  m.build();
  // 4 s after the drop the braked chassis still rocks in pitch and surge
  // (period about 1.5 s, range halving every 2-3 s: bench/m113_checks.sh
  // parked), so the support is averaged over two of those periods and
  // compared with the weight plus the mean rate of change of the vertical
  // momentum over the span (Newton's second law for the whole vehicle)
  const test::Parked p = test::park(m, 4.0, 3.0);
  if (HasFatalFailure()) return;
  p.print();
  const double left = p.on_side[0], right = p.on_side[1], W = p.weight;
  EXPECT_NEAR(left + right, W + p.momentum_rate, 0.005 * W);
  EXPECT_NEAR(p.on_others, 0, 1e-9 * W);  // only the shoes touch the ground
  // left = right within 1 % of a side's load, but for the right track's
  // 64th shoe (18.02 kg: Chrono's right running gear is 8.5 cm longer)
  EXPECT_NEAR(right - left, 18.02 * 9.81, 0.01 * 0.5 * W);
  // the creep is reported, not checked (TrackedVehicleParked checks it once
  // the rocking has died out): the shoes slide on the SMC law, which is
  // viscous below its Coulomb cap
  for (int side = 0; side < 2; ++side) {
    const TrackAssemblySubsystem::Report r = m.track(side)->report();
    EXPECT_GT(r.shoes_in_ground_contact, 10) << side;
    std::printf("side %d: track tension %.1f N, %d shoes on the ground\n", side, r.idler_tension,
                r.shoes_in_ground_contact);
  }
}

// Braked 1 s, then full throttle with zero steering for `seconds`: the
// forward speed, the lateral offset from the start line and the gear, per
// output sample (every 0.1 s).
struct Drive {
  std::vector<double> t, speed, lateral, gear;
  // the mean of every step's sprocket torques (the shoes' torque on each
  // sprocket, the assembly's report, N m) from `mean_from` s: the
  // torque ripples at the shoe-passing frequency (0.154 m pitch: 10 Hz at
  // 1.5 m/s), which the 0.1 s samples would alias
  double mean_from = 2.5;
  std::array<double, 2> mean_torque{0, 0};
};
Drive drive_straight(M113& m, double seconds) {
  Drive out;
  const double h = m.settings.step;
  const long every = std::lround(0.1 / h);
  long i = 0, in_mean = 0;
  const Vec3 start = m.a.system.body(m.a.chassis).p_W;
  while (m.a.system.time() < 1 + seconds - 1e-9) {
    DriverInputs in;
    const double t = m.a.system.time();
    in.braking = t < 1 ? 1 : 0;
    in.throttle = t < 1 ? 0 : 1;
    m.step(in);
    if (::testing::Test::HasFatalFailure()) return out;
    if (m.a.system.time() > out.mean_from + 0.5 * h) {
      out.mean_torque[0] += m.track(0)->report().sprocket_torque;
      out.mean_torque[1] += m.track(1)->report().sprocket_torque;
      ++in_mean;
    }
    if (++i % every == 0) {
      const BodyKinematics& c = m.a.system.body(m.a.chassis);
      out.t.push_back(m.a.system.time());
      out.speed.push_back(c.v_W.dot(c.R_WB.col(0)));
      out.lateral.push_back(c.p_W.y() - start.y());
      out.gear.push_back(static_cast<TransmissionSubsystem*>(m.a.transmission.get())->current_gear());
    }
  }
  if (in_mean) out.mean_torque[0] /= in_mean, out.mean_torque[1] /= in_mean;
  return out;
}

TEST(TrackedVehicle, FullThrottleSpeedRisesAndGearsOnlyShiftUp) {
  // 1 s braked, then 3 s of full throttle (the 10 s run is the
  // scenario configs/scenarios/m113_accel.yaml; a test of that length costs
  // minutes), one linearized iteration a step of 0.5 ms, the scenario's.
  // (With the pin-gear friction regularized at v_s, before Chrono's SMC law
  // replaced it, that one iteration left the pin-gear contacts far from
  // balance at 0.5 ms and the vehicle gained speed 4x too fast; the test
  // then ran at 0.125 ms: docs/plugins.md, step convergence)
  M113 m;
  ASSERT_TRUE(m.load("straight", "vehicles/m113/M113_Vehicle_SinglePin.yaml", 5e-4)) << m.d.to_string();
  m.settings.integrator.fast_mode = true;
  m.build();
  const Drive d = drive_straight(m, 3);
  if (HasFatalFailure()) return;
  ASSERT_GT(d.t.size(), 35u);
  const auto at = [&](double t) {
    std::size_t k = 0;
    while (k + 1 < d.t.size() && d.t[k] < t) ++k;
    return k;
  };
  // the speed rises under throttle
  EXPECT_GT(d.speed[at(2.5)], 0.2);
  EXPECT_GT(d.speed.back(), d.speed[at(2.5)] + 0.05);
  // the shoes' torque on each sprocket against the hand calculation from
  // the files: in first gear far below the engine's power limit (156597 W /
  // 610.12 N m = 257 rad/s; the engine turns at 15-30 rad/s here) the
  // simple engine gives its 610.12 N m, the simple-map gear box's first
  // ratio 0.24 multiplies it by 1 / 0.24, the simple driveline splits it
  // evenly (Max Bias 1): 1271 N m a side, less the gear and axle inertia's
  // share (1.28 kg m2 x about 1 rad/s2); the mean over 2.5-4 s within 3 %
  const double expected = 610.12 / 0.24 / 2;
  EXPECT_NEAR(d.mean_torque[0], expected, 0.03 * expected) << "left";
  EXPECT_NEAR(d.mean_torque[1], expected, 0.03 * expected) << "right";
  // gears only go up, one at a time
  for (std::size_t k = 1; k < d.gear.size(); ++k) {
    EXPECT_GE(d.gear[k], d.gear[k - 1]) << "down-shift at t = " << d.t[k];
    EXPECT_LE(d.gear[k] - d.gear[k - 1], 1) << "skipped a gear at t = " << d.t[k];
  }
  double worst = 0;
  for (double y : d.lateral) worst = std::max(worst, std::abs(y));
  // reported, not checked: Chrono's M113 is not symmetric (its right
  // running gear is 8.5 cm longer, 64 shoes against 63)
  std::printf("speed %.2f m/s at 2.5 s, %.2f m/s at 4 s, gear %g; largest lateral drift %.3f m; sprocket torques "
              "%.1f / %.1f N m\n",
              d.speed[at(2.5)], d.speed.back(), d.gear.back(), worst, d.mean_torque[0], d.mean_torque[1]);
}

// Full throttle, steering `steering` from 1.5 s: the mean yaw rate (rad/s)
// and forward speed (m/s) over 2.5 s to 3 s.
std::pair<double, double> turn(double steering) {
  M113 m;
  EXPECT_TRUE(m.load("turn" + std::to_string(steering), "vehicles/m113/M113_Vehicle_SinglePin.yaml", 5e-4))
      << m.d.to_string();
  m.settings.integrator.fast_mode = true;
  m.build();
  double yaw_rate = 0;
  int samples = 0;
  while (m.a.system.time() < 3.0 - 1e-9) {
    DriverInputs in;
    in.throttle = 1;
    in.steering = m.a.system.time() >= 1.5 ? steering : 0.0;
    m.step(in);
    if (::testing::Test::HasFatalFailure()) return {0, 0};
    if (m.a.system.time() > 2.5) {
      yaw_rate += m.a.system.body(m.a.chassis).w_W().z();
      ++samples;
    }
  }
  const BodyKinematics& c = m.a.system.body(m.a.chassis);
  return {yaw_rate / samples, c.v_W.dot(c.R_WB.col(0))};
}

TEST(TrackedVehicle, SteeringHalfLeftTurnsLeft) {
  // against the same run unsteered (Chrono's M113 is not symmetric, so it
  // yaws a little on its own): steering 0.5 adds a positive (left, ISO
  // 8855) yaw rate (the turn is configs/scenarios/m113_turn.yaml)
  const auto [straight, v0] = turn(0.0);
  const auto [left, v] = turn(0.5);
  if (HasFatalFailure()) return;
  std::printf("yaw rate %.4f rad/s steered, %.4f unsteered, at %.2f m/s (radius %.1f m)\n", left, straight, v,
              std::abs(v / (left - straight)));
  EXPECT_GT(left - straight, 0.01);
}

TEST(TrackedVehicle, OneAndTwoThreadsGiveBitwiseTheSameRun) {
  std::vector<double> states[2];
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    M113 m;
    ASSERT_TRUE(m.load("threads" + std::to_string(threads))) << m.d.to_string();
    m.settings.integrator.threads = threads;
    m.settings.integrator.fast_mode = true;
    m.build();
    DriverInputs in;
    in.throttle = 1;
    for (int i = 0; i < 400; ++i) {
      m.step(in);
      if (HasFatalFailure()) return;
    }
    states[threads - 1] = m.a.system.save_state();
    const SolverStatistics st = m.a.system.solver_statistics();
    std::printf("KKT %d x %d, %ld nonzeros, %ld in L; %d contact pairs\n", st.kkt_size, st.kkt_size, st.kkt_nonzeros,
                st.factor_nonzeros, m.a.system.num_contact_pairs());
  }
  ASSERT_EQ(states[0].size(), states[1].size());
  for (std::size_t k = 0; k < states[0].size(); ++k) ASSERT_EQ(states[0][k], states[1][k]) << "state " << k;
}

TEST(TrackedVehicle, ChainTooShortIsRefusedNamingTheKey) {
  // a copy of the left assembly with 55 shoes (8.47 m, short of the 9.66 m
  // around the wheels), and a vehicle naming it
  M113 m;
  const fs::path dir = fs::temp_directory_path() / "motive-m113-short-files";
  fs::create_directories(dir);
  std::ifstream in(kConfigs / "vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml");
  std::string text{std::istreambuf_iterator<char>(in), {}};
  const std::string from = "Number Shoes: 63";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "Number Shoes: 55");
  std::ofstream(dir / "short_left.yaml") << text;
  std::ifstream vin(kConfigs / "vehicles/m113/M113_Vehicle_SinglePin.yaml");
  std::string vehicle{std::istreambuf_iterator<char>(vin), {}};
  const std::string left = "vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml";
  ASSERT_NE(vehicle.find(left), std::string::npos);
  vehicle.replace(vehicle.find(left), left.size(), (dir / "short_left.yaml").string());
  std::ofstream(dir / "short_vehicle.yaml") << vehicle;
  ASSERT_TRUE(m.load("short", (dir / "short_vehicle.yaml").string())) << m.d.to_string();
  try {
    m.build();
    FAIL() << "a track too short for its wheels was built";
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("short_left.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Number Shoes"), std::string::npos) << msg;
    EXPECT_NE(msg.find("at least"), std::string::npos) << msg;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace motive
