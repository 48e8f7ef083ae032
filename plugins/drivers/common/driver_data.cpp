#include "driver_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "text_table.h"

namespace motive::plugins::drivers {

namespace {

DriverInputs lerp(const DriverInputs& a, const DriverInputs& b, double s) {
  const auto l = [s](double x, double y) { return x + s * (y - x); };
  DriverInputs u{l(a.steering, b.steering), l(a.throttle, b.throttle), l(a.braking, b.braking), l(a.clutch, b.clutch)};
  u.gear = a.gear;  // held from the earlier record
  return u;
}

}  // namespace

DriverInputs DriverData::at(double time) const {
  if (time <= records.front().time) return records.front().inputs;
  if (time >= records.back().time) return records.back().inputs;
  // the first record after `time`
  const auto next = std::upper_bound(records.begin(), records.end(), time,
                                     [](double t, const DriverRecord& r) { return t < r.time; });
  const DriverRecord& b = *next;
  const DriverRecord& a = *(next - 1);
  return lerp(a.inputs, b.inputs, (time - a.time) / (b.time - a.time));
}

DriverData read_driver_data(const std::string& path, const std::string& display_name) {
  const TextTable table = read_text_table(path, display_name);
  const auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error(display_name + ":" + std::to_string(line) + ": " + what);
  };
  if (table.rows.empty())
    fail(0, "no records: expected lines of \"time steering throttle braking [clutch [gear]]\"");
  DriverData data;
  const std::size_t columns = table.rows.front().values.size();
  for (const TextRow& row : table.rows) {
    const std::size_t n = row.values.size();
    if (n < 4 || n > 6)
      fail(row.line,
           "expected 4 to 6 numbers (time steering throttle braking [clutch [gear]]), got " + std::to_string(n));
    if (n != columns)
      fail(row.line, "expected " + std::to_string(columns) + " numbers as on line " +
                         std::to_string(table.rows.front().line) + ", got " + std::to_string(n));
    DriverRecord r;
    r.time = row.values[0];
    r.inputs.steering = row.values[1];
    r.inputs.throttle = row.values[2];
    r.inputs.braking = row.values[3];
    r.inputs.clutch = n >= 5 ? row.values[4] : 0;
    if (n == 6) {
      const double g = row.values[5];
      if (!(g >= -1) || g != std::floor(g) || g > 1000)
        fail(row.line, "gear " + std::to_string(g) + " is not a gear: expected an integer >= -1 (-1 reverse, 0 neutral)");
      r.inputs.gear = static_cast<int>(g);
    }
    if (!data.records.empty() && !(r.time > data.records.back().time))
      fail(row.line, "time " + std::to_string(r.time) + " s is not after the previous line's " +
                         std::to_string(data.records.back().time) + " s (time must increase strictly)");
    const auto range = [&](double v, double lo, const char* what) {
      if (v < lo || v > 1)
        fail(row.line, std::string(what) + " " + std::to_string(v) + " out of [" + (lo < 0 ? "-1" : "0") + ", 1]");
    };
    range(r.inputs.steering, -1, "steering");
    range(r.inputs.throttle, 0, "throttle");
    range(r.inputs.braking, 0, "braking");
    range(r.inputs.clutch, 0, "clutch");
    data.records.push_back(r);
  }
  return data;
}

}  // namespace motive::plugins::drivers
