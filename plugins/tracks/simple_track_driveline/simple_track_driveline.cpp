// TrackDriveline SimpleTrackDriveline: Chrono::Vehicle's kinematic track
// driveline (ChSimpleTrackDriveline / SimpleTrackDriveline, release 9/10),
// read from Chrono's files as they are ("Differential Max Bias").
//
// What Chrono computes, with w_L, w_R the sprocket axle speeds (axle sign of
// subsystem.h: negative driving forward) and T the transmission's torque:
//   - the driveshaft turns at the mean of the axle speeds;
//   - a Torsen-like split: the slower sprocket takes a = B / (1 + B) of T,
//     the faster one the rest, the bias B growing linearly from 1 at a speed
//     difference |w_L - w_R| of 0.25 rad/s to "Differential Max Bias" at
//     0.5 rad/s (1 below, the maximum above);
//   - steering by torque: a steering input s > 0 (left turn) scales the left
//     sprocket's torque by 1 - s, s < 0 the right one's by 1 + s; in
//     gyration mode (turn in place) by 1 - 2 s and 1 + 2 s, which reverses
//     the inner torque beyond s = 0.5;
//   - braking: both brakes get the driver's braking (ChDrivelineTV's
//     CombineDriverInputs).
// Motive's transmission drives the driveshaft through a coupling, so T is
// not known before the step.  The speed relation is one kinematic constraint
// (a planetary)  w_ds + (w_L + w_R) / 2 = 0  (w_ds positive driving forward,
// as the wheeled SimpleDriveline's), whose multiplier lambda is the torque
// the driveshaft passes on; by power balance it puts -lambda / 2 on each
// axle, Chrono's even split.  The rest of Chrono's per-side torque,
//   -(a_side f_side - 1/2) lambda,
// is an external torque on each axle from the last step's lambda (one step
// of lag).  The lag cannot grow: with a driveshaft-side inertia J_e and axle
// inertias J, the correction feeds back on lambda with a factor
// |c| r / (1 + r) < 1, r = J_e / (2 J), |c| <= 1.  With B = 1 and no steering
// (the corpus files, driving straight) there is no correction at all.
// Chrono's torque scaling does not conserve power (the driveshaft still
// turns at the mean speed while a side's torque is cut); this model keeps
// that, as Chrono.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Differential Max Bias", "-",
           "Torsen bias ratio: the slow sprocket's torque / the fast one's at most, reached at a speed "
           "difference of 0.5 rad/s")
        .at_least(1),
    boolean("Gyration Mode",
            "Motive: Chrono's SetGyrationMode (turn in place): steering scales the inner sprocket's torque by "
            "1 - 2|s| instead of 1 - |s|")
        .optional("false"),
};

// kg m^2: Chrono's kinematic driveline has no driveshaft; Motive's
// transmission needs one to couple to.  The M113 BDS file's driveshaft
// inertia.
constexpr double kDriveshaftInertia = 0.5;

class SimpleTrackDriveline final : public TrackDrivelineSubsystem {
 public:
  static constexpr const char* kTemplate = "SimpleTrackDriveline";
  static constexpr const char* kMeaning =
      "kinematic track driveline: mean-speed driveshaft, Torsen-like split, steering by scaling the inner "
      "sprocket's torque";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double max_bias = 1;
    bool gyration = false;
  };

  SimpleTrackDriveline(const ConfigValue& config, const CreateContext&)
      : TrackDrivelineSubsystem(read_string(config, "Name", "simple_track_driveline")) {
    p_.max_bias = read_number(config, "Differential Max Bias");
    p_.gyration = read_bool(config, "Gyration Mode", false);
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      System& sys = ctx.system;
      if (ctx.driven_axles.size() != 1)
        throw std::runtime_error("[TrackDriveline SimpleTrackDriveline] '" + name_ +
                                 "' needs the two sprocket axles (one driven axle), the vehicle gives " +
                                 std::to_string(ctx.driven_axles.size()));
      for (int s = 0; s < 2; ++s) {
        const ShaftId a = ctx.driven_axles[0][s];
        if (a.index < 0 || a.index >= sys.num_shafts())
          throw std::runtime_error("[TrackDriveline SimpleTrackDriveline] '" + name_ + "': no " +
                                   (s ? "right" : "left") + " sprocket axle shaft (index " +
                                   std::to_string(a.index) + ")");
      }
      summary_ = {};
      system_ = &sys;
      axle_ = ctx.driven_axles[0];
      ShaftSpec ds;
      ds.name = name_ + "_driveshaft";
      ds.inertia = kDriveshaftInertia;
      ds.speed = -0.5 * (sys.shaft(axle_[0]).speed + sys.shaft(axle_[1]).speed);
      driveshaft_ = sys.add_shaft(ds);
      ++summary_.shafts;
      // w_ds + w_L / 2 + w_R / 2 = 0
      mean_ = sys.add_planetary(name_ + "_mean_speed", driveshaft_, axle_[0], axle_[1], 1, 0.5, 0.5);
      ++summary_.joints;
    });
  }

  Status synchronize(double, const DriverInputs& inputs) noexcept override {
    return guarded([&] {
      if (!system_)
        throw std::runtime_error("[TrackDriveline SimpleTrackDriveline] '" + name_ +
                                 "': synchronize before initialize");
      if (!system_->finalized()) return;  // no multiplier yet
      const std::vector<double> m = system_->multipliers(mean_);
      const double lambda = m.empty() ? 0.0 : m[0];
      const std::array<double, 2> share = shares(system_->shaft(axle_[0]).speed, system_->shaft(axle_[1]).speed,
                                                 std::isfinite(inputs.steering) ? inputs.steering : 0.0);
      for (int s = 0; s < 2; ++s) {
        const double correction = -(share[s] - 0.5) * lambda;
        if (correction != 0) system_->add_shaft_torque(axle_[s], correction);
      }
    });
  }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  ShaftId driveshaft() const noexcept override { return driveshaft_; }
  // Chrono's ChDrivelineTV default: both sides get the driver's braking.
  std::array<double, 2> brake_inputs(const DriverInputs& inputs) const noexcept override {
    const double b = std::isfinite(inputs.braking) ? std::clamp(inputs.braking, 0.0, 1.0) : 0.0;
    return {b, b};
  }

 private:
  // Each side's fraction of the transmission's torque: the bias split times
  // the steering factor (Chrono's differentialSplit and steering factors).
  std::array<double, 2> shares(double w_left, double w_right, double steering) const {
    const double diff = std::abs(w_left - w_right);
    const double B = p_.max_bias;
    double bias = 1;
    if (diff > 0.5)
      bias = B;
    else if (diff > 0.25)
      bias = 4 * (B - 1) * diff + (2 - B);
    const double slow = bias / (1 + bias);
    std::array<double, 2> a = std::abs(w_left) < std::abs(w_right) ? std::array<double, 2>{slow, 1 - slow}
                                                                    : std::array<double, 2>{1 - slow, slow};
    const double s = std::clamp(steering, -1.0, 1.0);
    const double k = p_.gyration ? 2.0 : 1.0;
    if (s > 0) a[0] *= 1 - k * s;
    if (s < 0) a[1] *= 1 + k * s;
    return a;
  }

  Params p_;
  System* system_ = nullptr;  // outlives the driveline (plugin_api.h)
  std::array<ShaftId, 2> axle_{ShaftId{-1}, ShaftId{-1}};
  ShaftId driveshaft_{-1};
  ConstraintId mean_;
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_simple_track_driveline", "0.1.0", motive::plugins::SimpleTrackDriveline)
