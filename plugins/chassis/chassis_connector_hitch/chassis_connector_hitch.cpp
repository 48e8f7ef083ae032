// ChassisConnector ChassisConnectorHitch: a trailer hitch, a spherical joint
// between the front unit and the rear unit at the rear unit's front
// connector.  Chrono::Vehicle ChChassisConnectorHitch (release 9); the file
// has no parameters.
#include "motive/plugin_api/plugin_api.h"

#include <stdexcept>

namespace motive::plugins {

namespace {

class ChassisConnectorHitch final : public ChassisConnectorSubsystem {
 public:
  static constexpr const char* kTemplate = "ChassisConnectorHitch";
  static constexpr const char* kMeaning = "trailer hitch: a spherical joint at the rear unit's front connector";
  static std::span<const motive_param> parameters() { return {}; }

  ChassisConnectorHitch(const ConfigValue& config, const CreateContext&)
      : ChassisConnectorSubsystem(read_string(config, "Name", "hitch")) {}

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.chassis.index < 0 || ctx.attach_to.index < 0)
        throw std::runtime_error("the vehicle gave no front (chassis) or rear (attach_to) unit");
      if (ctx.chassis.index == ctx.attach_to.index)
        throw std::runtime_error("the front (chassis) and rear (attach_to) units are the same body");
      Frame f;
      f.origin_W = ctx.X_WR().translation();
      ctx.system.add_spherical(name_ + "_spherical", ctx.chassis, ctx.attach_to, f);
      built_ = true;
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return {0, 0, built_ ? 1 : 0, 0}; }

 private:
  bool built_ = false;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_chassis_connector_hitch", "0.1.0", motive::plugins::ChassisConnectorHitch)
