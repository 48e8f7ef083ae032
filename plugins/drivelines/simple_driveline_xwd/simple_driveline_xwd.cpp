// Driveline SimpleDrivelineXWD: Chrono::Vehicle's kinematic driveline for
// any number of driven axles (the MAN 6WD/8WD and the 6x4 truck), read from
// Chrono's files as they are (one key, "Differential Max Bias").
//
// Chrono (ChSimpleDrivelineXWD, releases 9/10): the driveshaft speed is the
// mean of the n driven axles' speeds; each axle gets 1/n of the driveshaft
// torque, and each axle's differential splits its share between its wheels
// as a Torsen of bias B: with d = |w_left - w_right|,
//   b = 1 (d <= 0.25 rad/s),  4 (B - 1) d + 2 - B (0.25 < d <= 0.5),  B (d > 0.5),
// the slower wheel (smaller |w|) takes b / (1 + b) of the axle's torque, the
// faster one 1 / (1 + b).  No conical gear (ratio 1).
//
// Motive's transmission drives the driveshaft through a coupling, so its
// torque is known only as that coupling's multiplier; the split is instead
// one kinematic relation over the driveshaft and all 2n axle shafts,
//   w_ds + sum_k c_k w_k = 0,   c_k = (1/n) x (wheel k's share of its axle),
// whose multiplier is the driveshaft torque T: by virtual power wheel k then
// receives -c_k T, exactly Chrono's split (the minus: Chrono's axle sign,
// negative forward, so a positive driveshaft drives forward, as in
// SimpleDriveline).  At b = 1 the driveshaft speed is Chrono's mean; under
// bias it is the share-weighted mean, which the power balance requires
// (Chrono's plain mean is then not power-consistent; the two differ by
// (b - 1)/(b + 1) d / (2n)).  Each synchronize() sets the shares from the
// current axle speeds, as Chrono's Synchronize does.
//
// The driveshaft is a shaft of its own (kDriveshaftInertia; Chrono's model
// has none).  Which axles are driven is the vehicle's "Suspension Indexes"
// (checked against the vehicle's axles when its file is read).
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "motive/plugin_api/plugin_api.h"

namespace motive::plugins {

namespace {

using namespace motive::param;

constexpr motive_param kParams[] = {
    number("Differential Max Bias", "-",
           "Torsen bias of every axle's differential: slow wheel torque / fast wheel torque, reached at a wheel "
           "speed difference of 0.5 rad/s (1 below 0.25 rad/s)")
        .at_least(1),
};

constexpr double kDriveshaftInertia = 0.5;  // kg m^2, as SimpleDriveline's

// The slow wheel's share of an axle's torque (Chrono's differentialSplitXWD).
double slow_share(double max_bias, double w_left, double w_right) {
  const double d = std::abs(w_left - w_right);
  double b = 1;
  if (d > 0.5) b = max_bias;
  else if (d > 0.25) b = 4 * (max_bias - 1) * d + (2 - max_bias);
  return b / (1 + b);
}

// w_ds + sum_k c_k w_k = 0 over the driveshaft and the axle shafts; the
// multiplier is the torque the driveshaft transmits.
class AxleShareCoupling final : public Constraint {
 public:
  AxleShareCoupling(std::string name, ShaftId driveshaft, const std::vector<ShaftId>& wheels)
      : Constraint(std::move(name)), shares_(wheels.size(), 0.0) {
    nodes_.push_back(NodeRef::shaft(driveshaft));
    for (ShaftId w : wheels) nodes_.push_back(NodeRef::shaft(w));
  }
  const char* kind() const override { return "axle share coupling"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  int num_equations() const override { return 1; }
  Level level(int) const override { return Level::Velocity; }
  bool writes_every_output() const override { return true; }
  void evaluate(const KinematicsView&, ConstraintOutput& out) const override {
    out.J(0, 0) = 1;
    for (std::size_t k = 0; k < shares_.size(); ++k) out.J(0, static_cast<int>(k) + 1) = shares_[k];
    out.value[0] = 0;
    out.rhs[0] = 0;
  }
  std::vector<double>& shares() { return shares_; }

 private:
  std::vector<NodeRef> nodes_;
  std::vector<double> shares_;  // c_k, left and right of each axle in turn; sum 1
};

class SimpleDrivelineXWD final : public DrivelineSubsystem {
 public:
  static constexpr const char* kTemplate = "SimpleDrivelineXWD";
  static constexpr const char* kMeaning =
      "kinematic driveline over any number of driven axles: equal axle torques, Torsen split per axle";
  static std::span<const motive_param> parameters() { return kParams; }

