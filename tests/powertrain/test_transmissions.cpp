// Transmissions AutomaticTransmissionSimpleMap and
// AutomaticTransmissionShafts: the torque converter's stall torques from
// the definitions of capacity factor and torque ratio (computed here from
// the file's maps); driven by a constant input torque into an inertia
// load, both upshift in order at the map's speeds without hunting, and the
// gear relation output speed = ratio x input speed holds after each shift;
// bad maps are config errors naming file and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "automatic_transmission_shafts/automatic_transmission_shafts.h"
#include "engine_shafts/engine_shafts.h"
#include "powertrain_test_util.h"

// The plugin's class is used for its inline accessors only (converter state,
// shaft ids); its virtual functions are called through the interface, since
// their code lives in the plugin library.

namespace motive {
namespace {

using plugins::AutomaticTransmissionShafts;
using test::InlineConfig;
using test::kRpm;

// Chrono's HMMWV_AutomaticTransmissionShafts.json.
const std::string kShafts = R"json({
  "Name": "ATS", "Type": "Transmission", "Template": "AutomaticTransmissionShafts",
  "Transmission Block Inertia": 10.5,
  "Input Shaft Inertia": 0.3,
  "Motorshaft Inertia": 0.5,
  "Driveshaft Inertia": 0.5,
  "Torque Converter": {
    "Capacity Factor Map": [ [0.00, K0], [0.25, 15.00], [0.50, 15.00], [0.75, 16.00], [0.90, 18.00], [1.00, 35.00] ],
    "Torque Ratio Map": [ [0.00, 2.00], [0.25, 1.80], [0.50, 1.50], [0.75, 1.15], [1.00, 1.00] ]
  },
  "Gear Box": {
    "Forward Gear Ratios": [0.2, 0.4, 0.8],
    "Reverse Gear Ratio": -0.1,
    "Upshift RPM": 2500,
    "Downshift RPM": DOWN,
    "Shift Latency": 1.0
  }
})json";

// Chrono's HMMWV_AutomaticTransmissionSimpleMap.json.
const std::string kSimpleMap = R"json({
  "Name": "ATSM", "Type": "Transmission", "Template": "AutomaticTransmissionSimpleMap",
  "Gear Box": {
    "Reverse Gear Ratio": -0.151,
    "Forward Gear Ratios": [0.1708, 0.2791, 0.4218, 0.6223, 1.0173, 1.5361],
    "Shift Points Map RPM": [ [1000, 2226], [1000, 2225], [1000, 2210], [1000, 2226], [1000, 2225], LAST ]
  }
})json";

std::string with(std::string text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
  return text;
}
std::string shafts(const std::string& k0 = "15.00", const std::string& down = "1200") {
  return with(with(kShafts, "K0", k0), "DOWN", down);
}
std::string simple_map(const std::string& last = "[1000, 2700]") { return with(kSimpleMap, "LAST", last); }

struct Built {
  std::unique_ptr<InlineConfig> config;
  SubsystemPtr subsystem;
  test::Rig rig;
  ShaftId crank, load;
  TransmissionSubsystem& transmission() { return static_cast<TransmissionSubsystem&>(*subsystem); }
};

// The transmission between a crankshaft stand-in and a load shaft, on a
// fixed chassis.
std::unique_ptr<Built> build(const std::string& text, double crank_inertia, double load_inertia, bool fixed_load,
                             double load_speed = 0) {
  auto b = std::make_unique<Built>();
  b->config = std::make_unique<InlineConfig>(text);
  b->subsystem = b->config->config->instantiate();
  EXPECT_TRUE(b->subsystem) << b->config->config->diagnostics().to_string();
  if (!b->subsystem) return nullptr;
  b->crank = b->rig.shaft("crank", crank_inertia);
  b->load = b->rig.shaft("load", load_inertia, fixed_load, load_speed);
  BuildContext ctx = b->rig.context();
  ctx.input_shaft = b->crank;
  ctx.output_shaft = b->load;
  test::expect_ok(b->transmission().initialize(ctx));
  return b;
}

// ---- torque converter ------------------------------------------------------

