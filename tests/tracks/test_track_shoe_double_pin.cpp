// TrackShoe TrackShoeDoublePin on Chrono's M113 file and inline variants.
// References (hand calculations from the file's numbers, Chrono's
// ChTrackShoeDoublePin for the layout, release 9/10):
//   - layout: shoe body at x = -L_c/2 and connector at x = +L_s/2 of the
//     shoe frame, pitch L_s + L_c; one connector standing for two: mass
//     2 m_c, inertia 2 I_c plus 2 m_c (W/2)^2 on y; contact shapes at the
//     file's locations with the ground / wheel filters; the sprocket engages
//     the connector's pin ends at (+-L_c/2, +-W/2, 0);
//   - statics: three shoes hanging straight down from a pin stay at rest,
//     and each pin carries the weight of everything below it;
//   - bending spring: with "RSDA Data" the elastic energy of a chain
//     assembled with a bend of theta at one pin is k theta^2 / 2 (zero torque
//     straight, as Chrono's TrackBendingFunctor);
//   - refusals name file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tracks/track_drive_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;
using test::LoadedConfig;

const char* kFile = "M113/track_shoe/M113_TrackShoeDoublePin.json";
// M113_TrackShoeDoublePin.json
constexpr double kLs = 0.0984, kW = 0.2781, kMs = 18.02, kLc = 0.054, kRc = 0.02, kWc = 0.02, kMc = 2.0;

std::unique_ptr<LoadedConfig> corpus_shoe() {
  if (!test::corpus_present()) return nullptr;
  return std::make_unique<LoadedConfig>(test::corpus_dir(), kFile);
}

std::vector<std::shared_ptr<TrackShoeSubsystem>> make(const LoadedConfig& cfg, int n) {
  std::vector<std::shared_ptr<TrackShoeSubsystem>> out;
  for (int i = 0; i < n; ++i) {
    SubsystemPtr s = test::instantiate(cfg, "TrackShoe");
    if (!s) return {};
    s->rename("shoe" + std::to_string(i));
    out.push_back(std::dynamic_pointer_cast<TrackShoeSubsystem>(s));
  }
  return out;
}

