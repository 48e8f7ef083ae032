// TrackWheel DoubleTrackWheel and SingleTrackWheel: every corpus wheel file
// (M113, M113_RS, Marder road wheels, idler wheels, roller) loads and
// builds; the contact cylinders have the widths and offsets of Chrono's
// ChDoubleTrackWheel computed by hand from the file's numbers; a wheel
// pressed on a shoe-sized box carries its weight (the box on the track
// shoes' contact group), nothing under the guide gap touches it, and a
// terrain-group box is not seen at all; bad input is refused naming file
// and key; a "Visualization" "Mesh" whose file exists is offered to the
// replay on the wheel body (VisualShapesPort).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "motive/plugin_api/visual_ports.h"
#include "track_gear_test_util.h"

namespace motive {
namespace {

constexpr const char* kDoubleWheelFiles[] = {
    "M113/road_wheel/M113_DoubleRoadWheel_Left.json",     "M113/road_wheel/M113_DoubleRoadWheel_Right.json",
    "M113/idler_wheel/M113_DoubleIdlerWheel_Left.json",   "M113/idler_wheel/M113_DoubleIdlerWheel_Right.json",
    "M113_RS/road_wheel/M113_DoubleRoadWheel_Left.json",  "M113_RS/road_wheel/M113_DoubleRoadWheel_Right.json",
    "M113_RS/idler_wheel/M113_DoubleIdlerWheel_Left.json", "M113_RS/idler_wheel/M113_DoubleIdlerWheel_Right.json",
    "Marder/road_wheel/doubleRoadWheel0.json",            "Marder/road_wheel/doubleRoadWheel1.json",
    "Marder/idler_wheel/doubleIdlerWheel0.json",          "Marder/idler_wheel/doubleIdlerWheel1.json",
    "Marder/roller/roller.json",
};

// A wheel file of the M113's numbers, written inline.
std::string wheel_file(const std::string& tmpl = "DoubleTrackWheel", const std::string& radius = "0.305",
                       const std::string& mass = "35.56", const std::string& gap = "\"Gap\": 0.051,") {
  return R"({ "Name": "test wheel", "Type": "TrackWheel", "Template": ")" + tmpl + R"(",
  "Wheel": { "Radius": )" + radius + R"(, "Width": 0.181, )" + gap + R"( "Mass": )" + mass + R"(,
             "Inertia": [1.14, 2.16, 1.14] },
  "Contact Material": { "Coefficient of Friction": 0.4, "Coefficient of Restitution": 0.75,
                        "Properties": { "Young Modulus": 1e7, "Poisson Ratio": 0.3 } } })";
}