// Pump at 1500 rpm, turbine held at rest by a fixed load: by definition of
// the capacity factor K = w_pump / sqrt(T_pump) and of the torque ratio
// TR = T_turbine / T_pump, at stall T_pump = (w_pump / K(0))^2 and
// T_turbine = TR(0) T_pump.
TEST(TorqueConverter, StallTorquesFollowTheDefinitions) {
  auto b = build(shafts(), 1.1, 1.0, true);
  ASSERT_TRUE(b);
  auto& tr = static_cast<AutomaticTransmissionShafts&>(*b->subsystem);
  const double w = 1500 * kRpm;
  b->rig.system.add_shaft_speed_motor("pump drive", b->crank, std::nullopt, TimeFunction::constant(w));
  b->rig.system.finalize();
  const ConfigValue& tc = test::at(b->config->config->value(), "Torque Converter");
  const double K0 = test::interpolate(test::table_of(test::at(tc, "Capacity Factor Map")), 0.0);
  const double TR0 = test::interpolate(test::table_of(test::at(tc, "Torque Ratio Map")), 0.0);
  ASSERT_EQ(K0, 15.0);
  ASSERT_EQ(TR0, 2.0);
  const double T_pump = (w / K0) * (w / K0);
  // the kernel holds velocity couplings to its Newton tolerance, so the
  // turbine creeps by ~1e-7 rad/s: R ~ 1e-9, which moves TR by ~1e-8
  const double tol = 1e-7 * T_pump;
  for (int i = 0; i < 5; ++i) {
    b->rig.system.clear_external_loads();
    test::expect_ok(b->transmission().synchronize(b->rig.system.time(), {}));
    const auto& s = tr.converter_state();
    EXPECT_NEAR(s.speed_ratio, 0, 1e-8);
    EXPECT_NEAR(s.pump_torque, -T_pump, tol);  // absorbed from the pump
    EXPECT_NEAR(s.turbine_torque, TR0 * T_pump, tol);
    EXPECT_NEAR(s.stator_torque, -(TR0 - 1) * T_pump, tol);  // the three balance
    EXPECT_NEAR(s.pump_torque + s.turbine_torque + s.stator_torque, 0, 1e-12 * T_pump);
    b->rig.system.step(1e-3);
    EXPECT_NEAR(b->rig.system.shaft(tr.turbine()).speed, 0, 1e-6);
    EXPECT_NEAR(b->rig.system.shaft(tr.pump()).speed, w, 1e-6);
  }
  EXPECT_EQ(b->transmission().current_gear(), 1);
}

// Turbine held at 0.6 of the pump speed through gear 1 and the load: the
// same definitions at the interpolated K(0.6) and TR(0.6).
TEST(TorqueConverter, SlipTorquesFollowTheDefinitions) {
  auto b = build(shafts(), 1.1, 1.0, false);
  ASSERT_TRUE(b);
  auto& tr = static_cast<AutomaticTransmissionShafts&>(*b->subsystem);
  const double w = 1500 * kRpm, R = 0.6, ratio = 0.2;
  b->rig.system.add_shaft_speed_motor("pump drive", b->crank, std::nullopt, TimeFunction::constant(w));
  b->rig.system.add_shaft_speed_motor("load drive", b->load, std::nullopt, TimeFunction::constant(ratio * R * w));
  b->rig.system.finalize();
  const ConfigValue& tc = test::at(b->config->config->value(), "Torque Converter");
  const double K = test::interpolate(test::table_of(test::at(tc, "Capacity Factor Map")), R);
  const double TR = test::interpolate(test::table_of(test::at(tc, "Torque Ratio Map")), R);
  EXPECT_NEAR(K, 15.4, 1e-12);
  EXPECT_NEAR(TR, 1.36, 1e-12);
  b->rig.system.clear_external_loads();
  test::expect_ok(b->transmission().synchronize(0, {}));
  const auto& s = tr.converter_state();
  EXPECT_NEAR(s.speed_ratio, R, 1e-9);
  EXPECT_NEAR(s.pump_torque, -(w / K) * (w / K), 1e-6);
  EXPECT_NEAR(s.turbine_torque, TR * (w / K) * (w / K), 1e-6);
}

// ---- shifting ---------------------------------------------------------------

