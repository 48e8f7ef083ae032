// TrackSuspension RotationalDamperSuspension: Chrono::Vehicle's road-wheel
// suspension of a tracked vehicle with a rotational damper (Chrono
// ChRotationalDamperSuspension and RotationalDamperSuspension, release
// 9/10), read from Chrono's files as they are.  The arm, its pivot, the
// torsion spring (T = Preload - k (angle - Free Angle), or "Curve Data") and
// the road wheel are common/road_wheel_arm.h's; with the track assembly's
// "Has Shock" (set_has_shock, default on) a rotational damper on the same
// axis, T = -c d(angle)/dt ("Damper" "Damping Coefficient", or "Curve Data"
// [[rad/s, N m]] as the torque).  report().damper_force is that damper's
// torque on the arm about +y, N m (Chrono's ReportSuspensionForce gives the
// shock's torque for this template).  No corpus file uses this template.
#include "../common/road_wheel_arm.h"

#include <memory>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [TrackSuspension RotationalDamperSuspension]";

constexpr motive_param kSpring[] = {
    number("Free Angle", "rad", "arm angle from assembly (about +y) at which the spring torque is the preload"),
    number("Spring Constant", "N m/rad", "torsional stiffness (or Curve Data)").at_least(0).optional(),
    table("Curve Data", "rad -> N m", "spring torque vs angle from the free angle, instead of Spring Constant")
        .optional(),
    number("Preload", "N m", "torque on the arm about +y at the free angle").optional("0"),
};

constexpr motive_param kDamper[] = {
    number("Damping Coefficient", "N m s/rad", "linear rotational damping (or Curve Data)").at_least(0).optional(),
    table("Curve Data", "rad/s -> N m", "damper torque vs the arm's rate, instead of Damping Coefficient").optional(),
};

constexpr motive_param kParams[] = {
    object("Suspension Arm", tracks::kRoadWheelArmParams, "the trailing arm carrying the road wheel"),
    object("Torsional Spring", kSpring, "torsion spring on the arm's pivot"),
    object("Damper", kDamper, "rotational damper on the arm's pivot, built when the track assembly's station has a shock"),
    file("Road Wheel Input File", "the road wheel (a TrackWheel file)"),
};

struct Params {
  tracks::RoadWheelArmParams arm;
  double damper_c = 0;                                  // N m s/rad
  std::vector<std::pair<double, double>> damper_curve;  // rad/s -> N m
};

Params read_params(const ConfigValue& config) {
  Params p;
  p.arm = tracks::read_road_wheel_arm(config, false, "");
  const ConfigValue& damper = require(config, "Damper");
  if (damper.find("Damping Coefficient")) {
    p.damper_c = read_number(damper, "Damping Coefficient");
  } else if (damper.find("Curve Data")) {
    p.damper_curve = tracks::read_curve(damper, "Curve Data", "");
  } else {
    throw ConfigError(damper.where,
                      "expected \"Damping Coefficient\" or \"Curve Data\", got neither");
  }
  return p;
}

class RotationalDamperSuspension final : public TrackSuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "RotationalDamperSuspension";
  static constexpr const char* kMeaning = "road-wheel arm on the chassis with a torsion spring and a rotational damper";
  static std::span<const motive_param> parameters() { return kParams; }

  RotationalDamperSuspension(const ConfigValue& config, const CreateContext& context)
      : TrackSuspensionSubsystem(read_string(config, "Name", "rotational_damper_suspension")),
        p_(read_params(config)),
        wheel_(tracks::create_owned_wheel(config, "Road Wheel Input File", context, "")) {}

  void set_has_shock(bool has_shock) noexcept override { has_shock_ = has_shock; }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] { build(ctx); });
  }
  Status synchronize(double t, const DriverInputs& in) noexcept override {
    return wheel_ ? wheel_->synchronize(t, in) : Status{};
  }
  Status advance(double h) noexcept override { return wheel_ ? wheel_->advance(h) : Status{}; }
  BuildSummary built() const noexcept override { return summary_; }
  BodyId carrier() const noexcept override { return arm_.arm; }
  const TrackWheelSubsystem* road_wheel() const noexcept override { return wheel_.get(); }
  Report report() const noexcept override {
    Report r;
    if (!system_) return r;
    try {
      r.arm_angle = arm_.wheel_up_sign * arm_.angle(*system_);
      r.spring_torque = arm_.torque_on_arm(*system_, arm_.spring);
      if (shock_.index >= 0) r.damper_force = arm_.torque_on_arm(*system_, shock_);
    } catch (...) {
    }
    return r;
  }

 private:
  void build(const BuildContext& ctx) {
    System& sys = ctx.system;
    summary_ = {};
    arm_ = tracks::build_road_wheel_arm(ctx, name_, p_.arm, kContext, summary_);
    if (has_shock_) {
      RotationalSpringDamperSpec shock;
      shock.name = name_ + "_shock";
      shock.body_A = arm_.chassis;
      shock.body_C = arm_.arm;
      shock.frame = arm_.pivot;
      shock.damping = p_.damper_c;
      if (!p_.damper_curve.empty()) shock.damping_curve = Table1D(p_.damper_curve, shock.name + " curve");
      shock_ = sys.add_rotational_spring_damper(shock);
      ++summary_.forces;
    }
    system_ = &sys;
    if (wheel_) tracks::build_owned_wheel(*wheel_, ctx, arm_.arm, summary_);
  }

  Params p_;
  std::shared_ptr<TrackWheelSubsystem> wheel_;
  bool has_shock_ = true;
  System* system_ = nullptr;  // outlives the subsystem (plugin_api.h)
  tracks::RoadWheelArm arm_;
  ForceId shock_{-1};
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_rotational_damper_suspension", "0.1.0", motive::plugins::RotationalDamperSuspension)
