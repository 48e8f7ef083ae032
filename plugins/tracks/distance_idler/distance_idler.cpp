// Idler DistanceIdler: Chrono::Vehicle's idler on a pivoting carrier set by
// a distance actuator (Chrono ChDistanceIdler and DistanceIdler, release
// 9/10), read from Chrono's files as they are.  In the idler's frame R (the
// track assembly's idler "Location", the chassis axes):
//   - the carrier, a body of "Carrier" "Mass" and "Inertia" at its "COM", on
//     a revolute about y_R to the chassis at "Location Chassis";
//   - the tensioner, a distance actuator between "Tensioner" "Location Arm"
//     on the track's last road-wheel arm and "Location Carrier" on the
//     carrier: their distance goes linearly from its value at assembly to
//     "Extension distance" over "Extension time" and then stays there
//     (Chrono's DistanceIdlerFunction);
//   - the idler wheel, a TrackWheel created from "Idler Wheel Input File",
//     turning on the carrier at R's origin.
// The arm is BuildContext::reaction_body (the track assembly gives its last
// suspension's carrier(), as Chrono's ChDistanceIdler takes
// GetTrackSuspensions().back()); without one the actuator pushes against
// the chassis.  tension() is the actuator's force, positive pushing its
// ends apart.
#include "../common/idler_common.h"

#include <array>
#include <cmath>

namespace motive::plugins {

namespace {

using namespace motive::param;


constexpr motive_param kTensioner[] = {
    vector3("Location Carrier", "m", "actuator end on the carrier, idler frame"),
    vector3("Location Arm", "m", "actuator end on the last road-wheel arm, idler frame"),
    number("Extension time", "s", "time over which the actuator reaches its distance").greater_than(0),
    number("Extension distance", "m", "the actuator's final distance between its ends (> its length at assembly)")
        .greater_than(0),
};

constexpr motive_param kParams[] = {
    object("Carrier", tracks::kCarrierParams, "the carrier pivoting on the chassis"),
    object("Tensioner", kTensioner, "distance actuator from the last road-wheel arm to the carrier"),
    file("Idler Wheel Input File", "the idler wheel (a TrackWheel file)"),
};

struct Params {
  tracks::CarrierParams carrier;
  Vec3 motor_carrier_R = Vec3::Zero();  // m
  Vec3 motor_arm_R = Vec3::Zero();      // m
  double time = 1;                      // s
  double distance = 1;                  // m, final
};

Params read_params(const ConfigValue& config) {
  Params p;
  p.carrier = tracks::read_carrier(require(config, "Carrier"));
  const ConfigValue& t = require(config, "Tensioner");
  p.motor_carrier_R = read_vec3(t, "Location Carrier");
  p.motor_arm_R = read_vec3(t, "Location Arm");
  p.time = read_number(t, "Extension time");
  p.distance = read_number(t, "Extension distance");
  const double initial = (p.motor_carrier_R - p.motor_arm_R).norm();
  if (!(initial > 1e-9))
    throw ConfigError(require(t, "Location Carrier").where,
                      "coincides with /Tensioner/Location Arm " + tracks::format_vec3(p.motor_arm_R) +
                          " m; an actuator of zero length has no line of action, got " +
                          tracks::format_vec3(p.motor_carrier_R));
  // Chrono asserts an extending actuator (ChDistanceIdler::Construct)
  if (!(p.distance > initial))
    throw ConfigError(require(t, "Extension distance").where,
                      "expected more than the actuator's length at assembly, " + std::to_string(initial) +
                          " m (|Location Carrier - Location Arm|), got " + require(t, "Extension distance").describe());
  return p;
}

// |p_C - p_A| = d(t): d0 + (d1 - d0) t / T up to T, d1 after.
class DistanceActuator final : public Constraint {
 public:
  DistanceActuator(std::string name, BodyId a, const Vec3& a_B, BodyId c, const Vec3& c_B, double d0, double d1,
                   double T)
      : Constraint(std::move(name)), nodes_{NodeRef::body(a), NodeRef::body(c)}, a_B_(a_B), c_B_(c_B), d0_(d0),
        d1_(d1), T_(T) {}
  const char* kind() const override { return "distance actuator"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  int num_equations() const override { return 1; }
  Level level(int) const override { return Level::Position; }
  double distance(double t) const { return t < T_ ? d0_ + (d1_ - d0_) * (t / T_) : d1_; }
  double rate(double t) const { return t < T_ ? (d1_ - d0_) / T_ : 0.0; }
  void evaluate(const KinematicsView& kin, ConstraintOutput& out) const override {
    const BodyKinematics& A = kin.body(nodes_[0]);
    const BodyKinematics& C = kin.body(nodes_[1]);
    const Vec3 d = C.point_W(c_B_) - A.point_W(a_B_);
    const double l = d.norm();
    const Vec3 n = l > 0 ? Vec3(d / l) : Vec3::UnitX();
    out.value[0] = l - distance(kin.time);
    const Eigen::Matrix<double, 1, 6> ja = -n.transpose() * point_jacobian(A, a_B_);
    const Eigen::Matrix<double, 1, 6> jc = n.transpose() * point_jacobian(C, c_B_);
    for (int k = 0; k < 6; ++k) out.J(0, k) = ja(k), out.J(0, 6 + k) = jc(k);
    out.rhs[0] = rate(kin.time);
  }

 private:
  std::array<NodeRef, 2> nodes_;
  Vec3 a_B_, c_B_;
  double d0_, d1_, T_;
};

class DistanceIdler final : public IdlerSubsystem {
 public:
  static constexpr const char* kTemplate = "DistanceIdler";
  static constexpr const char* kMeaning = "idler wheel on a pivoting carrier set by a timed distance actuator";
  static std::span<const motive_param> parameters() { return kParams; }

