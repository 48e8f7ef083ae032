// Subchassis Balancer (plugins/subchassis/balancer) on a rig: a chassis free
// to move vertically only, the balancer on it, and under each end of each
// beam an "axle" body on a vertical slider, hung from the beam end by a
// suspension spring and standing on the ground on a tire spring.  Gravity
// on.  Once settled, each beam is a lever: the moment balance about its pin
// and the vertical balance give, by hand from the file's numbers, the force
// at each end (independent of the springs' rates), so the ground loads are
// known to within the tilt of the beam (a few mrad: cos 1 - 1e-4).  A beam
// held level (no pivot) would split the load by the springs instead: equal
// springs, equal loads, which the asymmetric case tells apart.
//
// Reference, per side, forces up on the beam F_f at the front end (x_f) and
// F_r at the rear end (x_r), the chassis's share P down at the pin (x_p),
// the beam's weight m_b g at its centre (x_c):
//   F_f + F_r = P + m_b g,   F_f (x_f - x_p) + F_r (x_r - x_p) = m_b g (x_c - x_p).
// Each axle's ground load is then F + m_a g.
//
// Bad geometry (a pin outside its beam or on its end, a beam of zero length,
// a beam on the centre plane, a pin along x, no pitch limit) is refused
// naming the file and the key before anything is built.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "wishbone_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

// A balancer whose pin sits 0.2 m ahead of the beam's centre: lever arms
// 0.5 m (front) and 0.9 m (rear).
constexpr const char* kAsymmetric = R"({
  "Name": "offset balancer", "Type": "Subchassis", "Template": "Balancer",
  "Beam": {
    "Mass": 50, "COM": [0.0, 0.5, 0.0], "Inertia": [0.05, 8.0, 8.0], "Size": [1.4, 0.1, 0.05],
    "Pin Location": [0.2, 0.5, 0.0], "Pin Direction": [0, 1, 0]
  },
  "Maximum Pitch": 0.14
})";

std::string with(const std::string& key, const std::string& replacement);

struct Lever {
  double x_front, x_rear, x_pin, x_com, beam_mass;
};

struct Settled {
  double ground_load[2][2];  // [front, rear][left, right], N
  double max_speed;          // of any body at the end, m/s
  double pitch[2];           // rad, each beam
};

constexpr double kG = 9.81;
constexpr double kChassisMass = 2000, kAxleMass = 100;
constexpr double kSpringRate = 2e5, kTireRate = 1e6;  // N/m
constexpr double kDrop = 0.5;                         // m, beam end to axle, axle to ground

Settled settle(const LoadedConfig& config, const Lever& lever, double y_beam) {
  Settled out{};
  Diagnostics d;
  SubsystemPtr balancer = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_TRUE(balancer) << d.to_string();
  if (!balancer) return out;
  EXPECT_STREQ(balancer->category(), "Subchassis");
  System system;
  system.set_gravity(Vec3(0, 0, -kG));
  BodySpec c;
  c.name = "chassis";
  c.mass = kChassisMass;
  c.inertia_B = Vec3(1000, 3000, 3500).asDiagonal();
  const BodyId chassis = system.add_body(c);
  system.add_prismatic("chassis_slider", kGround, chassis, frame_from_z_axis(Vec3::Zero(), Vec3::UnitZ()));
  BuildContext ctx{system};
  ctx.attach_to = chassis;
  ctx.chassis = chassis;
  const Status st = balancer->initialize(ctx);
  EXPECT_TRUE(st.ok) << st.message;
  if (!st.ok) return out;
  const auto& sub = static_cast<const SubchassisSubsystem&>(*balancer);
  BodyId axle[2][2];
  ForceId tire[2][2];
  for (int end = 0; end < 2; ++end)
    for (int side = 0; side < 2; ++side) {
      const double x = end == 0 ? lever.x_front : lever.x_rear, y = side == 0 ? y_beam : -y_beam;
      BodySpec a;
      a.name = std::string("axle_") + (end ? "rear" : "front") + (side ? "_R" : "_L");
      a.mass = kAxleMass;
      a.inertia_B = Mat3::Identity() * 10;
      a.position_W = Vec3(x, y, -kDrop);
      axle[end][side] = system.add_body(a);
      system.add_prismatic(a.name + "_slider", kGround, axle[end][side], frame_from_z_axis(a.position_W, Vec3::UnitZ()));
      SpringDamperSpec spring;
      spring.name = a.name + "_spring";
      spring.body_A = sub.beam(side == 0 ? Side::Left : Side::Right);
      spring.point_A_W = Vec3(x, y, 0);
      spring.body_C = axle[end][side];
      spring.point_C_W = a.position_W;
      spring.stiffness = kSpringRate;
      spring.damping = 2e4;
      system.add_spring_damper(spring);
      SpringDamperSpec t;
      t.name = a.name + "_tire";
      t.body_A = kGround;
      t.point_A_W = Vec3(x, y, -2 * kDrop);
      t.body_C = axle[end][side];
      t.point_C_W = a.position_W;
      t.stiffness = kTireRate;
      t.damping = 2e4;
      tire[end][side] = system.add_spring_damper(t);
    }
  system.finalize();
  for (int i = 0; i < 4000; ++i) system.step(1e-3);
  for (int end = 0; end < 2; ++end)
    for (int side = 0; side < 2; ++side) {
      // the tire's compression times its rate (its damper is at rest)
      const double length = system.body(axle[end][side]).p_W.z() + 2 * kDrop;
      out.ground_load[end][side] = kTireRate * (kDrop - length);
    }
  out.max_speed = 0;
  for (int b = 1; b < system.num_bodies(); ++b)
    out.max_speed = std::max(out.max_speed, system.body(BodyId{b}).v_W.norm());
  for (int side = 0; side < 2; ++side) {
    const Mat3 R = system.body(sub.beam(side == 0 ? Side::Left : Side::Right)).R_WB;
    out.pitch[side] = std::atan2(-R(2, 0), R(0, 0));
  }
  return out;
}

