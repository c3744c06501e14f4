#include "shadergrade/glsl.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace sg {
namespace {

constexpr const char* kVertPath = "student/sheet1/phong.vert";
constexpr const char* kFragPath = "student/sheet1/phong.frag";

ShaderInterface sheet1_contract() {
  ShaderInterface c;
  c.attributes = {{"aPosition", "vec3", 0}, {"aNormal", "vec3", 1}, {"aTexCoord", "vec2", 2}};
  c.outputs = {{"fragColor", "vec4", 0}};
  c.uniforms = {{"uModel", "mat4", -1},
                {"uView", "mat4", -1},
                {"uProjection", "mat4", -1},
                {"uNormalMatrix", "mat3", -1},
                {"uCameraPos", "vec3", -1},
                {"uLightPos", "vec3", -1},
                {"uLightColor", "vec3", -1},
                {"uAmbient", "vec3", -1},
                {"uKd", "vec3", -1},
                {"uKs", "vec3", -1},
                {"uShininess", "float", -1},
                {"uNormalMap", "sampler2D", -1},
                {"uAlbedoMap", "sampler2D", -1},
                {"uGamma", "float", -1}};
  return c;
}

std::string read_data(const std::string& name) {
  std::ifstream in(std::string(SHADERGRADE_SOURCE_DIR) + "/tests/data/glsl/" + name,
                   std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ShaderSource vert(std::string text, std::string path = kVertPath) {
  return {ShaderStage::vertex, std::move(path), std::move(text)};
}
ShaderSource frag(std::string text, std::string path = kFragPath) {
  return {ShaderStage::fragment, std::move(path), std::move(text)};
}

const std::string& phong_vert() {
  static const std::string s = read_data("phong.vert");
  return s;
}
const std::string& phong_frag() {
  static const std::string s = read_data("phong.frag");
  return s;
}

ValidationResult validate(const std::string& v, const std::string& f) {
  return validate_program(vert(v), frag(f), sheet1_contract());
}

// Replaces the first occurrence of `from` (which must occur) by `to`.
std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << "test setup: '" << from << "' not found";
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

std::vector<Diagnostic> with_severity(const Diagnostics& d, Severity s) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& x : d)
    if (x.severity == s) out.push_back(x);
  return out;
}

std::vector<Diagnostic> containing(const Diagnostics& d, const std::string& text) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& x : d)
    if (x.message.find(text) != std::string::npos) out.push_back(x);
  return out;
}

// The single diagnostic whose message contains `text`.
Diagnostic the_one(const Diagnostics& d, const std::string& text) {
  const std::vector<Diagnostic> found = containing(d, text);
  EXPECT_EQ(found.size(), 1u) << "looking for '" << text << "' in:\n" << d.to_string();
  return found.empty() ? Diagnostic{} : found.front();
}

bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t n = b < 0x80             ? 1
                    : (b & 0xE0) == 0xC0 ? 2
                    : (b & 0xF0) == 0xE0 ? 3
                    : (b & 0xF8) == 0xF0 ? 4
                                         : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    i += n;
  }
  return true;
}

const InterfaceVariable* find_var(const std::vector<InterfaceVariable>& list,
                                  const std::string& name) {
  for (const InterfaceVariable& v : list)
    if (v.name == name) return &v;
  return nullptr;
}

// ---------------------------------------------------------------------------
// A correct program

TEST(ValidateProgram, ValidPhongPassesWithoutDiagnostics) {
  const ValidationResult r = validate(phong_vert(), phong_frag());
  EXPECT_TRUE(r.compiled);
  EXPECT_TRUE(r.linked);
  EXPECT_TRUE(r.interface_ok);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.to_string();
}

TEST(ValidateProgram, ReflectionListsUsedUniformsWithTheirTypes) {
  const ValidationResult r = validate(phong_vert(), phong_frag());
  ASSERT_TRUE(r.ok()) << r.diagnostics.to_string();
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"uModel", "mat4"},        {"uView", "mat4"},      {"uProjection", "mat4"},
      {"uNormalMatrix", "mat3"}, {"uCameraPos", "vec3"}, {"uLightPos", "vec3"},
      {"uLightColor", "vec3"},   {"uAmbient", "vec3"},   {"uKd", "vec3"},
      {"uKs", "vec3"},           {"uShininess", "float"}};
  EXPECT_EQ(r.program.uniforms.size(), expected.size());
  for (const auto& [name, type] : expected) {
    const InterfaceVariable* u = find_var(r.program.uniforms, name);
    ASSERT_NE(u, nullptr) << name;
    EXPECT_EQ(u->type, type) << name;
  }
  const InterfaceVariable* pos = find_var(r.program.attributes, "aPosition");
  const InterfaceVariable* nrm = find_var(r.program.attributes, "aNormal");
  ASSERT_NE(pos, nullptr);
  ASSERT_NE(nrm, nullptr);
  EXPECT_EQ(pos->type, "vec3");
  EXPECT_EQ(pos->location, 0);
  EXPECT_EQ(nrm->location, 1);
  for (const InterfaceVariable& a : r.program.attributes) EXPECT_FALSE(a.name.starts_with("gl_"));
  ASSERT_EQ(r.program.outputs.size(), 1u);
  EXPECT_EQ(r.program.outputs[0].name, "fragColor");
  EXPECT_EQ(r.program.outputs[0].type, "vec4");
  EXPECT_EQ(r.program.outputs[0].location, 0);
}

TEST(ValidateProgram, ReflectionNamesSamplerTypes) {
  const std::string f = replace(
      replace(phong_frag(), "uniform float uShininess;",
              "uniform float uShininess;\nuniform sampler2D uAlbedoMap;\nuniform float uGamma;"),
      "vec3 color = uAmbient * uKd",
      "vec3 kd = uKd * pow(texture(uAlbedoMap, vUv).rgb, vec3(uGamma));\n  vec3 color = uAmbient * "
      "kd");
  const ValidationResult r = validate(phong_vert(), f);
  ASSERT_TRUE(r.ok()) << r.diagnostics.to_string();
  const InterfaceVariable* albedo = find_var(r.program.uniforms, "uAlbedoMap");
  ASSERT_NE(albedo, nullptr);
  EXPECT_EQ(albedo->type, "sampler2D");
  const InterfaceVariable* gamma = find_var(r.program.uniforms, "uGamma");
  ASSERT_NE(gamma, nullptr);
  EXPECT_EQ(gamma->type, "float");
}

