#include "glsl/glslang_driver.hpp"

#include <glslang/Include/Types.h>
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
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

std::string to_std(const glslang::TString& s) { return std::string(s.c_str(), s.size()); }

std::string scalar_prefix(glslang::TBasicType t) {
  switch (t) {
    case glslang::EbtDouble:
      return "d";
    case glslang::EbtInt:
      return "i";
    case glslang::EbtUint:
      return "u";
    case glslang::EbtBool:
      return "b";
    default:
      return "";
  }
}

// The type as a student writes it.
std::string spell_type(const glslang::TType& type) {
  std::string s;
  const glslang::TBasicType basic = type.getBasicType();
  if (basic == glslang::EbtSampler) {
    s = to_std(type.getSampler().getString());
  } else if (basic == glslang::EbtStruct || basic == glslang::EbtBlock) {
    s = to_std(type.getTypeName());
  } else if (type.isMatrix()) {
    s = scalar_prefix(basic) + "mat" + std::to_string(type.getMatrixCols());
    if (type.getMatrixRows() != type.getMatrixCols()) {
      s += 'x';
      s += std::to_string(type.getMatrixRows());
    }
  } else if (type.isVector()) {
    s = scalar_prefix(basic) + "vec" + std::to_string(type.getVectorSize());
  } else {
    s = type.getBasicTypeString().c_str();
  }
  if (type.isArray() && type.getArraySizes() != nullptr) {
    const glslang::TArraySizes& sizes = *type.getArraySizes();
    for (int d = 0; d < sizes.getNumDims(); ++d) {
      const int n = sizes.getDimSize(d);
      s += '[';
      if (n > 0) s += std::to_string(n);
      s += ']';
    }
  }
  return s;
}

std::string interpolation_of(const glslang::TQualifier& q) {
  if (q.flat) return "flat";
  if (q.nopersp) return "noperspective";
  return "";
}

int location_of(const glslang::TQualifier& q) {
  return q.hasLocation() ? static_cast<int>(q.layoutLocation) : -1;
}

// Walks one stage's AST: global declarations from the linker objects (which
// hold every global, used or not) and the first reference to each name.
class FactCollector : public glslang::TIntermTraverser {
 public:
  explicit FactCollector(StageFacts& facts) : facts_(facts) {}

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    note_depth(*node);
    if (node->getOp() != glslang::EOpLinkerObjects) return true;
    for (TIntermNode* child : node->getSequence()) {
      if (const glslang::TIntermSymbol* symbol = child->getAsSymbolNode()) declare(*symbol);
    }
    return false;
  }

  void visitSymbol(glslang::TIntermSymbol* symbol) override {
    use(to_std(symbol->getName()), symbol->getLoc().line);
  }

  bool visitLoop(glslang::TVisit, glslang::TIntermLoop* node) override {
    note_depth(*node);
    if (always_true(node->getTest()) && !can_leave(node->getBody())) {
      facts_.endless_loops.push_back(node->getLoc().line);
    }
    return true;
  }

  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* node) override {
    note_depth(*node);
    return true;
  }

  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    note_depth(*node);
    // A member of a block (gl_PerVertex.gl_Position, an anonymous uniform block)
    // is reached as block[index].
    if (node->getOp() == glslang::EOpIndexDirectStruct && node->getLeft() != nullptr &&
        node->getRight() != nullptr) {
      const glslang::TType& block = node->getLeft()->getType();
      const glslang::TIntermConstantUnion* index = node->getRight()->getAsConstantUnion();
      if (block.isStruct() && index != nullptr && !index->getConstArray().empty()) {
        const int i = index->getConstArray()[0].getIConst();
        const glslang::TTypeList& members = *block.getStruct();
        if (i >= 0 && static_cast<std::size_t>(i) < members.size()) {
          use(to_std(members[static_cast<std::size_t>(i)].type->getFieldName()),
              node->getLoc().line);
        }
      }
    }
    return true;
  }

 private:
  // `for (;;)` has no test; `while (true)` a constant one.
  static bool always_true(const glslang::TIntermTyped* test) {
    if (test == nullptr) return true;
    const glslang::TIntermConstantUnion* constant = test->getAsConstantUnion();
    return constant != nullptr && constant->getConstArray().size() == 1 &&
           constant->getConstArray()[0].getType() == glslang::EbtBool &&
           constant->getConstArray()[0].getBConst();
  }

  // Whether the body holds a break, return or discard anywhere. A break of
  // an inner loop counts too: a missed warning is better than a false one.
  static bool can_leave(TIntermNode* body) {
    struct ExitFinder : glslang::TIntermTraverser {
      bool found = false;
      bool visitBranch(glslang::TVisit, glslang::TIntermBranch* branch) override {
        const glslang::TOperator op = branch->getFlowOp();
        found = found || op == glslang::EOpBreak || op == glslang::EOpReturn ||
                op == glslang::EOpKill || op == glslang::EOpTerminateInvocation;
        return !found;
      }
    } finder;
    if (body != nullptr) body->traverse(&finder);
    return finder.found;
  }

  // The deepest node so far and its line (`depth` counts its ancestors).
  void note_depth(const TIntermNode& node) {
    if (depth + 1 <= facts_.max_depth) return;
    facts_.max_depth = depth + 1;
    facts_.deepest_line = node.getLoc().line;
  }

  void use(std::string name, int line) {
    auto [it, inserted] = facts_.used.emplace(std::move(name), line);
    if (!inserted && it->second == 0) it->second = line;
  }

  void declare(const glslang::TIntermSymbol& symbol) {
    const glslang::TType& type = symbol.getType();
    const glslang::TQualifier& q = type.getQualifier();
    DeclaredVariable v;
    switch (q.storage) {
      case glslang::EvqUniform:
        v.kind = type.getBasicType() == glslang::EbtBlock ? StorageKind::uniform_block
                                                          : StorageKind::uniform;
        break;
      case glslang::EvqVaryingIn:
        v.kind = StorageKind::input;
        break;
      case glslang::EvqVaryingOut:
        v.kind = StorageKind::output;
        break;
      default:
        return;  // plain globals and constants are the shader's own business
    }
    v.type = spell_type(type);
    v.name =
        type.getBasicType() == glslang::EbtBlock && to_std(symbol.getName()).starts_with("anon@")
            ? v.type
            : to_std(symbol.getName());
    v.location = location_of(q);
    v.interpolation = interpolation_of(q);
    v.builtin =
        v.name.starts_with("gl_") || v.type.starts_with("gl_") || q.builtIn != glslang::EbvNone;
    facts_.globals.push_back(std::move(v));
  }

  StageFacts& facts_;
};

