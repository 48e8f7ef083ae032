#include "tir_params.h"

#include "tir_file.h"

#include <cctype>
#include <sstream>

namespace motive::plugins::tire_common {

std::optional<TireSide> tire_side_named(std::string text) {
  for (char& ch : text) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (text == "LEFT") return TireSide::Left;
  if (text == "RIGHT") return TireSide::Right;
  if (text == "UNKNOWN") return TireSide::Unknown;
  return std::nullopt;
}

bool turn_slip_key(const std::string& k) {
  return k.size() >= 5 && (k[0] == 'P' || k[0] == 'Q') && std::isupper(static_cast<unsigned char>(k[1])) &&
         std::isupper(static_cast<unsigned char>(k[2])) && k[3] == 'P' && std::isdigit(static_cast<unsigned char>(k[4]));
}

void TirProblems::throw_if_any(const SourceLocation* where) const {
  if (lines.empty()) return;
  std::ostringstream out;
  for (std::size_t i = 0; i < lines.size(); ++i) out << (i ? "\n" : "") << lines[i];
  if (!where) throw TirError(out.str());
  throw ConfigError(*where, out.str());
}

}  // namespace motive::plugins::tire_common
