// TrackShoe TrackShoeSinglePin, from Chrono's M113 file: the contact shapes
// stand where the file puts them with the running gear's filters; two shoes
// joined by connect() swing as a compound pendulum about the front pin
// (period 2 pi sqrt((I_yy + m d^2) / (m g d)), d = pitch / 2, from the
// file's mass and inertia) with the pin holding; with bushings the hanging
// shoe's pin stretches by m g / k.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motive/plugin_api/visual_ports.h"
#include "support/plugin_test_util.h"
#include "support/subsystem_loader.h"

namespace motive {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr const char* kShoeFile = "M113/track_shoe/M113_TrackShoeSinglePin.json";
// the file's numbers
constexpr double kMass = 18.02, kIyy = 0.04, kPitch = 0.154, kG = 9.81;

TrackShoeSubsystem* load_shoe(test_loader::Loaded& holder) {
  holder = test_loader::load(test::corpus_dir(), kShoeFile);
  EXPECT_TRUE(holder.subsystem) << holder.messages;
  return holder.as<TrackShoeSubsystem>();
}

Eigen::Isometry3d pose(const Vec3& p, const Mat3& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

class TrackShoeSinglePinTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(test::corpus_dir() / kShoeFile)) GTEST_SKIP() << "Chrono's data corpus is absent";
  }
};

TEST_F(TrackShoeSinglePinTest, ContactShapesStandWhereTheFileSays) {
  test_loader::Loaded holder;
  TrackShoeSubsystem* shoe = load_shoe(holder);
  ASSERT_TRUE(shoe);
  EXPECT_DOUBLE_EQ(shoe->pitch(), kPitch);
  EXPECT_DOUBLE_EQ(shoe->height(), 0.06);
  System sys;
  BuildContext ctx(sys);
  ctx.X_VR = pose(Vec3(1, 2, 3), Mat3::Identity());
  ASSERT_TRUE(shoe->initialize(ctx).ok);
  EXPECT_DOUBLE_EQ(sys.body_mass(shoe->body()), kMass);
  EXPECT_NEAR((sys.body(shoe->body()).p_W - Vec3(1, 2, 3)).norm(), 0, 1e-15);
  ASSERT_EQ(sys.num_contact_shapes(), 5);
  // the file's boxes: location, full dimensions, ground contact
  struct Box { Vec3 location, dims; bool ground; };
  const Box boxes[] = {{{0, 0, -0.015}, {0.11, 0.19, 0.03}, true},
                       {{0, 0, 0.015}, {0.10, 0.18, 0.03}, false},
                       {{0.045, 0, 0.0375}, {0.0284, 0.0114, 0.075}, false},
                       {{0, 0.16245, 0}, {0.1315, 0.0542, 0.02}, true},
                       {{0, -0.16245, 0}, {0.1315, 0.0542, 0.02}, true}};
  for (int i = 0; i < 5; ++i) {
    const ContactShapeSpec& s = sys.contact_shape(i);
    EXPECT_EQ(s.shape.kind, ShapeKind::Box);
    EXPECT_NEAR((s.shape.p_BS - boxes[i].location).norm(), 0, 1e-15) << i;
    EXPECT_NEAR((2 * s.shape.half_extents - boxes[i].dims).norm(), 0, 1e-15) << i;
    EXPECT_EQ(s.group, kContactGroupTrackShoe);
    EXPECT_EQ(s.mask, boxes[i].ground ? kContactMaskShoeGround : kContactMaskShoeWheel) << i;
  }
  // the sprocket engages the two pins of the "Cylinder Shape"
  const SprocketEngagement e = shoe->engagement();
  ASSERT_EQ(e.pins.size(), 2u);
  EXPECT_DOUBLE_EQ(e.pins[0].center_B.x(), 0.0535);
  EXPECT_DOUBLE_EQ(e.pins[1].center_B.x(), -0.061);
  EXPECT_DOUBLE_EQ(e.pins[0].radius, 0.015);
  EXPECT_DOUBLE_EQ(e.material.friction, 0.8);
}

// Shoe A locked to the ground, shoe B hanging from A's front pin, turned by
// `angle` from the vertical.
struct Pendulum {
  test_loader::Loaded ha, hb;
  TrackShoeSubsystem *a = nullptr, *b = nullptr;
  System sys;
  Vec3 pin_W{kPitch / 2, 0, 0};

