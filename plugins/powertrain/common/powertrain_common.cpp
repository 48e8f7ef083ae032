#include "powertrain_common.h"

#include <algorithm>
#include <cmath>

namespace motive::plugins::powertrain {

double Curve::operator()(double x) const {
  if (points_.empty()) return 0;
  if (x <= points_.front().first) return points_.front().second;
  if (x >= points_.back().first) return points_.back().second;
  // first point with abscissa > x; x lies in [it - 1, it)
  const auto it = std::upper_bound(points_.begin(), points_.end(), x,
                                   [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const auto& [x1, y1] = *it;
  const auto& [x0, y0] = *(it - 1);
  return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
}

Curve read_curve(const ConfigValue& node, const std::string& key, double x_scale, Ordinate ordinate,
                 const char* what_y) {
  const ConfigValue& table = require(node, key);
  const std::vector<std::pair<double, double>> raw = read_table(node, key);
  if (raw.empty()) throw ConfigError(table.where, "expected at least one point [x, y], got " + table.describe());
  std::vector<std::pair<double, double>> points;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const ConfigValue& row = table.elements()[i];
    const auto [x, y] = raw[i];
    if (!std::isfinite(x) || !std::isfinite(y)) throw ConfigError(row.where, "expected finite numbers, got " + row.describe());
    if (i > 0 && !(x > raw[i - 1].first))
      throw ConfigError(row.where, "expected the abscissae to increase strictly, got " + row.describe() + " after " +
                                       table.elements()[i - 1].describe());
    if ((ordinate == Ordinate::Positive && !(y > 0)) || (ordinate == Ordinate::NonNegative && !(y >= 0)))
      throw ConfigError(row.elements()[1].where, std::string("expected a ") + what_y +
                                                   (ordinate == Ordinate::Positive ? " > 0" : " >= 0") + ", got " +
                                                   row.elements()[1].describe());
    points.emplace_back(x * x_scale, y);
  }
  return Curve(std::move(points));
}

double read_bounded(const ConfigValue& node, const std::string& key, double lo, bool inclusive, const char* unit) {
  const double v = read_number(node, key);
  if (!std::isfinite(v) || (inclusive ? !(v >= lo) : !(v > lo))) {
    std::string bound = std::to_string(lo);
    bound.erase(bound.find_last_not_of('0') + 1);
    if (!bound.empty() && bound.back() == '.') bound.pop_back();
    throw ConfigError(require(node, key).where, std::string("expected a number ") + (inclusive ? ">= " : "> ") + bound +
                                                    " " + unit + ", got " + require(node, key).describe());
  }
  return v;
}

RatioCoupling::RatioCoupling(std::string name, ShaftId in, ShaftId out, BodyId box, const Vec3& axis_B, double ratio)
    : Constraint(std::move(name)),
      nodes_{NodeRef::shaft(in), NodeRef::shaft(out), NodeRef::body(box)},
      axis_B_(axis_B.normalized()),
      ratio_(ratio) {}

void RatioCoupling::evaluate(const KinematicsView&, ConstraintOutput& out) const {
  // columns: w_in, w_out, then the box's [v_W (3), omega_B (3)]
  out.J(0, 0) = ratio_;
  out.J(0, 1) = -1;
  for (int k = 0; k < 3; ++k) {
    out.J(0, 2 + k) = 0;
    out.J(0, 5 + k) = (1 - ratio_) * axis_B_[k];
  }
  out.value[0] = 0;
  out.rhs[0] = 0;
}

GearRatios read_gear_ratios(const ConfigValue& gear_box) {
  GearRatios g;
  const ConfigValue& fwd = require(gear_box, "Forward Gear Ratios");
  if (!fwd.is_array() || fwd.elements().empty())
    throw ConfigError(fwd.where, "expected an array of at least one gear ratio > 0, got " + fwd.describe());
  for (const ConfigValue& e : fwd.elements()) {
    if (!e.is_number() || !(e.number > 0) || !std::isfinite(e.number))
      throw ConfigError(e.where, "expected a forward gear ratio > 0 (output / input speed), got " + e.describe());
    g.forward.push_back(e.number);
  }
  const ConfigValue& rev = require(gear_box, "Reverse Gear Ratio");
  if (!rev.is_number() || !(rev.number < 0) || !std::isfinite(rev.number))
    throw ConfigError(rev.where, "expected a reverse gear ratio < 0 (output / input speed), got " + rev.describe());
  g.reverse = rev.number;
  return g;
}

int automatic_shift(const GearRatios& ratios, std::span<const double> down, std::span<const double> up, int gear,
                    double w, bool skip_hunting) {
  if (gear < 1 || gear > ratios.num_forward()) return gear;  // neutral and reverse stay
  const auto i = static_cast<std::size_t>(gear - 1);
  if (w > up[i] && gear < ratios.num_forward()) {
    const double w_new = w * ratios.forward[i] / ratios.forward[i + 1];
    if (!skip_hunting || w_new >= down[i + 1]) return gear + 1;
  } else if (w < down[i] && gear > 1) {
    const double w_new = w * ratios.forward[i] / ratios.forward[i - 1];
    if (!skip_hunting || w_new <= up[i - 1]) return gear - 1;
  }
  return gear;
}

}  // namespace motive::plugins::powertrain
