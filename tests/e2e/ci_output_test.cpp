// What CI on a student's repository reads: JUnit XML, GitHub's workflow
// commands and step summary, and the terminal's --quiet and --lang de.
#include <gtest/gtest.h>

#include <fstream>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

// Reference shaders, phong with a known mistake, and gamma with `gamma_frag`,
// in a folder whose name has a comma and a colon (both need escaping).
fs::path make_student(const fs::path& root, const std::string& gamma_frag) {
  const fs::path dir = root / "repo,with:odd name";
  fs::create_directories(dir);
  copy_shaders({reference1_dir(), reference1_dir() / "mistakes/phong/not-renormalised"}, dir);
  std::ofstream(dir / "gamma.frag") << gamma_frag;
  return dir;
}

const char* kBrokenGamma =
    "#version 330 core\nout vec4 fragColor;\nvoid main() {\n  fragColor = vec4(N, 1.0);\n}\n";

TEST(JunitReport, HasATestcasePerTaskAndSceneWithFailuresErrorsAndAttachments) {
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  const fs::path junit = root.path() / "junit.xml";
  CommandResult r =
      run_shadergrade("check --student '" + student.string() + "' --out '" +
                      (root.path() / "out").string() + "' --junit '" + junit.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string xml = read_file(junit).value_or("");
  ASSERT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u) << xml;
  // Four build testcases; the scenes of three built tasks; gamma's build errs.
  EXPECT_EQ(occurrences(xml, "name=\"build\""), 4);
  EXPECT_EQ(occurrences(xml, "<error type=\"error\""), 1);
  EXPECT_NE(xml.find("undeclared identifier"), std::string::npos);
  const int failures = occurrences(xml, "<failure ");
  EXPECT_GT(failures, 0);
  EXPECT_NE(xml.find("failures=\"" + std::to_string(failures) + "\""), std::string::npos);
  EXPECT_NE(xml.find("classname=\"sheet1.phong\" name=\"knot\"><failure"), std::string::npos);
  // Each failure's diff image, for GitLab, and the file is there.
  EXPECT_EQ(occurrences(xml, "[[ATTACHMENT|"), failures);
  const auto at = xml.find("[[ATTACHMENT|") + 13;
  const fs::path image = xml.substr(at, xml.find("]]", at) - at);
  EXPECT_TRUE(fs::exists(fs::path(source_dir()) / image) || fs::exists(image)) << image;
}

TEST(GithubActions, AnnotatesCompileErrorsEscapedAndWritesTheSummary) {
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  const fs::path summary = root.path() / "summary.md";
  CommandResult r = run_shadergrade(
      "check --student '" + student.string() + "' --out '" + (root.path() / "out").string() + "'",
      "GITHUB_ACTIONS=true GITHUB_STEP_SUMMARY='" + summary.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  // The folder's comma and colon are escaped in the file property.
  EXPECT_NE(r.output.find("::error file=" + root.path().string() +
                          "/repo%2Cwith%3Aodd name/gamma.frag,line=4,col=20,title=shadergrade%3A "
                          "gamma::'N' : undeclared identifier"),
            std::string::npos)
      << r.output;
  const std::string md = read_file(summary).value_or("");
  EXPECT_NE(md.find("| phong | fail |"), std::string::npos) << md;
  EXPECT_NE(md.find("| gamma | error | 0 / 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Normalise N in the fragment shader"), std::string::npos) << md;
}

TEST(GithubActions, StaysWithinTheRunnersLimitOfTenAnnotations) {
  // glslang stops at the first bad statement, which here gives three
  // messages; in all four tasks, twelve.
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  for (const char* task : {"gouraud", "phong", "normalmap"}) {
    std::ofstream(student / (std::string(task) + ".frag")) << kBrokenGamma;
  }
  CommandResult r = run_shadergrade(
      "check --student '" + student.string() + "' --out '" + (root.path() / "out").string() + "'",
      "GITHUB_ACTIONS=true GITHUB_STEP_SUMMARY=/dev/null");
  EXPECT_EQ(occurrences(r.output, "\n::error "), 10) << r.output;
  EXPECT_NE(r.output.find("::notice title=shadergrade::2 more messages"), std::string::npos)
      << r.output;
}

TEST(GithubActions, IsQuietOutsideActions) {
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  CommandResult r = run_shadergrade("check --task gamma --student '" + student.string() +
                                    "' --out '" + (root.path() / "out").string() + "'");
  EXPECT_EQ(r.output.find("::error"), std::string::npos) << r.output;
}

TEST(TerminalOptions, QuietShowsTasksAndMessagesButNoScenes) {
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  CommandResult r = run_shadergrade("check --quiet --student '" + student.string() + "' --out '" +
                                    (root.path() / "out").string() + "'");
  EXPECT_NE(r.output.find("phong      FAIL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("undeclared identifier"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("FAIL knot"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("total  "), std::string::npos) << r.output;
}

TEST(TerminalOptions, GermanGivesTaskTitlesAndHintsInGerman) {
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  CommandResult r = run_shadergrade("check --lang de --task phong --student '" + student.string() +
                                    "' --out '" + (root.path() / "out").string() + "'");
  EXPECT_NE(r.output.find("Phong-Shading (Beleuchtung pro Pixel)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Normieren Sie N im Fragment-Shader"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sg::e2e
