// TrackSuspension TranslationalDamperSuspension: Chrono::Vehicle's road-wheel
// suspension of a tracked vehicle (Chrono ChTranslationalDamperSuspension
// and TranslationalDamperSuspension, release 9/10), read from Chrono's files
// as they are.  In the suspension's frame R (the track assembly's station
// "Location", the chassis axes; Chrono puts the road wheel's centre at its
// origin):
//   - the arm, a body of "Suspension Arm" "Mass" and "Inertia" at its "COM",
//     axes x along "Location Chassis" -> "Location Wheel", y as y_R's
//     component normal to x, z = x cross y (Chrono's arm frame), on a
//     revolute about y_R to the chassis at "Location Chassis";
//   - the torsional spring about that axis on the arm:
//       T = Preload - k (angle - "Free Angle") - c d(angle)/dt,
//     angle the arm's turn about +y_R from assembly, k "Spring Constant" (or
//     "Curve Data" [[angle rad, N m]] as the spring's torque), c the
//     torsional "Damping Coefficient" (Chrono's separate rotational damper;
//     the two add up on one axis, so one kernel element carries both);
//   - with the track assembly's "Has Shock" (set_has_shock, default on),
//     the damper between "Damper" "Location Chassis" and "Location Arm":
//     F = -c dl/dt along its line ("Damping Coefficient", or "Curve Data"
//     [[m/s, N]]), positive pushing the ends apart (ChLinkTSDA's sign);
//   - the road wheel, a TrackWheel created from "Road Wheel Input File",
//     turning on the arm at R's origin.
// Chrono's file has no bump stop for this template; neither does Motive.
#include "motive/plugin_api/plugin_api.h"

#include <cmath>
#include <memory>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr const char* kContext = " [TrackSuspension TranslationalDamperSuspension]";

constexpr motive_param kArm[] = {
    number("Mass", "kg", "arm mass").greater_than(0),
    vector3("COM", "m", "arm centre of mass, suspension frame"),
    vector3("Inertia", "kg m^2", "principal moments about the centre, arm axes (x: pivot to wheel)").greater_than(0),
    vector3("Location Chassis", "m", "pivot on the chassis (axis along y), suspension frame"),
    vector3("Location Wheel", "m", "where the arm carries the wheel, suspension frame (sets the arm's x axis)"),
    number("Radius", "m", "for display only").optional(),
};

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
    object("Suspension Arm", kArm, "the trailing arm carrying the road wheel"),
    object("Torsional Spring", kSpring, "torsion spring (and rotational damper) on the arm's pivot"),
    object("Damper", kDamper, "translational damper chassis-arm, built when the track assembly's station has a shock"),
    file("Road Wheel Input File", "the road wheel (a TrackWheel file)"),
};

