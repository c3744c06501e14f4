#include "glsl/source_text.hpp"

#include <gtest/gtest.h>

namespace sg::glsl {
namespace {

TEST(PrepareSource, NormalisesLineEndingsAndKeepsLineCount) {
  const PreparedSource p = prepare_source("a.frag", "a\r\nb\rc\n\r\nd");
  EXPECT_EQ(p.text, "a\nb\nc\n\nd");
  EXPECT_TRUE(p.issues.empty());
  EXPECT_TRUE(p.compilable);
}

TEST(PrepareSource, StripsAndReportsBom) {
  const PreparedSource p = prepare_source("a.frag", "\xEF\xBB\xBF#version 330 core\n");
  EXPECT_EQ(p.text, "#version 330 core\n");
  ASSERT_EQ(p.issues.size(), 1u);
  // A warning: what follows the mark is the student's code, compiled as is.
  EXPECT_EQ(p.issues.items()[0].severity, Severity::warning);
  EXPECT_EQ(p.issues.items()[0].line, 1);
  EXPECT_TRUE(p.compilable);
}

TEST(PrepareSource, ReplacesNulAndCountsThem) {
  const PreparedSource p = prepare_source("a.frag", std::string("x\ny\0z\0\n", 7));
  EXPECT_EQ(p.text, "x\ny z \n");
  ASSERT_EQ(p.issues.size(), 1u);
  EXPECT_EQ(p.issues.items()[0].line, 2);
  EXPECT_EQ(p.issues.items()[0].column, 2);
  EXPECT_NE(p.issues.items()[0].message.find("and 1 more"), std::string::npos);
}

TEST(PrepareSource, EmptyAndBlankFilesAreNotCompiled) {
  EXPECT_FALSE(prepare_source("a.frag", "").compilable);
  EXPECT_FALSE(prepare_source("a.frag", " \r\n\t\n").compilable);
  EXPECT_TRUE(prepare_source("a.frag", "").issues.has_errors());
}

TEST(PrepareSource, BlanksLineDirectivesSoLinesStayThePhysicalOnes) {
  const PreparedSource p =
      prepare_source("a.frag", "#version 330 core\n  # line 100 7\n// #line 5\nx;\n");
  EXPECT_EQ(p.text, "#version 330 core\n" + std::string(14, ' ') + "\n// #line 5\nx;\n");
}

TEST(PrepareSource, ValidUtf8InCommentsIsFineInvalidIsAWarning) {
  EXPECT_TRUE(prepare_source("a.frag", "// caf\xC3\xA9 \xE2\x82\xAC\n").issues.empty());
  const PreparedSource p = prepare_source("a.frag", "x\n// \xC3\x28 bad\n");
  ASSERT_EQ(p.issues.size(), 1u);
  EXPECT_EQ(p.issues.items()[0].severity, Severity::warning);
  EXPECT_EQ(p.issues.items()[0].line, 2);
  EXPECT_EQ(p.issues.items()[0].column, 4);
}

TEST(FindVersion, SkipsCommentsAndReadsProfile) {
  const VersionDirective v = find_version("// a\n/* b\n c */\n  #  version 330 core // x\n");
  EXPECT_TRUE(v.found);
  EXPECT_EQ(v.line, 4);
  EXPECT_EQ(v.number, "330");
  EXPECT_EQ(v.profile, "core");
  EXPECT_FALSE(find_version("void main() {}\n#version 330 core\n").found);
  EXPECT_FALSE(find_version("#define X\n#version 330 core\n").found);
  EXPECT_EQ(find_version("#version 300 es").profile, "es");
}

TEST(CheckVersion, AcceptsOnlyTheRequiredOne) {
  const ValidationOptions o;
  EXPECT_TRUE(check_version("a", "#version 330 core\n", o).empty());
  EXPECT_TRUE(check_version("a", "#version 330\n", o).empty());
  for (const char* bad :
       {"#version 330 compatibility\n", "#version 450 core\n", "#version 300 es\n",
        "#version 110\n", "#version\n", "#version 330 cor\n", "void main(){}\n"}) {
    const Diagnostics d = check_version("a", bad, o);
    ASSERT_EQ(d.size(), 1u) << bad;
    EXPECT_NE(d.items()[0].message.find("`#version 330 core`"), std::string::npos) << bad;
  }
  ValidationOptions v410;
  v410.required_version = 410;
  EXPECT_TRUE(check_version("a", "#version 410 core\n", v410).empty());
  EXPECT_NE(
      check_version("a", "#version 330 core\n", v410).items()[0].message.find("GLSL 4.10 core"),
      std::string::npos);
}

TEST(SourceIndex, FindsDeclarationsNotUsesOrComments) {
  const SourceIndex index(
      "#version 330 core\n"                    // 1
      "#define uKd uKd\n"                      // 2
      "// uniform vec3 uKd;\n"                 // 3
      "/* uniform vec3 uKd; */\n"              // 4
      "float f(vec3 uKd) { return uKd.x; }\n"  // 5
      "layout(std140) uniform Material {\n"    // 6
      "  vec3 uKs;\n"                          // 7
      "};\n"                                   // 8
      "uniform mat4 uModel,\n"                 // 9
      "   uKd;\n"                              // 10
      "in vec3 vN;\n"                          // 11
      "void main() { vec3 vN2 = vN; }\n");     // 12
  EXPECT_EQ(index.find_declaration("uKd", {"uniform"}).line, 10);
  EXPECT_EQ(index.find_declaration("uKd", {"uniform"}).column, 4);
  EXPECT_EQ(index.find_declaration("uKs", {"uniform"}).line, 7);
  EXPECT_EQ(index.find_declaration("Material", {"uniform"}).line, 6);
  EXPECT_EQ(index.find_declaration("vN", {"in"}).line, 11);
  EXPECT_EQ(index.find_declaration("vN2", {"in"}).line, 12);  // falls back to any use
  EXPECT_EQ(index.find_declaration("nothing", {"in"}).line, 0);
  EXPECT_EQ(index.find_identifier("uModel").line, 9);
}

TEST(SanitizeUtf8, EscapesBadBytesAndControls) {
  EXPECT_EQ(sanitize_utf8("ok \xC3\xA9"), "ok \xC3\xA9");
  EXPECT_EQ(sanitize_utf8("a\x80"
                          "b"),
            "a\\x80b");
  EXPECT_EQ(sanitize_utf8(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(sanitize_utf8("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // a UTF-16 surrogate
}

}  // namespace
}  // namespace sg::glsl
