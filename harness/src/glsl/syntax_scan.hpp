// What the checks need to know of a shader's syntax that glslang's public
// API does not tell: every global declaration, used or not, with its
// qualifiers; which names the code refers to; how deep the syntax tree
// goes; which loops cannot end; how much private (local) storage the shader
// keeps. It reads the preprocessed text (glslang's own preprocessor output,
// whose lines match the source's), so macros and #if are already resolved.
//
// A scanner, not a compiler: glslang decides whether the shader is valid.
// On text glslang rejects it still finds what it can, because a mistyped
// declaration is often the cause of the error beside it, and it never fails.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "shadergrade/glsl.hpp"

namespace sg::glsl {

enum class StorageKind { uniform, uniform_block, input, output };

// A global variable as declared, used or not.
struct DeclaredVariable {
  std::string name;  // an interface block's instance name, or its block name when it has none
  std::string type;  // GLSL spelling: "vec3", "mat4", "sampler2D", "float[4]", a block's name
  StorageKind kind = StorageKind::uniform;
  int location = -1;          // explicit layout(location = N), else -1
  std::string interpolation;  // "flat", "noperspective", "smooth", or "" (none written)
  bool builtin = false;       // gl_*
  int line = 0;               // of the declared name
  // Interface blocks only: the block's name (which GLSL matches across
  // stages, whatever the instance is called), its members as declared, in
  // one line ("vec3 position; vec3 normal;"), and the members' names.
  std::string block;
  std::string members;
  std::vector<std::string> member_names;
};

// An array in private storage: a local array, or a global one that is no
// uniform, input or output.
struct PrivateArray {
  std::string name;
  int line = 0;
  long long components = 0;  // scalar components, all elements together
};

// A loop that runs away from its bound (see SyntaxFacts::runaway_loops).
struct RunawayLoop {
  int line = 0;
  std::string counter;    // "i"
  std::string condition;  // "i < 8"
  std::string step;       // "i--"
};

struct SyntaxFacts {
  std::vector<DeclaredVariable> globals;
  // Names referred to in code (function bodies and initialisers), block
  // members and swizzles included, with the line of the first reference.
  std::map<std::string, int> used;
  // How deep the syntax tree goes, counted as glslang's tree nests
  // operators, calls, declarations, blocks and loops, and the line of the
  // deepest of them.
  int max_depth = 0;
  int deepest_line = 0;
  bool depth_is_lower_bound = false;  // the scan stopped descending there
  // Lines of loops that cannot end: no condition (or the constant true) and
  // no break, return or discard in the body.
  std::vector<int> endless_loops;
  // `for` loops whose counter moves away from its bound, or not at all
  // (`i < n` with `i--` or `i += 0`), and which nothing in the body leaves
  // or changes the counter of: once entered they never end.
  std::vector<RunawayLoop> runaway_loops;
  std::vector<PrivateArray> private_arrays;  // with a size the scanner could work out
};

// Scans preprocessed GLSL of one stage (the stage decides what `varying`
// means). Never throws; on malformed text it returns what it found.
SyntaxFacts scan_syntax(std::string_view text, ShaderStage stage);

}  // namespace sg::glsl
