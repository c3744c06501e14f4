#include "glsl/syntax_scan.hpp"

#include <gtest/gtest.h>

#include <string>

namespace sg::glsl {
namespace {

const DeclaredVariable* global(const SyntaxFacts& f, const std::string& name) {
  for (const DeclaredVariable& v : f.globals)
    if (v.name == name) return &v;
  return nullptr;
}

TEST(SyntaxScan, FindsEveryGlobalWithItsQualifiers) {
  const SyntaxFacts f = scan_syntax(
      "#version 330 core\n"                      // 1
      "layout(location = 1) in vec3 aNormal;\n"  // 2
      "in vec3 aPosition, aColor;\n"             // 3
      "uniform mat4x4 uModel;\n"                 // 4
      "uniform highp float uWeights[4];\n"       // 5
      "flat out int vId;\n"                      // 6
      "noperspective out vec2 vUv;\n"            // 7
      "uniform sampler2D uNormalMap;\n"          // 8
      "const float kPi = 3.14159;\n"             // 9
      "vec3 scratch;\n"                          // 10
      "void main() { gl_Position = uModel * vec4(aPosition, 1.0); }\n",
      ShaderStage::vertex);
  ASSERT_NE(global(f, "aNormal"), nullptr);
  EXPECT_EQ(global(f, "aNormal")->kind, StorageKind::input);
  EXPECT_EQ(global(f, "aNormal")->location, 1);
  EXPECT_EQ(global(f, "aNormal")->line, 2);
  ASSERT_NE(global(f, "aColor"), nullptr);
  EXPECT_EQ(global(f, "aColor")->type, "vec3");
  EXPECT_EQ(global(f, "aColor")->location, -1);
  EXPECT_EQ(global(f, "uModel")->type, "mat4");
  EXPECT_EQ(global(f, "uWeights")->type, "float[4]");
  EXPECT_EQ(global(f, "vId")->kind, StorageKind::output);
  EXPECT_EQ(global(f, "vId")->interpolation, "flat");
  EXPECT_EQ(global(f, "vUv")->interpolation, "noperspective");
  EXPECT_EQ(global(f, "uNormalMap")->type, "sampler2D");
  EXPECT_EQ(global(f, "kPi"), nullptr);  // a constant is the shader's own business
  EXPECT_EQ(global(f, "scratch"), nullptr);
  EXPECT_EQ(f.globals.size(), 8u);
}

TEST(SyntaxScan, VaryingMeansOutputInTheVertexShaderAndInputInTheFragmentShader) {
  const std::string text = "varying vec3 vN;\nattribute vec3 aPosition;\nvoid main() {}\n";
  EXPECT_EQ(global(scan_syntax(text, ShaderStage::vertex), "vN")->kind, StorageKind::output);
  EXPECT_EQ(global(scan_syntax(text, ShaderStage::fragment), "vN")->kind, StorageKind::input);
  EXPECT_EQ(global(scan_syntax(text, ShaderStage::vertex), "aPosition")->kind, StorageKind::input);
}

TEST(SyntaxScan, InterfaceBlocksAreNamedByInstanceOrBlock) {
  const SyntaxFacts f = scan_syntax(
      "out VS_OUT { vec3 FragPos; vec2 TexCoords; } vs_out;\n"
      "uniform Matrices { mat4 projection; };\n"
      "out gl_PerVertex { vec4 gl_Position; };\n"
      "void main() { vs_out.FragPos = vec3(projection[0]); }\n",
      ShaderStage::vertex);
  ASSERT_NE(global(f, "vs_out"), nullptr);
  EXPECT_EQ(global(f, "vs_out")->type, "VS_OUT");
  EXPECT_EQ(global(f, "vs_out")->kind, StorageKind::output);
  ASSERT_NE(global(f, "Matrices"), nullptr);
  EXPECT_EQ(global(f, "Matrices")->kind, StorageKind::uniform_block);
  ASSERT_NE(global(f, "gl_PerVertex"), nullptr);
  EXPECT_TRUE(global(f, "gl_PerVertex")->builtin);
  EXPECT_EQ(global(f, "FragPos"), nullptr);  // a member, not a global
  EXPECT_EQ(f.used.count("FragPos"), 1u);
  EXPECT_EQ(f.used.count("projection"), 1u);
}

TEST(SyntaxScan, BlocksKeepTheirBlockNameAndMembersAsDeclared) {
  const SyntaxFacts f = scan_syntax(
      "in Surface {\n  vec3 position;\n  flat int id, other[2];\n  layout(location = 3) vec2 uv;\n"
      "} fs_in[2];\n"
      "in Anonymous { vec3 n; };\n",
      ShaderStage::fragment);
  const DeclaredVariable* s = global(f, "fs_in");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->block, "Surface");
  EXPECT_EQ(s->type, "Surface[2]");
  EXPECT_EQ(s->line, 5);
  EXPECT_EQ(s->members, "vec3 position; flat int id, other[2]; layout(location = 3) vec2 uv;");
  EXPECT_EQ(s->member_names, (std::vector<std::string>{"position", "id", "other", "uv"}));
  const DeclaredVariable* a = global(f, "Anonymous");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->block, "Anonymous");
  EXPECT_EQ(a->member_names, (std::vector<std::string>{"n"}));
  // A plain variable is no block, and `smooth` is kept as written.
  const SyntaxFacts g = scan_syntax("smooth out vec3 v;\nout vec3 w;\n", ShaderStage::vertex);
  ASSERT_NE(global(g, "v"), nullptr);
  EXPECT_TRUE(global(g, "v")->block.empty());
  EXPECT_EQ(global(g, "v")->interpolation, "smooth");
  EXPECT_EQ(global(g, "w")->interpolation, "");
}

