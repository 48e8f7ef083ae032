// TrackSuspension TranslationalDamperSuspension: Chrono::Vehicle's road-wheel
// suspension of a tracked vehicle with a translational damper (Chrono
// ChTranslationalDamperSuspension and TranslationalDamperSuspension, release
// 9/10), read from Chrono's files as they are.  The arm, its pivot, the
// torsion spring and the road wheel are common/road_wheel_arm.h's; here the
// spring also carries the torsional "Damping Coefficient" (Chrono's
// separate rotational damper: the two act on one axis, so one kernel
// element carries both, T = Preload - k (angle - Free Angle) - c rate), and,
// with the track assembly's "Has Shock" (set_has_shock, default on), the
// damper between "Damper" "Location Chassis" and "Location Arm":
// F = -c dl/dt along its line ("Damping Coefficient", or "Curve Data"
// [[m/s, N]] as the force), positive pushing the ends apart (ChLinkTSDA's
// sign).  Chrono's file has no bump stop for this template; neither does
// Motive.
#include "../common/road_wheel_arm.h"

#include <cmath>
#include <cstdio>
#include <memory>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [TrackSuspension TranslationalDamperSuspension]";

constexpr motive_param kSpring[] = {
    number("Free Angle", "rad", "arm angle from assembly (about +y) at which the spring torque is the preload"),
    number("Spring Constant", "N m/rad", "torsional stiffness (or Curve Data)").at_least(0).optional(),
    table("Curve Data", "rad -> N m", "spring torque vs angle from the free angle, instead of Spring Constant")
        .optional(),
    number("Damping Coefficient", "N m s/rad", "torsional damping on the arm's pivot").at_least(0).optional("0"),
    number("Preload", "N m", "torque on the arm about +y at the free angle").optional("0"),
};

constexpr motive_param kDamper[] = {
    vector3("Location Chassis", "m", "end on the chassis, suspension frame"),
    vector3("Location Arm", "m", "end on the arm, suspension frame"),
    number("Damping Coefficient", "N s/m", "linear damping (or Curve Data)").at_least(0).optional(),
    table("Curve Data", "m/s -> N", "damper force vs extension speed, instead of Damping Coefficient").optional(),
};

constexpr motive_param kParams[] = {
    object("Suspension Arm", tracks::kRoadWheelArmParams, "the trailing arm carrying the road wheel"),
    object("Torsional Spring", kSpring, "torsion spring (and rotational damper) on the arm's pivot"),
    object("Damper", kDamper, "translational damper chassis-arm, built when the track assembly's station has a shock"),
    file("Road Wheel Input File", "the road wheel (a TrackWheel file)"),
};

struct Params {
  tracks::RoadWheelArmParams arm;
  Vec3 damper_chassis_R = Vec3::Zero();  // m
  Vec3 damper_arm_R = Vec3::Zero();      // m
  double damper_c = 0;                   // N s/m
  std::vector<std::pair<double, double>> damper_curve;  // m/s -> N
};

std::string fmt(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return b;
}

Params read_params(const ConfigValue& config) {
  Params p;
  p.arm = tracks::read_road_wheel_arm(config, true, "");
  const ConfigValue& damper = require(config, "Damper");
  p.damper_chassis_R = read_vec3(damper, "Location Chassis");
  p.damper_arm_R = read_vec3(damper, "Location Arm");
  if (!((p.damper_arm_R - p.damper_chassis_R).norm() > 1e-9))
    throw ConfigError(require(damper, "Location Arm").where,
                      "coincides with /Damper/Location Chassis " + fmt(p.damper_chassis_R) +
                          " m; a damper of zero length has no line of action, got " + fmt(p.damper_arm_R));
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

class TranslationalDamperSuspension final : public TrackSuspensionSubsystem {
 public:
  static constexpr const char* kTemplate = "TranslationalDamperSuspension";
  static constexpr const char* kMeaning =
      "road-wheel arm on the chassis with a torsion spring, rotational and translational dampers";
  static std::span<const motive_param> parameters() { return kParams; }

  TranslationalDamperSuspension(const ConfigValue& config, const CreateContext& context)
      : TrackSuspensionSubsystem(read_string(config, "Name", "translational_damper_suspension")),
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
      if (shock_.index >= 0) {
        const BodyKinematics& A = system_->body(arm_.chassis);
        const BodyKinematics& C = system_->body(arm_.arm);
        const Vec3 line = (C.point_W(shock_C_B_) - A.point_W(shock_A_B_)).normalized();
        r.damper_force = Vec3(system_->force_on_node(shock_, 1).segment<3>(0)).dot(line);
      }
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
      const Eigen::Isometry3d X_WR = ctx.X_WR();
      SpringDamperSpec shock;
      shock.name = name_ + "_shock";
      shock.body_A = arm_.chassis;
      shock.body_C = arm_.arm;
      shock.point_A_W = X_WR * p_.damper_chassis_R;
      shock.point_C_W = X_WR * p_.damper_arm_R;
      // Chrono's force pushes apart when positive, the kernel's pulls
      // together: the same c (or curve) gives the same force
      shock.damping = p_.damper_c;
      if (!p_.damper_curve.empty()) shock.damping_curve = Table1D(p_.damper_curve, shock.name + " curve");
      shock_ = sys.add_spring_damper(shock);
      ++summary_.forces;
      const BodyKinematics& A = sys.body(arm_.chassis);
      const BodyKinematics& C = sys.body(arm_.arm);
      shock_A_B_ = A.R_WB.transpose() * (shock.point_A_W - A.p_W);
      shock_C_B_ = C.R_WB.transpose() * (shock.point_C_W - C.p_W);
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
  Vec3 shock_A_B_ = Vec3::Zero(), shock_C_B_ = Vec3::Zero();  // damper ends, body frames
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_translational_damper_suspension", "0.1.0",
                       motive::plugins::TranslationalDamperSuspension)
