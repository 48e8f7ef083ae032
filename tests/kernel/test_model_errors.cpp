// Bad input and diverging runs: each error names the element (and the time
// for run-time failures), and nothing crashes.
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace motive {
namespace {

template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception thrown";
  return {};
}

TEST(ModelErrors, NonPositiveMassNamesTheBody) {
  System sys;
  BodySpec b;
  b.name = "upright";
  b.mass = -5.8;
  const std::string msg = message_of<ModelError>([&] { sys.add_body(b); });
  EXPECT_NE(msg.find("body 'upright'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-5.8"), std::string::npos) << msg;
  b.mass = 0;
  EXPECT_THROW(sys.add_body(b), ModelError);
}

// A body may start with a semidefinite inertia (Chrono's MTV spindles,
// [0, 1.035, 0]) that added masses complete; finalize() refuses it if they
// do not.
TEST(ModelErrors, ASemidefiniteInertiaMustBeCompletedByFinalize) {
  for (bool completed : {true, false}) {
    System sys;
    BodySpec b;
    b.name = "spindle";
    b.inertia_B = Vec3(0, 1.035, 0).asDiagonal();
    BodyId id;
    EXPECT_NO_THROW(id = sys.add_body(b));
    if (completed) {
      sys.add_body_mass(id, 30, Vec3(0.6, 0.63, 0.6).asDiagonal());
      EXPECT_NO_THROW(sys.finalize());
    } else {
      const std::string m = message_of<ModelError>([&] { sys.finalize(); });
      EXPECT_NE(m.find("body 'spindle': inertia with the masses added to it must be positive definite (principal "
                       "moments 0, 0, 1.035 kg m^2)"),
                std::string::npos)
          << m;
    }
  }
}

TEST(ModelErrors, InertiaMustBePositiveDefiniteAndSymmetric) {
  System sys;
  BodySpec b;
  b.name = "arm";
  b.inertia_B = Vec3(1, 1, -1).asDiagonal();
  EXPECT_NE(message_of<ModelError>([&] { sys.add_body(b); }).find("positive definite"), std::string::npos);
  // positive definite but Izz > Ixx + Iyy (as in Chrono's arm data): accepted as given
  b.inertia_B = Vec3(1, 1, 3).asDiagonal();
  b.name = "rounded arm";
  EXPECT_NO_THROW(sys.add_body(b));
  b.name = "arm";
  b.inertia_B << 1, 0.5, 0, 0, 1, 0, 0, 0, 1;  // not symmetric
  EXPECT_NE(message_of<ModelError>([&] { sys.add_body(b); }).find("symmetric"), std::string::npos);
}

// Added mass (a wheel or tire on its spindle): only on a free body, only
// before finalize(), never negative; the body's mass and inertia are the sums.
TEST(ModelErrors, AddedMassIsCheckedAndSummed) {
  System sys;
  BodySpec b;
  b.name = "spindle";
  b.mass = 14.7;
  b.inertia_B = Vec3(0.04, 0.07, 0.04).asDiagonal();
  const BodyId spindle = sys.add_body(b);
  sys.add_body_mass(spindle, 18.8, Vec3(0.46, 0.62, 0.46).asDiagonal());
  EXPECT_DOUBLE_EQ(sys.body_mass(spindle), 14.7 + 18.8);
  EXPECT_DOUBLE_EQ(sys.body_inertia(spindle)(1, 1), 0.07 + 0.62);
  const std::string negative = message_of<ModelError>([&] { sys.add_body_mass(spindle, -1, Mat3::Zero()); });
  EXPECT_NE(negative.find("body 'spindle'"), std::string::npos) << negative;
  EXPECT_NE(message_of<ModelError>([&] { sys.add_body_mass(spindle, 1, Vec3(1, -1, 1).asDiagonal()); })
                .find("positive semidefinite"),
            std::string::npos);
  EXPECT_THROW(sys.add_body_mass(kGround, 1, Mat3::Zero()), ModelError);
  EXPECT_THROW(sys.add_body_mass(BodyId{7}, 1, Mat3::Zero()), ModelError);
  sys.finalize();
  EXPECT_NE(message_of<ModelError>([&] { sys.add_body_mass(spindle, 1, Mat3::Zero()); }).find("finalize"),
            std::string::npos);
}

TEST(ModelErrors, JointOnPointsThatDoNotCoincideNamesTheJoint) {
  System sys;
  BodySpec b;
  b.name = "link";
  b.position_W = {1, 0, 0};
  const BodyId c = sys.add_body(b);
  Frame on_ground = frame_from_z_axis({0, 0, 0}, Vec3::UnitZ());
  Frame on_link = frame_from_z_axis({0.1, 0, 0}, Vec3::UnitZ());
  sys.add_revolute("lower ball joint", kGround, c, JointFrames(on_ground, on_link));
  const std::string msg = message_of<ModelError>([&] { sys.finalize(); });
  EXPECT_NE(msg.find("revolute 'lower ball joint'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'link'"), std::string::npos) << msg;
}

TEST(ModelErrors, DuplicateNamesAndSelfJointsAreRefused) {
  System sys;
  BodySpec b;
  b.name = "chassis";
  const BodyId c = sys.add_body(b);
  EXPECT_THROW(sys.add_body(b), ModelError);
  EXPECT_THROW(sys.add_spherical("self", c, c, Frame{}), ModelError);
  EXPECT_THROW(sys.add_spherical("bad body", c, BodyId{42}, Frame{}), ModelError);
  Frame skewed;
  skewed.R_WF << 1, 0.2, 0, 0, 1, 0, 0, 0, 1;
  EXPECT_THROW(sys.add_revolute("skewed", kGround, c, skewed), ModelError);
}

TEST(ModelErrors, StepBeforeFinalizeAndBadStepSize) {
  System sys;
  EXPECT_THROW(sys.step(1e-3), ModelError);
  BodySpec b;
  b.name = "mass";
  sys.add_body(b);
  sys.finalize();
  EXPECT_THROW(sys.step(0), ModelError);
  EXPECT_THROW(sys.step(std::numeric_limits<double>::quiet_NaN()), ModelError);
  EXPECT_THROW(sys.finalize(), ModelError);
}

class NanForce final : public ForceElement {
 public:
  explicit NanForce(BodyId b) : ForceElement("broken tire"), node_{NodeRef::body(b)} {}
  const char* kind() const override { return "tire force"; }
  std::span<const NodeRef> nodes() const override { return {&node_, 1}; }
  bool has_jacobian() const override { return false; }
  void evaluate(const KinematicsView& kin, ForceOutput& out) const override {
    if (kin.time > 0.05) out.force[2] = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  NodeRef node_;
};

TEST(ModelErrors, NonFiniteForceStopsTheRunNamingTheElementAndTime) {
  System sys;
  BodySpec b;
  b.name = "wheel";
  const BodyId w = sys.add_body(b);
  sys.add_force_element(std::make_unique<NanForce>(w));
  sys.finalize();
  const std::string msg = message_of<SimulationError>([&] {
    for (int i = 0; i < 100; ++i) sys.step(1e-2);
  });
  EXPECT_NE(msg.find("tire force 'broken tire'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t = 0.06"), std::string::npos) << msg;
  // the state before the failure is intact and finite
  EXPECT_TRUE(sys.body(w).p_W.allFinite());
}

TEST(ModelErrors, DivergingSimulationNamesTheBody) {
  // a spring of negative stiffness pushes the mass away exponentially
  System sys;
  sys.set_gravity(Vec3::Zero());
  BodySpec b;
  b.name = "runaway";
  b.position_W = {1.001, 0, 0};
  const BodyId c = sys.add_body(b);
  SpringDamperSpec sd;
  sd.name = "unstable";
  sd.body_A = kGround;
  sd.body_C = c;
  sd.point_A_W = Vec3::Zero();
  sd.point_C_W = b.position_W;
  sd.free_length = 1.0;
  sd.stiffness = -1e6;
  sys.add_spring_damper(sd);
  sys.finalize();
  const std::string msg = message_of<SimulationError>([&] {
    for (int i = 0; i < 100000; ++i) sys.step(1e-3);
  });
  EXPECT_NE(msg.find("'runaway'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("diverged"), std::string::npos) << msg;
}

TEST(ModelErrors, UnphysicalElementParameters) {
  System sys;
  BodySpec b;
  b.name = "m";
  const BodyId c = sys.add_body(b);
  SpringDamperSpec sd;
  sd.name = "shock";
  sd.body_A = kGround;
  sd.body_C = c;
  sd.point_C_W = {0, 0, 1};
  sd.damping = -3;
  EXPECT_NE(message_of<ModelError>([&] { sys.add_spring_damper(sd); }).find("spring-damper 'shock'"), std::string::npos);
  ShaftSpec s;
  s.name = "crank";
  s.inertia = 0;
  EXPECT_THROW(sys.add_shaft(s), ModelError);
  s.inertia = 1;
  const ShaftId s1 = sys.add_shaft(s);
  s.name = "out";
  const ShaftId s2 = sys.add_shaft(s);
  EXPECT_THROW(sys.add_clutch("clutch", s1, s2, -1), ModelError);
  BushingSpec bs;
  bs.name = "mount";
  bs.body_A = kGround;
  bs.body_C = c;
  bs.stiffness = Vec6::Constant(-1);
  EXPECT_THROW(sys.add_bushing(bs), ModelError);
}

}  // namespace
}  // namespace motive
