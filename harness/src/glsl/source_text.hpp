// Byte-level preparation of a student's shader text, the #version check, and
// a light tokeniser that finds where a name is declared (glslang's linker
// objects carry no source line).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "shadergrade/diagnostics.hpp"
#include "shadergrade/glsl.hpp"

namespace sg::glsl {

// Sources larger than this are refused before glslang sees them.
inline constexpr std::size_t kMaxSourceBytes = kMaxShaderSourceBytes;

// The text glslang compiles, and what was wrong with the bytes of the file.
struct PreparedSource {
  std::string text;        // BOM removed, CRLF and lone CR turned into LF, NUL into space
  Diagnostics issues;      // addressed to the student's path
  bool compilable = true;  // false: empty, UTF-16, binary or too large; glslang is skipped
};

PreparedSource prepare_source(const std::string& path, std::string_view raw);

// Where the #version directive is and what it says.
struct VersionDirective {
  bool found = false;   // the first thing in the file (after comments) is #version
  int line = 0;         // of the directive, or of the first token when not found
  std::string number;   // as written, e.g. "330"
  std::string profile;  // as written: "", "core", "compatibility", "es", ...
};

VersionDirective find_version(std::string_view text);

// Errors for a missing or wrong #version, at its line.
Diagnostics check_version(const std::string& path, std::string_view text,
                          const ValidationOptions& options);

// What the student must write, e.g. "#version 330 core".
std::string expected_version_line(const ValidationOptions& options);

struct Token {
  std::string_view text;
  int line = 0;
  int column = 0;
  int brace_depth = 0;  // of the token itself
};

// The tokens of a source with comments and preprocessor lines removed.
class SourceIndex {
 public:
  explicit SourceIndex(std::string_view text);

  // Place of the global declaration of `name` whose statement contains one of
  // `storage` ("uniform", "in", "out", ...); a use at global scope or anywhere
  // when there is no such declaration; {0, 0} when the name does not occur.
  struct Place {
    int line = 0;
    int column = 0;
  };
  Place find_declaration(std::string_view name, const std::vector<std::string_view>& storage) const;
  Place find_identifier(std::string_view name) const;

 private:
  std::string text_;  // the tokens' views point into this copy
  std::vector<Token> tokens_;
};

// Replaces bytes that are not valid UTF-8 by "\xNN", so messages stay printable.
std::string sanitize_utf8(std::string_view s);

}  // namespace sg::glsl
