// The kernel's step on two threads (IntegratorSettings::threads): a model
// big enough for the factorization's subtree split, a free hub carrying
// eight 20-link chains (four were, until the minimum-fill order made their
// factorization too cheap to split), steps bitwise the same on one and two
// threads, and its centre of mass falls as a particle does (the joints' forces are internal:
// z_com(t) = z_com(0) + vz_com(0) t - g t^2 / 2, exactly for the
// generalized-alpha recurrences at constant acceleration).
#include "motive/kernel/system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace motive {
namespace {

constexpr double kG = 9.81;
constexpr int kLinks = 20;
constexpr int kLegs = 8;
constexpr double kLink = 0.2;  // m

struct Star {
  System sys;
  std::vector<BodyId> bodies;
};

void build(Star& s, int threads) {
  s.sys.set_gravity({0, 0, -kG});
  BodySpec hub;
  hub.name = "hub";
  hub.mass = 50;
  hub.inertia_B = Vec3(5, 5, 8).asDiagonal();
  hub.angular_velocity_B = {1.0, 0.5, 1.5};  // tumbling: the chains bend
  hub.velocity_W = {0.3, 0, 1.0};
  s.bodies.push_back(s.sys.add_body(hub));
  for (int leg = 0; leg < kLegs; ++leg) {
    const double a = leg * 2 * M_PI / kLegs;
    const Vec3 along(std::cos(a), std::sin(a), 0), hinge(-std::sin(a), std::cos(a), 0);
    BodyId previous = s.bodies[0];
    for (int i = 0; i < kLinks; ++i) {
      BodySpec link;
      link.name = "link " + std::to_string(leg) + "." + std::to_string(i);
      link.mass = 1;
      link.inertia_B = Vec3(1e-3, 4e-3, 4e-3).asDiagonal();
      link.position_W = (0.5 + (i + 0.5) * kLink) * along;
      link.velocity_W = hub.velocity_W + hub.angular_velocity_B.cross(link.position_W);
      if (leg == 0) link.velocity_W.z() += 2.0 * i / kLinks;  // the first chain flicks up
      const BodyId b = s.sys.add_body(link);
      const Vec3 joint_W = (0.5 + i * kLink) * along;
      s.sys.add_revolute("hinge " + link.name, previous, b, frame_from_z_axis(joint_W, hinge));
      s.bodies.push_back(b);
      previous = b;
    }
  }
  IntegratorSettings in;
  in.threads = threads;
  s.sys.set_integrator(in);
  s.sys.finalize();
}

Vec3 centre_of_mass(const Star& s, Vec3* velocity) {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  double m = 0;
  for (BodyId b : s.bodies) {
    const double mb = b == s.bodies[0] ? 50.0 : 1.0;
    p += mb * s.sys.body(b).p_W;
    v += mb * s.sys.body(b).v_W;
    m += mb;
  }
  if (velocity) *velocity = v / m;
  return p / m;
}

TEST(ParallelStep, SameOnOneAndTwoThreadsAndTheCentreOfMassFalls) {
  Star one, two;
  build(one, 1);
  build(two, 2);
  const SolverStatistics stats = two.sys.solver_statistics();
  ASSERT_GT(stats.parallel_group_rows, stats.kkt_size / 2) << "the model should be split";
  EXPECT_LT(stats.parallel_work_fraction, 0.6);

  Vec3 v0;
  const Vec3 p0 = centre_of_mass(one, &v0);
  auto reach = [&] { return (one.sys.body(one.bodies[kLinks]).p_W - one.sys.body(one.bodies[0]).p_W).norm(); };
  const double reach0 = reach();
  const double h = 2e-3;
  for (int step = 1; step <= 150; ++step) {
    one.sys.step(h);
    two.sys.step(h);
    for (std::size_t k = 0; k < one.bodies.size(); ++k) {
      const BodyKinematics &a = one.sys.body(one.bodies[k]), &b = two.sys.body(two.bodies[k]);
      for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(a.p_W[i], b.p_W[i]) << "body " << k << " step " << step;
        ASSERT_EQ(a.v_W[i], b.v_W[i]) << "body " << k << " step " << step;
        ASSERT_EQ(a.w_B[i], b.w_B[i]) << "body " << k << " step " << step;
      }
    }
  }
  const double t = one.sys.time();
  const Vec3 p = centre_of_mass(one, nullptr);
  const Vec3 expected = p0 + v0 * t + Vec3(0, 0, -kG * t * t / 2);
  EXPECT_LT((p - expected).norm(), 1e-6) << "centre of mass " << p.transpose() << ", expected " << expected.transpose();
  // the first chain did bend: its tip is nearer the hub than when straight
  EXPECT_LT(reach(), reach0 - 1e-3);
}

}  // namespace
}  // namespace motive