TEST(ValidateProgram, DeclaredButUnusedContractUniformIsFineAndNotReflected) {
  const std::string f = replace(phong_frag(), "uniform vec3 uKs;",
                                "uniform vec3 uKs;\nuniform sampler2D uNormalMap;");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.to_string();
  EXPECT_EQ(find_var(r.program.uniforms, "uNormalMap"), nullptr);
}

// ---------------------------------------------------------------------------
// Compile errors and warnings, re-addressed

TEST(ValidateProgram, ReportsEveryUndeclaredIdentifierAtItsLine) {
  const std::string f =
      "#version 330 core\n"                         // 1
      "layout(location = 0) out vec4 fragColor;\n"  // 2
      "void main() {\n"                             // 3
      "  vec3 a = vec3(1.0);\n"                     // 4
      "  vec3 b = a * foo;\n"                       // 5
      "  vec3 c = b;\n"                             // 6
      "  vec3 d = c;\n"                             // 7
      "  vec3 e = d;\n"                             // 8
      "  fragColor = vec4(e, bar);\n"               // 9
      "}\n";
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_FALSE(r.compiled);
  EXPECT_FALSE(r.ok());
  const std::vector<Diagnostic> undeclared = containing(r.diagnostics, "undeclared identifier");
  ASSERT_EQ(undeclared.size(), 2u) << r.diagnostics.to_string();
  EXPECT_EQ(undeclared[0].file, kFragPath);
  EXPECT_EQ(undeclared[0].line, 5);
  EXPECT_EQ(undeclared[0].severity, Severity::error);
  EXPECT_EQ(undeclared[0].message, "'foo' : undeclared identifier");
  EXPECT_EQ(undeclared[0].column, 16);
  EXPECT_EQ(undeclared[1].file, kFragPath);
  EXPECT_EQ(undeclared[1].line, 9);
  EXPECT_EQ(undeclared[1].message, "'bar' : undeclared identifier");
  for (const Diagnostic& e : with_severity(r.diagnostics, Severity::error)) {
    EXPECT_TRUE(e.line == 5 || e.line == 9) << e.to_string();
    EXPECT_EQ(e.message.find("compilation errors"), std::string::npos) << e.to_string();
    EXPECT_EQ(e.message.find("No code generated"), std::string::npos) << e.to_string();
  }
  // The vertex shader is fine: nothing about it.
  for (const Diagnostic& e : r.diagnostics) EXPECT_EQ(e.file, kFragPath) << e.to_string();
}

TEST(ValidateProgram, SyntaxErrorIsReportedAtItsLineWithANote) {
  const std::string f =
      replace(phong_frag(), "fragColor = vec4(color, 1.0);", "fragColor = vec4(color, 1.0));");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_FALSE(r.compiled);
  const Diagnostic e = the_one(r.diagnostics, "syntax error, unexpected");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.line, 26);
  const Diagnostic n = the_one(r.diagnostics, "stops at a syntax error");
  EXPECT_EQ(n.severity, Severity::note);
  EXPECT_EQ(n.line, 26);
}

TEST(ValidateProgram, WarningsAreReportedAndDoNotFail) {
  const std::string f = replace(phong_frag(), "#version 330 core\n",
                                "#version 330 core\n#extension GL_ARB_made_up : enable\n");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.diagnostics.to_string();
  const Diagnostic& w = r.diagnostics.items()[0];
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.file, kFragPath);
  EXPECT_EQ(w.line, 2);
  EXPECT_EQ(w.message, "'#extension' : extension not supported: GL_ARB_made_up");
}

TEST(ValidateProgram, DeprecatedQualifiersGiveWarnings) {
  const std::string v = replace(phong_vert(), "out vec3 vWorldPos;", "varying vec3 vWorldPos;");
  const ValidationResult r = validate(v, phong_frag());
  const Diagnostic w = the_one(r.diagnostics, "varying deprecated");
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.file, kVertPath);
  EXPECT_EQ(w.line, 12);
}

TEST(ValidateProgram, ErrorsInBothStagesAreAllReported) {
  const std::string v = replace(phong_vert(), "vUv = aTexCoord;", "vUv = aTexCord;");
  const std::string f =
      replace(phong_frag(), "vec3 N = normalize(vNormal);", "vec3 N = normalise(vNormal);");
  const ValidationResult r = validate(v, f);
  EXPECT_EQ(the_one(r.diagnostics, "'aTexCord'").file, kVertPath);
  EXPECT_EQ(the_one(r.diagnostics, "'aTexCord'").line, 20);
  EXPECT_EQ(the_one(r.diagnostics, "'normalise'").file, kFragPath);
  EXPECT_EQ(the_one(r.diagnostics, "'normalise'").line, 18);
}

TEST(ValidateProgram, AFloodOfErrorsIsCapped) {
  std::string f =
      "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nvoid main() {\n  float x = "
      "0.0;\n";
  for (int i = 0; i < 1000; ++i) f += "  x += undefined" + std::to_string(i) + ";\n";
  f += "  fragColor = vec4(x);\n}\n";
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_LE(r.diagnostics.size(), 202u);
  EXPECT_EQ(containing(r.diagnostics, "more messages about this file are not shown").size(), 1u);
}

// ---------------------------------------------------------------------------
// #version

TEST(Version, WrongNumberIsAnErrorThatSaysWhatToWrite) {
  const ValidationResult r =
      validate(phong_vert(), replace(phong_frag(), "#version 330 core", "#version 450"));
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.compiled);
  const Diagnostic e = the_one(r.diagnostics, "#version 450");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.line, 1);
  EXPECT_EQ(e.message,
            "the shader declares `#version 450`, but the harness compiles GLSL 3.30 core: write "
            "`#version 330 core`");
}

TEST(Version, EsIsRejected) {
  const ValidationResult r =
      validate(replace(phong_vert(), "#version 330 core", "#version 300 es"), phong_frag());
  EXPECT_FALSE(r.ok());
  const Diagnostic e = the_one(r.diagnostics, "`#version 300 es`");
  EXPECT_EQ(e.file, kVertPath);
  EXPECT_EQ(e.line, 1);
  EXPECT_NE(e.message.find("(OpenGL ES)"), std::string::npos);
  EXPECT_NE(e.message.find("write `#version 330 core`"), std::string::npos);
}

