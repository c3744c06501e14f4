#include "shadergrade/glsl.hpp"

#include <algorithm>
#include <cctype>
#include <mutex>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

#include "glsl/glslang_driver.hpp"
#include "glsl/info_log.hpp"
#include "glsl/interface_check.hpp"
#include "glsl/source_text.hpp"
#include "shadergrade/lang.hpp"

namespace sg {

namespace {

// A file of garbage can make glslang report an error per token; past this
// many a student gains nothing from more.
constexpr std::size_t kMaxMessagesPerFile = 200;

constexpr ShaderStage kAllStages[] = {ShaderStage::vertex,          ShaderStage::fragment,
                                      ShaderStage::geometry,        ShaderStage::tess_control,
                                      ShaderStage::tess_evaluation, ShaderStage::compute};

// What glslang assumes for a stage without #version.
int default_version(const ValidationOptions& options) {
  return options.required_version == 0 ? kDefaultGlslVersion : options.required_version;
}

std::string_view line_text(std::string_view text, int line) {
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string_view::npos) return {};
    ++start;
  }
  const std::size_t end = text.find('\n', start);
  return text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
}

bool is_ident(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// glslang gives lines only; its messages start with the offending token in
// quotes ("'foo' : undeclared identifier"), so find that token on the line.
int guess_column(std::string_view text, int line, std::string_view message) {
  if (line <= 0 || message.size() < 3 || message[0] != '\'') return 0;
  const std::size_t close = message.find('\'', 1);
  if (close == std::string_view::npos || close == 1) return 0;
  const std::string_view token = message.substr(1, close - 1);
  const std::string_view src = line_text(text, line);
  const bool word = is_ident(token.front());
  for (std::size_t pos = src.find(token); pos != std::string_view::npos;
       pos = src.find(token, pos + 1)) {
    const bool left_ok = pos == 0 || !word || !is_ident(src[pos - 1]);
    const bool right_ok =
        pos + token.size() >= src.size() || !word || !is_ident(src[pos + token.size()]);
    if (left_ok && right_ok) return static_cast<int>(pos) + 1;
  }
  return 0;
}

// glslang shows every non-ASCII byte in code as byte 0x80, once per byte:
// name the real character once per line instead.
constexpr std::string_view kNonAsciiToken = "'\\x80' : unexpected token";

Diagnostic non_ascii_error(const std::string& path, std::string_view text, int line) {
  const std::string_view src = line_text(text, line);
  std::size_t pos = 0;
  while (pos < src.size() && static_cast<unsigned char>(src[pos]) < 0x80) ++pos;
  std::size_t end = pos;
  while (end < src.size() && static_cast<unsigned char>(src[end]) >= 0x80) ++end;
  const std::string shown = glsl::sanitize_utf8(src.substr(pos, end - pos));
  const int column = pos < src.size() ? static_cast<int>(pos) + 1 : 0;
  return lang::message(Severity::error, path, line, "glsl.non_ascii", {{"characters", shown}},
                       column);
}

void add_compile_log(Diagnostics& out, const std::string& path, std::string_view text,
                     const std::vector<glsl::LogEntry>& log) {
  std::size_t shown = 0;
  std::size_t left_out = 0;
  int non_ascii_line = -1;
  for (const glsl::LogEntry& e : log) {
    if (shown >= kMaxMessagesPerFile) {
      ++left_out;
      continue;
    }
    if (e.message == kNonAsciiToken && e.located) {
      if (e.line != non_ascii_line) out.add(non_ascii_error(path, text, e.line)), ++shown;
      non_ascii_line = e.line;
      continue;
    }
    out.add({e.severity, path, e.line, guess_column(text, e.line, e.message), e.message});
    ++shown;
    if (e.message.find("syntax error") != std::string::npos) {
      out.add(lang::message(Severity::note, path, e.line, "glsl.stops_at_syntax_error"));
    } else if (e.message.find("memory exhausted") != std::string::npos) {
      out.add(lang::message(Severity::note, path, e.line, "glsl.nests_too_deeply_to_parse"));
    }
  }
  if (left_out > 0) {
    out.add(lang::message(Severity::note, path, 0, "glsl.more_messages",
                          {{"count", std::to_string(left_out)}}));
  }
}

struct PreparedStage {
  const ShaderSource* source = nullptr;
  ShaderStage stage = ShaderStage::vertex;
  glsl::PreparedSource prepared;
  Diagnostics diagnostics;  // bytes and #version
};

PreparedStage prepare(const ShaderSource& source, ShaderStage stage,
                      const ValidationOptions& options) {
  PreparedStage p;
  p.source = &source;
  p.stage = stage;
  p.prepared = glsl::prepare_source(source.path, source.text);
  p.diagnostics.append(p.prepared.issues);
  // Without a required version, glslang itself judges the file's #version.
  if (p.prepared.compilable && options.required_version != 0) {
    p.diagnostics.append(glsl::check_version(source.path, p.prepared.text, options));
  }
  return p;
}

void add_internal_error(Diagnostics& out, const std::string& what) {
  out.add(lang::message(Severity::error, "", 0, "glsl.internal_error", {{"what", what}}));
}

// An error at the largest local array when the shader's local arrays hold
// more than the harness accepts; returns whether they fit.
bool report_private_storage(Diagnostics& out, const PreparedStage& p,
                            const glsl::StageFacts& facts) {
  long long total = 0;
  const glsl::PrivateArray* largest = nullptr;
  for (const glsl::PrivateArray& a : facts.private_arrays) {
    total = std::min(total + a.components, 1LL << 50);  // each is at most 2^40
    if (largest == nullptr || a.components > largest->components) largest = &a;
  }
  if (largest == nullptr || total <= kMaxPrivateComponents) return true;
  std::string what = "'" + largest->name + "' is a large array: " +
                     std::to_string(largest->components) + " values";
  if (total != largest->components) {
    what += ", and the local arrays of this " + std::string(stage_noun(p.stage)) + " hold " +
            std::to_string(total) + " in all";
  }
  out.error(p.source->path, largest->line,
            what + ". The renderer keeps local arrays for every pixel it shades at once, so "
                   "the harness accepts at most " +
                std::to_string(kMaxPrivateComponents) +
                " values (16 KiB) in a shader's local arrays: make the array smaller, or "
                "compute its values where they are needed");
  return false;
}

// Turns one stage's compile outcome into diagnostics; returns whether it
// compiled as the course requires (glslang accepted it and bytes and
// #version are right).
bool report_stage(Diagnostics& out, const PreparedStage& p, const glsl::StageFacts& facts) {
  out.append(p.diagnostics);
  if (!p.prepared.compilable) return false;
  add_compile_log(out, p.source->path, p.prepared.text, facts.log);
  for (int line : facts.endless_loops) {
    // Compilers may take such a loop as never reached, or hang on it; either
    // way the code after it means nothing.
    out.add(lang::message(Severity::warning, p.source->path, line, "glsl.endless_loop"));
  }
  for (const glsl::RunawayLoop& loop : facts.runaway_loops) {
    // Once entered it never ends: the driver hangs on it, or stops it after
    // so many iterations (llvmpipe: 65535 per loop) and draws whatever the
    // loop left behind, seconds later.
    out.add(lang::message(Severity::warning, p.source->path, loop.line, "glsl.runaway_loop",
                          {{"counter", loop.counter},
                           {"condition", loop.condition},
                           {"step", loop.step}}));
  }
  if (facts.compiled && facts.max_depth > kMaxSyntaxDepth) {
    // glslang copes; the GL driver's compiler recurses once per level and
    // runs out of stack (Mesa 22 crashes on a sum of some 15000 terms), so
    // such a shader would crash the grader instead of getting a verdict.
    out.add(lang::message(Severity::error, p.source->path, facts.deepest_line,
                          facts.depth_is_lower_bound ? "glsl.nests_deeper_than" : "glsl.nests",
                          {{"depth", std::to_string(facts.max_depth)},
                           {"limit", std::to_string(kMaxSyntaxDepth)}}));
    return false;
  }
  if (facts.compiled && !report_private_storage(out, p, facts)) return false;
  if (!facts.compiled) {
    if (!glsl::has_error(facts.log)) {
      out.error(p.source->path, 0,
                std::string("glslang rejected the ") + stage_noun(p.stage) +
                    " without saying why; a shader too large or too deeply nested for the "
                    "memory the grader may use ends this way");
    }
  }
  return facts.compiled && !p.diagnostics.has_errors();
}

// The link of one stage alone only has messages without a line ("Linking
// fragment stage: Missing entry point: ..."): they are about the whole file.
void add_stage_link_log(Diagnostics& out, const ShaderSource& source,
                        const glsl::StageFacts& facts) {
  for (const glsl::LogEntry& e : facts.link_log)
    out.add({e.severity, source.path, e.line, 0, e.message});
  if (!facts.linked_alone && !glsl::has_error(facts.link_log)) {
    out.error(source.path, 0,
              std::string("glslang could not link the ") + stage_noun(source.stage) +
                  " and gave no reason");
  }
}

}  // namespace