TEST(DoubleTrackWheel, EveryCorpusFileBuildsWithTheFilesCylinders) {
  if (!test::corpus_present()) GTEST_SKIP() << "no Chrono vehicle data at " << test::corpus_dir();
  for (const char* file : kDoubleWheelFiles) {
    SCOPED_TRACE(file);
    const test::Loaded l = test::load_tree(test::corpus_dir(), file);
    ASSERT_FALSE(l.errors) << l.messages;
    auto* w = l.as<TrackWheelSubsystem>();
    ASSERT_NE(w, nullptr);
    const double R = test::number_at(l.value, "Wheel", "Radius"), W = test::number_at(l.value, "Wheel", "Width"),
                 G = test::number_at(l.value, "Wheel", "Gap");
    EXPECT_DOUBLE_EQ(w->radius(), R);
    EXPECT_DOUBLE_EQ(w->width(), W);
    System sys;
    const BodyId chassis = test::add_fixed_chassis(sys);
    BuildContext ctx(sys);
    ctx.attach_to = chassis;
    ctx.X_VR.translation() = Vec3(1, 0.5, 0.2);
    ASSERT_TRUE(w->initialize(ctx).ok);
    EXPECT_EQ(w->built().bodies, 1);
    EXPECT_EQ(w->built().joints, 1);
    EXPECT_LT((sys.body(w->wheel()).p_W - Vec3(1, 0.5, 0.2)).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(sys.body_mass(w->wheel()), test::number_at(l.value, "Wheel", "Mass"));
    // two cylinders, each (W - G)/2 long, at +-(W + G)/4 along the spin axis
    ASSERT_EQ(sys.num_contact_shapes(), 2);
    for (int k = 0; k < 2; ++k) {
      const ContactShapeSpec& s = sys.contact_shape(k);
      EXPECT_EQ(s.shape.kind, ShapeKind::Cylinder);
      EXPECT_DOUBLE_EQ(s.shape.radius, R);
      EXPECT_NEAR(2 * s.shape.half_length, (W - G) / 2, 1e-15);
      EXPECT_NEAR(std::abs(s.shape.p_BS.y()), (W + G) / 4, 1e-15);
      EXPECT_NEAR(std::abs((s.shape.R_BS.col(2)).y()), 1.0, 1e-15);  // along the spin axis
      EXPECT_EQ(s.group, kContactGroupTrackWheel);
      EXPECT_EQ(s.mask, kContactMaskTrackWheel);
      EXPECT_DOUBLE_EQ(s.material.friction, 0.4);
      EXPECT_DOUBLE_EQ(s.material.restitution, 0.75);
      EXPECT_DOUBLE_EQ(s.material.young_modulus, 1e7);
    }
    EXPECT_NEAR(sys.contact_shape(0).shape.p_BS.y() + sys.contact_shape(1).shape.p_BS.y(), 0, 1e-15);
    sys.finalize();
    sys.step(1e-3);
  }
}

// The wheel on a carrier that slides vertically, dropped onto a box fixed
// to the ground.  Returns the contact resultant on the wheel after it
// settles, the carrier's height and the wheel.
struct Drop {
  ContactResultant on_wheel;
  double height = 0;  // m, wheel centre
  std::vector<ContactPoint> points;
};
Drop drop_on_box(const TrackWheelSubsystem* wheel_template, System& sys, const Vec3& box_half, const Vec3& box_centre,
                 std::uint32_t group, std::uint32_t mask, double carrier_mass, double seconds) {
  auto* w = const_cast<TrackWheelSubsystem*>(wheel_template);
  BodySpec carrier;
  carrier.name = "carrier";
  carrier.mass = carrier_mass;
  carrier.position_W = Vec3(0, 0, w->radius() + 0.002);
  const BodyId c = sys.add_body(carrier);
  sys.add_prismatic("slide", kGround, c, frame_from_z_axis(carrier.position_W, Vec3::UnitZ()));
  BuildContext ctx(sys);
  ctx.attach_to = c;
  ctx.X_VR.translation() = carrier.position_W;
  EXPECT_TRUE(w->initialize(ctx).ok);
  ContactShapeSpec box;
  box.name = "shoe";
  box.body = kGround;
  box.shape = ContactShape::box(box_half);
  box.shape.p_BS = box_centre;
  box.group = group;
  box.mask = mask;
  sys.add_contact_shape(box);
  sys.finalize();
  for (int i = 0; i < static_cast<int>(seconds / 1e-3); ++i) sys.step(1e-3);
  Drop d;
  d.on_wheel = sys.contact_resultant(w->wheel());
  d.height = sys.body(w->wheel()).p_W.z();
  d.points.assign(sys.contacts().begin(), sys.contacts().end());
  return d;
}

TEST(DoubleTrackWheel, PressedOnAShoeSizedBoxCarriesItsLoadOnBothHalves) {
  test::TempFolder folder;
  folder.write("wheel.json", wheel_file());
  const test::Loaded l = test::load_tree(folder.path(), "wheel.json");
  ASSERT_FALSE(l.errors) << l.messages;
  System sys;
  // an M113-sized shoe's pad: 0.15 m long, 0.4 m wide, 0.03 m thick, top at z = 0
  const double m_carrier = 500;
  const Drop d = drop_on_box(l.as<TrackWheelSubsystem>(), sys, Vec3(0.075, 0.2, 0.015), Vec3(0, 0, -0.015),
                             kContactGroupTrackShoe, kContactMaskShoeWheel, m_carrier, 1.5);
  // at rest the contact carries the wheel's and the carrier's weight
  const double weight = (35.56 + m_carrier) * test::kG;
  EXPECT_NEAR(d.on_wheel.force_W.z(), weight, 0.01 * weight);
  EXPECT_NEAR(d.on_wheel.force_W.x(), 0, 0.01 * weight);
  EXPECT_GT(d.on_wheel.depth, 0);
  EXPECT_LT(d.height, 0.305);
  // the halves share it equally (symmetric about the wheel's mid-plane)
  double left = 0, right = 0;
  for (const ContactPoint& p : d.points) (p.point_W.y() > 0 ? left : right) += std::abs(p.force_W.z());
  EXPECT_NEAR(left, right, 0.02 * weight);
  EXPECT_GT(left, 0.4 * weight);
}

TEST(DoubleTrackWheel, NothingTouchesItInTheGuideGap) {
  test::TempFolder folder;
  folder.write("wheel.json", wheel_file());
  const test::Loaded l = test::load_tree(folder.path(), "wheel.json");
  ASSERT_FALSE(l.errors) << l.messages;
  System sys;
  // a guide-like box 0.04 m wide (the gap is 0.051 m), reaching 0.05 m into the wheel's circle
  const Drop d = drop_on_box(l.as<TrackWheelSubsystem>(), sys, Vec3(0.05, 0.02, 0.05), Vec3(0, 0, 0.0),
                             kContactGroupTrackShoe, kContactMaskShoeWheel, 10, 0.01);
  EXPECT_EQ(d.on_wheel.points, 0);
}

TEST(DoubleTrackWheel, TheTerrainsGroupIsNotSeen) {
  test::TempFolder folder;
  folder.write("wheel.json", wheel_file());
  const test::Loaded l = test::load_tree(folder.path(), "wheel.json");
  ASSERT_FALSE(l.errors) << l.messages;
  System sys;
  const Drop d = drop_on_box(l.as<TrackWheelSubsystem>(), sys, Vec3(0.075, 0.2, 0.015), Vec3(0, 0, -0.015),
                             kContactGroupDefault, 0xffffffffu, 10, 0.1);
  EXPECT_EQ(d.on_wheel.points, 0);
  // it fell freely: z = z0 - g t^2 / 2 (0.1 s)
  EXPECT_NEAR(d.height, 0.307 - 0.5 * test::kG * 0.01, 2e-3);
}

TEST(SingleTrackWheel, OneCylinderOfTheFullWidthCarriesTheLoad) {
  test::TempFolder folder;
  folder.write("wheel.json", wheel_file("SingleTrackWheel", "0.305", "35.56", ""));
  const test::Loaded l = test::load_tree(folder.path(), "wheel.json");
  ASSERT_FALSE(l.errors) << l.messages;
  System sys;
  const Drop d = drop_on_box(l.as<TrackWheelSubsystem>(), sys, Vec3(0.075, 0.2, 0.015), Vec3(0, 0, -0.015),
                             kContactGroupTrackShoe, kContactMaskShoeWheel, 300, 1.5);
  ASSERT_EQ(sys.num_contact_shapes(), 2);  // the cylinder and the box
  EXPECT_NEAR(2 * sys.contact_shape(0).shape.half_length, 0.181, 1e-15);
  EXPECT_NEAR(sys.contact_shape(0).shape.p_BS.norm(), 0, 1e-15);
  const double weight = (35.56 + 300) * test::kG;
  EXPECT_NEAR(d.on_wheel.force_W.z(), weight, 0.01 * weight);
}

TEST(DoubleTrackWheel, ZeroRadiusIsRefusedNamingFileAndKey) {
  const std::string m = test::refusal("bad_wheel.json", wheel_file("DoubleTrackWheel", "0"));
  EXPECT_EQ(m.rfind("bad_wheel.json:", 0), 0u) << m;
  EXPECT_NE(m.find("/Wheel/Radius"), std::string::npos) << m;
  EXPECT_NE(m.find("DoubleTrackWheel"), std::string::npos) << m;
  EXPECT_NE(m.find("got 0"), std::string::npos) << m;
}

TEST(DoubleTrackWheel, NegativeMassAndAGapWiderThanTheWheelAreRefused) {
  std::string m = test::refusal("bad_wheel.json", wheel_file("DoubleTrackWheel", "0.305", "-3"));
  EXPECT_NE(m.find("/Wheel/Mass"), std::string::npos) << m;
  EXPECT_NE(m.find("-3"), std::string::npos) << m;
  m = test::refusal("bad_wheel.json", wheel_file("DoubleTrackWheel", "0.305", "35.56", "\"Gap\": 0.2,"));
  EXPECT_NE(m.find("/Wheel/Gap"), std::string::npos) << m;
  EXPECT_NE(m.find("[TrackWheel DoubleTrackWheel]"), std::string::npos) << m;
}

TEST(DoubleTrackWheel, ContactMaterialOutOfRangeIsRefused) {
  std::string text = test::replaced(wheel_file(), "\"Coefficient of Restitution\": 0.75", "\"Coefficient of Restitution\": 1.5");
  const std::string m = test::refusal("bad_wheel.json", text);
  EXPECT_NE(m.find("/Contact Material/Coefficient of Restitution"), std::string::npos) << m;
}

}  // namespace
}  // namespace motive

