// Wheel Wheel: Chrono::Vehicle's wheel, a mass and inertia carried by the
// spindle, read from Chrono's files as they are ("Mass", "Inertia": principal
// moments in the spindle's axes, y the spin axis; "Visualization" is for
// display and ignored).  initialize() adds them to the spindle body
// (System::add_body_mass), as Chrono's ChWheel does: no body of its own, no
// lock joint (which had cost six coordinates and six constraint equations a
// wheel, a sixth of the HMMWV's iteration matrix).
#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Mass", "kg", "wheel (rim) mass").greater_than(0),
    vector3("Inertia", "kg m^2", "principal moments about the centre, spindle axes (y: spin axis)").greater_than(0),
    any("Visualization", "mesh, radius and width, for display only").optional(),
};

class Wheel final : public WheelSubsystem {
 public:
  static constexpr const char* kTemplate = "Wheel";
  static constexpr const char* kMeaning = "mass and inertia carried by the spindle";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double mass = 1;              // kg
    Vec3 inertia = Vec3::Ones();  // kg m^2, spindle axes
  };

  Wheel(const ConfigValue& config, const CreateContext&) : WheelSubsystem(read_string(config, "Name", "wheel")) {
    p_.mass = read_number(config, "Mass");
    p_.inertia = read_vec3(config, "Inertia");
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.attach_to.index <= kGround.index || ctx.attach_to.index >= ctx.system.num_bodies())
        throw std::runtime_error("[Wheel Wheel] '" + name_ +
                                 "' needs a spindle to attach to (BuildContext::attach_to)");
      ctx.system.add_body_mass(ctx.attach_to, p_.mass, p_.inertia.asDiagonal());
      summary_ = {};
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  double mass() const noexcept override { return p_.mass; }
  Vec3 inertia() const noexcept override { return p_.inertia; }

 private:
  Params p_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_wheel", "0.1.0", motive::plugins::Wheel)