struct Shift {
  double time;
  int from, to;
  double input_speed;  // rad/s, the speed the rule looked at
};

// Runs `b` with a constant torque on the crankshaft stand-in until `t_end`,
// recording the shifts; `rule_speed` is the speed the shift rule reads and
// (in, out) the shafts whose speeds the gear ties.  Checks after every
// step that out = ratio x in.
std::vector<Shift> run_up(Built& b, double torque, double t_end, ShaftId in, ShaftId out, double h = 1e-3) {
  std::vector<Shift> shifts;
  System& sys = b.rig.system;
  sys.finalize();
  TransmissionSubsystem& tr = b.transmission();
  while (sys.time() < t_end) {
    sys.clear_external_loads();
    sys.add_shaft_torque(b.crank, torque);
    const int before = tr.current_gear();
    const double w_in = sys.shaft(in).speed;
    const Status st = tr.synchronize(sys.time(), {0, 1, 0, 0});
    EXPECT_TRUE(st.ok) << st.message;
    if (tr.current_gear() != before) shifts.push_back({sys.time(), before, tr.current_gear(), w_in});
    sys.step(h);
    const double w_i = sys.shaft(in).speed, w_o = sys.shaft(out).speed;
    EXPECT_NEAR(w_o, tr.current_ratio() * w_i, 1e-9 * std::max(1.0, std::abs(w_i))) << "t = " << sys.time();
    if (testing::Test::HasFailure()) break;
  }
  return shifts;
}

TEST(AutomaticTransmissionSimpleMap, UpshiftsInOrderAtTheMapSpeedsWithoutHunting) {
  auto b = build(simple_map(), 0.5, 4.0, false);
  ASSERT_TRUE(b);
  const ConfigValue& box = test::at(b->config->config->value(), "Gear Box");
  const ConfigValue& ratios = test::at(box, "Forward Gear Ratios");
  const auto points = test::at(box, "Shift Points Map RPM").elements();
  EXPECT_EQ(b->transmission().current_gear(), 1);
  const double torque = 400;
  const std::vector<Shift> shifts = run_up(*b, torque, 12.0, b->crank, b->load);
  ASSERT_EQ(shifts.size(), 5u);
  for (std::size_t i = 0; i < shifts.size(); ++i) {
    SCOPED_TRACE("shift " + std::to_string(i + 1));
    EXPECT_EQ(shifts[i].from, static_cast<int>(i) + 1);
    EXPECT_EQ(shifts[i].to, static_cast<int>(i) + 2);
    // at the first step past gear i's upshift speed: within one step of
    // acceleration of it (the crankshaft gains at most T h / I_crank)
    const double up = points[i].elements()[1].number * kRpm;
    EXPECT_GT(shifts[i].input_speed, up);
    EXPECT_LT(shifts[i].input_speed, up + torque * 1e-3 / 0.5);
    if (i) {
      EXPECT_GT(shifts[i].time, shifts[i - 1].time);
    }
  }
  EXPECT_EQ(b->transmission().current_gear(), 6);
  EXPECT_DOUBLE_EQ(b->transmission().current_ratio(), ratios.elements()[5].number);
}