namespace motive {
namespace {

TEST(DoubleTrackWheel, AVisualizationMeshThatExistsRidesOnTheWheel) {
  test::TempFolder folder;
  std::filesystem::create_directories(folder.path() / "M113/meshes");
  folder.write("M113/meshes/Roller_L.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
  std::string text = wheel_file();
  text.insert(text.rfind('}'), R"(, "Visualization": { "Mesh": "vehicle/M113/meshes/Roller_L.obj" })");
  folder.write("wheel.json", text);
  const test::Loaded l = test::load_tree(folder.path(), "wheel.json");
  ASSERT_FALSE(l.errors) << l.messages;
  auto* w = l.as<TrackWheelSubsystem>();
  ASSERT_NE(w, nullptr);
  const auto* port = dynamic_cast<const VisualShapesPort*>(l.subsystem.get());
  ASSERT_NE(port, nullptr);
  EXPECT_TRUE(port->visual_meshes().empty());  // no body before initialize()
  System sys;
  BuildContext ctx(sys);
  ctx.attach_to = test::add_fixed_chassis(sys);
  ASSERT_TRUE(w->initialize(ctx).ok);
  const std::vector<VisualMesh> meshes = port->visual_meshes();
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].body.index, w->wheel().index);
  EXPECT_EQ(meshes[0].name, "vehicle/M113/meshes/Roller_L.obj");
  EXPECT_EQ(std::filesystem::path(meshes[0].path), folder.path() / "M113/meshes/Roller_L.obj");
  EXPECT_TRUE(meshes[0].R_BM.isIdentity());  // Chrono's DoubleTrackWheel: the mesh in the wheel's frame
}

}  // namespace
}  // namespace motive