Eigen::Isometry3d pose(const Mat3& R, const Vec3& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

TEST(TrackShoeDoublePin, BodiesAndShapesWhereTheFileSays) {
  auto cfg = corpus_shoe();
  if (!cfg) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  Diagnostics d;
  EXPECT_TRUE(test::registry().validate(cfg->node(), {}, d)) << d.to_string();
  EXPECT_TRUE(d.empty()) << d.to_string();
  auto shoes = make(*cfg, 1);
  ASSERT_EQ(shoes.size(), 1u);
  TrackShoeSubsystem& shoe = *shoes[0];
  EXPECT_NEAR(shoe.pitch(), kLs + kLc, 1e-15);
  EXPECT_NEAR(shoe.height(), 0.06, 1e-15);

  System sys;
  BuildContext ctx{sys};
  const Mat3 R = Eigen::AngleAxisd(0.4, Vec3::UnitY()).toRotationMatrix();
  ctx.X_VR = pose(R, Vec3(1.0, 0.5, 0.3));
  ASSERT_TRUE(shoe.initialize(ctx).ok);
  EXPECT_EQ(shoe.built().bodies, 2);
  const BodyId b = shoe.body();
  EXPECT_LT((sys.body(b).p_W - (ctx.X_VR * Vec3(-kLc / 2, 0, 0))).norm(), 1e-15);
  EXPECT_LT((sys.body(b).R_WB - R).norm(), 1e-15);
  EXPECT_NEAR(sys.body_mass(b), kMs, 1e-12);
  // the connector: the next body built
  const BodyId c{b.index + 1};
  EXPECT_LT((sys.body(c).p_W - (ctx.X_VR * Vec3(kLs / 2, 0, 0))).norm(), 1e-15);
  EXPECT_NEAR(sys.body_mass(c), 2 * kMc, 1e-12);
  EXPECT_NEAR(sys.body_inertia(c)(0, 0), 2 * 0.1, 1e-12);
  EXPECT_NEAR(sys.body_inertia(c)(1, 1), 2 * 0.1 + 2 * kMc * (kW / 2) * (kW / 2), 1e-12);
  EXPECT_NEAR(sys.body_inertia(c)(2, 2), 2 * 0.1, 1e-12);

  // the file's three boxes: pad bottom (ground), pad top and guide pin (wheels)
  ASSERT_EQ(sys.num_contact_shapes(), 3);
  const Vec3 loc[3] = {{0, 0, -0.015}, {0, 0, 0.015}, {0.045, 0, 0.0375}};
  const Vec3 half[3] = {{0.055, 0.095, 0.015}, {0.05, 0.09, 0.015}, {0.0142, 0.0057, 0.0375}};
  for (int i = 0; i < 3; ++i) {
    const ContactShapeSpec& s = sys.contact_shape(i);
    EXPECT_EQ(s.body, b);
    EXPECT_EQ(s.shape.kind, ShapeKind::Box);
    EXPECT_LT((s.shape.p_BS - loc[i]).norm(), 1e-15) << i;
    EXPECT_LT((s.shape.half_extents - half[i]).norm(), 1e-15) << i;
    EXPECT_EQ(s.group, kContactGroupTrackShoe);
    EXPECT_EQ(s.mask, i == 0 ? kContactMaskShoeGround : kContactMaskShoeWheel) << i;
    EXPECT_NEAR(s.material.friction, 0.8, 1e-15);
  }

  const SprocketEngagement e = shoe.engagement();
  ASSERT_EQ(e.pins.size(), 4u);
  EXPECT_TRUE(e.teeth.empty());
  for (const TrackPin& p : e.pins) {
    EXPECT_EQ(p.body, c);
    EXPECT_NEAR(std::abs(p.center_B.x()), kLc / 2, 1e-15);
    EXPECT_NEAR(std::abs(p.center_B.y()), kW / 2, 1e-15);
    EXPECT_EQ(p.center_B.z(), 0);
    EXPECT_NEAR(p.radius, kRc, 1e-15);
    EXPECT_NEAR(p.half_length, kWc / 2, 1e-15);
  }
  EXPECT_NEAR(e.material.friction, 0.8, 1e-15);
}

// Three shoes hanging straight down (x_S = -z_W) from a pin at the top
// shoe's rear end, ideal pins; the third shoe's connector is left unjoined
// (it is joined only when the third shoe is connected to a fourth) and
// falls away.  Equilibrium: nothing moves, and each pin carries the weight
// below it.
TEST(TrackShoeDoublePin, AHangingChainCarriesTheWeightBelowEachPin) {
  auto cfg = corpus_shoe();
  if (!cfg) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  auto shoes = make(*cfg, 3);
  ASSERT_EQ(shoes.size(), 3u);
  System sys;
  const double g = 9.81, p = kLs + kLc;
  sys.set_gravity(Vec3(0, 0, -g));
  Mat3 R;
  R.col(0) = -Vec3::UnitZ();
  R.col(1) = Vec3::UnitY();
  R.col(2) = R.col(0).cross(R.col(1));
  for (int k = 0; k < 3; ++k) {
    BuildContext ctx{sys};
    ctx.X_VR = pose(R, Vec3(0, 0, -(k + 0.5) * p));
    ASSERT_TRUE(shoes[k]->initialize(ctx).ok);
  }
  for (int k = 0; k < 2; ++k) {
    TrackShoeConnection how;
    const Status st = shoes[k]->connect(*shoes[k + 1], how, sys);
    ASSERT_TRUE(st.ok) << st.message;
  }
  const ConstraintId top =
      sys.add_revolute("top", kGround, shoes[0]->body(), frame_from_z_axis(Vec3::Zero(), Vec3::UnitY()));
  sys.finalize();
  std::vector<Vec3> p0;
  for (auto& s : shoes) p0.push_back(sys.body(s->body()).p_W);
  for (int i = 0; i < 500; ++i) sys.step(1e-3);
  for (int k = 0; k < 3; ++k) EXPECT_LT((sys.body(shoes[k]->body()).p_W - p0[k]).norm(), 1e-9) << k;
  const double mc = 2 * kMc;  // one connector body
  struct Pin {
    std::string name;
    double mass_below;
  };
  const Pin pins[] = {{"shoe0_pin", 2 * kMs + 2 * mc}, {"shoe0_cpin", 2 * kMs + mc}, {"shoe1_pin", kMs + mc},
                      {"shoe1_cpin", kMs}};
  for (const Pin& pin : pins) {
    const auto id = sys.find_constraint(pin.name);
    ASSERT_TRUE(id) << pin.name;
    const Vec3 f = sys.reaction(*id).force_W;  // on the lower body
    EXPECT_NEAR(f.z(), pin.mass_below * g, 1e-6) << pin.name;
    EXPECT_NEAR(std::hypot(f.x(), f.y()), 0, 1e-6) << pin.name;
  }
  EXPECT_NEAR(sys.reaction(top).force_W.z(), (3 * kMs + 2 * mc) * g, 1e-6);
}

// The same chain let go at small angles theta_k (shoe k and its connector
// turned together about y): the kernel's initial angular accelerations are
// the linearized compound pendulum's, theta'' = -M^-1 K theta, with links
// j = shoe0, conn0, shoe1, conn1, shoe2 of mass m_j, centre c_j below the
// link's top pin, pin-to-pin length l_j and inertia I_j about y:
//   M = sum_j m_j a_j a_j^T + diag(I_j), a_j = (l_0, .., l_(j-1), c_j, 0, ..),
//   K = diag(g (m_j c_j + l_j sum_(k>j) m_k))
// (Lagrange's equations of the chain, by hand), the layout and inertias the
// file's: the one-connector body's y moment with Chrono's 2 m_c (W/2)^2.
TEST(TrackShoeDoublePin, ALetGoChainAcceleratesAsTheLinearizedCompoundPendulum) {
  auto cfg = corpus_shoe();
  if (!cfg) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  auto shoes = make(*cfg, 3);
  ASSERT_EQ(shoes.size(), 3u);
  System sys;
  const double g = 9.81, p = kLs + kLc;
  sys.set_gravity(Vec3(0, 0, -g));
  const double theta[3] = {1e-4, -2e-4, 1.5e-4};
  Vec3 rear = Vec3::Zero();  // shoe k's rear pin
  for (int k = 0; k < 3; ++k) {
    Mat3 R;  // x_S down, turned by theta about y
    R.col(0) = Eigen::AngleAxisd(theta[k], Vec3::UnitY()) * Vec3(0, 0, -1);
    R.col(1) = Vec3::UnitY();
    R.col(2) = R.col(0).cross(R.col(1));
    BuildContext ctx{sys};
    ctx.X_VR = pose(R, rear + R.col(0) * (p / 2));
    ASSERT_TRUE(shoes[k]->initialize(ctx).ok);
    rear += R.col(0) * p;
  }
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(shoes[k]->connect(*shoes[k + 1], TrackShoeConnection{}, sys).ok);
  sys.add_revolute("top", kGround, shoes[0]->body(), frame_from_z_axis(Vec3::Zero(), Vec3::UnitY()));
  sys.finalize();

  const double mc = 2 * kMc, Ic = 2 * 0.1 + 2 * kMc * (kW / 2) * (kW / 2), Is = 0.04;
  const double m[5] = {kMs, mc, kMs, mc, kMs}, c[5] = {kLs / 2, kLc / 2, kLs / 2, kLc / 2, kLs / 2};
  const double l[5] = {kLs, kLc, kLs, kLc, kLs}, I[5] = {Is, Ic, Is, Ic, Is};
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero(), K = M;
  for (int j = 0; j < 5; ++j) {
    Eigen::Matrix<double, 5, 1> a = Eigen::Matrix<double, 5, 1>::Zero();
    for (int i = 0; i < j; ++i) a[i] = l[i];
    a[j] = c[j];
    M += m[j] * a * a.transpose();
    M(j, j) += I[j];
    double below = 0;
    for (int k = j + 1; k < 5; ++k) below += m[k];
    K(j, j) = g * (m[j] * c[j] + l[j] * below);
  }
  Eigen::Matrix<double, 5, 1> th;
  th << theta[0], theta[0], theta[1], theta[1], theta[2];
  const Eigen::Matrix<double, 5, 1> acc = -M.ldlt().solve(K * th);
  const BodyId body[5] = {shoes[0]->body(), BodyId{shoes[0]->body().index + 1}, shoes[1]->body(),
                          BodyId{shoes[1]->body().index + 1}, shoes[2]->body()};
  for (int j = 0; j < 5; ++j)
    EXPECT_NEAR(sys.body_angular_acceleration_B(body[j]).y(), acc[j], 1e-4 * acc.cwiseAbs().maxCoeff()) << j;
  EXPECT_GT(acc.cwiseAbs().maxCoeff(), 1e-3);
}

// "RSDA Data" as the track assembly passes it: two shoes, the second bent by
// theta at its rear pin (the first shoe's connector front pin).  Only that
// pin is bent, so the elastic energy is k theta^2 / 2.
TEST(TrackShoeDoublePin, BendingSpringIsRelaxedStraight) {
  auto cfg = corpus_shoe();
  if (!cfg) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  auto shoes = make(*cfg, 2);
  ASSERT_EQ(shoes.size(), 2u);
  System sys;
  sys.set_gravity(Vec3::Zero());
  const double p = kLs + kLc, theta = 0.3, k = 1000;
  {
    BuildContext ctx{sys};
    ASSERT_TRUE(shoes[0]->initialize(ctx).ok);
  }
  // the second shoe's rear pin at the first's front pin, turned by theta about y
  const Vec3 pin(p / 2, 0, 0);
  const Mat3 R = Eigen::AngleAxisd(-theta, Vec3::UnitY()).toRotationMatrix();  // x towards +z
  {
    BuildContext ctx{sys};
    ctx.X_VR = pose(R, pin + R * Vec3(p / 2, 0, 0));
    ASSERT_TRUE(shoes[1]->initialize(ctx).ok);
  }
  TrackShoeConnection how;
  how.rsda = true;
  how.rsda_stiffness = k;
  how.rsda_damping = 10;
  ASSERT_TRUE(shoes[0]->connect(*shoes[1], how, sys).ok);
  sys.finalize();
  EXPECT_NEAR(sys.elastic_potential_energy(), 0.5 * k * theta * theta, 1e-9);
  EXPECT_LT(sys.position_violation(), 1e-12);
}

const std::string kInline = R"json({
  "Name": "S", "Type": "TrackShoe", "Template": "TrackShoeDoublePin",
  "Topology": TOPOLOGY,
  "Shoe": { "Length": LENGTH, "Width": 0.2781, "Height": 0.06, "Mass": 18.02, "Inertia": [0.22, 0.04, 0.25] },
  "Connector": { "Radius": 0.02, "Length": 0.054, "Width": 0.02, "Mass": 2.0, "Inertia": [0.1, 0.1, 0.1] },
  "Contact": {
    "Connector Material": { "Coefficient of Friction": 0.8, "Coefficient of Restitution": 0.75 },
    "Shoe Materials": [ { "Coefficient of Friction": 0.8, "Coefficient of Restitution": 0.75 } ],
    "Shoe Shapes": [ { "Type": "BOX", "Ground Contact": true, "Location": [0, 0, -0.015],
                       "Dimensions": [0.11, 0.19, 0.03], "Material Index": 0 } ]
  }
})json";