// Chrono's shift rule (ChAutomaticTransmissionSimpleMap, release 9/10): up
// past the gear's upshift speed, down below its downshift speed, nothing
// else.  A map whose first upshift (2000 rpm) lands below second gear's
// downshift speed (2000 x 0.2 / 0.8 = 500 < 1000 rpm) therefore shifts up at
// the first step past 2000 rpm and down at the next: the hunting the rule
// gives.  Motive's opt-in "Skip Hunting Shifts" keeps first gear instead.
TEST(AutomaticTransmissionSimpleMap, ShiftsAsChronosRuleSaysAndSkipsHuntingOnlyWhenAsked) {
  const std::string map = R"json({
    "Name": "ATSM", "Type": "Transmission", "Template": "AutomaticTransmissionSimpleMap",
    "Gear Box": { "Reverse Gear Ratio": -0.1, "Forward Gear Ratios": [0.2, 0.8],
                  "Shift Points Map RPM": [ [1000, 2000], [1000, 3000] ] SKIP }
  })json";
  for (const bool skip : {false, true}) {
    SCOPED_TRACE(skip ? "Skip Hunting Shifts" : "Chrono's rule");
    auto b = build(with(map, "SKIP", skip ? ", \"Skip Hunting Shifts\": true" : ""), 0.5, 4.0, false);
    ASSERT_TRUE(b);
    // 300 N m into 0.5 + 4 x 0.2^2 kg m^2: past 2000 rpm in about 0.4 s
    const std::vector<Shift> shifts = run_up(*b, 300, 0.8, b->crank, b->load);
    if (skip) {
      EXPECT_TRUE(shifts.empty());
      EXPECT_EQ(b->transmission().current_gear(), 1);
      EXPECT_GT(b->rig.system.shaft(b->crank).speed, 2000 * kRpm);
    } else {
      ASSERT_GE(shifts.size(), 2u);
      EXPECT_EQ(shifts[0].from, 1);
      EXPECT_EQ(shifts[0].to, 2);
      EXPECT_GT(shifts[0].input_speed, 2000 * kRpm);
      EXPECT_EQ(shifts[1].from, 2);
      EXPECT_EQ(shifts[1].to, 1);
      EXPECT_NEAR(shifts[1].time - shifts[0].time, 1e-3, 1e-9);  // at the next step
      EXPECT_LT(shifts[1].input_speed, 1000 * kRpm);
    }
  }
}

TEST(AutomaticTransmissionShafts, UpshiftsInOrderAfterTheLatencyWithoutHunting) {
  auto b = build(shafts(), 1.1, 10.0, false);
  ASSERT_TRUE(b);
  auto& tr = static_cast<AutomaticTransmissionShafts&>(*b->subsystem);
  const double up = 2500 * kRpm, down = 1200 * kRpm, latency = 1.0;
  const std::vector<Shift> shifts = run_up(*b, 300, 12.0, tr.turbine(), tr.driveshaft());
  ASSERT_EQ(shifts.size(), 2u);
  for (std::size_t i = 0; i < shifts.size(); ++i) {
    SCOPED_TRACE("shift " + std::to_string(i + 1));
    EXPECT_EQ(shifts[i].from, static_cast<int>(i) + 1);
    EXPECT_EQ(shifts[i].to, static_cast<int>(i) + 2);
    EXPECT_GT(shifts[i].input_speed, up);
    if (i) {
      EXPECT_GE(shifts[i].time - shifts[i - 1].time, latency - 1e-9);
    }
  }
  EXPECT_EQ(tr.current_gear(), 3);
  EXPECT_DOUBLE_EQ(tr.current_ratio(), 0.8);
  // no downshift came: the turbine stayed above the downshift speed
  EXPECT_GT(b->rig.system.shaft(tr.turbine()).speed, down);
  // the load is driven through the converter and the gears
  EXPECT_GT(b->rig.system.shaft(b->load).speed, 0.8 * up * 0.5);
}

// In top gear with the turbine below the downshift speed and the load
// slowing under a drag (no input torque): the box shifts down one gear at a
// time, each new gear held for the latency, and never back up.
TEST(AutomaticTransmissionShafts, DownshiftsOneGearPerLatency) {
  const double latency = 1.0, down = 1200 * kRpm;
  auto b = build(shafts(), 1.1, 10.0, false, 0.8 * 1100 * kRpm);
  ASSERT_TRUE(b);
  auto& tr = static_cast<AutomaticTransmissionShafts&>(*b->subsystem);
  const double top[] = {3, -1e300};
  b->transmission().restore_state(top);
  ASSERT_EQ(tr.current_gear(), 3);
  b->rig.system.add_shaft_torsion("drag", b->load, std::nullopt, 0, 5.0);
  const std::vector<Shift> shifts = run_up(*b, 0, 8.0, tr.turbine(), tr.driveshaft());
  ASSERT_EQ(shifts.size(), 2u);
  EXPECT_EQ(shifts[0].from, 3);
  EXPECT_EQ(shifts[0].to, 2);
  EXPECT_EQ(shifts[1].from, 2);
  EXPECT_EQ(shifts[1].to, 1);
  for (const Shift& s : shifts) EXPECT_LT(s.input_speed, down);
  EXPECT_GE(shifts[1].time - shifts[0].time, latency - 1e-9);
  EXPECT_EQ(tr.current_gear(), 1);
}