// The end forces of one beam by hand, [front, rear], N.
std::array<double, 2> by_hand(const Lever& l) {
  const double P = kChassisMass * kG / 2, W = l.beam_mass * kG;
  const double a_f = l.x_front - l.x_pin, a_r = l.x_rear - l.x_pin, e = l.x_com - l.x_pin;
  // F_f + F_r = P + W;  F_f a_f + F_r a_r = W e
  const double F_r = (W * e - (P + W) * a_f) / (a_r - a_f);
  return {P + W - F_r, F_r};
}

void expect_moment_balance(const LoadedConfig& config, const Lever& lever, double y_beam) {
  const Settled s = settle(config, lever, y_beam);
  EXPECT_LT(s.max_speed, 1e-4);
  const std::array<double, 2> F = by_hand(lever);
  for (int side = 0; side < 2; ++side) {
    EXPECT_LT(std::abs(s.pitch[side]), 0.05);  // inside the limit: the beam is free
    for (int end = 0; end < 2; ++end) {
      const double expected = F[end] + kAxleMass * kG;
      EXPECT_NEAR(s.ground_load[end][side], expected, 0.01 * expected) << "end " << end << " side " << side;
    }
    std::printf("side %d: ground loads front %.1f N rear %.1f N (by hand %.1f, %.1f), pitch %.2e rad\n", side,
                s.ground_load[0][side], s.ground_load[1][side], F[0] + kAxleMass * kG, F[1] + kAxleMass * kG,
                s.pitch[side]);
  }
}

TEST(Balancer, AnOffsetPinSharesTheLoadByItsLeverArms) {
  TempFolder dir;
  dir.write("balancer.json", kAsymmetric);
  const LoadedConfig config(dir.path(), "balancer.json");
  ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  // ends at the COM -+ 0.7 m, pin 0.2 m ahead of the COM
  expect_moment_balance(config, {0.7, -0.7, 0.2, 0.0, 50}, 0.5);
  // a level beam would share 5150 N each; the lever gives 6552 N and 3749 N
  const std::array<double, 2> F = by_hand({0.7, -0.7, 0.2, 0.0, 50});
  EXPECT_GT(F[0] - F[1], 2500);
}

// With a limit below the free equilibrium's pitch (12 mrad above), the beam
// rests on its stop: pitched by the limit (the stop's overshoot is the
// torque it carries over 1e7 N m/rad, a fraction of a mrad), its ends no
// longer in the lever's ratio.
TEST(Balancer, ThePitchLimitHoldsTheBeam) {
  TempFolder dir;
  dir.write("balancer.json", with("\"Maximum Pitch\": 0.14", "\"Maximum Pitch\": 0.005"));
  const LoadedConfig config(dir.path(), "balancer.json");
  const Lever lever{0.7, -0.7, 0.2, 0.0, 50};
  const Settled s = settle(config, lever, 0.5);
  EXPECT_LT(s.max_speed, 1e-4);
  const std::array<double, 2> F = by_hand(lever);
  for (int side = 0; side < 2; ++side) {
    EXPECT_GT(std::abs(s.pitch[side]), 0.005);
    EXPECT_LT(std::abs(s.pitch[side]), 0.006);
    EXPECT_LT(s.ground_load[0][side], F[0] + kAxleMass * kG - 500);  // the stop takes part of the front's share
  }
  std::printf("limited: pitch %.4f rad, ground loads front %.1f N rear %.1f N\n", s.pitch[0], s.ground_load[0][0],
              s.ground_load[1][0]);
}

