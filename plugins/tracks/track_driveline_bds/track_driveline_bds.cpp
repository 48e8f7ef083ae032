// TrackDriveline TrackDrivelineBDS: Chrono::Vehicle's shafts track driveline
// (ChTrackDrivelineBDS / TrackDrivelineBDS, release 9/10), read from
// Chrono's files as they are: driveshaft ("Driveshaft Inertia") -> conical
// gear ("Conical Gear Ratio" g: the differential box turns at -g times the
// driveshaft, the housing's reaction on the chassis, motor block along x_V,
// axles along y_V) -> differential box ("Differential Box Inertia") -> open
// differential (ordinary ratio -1) to the left and right sprocket axles, with
// a locking clutch across the axles of capacity "Differential Locking Limit"
// (default 100 N m, Chrono's), open as in Chrono; "Differential Locked" (a
// Motive key) engages it, since the driver inputs carry no lock command.
//
// Steering by braking (Chrono's ChTrackDrivelineBDS::CombineDriverInputs):
// a steering input s > 0 (left turn) adds s to the left brake's input,
// s < 0 adds -s to the right one's; the open differential then sends the
// braked side's lost speed to the other side.  Chrono passes the sum to the
// brake unclamped; Motive keeps each side's input in [0, 1]
// (TrackDrivelineSubsystem::brake_inputs), so full braking plus steering
// brakes both sides fully (Chrono's shafts brake clamps its modulation the
// same way; its simple brake would reach up to twice its maximum torque).
// The shafts, gear and differential are those of the wheeled shaft
// drivelines (plugins/drivelines/common/shafts_common.h, where the signs
// are explained); the sprocket axles follow the wheeled axle sign
// (subsystem.h), so a driveshaft turning positive drives forward.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "../../drivelines/common/shafts_common.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Driveshaft Inertia", "kg m^2", "inertia of the driveshaft, the transmission's output").greater_than(0),
    number("Differential Box Inertia", "kg m^2", "inertia of the differential's carrier").greater_than(0),
    number("Conical Gear Ratio", "-", "differential box speed / driveshaft speed (magnitude)").greater_than(0),
    number("Differential Locking Limit", "N m", "torque capacity of the differential lock")
        .at_least(0)
        .optional("100"),
    boolean("Differential Locked", "Motive: engage the differential lock (Chrono: unlocked)").optional("false"),
};

class TrackDrivelineBDS final : public TrackDrivelineSubsystem {
 public:
  static constexpr const char* kTemplate = "TrackDrivelineBDS";
  static constexpr const char* kMeaning =
      "driveshaft, conical gear and differential with lock to the two sprockets; steers by braking the inner side";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double driveshaft_inertia = 0.5, box_inertia = 0.6;  // kg m^2
    double conical_ratio = 0.5;
    driveline::DifferentialParams differential;
  };

  TrackDrivelineBDS(const ConfigValue& config, const CreateContext&)
      : TrackDrivelineSubsystem(read_string(config, "Name", "track_driveline_bds")) {
    p_.driveshaft_inertia = read_number(config, "Driveshaft Inertia");
    p_.box_inertia = read_number(config, "Differential Box Inertia");
    p_.conical_ratio = read_number(config, "Conical Gear Ratio");
    p_.differential.ordinary_ratio = -1;
    p_.differential.locking_limit = read_number(config, "Differential Locking Limit", 100.0);
    p_.differential.locked = read_bool(config, "Differential Locked", false);
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      driveline::require_axles(ctx, 1, kTemplate);
      summary_ = {};
      System& sys = ctx.system;
      const auto [left, right] = ctx.driven_axles[0];
      // Chrono's directions: motor block along x, axles along y, chassis axes
      const driveline::ShaftDirections directions;
      const double w_box = driveline::carrier_speed(p_.differential, sys.shaft(left).speed, sys.shaft(right).speed);
      const double w_ds = driveline::conical_input_speed(ctx, p_.conical_ratio, directions, w_box);
      driveshaft_ = driveline::add_shaft(sys, name_ + "_driveshaft", p_.driveshaft_inertia, w_ds, summary_);
      box_ = driveline::add_shaft(sys, name_ + "_differentialbox", p_.box_inertia, w_box, summary_);
      driveline::add_conical_gear(ctx, name_ + "_conicalgear", driveshaft_, box_, p_.conical_ratio, directions,
                                  summary_);
      driveline::add_differential(sys, name_ + "_differential", box_, left, right, p_.differential, summary_);
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override { return {}; }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  ShaftId driveshaft() const noexcept override { return driveshaft_; }

  std::array<double, 2> brake_inputs(const DriverInputs& inputs) const noexcept override {
    const double b = std::isfinite(inputs.braking) ? std::clamp(inputs.braking, 0.0, 1.0) : 0.0;
    const double s = std::isfinite(inputs.steering) ? std::clamp(inputs.steering, -1.0, 1.0) : 0.0;
    std::array<double, 2> out{b, b};
    if (s > 0) out[0] += s;
    if (s < 0) out[1] -= s;
    return {std::min(out[0], 1.0), std::min(out[1], 1.0)};
  }

 private:
  Params p_;
  ShaftId driveshaft_{-1}, box_{-1};
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_track_driveline_bds", "0.1.0", motive::plugins::TrackDrivelineBDS)