TEST(Version, MissingIsAnErrorAndTheRestStillCompilesAs330Core) {
  const ValidationResult r =
      validate(replace(phong_vert(), "#version 330 core\n", ""), phong_frag());
  EXPECT_FALSE(r.ok());
  const std::vector<Diagnostic> errors = with_severity(r.diagnostics, Severity::error);
  ASSERT_EQ(errors.size(), 1u) << r.diagnostics.to_string();
  EXPECT_EQ(errors[0].file, kVertPath);
  EXPECT_EQ(errors[0].line, 1);
  EXPECT_EQ(errors[0].message,
            "the shader must start with `#version 330 core` (only comments and blank lines may "
            "come before it): add `#version 330 core` as its first line");
  EXPECT_TRUE(r.linked);  // compiled with the default 330 core, so the rest is checked
}

TEST(Version, CompatibilityProfileIsRejected) {
  const ValidationResult r = validate(
      phong_vert(), replace(phong_frag(), "#version 330 core", "#version 330 compatibility"));
  const Diagnostic e = the_one(r.diagnostics, "compatibility");
  EXPECT_EQ(e.line, 1);
  EXPECT_NE(e.message.find("write `#version 330 core`"), std::string::npos);
  EXPECT_FALSE(r.ok());
}

TEST(Version, Plain330AndLeadingCommentsAreAccepted) {
  const std::string v = "// Student: Ada\n/* sheet 1\n   task phong */\n\n" +
                        replace(phong_vert(), "#version 330 core", "#version 330");
  const ValidationResult r = validate(v, phong_frag());
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.to_string();
}

TEST(Version, ErrorIsAtTheDirectivesLineAfterComments) {
  const std::string f =
      "// header\n\n" + replace(phong_frag(), "#version 330 core", "#version 410 core");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_EQ(the_one(r.diagnostics, "#version 410 core").line, 3);
}

// ---------------------------------------------------------------------------
// Uniforms against the contract

TEST(Uniforms, UnknownUniformGetsASuggestionAtItsDeclaration) {
  const std::string f = replace(phong_frag(), "uniform vec3 uLightPos;", "uniform vec3 uLight;");
  const std::string f2 =
      replace(f, "normalize(uLightPos - vWorldPos)", "normalize(uLight - vWorldPos)");
  const ValidationResult r = validate(phong_vert(), f2);
  EXPECT_TRUE(r.compiled);
  EXPECT_TRUE(r.linked);
  EXPECT_FALSE(r.interface_ok);
  const Diagnostic e = the_one(r.diagnostics, "'uLight'");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.line, 8);
  EXPECT_EQ(e.column, 14);
  EXPECT_EQ(e.message,
            "uniform 'uLight' is not part of the contract; the harness sets only uModel, uView, "
            "uProjection, uNormalMatrix, uCameraPos, uLightPos, uLightColor, uAmbient, uKd, uKs, "
            "uShininess, uNormalMap, uAlbedoMap, uGamma. Did you mean 'uLightPos'?");
}

TEST(Uniforms, UnknownUniformFarFromAnyNameGetsAdviceInstead) {
  const std::string f = replace(phong_frag(), "uniform float uShininess;",
                                "uniform float uShininess;\nuniform float uTime;");
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic e = the_one(r.diagnostics, "'uTime'");
  EXPECT_EQ(e.line, 14);
  EXPECT_EQ(e.message.find("Did you mean"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("Remove it"), std::string::npos) << e.message;
}

TEST(Uniforms, CaseMistakeIsSuggested) {
  const std::string v =
      replace(replace(phong_vert(), "uniform mat4 uModel;", "uniform mat4 umodel;"),
              "uModel * vec4", "umodel * vec4");
  const ValidationResult r = validate(v, phong_frag());
  const Diagnostic e = the_one(r.diagnostics, "'umodel'");
  EXPECT_EQ(e.file, kVertPath);
  EXPECT_EQ(e.line, 7);
  EXPECT_NE(e.message.find("Did you mean 'uModel'?"), std::string::npos) << e.message;
}

TEST(Uniforms, WrongTypeSaysWhatToWrite) {
  const std::string f = replace(replace(phong_frag(), "uniform vec3 uKd;", "uniform vec4 uKd;"),
                                "vec3 diffuse = uKd *", "vec3 diffuse = uKd.rgb *");
  const std::string f2 = replace(f, "uAmbient * uKd +", "uAmbient * uKd.rgb +");
  const ValidationResult r = validate(phong_vert(), f2);
  EXPECT_TRUE(r.compiled) << r.diagnostics.to_string();
  EXPECT_FALSE(r.ok());
  const Diagnostic e = the_one(r.diagnostics, "'uKd'");
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.line, 11);
  EXPECT_EQ(e.message,
            "uniform 'uKd' is declared as vec4 but the contract defines it as vec3: write "
            "`uniform vec3 uKd;`");
}

TEST(Uniforms, AWrongTypeIsNamedBesideTheCompileErrorItCauses) {
  // vec4 uKd makes `uKd * ...` a vec4 where a vec3 is expected: the student
  // sees the compile error and, next to it, its cause.
  const std::string f = replace(phong_frag(), "uniform vec3 uKd;", "uniform vec4 uKd;");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_FALSE(r.compiled);
  const Diagnostic e = the_one(r.diagnostics, "'uKd' is declared as vec4");
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.line, 11);
}

TEST(Uniforms, UnusedDeclarationsAreCheckedToo) {
  // Reflection drops both; the contract still forbids them.
  const std::string f =
      replace(phong_frag(), "uniform float uShininess;",
              "uniform float uShininess;\nuniform int uGamma;\nuniform vec3 uLightDir;");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_FALSE(r.interface_ok);
  EXPECT_EQ(the_one(r.diagnostics, "'uGamma'").line, 14);
  EXPECT_NE(the_one(r.diagnostics, "'uGamma'").message.find("write `uniform float uGamma;`"),
            std::string::npos);
  EXPECT_EQ(the_one(r.diagnostics, "'uLightDir'").line, 15);
}

TEST(Uniforms, SeveralNamesInOneDeclarationEachGetTheirLine) {
  const std::string v =
      replace(phong_vert(), "uniform mat4 uView;", "uniform mat4 uView,\n  uWorld;");
  const ValidationResult r = validate(v, phong_frag());
  EXPECT_EQ(the_one(r.diagnostics, "'uWorld'").line, 9);
}

