// Validation of student shaders with glslang, before anything is rendered:
// compile each stage, link, and check the interface against the sheet's contract.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shadergrade/diagnostics.hpp"

namespace sg {

// Graded tasks use vertex and fragment shaders; `shadergrade validate` checks
// any stage glslang knows.
enum class ShaderStage { vertex, fragment, geometry, tess_control, tess_evaluation, compute };

// "vertex shader", "tessellation control shader", ...
const char* stage_noun(ShaderStage stage);

// glslang's short names: "vert", "frag", "geom", "tesc", "tese", "comp".
const char* stage_short_name(ShaderStage stage);
std::optional<ShaderStage> stage_from_short_name(std::string_view name);

// The stage a file's name gives: glslang's extensions (.vert .frag .geom
// .tesc .tese .comp), also .vs .fs .gs, and a second extension before
// .glsl ("blur.frag.glsl"). None for any other name.
std::optional<ShaderStage> stage_from_path(std::string_view path);

// The largest shader source accepted; a bigger file is refused unread.
inline constexpr std::size_t kMaxShaderSourceBytes = 2u << 20;

// The deepest syntax tree accepted (an expression of 1000 terms in a row, or
// blocks and calls 1000 deep). Real shaders stay below 100; a GPU driver's
// compiler, which recurses on the tree, crashes at some 15000.
inline constexpr int kMaxSyntaxDepth = 1000;

// The most scalar values a shader may keep in local (private) arrays, all
// of them together: 4096, 16 KiB of 32-bit values. llvmpipe's cost grows
// with the array (some 2 s of CPU for a task's five scenes at 4000 values,
// 10 s at 16000), and LLVM needs gigabytes to compile an array of millions,
// which then ends as a crash or an out-of-memory error depending on the
// machine. Real shaders' kernels and sample tables hold a few hundred.
inline constexpr long long kMaxPrivateComponents = 4096;

struct ShaderSource {
  ShaderStage stage = ShaderStage::vertex;
  std::string path;  // as the student should see it, e.g. "student/sheet1/phong.frag"
  std::string text;
};

// A GLSL type as written in source: "float", "vec3", "mat4", "sampler2D" ...
struct InterfaceVariable {
  std::string name;
  std::string type;
  int location = -1;  // for attributes and outputs; -1 when not fixed
};

// What a program may and must declare (from the sheet spec).
struct ShaderInterface {
  std::vector<InterfaceVariable> attributes;  // vertex inputs; a program may use a subset
  std::vector<InterfaceVariable> uniforms;    // a program may declare any subset
  std::vector<InterfaceVariable> outputs;     // fragment outputs; all required
};

// What the linked program actually uses, from glslang's reflection.
struct ReflectedProgram {
  std::vector<InterfaceVariable> attributes;
  std::vector<InterfaceVariable> uniforms;
  std::vector<InterfaceVariable> outputs;
};

// The version every stage assumes when it has no #version: GLSL 1.10, as
// the GL specification and `glslangValidator -d` have it.
inline constexpr int kDefaultGlslVersion = 110;

struct ValidationOptions {
  // Every stage must say "#version <this> core". 0: any version glslang
  // accepts, as the file's own #version says (kDefaultGlslVersion without
  // one; "100", "300 es" ... select OpenGL ES); the profile is then the
  // file's too.
  int required_version = 330;
  bool require_core_profile = true;  // only with a required_version
};

struct ValidationResult {
  Diagnostics diagnostics;   // errors and warnings, addressed to the student's files
  ReflectedProgram program;  // filled when compile and link succeed
  bool compiled = false;     // every stage compiled
  bool linked = false;       // the program linked
  bool interface_ok = false;
  bool ok() const { return compiled && linked && interface_ok; }
};

// Compiles, links and checks one program. Reports every error of every stage
// (not only the first), each with the student's path and line, and a sentence
// saying what to change for each interface violation.
ValidationResult validate_program(const ShaderSource& vertex, const ShaderSource& fragment,
                                  const ShaderInterface& contract,
                                  const ValidationOptions& options = {});

// glslang makes the built-in declarations of a GLSL version, profile and
// stage the first time a shader needs them (some 40 ms for a vertex and a
// fragment stage of one version), and copies them for every later shader.
// This makes them for the `#version` line of `shader_text` (nothing when it
// has none, or one that is not a plain "NNN [core|compatibility|es]") by
// compiling empty shaders of that version, so that the first validation of
// a check need not: a check runs it beside the GL context's creation, a
// server before it forks. Safe to call from any thread, and again.
void warm_up_validation(const std::string& shader_text);

// The version of `text`'s #version directive as "NNN" or "NNN profile", or
// nothing: the directive the validation finds first in the file (after
// blanks and comments), where it is a plain "#version NNN
// [core|compatibility|es]".
std::optional<std::string> plain_version_line(std::string_view text);

// Compiles a single stage and links it as a program of that stage alone, as
// `glslangValidator -l` does: a missing main() or a geometry shader without
// its primitive layouts is an error. No interface check.
Diagnostics validate_stage(const ShaderSource& source, const ValidationOptions& options = {});

}  // namespace sg
