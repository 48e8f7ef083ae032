#include "text_table.h"

#include "motive/plugin_api/config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace motive::plugins::drivers {

TextTable read_text_table(const std::string& path, const std::string& display_name) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(display_name + ": cannot open the file");
  TextTable table;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::istringstream fields(text);
    TextRow row;
    row.line = line;
    for (std::string f; fields >> f;) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (end != f.c_str() + f.size() || errno == ERANGE || !std::isfinite(v))
        throw std::runtime_error(display_name + ":" + std::to_string(line) + ": expected a number, got \"" + f + "\"");
      row.values.push_back(v);
    }
    if (!row.values.empty()) table.rows.push_back(std::move(row));
  }
  return table;
}

std::string resolve_data_file(const std::string& name, const std::vector<std::string>& folders) {
  if (std::string found = find_data_file(name, folders); !found.empty()) return found;
  if (std::filesystem::path(name).is_absolute()) throw std::runtime_error("cannot find the file \"" + name + "\"");
  std::string searched;
  for (const std::string& f : folders) searched += (searched.empty() ? "" : ", ") + f;
  throw std::runtime_error("cannot find the file \"" + name + "\" (searched " + searched + ")");
}

}  // namespace motive::plugins::drivers