std::string config(const std::string& topology = "\"Two Connectors\"", const std::string& length = "0.0984") {
  return test::with(test::with(kInline, "TOPOLOGY", topology), "LENGTH", length);
}

TEST(TrackShoeDoublePin, TwoConnectorsFlankTheShoeAndNeedBushings) {
  InlineConfig in(config());
  auto shoes = make(*in.config, 2);
  ASSERT_EQ(shoes.size(), 2u);
  System sys;
  for (int k = 0; k < 2; ++k) {
    BuildContext ctx{sys};
    ctx.X_VR = pose(Mat3::Identity(), Vec3((kLs + kLc) * k, 0, 0));
    ASSERT_TRUE(shoes[k]->initialize(ctx).ok);
  }
  EXPECT_EQ(shoes[0]->built().bodies, 3);
  const BodyId cl{shoes[0]->body().index + 1}, cr{shoes[0]->body().index + 2};
  EXPECT_LT((sys.body(cl).p_W - Vec3(kLs / 2, kW / 2, 0)).norm(), 1e-15);
  EXPECT_LT((sys.body(cr).p_W - Vec3(kLs / 2, -kW / 2, 0)).norm(), 1e-15);
  EXPECT_NEAR(sys.body_mass(cl), kMc, 1e-15);
  EXPECT_EQ(shoes[0]->engagement().pins.size(), 4u);
  TrackShoeConnection ideal;
  const Status st = shoes[0]->connect(*shoes[1], ideal, sys);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("needs the track assembly's \"Bushing Data\""), std::string::npos) << st.message;
  TrackShoeConnection bushed;
  bushed.bushings = true;
  bushed.stiffness_linear = 1e7;
  bushed.stiffness_rotational = 1e5;
  ASSERT_TRUE(shoes[0]->connect(*shoes[1], bushed, sys).ok);
  EXPECT_EQ(shoes[0]->built().forces, 4);  // two pins per connector
  // the bushings rest as assembled
  sys.finalize();
  EXPECT_NEAR(sys.elastic_potential_energy(), 0, 1e-12);
}

