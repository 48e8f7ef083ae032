// The subchassis port (BuildContext::subchassis_beams) in the suspensions
// that Chrono attaches to a subchassis: its leaf-spring, De Dion, push-pipe,
// rigid Panhard and solid three-link axles hang each side's spring from the
// subchassis beam (Chrono::Vehicle ChLeafspringAxle, ChDeDionAxle,
// ChPushPipeAxle, ChRigidPanhardAxle, ChSolidThreeLinkAxle::Construct,
// release 9/10: "scbeam" for the spring only); shocks and links stay on the
// chassis, and without a subchassis the springs sit on the chassis.  Each
// corpus file is built on a fixed chassis with two beam bodies given as the
// port, and the springs' and shocks' end bodies are read back from the
// kernel's elements by name.  GenericWheeledSuspension's "Subchassis" body
// likewise.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "wishbone_test_util.h"

namespace motive {
namespace {

using test::LoadedConfig;

constexpr const char* kFiles[] = {"uaz/suspension/UAZBUS_RearLeafspringAxle.json",
                                  "duro/suspension/duro_dedion_axle.json",
                                  "uaz/suspension/UAZBUS_RearPushPipeAxle.json", "gclass/suspension/G500_RearAxle.json",
                                  "mtv/suspension/MTV_SolidThreeLinkAxleR.json"};

// The body the element's first node is (the chassis end).
int chassis_end(const System& system, const std::string& element) {
  const auto f = system.find_force_element(element);
  EXPECT_TRUE(f) << element;
  if (!f) return -1;
  return system.force_element(*f).nodes()[0].index;
}

TEST(SubchassisPort, SpringsHangFromTheBeamOfTheirSideShocksStayOnTheChassis) {
  if (!std::filesystem::is_directory(test::corpus_dir())) GTEST_SKIP() << "no Chrono corpus";
  for (const char* file : kFiles) {
    SCOPED_TRACE(file);
    for (bool with_beams : {true, false}) {
      const LoadedConfig config(test::corpus_dir(), file);
      Diagnostics d;
      SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
      ASSERT_TRUE(s) << d.to_string();
      System system;
      BodySpec c;
      c.name = "chassis";
      c.mass = 1000;
      c.inertia_B = Mat3::Identity() * 100;
      c.fixed = true;
      BuildContext ctx{system};
      ctx.attach_to = ctx.chassis = system.add_body(c);
      BodyId beam[2];
      for (int side = 0; side < 2; ++side) {
        BodySpec b;
        b.name = side == 0 ? "beam_L" : "beam_R";
        b.mass = 50;
        b.position_W = Vec3(0, side == 0 ? 0.5 : -0.5, 0.3);
        beam[side] = system.add_body(b);
      }
      if (with_beams) ctx.subchassis_beams = {beam[0], beam[1]};
      const Status st = s->initialize(ctx);
      ASSERT_TRUE(st.ok) << st.message;
      for (int side = 0; side < 2; ++side) {
        const std::string sfx = side == 0 ? "_L" : "_R";
        const int expected = with_beams ? beam[side].index : ctx.chassis.index;
        EXPECT_EQ(chassis_end(system, s->name() + "_spring" + sfx), expected) << sfx << " beams " << with_beams;
        EXPECT_EQ(chassis_end(system, s->name() + "_shock" + sfx), ctx.chassis.index) << sfx;
      }
    }
  }
}

// GenericWheeledSuspension: an element whose body is "Subchassis" sits on
// its side's beam (Chrono's ChGenericWheeledSuspension::Construct), or on the
// chassis without one.  Chrono's HMMWV replica with its spring moved there.
TEST(SubchassisPort, AGenericSuspensionsSubchassisBodyIsItsSidesBeam) {
  const char* file = "hmmwv/suspension/HMMWV_DoubleWishboneFront_replica.json";
  if (!std::filesystem::exists(test::corpus_dir() / file)) GTEST_SKIP() << "no Chrono corpus";
  std::ifstream in(test::corpus_dir() / file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string key = "\"Name\": \"Spring\",\n      \"Mirrored\": true,\n      \"Body1\": \"Chassis\"";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "\"Name\": \"Spring\",\n      \"Mirrored\": true,\n      \"Body1\": \"Subchassis\"");
  test::TempFolder dir;
  dir.write("generic.json", text);
  for (bool with_beams : {true, false}) {
    const LoadedConfig config(dir.path(), "generic.json");
    Diagnostics d;
    SubsystemPtr s = test::registry().instantiate(config.node(), {}, config.data(), d);
    ASSERT_TRUE(s) << d.to_string();
    System system;
    BodySpec c;
    c.name = "chassis";
    c.mass = 1000;
    c.inertia_B = Mat3::Identity() * 100;
    c.fixed = true;
    BuildContext ctx{system};
    ctx.attach_to = ctx.chassis = system.add_body(c);
    BodyId beam[2];
    for (int side = 0; side < 2; ++side) {
      BodySpec b;
      b.name = side == 0 ? "beam_L" : "beam_R";
      b.mass = 50;
      beam[side] = system.add_body(b);
    }
    if (with_beams) ctx.subchassis_beams = {beam[0], beam[1]};
    const Status st = s->initialize(ctx);
    ASSERT_TRUE(st.ok) << st.message;
    for (int side = 0; side < 2; ++side) {
      const std::string sfx = side == 0 ? "_L" : "_R";
      EXPECT_EQ(chassis_end(system, s->name() + "_Spring" + sfx), with_beams ? beam[side].index : ctx.chassis.index);
      EXPECT_EQ(chassis_end(system, s->name() + "_Shock" + sfx), ctx.chassis.index);
    }
  }
}

}  // namespace
}  // namespace motive