TEST(Uniforms, CommentedOutDeclarationIsNotMistakenForTheRealOne) {
  const std::string f =
      replace(phong_frag(), "uniform vec3 uKs;", "// uniform vec3 uKs2;\nuniform vec3 uKs2;");
  const std::string f2 = replace(f, "? uKs *", "? uKs2 *");
  const ValidationResult r = validate(phong_vert(), f2);
  EXPECT_EQ(the_one(r.diagnostics, "'uKs2'").line, 13);
}

TEST(Uniforms, UniformBlockIsAnInterfaceError) {
  const std::string f =
      replace(replace(phong_frag(), "uniform vec3 uKs;", "uniform Material {\n  vec3 uKs;\n};"),
              "uniform vec3 uKd;", "uniform vec3 uKd;");
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic e = the_one(r.diagnostics, "uniform block 'Material'");
  EXPECT_EQ(e.line, 12);
  EXPECT_NE(e.message.find("declare each one on its own"), std::string::npos);
  EXPECT_FALSE(r.interface_ok);
}

TEST(Uniforms, ArrayOfAContractTypeIsAWrongType) {
  std::string f = replace(phong_frag(), "uniform vec3 uKd;", "uniform vec3 uKd[2];");
  f = replace(f, "vec3 diffuse = uKd *", "vec3 diffuse = uKd[0] *");
  f = replace(f, "uAmbient * uKd +", "uAmbient * uKd[1] +");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.linked) << r.diagnostics.to_string();
  EXPECT_EQ(the_one(r.diagnostics, "'uKd'").message,
            "uniform 'uKd' is declared as vec3[2] but the contract defines it as vec3: write "
            "`uniform vec3 uKd;`");
  const InterfaceVariable* kd = find_var(r.program.uniforms, "uKd");
  ASSERT_NE(kd, nullptr);
  EXPECT_EQ(kd->type, "vec3[2]");
}

// ---------------------------------------------------------------------------
// Fragment outputs

TEST(Outputs, MissingFragColor) {
  const std::string f =
      replace(replace(phong_frag(), "layout(location = 0) out vec4 fragColor;\n", ""),
              "fragColor = vec4(color, 1.0);", "vec4 unused = vec4(color, 1.0);");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.compiled) << r.diagnostics.to_string();
  EXPECT_FALSE(r.interface_ok);
  const Diagnostic e = the_one(r.diagnostics, "'fragColor'");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.message,
            "the fragment shader has no output 'fragColor': declare `layout(location = 0) out vec4 "
            "fragColor;`");
}

TEST(Outputs, ASoleOutputOfAnotherNameWorksWithAWarning) {
  // GL places a program's only output at location 0, where the harness reads.
  std::string f = replace(phong_frag(), "layout(location = 0) out vec4 fragColor;", "out vec4 outColor;");
  f = replace(f, "fragColor = vec4(color", "outColor = vec4(color");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  const Diagnostic w = the_one(r.diagnostics, "'outColor'");
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.line, 15);
  EXPECT_EQ(w.message,
            "fragment output 'outColor' is the only output, so GL places it at location 0, which "
            "the harness reads as 'fragColor', so this works; the contract names it "
            "`layout(location = 0) out vec4 fragColor;`");
}

TEST(Outputs, AnotherNameAtLocationZeroWorksWithAWarning) {
  std::string f = replace(phong_frag(), "layout(location = 0) out vec4 fragColor;",
                          "layout(location = 1) out vec4 glow;\nlayout(location = 0) out vec4 outColor;");
  f = replace(f, "fragColor = vec4(color", "glow = vec4(1.0);\n  outColor = vec4(color");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  EXPECT_EQ(the_one(r.diagnostics, "'outColor' is at location 0").severity, Severity::warning);
  EXPECT_EQ(the_one(r.diagnostics, "'glow' is not read by the harness").severity, Severity::warning);
}

TEST(Outputs, WrongLocationAndType) {
  std::string f = replace(phong_frag(), "layout(location = 0) out vec4 fragColor;",
                          "layout(location = 1) out vec3 fragColor;");
  f = replace(f, "fragColor = vec4(color, 1.0);", "fragColor = color;");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_EQ(the_one(r.diagnostics, "at location 1").message,
            "fragment output 'fragColor' is at location 1 but the harness reads location 0: write "
            "`layout(location = 0) out vec4 fragColor;`");
  EXPECT_EQ(the_one(r.diagnostics, "declared as vec3").line, 15);
  EXPECT_FALSE(r.interface_ok);
}

TEST(Outputs, AnExtraOutputIsAWarningThatItIsDiscarded) {
  const std::string f = replace(
      phong_frag(), "layout(location = 0) out vec4 fragColor;",
      "layout(location = 0) out vec4 fragColor;\nlayout(location = 1) out vec4 brightColor;");
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic w = the_one(r.diagnostics, "'brightColor'");
  EXPECT_EQ(w.line, 16);
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_NE(w.message.find("discarded"), std::string::npos);
  EXPECT_TRUE(r.interface_ok) << r.diagnostics.to_string();
}

TEST(Outputs, OutputWithoutLocationIsAccepted) {
  const std::string f =
      replace(phong_frag(), "layout(location = 0) out vec4 fragColor;", "out vec4 fragColor;");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
}

TEST(Outputs, GlFragColorIsAnInterfaceError) {
  std::string f = replace(phong_frag(), "layout(location = 0) out vec4 fragColor;\n", "");
  f = replace(f, "fragColor = vec4(color, 1.0);", "gl_FragColor = vec4(color, 1.0);");
  const ValidationResult r = validate(phong_vert(), f);
  const std::vector<Diagnostic> errors = with_severity(r.diagnostics, Severity::error);
  ASSERT_EQ(errors.size(), 1u) << r.diagnostics.to_string();
  EXPECT_EQ(errors[0].line, 25);
  EXPECT_NE(errors[0].message.find("gl_FragColor"), std::string::npos);
  EXPECT_NE(errors[0].message.find("`layout(location = 0) out vec4 fragColor;`"),
            std::string::npos);
}

// ---------------------------------------------------------------------------
// Vertex attributes

TEST(Attributes, WrongLocationSaysWhatToWrite) {
  const std::string v = replace(phong_vert(), "layout(location = 1) in vec3 aNormal;",
                                "layout(location = 3) in vec3 aNormal;");
  const ValidationResult r = validate(v, phong_frag());
  EXPECT_FALSE(r.interface_ok);
  const Diagnostic e = the_one(r.diagnostics, "'aNormal'");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kVertPath);
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.message,
            "attribute 'aNormal' is at location 3 but the harness feeds it at location 1: write "
            "`layout(location = 1) in vec3 aNormal;`");
}