const char* stage_noun(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::vertex:
      return "vertex shader";
    case ShaderStage::fragment:
      return "fragment shader";
    case ShaderStage::geometry:
      return "geometry shader";
    case ShaderStage::tess_control:
      return "tessellation control shader";
    case ShaderStage::tess_evaluation:
      return "tessellation evaluation shader";
    case ShaderStage::compute:
      return "compute shader";
  }
  return "shader";
}

const char* stage_short_name(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::vertex:
      return "vert";
    case ShaderStage::fragment:
      return "frag";
    case ShaderStage::geometry:
      return "geom";
    case ShaderStage::tess_control:
      return "tesc";
    case ShaderStage::tess_evaluation:
      return "tese";
    case ShaderStage::compute:
      return "comp";
  }
  return "";
}

std::optional<ShaderStage> stage_from_short_name(std::string_view name) {
  for (ShaderStage stage : kAllStages) {
    if (name == stage_short_name(stage)) return stage;
  }
  return std::nullopt;
}

std::optional<ShaderStage> stage_from_path(std::string_view path) {
  const std::size_t slash = path.find_last_of('/');
  std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
  if (name.ends_with(".glsl")) name.remove_suffix(5);
  const std::size_t dot = name.rfind('.');
  if (dot == std::string_view::npos || dot == 0) return std::nullopt;
  const std::string_view ext = name.substr(dot + 1);
  if (ext == "vs") return ShaderStage::vertex;
  if (ext == "fs") return ShaderStage::fragment;
  if (ext == "gs") return ShaderStage::geometry;
  return stage_from_short_name(ext);
}

