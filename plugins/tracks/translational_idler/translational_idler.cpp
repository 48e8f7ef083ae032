// Idler TranslationalIdler: Chrono::Vehicle's idler on a sliding carrier
// (Chrono ChTranslationalIdler and TranslationalIdler, release 9/10), read
// from Chrono's files as they are.  In the idler's frame R (the track
// assembly's idler "Location", the chassis axes):
//   - the carrier, a body of "Carrier" "Mass" and "Inertia" at its "COM", on
//     a prismatic joint to the chassis at "Location Chassis" along x_R turned
//     by "Pitch Angle" about y_R (positive tips the slide's front down);
//   - the tensioner between the chassis at "Tensioner" "Location Chassis"
//     and the carrier at "Location Carrier", Chrono's ChLinkTSDA law
//       F = Preload - k (l - "Free Length") - c dl/dt,
//     positive pushing the ends apart (k "Spring Coefficient", c "Damping
//     Coefficient", or "Spring Curve Data" [[m, N]] and "Damper Curve Data"
//     [[m/s, N]] as the spring's and the damper's force);
//   - the idler wheel, a TrackWheel created from "Idler Wheel Input File",
//     turning on the carrier at R's origin.
// tension() is F as of the last step.
#include "../common/idler_common.h"

#include <cmath>

namespace motive::plugins {

namespace {

using namespace motive::param;


constexpr motive_param kTensioner[] = {
    vector3("Location Carrier", "m", "end on the carrier, idler frame"),
    vector3("Location Chassis", "m", "end on the chassis, idler frame"),
    number("Preload", "N", "force pushing the ends apart at the free length"),
    number("Free Length", "m", "length at which the spring force is the preload").greater_than(0),
    number("Spring Coefficient", "N/m", "linear stiffness (or Spring Curve Data)").at_least(0).optional(),
    number("Damping Coefficient", "N s/m", "linear damping, with Spring Coefficient").at_least(0).optional("0"),
    table("Spring Curve Data", "m -> N", "spring force vs (length - free length), instead of Spring Coefficient")
        .optional(),
    table("Damper Curve Data", "m/s -> N", "damper force vs extension speed, with Spring Curve Data").optional(),
};

constexpr motive_param kParams[] = {
    object("Carrier", tracks::kCarrierParams, "the carrier sliding on the chassis"),
    object("Tensioner", kTensioner, "spring-damper pushing the carrier out along the slide"),
    file("Idler Wheel Input File", "the idler wheel (a TrackWheel file)"),
};

struct Params {
  tracks::CarrierParams carrier;
  Vec3 tensioner_carrier_R = Vec3::Zero();  // m
  Vec3 tensioner_chassis_R = Vec3::Zero();  // m
  double preload = 0;                       // N
  double free_length = 1;                   // m
  double k = 0;                             // N/m
  double c = 0;                             // N s/m
  std::vector<std::pair<double, double>> spring_curve;  // m -> N
  std::vector<std::pair<double, double>> damper_curve;  // m/s -> N
};

std::vector<std::pair<double, double>> curve(const ConfigValue& node, const std::string& key) {
  auto t = read_table(node, key);
  bool ok = t.size() >= 2;
  for (std::size_t i = 1; ok && i < t.size(); ++i) ok = t[i].first > t[i - 1].first;
  for (const auto& [x, y] : t) ok = ok && std::isfinite(x) && std::isfinite(y);
  if (!ok)
    throw ConfigError(require(node, key).where, "expected at least two finite [x, y] points with increasing x, got " +
                                                    require(node, key).to_json());
  return t;
}

Params read_params(const ConfigValue& config) {
  Params p;
  p.carrier = tracks::read_carrier(require(config, "Carrier"));
  const ConfigValue& t = require(config, "Tensioner");
  p.tensioner_carrier_R = read_vec3(t, "Location Carrier");
  p.tensioner_chassis_R = read_vec3(t, "Location Chassis");
  if (!((p.tensioner_carrier_R - p.tensioner_chassis_R).norm() > 1e-9))
    throw ConfigError(require(t, "Location Carrier").where,
                      "coincides with /Tensioner/Location Chassis " + tracks::format_vec3(p.tensioner_chassis_R) +
                          " m; a tensioner of zero length has no line of action, got " +
                          tracks::format_vec3(p.tensioner_carrier_R));
  p.preload = read_number(t, "Preload");
  p.free_length = read_number(t, "Free Length");
  if (t.find("Spring Coefficient")) {
    p.k = read_number(t, "Spring Coefficient");
    p.c = read_number(t, "Damping Coefficient", 0);
  } else if (t.find("Spring Curve Data")) {
    p.spring_curve = curve(t, "Spring Curve Data");
    if (!t.find("Damper Curve Data"))
      throw ConfigError(t.where, "expected \"Damper Curve Data\" with \"Spring Curve Data\", got none");
    p.damper_curve = curve(t, "Damper Curve Data");
  } else {
    throw ConfigError(t.where, "expected \"Spring Coefficient\" or \"Spring Curve Data\", got neither");
  }
  return p;
}

class TranslationalIdler final : public IdlerSubsystem {
 public:
  static constexpr const char* kTemplate = "TranslationalIdler";
  static constexpr const char* kMeaning = "idler wheel on a sliding carrier pushed out by a tensioner spring-damper";
  static std::span<const motive_param> parameters() { return kParams; }

