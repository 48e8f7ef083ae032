// A number in an error message: six significant digits.
#pragma once

#include <sstream>
#include <string>

namespace motive::detail {

inline std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace motive::detail