ValidationResult validate_program(const ShaderSource& vertex, const ShaderSource& fragment,
                                  const ShaderInterface& contract,
                                  const ValidationOptions& options) {
  ValidationResult result;
  const PreparedStage vs = prepare(vertex, ShaderStage::vertex, options);
  const PreparedStage fs = prepare(fragment, ShaderStage::fragment, options);

  glsl::ProgramFacts facts;
  if (vs.prepared.compilable && fs.prepared.compilable) {
    facts = glsl::compile_and_link(vs.prepared.text, fs.prepared.text, default_version(options));
  } else if (vs.prepared.compilable) {
    facts.vertex = glsl::compile_stage(ShaderStage::vertex, vs.prepared.text,
                                       default_version(options), &facts.internal_error);
  } else if (fs.prepared.compilable) {
    facts.fragment = glsl::compile_stage(ShaderStage::fragment, fs.prepared.text,
                                         default_version(options), &facts.internal_error);
  }

  Diagnostics& d = result.diagnostics;
  const bool vs_ok = report_stage(d, vs, facts.vertex);
  const bool fs_ok = report_stage(d, fs, facts.fragment);
  result.compiled = vs_ok && fs_ok;
  if (facts.internal_error) add_internal_error(d, *facts.internal_error);

  const glsl::SourceIndex vs_index(vs.prepared.text);
  const glsl::SourceIndex fs_index(fs.prepared.text);
  const glsl::StageView vs_view{facts.vertex, vertex.path, vs_index, "vertex shader"};
  const glsl::StageView fs_view{facts.fragment, fragment.path, fs_index, "fragment shader"};

  if (facts.link_attempted) {
    result.linked = facts.linked;
    d.append(glsl::address_link_log(facts.link_log, vs_view, fs_view));
    if (!facts.linked && facts.link_log.empty()) {
      d.error(fragment.path, 0, "glslang could not link the program and gave no reason");
    }
  }

  // The interface of every stage that compiled, so that a student sees all
  // problems at once. Declarations are taken from the AST, not from reflection,
  // because the contract forbids unknown or mistyped uniforms even when unused.
  Diagnostics interface;
  if (facts.vertex.compiled) {
    interface.append(glsl::check_attributes(vs_view, contract));
    interface.append(glsl::check_uniforms(vs_view, contract));
  }
  if (facts.fragment.compiled) {
    interface.append(glsl::check_uniforms(fs_view, contract));
    interface.append(glsl::check_outputs(fs_view, contract));
  }
  // A stage that failed to compile still gets its uniforms checked, from the
  // declarations glslang parsed: `uniform vec4 uKd;` is often the very cause
  // of the compile error beside it.
  if (!facts.vertex.compiled) interface.append(glsl::check_uniforms(vs_view, contract));
  if (!facts.fragment.compiled) interface.append(glsl::check_uniforms(fs_view, contract));
  if (facts.vertex.compiled && facts.fragment.compiled) {
    interface.append(glsl::check_varyings(vs_view, fs_view));
  }
  if (facts.vertex.compiled && facts.vertex.used.count("gl_Position") == 0) {
    interface.warning(vertex.path, 0,
                      "the vertex shader never writes gl_Position, so nothing is drawn: assign it "
                      "in main(), the clip-space position: projection * view * model * "
                      "vec4(position, 1.0)");
  }
  result.interface_ok = facts.vertex.compiled && facts.fragment.compiled && !interface.has_errors();
  d.append(interface);

  if (result.linked) result.program = std::move(facts.reflection);
  return result;
}

