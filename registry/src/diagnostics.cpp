#include "motive/registry/diagnostics.h"

#include <algorithm>

namespace motive {

std::string Diagnostic::to_string() const {
  std::string s;
  if (severity == Severity::Warning) s += "warning: ";
  if (where.has_file() || where.has_pointer()) s += where.to_string() + ": ";
  s += message;
  if (!context.empty()) s += " [" + context + "]";
  return s;
}

void Diagnostics::error(const SourceLocation& where, std::string message, std::string context) {
  items_.push_back({Severity::Error, where, std::move(message), std::move(context)});
}

void Diagnostics::warning(const SourceLocation& where, std::string message, std::string context) {
  items_.push_back({Severity::Warning, where, std::move(message), std::move(context)});
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

int Diagnostics::num_errors() const {
  return static_cast<int>(std::count_if(items_.begin(), items_.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

int Diagnostics::num_warnings() const { return static_cast<int>(items_.size()) - num_errors(); }

std::string Diagnostics::to_string() const {
  std::string s;
  for (const Diagnostic& d : items_) s += d.to_string() + "\n";
  return s;
}

bool Diagnostics::contains(const std::string& text) const {
  return std::any_of(items_.begin(), items_.end(),
                     [&](const Diagnostic& d) { return d.to_string().find(text) != std::string::npos; });
}

ConfigErrors::ConfigErrors(Diagnostics d) : std::runtime_error(d.to_string()), diagnostics_(std::move(d)) {}

}  // namespace motive
