#include "glsl/glslang_driver.hpp"

// glslang's public API only: since glslang 13 its other headers are not
// installed.
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <pthread.h>

#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <utility>

namespace sg::glsl {

namespace {

// glslang recurses once per nesting level of an expression; "a + a + ... + a"
// in a 1 MB file nests 500 000 deep and needs about 128 MB of stack, far more
// than a default thread has. The stack is reserved, not committed.
constexpr std::size_t kLargeStackBytes = std::size_t{1} << 30;

// Kept process-wide: glslang::FinalizeProcess is never called, because later
// validations in the same process would then fail.
void initialize_glslang_once() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

struct ThreadCall {
  const std::function<void()>* fn = nullptr;
  std::exception_ptr error;
};

void* thread_entry(void* arg) {
  auto* call = static_cast<ThreadCall*>(arg);
  try {
    (*call->fn)();
  } catch (...) {
    call->error = std::current_exception();
  }
  return nullptr;
}

// Runs `fn` on a thread with a large stack and waits for it; runs it here if
// no such thread can be made. Rethrows what `fn` threw.
void run_with_large_stack(const std::function<void()>& fn) {
  ThreadCall call;
  call.fn = &fn;
  bool ran = false;
  for (std::size_t size = kLargeStackBytes; size >= (std::size_t{64} << 20) && !ran; size /= 4) {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) break;
    pthread_t thread;
    if (pthread_attr_setstacksize(&attr, size) == 0 &&
        pthread_create(&thread, &attr, thread_entry, &call) == 0) {
      pthread_join(thread, nullptr);
      ran = true;
    }
    pthread_attr_destroy(&attr);
  }
  if (!ran) thread_entry(&call);
  if (call.error) std::rethrow_exception(call.error);
}

EShLanguage to_glslang(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::vertex:
      return EShLangVertex;
    case ShaderStage::fragment:
      return EShLangFragment;
    case ShaderStage::geometry:
      return EShLangGeometry;
    case ShaderStage::tess_control:
      return EShLangTessControl;
    case ShaderStage::tess_evaluation:
      return EShLangTessEvaluation;
    case ShaderStage::compute:
      return EShLangCompute;
  }
  return EShLangVertex;
}

// The profile glslang assumes with the default version: core from 1.50 on,
// where profiles begin; none before (1.10 has none, and 1.00 is ES).
EProfile default_profile(int default_version) {
  return default_version >= 150 ? ECoreProfile : ENoProfile;
}

constexpr auto kMessages = static_cast<EShMessages>(EShMsgDefault | EShMsgCascadingErrors);

// The text after glslang's preprocessor (macros expanded, #if resolved, the
// lines kept), for the syntax scan; the text itself when preprocessing
// fails, whose errors the parse reports anyway.
std::string preprocessed(EShLanguage language, const std::string& text, int default_version) {
  glslang::TShader shader(language);
  const char* strings[] = {text.c_str()};
  const int lengths[] = {static_cast<int>(text.size())};
  shader.setStringsWithLengths(strings, lengths, 1);
  glslang::TShader::ForbidIncluder includer;
  std::string out;
  const bool ok =
      shader.preprocess(GetDefaultResources(), default_version, default_profile(default_version),
                        /*forceDefaultVersionAndProfile=*/false,
                        /*forwardCompatible=*/false, kMessages, &out, includer);
  return ok ? out : text;
}

// What the syntax scan found, into the stage's facts.
void add_syntax_facts(StageFacts& facts, SyntaxFacts syntax) {
  facts.globals = std::move(syntax.globals);
  facts.used = std::move(syntax.used);
  facts.max_depth = syntax.max_depth;
  facts.deepest_line = syntax.deepest_line;
  facts.depth_is_lower_bound = syntax.depth_is_lower_bound;
  facts.endless_loops = std::move(syntax.endless_loops);
  facts.runaway_loops = std::move(syntax.runaway_loops);
  facts.private_arrays = std::move(syntax.private_arrays);
}

const DeclaredVariable* declared(const StageFacts& facts, std::string_view name) {
  const std::string_view base = name.substr(0, name.find('['));
  for (const DeclaredVariable& v : facts.globals)
    if (v.name == base) return &v;
  return nullptr;
}

