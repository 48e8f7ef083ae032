// TrackShoe TrackShoeBandBushing on Chrono's M113 file and inline variants.
// References (hand calculations from the file's numbers; Chrono's
// ChTrackShoeBand / ChTrackShoeBandBushing for the layout, release 9/10):
//   - layout: pitch = tooth base + web length; the tread's centre at
//     x = -l_w/2 of the shoe frame, web segment i at -p/2 + t_b + (i + 1/2)
//     l_w/n, each segment m_w/n; the guide, body and pad boxes and the web
//     boxes with their sizes and filters; two teeth at y = +-(W - t_w)/2 on
//     the web's inner face;
//   - statics: a chain of three shoes hanging from its top tread stretches
//     each bushing by (weight below) / "Stiffness Linear", so the lowest web
//     segment sinks by g / k (6 m_t + 9 m_w) (five bushings: 2 m_t + 3 m_w,
//     2 m_t + 2 m_w, m_t + 2 m_w, m_t + m_w, m_w below them);
//   - refusals name file and key.
#include <gtest/gtest.h>

#include <cmath>

#include "tracks/track_drive_test_util.h"

namespace motive {
namespace {

using test::InlineConfig;
using test::LoadedConfig;

const char* kFile = "M113/track_shoe/M113_TrackShoeBandBushing.json";
// M113_TrackShoeBandBushing.json
constexpr double kW = 0.3175, kMt = 1.8, kTreadLength = 0.075296, kTreadThickness = 0.016328;
constexpr double kTipLength = 0.013104, kBaseLength = 0.055016, kToothWidth = 0.0508, kToothHeight = 0.04004;
constexpr double kArc = 0.05616, kMw = 0.33, kWebLength = 0.03484, kWebThickness = 0.019552;
constexpr double kKlin = 7e7;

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

TEST(TrackShoeBandBushing, BodiesShapesAndTeethWhereTheFileSays) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  const LoadedConfig cfg(test::corpus_dir(), kFile);
  Diagnostics d;
  EXPECT_TRUE(test::registry().validate(cfg.node(), {}, d)) << d.to_string();
  EXPECT_TRUE(d.empty()) << d.to_string();
  auto shoes = make(cfg, 1);
  ASSERT_EQ(shoes.size(), 1u);
  TrackShoeSubsystem& shoe = *shoes[0];
  const double p = kBaseLength + kWebLength;
  EXPECT_NEAR(shoe.pitch(), p, 1e-15);
  EXPECT_NEAR(shoe.height(), 0.06, 1e-15);

  System sys;
  BuildContext ctx{sys};
  const Mat3 R = Eigen::AngleAxisd(-0.7, Vec3::UnitY()).toRotationMatrix();
  ctx.X_VR = pose(R, Vec3(-2.0, 1.1, 0.4));
  ASSERT_TRUE(shoe.initialize(ctx).ok);
  EXPECT_EQ(shoe.built().bodies, 2);   // "Number Segments": 1
  EXPECT_EQ(shoe.built().forces, 1);   // tread to web
  const BodyId t = shoe.body(), w{t.index + 1};
  EXPECT_LT((sys.body(t).p_W - ctx.X_VR * Vec3(-kWebLength / 2, 0, 0)).norm(), 1e-15);
  EXPECT_LT((sys.body(w).p_W - ctx.X_VR * Vec3(-p / 2 + kBaseLength + kWebLength / 2, 0, 0)).norm(), 1e-15);
  EXPECT_NEAR(sys.body_mass(t), kMt, 1e-15);
  EXPECT_NEAR(sys.body_mass(w), kMw, 1e-15);

  // guide, body, pad on the tread; one box on the web
  ASSERT_EQ(sys.num_contact_shapes(), 4);
  struct Box {
    BodyId body;
    Vec3 center, size;
    std::uint32_t mask;
  };
  const Box boxes[4] = {
      {t, {0, 0, kWebThickness / 2 + 0.075 / 2}, {0.0529, 0.0114, 0.075}, kContactMaskShoeWheel},
      {t, {0, 0, 0}, {kBaseLength, kW, kWebThickness}, kContactMaskShoeWheel},
      {t, {0, 0, -(kWebThickness + kTreadThickness) / 2}, {kTreadLength, kW, kTreadThickness}, kContactMaskShoeGround},
      {w, {0, 0, 0}, {kWebLength, kW, kWebThickness}, kContactMaskShoeGround | kContactMaskShoeWheel},
  };
  for (int i = 0; i < 4; ++i) {
    const ContactShapeSpec& s = sys.contact_shape(i);
    EXPECT_EQ(s.body, boxes[i].body) << i;
    EXPECT_EQ(s.shape.kind, ShapeKind::Box) << i;
    EXPECT_LT((s.shape.p_BS - boxes[i].center).norm(), 1e-15) << i;
    EXPECT_LT((2 * s.shape.half_extents - boxes[i].size).norm(), 1e-15) << i;
    EXPECT_EQ(s.mask, boxes[i].mask) << i;
    EXPECT_EQ(s.group, kContactGroupTrackShoe) << i;
  }