  TranslationalIdler(const ConfigValue& config, const CreateContext& context)
      : IdlerSubsystem(read_string(config, "Name", "translational_idler")),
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
  double tension() const noexcept override {
    if (!system_) return 0;
    try {
      return tracks::line_force(*system_, tensioner_, chassis_, tensioner_A_B_, carrier_, tensioner_C_B_);
    } catch (...) {
      return 0;
    }
  }

 private:
  void build(const BuildContext& ctx) {
    System& sys = ctx.system;
    summary_ = {};
    if (ctx.attach_to.index < 0 || ctx.attach_to.index >= sys.num_bodies())
      throw std::runtime_error("[Idler TranslationalIdler] '" + name_ +
                               "' needs the chassis to attach to (BuildContext::attach_to)");
    const Eigen::Isometry3d X_WR = ctx.X_WR();
    chassis_ = ctx.attach_to;
    carrier_ = tracks::add_carrier(sys, name_, X_WR, p_.carrier);
    ++summary_.bodies;
    // the slide (ChTranslationalIdler: the joint's z axis is z_R turned by
    // pi/2 + pitch about y_R, (cos p, 0, -sin p) in R)
    const double a = p_.carrier.pitch_angle;
    const Vec3 slide_W = X_WR.rotation() * Vec3(std::cos(a), 0, -std::sin(a));
    sys.add_prismatic(name_ + "_prismatic", chassis_, carrier_, frame_from_z_axis(X_WR * p_.carrier.chassis_R, slide_W));
    ++summary_.joints;

    SpringDamperSpec t;
    t.name = name_ + "_tensioner";
    t.body_A = chassis_;
    t.body_C = carrier_;
    t.point_A_W = X_WR * p_.tensioner_chassis_R;
    t.point_C_W = X_WR * p_.tensioner_carrier_R;
    // Chrono's force pushes apart when positive; the kernel's pulls together
    // (tension positive): the same k, c, l0 and preload give the same force
    t.stiffness = p_.k;
    t.damping = p_.c;
    if (!p_.spring_curve.empty()) t.stiffness_curve = Table1D(p_.spring_curve, t.name + " spring curve");
    if (!p_.damper_curve.empty()) t.damping_curve = Table1D(p_.damper_curve, t.name + " damper curve");
    t.free_length = p_.free_length;
    t.preload = p_.preload;
    tensioner_ = sys.add_spring_damper(t);
    ++summary_.forces;
    const BodyKinematics& A = sys.body(chassis_);
    const BodyKinematics& C = sys.body(carrier_);
    tensioner_A_B_ = A.R_WB.transpose() * (t.point_A_W - A.p_W);
    tensioner_C_B_ = C.R_WB.transpose() * (t.point_C_W - C.p_W);
    system_ = &sys;
    if (wheel_) tracks::build_owned_wheel(*wheel_, ctx, carrier_, summary_);
  }

  Params p_;
  std::shared_ptr<TrackWheelSubsystem> wheel_;
  System* system_ = nullptr;  // outlives the subsystem (plugin_api.h)
  BodyId chassis_{-1}, carrier_{-1};
  ForceId tensioner_{-1};
  Vec3 tensioner_A_B_ = Vec3::Zero(), tensioner_C_B_ = Vec3::Zero();
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_translational_idler", "0.1.0", motive::plugins::TranslationalIdler)
