// Pieces the powertrain templates share: Chrono's rpm-keyed maps read into
// SI curves, a gear coupling whose ratio changes between steps, and the
// automatic shift rule.
//
// Units: Chrono's files give engine speeds in rpm ("Upshift RPM", the first
// column of "Torque Map") and torques in N m; they become rad/s here, where
// the key is read (read_curve's x_scale), and nothing inside is in rpm.
#pragma once

#include "motive/plugin_api/plugin_api.h"

#include <array>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace motive::plugins::powertrain {

inline constexpr double kRpmToRadPerS = std::numbers::pi / 30;

// y(x) through sorted points, linearly interpolated and held constant
// beyond the end points (Chrono's ChFunctionInterp without extrapolation,
// which is how Chrono evaluates these maps: an engine map is not continued
// past its last speed).
class Curve {
 public:
  Curve() = default;
  explicit Curve(std::vector<std::pair<double, double>> points) : points_(std::move(points)) {}
  double operator()(double x) const;
  bool empty() const { return points_.empty(); }
  const std::vector<std::pair<double, double>>& points() const { return points_; }

 private:
  std::vector<std::pair<double, double>> points_;
};

// What read_curve checks of the ordinates besides finiteness.
enum class Ordinate { Any, Positive, NonNegative };

// The table at node[key] ([[x, y], ...]) with x multiplied by x_scale (an
// rpm column: kRpmToRadPerS).  Throws ConfigError at the offending row when
// the table is empty, an x does not increase strictly, a value is not
// finite, or an ordinate breaks `ordinate` (`what_y` names it in the
// message, with its unit).
Curve read_curve(const ConfigValue& node, const std::string& key, double x_scale, Ordinate ordinate = Ordinate::Any,
                 const char* what_y = "value");

// A number at node[key] that must satisfy lo < v (or lo <= v when
// `inclusive`); ConfigError naming the key otherwise.
double read_bounded(const ConfigValue& node, const std::string& key, double lo, bool inclusive, const char* unit);

// Gear coupling between an input and an output shaft carried by a box (a
// body, the chassis or the ground): the Willis equation of a gear train
// whose carrier is the box,
//   ratio (w_in - w_box) - (w_out - w_box) = 0,  w_box = axis_B . omega_B,
// so that the box takes the reaction (1 - ratio) x the transmitted torque,
// as Chrono's ChShaftsGearbox does.  Unlike the kernel's add_gear the ratio
// may change between steps (set_ratio): the next step enforces the new
// relation, the speeds jumping as an impulse through the coupling.  The
// multiplier is the torque on the output shaft (sign as the kernel's).
class RatioCoupling final : public Constraint {
 public:
  RatioCoupling(std::string name, ShaftId in, ShaftId out, BodyId box, const Vec3& axis_B, double ratio);
  const char* kind() const override { return "ratio-switchable gear"; }
  std::span<const NodeRef> nodes() const override { return nodes_; }
  int num_equations() const override { return 1; }
  Level level(int) const override { return Level::Velocity; }
  bool writes_every_output() const override { return true; }
  void evaluate(const KinematicsView& kin, ConstraintOutput& out) const override;

  void set_ratio(double r) { ratio_ = r; }
  double ratio() const { return ratio_; }

 private:
  std::array<NodeRef, 3> nodes_;
  Vec3 axis_B_;
  double ratio_;
};

// Gear ratios (output speed / input speed) of an automatic gearbox: gear 1
// .. n forward, -1 reverse, 0 neutral.
struct GearRatios {
  std::vector<double> forward;  // > 0
  double reverse = -0.1;        // < 0

  int num_forward() const { return static_cast<int>(forward.size()); }
  // The ratio of a gear (0 for neutral); gear must be -1..n.
  double ratio(int gear) const {
    return gear < 0 ? reverse : gear == 0 ? 0.0 : forward[static_cast<std::size_t>(gear - 1)];
  }
};

// "Forward Gear Ratios" and "Reverse Gear Ratio" of a "Gear Box" node.
GearRatios read_gear_ratios(const ConfigValue& gear_box);

// The automatic shift rule, one decision per call.  In gear g (1..n) with
// input speed w (rad/s): upshift when w > up[g] and g < n, downshift when
// w < down[g] and g > 1 (the band between down and up is the hysteresis):
// Chrono's rule (ChAutomaticTransmissionSimpleMap / Shafts, release 9/10).
// With `skip_hunting` (a Motive opt-in, "Skip Hunting Shifts"), a shift is
// skipped when the input speed it would produce at the same output speed
// (w ratio(g) / ratio(g')) would at once cross the new gear's opposite
// threshold: the hunting the bands are meant to prevent, which files whose
// bands do not fit their ratios (duro's first gear is longer than its
// second) would otherwise show; it also keeps a gear whose upshift lands
// just below the next downshift point (the MTV's 2540 rpm x 0.084 / 0.182
// = 1172 rpm < 1200) in that gear for good.  Returns the new gear (g when
// no shift).
int automatic_shift(const GearRatios& ratios, std::span<const double> down, std::span<const double> up, int gear,
                    double w, bool skip_hunting);

// The chassis axis a block or gearbox reacts about: x of the reference
// frame (Chrono's longitudinal engine, dir_motor_block = (1, 0, 0)), world
// coordinates at assembly.
inline Vec3 longitudinal_axis_W(const BuildContext& ctx) { return ctx.X_WR().rotation() * Vec3::UnitX(); }

// The body a block reacts on: the chassis port, else attach_to.
inline BodyId reaction_body(const BuildContext& ctx) { return ctx.chassis.index >= 0 ? ctx.chassis : ctx.attach_to; }

}  // namespace motive::plugins::powertrain