  DistanceIdler(const ConfigValue& config, const CreateContext& context)
      : IdlerSubsystem(read_string(config, "Name", "distance_idler")),
        p_(read_params(config)),
        wheel_(tracks::create_owned_wheel(config, "Idler Wheel Input File", context, "")) {}

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] { build(ctx); });
  }
  Status synchronize(double t, const DriverInputs& in) noexcept override {
    return wheel_ ? wheel_->synchronize(t, in) : Status{};
  }
  Status advance(double h) noexcept override { return wheel_ ? wheel_->advance(h) : Status{}; }
  BuildSummary built() const noexcept override { return summary_; }
  BodyId wheel() const noexcept override { return wheel_ ? wheel_->wheel() : BodyId{-1}; }
  BodyId carrier() const noexcept override { return carrier_; }
  const TrackWheelSubsystem* idler_wheel() const noexcept override { return wheel_.get(); }
  // the actuator's reaction on the carrier along the line arm -> carrier
  double tension() const noexcept override {
    if (!system_) return 0;
    try {
      const Reaction r = system_->reaction(motor_);
      const BodyKinematics& A = system_->body(arm_);
      const BodyKinematics& C = system_->body(carrier_);
      const Vec3 line = (C.point_W(motor_C_B_) - A.point_W(motor_A_B_)).normalized();
      return r.force_W.dot(line);
    } catch (...) {
      return 0;
    }
  }

 private:
  void build(const BuildContext& ctx) {
    System& sys = ctx.system;
    summary_ = {};
    if (ctx.attach_to.index < 0 || ctx.attach_to.index >= sys.num_bodies())
      throw std::runtime_error("[Idler DistanceIdler] '" + name_ +
                               "' needs the chassis to attach to (BuildContext::attach_to)");
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    chassis_ = ctx.attach_to;
    arm_ = ctx.reaction_body.index >= 0 && ctx.reaction_body.index < sys.num_bodies() ? ctx.reaction_body : chassis_;
    carrier_ = tracks::add_carrier(sys, name_, X_WR, p_.carrier);
    ++summary_.bodies;
    sys.add_revolute(name_ + "_carrier_pin", chassis_, carrier_,
                     frame_from_z_axis(X_WR * p_.carrier.chassis_R, X_WR.rotation().col(1)));
    ++summary_.joints;
    const Vec3 a_W = X_WR * p_.motor_arm_R, c_W = X_WR * p_.motor_carrier_R;
    const BodyKinematics& A = sys.body(arm_);
    const BodyKinematics& C = sys.body(carrier_);
    motor_A_B_ = A.R_WB.transpose() * (a_W - A.p_W);
    motor_C_B_ = C.R_WB.transpose() * (c_W - C.p_W);
    motor_ = sys.add_constraint(std::make_unique<DistanceActuator>(name_ + "_tensioner", arm_, motor_A_B_, carrier_,
                                                                   motor_C_B_, (c_W - a_W).norm(), p_.distance,
                                                                   p_.time));
    ++summary_.joints;
    system_ = &sys;
    if (wheel_) tracks::build_owned_wheel(*wheel_, ctx, carrier_, summary_);
  }

  Params p_;
  std::shared_ptr<TrackWheelSubsystem> wheel_;
  System* system_ = nullptr;  // outlives the subsystem (plugin_api.h)
  BodyId chassis_{-1}, arm_{-1}, carrier_{-1};
  ConstraintId motor_{-1};
  Vec3 motor_A_B_ = Vec3::Zero(), motor_C_B_ = Vec3::Zero();
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_distance_idler", "0.1.0", motive::plugins::DistanceIdler)
