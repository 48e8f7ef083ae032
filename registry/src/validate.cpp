#include "motive/registry/validate.h"

#include "motive/plugin_api/params.h"
#include "motive/registry/text.h"

#include <cmath>
#include <cstdio>

namespace motive {

namespace {

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

class Validator {
 public:
  Validator(const std::string& context, const ValidationOptions& options, Diagnostics& d)
      : context_(context), options_(options), d_(d) {}

  void object(const ConfigValue& v, std::span<const motive_param> params, bool root) {
    if (!v.is_object()) {
      d_.error(v.where, "expected an object, got " + v.describe(), context_);
      return;
    }
    // required keys present
    for (const motive_param& p : params)
      if ((p.flags & MOTIVE_PARAM_REQUIRED) && !v.find(p.key))
        d_.error(v.where,
                 "missing required key \"" + std::string(p.key) + "\" (" + describe_expected(p) + ": " +
                     p.meaning + ")",
                 context_);
    // each key known and well-formed
    std::vector<std::string> known;
    for (const motive_param& p : params) known.emplace_back(p.key);
    for (const auto& [key, child] : v.members()) {
      const motive_param* p = find(params, key);
      if (p) {
        value(child, *p);
        continue;
      }
      if (root && (key == "Name" || key == "Type" || key == "Template")) continue;
      std::string message = "unknown key \"" + key + "\"";
      const auto near = closest_names(key, known, 1);
      if (!near.empty()) message += " (did you mean \"" + near.front() + "\"?)";
      if (options_.strict)
        d_.error(child.where, message, context_);
      else
        d_.warning(child.where, message + "; ignored", context_);
    }
  }

 private:
  static const motive_param* find(std::span<const motive_param> params, const std::string& key) {
    for (const motive_param& p : params)
      if (key == p.key) return &p;
    return nullptr;
  }

  void wrong(const ConfigValue& v, const motive_param& p) {
    d_.error(v.where, "expected " + describe_expected(p) + ", got " + v.describe(), context_);
  }

  bool in_range(double x, const motive_param& p) const {
    if (!std::isfinite(x)) return false;
    if (p.flags & MOTIVE_PARAM_HAS_MIN) {
      if ((p.flags & MOTIVE_PARAM_EXCLUSIVE_MIN) ? !(x > p.min) : !(x >= p.min)) return false;
    }
    if (p.flags & MOTIVE_PARAM_HAS_MAX) {
      if ((p.flags & MOTIVE_PARAM_EXCLUSIVE_MAX) ? !(x < p.max) : !(x <= p.max)) return false;
    }
    return true;
  }

  // An array of n numbers each within the range.
  bool numbers(const ConfigValue& v, std::size_t n, const motive_param& p, bool check_range) const {
    if (!v.is_array() || (n && v.elements().size() != n)) return false;
    for (const ConfigValue& e : v.elements())
      if (!e.is_number() || (check_range && !in_range(e.number, p))) return false;
    return true;
  }

  void value(const ConfigValue& v, const motive_param& p) {
    switch (p.type) {
      case MOTIVE_PARAM_NUMBER:
        if (!v.is_number() || !in_range(v.number, p)) wrong(v, p);
        break;
      case MOTIVE_PARAM_INTEGER:
        if (!v.is_number() || v.number != std::floor(v.number) || !in_range(v.number, p)) wrong(v, p);
        break;
      case MOTIVE_PARAM_BOOLEAN:
        if (!v.is_boolean()) wrong(v, p);
        break;
      case MOTIVE_PARAM_VECTOR3:
        if (!numbers(v, 3, p, true)) wrong(v, p);
        break;
      case MOTIVE_PARAM_QUATERNION: {
        bool ok = numbers(v, 4, p, false);
        if (ok) {
          double n2 = 0;
          for (const ConfigValue& e : v.elements()) n2 += e.number * e.number;
          ok = n2 > 1e-24 && std::isfinite(n2);
        }
        if (!ok) wrong(v, p);
        break;
      }
      case MOTIVE_PARAM_TABLE: table(v, p); break;
      case MOTIVE_PARAM_STRING:
        if (!v.is_string()) wrong(v, p);
        break;
      case MOTIVE_PARAM_FILE:
        if (!v.is_string()) {
          wrong(v, p);
        } else if (options_.data) {
          std::vector<std::filesystem::path> searched;
          if (!options_.data->resolve(v.string(), options_.referring_dir, &searched)) {
            std::string folders;
            for (const auto& s : searched) folders += (folders.empty() ? "" : ", ") + s.generic_string();
            d_.error(v.where, "cannot find the file \"" + v.string() + "\" (searched " + folders + ")", context_);
          }
        }
        break;
      case MOTIVE_PARAM_OBJECT: object(v, children_of(p), false); break;
      case MOTIVE_PARAM_ARRAY:
        if (!v.is_array()) {
          wrong(v, p);
        } else if (p.num_children) {
          for (const ConfigValue& e : v.elements()) object(e, children_of(p), false);
        } else {
          for (const ConfigValue& e : v.elements())
            if (!e.is_number() || !in_range(e.number, p)) wrong(e, p);
        }
        break;
      case MOTIVE_PARAM_ANY: break;
      default: d_.error(v.where, "the template declares an unknown parameter type", context_);
    }
  }

  void table(const ConfigValue& v, const motive_param& p) {
    if (!v.is_array() || v.elements().empty()) return wrong(v, p);
    double last_x = -INFINITY;
    for (const ConfigValue& row : v.elements()) {
      if (!numbers(row, 2, p, false)) return wrong(row, p);
      const double x = row.elements()[0].number;
      if (!(x > last_x)) {
        d_.error(row.where, "expected x strictly increasing in " + describe_expected(p) + ", got " +
                                row.describe() + " after x = " + format_number(last_x),
                 context_);
        return;
      }
      last_x = x;
    }
  }

  const std::string& context_;
  const ValidationOptions& options_;
  Diagnostics& d_;
};

}  // namespace

void validate_parameters(const ConfigValue& node, std::span<const motive_param> params,
                         const std::string& context, const ValidationOptions& options,
                         Diagnostics& diagnostics) {
  Validator(context, options, diagnostics).object(node, params, true);
}

}  // namespace motive