TEST(Attributes, WithoutLocationIsAccepted) {
  std::string v =
      replace(phong_vert(), "layout(location = 1) in vec3 aNormal;", "in vec3 aNormal;");
  v = replace(v, "layout(location = 2) in vec2 aTexCoord;", "in vec2 aTexCoord;");
  const ValidationResult r = validate(v, phong_frag());
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.to_string();
  const InterfaceVariable* n = find_var(r.program.attributes, "aNormal");
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->location, -1);
}

TEST(Attributes, WrongTypeIsAnError) {
  std::string v = replace(phong_vert(), "layout(location = 2) in vec2 aTexCoord;",
                          "layout(location = 2) in float aTexCoord;");
  v = replace(v, "vUv = aTexCoord;", "vUv = vec2(aTexCoord);");
  const ValidationResult r = validate(v, phong_frag());
  EXPECT_EQ(the_one(r.diagnostics, "'aTexCoord'").message,
            "attribute 'aTexCoord' is declared as float but the harness feeds it as vec2: write "
            "`layout(location = 2) in vec2 aTexCoord;`");
  EXPECT_FALSE(r.interface_ok);
}

TEST(Attributes, Vec4PositionIsOnlyAWarning) {
  std::string v = replace(phong_vert(), "layout(location = 0) in vec3 aPosition;",
                          "layout(location = 0) in vec4 aPosition;");
  v = replace(v, "uModel * vec4(aPosition, 1.0)", "uModel * aPosition");
  const ValidationResult r = validate(v, phong_frag());
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  const Diagnostic w = the_one(r.diagnostics, "'aPosition'");
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.line, 3);
}

TEST(Attributes, UnknownAttributeNamesTheAllowedOnes) {
  std::string v =
      replace(phong_vert(), "layout(location = 2) in vec2 aTexCoord;",
              "layout(location = 2) in vec2 aTexCoord;\nlayout(location = 3) in vec3 aTangent;");
  const ValidationResult r = validate(v, phong_frag());
  const Diagnostic e = the_one(r.diagnostics, "'aTangent'");
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(
      e.message.rfind("vertex input 'aTangent' is not part of the contract; the harness feeds "
                      "only aPosition (vec3, location 0), aNormal (vec3, location 1), "
                      "aTexCoord (vec2, location 2).",
                      0),
      0u)
      << e.message;
  // Not "compute the value from these": a vertex alone has no tangent.
  EXPECT_NE(e.message.find("A tangent cannot be computed per vertex from these: remove it, and "
                           "build the frame in the fragment shader from dFdx/dFdy"),
            std::string::npos)
      << e.message;
}

TEST(Attributes, AnotherNameAtTheContractsLocationWorksWithAWarning) {
  std::string v = replace(phong_vert(), "layout(location = 1) in vec3 aNormal;",
                          "layout(location = 1) in vec3 inNormal;");
  v = replace(v, "* aNormal", "* inNormal");
  const ValidationResult r = validate(v, phong_frag());
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string();
  const Diagnostic w = the_one(r.diagnostics, "'inNormal'");
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.message,
            "vertex input 'inNormal' is at location 1, where the harness feeds 'aNormal', so this "
            "works; the contract names it `layout(location = 1) in vec3 aNormal;`");
}

// ---------------------------------------------------------------------------
// Link errors and cross-stage rules

TEST(Link, VaryingTypeMismatchIsAddressedToBothDeclarations) {
  const std::string f = replace(replace(phong_frag(), "in vec3 vNormal;", "in vec4 vNormal;"),
                                "normalize(vNormal)", "normalize(vNormal.xyz)");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.compiled);
  EXPECT_FALSE(r.linked);
  EXPECT_FALSE(r.ok());
  const Diagnostic e = the_one(r.diagnostics, "Types must match");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.line, 4);
  EXPECT_NE(e.message.find("vec4 vNormal"), std::string::npos) << e.message;
  EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
  const Diagnostic n = the_one(r.diagnostics, "declared here");
  EXPECT_EQ(n.severity, Severity::note);
  EXPECT_EQ(n.file, kVertPath);
  EXPECT_EQ(n.line, 13);
  EXPECT_NE(n.message.find("use the same type"), std::string::npos) << n.message;
}

TEST(Link, MissingMainIsALinkErrorOnTheRightFile) {
  const ValidationResult r =
      validate(replace(phong_vert(), "void main()", "void mian()"), phong_frag());
  EXPECT_TRUE(r.compiled);
  EXPECT_FALSE(r.linked);
  const Diagnostic e = the_one(r.diagnostics, "Missing entry point");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kVertPath);
  EXPECT_EQ(the_one(r.diagnostics, "define `void main()").file, kVertPath);
}

TEST(Link, FragmentInputNotWrittenByTheVertexShader) {
  const std::string f = replace(replace(phong_frag(), "in vec3 vNormal;", "in vec3 vNormalW;"),
                                "normalize(vNormal)", "normalize(vNormalW)");
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic e = the_one(r.diagnostics, "'vNormalW'");
  EXPECT_EQ(e.severity, Severity::error);
  EXPECT_EQ(e.file, kFragPath);
  EXPECT_EQ(e.line, 4);
  EXPECT_NE(e.message.find("declare `out vec3 vNormalW;` in student/sheet1/phong.vert"),
            std::string::npos)
      << e.message;
  EXPECT_NE(e.message.find("'vNormal'"), std::string::npos) << e.message;
  EXPECT_FALSE(r.interface_ok);
}

TEST(Link, InterpolationMismatchIsAnError) {
  const std::string f = replace(phong_frag(), "in vec2 vUv;", "flat in vec2 vUv;");
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic e = the_one(r.diagnostics, "'vUv'");
  EXPECT_EQ(e.line, 5);
  EXPECT_NE(e.message.find("same interpolation"), std::string::npos) << e.message;
}

TEST(Link, VertexShaderWithoutGlPositionWarns) {
  const ValidationResult r = validate(
      replace(phong_vert(), "gl_Position = uProjection * uView * world;", ""), phong_frag());
  const Diagnostic w = the_one(r.diagnostics, "gl_Position");
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.file, kVertPath);
}

// ---------------------------------------------------------------------------
// Bytes that are not a clean shader

