// Parsing of glslang's info log ("ERROR: 0:12: 'foo' : undeclared identifier").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "shadergrade/diagnostics.hpp"

namespace sg::glsl {

struct LogEntry {
  Severity severity = Severity::error;
  int line = 0;          // 0 when the message carries no source location
  bool located = false;  // the message had a "<string>:<line>:" location
  std::string message;   // glslang's words, continuation lines joined with single spaces
};

// Splits a glslang info log into messages. Drops the summary lines
// ("N compilation errors.  No code generated.", "'' : compilation terminated").
// Messages are made valid UTF-8 (bad bytes become "\xNN").
std::vector<LogEntry> parse_info_log(std::string_view log);

// Whether any of the messages is an error.
bool has_error(const std::vector<LogEntry>& log);

}  // namespace sg::glsl
