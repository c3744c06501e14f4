#include "shadergrade/diagnostics.hpp"

namespace sg {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::note:
      return "note";
    case Severity::warning:
      return "warning";
    case Severity::error:
      return "error";
  }
  return "error";
}

std::string Diagnostic::location() const {
  std::string out = file;
  if (!file.empty() && line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  return out;
}

std::string Diagnostic::to_string() const {
  std::string out = location();
  if (!out.empty()) out += ": ";
  out += severity_name(severity);
  out += ": ";
  out += message;
  return out;
}

void Diagnostics::error(std::string file, int line, std::string message, int column) {
  items_.push_back({Severity::error, std::move(file), line, column, std::move(message)});
}
void Diagnostics::warning(std::string file, int line, std::string message, int column) {
  items_.push_back({Severity::warning, std::move(file), line, column, std::move(message)});
}
void Diagnostics::note(std::string file, int line, std::string message, int column) {
  items_.push_back({Severity::note, std::move(file), line, column, std::move(message)});
}
void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool Diagnostics::has_errors() const {
  for (const auto& d : items_)
    if (d.severity == Severity::error) return true;
  return false;
}

std::string Diagnostics::to_string() const {
  std::string out;
  for (const auto& d : items_) out += d.to_string() + '\n';
  return out;
}

Diagnostics single_error(std::string file, int line, std::string message) {
  Diagnostics d;
  d.error(std::move(file), line, std::move(message));
  return d;
}

}  // namespace sg