std::optional<std::string> plain_version_line(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a byte-order mark
  const glsl::VersionDirective v = glsl::find_version(text);
  const bool three_digits =
      v.number.size() == 3 && std::all_of(v.number.begin(), v.number.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
      });
  const bool plain_profile = v.profile.empty() || v.profile == "core" ||
                             v.profile == "compatibility" || v.profile == "es";
  if (!v.found || !three_digits || !plain_profile) return std::nullopt;
  return v.number + (v.profile.empty() ? "" : " " + v.profile);
}

void warm_up_validation(const std::string& shader_text) {
  const auto version = plain_version_line(shader_text);
  if (!version) return;
  static std::mutex mutex;
  static std::set<std::string> warmed;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!warmed.insert(*version).second) return;
  }
  const std::string head = "#version " + *version + "\n";
  // Empty stages compile under every version and profile; the result is
  // not looked at, only the built-in declarations it leaves made.
  (void)glsl::compile_and_link(head + "void main() {}\n", head + "void main() {}\n", 110);
}

Diagnostics validate_stage(const ShaderSource& source, const ValidationOptions& options) {
  const PreparedStage p = prepare(source, source.stage, options);
  glsl::StageFacts facts;
  std::optional<std::string> internal_error;
  if (p.prepared.compilable) {
    facts = glsl::compile_stage(source.stage, p.prepared.text, default_version(options),
                                &internal_error, /*link_alone=*/true);
  }
  Diagnostics d;
  if (report_stage(d, p, facts)) add_stage_link_log(d, source, facts);
  if (internal_error) add_internal_error(d, *internal_error);
  return d;
}

}  // namespace sg