TEST(Robustness, EmptyFile) {
  const ValidationResult r = validate("", phong_frag());
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.compiled);
  const Diagnostic e = the_one(r.diagnostics, "empty");
  EXPECT_EQ(e.file, kVertPath);
  EXPECT_EQ(e.severity, Severity::error);
  // The fragment shader is still compiled and checked.
  const ValidationResult r2 = validate(
      "", replace(phong_frag(), "uniform vec3 uKs;", "uniform vec3 uKs;\nuniform vec3 uSpec;"));
  EXPECT_EQ(the_one(r2.diagnostics, "'uSpec'").file, kFragPath);
}

TEST(Robustness, CrlfFileKeepsItsLineNumbers) {
  const ValidationResult r = validate(phong_vert(), read_data("crlf.frag"));
  const Diagnostic e = the_one(r.diagnostics, "'missingColor'");
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(e.column, 20);
  EXPECT_EQ(e.message, "'missingColor' : undeclared identifier");
  EXPECT_TRUE(containing(r.diagnostics, "\r").empty());
}

TEST(Robustness, OldMacLineEndingsToo) {
  std::string f = phong_frag();
  std::replace(f.begin(), f.end(), '\n', '\r');
  f = replace(f, "normalize(vNormal)", "normalize(vNormall)");
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_EQ(the_one(r.diagnostics, "'vNormall'").line, 18);
}

TEST(Robustness, LineDirectivesDoNotMoveTheReportedLines) {
  const std::string f =
      replace(phong_frag(), "in vec3 vWorldPos;", "#line 100\nin vec3 vWorldPos;");
  const ValidationResult r =
      validate(phong_vert(), replace(f, "normalize(vNormal)", "normalize(vNormal2)"));
  EXPECT_EQ(the_one(r.diagnostics, "'vNormal2'").line, 19);
}

TEST(Robustness, ByteOrderMarkIsAWarningAndTheRestIsRead) {
  const ValidationResult r = validate(phong_vert(), "\xEF\xBB\xBF" + phong_frag());
  EXPECT_TRUE(with_severity(r.diagnostics, Severity::error).empty()) << r.diagnostics.to_string();
  const std::vector<Diagnostic> warnings = with_severity(r.diagnostics, Severity::warning);
  ASSERT_EQ(warnings.size(), 1u) << r.diagnostics.to_string();
  EXPECT_EQ(warnings[0].line, 1);
  EXPECT_EQ(warnings[0].key, "glsl.bom");
  EXPECT_NE(warnings[0].message.find("save it as UTF-8 without BOM"), std::string::npos);
  EXPECT_TRUE(r.ok());
}

TEST(Robustness, CrlfAndLoneCrKeepTheReportedLines) {
  // A misspelt name on line 18 of the fragment shader, however its lines end.
  const std::string f = replace(phong_frag(), "normalize(vNormal)", "normalize(vNormal2)");
  for (const std::string ending : {"\r\n", "\r"}) {
    const ValidationResult r = validate(phong_vert(), replace_all(f, "\n", ending));
    EXPECT_EQ(the_one(r.diagnostics, "'vNormal2'").line, 18) << ending.size();
  }
}

TEST(Robustness, NulByteIsReportedAtItsLine) {
  std::string f = phong_frag();
  f.insert(f.find("void main"), 1, '\0');
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic e = the_one(r.diagnostics, "NUL");
  EXPECT_EQ(e.line, 17);
  EXPECT_EQ(e.column, 1);
  EXPECT_FALSE(r.ok());
}

TEST(Robustness, BinaryAndUtf16FilesAreRefused) {
  const ValidationResult bin = validate(phong_vert(), std::string(4096, '\0'));
  EXPECT_NE(the_one(bin.diagnostics, "binary").severity, Severity::warning);
  EXPECT_FALSE(bin.ok());
  std::string utf16 = "\xFF\xFE";
  for (char c : std::string("#version 330 core\n")) utf16 += std::string{c, '\0'};
  const ValidationResult u = validate(phong_vert(), utf16);
  EXPECT_EQ(the_one(u.diagnostics, "UTF-16").file, kFragPath);
}

TEST(Robustness, InvalidUtf8IsReportedAndMessagesStayValidUtf8) {
  std::string f =
      replace(phong_frag(), "// Phong, fragment stage", "// Phong \xFF\xFE, fragment stage");
  f = replace(f, "vec3 N = normalize(vNormal);", "vec3 N = normalize(vNormal);\xC3\xA9");
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic w = the_one(r.diagnostics, "not valid UTF-8");
  EXPECT_EQ(w.severity, Severity::warning);
  EXPECT_EQ(w.line, 2);
  EXPECT_FALSE(r.compiled);  // the é in the code
  bool any_at_18 = false;
  for (const Diagnostic& d : r.diagnostics) {
    EXPECT_TRUE(valid_utf8(d.message)) << d.message;
    any_at_18 = any_at_18 || (d.line == 18 && d.severity == Severity::error);
  }
  EXPECT_TRUE(any_at_18) << r.diagnostics.to_string();
  // glslang names each byte "\x80"; the message names the character once.
  const Diagnostic e = the_one(r.diagnostics, "unexpected token");
  EXPECT_EQ(e.line, 18);
  EXPECT_EQ(e.column, 31);
  EXPECT_EQ(e.message.rfind("'\xC3\xA9' : unexpected token: GLSL code must be ASCII", 0), 0u)
      << e.message;
}

TEST(Robustness, OneMegabyteSourceCompiles) {
  std::string f =
      "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nvoid main() {\n  float x = "
      "0.0;\n";
  int lines = 4;
  while (f.size() < (1u << 20)) {
    f += "  x += 0.5 * float(" + std::to_string(lines) + ");\n";
    ++lines;
  }
  f += "  fragColor = vec4(x + y);\n}\n";  // 'y' is undeclared
  const auto start = std::chrono::steady_clock::now();
  const ValidationResult r = validate(phong_vert(), f);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(the_one(r.diagnostics, "'y'").line, lines + 1);
  EXPECT_LT(seconds, 30.0);
}