TEST(SyntaxScan, UsesAreNamesInCodeNotInDeclarations) {
  const SyntaxFacts f = scan_syntax(
      "in vec3 vUnused;\n"               // 1
      "in vec3 vN;\n"                    // 2
      "out vec4 color;\n"                // 3
      "vec3 shade() {\n"                 // 4
      "  return vN;\n"                   // 5
      "}\n"                              // 6
      "void main() {\n"                  // 7
      "  color = vec4(shade(), 1.0);\n"  // 8
      "}\n",
      ShaderStage::fragment);
  EXPECT_EQ(f.used.count("vUnused"), 0u);
  ASSERT_EQ(f.used.count("vN"), 1u);
  EXPECT_EQ(f.used.at("vN"), 5);
  EXPECT_EQ(f.used.at("color"), 8);
}

TEST(SyntaxScan, StructsAndArraysAreSpelledAsDeclared) {
  const SyntaxFacts f = scan_syntax(
      "const int N = 3;\n"
      "struct Light { vec3 position; vec3 color; };\n"
      "uniform Light uLights[N];\n"
      "uniform float[2] uPair;\n"
      "void main() {}\n",
      ShaderStage::fragment);
  EXPECT_EQ(global(f, "uLights")->type, "Light[3]");
  EXPECT_EQ(global(f, "uPair")->type, "float[2]");
}

TEST(SyntaxScan, DepthCountsOperatorsDeclarationsAndBlocks) {
  // The translation unit, main, its body, the declaration and its
  // assignment are five levels; each '+' one more, and 'P.x' one more.
  std::string sum = "P.x";
  for (int i = 0; i < 99; ++i) sum += " + P.x";
  const SyntaxFacts f = scan_syntax(
      "void main() {\n  vec3 P = vec3(1.0);\n  float s = " + sum + ";\n}\n", ShaderStage::fragment);
  EXPECT_EQ(f.max_depth, 5 + 99 + 1);
  EXPECT_EQ(f.deepest_line, 3);
}

TEST(SyntaxScan, ParenthesesAddNoDepthButCallsDo) {
  const SyntaxFacts parens =
      scan_syntax("void main() { float x = ((((1.0)))); }\n", ShaderStage::fragment);
  const SyntaxFacts calls =
      scan_syntax("void main() { float x = abs(abs(abs(abs(1.0)))); }\n", ShaderStage::fragment);
  EXPECT_EQ(parens.max_depth, 5);
  EXPECT_EQ(calls.max_depth, 5 + 4);
}

TEST(SyntaxScan, AMillionOpenParenthesesEndTheScanWithoutACrash) {
  const std::string text = "void main() { float x = " + std::string(1000000, '(') + "1.0;\n}\n";
  const SyntaxFacts f = scan_syntax(text, ShaderStage::fragment);
  EXPECT_GT(f.max_depth, kMaxSyntaxDepth);
  EXPECT_TRUE(f.depth_is_lower_bound);
  // Under the bound the depth is exact.
  const SyntaxFacts shallow = scan_syntax(
      "void main() { float x = " + std::string(100, '(') + "1.0" + std::string(100, ')') + "; }\n",
      ShaderStage::fragment);
  EXPECT_FALSE(shallow.depth_is_lower_bound);
  EXPECT_EQ(shallow.max_depth, 5);
}

TEST(SyntaxScan, LoopsWithoutConditionOrExitAreFound) {
  const SyntaxFacts f = scan_syntax(
      "void main() {\n"                              // 1
      "  for (;;) { }\n"                             // 2
      "  while (true) { if (x > 1.0) break; }\n"     // 3
      "  while ((true)) { x += 1.0; }\n"             // 4
      "  do { x += 1.0; } while (true);\n"           // 5
      "  for (int i = 0; i < 4; ++i) { }\n"          // 6
      "  for (int i = 0; true; ++i) { discard; }\n"  // 7
      "}\n",
      ShaderStage::fragment);
  EXPECT_EQ(f.endless_loops, (std::vector<int>{2, 4, 5}));
}