// EngineShafts and AutomaticTransmissionShafts in a free chassis (no
// gravity) driving a load shaft: every torque they apply is internal (engine
// between crankshaft and block, converter between pump, turbine and stator,
// gear box between its shafts and the chassis it is carried by), so the
// angular momentum about the chassis x axis stays zero while the load runs
// up through the gears; the chassis rolls against it.
TEST(AutomaticTransmissionShafts, FreeChassisKeepsZeroAngularMomentum) {
  InlineConfig ec(R"json({ "Name": "E", "Type": "Engine", "Template": "EngineShafts",
    "Motor Block Inertia": 10.5, "Motorshaft Inertia": 1.1,
    "Torque Map": [[0, 400], [3000, 400]], "Losses Map": [[0, 0], [3000, -60]] })json");
  SubsystemPtr e = ec.config->instantiate();
  ASSERT_TRUE(e) << ec.config->diagnostics().to_string();
  InlineConfig tc(shafts());
  SubsystemPtr t = tc.config->instantiate();
  ASSERT_TRUE(t) << tc.config->diagnostics().to_string();
  auto& engine = static_cast<plugins::EngineShafts&>(*e);
  auto& tr = static_cast<AutomaticTransmissionShafts&>(*t);
  test::Rig rig(false);
  Subsystem& engine_s = *e;
  Subsystem& tr_s = *t;
  test::expect_ok(engine_s.initialize(rig.context()));
  const ShaftId load = rig.shaft("load", 10);
  BuildContext ctx = rig.context();
  ctx.input_shaft = engine.crankshaft();
  ctx.output_shaft = load;
  test::expect_ok(tr_s.initialize(ctx));
  rig.system.finalize();
  // the transmission's pump is the crankshaft, carrying its "Motorshaft
  // Inertia" (Chrono's co-simulated powertrain), and its driveshaft the load
  ASSERT_EQ(tr.pump().index, engine.crankshaft().index);
  ASSERT_EQ(tr.driveshaft().index, load.index);
  const std::pair<ShaftId, double> shafts_[] = {{engine.crankshaft(), 0.5}, {engine.block(), 10.5}, {tr.turbine(), 0.3},
                                                {tr.block(), 10.5},         {load, 10}};
  int max_gear = 1;
  for (int i = 0; i < 4000; ++i) {
    rig.system.clear_external_loads();
    test::expect_ok(engine_s.synchronize(rig.system.time(), {0, 1, 0, 0}));
    test::expect_ok(tr_s.synchronize(rig.system.time(), {0, 1, 0, 0}));
    rig.system.step(1e-3);
    max_gear = std::max(max_gear, tr.current_gear());
    double L = test::Rig::kChassisIxx * rig.system.body(rig.chassis).w_B.x(), scale = 0;
    for (const auto& [s, I] : shafts_) {
      L += I * rig.system.shaft(s).speed;
      scale += I * std::abs(rig.system.shaft(s).speed);
    }
    ASSERT_NEAR(L, 0, 1e-8 * scale) << "t = " << rig.system.time();
  }
  EXPECT_GE(max_gear, 2);
  EXPECT_GT(rig.system.shaft(load).speed, 10);
  EXPECT_LT(rig.system.body(rig.chassis).w_B.x(), 0);
}

