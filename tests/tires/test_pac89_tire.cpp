// The Pac89Tire plugin through the registry, on a wheel in a System, built
// from Motive's HMMWV config (configs/vehicles/hmmwv/HMMWV_Pac89Tire.yaml):
// it carries the static load at the deflection of the file's vertical curve,
// a wheel spun on the spot is braked by its Fx, a wheel sliding sideways is
// held back by its Fy (the sign convention), and its slip states save and
// restore.
#include "tire_rig_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace motive {
namespace {

namespace fs = std::filesystem;

class Pac89TirePlugin : public tire_rig::TirePluginRig {
 protected:
  void SetUp() override {
    load_tire(fs::path(MOTIVE_SOURCE_DIR) / "configs", "vehicles/hmmwv/HMMWV_Pac89Tire.yaml");
  }
};

TEST_F(Pac89TirePlugin, CarriesTheStaticLoadAtItsDeflection) {
  EXPECT_STREQ(tire_->category(), "Tire");
  EXPECT_EQ(tire_->num_states(), 3);  // the two slips, the vehicle step
  EXPECT_DOUBLE_EQ(tire().unloaded_radius(), 0.464);
  build_sled_rig(0.464, 400, 0);
  run(2.0, 2e-3);
  // the "Vertical Curve Data" between 0.01 m (2830 N) and 0.02 m (6212 N)
  // carries carrier and wheel (the sled's weight goes into its joint)
  const double W = (400 + 37.6) * 9.81;
  ASSERT_GT(W, 2830);
  ASSERT_LT(W, 6212);
  const double dz = 0.01 + 0.01 * (W - 2830) / (6212 - 2830);
  EXPECT_NEAR(system_.body(wheel_).p_W.z(), 0.464 - dz, 0.01 * dz);
  EXPECT_NEAR(system_.body(wheel_).v_W.z(), 0, 1e-3);
}

TEST_F(Pac89TirePlugin, SpinOnTheSpotIsBrakedByTheTire) { expect_spin_on_the_spot_braked(0.445); }

TEST_F(Pac89TirePlugin, SidewaysSlideIsHeldBackByFy) { expect_sideways_slide_held_back(0.448); }

}  // namespace
}  // namespace motive