TEST(SyntaxScan, CountersThatRunAwayFromTheirBoundAreFound) {
  const SyntaxFacts f = scan_syntax(
      "uniform int uCount;\n"                                            // 1
      "void main() {\n"                                                  // 2
      "  for (int i = 0; i < 8; i--) { x += 1.0; }\n"                    // 3 away
      "  for (float t = 1.0; t > 0.0; t += 0.1) { x += t; }\n"           // 4 away
      "  for (int j = 0; j < uCount; j += 0) { x += 1.0; }\n"            // 5 never moves
      "  for (int k = 0; 8 > k; --k) { x += float(k); }\n"               // 6 bound first
      "  for (int i = 0; i < 8; ++i) { x += 1.0; }\n"                    // 7 fine
      "  for (int i = 9; i < 8; i--) { x += 1.0; }\n"                    // 8 never entered
      "  for (int i = 0; i < 8; i--) { i += 2; }\n"                      // 9 body moves it
      "  for (int i = 0; i < 8; i--) { if (x > 1.0) break; }\n"          // 10 can leave
      "  for (int i = 0; i != 8; i--) { x += 1.0; }\n"                   // 11 != : not judged
      "  for (int i = 0; i < 8; i = i - 1) { x += 1.0; }\n"              // 12 not judged
      "}\n",
      ShaderStage::fragment);
  std::vector<int> lines;
  for (const RunawayLoop& loop : f.runaway_loops) lines.push_back(loop.line);
  EXPECT_EQ(lines, (std::vector<int>{3, 4, 5, 6}));
  ASSERT_FALSE(f.runaway_loops.empty());
  EXPECT_EQ(f.runaway_loops[0].counter, "i");
  EXPECT_EQ(f.runaway_loops[0].condition, "i < 8");
  EXPECT_EQ(f.runaway_loops[0].step, "i--");
  ASSERT_EQ(f.runaway_loops.size(), 4u);
  EXPECT_EQ(f.runaway_loops[2].step, "j += 0");
  EXPECT_EQ(f.runaway_loops[3].condition, "k < 8");
  EXPECT_TRUE(f.endless_loops.empty());
}

TEST(SyntaxScan, LocalArraysAreCountedInValues) {
  const SyntaxFacts f = scan_syntax(
      "const int K = 8;\n"
      "float table[16];\n"
      "uniform float uNotPrivate[100];\n"
      "struct S { vec3 a; float b[2]; };\n"
      "void main() {\n"
      "  vec4 big[K];\n"
      "  S many[10];\n"
      "  float plain;\n"
      "}\n",
      ShaderStage::fragment);
  ASSERT_EQ(f.private_arrays.size(), 3u);
  EXPECT_EQ(f.private_arrays[0].name, "table");
  EXPECT_EQ(f.private_arrays[0].components, 16);
  EXPECT_EQ(f.private_arrays[1].name, "big");
  EXPECT_EQ(f.private_arrays[1].components, 32);
  EXPECT_EQ(f.private_arrays[1].line, 6);
  EXPECT_EQ(f.private_arrays[2].components, 50);
}

TEST(SyntaxScan, HugeArraySizesSaturateInsteadOfOverflowing) {
  const SyntaxFacts f = scan_syntax(
      "void main() { float a[4000000000][4000000000][4000000000]; "
      "float b[99999999999999999999999]; }\n",
      ShaderStage::fragment);
  ASSERT_EQ(f.private_arrays.size(), 2u);
  EXPECT_EQ(f.private_arrays[0].components, 1LL << 40);
  EXPECT_GT(f.private_arrays[1].components, kMaxPrivateComponents);
}

TEST(SyntaxScan, MalformedTextGivesWhatCanBeFound) {
  const SyntaxFacts f = scan_syntax(
      "uniform vec4 uKd;\n"
      "void main( { ) ] } } }\n"
      "uniform vec3 uKs\n"
      "in",
      ShaderStage::fragment);
  ASSERT_NE(global(f, "uKd"), nullptr);
  EXPECT_EQ(global(f, "uKd")->type, "vec4");
  for (const char* text : {"", "{", "}", "(((", "uniform", "struct {", "layout(", "void f(",
                           "float x[", "for (", "void main() { for (;;", "#version 330\n"}) {
    scan_syntax(text, ShaderStage::fragment);  // ends, and throws nothing
  }
}

}  // namespace
}  // namespace sg::glsl