// "Shift Duration" (0.3 s): driven by a constant torque into a load, the
// 1-2 upshift passes the gear relation from first gear's ratio to second's;
// 0.3 s after it, out = ratio(2) x turbine holds with the file's second
// ratio; and the state block is a checkpoint mid-shift: saved 0.1 s into
// the shift (kernel and transmission), run on, restored and run again, the
// speeds repeat to the last digit.
TEST(AutomaticTransmissionShafts, ShiftDurationPassesTheRatioAndIsCheckpointState) {
  const std::string text = with(shafts(), "\"Shift Latency\": 1.0", "\"Shift Latency\": 1.0, \"Shift Duration\": 0.3");
  auto b = build(text, 0.5, 20.0, false);
  ASSERT_TRUE(b);
  auto& tr = static_cast<AutomaticTransmissionShafts&>(*b->subsystem);
  TransmissionSubsystem& t = b->transmission();
  System& sys = b->rig.system;
  sys.finalize();
  const double h = 1e-3;
  auto step = [&] {
    sys.clear_external_loads();
    sys.add_shaft_torque(b->crank, 300);
    test::expect_ok(t.synchronize(sys.time(), {0, 1, 0, 0}));
    sys.step(h);
  };
  while (t.current_gear() == 1 && sys.time() < 20) step();
  ASSERT_EQ(t.current_gear(), 2);
  const double shift_t = sys.time();
  const double r1 = 0.2, r2 = 0.4;  // the file's first two "Forward Gear Ratios"
  const double w_out = sys.shaft(tr.driveshaft()).speed, w_t = sys.shaft(tr.turbine()).speed;
  EXPECT_NEAR(w_out / w_t, r1, 0.02 * r1);  // the first step still in first gear's relation
  while (sys.time() < shift_t + 0.1 - 1e-9) step();
  std::vector<double> kernel = sys.save_state(), mine(static_cast<std::size_t>(t.num_states()));
  ASSERT_EQ(t.num_states(), 3);
  t.save_state(mine.data());
  while (sys.time() < shift_t + 0.35 - 1e-9) step();
  const double after_out = sys.shaft(tr.driveshaft()).speed, after_t = sys.shaft(tr.turbine()).speed;
  EXPECT_NEAR(after_out, r2 * after_t, 1e-9 * after_t);
  sys.restore_state(kernel);
  t.restore_state(mine.data());
  while (sys.time() < shift_t + 0.35 - 1e-9) step();
  EXPECT_EQ(sys.shaft(tr.driveshaft()).speed, after_out);
  EXPECT_EQ(sys.shaft(tr.turbine()).speed, after_t);
}

TEST(TransmissionMaps, BadMapsAreRefusedWithFileAndKey) {
  struct Case {
    std::string text, pointer, words;
  };
  const Case cases[] = {
      {shafts("-15.00"), "/Torque Converter/Capacity Factor Map/0/1", "capacity factor"},
      {shafts("15.00", "2600"), "/Gear Box/Downshift RPM", "below the upshift"},
      {simple_map("[2800, 2700]"), "/Gear Box/Shift Points Map RPM/5", "downshift rpm < upshift rpm"},
      {with(kSimpleMap, ", LAST", ""), "/Gear Box/Shift Points Map RPM", "one per forward gear"},
      {with(shafts(), "[0.25, 15.00]", "[0.00, 15.00]"), "/Torque Converter/Capacity Factor Map/1", "increasing"},
      {with(shafts(), "\"Shift Latency\": 1.0", "\"Shift Latency\": 1.0, \"Shift Duration\": -0.3"),
       "/Gear Box/Shift Duration", ">= 0 s"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.pointer);
    InlineConfig config(c.text);
    EXPECT_FALSE(config.config->instantiate());
    const Diagnostics& d = config.config->diagnostics();
    EXPECT_TRUE(d.contains("powertrain.json")) << d.to_string();
    EXPECT_TRUE(d.contains(c.pointer)) << d.to_string();
    EXPECT_TRUE(d.contains(c.words)) << d.to_string();
  }
}

TEST(Transmissions, GearIsCheckpointState) {
  auto b = build(simple_map(), 0.5, 4.0, false);
  ASSERT_TRUE(b);
  const std::vector<Shift> shifts = run_up(*b, 400, 2.0, b->crank, b->load);
  ASSERT_FALSE(shifts.empty());
  TransmissionSubsystem& tr = b->transmission();
  ASSERT_EQ(tr.num_states(), 1);
  double saved = 0;
  tr.save_state(&saved);
  EXPECT_EQ(saved, tr.current_gear());
  const double first = 1;
  tr.restore_state(&first);
  EXPECT_EQ(tr.current_gear(), 1);
  EXPECT_DOUBLE_EQ(tr.current_ratio(), 0.1708);
}

}  // namespace
}  // namespace motive