TEST(Robustness, DeeplyNestedMegabyteExpressionIsRefusedWithoutACrash) {
  // glslang recurses per nesting level (this overflows a default 8 MB stack,
  // hence its thread with a larger one), and so does the GL driver's
  // compiler after it: past kMaxSyntaxDepth it is an error before the driver.
  std::string f =
      "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nuniform float uGamma;\n"
      "void main() {\n  float a = uGamma;\n  float x = a";
  while (f.size() < (1u << 20)) f += "+a";
  f += ";\n  fragColor = vec4(x);\n}\n";
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_FALSE(r.ok());
  const Diagnostic d = the_one(r.diagnostics, "levels deep");
  EXPECT_EQ(d.line, 6);
  EXPECT_NE(d.message.find("accepts at most 1000"), std::string::npos) << d.message;
}

TEST(Robustness, AnExpressionJustUnderTheDepthLimitCompiles) {
  std::string f =
      "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nuniform float uGamma;\n"
      "void main() {\n  float a = uGamma;\n  float x = a";
  for (int i = 0; i < 900; ++i) f += "+a";
  f += ";\n  fragColor = vec4(x);\n}\n";
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_TRUE(r.ok()) << r.diagnostics.to_string().substr(0, 2000);
}

TEST(Robustness, ALoopThatCannotEndIsAWarning) {
  const std::string f =
      "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nuniform float uGamma;\n"
      "void main() {\n  float k = 0.0;\n  for (;;) { k += uGamma; }\n  fragColor = vec4(k);\n}\n";
  const ValidationResult r = validate(phong_vert(), f);
  EXPECT_EQ(the_one(r.diagnostics, "this loop can never end").line, 6);
  // With a way out it is an ordinary loop.
  const std::string ok =
      "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nuniform float uGamma;\n"
      "void main() {\n  float k = 0.0;\n  while (true) { k += uGamma; if (k > 4.0) break; }\n"
      "  fragColor = vec4(k);\n}\n";
  const ValidationResult fine = validate(phong_vert(), ok);
  EXPECT_EQ(fine.diagnostics.to_string().find("never end"), std::string::npos)
      << fine.diagnostics.to_string();
}

TEST(Robustness, ALoopWhoseCounterRunsAwayIsAWarningThatNamesIt) {
  const std::string f =
      "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nuniform float uGamma;\n"
      "void main() {\n  float k = 0.0;\n  for (int i = 0; i < 4; i--) { k += uGamma; }\n"
      "  fragColor = vec4(k);\n}\n";
  const ValidationResult r = validate(phong_vert(), f);
  const Diagnostic& d = the_one(r.diagnostics, "does not end once it starts");
  EXPECT_EQ(d.line, 6);
  EXPECT_EQ(d.severity, Severity::warning);
  EXPECT_NE(d.message.find("i < 4 stays true, since i-- never takes i toward its bound"),
            std::string::npos)
      << d.message;
}

TEST(Robustness, TooLargeFileIsRefused) {
  const ValidationResult r =
      validate(phong_vert(), "#version 330 core\n" + std::string(3u << 20, ' '));
  EXPECT_FALSE(r.ok());
  EXPECT_NE(the_one(r.diagnostics, "MiB").message.find("at most"), std::string::npos);
}