TEST(TrackShoeDoublePin, BadValuesAreRefusedNamingFileAndKey) {
  std::string m = test::refusal("bad_shoe.json", config("\"Three Connectors\""));
  EXPECT_EQ(m.rfind("bad_shoe.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Topology"), std::string::npos) << m;
  EXPECT_NE(m.find("expected \"One Connector\" or \"Two Connectors\""), std::string::npos) << m;
  m = test::refusal("bad_shoe.json", config("\"One Connector\"", "-0.1"));
  EXPECT_NE(m.find("/Shoe/Length: expected a number > 0 m, got -0.1"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackShoe TrackShoeDoublePin]"), std::string::npos) << m;
}

TEST(TrackShoeDoublePinCorpus, EveryFileLoads) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int loaded = 0;
  for (const std::string& rel : test::corpus_files("TrackShoeDoublePin")) {
    const LoadedConfig cfg(test::corpus_dir(), rel);
    SCOPED_TRACE(rel);
    Diagnostics d;
    EXPECT_TRUE(test::registry().validate(cfg.node(), {}, d)) << d.to_string();
    auto shoes = make(cfg, 1);
    ASSERT_EQ(shoes.size(), 1u);
    System sys;
    EXPECT_TRUE(shoes[0]->initialize(BuildContext{sys}).ok);
    ++loaded;
  }
  EXPECT_GE(loaded, 1);  // M113
}

}  // namespace
}  // namespace motive