void collect_facts(const glslang::TShader& shader, StageFacts& facts) {
  const glslang::TIntermediate* intermediate = shader.getIntermediate();
  if (intermediate == nullptr || intermediate->getTreeRoot() == nullptr) return;
  FactCollector collector(facts);
  intermediate->getTreeRoot()->traverse(&collector);
}

// Reflection: what the linked program really uses.
InterfaceVariable reflected(const glslang::TObjectReflection& object) {
  InterfaceVariable v;
  v.name = object.name;
  const glslang::TType* type = object.getType();
  v.type = gl_type_name(object.glDefineType);
  if (type != nullptr) {
    if (v.type.empty()) {
      v.type = spell_type(*type);
    } else if (type->isArray()) {
      // The declared size; object.size only counts up to the last element used.
      const int declared = type->getOuterArraySize();
      v.type += '[';
      v.type += std::to_string(declared > 0 ? declared : object.size);
      v.type += ']';
    }
    v.location = location_of(type->getQualifier());
  }
  return v;
}

ReflectedProgram reflect(glslang::TProgram& program) {
  ReflectedProgram out;
  if (!program.buildReflection(EShReflectionDefault)) return out;
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    InterfaceVariable v = reflected(program.getUniform(i));
    v.location = -1;  // GLSL 3.30 uniforms have no explicit locations
    out.uniforms.push_back(std::move(v));
  }
  for (int i = 0; i < program.getNumPipeInputs(); ++i) {
    InterfaceVariable v = reflected(program.getPipeInput(i));
    if (!v.name.starts_with("gl_")) out.attributes.push_back(std::move(v));
  }
  for (int i = 0; i < program.getNumPipeOutputs(); ++i) {
    InterfaceVariable v = reflected(program.getPipeOutput(i));
    if (!v.name.starts_with("gl_")) out.outputs.push_back(std::move(v));
  }
  return out;
}

// Parses one stage into `shader` and records the log and facts.
void parse_into(glslang::TShader& shader, const std::string& text, int default_version,
                StageFacts& facts) {
  const char* strings[] = {text.c_str()};
  const int lengths[] = {static_cast<int>(text.size())};
  shader.setStringsWithLengths(strings, lengths, 1);
  facts.compiled =
      shader.parse(GetDefaultResources(), default_version, default_profile(default_version),
                   /*forceDefaultVersionAndProfile=*/false,
                   /*forwardCompatible=*/false, kMessages);
  facts.log = parse_info_log(shader.getInfoLog());
  // Declarations parsed before an error are kept too: a mistyped uniform
  // often causes the compile error the student is looking at.
  collect_facts(shader, facts);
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
      parse_into(shader, text, default_version, facts);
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
      parse_into(vertex, vertex_text, default_version, facts.vertex);
      parse_into(fragment, fragment_text, default_version, facts.fragment);
      if (!facts.vertex.compiled || !facts.fragment.compiled) return;
      glslang::TProgram program;
      program.addShader(&vertex);
      program.addShader(&fragment);
      facts.link_attempted = true;
      facts.linked = program.link(kMessages);
      facts.link_log = parse_info_log(program.getInfoLog());
      if (facts.linked) facts.reflection = reflect(program);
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