  const SprocketEngagement e = shoe.engagement();
  EXPECT_TRUE(e.pins.empty());
  ASSERT_EQ(e.teeth.size(), 2u);
  for (const TrackTooth& tooth : e.teeth) {
    EXPECT_EQ(tooth.body, t);
    EXPECT_NEAR(tooth.base_center_B.x(), 0, 1e-15);
    EXPECT_NEAR(std::abs(tooth.base_center_B.y()), (kW - kToothWidth) / 2, 1e-15);
    EXPECT_NEAR(tooth.base_center_B.z(), kWebThickness / 2, 1e-15);
    EXPECT_NEAR(tooth.base_length, kBaseLength, 1e-15);
    EXPECT_NEAR(tooth.tip_length, kTipLength, 1e-15);
    EXPECT_NEAR(tooth.height, kToothHeight, 1e-15);
    EXPECT_NEAR(tooth.width, kToothWidth, 1e-15);
    EXPECT_NEAR(tooth.arc_radius, kArc, 1e-15);
    // Chrono's sprocket contact takes the tip at Tooth Height + Tread
    // Thickness / 2 from the tread's centre: 0.04004 + 0.008164 - 0.009776
    // above the base
    EXPECT_NEAR(tooth.tip_contact_height, 0.038428, 1e-15);
  }
  EXPECT_NE(e.teeth[0].base_center_B.y(), e.teeth[1].base_center_B.y());
}

TEST(TrackShoeBandBushing, AHangingChainStretchesEachBushingByTheWeightBelow) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  const LoadedConfig cfg(test::corpus_dir(), kFile);
  auto shoes = make(cfg, 3);
  ASSERT_EQ(shoes.size(), 3u);
  System sys;
  const double g = 9.81, p = kBaseLength + kWebLength;
  sys.set_gravity(Vec3(0, 0, -g));
  Mat3 R;  // hanging: x_S down
  R.col(0) = -Vec3::UnitZ();
  R.col(1) = Vec3::UnitY();
  R.col(2) = R.col(0).cross(R.col(1));
  for (int k = 0; k < 3; ++k) {
    BuildContext ctx{sys};
    ctx.X_VR = pose(R, Vec3(0, 0, -(k + 0.5) * p));
    ASSERT_TRUE(shoes[k]->initialize(ctx).ok);
  }
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(shoes[k]->connect(*shoes[k + 1], TrackShoeConnection{}, sys).ok);
  const BodyId top = shoes[0]->body();
  sys.add_lock("top", kGround, top, Frame{sys.body(top).p_W, R});
  sys.finalize();
  const BodyId lowest{shoes[2]->body().index + 1};  // the last web segment
  const double z0 = sys.body(lowest).p_W.z();
  for (int i = 0; i < 1000; ++i) sys.step(1e-3);
  const double sink = z0 - sys.body(lowest).p_W.z();
  const double expected = g / kKlin * (6 * kMt + 9 * kMw);  // about 1.9 um
  EXPECT_NEAR(sink, expected, 1e-3 * expected);
  EXPECT_NEAR(sys.body(lowest).p_W.x(), 0, 1e-12);
  // and the top tread's lock carries the whole chain
  const double total = 3 * (kMt + kMw);
  EXPECT_NEAR(sys.reaction(*sys.find_constraint("top")).force_W.z(), total * g, 1e-6 * total * g);
}