// Reflection: what the linked program really uses. Its public record has a
// name and a GL type; the declared spelling (an array's size, a struct's
// name) and the location come from the declaration.
InterfaceVariable reflected(const glslang::TObjectReflection& object,
                            const DeclaredVariable* declaration) {
  InterfaceVariable v;
  v.name = object.name;
  v.type = gl_type_name(object.glDefineType);
  if (declaration != nullptr) {
    const std::size_t bracket = declaration->type.find('[');
    if (v.type.empty()) {
      v.type = declaration->type;
    } else if (bracket != std::string::npos && v.name.find('.') == std::string::npos) {
      v.type += declaration->type.substr(bracket);
    }
    v.location = declaration->location;
  }
  return v;
}

ReflectedProgram reflect(glslang::TProgram& program, const StageFacts& vertex,
                         const StageFacts& fragment) {
  ReflectedProgram out;
  if (!program.buildReflection(EShReflectionDefault)) return out;
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    const glslang::TObjectReflection& u = program.getUniform(i);
    const DeclaredVariable* d = declared(vertex, u.name);
    if (d == nullptr) d = declared(fragment, u.name);
    InterfaceVariable v = reflected(u, d);
    v.location = -1;  // GLSL 3.30 uniforms have no explicit locations
    out.uniforms.push_back(std::move(v));
  }
  for (int i = 0; i < program.getNumPipeInputs(); ++i) {
    const glslang::TObjectReflection& a = program.getPipeInput(i);
    InterfaceVariable v = reflected(a, declared(vertex, a.name));
    if (!v.name.starts_with("gl_")) out.attributes.push_back(std::move(v));
  }
  for (int i = 0; i < program.getNumPipeOutputs(); ++i) {
    const glslang::TObjectReflection& o = program.getPipeOutput(i);
    InterfaceVariable v = reflected(o, declared(fragment, o.name));
    if (!v.name.starts_with("gl_")) out.outputs.push_back(std::move(v));
  }
  return out;
}

// Parses one stage into `shader` and records the log and facts.
void parse_into(glslang::TShader& shader, const std::string& text, int default_version,
                ShaderStage stage, StageFacts& facts) {
  // Declarations are scanned whether or not the stage compiles: a mistyped
  // uniform often causes the compile error the student is looking at.
  add_syntax_facts(facts,
                   scan_syntax(preprocessed(to_glslang(stage), text, default_version), stage));
  const char* strings[] = {text.c_str()};
  const int lengths[] = {static_cast<int>(text.size())};
  shader.setStringsWithLengths(strings, lengths, 1);
  facts.compiled =
      shader.parse(GetDefaultResources(), default_version, default_profile(default_version),
                   /*forceDefaultVersionAndProfile=*/false,
                   /*forwardCompatible=*/false, kMessages);
  facts.log = parse_info_log(shader.getInfoLog());
}

std::string describe(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::bad_alloc&) {
    return "glslang ran out of memory";
  } catch (const std::exception& e) {
    return std::string("glslang failed: ") + e.what();
  } catch (...) {
    return "glslang failed with an unknown exception";
  }
}

}  // namespace

StageFacts compile_stage(ShaderStage stage, const std::string& text, int default_version,
                         std::optional<std::string>* internal_error, bool link_alone) {
  StageFacts facts;
  try {
    initialize_glslang_once();
    run_with_large_stack([&] {
      glslang::TShader shader(to_glslang(stage));
      parse_into(shader, text, default_version, stage, facts);
      if (!link_alone || !facts.compiled) return;
      glslang::TProgram program;  // destroyed before the shader
      program.addShader(&shader);
      facts.linked_alone = program.link(kMessages);
      facts.link_log = parse_info_log(program.getInfoLog());
    });
  } catch (...) {
    facts.compiled = false;
    if (internal_error != nullptr) *internal_error = describe(std::current_exception());
  }
  return facts;
}