TEST(Balancer, ChronosMtvBeamSharesTheLoadEqually) {
  const char* file = "mtv/chassis/MTV_Balancer.json";
  if (!std::filesystem::exists(test::corpus_dir() / file)) GTEST_SKIP() << "no Chrono corpus";
  const LoadedConfig config(test::corpus_dir(), file);
  ASSERT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  // from the file: COM x 0, Size x 1.4 (ends at -+0.7 m), pin at the COM, y 0.529
  const Lever lever{0.7, -0.7, 0.0, 0.0, 50};
  expect_moment_balance(config, lever, 0.529);
  const std::array<double, 2> F = by_hand(lever);
  EXPECT_NEAR(F[0], F[1], 1e-9 * F[0]);
}

// ---- bad geometry ---------------------------------------------------------------

std::string with(const std::string& key, const std::string& replacement) {
  std::string text = kAsymmetric;
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  text.replace(at, key.size(), replacement);
  return text;
}

std::string refusal(const std::string& text) {
  TempFolder dir;
  dir.write("bad_balancer.json", text);
  const LoadedConfig config(dir.path(), "bad_balancer.json");
  EXPECT_FALSE(config.diagnostics().has_errors()) << config.diagnostics().to_string();
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  EXPECT_FALSE(s);
  EXPECT_TRUE(d.has_errors());
  const std::string m = d.to_string();
  EXPECT_NE(m.find("bad_balancer.json:"), std::string::npos) << m;
  EXPECT_NE(m.find("[Subchassis Balancer]"), std::string::npos) << m;
  return m;
}

TEST(Balancer, APinOutsideItsBeamIsRefused) {
  std::string m = refusal(with("\"Pin Location\": [0.2, 0.5, 0.0]", "\"Pin Location\": [0.9, 0.5, 0.0]"));
  EXPECT_NE(m.find("/Beam/Pin Location: the pivot [0.9, 0.5, 0] m lies outside its beam"), std::string::npos) << m;
  m = refusal(with("\"Pin Location\": [0.2, 0.5, 0.0]", "\"Pin Location\": [0.2, 0.5, 0.3]"));
  EXPECT_NE(m.find("/Beam/Pin Location: the pivot [0.2, 0.5, 0.3] m lies outside its beam"), std::string::npos) << m;
}

TEST(Balancer, APinOnAnEndOfItsBeamIsRefused) {
  const std::string m = refusal(with("\"Pin Location\": [0.2, 0.5, 0.0]", "\"Pin Location\": [-0.7, 0.5, 0.0]"));
  EXPECT_NE(m.find("/Beam/Pin Location: the pivot [-0.7, 0.5, 0] m lies on an end of its beam"), std::string::npos)
      << m;
}

TEST(Balancer, ABeamOfZeroLengthIsRefused) {
  const std::string m = refusal(with("\"Size\": [1.4, 0.1, 0.05]", "\"Size\": [0, 0.1, 0.05]"));
  EXPECT_NE(m.find("/Beam/Size: expected a vector3 [x, y, z] > 0 in m, got [0, 0.1, 0.05]"), std::string::npos) << m;
}

TEST(Balancer, ABeamOnTheCentrePlaneIsRefused) {
  const std::string m = refusal(with("\"COM\": [0.0, 0.5, 0.0]", "\"COM\": [0.0, 0.0, 0.0]"));
  EXPECT_NE(m.find("/Beam/COM: expected the left beam's centre (y > 0 m)"), std::string::npos) << m;
}

TEST(Balancer, APinAlongXIsRefused) {
  const std::string m = refusal(with("\"Pin Direction\": [0, 1, 0]", "\"Pin Direction\": [2, 0, 0]"));
  EXPECT_NE(m.find("/Beam/Pin Direction: expected an axis not along x, got [2, 0, 0]"), std::string::npos) << m;
}

TEST(Balancer, APivotWithoutPitchLimitIsRefused) {
  const std::string m = refusal(with(",\n  \"Maximum Pitch\": 0.14", ""));
  EXPECT_NE(m.find("missing required key \"Maximum Pitch\""), std::string::npos) << m;
}

TEST(Balancer, ACompliantPivotIsRefusedAsNotSupportedYet) {
  const std::string m = refusal(with("\"Pin Direction\": [0, 1, 0]", "\"Pin Direction\": [0, 1, 0], \"Bushing Data\": {}"));
  EXPECT_NE(m.find("/Beam/Bushing Data: a compliant balancer pivot (Bushing Data) is not supported yet"),
            std::string::npos)
      << m;
}

}  // namespace
}  // namespace motive
