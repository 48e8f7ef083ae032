#include "config_problems.h"

#include <cmath>
#include <sstream>

namespace motive::plugins::tire_common {

void ConfigProblems::add(const SourceLocation& where, const std::string& what) {
  lines_.push_back(where.to_string() + ": " + what + context_);
  if (!first_) first_ = where;
}

void ConfigProblems::missing(const ConfigValue& node, const std::string& key, const std::string& expected) {
  add(node.where, "missing required key \"" + key + "\": expected " + expected);
}

void ConfigProblems::throw_if_any() const {
  if (lines_.empty()) return;
  // ConfigError puts the first location in front itself
  std::ostringstream text;
  text << lines_[0].substr(first_->to_string().size() + 2);
  for (std::size_t i = 1; i < lines_.size(); ++i) text << "\n" << lines_[i];
  throw ConfigError(*first_, text.str());
}

std::optional<double> number_at(const ConfigValue& node, const std::string& key, bool required, double lo,
                                bool exclusive, const std::string& expected, ConfigProblems& p) {
  const ConfigValue* v = node.find(key);
  if (!v) {
    if (required) p.missing(node, key, expected);
    return std::nullopt;
  }
  if (!v->is_number() || !std::isfinite(v->number) || (exclusive ? v->number <= lo : v->number < lo)) {
    p.add(v->where, "expected " + expected + ", got " + v->describe());
    return std::nullopt;
  }
  return v->number;
}

std::optional<double> nonnegative_at(const ConfigValue& node, const std::string& key, bool required, bool strict,
                                     const std::string& unit, ConfigProblems& p) {
  const std::string expected = std::string("a number ") + (strict ? "> 0" : ">= 0") + (unit.empty() ? "" : " " + unit);
  return number_at(node, key, required, 0, strict, expected, p);
}

const ConfigValue* object_at(const ConfigValue& node, const std::string& key, ConfigProblems& p) {
  const ConfigValue* v = node.find(key);
  if (!v) p.missing(node, key, "an object");
  else if (!v->is_object()) p.add(v->where, "expected an object, got " + v->describe());
  return v && v->is_object() ? v : nullptr;
}

void pair_at(const ConfigValue& node, const std::string& key, const std::string& unit, double (&out)[2],
             ConfigProblems& p) {
  const std::string expected = "two numbers > 0" + (unit.empty() ? "" : " " + unit) + " [at Fz_nom, at 2 Fz_nom]";
  const ConfigValue* v = node.find(key);
  if (!v) return p.missing(node, key, expected);
  bool ok = v->is_array() && v->elements().size() == 2;
  for (std::size_t i = 0; ok && i < 2; ++i)
    ok = v->elements()[i].is_number() && std::isfinite(v->elements()[i].number) && v->elements()[i].number > 0;
  if (!ok) return p.add(v->where, "expected " + expected + ", got " + v->describe());
  out[0] = v->elements()[0].number;
  out[1] = v->elements()[1].number;
}

void inertia_at(const ConfigValue& node, const std::string& key, Vec3& out, ConfigProblems& p) {
  const ConfigValue* in = node.find(key);
  bool ok = in && in->is_array() && in->elements().size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) ok = in->elements()[i].is_number() && in->elements()[i].number > 0;
  if (!in) p.missing(node, key, "three numbers > 0 kg m^2");
  else if (!ok) p.add(in->where, "expected three numbers > 0 kg m^2, got " + in->describe());
  else out = Vec3(in->elements()[0].number, in->elements()[1].number, in->elements()[2].number);
}

void spring_curve_at(const ConfigValue& curve, std::vector<std::pair<double, double>>& out, ConfigProblems& p) {
  bool ok = curve.is_array() && curve.elements().size() >= 2;
  double last_d = -1, last_f = -1;
  for (const ConfigValue& row : curve.elements()) {
    if (!ok) break;
    ok = row.is_array() && row.elements().size() == 2 && row.elements()[0].is_number() && row.elements()[1].is_number();
    if (!ok) break;
    const double d = row.elements()[0].number, f = row.elements()[1].number;
    ok = d >= 0 && d > last_d && f >= 0 && f >= last_f;
    last_d = d, last_f = f;
    out.emplace_back(d, f);
  }
  if (!ok || !(last_f > 0)) {
    out.clear();
    p.add(curve.where, "expected a table [[deflection m, force N], ...] of at least two rows with increasing "
                       "deflection and non-decreasing force, got " + curve.to_json());
  }
}

}  // namespace motive::plugins::tire_common