TEST(Robustness, ConcurrentValidationsAgree) {
  std::vector<std::thread> threads;
  std::vector<int> ok(8, 0);
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([t, &ok] {
      const ValidationResult r = validate(phong_vert(), phong_frag());
      const ValidationResult bad =
          validate(phong_vert(), replace(phong_frag(), "uniform vec3 uKd;", "uniform vec4 uKd;"));
      ok[static_cast<std::size_t>(t)] = r.ok() && r.diagnostics.empty() && !bad.ok() ? 1 : 0;
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 8; ++t) EXPECT_EQ(ok[static_cast<std::size_t>(t)], 1) << t;
}

// ---------------------------------------------------------------------------
// One stage alone

TEST(ValidateStage, CompilesWithoutInterfaceChecks) {
  const std::string f =
      replace(phong_frag(), "uniform vec3 uKs;", "uniform vec3 uKs;\nuniform vec3 uNotInContract;");
  const Diagnostics d = validate_stage(frag(f));
  EXPECT_TRUE(d.empty()) << d.to_string();
}

TEST(ValidateStage, ReportsCompileAndVersionErrors) {
  const std::string v = replace(replace(phong_vert(), "#version 330 core", "#version 450"),
                                "vUv = aTexCoord;", "vUv = aTexCoords;");
  const Diagnostics d = validate_stage(vert(v));
  EXPECT_EQ(the_one(d, "#version 450").line, 1);
  EXPECT_EQ(the_one(d, "'aTexCoords'").line, 20);
  for (const Diagnostic& x : d) EXPECT_EQ(x.file, kVertPath);
}

TEST(ValidateStage, EmptyAndOptions) {
  EXPECT_TRUE(validate_stage(frag("")).has_errors());
  ValidationOptions lenient;
  lenient.require_core_profile = false;
  const std::string f = replace(phong_frag(), "#version 330 core", "#version 330 compatibility");
  EXPECT_TRUE(validate_stage(frag(f), lenient).empty());
  EXPECT_TRUE(validate_stage(frag(f)).has_errors());
}

TEST(ValidateStage, LinksTheStageAloneSoAMissingMainIsAnError) {
  const std::string f = replace(phong_frag(), "void main()", "void shade()");
  const Diagnostics d = validate_stage(frag(f));
  EXPECT_EQ(the_one(d, "Missing entry point").line, 0) << d.to_string();
  EXPECT_EQ(the_one(d, "Missing entry point").file, kFragPath);
}

ValidationOptions any_version() {
  ValidationOptions o;
  o.required_version = 0;
  return o;
}

TEST(ValidateStage, AnyVersionTakesTheFilesOwnAndDefaultsTo110) {
  EXPECT_TRUE(validate_stage(vert("#version 120\nattribute vec3 p;\n"
                                  "void main() { gl_Position = vec4(p, 1.0); }\n"),
                             any_version())
                  .empty());
  // Without #version: 1.10, where `in` is no storage qualifier yet.
  const Diagnostics d = validate_stage(
      vert("in vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n"), any_version());
  EXPECT_TRUE(d.has_errors());
  EXPECT_EQ(d.items()[0].line, 1) << d.to_string();
  EXPECT_TRUE(
      validate_stage(frag("void main() { gl_FragColor = vec4(1.0); }\n"), any_version()).empty());
  EXPECT_TRUE(validate_stage(frag("#version 300 es\nprecision mediump float;\nout vec4 c;\n"
                                  "void main() { c = vec4(1.0); }\n"),
                             any_version())
                  .empty());
  EXPECT_TRUE(validate_stage(frag("#version 300\nvoid main() {}\n"), any_version()).has_errors());
  // The graded rules still apply when a version is required.
  EXPECT_TRUE(validate_stage(frag("#version 120\nvoid main() { gl_FragColor = vec4(1.0); }\n"))
                  .has_errors());
}

TEST(ValidateStage, EveryStage) {
  const ShaderSource geom{ShaderStage::geometry, "a.geom",
                          "#version 150\nlayout(points) in;\n"
                          "layout(points, max_vertices = 1) out;\nvoid main() { EmitVertex(); }\n"};
  EXPECT_TRUE(validate_stage(geom, any_version()).empty())
      << validate_stage(geom, any_version()).to_string();
  const ShaderSource comp{ShaderStage::compute, "a.comp",
                          "#version 430\nlayout(local_size_x = 8) in;\nvoid main() {}\n"};
  EXPECT_TRUE(validate_stage(comp, any_version()).empty());
  const ShaderSource tesc{ShaderStage::tess_control, "a.tesc",
                          "#version 400\nlayout(vertices = 3) out;\nvoid main() {}\n"};
  EXPECT_TRUE(validate_stage(tesc, any_version()).empty());
  const ShaderSource tese{ShaderStage::tess_evaluation, "a.tese",
                          "#version 400\nlayout(triangles) in;\nvoid main() {}\n"};
  EXPECT_TRUE(validate_stage(tese, any_version()).empty());
  // A geometry shader's layouts are checked when it is linked.
  const ShaderSource bare{ShaderStage::geometry, "b.geom", "#version 150\nvoid main() {}\n"};
  EXPECT_EQ(validate_stage(bare, any_version()).items().at(0).line, 0);
  // Compute shaders came with 4.30.
  const ShaderSource old_comp{ShaderStage::compute, "c.comp", "#version 420\nvoid main() {}\n"};
  EXPECT_TRUE(validate_stage(old_comp, any_version()).has_errors());
}

TEST(StageFromPath, ExtensionsAndCompoundGlsl) {
  EXPECT_EQ(stage_from_path("a/b.vert"), ShaderStage::vertex);
  EXPECT_EQ(stage_from_path("b.vs"), ShaderStage::vertex);
  EXPECT_EQ(stage_from_path("b.frag"), ShaderStage::fragment);
  EXPECT_EQ(stage_from_path("b.fs"), ShaderStage::fragment);
  EXPECT_EQ(stage_from_path("b.geom"), ShaderStage::geometry);
  EXPECT_EQ(stage_from_path("b.gs"), ShaderStage::geometry);
  EXPECT_EQ(stage_from_path("b.tesc"), ShaderStage::tess_control);
  EXPECT_EQ(stage_from_path("b.tese"), ShaderStage::tess_evaluation);
  EXPECT_EQ(stage_from_path("b.comp"), ShaderStage::compute);
  EXPECT_EQ(stage_from_path("dir.frag/blur.comp.glsl"), ShaderStage::compute);
  EXPECT_EQ(stage_from_path("b.glsl"), std::nullopt);
  EXPECT_EQ(stage_from_path("b.txt"), std::nullopt);
  EXPECT_EQ(stage_from_path("vert"), std::nullopt);
  EXPECT_EQ(stage_from_path(".vert"), std::nullopt);
  EXPECT_EQ(stage_from_path("dir.vert/b"), std::nullopt);
  EXPECT_EQ(stage_from_short_name("tese"), ShaderStage::tess_evaluation);
  EXPECT_EQ(stage_from_short_name("fragment"), std::nullopt);
}

namespace sg {
namespace {

// Local arrays past kMaxPrivateComponents are refused at the largest one's
// line, whatever the machine; up to it they compile as before.
TEST(Robustness, LocalArraysOverTheBoundAreAnErrorAtTheirLine) {
  auto shader = [](const std::string& arrays) {
    return "#version 330 core\nlayout(location = 0) out vec4 fragColor;\nuniform float uGamma;\n"
           "void main() {\n" +
           arrays + "  fragColor = vec4(uGamma);\n}\n";
  };
  const ValidationResult fits = validate(phong_vert(), shader("  vec4 a[1024];\n"));
  EXPECT_TRUE(fits.ok()) << fits.diagnostics.to_string();
  const ValidationResult over =
      validate(phong_vert(), shader("  vec4 a[1000];\n  float b[200];\n  float big[20000];\n"));
  EXPECT_FALSE(over.ok());
  const Diagnostic d = the_one(over.diagnostics, "is a large array");
  EXPECT_EQ(d.line, 7);
  EXPECT_NE(d.message.find("'big' is a large array: 20000 values, and the local arrays of this "
                           "fragment shader hold 24200 in all"),
            std::string::npos)
      << d.message;
  EXPECT_NE(d.message.find("at most 4096"), std::string::npos) << d.message;
}

}  // namespace
}  // namespace sg

TEST(WarmUp, ReadsOnlyAPlainVersionLine) {
  EXPECT_EQ(plain_version_line("#version 330 core\nvoid main() {}\n"), "330 core");
  EXPECT_EQ(plain_version_line("\xEF\xBB\xBF// phong\r\n\r\n  #  version 300 es  \r\n"), "300 es");
  EXPECT_EQ(plain_version_line("#version 410 // tessellation\n"), "410");
  EXPECT_EQ(plain_version_line("void main() {}\n#version 330\n"), std::nullopt);
  EXPECT_EQ(plain_version_line("#version 330 hostile\n"), std::nullopt);
  EXPECT_EQ(plain_version_line("#version 33\n"), std::nullopt);
  EXPECT_EQ(plain_version_line("#define V 330\n#version V\n"), std::nullopt);
  EXPECT_EQ(plain_version_line(""), std::nullopt);
}

TEST(WarmUp, LeavesLaterValidationsAsTheyWere) {
  // Warmed up for its version (twice, and from another thread), a
  // shader's validation says what it says without the warm-up.
  const std::string text = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  std::thread other([&] { warm_up_validation(text); });
  warm_up_validation(text);
  other.join();
  warm_up_validation("#version 330 nonsense\n");
  const ShaderSource fragment{ShaderStage::fragment, "a.frag", text + "float broken = ;\n"};
  Diagnostics d = validate_stage(fragment);
  EXPECT_TRUE(d.has_errors());
  EXPECT_FALSE(validate_stage({ShaderStage::fragment, "b.frag", text}).has_errors());
}

}  // namespace
}  // namespace sg