struct Params {
  double arm_mass = 1;                 // kg
  Vec3 arm_com_R = Vec3::Zero();       // m
  Vec3 arm_inertia = Vec3::Ones();     // kg m^2, arm axes
  Vec3 pivot_R = Vec3::Zero();         // m, "Location Chassis"
  Vec3 arm_wheel_R = Vec3::Zero();     // m, "Location Wheel"
  double free_angle = 0;               // rad
  double spring_k = 0;                 // N m/rad
  std::vector<std::pair<double, double>> spring_curve;  // rad -> N m
  double spring_c = 0;                 // N m s/rad
  double preload = 0;                  // N m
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

std::vector<std::pair<double, double>> curve(const ConfigValue& node, const std::string& key) {
  auto t = read_table(node, key);
  bool ok = t.size() >= 2;
  for (std::size_t i = 1; ok && i < t.size(); ++i) ok = t[i].first > t[i - 1].first;
  for (const auto& [x, y] : t) ok = ok && std::isfinite(x) && std::isfinite(y);
  if (!ok)
    throw ConfigError(require(node, key).where,
                      "expected at least two finite [x, y] points with increasing x, got " +
                          require(node, key).to_json() + kContext);
  return t;
}

Params read_params(const ConfigValue& config) {
  Params p;
  const ConfigValue& arm = require(config, "Suspension Arm");
  p.arm_mass = read_number(arm, "Mass");
  p.arm_com_R = read_vec3(arm, "COM");
  p.arm_inertia = read_vec3(arm, "Inertia");
  p.pivot_R = read_vec3(arm, "Location Chassis");
  p.arm_wheel_R = read_vec3(arm, "Location Wheel");
  const Vec3 u = p.arm_wheel_R - p.pivot_R;
  if (!(u.norm() > 1e-9))
    throw ConfigError(require(arm, "Location Wheel").where,
                      "coincides with /Suspension Arm/Location Chassis " + fmt(p.pivot_R) +
                          " m; the arm needs a length, got " + fmt(p.arm_wheel_R) + kContext);
  if (!(u.cross(Vec3::UnitY()).norm() > 1e-9 * u.norm()))
    throw ConfigError(require(arm, "Location Wheel").where,
                      "lies on the pivot axis (y) through /Suspension Arm/Location Chassis; the arm must reach off "
                      "its axis, got " + fmt(p.arm_wheel_R) + kContext);

  const ConfigValue& spring = require(config, "Torsional Spring");
  p.free_angle = read_number(spring, "Free Angle");
  if (spring.find("Spring Constant")) {
    p.spring_k = read_number(spring, "Spring Constant");
  } else if (spring.find("Curve Data")) {
    p.spring_curve = curve(spring, "Curve Data");
  } else {
    throw ConfigError(spring.where, "expected \"Spring Constant\" or \"Curve Data\", got neither" + std::string(kContext));
  }
  p.spring_c = read_number(spring, "Damping Coefficient", 0);
  p.preload = read_number(spring, "Preload", 0);

  const ConfigValue& damper = require(config, "Damper");
  p.damper_chassis_R = read_vec3(damper, "Location Chassis");
  p.damper_arm_R = read_vec3(damper, "Location Arm");
  if (!((p.damper_arm_R - p.damper_chassis_R).norm() > 1e-9))
    throw ConfigError(require(damper, "Location Arm").where,
                      "coincides with /Damper/Location Chassis " + fmt(p.damper_chassis_R) +
                          " m; a damper of zero length has no line of action, got " + fmt(p.damper_arm_R) + kContext);
  if (damper.find("Damping Coefficient")) {
    p.damper_c = read_number(damper, "Damping Coefficient");
  } else if (damper.find("Curve Data")) {
    p.damper_curve = curve(damper, "Curve Data");
  } else {
    throw ConfigError(damper.where,
                      "expected \"Damping Coefficient\" or \"Curve Data\", got neither" + std::string(kContext));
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
        p_(read_params(config)) {
    // the road wheel comes through the config tree; built alone (`motive
    // validate` of this one file) the suspension has none, and the wheel's
    // file is checked as its own node
    if (context.factory) {
      std::shared_ptr<Subsystem> w = context.factory->create(config, "Road Wheel Input File");
      if (!w) throw std::runtime_error("");  // the factory reported why
      if (std::string(w->category()) != TrackWheelSubsystem::kCategory)
        throw ConfigError(require(config, "Road Wheel Input File").where,
                          "expected a TrackWheel file, got a " + std::string(w->category()) + kContext);
      wheel_ = std::static_pointer_cast<TrackWheelSubsystem>(w);
    }
  }

  void set_has_shock(bool has_shock) noexcept override { has_shock_ = has_shock; }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] { build(ctx); });
  }
  Status synchronize(double t, const DriverInputs& in) noexcept override {
    return wheel_ ? wheel_->synchronize(t, in) : Status{};
  }
  Status advance(double h) noexcept override { return wheel_ ? wheel_->advance(h) : Status{}; }
  BuildSummary built() const noexcept override { return summary_; }
  BodyId carrier() const noexcept override { return arm_; }
  const TrackWheelSubsystem* road_wheel() const noexcept override { return wheel_.get(); }
  Report report() const noexcept override;

 private:
  void build(const BuildContext& ctx);

  Params p_;
  std::shared_ptr<TrackWheelSubsystem> wheel_;
  bool has_shock_ = true;
  System* system_ = nullptr;  // outlives the subsystem (plugin_api.h)
  BodyId chassis_{-1}, arm_{-1};
  ForceId spring_{-1}, shock_{-1};
  Vec3 axis_A_ = Vec3::UnitY();   // pivot axis (+y_R) in the chassis body's frame
  Mat3 U_A_, U_C_;                // spring frame in the chassis and arm frames, at assembly
  double wheel_up_sign_ = 1;      // +1 when turning about +y lifts the wheel
  Vec3 shock_A_B_ = Vec3::Zero(), shock_C_B_ = Vec3::Zero();  // damper ends, body frames
  BuildSummary summary_;
};