  struct Params {
    double max_bias = 1;
  };

  SimpleDrivelineXWD(const ConfigValue& config, const CreateContext&)
      : DrivelineSubsystem(read_string(config, "Name", "simple_driveline_xwd")) {
    p_.max_bias = read_number(config, "Differential Max Bias");
  }

  Status initialize(const BuildContext& ctx) noexcept override {
    return guarded([&] {
      if (ctx.driven_axles.empty())
        throw std::runtime_error(std::string("[Driveline ") + kTemplate + "] needs at least one driven axle");
      summary_ = {};
      System& sys = ctx.system;
      system_ = &sys;
      wheels_.clear();
      for (std::size_t i = 0; i < ctx.driven_axles.size(); ++i)
        for (int s = 0; s < 2; ++s) {
          const ShaftId w = ctx.driven_axles[i][s];
          if (w.index < 0 || w.index >= sys.num_shafts())
            throw std::runtime_error(std::string("[Driveline ") + kTemplate + "] driven axle " + std::to_string(i) +
                                     (s ? " right" : " left") + ": no such axle shaft (index " +
                                     std::to_string(w.index) + ")");
          wheels_.push_back(w);
        }
      std::vector<double> shares(wheels_.size());
      compute_shares(shares);
      double w_ds = 0;
      for (std::size_t k = 0; k < wheels_.size(); ++k) w_ds -= shares[k] * sys.shaft(wheels_[k]).speed;
      ShaftSpec spec;
      spec.name = name_ + "_driveshaft";
      spec.inertia = kDriveshaftInertia;
      spec.speed = w_ds;
      driveshaft_ = sys.add_shaft(spec);
      ++summary_.shafts;
      auto c = std::make_unique<AxleShareCoupling>(name_ + "_split", driveshaft_, wheels_);
      c->shares() = shares;
      coupling_ = c.get();
      sys.add_constraint(std::move(c));
      ++summary_.joints;
    });
  }
  Status synchronize(double, const DriverInputs&) noexcept override {
    return guarded([&] {
      if (coupling_) compute_shares(coupling_->shares());
    });
  }
  Status advance(double) noexcept override { return {}; }
  BuildSummary built() const noexcept override { return summary_; }
  ShaftId driveshaft() const noexcept override { return driveshaft_; }

 private:
  // Chrono's split from the current axle speeds: 1/n per axle, the slow
  // wheel's share of it b / (1 + b).
  void compute_shares(std::vector<double>& c) const {
    const double n = static_cast<double>(wheels_.size() / 2);
    for (std::size_t i = 0; i < wheels_.size(); i += 2) {
      const double wl = system_->shaft(wheels_[i]).speed, wr = system_->shaft(wheels_[i + 1]).speed;
      const double slow = slow_share(p_.max_bias, wl, wr);
      const bool left_slow = std::abs(wl) < std::abs(wr);
      c[i] = (left_slow ? slow : 1 - slow) / n;
      c[i + 1] = (left_slow ? 1 - slow : slow) / n;
    }
  }

  Params p_;
  System* system_ = nullptr;                // outlives the driveline (plugin_api.h)
  AxleShareCoupling* coupling_ = nullptr;   // owned by the system
  std::vector<ShaftId> wheels_;
  ShaftId driveshaft_{-1};
  BuildSummary summary_;
};

}  // namespace

}  // namespace motive::plugins

MOTIVE_REGISTER_PLUGIN("motive_simple_driveline_xwd", "0.1.0", motive::plugins::SimpleDrivelineXWD)