const std::string kInline = R"json({
  "Name": "B", "Type": "TrackShoe", "Template": "TrackShoeBandBushing",
  "Belt Width": 0.3175, "Shoe Height": 0.06,
  "Tread": { "Mass": 1.8, "Inertia": [0.015, 0.001, 0.016], "Length": 0.075296, "Thickness": 0.016328,
             "Tooth Tip Length": TIP, "Tooth Base Length": 0.055016, "Tooth Width": 0.0508,
             "Tooth Height": 0.04004, "Tooth Arc Radius": 0.05616 },
  "Web": { "Number Segments": SEGMENTS, "Mass": 0.33, "Inertia": [0.003, 0.001, 0.003], "Length": 0.03484,
           "Thickness": 0.019552 },
  "Guide Pin": { "Dimensions": [0.0529, 0.0114, 0.075], "Offset": 0 },
  "Bushing Data": { "Stiffness Linear": 7e7, "Damping Linear": 0.35e7, "Stiffness Rotational": 1e5,
                    "Damping Rotational": 0.05e5,
                    "DOF": { "Stiffness Linear": 0, "Damping Linear": 0, "Stiffness Rotational": 500,
                             "Damping Rotational": 25 } },
  "Contact Materials": {
    "Pad Material": { "Coefficient of Friction": 0.8, "Coefficient of Restitution": 0.75 },
    "Body Material": { "Coefficient of Friction": 0.7, "Coefficient of Restitution": 0.75 },
    "Guide Material": { "Coefficient of Friction": 0.6, "Coefficient of Restitution": 0.75 },
    "Tooth Material": { "Coefficient of Friction": 0.5, "Coefficient of Restitution": 0.75 } }
})json";

std::string config(const std::string& segments = "3", const std::string& tip = "0.013104") {
  return test::with(test::with(kInline, "SEGMENTS", segments), "TIP", tip);
}

TEST(TrackShoeBandBushing, WebSegmentsShareTheWebAndTheBushingsRestAsAssembled) {
  InlineConfig in(config("3"));
  auto shoes = make(*in.config, 2);
  ASSERT_EQ(shoes.size(), 2u);
  System sys;
  const double p = kBaseLength + kWebLength, seg = kWebLength / 3;
  for (int k = 0; k < 2; ++k) {
    BuildContext ctx{sys};
    ctx.X_VR = pose(Mat3::Identity(), Vec3(k * p, 0, 0));
    ASSERT_TRUE(shoes[k]->initialize(ctx).ok);
  }
  EXPECT_EQ(shoes[0]->built().bodies, 4);
  EXPECT_EQ(shoes[0]->built().forces, 3);
  const BodyId t = shoes[0]->body();
  for (int i = 0; i < 3; ++i) {
    const BodyId w{t.index + 1 + i};
    EXPECT_NEAR(sys.body(w).p_W.x(), -p / 2 + kBaseLength + (i + 0.5) * seg, 1e-15) << i;
    EXPECT_NEAR(sys.body_mass(w), kMw / 3, 1e-15) << i;
    EXPECT_NEAR(sys.body_inertia(w)(1, 1), 0.001, 1e-15) << i;  // the whole web's, as Chrono
  }
  ASSERT_TRUE(shoes[0]->connect(*shoes[1], TrackShoeConnection{}, sys).ok);
  EXPECT_EQ(shoes[0]->built().forces, 4);
  // the last segment's front pin is the next tread's rear pin
  const BodyId last{t.index + 3};
  const Vec3 front = sys.body(last).p_W + Vec3(seg / 2, 0, 0);
  EXPECT_LT((front - (sys.body(shoes[1]->body()).p_W - Vec3(kBaseLength / 2, 0, 0))).norm(), 1e-15);
  sys.finalize();
  EXPECT_NEAR(sys.elastic_potential_energy(), 0, 1e-15);
  EXPECT_NEAR(shoes[0]->engagement().material.friction, 0.5, 1e-15);
}

TEST(TrackShoeBandBushing, BadValuesAreRefusedNamingFileAndKey) {
  std::string m = test::refusal("bad_band.json", config("0"));
  EXPECT_EQ(m.rfind("bad_band.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Web/Number Segments: expected"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackShoe TrackShoeBandBushing]"), std::string::npos) << m;
  m = test::refusal("bad_band.json", config("1", "0.06"));
  EXPECT_NE(m.find("/Tread/Tooth Tip Length: expected a tooth tip no longer than its base"), std::string::npos) << m;
}

TEST(TrackShoeBandBushingCorpus, EveryFileLoads) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  int loaded = 0;
  for (const std::string& rel : test::corpus_files("TrackShoeBandBushing")) {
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