  void build(double angle, const TrackShoeConnection& how) {
    a = load_shoe(ha);
    b = load_shoe(hb);
    ASSERT_TRUE(a && b);
    a->rename("a");
    b->rename("b");
    BuildContext ca(sys);
    ASSERT_TRUE(a->initialize(ca).ok);
    // hanging: x_B down, y_B = y, z_B = x_B cross y_B
    Mat3 R;
    R.col(0) = Vec3(0, 0, -1), R.col(1) = Vec3(0, 1, 0), R.col(2) = Vec3(1, 0, 0);
    R = Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix() * R;
    BuildContext cb(sys);
    cb.X_VR = pose(pin_W + R * Vec3(kPitch / 2, 0, 0), R);
    ASSERT_TRUE(b->initialize(cb).ok);
    sys.add_lock("a_fixed", kGround, a->body(), Frame{Vec3::Zero(), Mat3::Identity()});
    ASSERT_TRUE(a->connect(*b, how, sys).ok);
    sys.set_gravity(Vec3(0, 0, -kG));
    sys.finalize();
  }
  // B's rear pin in the world
  Vec3 b_pin() const {
    const BodyKinematics& k = sys.body(b->body());
    return k.p_W + k.R_WB * Vec3(-kPitch / 2, 0, 0);
  }
  // B's swing from the vertical, positive about -y (x of B's centre ahead of the pin)
  double swing() const {
    const Vec3 d = sys.body(b->body()).p_W - pin_W;
    return std::atan2(d.x(), -d.z());
  }
};

TEST_F(TrackShoeSinglePinTest, PinnedShoesSwingAsACompoundPendulum) {
  Pendulum p;
  p.build(0.05, TrackShoeConnection{});
  if (HasFatalFailure()) return;
  const double d = kPitch / 2;
  const double T = 2 * kPi * std::sqrt((kIyy + kMass * d * d) / (kMass * kG * d));  // 0.6526 s
  const double h = 5e-4;
  std::vector<double> upward_crossings;
  double prev = p.swing(), max_gap = 0;
  for (int i = 0; i < static_cast<int>(4 * T / h); ++i) {
    p.sys.step(h);
    const double now = p.swing();
    if (prev < 0 && now >= 0) upward_crossings.push_back(p.sys.time() - h * now / (now - prev));
    prev = now;
    max_gap = std::max(max_gap, (p.b_pin() - p.pin_W).norm());
  }
  ASSERT_GE(upward_crossings.size(), 3u);
  const double measured = (upward_crossings.back() - upward_crossings.front()) / (upward_crossings.size() - 1);
  EXPECT_NEAR(measured, T, 0.005 * T);
  EXPECT_LT(max_gap, 1e-6);  // the pin holds
}

TEST_F(TrackShoeSinglePinTest, BushingStretchesByWeightOverStiffness) {
  TrackShoeConnection how;
  how.bushings = true;
  how.stiffness_linear = 1e6;
  how.damping_linear = 5e3;
  how.stiffness_rotational = 1e4;
  how.damping_rotational = 50;
  Pendulum p;
  p.build(0.0, how);
  if (HasFatalFailure()) return;
  for (int i = 0; i < 2000; ++i) p.sys.step(1e-3);
  // the hanging shoe's weight on the bushing: a drop of m g / k
  const Vec3 stretch = p.b_pin() - p.pin_W;
  EXPECT_NEAR(stretch.z(), -kMass * kG / how.stiffness_linear, 0.01 * kMass * kG / how.stiffness_linear);
  EXPECT_NEAR(stretch.x(), 0, 1e-7);
}

TEST_F(TrackShoeSinglePinTest, BadShapeIsRefusedNamingTheKey) {
  test::TempFolder dir;
  std::ifstream in(test::corpus_dir() / kShoeFile);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "\"Material Index\": 2";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"Material Index\": 7");
  dir.write("shoe.json", text);
  const test_loader::Loaded l = test_loader::load(dir.path(), "shoe.json");
  EXPECT_FALSE(l.subsystem);
  EXPECT_NE(l.messages.find("Material Index"), std::string::npos) << l.messages;
  EXPECT_NE(l.messages.find("shoe.json"), std::string::npos) << l.messages;
}

// The file's "Visualization" "Mesh" (absent from the corpus) is offered to
// the replay on the shoe body, unresolved, so the replay names it in a warning.
TEST_F(TrackShoeSinglePinTest, TheFilesVisualizationMeshIsOfferedOnTheShoe) {
  test_loader::Loaded holder;
  TrackShoeSubsystem* shoe = load_shoe(holder);
  ASSERT_TRUE(shoe);
  const auto* port = dynamic_cast<const VisualShapesPort*>(shoe);
  ASSERT_NE(port, nullptr);
  System sys;
  BuildContext ctx(sys);
  ASSERT_TRUE(shoe->initialize(ctx).ok);
  const std::vector<VisualMesh> meshes = port->visual_meshes();
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].name, "vehicle/M113/meshes/TrackShoeSinglePin.obj");
  EXPECT_EQ(meshes[0].body.index, shoe->body().index);
  EXPECT_GT(meshes[0].key.line, 0);
}

}  // namespace
}  // namespace motive
