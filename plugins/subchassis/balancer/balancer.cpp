// Subchassis Balancer: the walking beams of a tandem axle pair (Chrono's MTV),
// one beam per side pivoting on the chassis about a lateral pin, its two ends
// carrying the chassis points of the front and rear axles' springs, so that
// the beam's moment balance about the pin shares the load between the axles
// in the inverse ratio of their lever arms (Chrono::Vehicle ChBalancer and
// Balancer.cpp, release 9/10: same bodies, joint and meaning of each key).
//
// Frames: R the subchassis frame, axes of the chassis, at "Subchassis
// Location" (the vehicle's X_VR).  Per side (left as given, right mirrored
// y -> -y) a beam body at "Beam"/"COM" with the chassis's orientation,
// principal moments "Inertia" in those axes, and a revolute joint to the
// chassis at "Pin Location" about "Pin Direction" (default y); the joint
// frame's x is the chassis's x made normal to the pin (Chrono's u, v, w
// construction).  Chrono limits the joint's rotation to +-"Maximum Pitch"
// (rad) from assembly.
//
// Differences from Chrono: the pitch limit is a stiff one-sided rotational
// spring (kStopStiffness, no torque inside the limits) instead of Chrono's
// unilateral constraint; "Bushing Data" (a compliant pivot) is refused as not
// supported yet.  Motive refuses geometry Chrono accepts silently: a pin
// outside its beam's box ("Size" about the COM) or on the beam's end (no
// lever arm on one side), a pin along the chassis's x (no joint frame), a
// beam on the centre plane (it would coincide with its mirror image).
#include "motive/plugin_api/plugin_api.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kBeamParams[] = {
    number("Mass", "kg", "mass of each beam").greater_than(0),
    vector3("COM", "m", "centre of mass of the left beam, in the subchassis frame"),
    vector3("Inertia", "kg m^2", "principal moments about the COM, chassis axes").greater_than(0),
    vector3("Size", "m", "box about the COM: length (x), width (y), height (z); the pin must lie inside it")
        .greater_than(0),
    vector3("Pin Location", "m", "pivot of the left beam on the chassis, in the subchassis frame"),
    vector3("Pin Direction", "", "pivot axis of the left beam (mirrored for the right)").optional("[0, 1, 0]"),
    any("Bushing Data", "compliant pivot instead of a revolute joint (not supported yet)").optional(),
};

constexpr motive_param kParams[] = {
    object("Beam", kBeamParams, "one beam per side, pivoting on the chassis"),
    // required while Bushing Data (which replaces it in Chrono) is refused
    number("Maximum Pitch", "rad", "beam rotation from its assembly position allowed each way").greater_than(0),
};

// N m/rad: the pitch stop's stiffness past the limit (a beam loaded by
// 35 kN m, the MTV's, overshoots by 3.5 mrad).
constexpr double kStopStiffness = 1e7;

std::string format(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", v.x(), v.y(), v.z());
  return buf;
}

Vec3 mirrored(Vec3 p) {
  p.y() = -p.y();
  return p;
}

