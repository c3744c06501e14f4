// Messages with a place: every error the harness reports says which file and
// line it is about, so that a student or tutor can act on it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sg {

enum class Severity { note, warning, error };

// "note", "warning", "error".
const char* severity_name(Severity s);

// One message about one place. `file` is the path as the user should see it.
struct Diagnostic {
  Diagnostic(Severity severity_ = Severity::error, std::string file_ = {}, int line_ = 0,
             int column_ = 0, std::string message_ = {})
      : severity(severity_),
        file(std::move(file_)),
        line(line_),
        column(column_),
        message(std::move(message_)) {}

  Severity severity = Severity::error;
  std::string file;  // empty when the message is not about a file
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
  std::string message;
  // For a message of the harness's own: its key in the message catalogues
  // and its slots' values, so that a report in another language can say it
  // there (lang::in_language). Empty for a compiler's message, which every
  // report shows as the compiler wrote it.
  std::string key;
  std::vector<std::pair<std::string, std::string>> slots;

  // "file:line:col", omitting the parts that are unknown; "" without a file.
  std::string location() const;
  // "file:line:col: error: message", omitting the parts that are unknown.
  std::string to_string() const;
};

// An ordered list of diagnostics; library code returns these instead of printing.
class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void error(std::string file, int line, std::string message, int column = 0);
  void warning(std::string file, int line, std::string message, int column = 0);
  void note(std::string file, int line, std::string message, int column = 0);
  void append(const Diagnostics& other);

  bool has_errors() const;
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  auto begin() const { return items_.begin(); }
  auto end() const { return items_.end(); }

  // One diagnostic per line, each formatted with Diagnostic::to_string().
  std::string to_string() const;

 private:
  std::vector<Diagnostic> items_;
};

// A value or the diagnostics that explain why there is none. Warnings may
// accompany a value.
template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Diagnostics diagnostics) : diagnostics_(std::move(diagnostics)) {}  // NOLINT
  Result(T value, Diagnostics warnings)
      : value_(std::move(value)), diagnostics_(std::move(warnings)) {}

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  T& value() { return *value_; }
  const T& value() const { return *value_; }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() { return *value_; }
  const T& operator*() const { return *value_; }
  const Diagnostics& diagnostics() const { return diagnostics_; }
  Diagnostics& diagnostics() { return diagnostics_; }

 private:
  std::optional<T> value_;
  Diagnostics diagnostics_;
};

// A failed Result carrying a single error.
Diagnostics single_error(std::string file, int line, std::string message);

}  // namespace sg
