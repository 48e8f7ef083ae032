// Wheel Wheel: the spindle's mass and inertia grow by the wheel's (a free
// spindle under a force and torques accelerates as the sum would); Chrono's
// files load and build; bad values are refused naming file and key.
#include <gtest/gtest.h>

#include "drivelines/driveline_rig.h"

namespace motive {
namespace {

using test::LoadedConfig;
using test::TempFolder;

const std::string kInline = R"json({
  "Name": "W",
  "Type": "Wheel",
  "Template": "Wheel",
  "Mass": MASS,
  "Inertia": [0.4634, 0.6243, 0.4634],
  "Visualization": { "Mesh Filename": "hmmwv/hmmwv_rim.obj", "Radius": 0.268, "Width": 0.22 }
})json";

const double kSpindleMass = 14.705;
const Vec3 kSpindleInertia(0.04117, 0.07352, 0.04117);

// A free spindle (turned about z, placed off the origin), the wheel on it,
// a force at its centre and a torque; checks the accelerations against the
// summed mass and inertia.
void check_grows(const LoadedConfig& config) {
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(s) << d.to_string();
  ASSERT_STREQ(s->category(), "Wheel");
  const auto& wheel = static_cast<const WheelSubsystem&>(*s);
  const double m = config.value().find("Mass")->number;
  const Vec3 J = as_vec3(*config.value().find("Inertia"));
  EXPECT_EQ(wheel.mass(), m);
  EXPECT_EQ(wheel.inertia(), J);
  System sys;
  sys.set_gravity(Vec3::Zero());
  BodySpec b;
  b.name = "spindle";
  b.mass = kSpindleMass;
  b.inertia_B = kSpindleInertia.asDiagonal();
  b.position_W = Vec3(1.5, 0.9, 0.4);
  b.orientation_WB = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const BodyId spindle = sys.add_body(b);
  BuildContext ctx{sys};
  ctx.attach_to = spindle;
  const Status st = s->initialize(ctx);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_EQ(s->built().bodies, 0);  // it rides on the spindle
  EXPECT_EQ(s->built().joints, 0);
  const Mat3 R = sys.body(spindle).R_WB;
  const Vec3 F(120, -40, 30), tau_B(2, 5, -1);
  sys.add_external_force(spindle, F, sys.body(spindle).p_W);
  sys.add_external_torque(spindle, R * tau_B);
  sys.finalize();
  EXPECT_LT((sys.body_acceleration_W(spindle) - F / (kSpindleMass + m)).norm(), 1e-9);
  const Vec3 expected = tau_B.cwiseQuotient(kSpindleInertia + J);
  EXPECT_LT((sys.body_angular_acceleration_B(spindle) - expected).norm(), 1e-9)
      << sys.body_angular_acceleration_B(spindle).transpose() << " vs " << expected.transpose();
  for (int i = 0; i < 10; ++i) sys.step(1e-3);
  EXPECT_LT(sys.position_violation(), 1e-9);
  EXPECT_LT((sys.body(spindle).v_W - F / (kSpindleMass + m) * 0.01).norm(), 1e-9);
}

TEST(Wheel, SpindleMassAndInertiaGrowByTheWheels) {
  TempFolder dir;
  dir.write("w.json", test::with(kInline, "MASS", "18.8"));
  check_grows(LoadedConfig(dir.path(), "w.json"));
}

TEST(WheelCorpus, EveryFileLoadsAndBuilds) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int built = 0;
  for (const std::string& rel : test::corpus_files("Wheel", "Wheel")) {
    const LoadedConfig config(test::corpus_dir(), rel);
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(config.node(), {}, d)) << d.to_string();
    EXPECT_TRUE(d.empty()) << d.to_string();
    check_grows(config);
    if (HasFatalFailure()) return;
    ++built;
  }
  EXPECT_GE(built, 15);
}

TEST(Wheel, NegativeMassIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_wheel.json", test::with(kInline, "MASS", "-18.8"));
  EXPECT_EQ(m.rfind("bad_wheel.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Mass: expected a number > 0 kg, got -18.8"), std::string::npos) << m;
  EXPECT_NE(m.find("[Wheel Wheel]"), std::string::npos) << m;
}

TEST(Wheel, NeedsASpindle) {
  TempFolder dir;
  dir.write("w.json", test::with(kInline, "MASS", "18.8"));
  const LoadedConfig config(dir.path(), "w.json");
  Diagnostics d;
  const SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
  ASSERT_TRUE(s);
  System sys;
  const Status st = s->initialize(BuildContext{sys});
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("needs a spindle"), std::string::npos) << st.message;
}

}  // namespace
}  // namespace motive