void TranslationalDamperSuspension::build(const BuildContext& ctx) {
  System& sys = ctx.system;
  summary_ = {};
  if (ctx.attach_to.index < 0 || ctx.attach_to.index >= sys.num_bodies())
    throw std::runtime_error("[TrackSuspension TranslationalDamperSuspension] '" + name_ +
                             "' needs the chassis to attach to (BuildContext::attach_to)");
  const Eigen::Isometry3d X_WR = ctx.X_WR();
  const Mat3 R_WR = X_WR.rotation();
  const Vec3 y_W = R_WR.col(1);
  const Vec3 pivot_W = X_WR * p_.pivot_R, arm_wheel_W = X_WR * p_.arm_wheel_R;

  // the arm's axes (ChTranslationalDamperSuspension::Construct)
  const Vec3 u = (arm_wheel_W - pivot_W).normalized();
  const Vec3 w = u.cross(y_W).normalized();
  const Vec3 v = w.cross(u);
  Mat3 R_WA;
  R_WA << u, v, w;
  BodySpec arm;
  arm.name = name_ + "_arm";
  arm.mass = p_.arm_mass;
  arm.inertia_B = p_.arm_inertia.asDiagonal();
  arm.position_W = X_WR * p_.arm_com_R;
  arm.orientation_WB = Quat(R_WA);
  chassis_ = ctx.attach_to;
  arm_ = sys.add_body(arm);
  ++summary_.bodies;

  const Frame pivot = frame_from_z_axis(pivot_W, y_W);
  sys.add_revolute(name_ + "_pivot", chassis_, arm_, pivot);
  ++summary_.joints;

  RotationalSpringDamperSpec spring;
  spring.name = name_ + "_spring";
  spring.body_A = chassis_;
  spring.body_C = arm_;
  spring.frame = pivot;
  spring.stiffness = p_.spring_k;
  if (!p_.spring_curve.empty()) spring.stiffness_curve = Table1D(p_.spring_curve, spring.name + " curve");
  spring.damping = p_.spring_c;
  spring.free_angle = p_.free_angle;
  spring.preload = p_.preload;  // the kernel's preload acts on C about +z, as Chrono's on the arm
  spring_ = sys.add_rotational_spring_damper(spring);
  ++summary_.forces;

  const BodyKinematics& A = sys.body(chassis_);
  const BodyKinematics& C = sys.body(arm_);
  U_A_ = A.R_WB.transpose() * pivot.R_WF;
  U_C_ = C.R_WB.transpose() * pivot.R_WF;
  axis_A_ = A.R_WB.transpose() * y_W;
  // a turn about +y moves the wheel centre (R's origin) by y x r: up when
  // (y x r).z_R > 0
  const Vec3 r_R = -p_.pivot_R;
  wheel_up_sign_ = Vec3::UnitY().cross(r_R).z() < 0 ? -1.0 : 1.0;

  if (has_shock_) {
    SpringDamperSpec shock;
    shock.name = name_ + "_shock";
    shock.body_A = chassis_;
    shock.body_C = arm_;
    shock.point_A_W = X_WR * p_.damper_chassis_R;
    shock.point_C_W = X_WR * p_.damper_arm_R;
    shock.damping = p_.damper_c;
    if (!p_.damper_curve.empty()) shock.damping_curve = Table1D(p_.damper_curve, shock.name + " curve");
    shock_ = sys.add_spring_damper(shock);
    ++summary_.forces;
    shock_A_B_ = A.R_WB.transpose() * (shock.point_A_W - A.p_W);
    shock_C_B_ = C.R_WB.transpose() * (shock.point_C_W - C.p_W);
  }
  system_ = &sys;

  if (wheel_) {
    BuildContext wc = ctx;
    wc.attach_to = arm_;
    const Status s = wheel_->initialize(wc);
    if (!s.ok) throw std::runtime_error(s.message);
    const BuildSummary b = wheel_->built();
    summary_.bodies += b.bodies, summary_.shafts += b.shafts, summary_.joints += b.joints, summary_.forces += b.forces;
  }
}

TrackSuspensionSubsystem::Report TranslationalDamperSuspension::report() const noexcept {
  Report r;
  if (!system_) return r;
  try {
    const BodyKinematics& A = system_->body(chassis_);
    const BodyKinematics& C = system_->body(arm_);
    const Vec3 ax = A.R_WB * U_A_.col(0), ay = A.R_WB * U_A_.col(1), cx = C.R_WB * U_C_.col(0);
    r.arm_angle = wheel_up_sign_ * std::atan2(cx.dot(ay), cx.dot(ax));
    // the kernel's torque on the arm about the pivot axis
    const Eigen::VectorXd q = system_->force_on_node(spring_, 1);
    r.spring_torque = Vec3(q.segment<3>(3)).dot(C.R_WB.transpose() * (A.R_WB * axis_A_));
    if (shock_.index >= 0) {
      const Eigen::VectorXd f = system_->force_on_node(shock_, 1);
      const Vec3 line = (C.point_W(shock_C_B_) - A.point_W(shock_A_B_)).normalized();
      r.damper_force = Vec3(f.segment<3>(0)).dot(line);
    }
  } catch (...) {
  }
  return r;
}

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_translational_damper_suspension", "0.1.0",
                       motive::plugins::TranslationalDamperSuspension)
