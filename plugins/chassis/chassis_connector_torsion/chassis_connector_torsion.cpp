// ChassisConnector ChassisConnectorTorsion: the frame's torsional
// compliance between a truck's front and rear units (the MTV), a revolute
// joint about the rear unit's longitudinal x axis at its front connector and
// a linear rotational spring-damper about the same axis, stiffness
// "Torsional Stiffness" and damping a hundredth of it (Chrono::Vehicle
// ChChassisConnectorTorsion, release 9: C = K / 100 "so that damping is not
// zero", in N m s/rad for K in N m/rad).
//
// Frames: R the connector frame (origin at the rear unit's front connector,
// axes of the rear unit), placed by the vehicle; the joint axis is x_R.
#include "motive/plugin_api/plugin_api.h"

#include <numbers>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Torsional Stiffness", "N m/rad", "about the rear unit's x axis").greater_than(0),
};

class ChassisConnectorTorsion final : public ChassisConnectorSubsystem {
 public:
  static constexpr const char* kTemplate = "ChassisConnectorTorsion";
  static constexpr const char* kMeaning = "torsion joint: revolute about x with a rotational spring-damper";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double stiffness = 0;  // N m/rad
    double damping = 0;    // N m s/rad
  };

  ChassisConnectorTorsion(const ConfigValue& config, const CreateContext&)
      : ChassisConnectorSubsystem(read_string(config, "Name", "torsion connector")) {
    params_.stiffness = read_number(config, "Torsional Stiffness");
    params_.damping = params_.stiffness / 100;
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.chassis.index < 0 || ctx.attach_to.index < 0)
        throw std::runtime_error("the vehicle gave no front (chassis) or rear (attach_to) unit");
      if (ctx.chassis.index == ctx.attach_to.index)
        throw std::runtime_error("the front (chassis) and rear (attach_to) units are the same body");
      const Eigen::Isometry3d X_WR = ctx.X_WR();
      // z of the joint frame along x_R: R's axes turned +90 deg about y_R
      Frame f;
      f.origin_W = X_WR.translation();
      f.R_WF = X_WR.linear() * Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()).toRotationMatrix();
      ctx.system.add_revolute(name_ + "_revolute", ctx.chassis, ctx.attach_to, f);
      RotationalSpringDamperSpec s;
      s.name = name_ + "_torsion";
      s.body_A = ctx.chassis;
      s.body_C = ctx.attach_to;
      s.frame = f;
      s.stiffness = params_.stiffness;
      s.damping = params_.damping;
      ctx.system.add_rotational_spring_damper(s);
      built_ = true;
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {0, 0, built_ ? 1 : 0, built_ ? 1 : 0}; }

 private:
  Params params_;
  bool built_ = false;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_chassis_connector_torsion", "0.1.0", motive::plugins::ChassisConnectorTorsion)