ProgramFacts compile_and_link(const std::string& vertex_text, const std::string& fragment_text,
                              int default_version) {
  ProgramFacts facts;
  try {
    initialize_glslang_once();
    run_with_large_stack([&] {
      // Declared in this order so that the program is destroyed before its shaders.
      glslang::TShader vertex(EShLangVertex);
      glslang::TShader fragment(EShLangFragment);
      parse_into(vertex, vertex_text, default_version, ShaderStage::vertex, facts.vertex);
      parse_into(fragment, fragment_text, default_version, ShaderStage::fragment, facts.fragment);
      if (!facts.vertex.compiled || !facts.fragment.compiled) return;
      glslang::TProgram program;
      program.addShader(&vertex);
      program.addShader(&fragment);
      facts.link_attempted = true;
      facts.linked = program.link(kMessages);
      facts.link_log = parse_info_log(program.getInfoLog());
      if (facts.linked) facts.reflection = reflect(program, facts.vertex, facts.fragment);
    });
  } catch (...) {
    facts.linked = false;
    facts.internal_error = describe(std::current_exception());
  }
  return facts;
}

std::string gl_type_name(int gl_type) {
  switch (gl_type) {
    case 0x1406:
      return "float";
    case 0x8B50:
      return "vec2";
    case 0x8B51:
      return "vec3";
    case 0x8B52:
      return "vec4";
    case 0x140A:
      return "double";
    case 0x8FFC:
      return "dvec2";
    case 0x8FFD:
      return "dvec3";
    case 0x8FFE:
      return "dvec4";
    case 0x1404:
      return "int";
    case 0x8B53:
      return "ivec2";
    case 0x8B54:
      return "ivec3";
    case 0x8B55:
      return "ivec4";
    case 0x1405:
      return "uint";
    case 0x8DC6:
      return "uvec2";
    case 0x8DC7:
      return "uvec3";
    case 0x8DC8:
      return "uvec4";
    case 0x8B56:
      return "bool";
    case 0x8B57:
      return "bvec2";
    case 0x8B58:
      return "bvec3";
    case 0x8B59:
      return "bvec4";
    case 0x8B5A:
      return "mat2";
    case 0x8B5B:
      return "mat3";
    case 0x8B5C:
      return "mat4";
    case 0x8B65:
      return "mat2x3";
    case 0x8B66:
      return "mat2x4";
    case 0x8B67:
      return "mat3x2";
    case 0x8B68:
      return "mat3x4";
    case 0x8B69:
      return "mat4x2";
    case 0x8B6A:
      return "mat4x3";
    case 0x8F46:
      return "dmat2";
    case 0x8F47:
      return "dmat3";
    case 0x8F48:
      return "dmat4";
    case 0x8B5D:
      return "sampler1D";
    case 0x8B5E:
      return "sampler2D";
    case 0x8B5F:
      return "sampler3D";
    case 0x8B60:
      return "samplerCube";
    case 0x8B61:
      return "sampler1DShadow";
    case 0x8B62:
      return "sampler2DShadow";
    case 0x8B63:
      return "sampler2DRect";
    case 0x8B64:
      return "sampler2DRectShadow";
    case 0x8DC0:
      return "sampler1DArray";
    case 0x8DC1:
      return "sampler2DArray";
    case 0x8DC2:
      return "samplerBuffer";
    case 0x8DC3:
      return "sampler1DArrayShadow";
    case 0x8DC4:
      return "sampler2DArrayShadow";
    case 0x8DC5:
      return "samplerCubeShadow";
    case 0x9108:
      return "sampler2DMS";
    case 0x910B:
      return "sampler2DMSArray";
    case 0x8DC9:
      return "isampler1D";
    case 0x8DCA:
      return "isampler2D";
    case 0x8DCB:
      return "isampler3D";
    case 0x8DCC:
      return "isamplerCube";
    case 0x8DCD:
      return "isampler2DRect";
    case 0x8DCE:
      return "isampler1DArray";
    case 0x8DCF:
      return "isampler2DArray";
    case 0x8DD0:
      return "isamplerBuffer";
    case 0x9109:
      return "isampler2DMS";
    case 0x910C:
      return "isampler2DMSArray";
    case 0x8DD1:
      return "usampler1D";
    case 0x8DD2:
      return "usampler2D";
    case 0x8DD3:
      return "usampler3D";
    case 0x8DD4:
      return "usamplerCube";
    case 0x8DD5:
      return "usampler2DRect";
    case 0x8DD6:
      return "usampler1DArray";
    case 0x8DD7:
      return "usampler2DArray";
    case 0x8DD8:
      return "usamplerBuffer";
    case 0x910A:
      return "usampler2DMS";
    case 0x910D:
      return "usampler2DMSArray";
    default:
      return "";
  }
}

}  // namespace sg::glsl