class Balancer final : public SubchassisSubsystem {
 public:
  static constexpr const char* kTemplate = "Balancer";
  static constexpr const char* kMeaning = "walking beams: per side a beam pivoting on the chassis, sharing two axles' load";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double mass = 0;                    // kg, each beam
    Vec3 com_R = Vec3::Zero();          // m, left beam
    Vec3 inertia = Vec3::Ones();        // kg m^2, principal, chassis axes
    Vec3 size = Vec3::Ones();           // m, box about the COM
    Vec3 pin_R = Vec3::Zero();          // m, left pivot
    Vec3 pin_direction_R = Vec3::UnitY();  // unit, left pivot axis
    double max_pitch = 0;               // rad
  };

  Balancer(const ConfigValue& config, const CreateContext&) : SubchassisSubsystem(read_string(config, "Name", "balancer")) {
    const ConfigValue& beam = require(config, "Beam");
    if (const ConfigValue* b = beam.find("Bushing Data"))
      throw ConfigError(b->where, "a compliant balancer pivot (Bushing Data) is not supported yet");
    p_.mass = read_number(beam, "Mass");
    p_.com_R = read_vec3(beam, "COM");
    p_.inertia = read_vec3(beam, "Inertia");
    p_.size = read_vec3(beam, "Size");
    p_.pin_R = read_vec3(beam, "Pin Location");
    const Vec3 dir = read_vec3(beam, "Pin Direction", Vec3::UnitY());
    p_.max_pitch = read_number(config, "Maximum Pitch");
    check(beam, dir);
    p_.pin_direction_R = dir.normalized();
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.attach_to.index <= kGround.index || ctx.attach_to.index >= ctx.system.num_bodies())
        throw std::runtime_error("[Subchassis Balancer] '" + name_ + "' needs a chassis to attach to (attach_to)");
      const Eigen::Isometry3d X_WR = ctx.X_WR();
      const Mat3 R_WR = X_WR.linear();
      summary_ = {};
      for (int side = 0; side < 2; ++side) {
        const char* sfx = side == 0 ? "_L" : "_R";
        const Vec3 com_R = side == 0 ? p_.com_R : mirrored(p_.com_R);
        const Vec3 pin_R = side == 0 ? p_.pin_R : mirrored(p_.pin_R);
        const Vec3 w_R = side == 0 ? p_.pin_direction_R : mirrored(p_.pin_direction_R);
        BodySpec b;
        b.name = name_ + "_balancer" + sfx;
        b.mass = p_.mass;
        b.inertia_B = p_.inertia.asDiagonal();
        b.position_W = X_WR * com_R;
        b.orientation_WB = Quat(R_WR);
        beam_[side] = ctx.system.add_body(b);
        // joint frame: z along the pin, x the chassis's x made normal to it
        const Vec3 v_R = w_R.cross(Vec3::UnitX()).normalized();
        Mat3 R_RF;
        R_RF << v_R.cross(w_R), v_R, w_R;
        Frame f;
        f.origin_W = X_WR * pin_R;
        f.R_WF = R_WR * R_RF;
        ctx.system.add_revolute(name_ + "_rev_balancer" + sfx, beam_[side], ctx.attach_to, f);
        // the pitch limit: no torque within +-max_pitch, stiff beyond
        RotationalSpringDamperSpec stop;
        stop.name = name_ + "_pitch_stop" + sfx;
        stop.body_A = ctx.attach_to;
        stop.body_C = beam_[side];
        stop.frame = f;
        const double m = p_.max_pitch, d = 0.1;
        stop.stiffness_curve = Table1D({{-m - d, -kStopStiffness * d}, {-m, 0}, {m, 0}, {m + d, kStopStiffness * d}},
                                       name_ + " pitch stop");
        ctx.system.add_rotational_spring_damper(stop);
        summary_.bodies += 1;
        summary_.joints += 1;
        summary_.forces += 1;
      }
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  BodyId beam(Side side) const noexcept override { return beam_[side == Side::Left ? 0 : 1]; }
  const Params& params() const noexcept { return p_; }

 private:
  // The geometry Chrono's keys allow but no balancer has (see the header).
  void check(const ConfigValue& beam, const Vec3& dir) const {
    if (!(p_.com_R.y() > 0))
      throw ConfigError(require(beam, "COM").where,
                        "expected the left beam's centre (y > 0 m), got " + format(p_.com_R) +
                            ": on the centre plane the two beams would coincide");
    if (!(p_.pin_R.y() > 0))
      throw ConfigError(require(beam, "Pin Location").where,
                        "expected the left beam's pivot (y > 0 m), got " + format(p_.pin_R));
    const Vec3 offset = p_.pin_R - p_.com_R, half = 0.5 * p_.size;
    // strictly inside along the beam: a pin on an end leaves one side no lever arm
    if (!(std::abs(offset.x()) < half.x()) || !(std::abs(offset.y()) <= half.y()) ||
        !(std::abs(offset.z()) <= half.z()))
      throw ConfigError(require(beam, "Pin Location").where,
                        "the pivot " + format(p_.pin_R) + " m lies " +
                            (std::abs(offset.x()) == half.x() ? "on an end of" : "outside") +
                            " its beam: the beam (Size " + format(p_.size) + " m about COM " + format(p_.com_R) +
                            " m) reaches +-" + format(half) + " m, the pivot is " + format(offset) +
                            " m from the COM; it must lie inside, short of both ends");
    if (!(dir.norm() > 0) || !(dir.normalized().cross(Vec3::UnitX()).norm() > 1e-6))
      throw ConfigError(require(beam, "Pin Direction").where,
                        "expected an axis not along x, got " + format(dir) + " (the beam pitches about it)");
  }

  Params p_;
  BodyId beam_[2] = {BodyId{-1}, BodyId{-1}};
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_balancer", "0.1.0", motive::plugins::Balancer)
