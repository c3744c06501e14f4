// What CI on a student's repository reads: JUnit XML, GitHub's workflow
// commands and step summary, GitHub Classroom's and PrairieLearn's result
// files, and the terminal's --quiet and --lang de.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/report.hpp"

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
  // Four build testcases and the scenes; gamma's build errs, so its scenes
  // are skipped.
  EXPECT_EQ(occurrences(xml, "name=\"build\""), 4);
  EXPECT_EQ(occurrences(xml, "<error type=\"error\""), 1);
  EXPECT_GT(occurrences(xml, "<skipped "), 0);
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

// The bytes base64 text stands for, decoded by coreutils' base64 rather
// than by anything of ours; "" when it is not valid base64.
std::string decoded(const std::string& text) {
  TempDir dir;
  std::ofstream(dir.path() / "encoded") << text;
  CommandResult r = run_command("base64 -d '" + (dir.path() / "encoded").string() + "'");
  return r.exit_code == 0 ? r.output : std::string();
}

// The JSON in the text; a discarded value (no object) when it is not JSON.
nlohmann::json parsed(const std::string& text) {
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

// `check --classroom` for the student folder: the exit code and the
// decoded result.
std::pair<int, nlohmann::json> classroom_check(const fs::path& root, const std::string& student) {
  const fs::path file = root / "classroom.b64";
  CommandResult r =
      run_shadergrade("check --student '" + student + "' --out '" + (root / "out").string() +
                      "' --classroom '" + file.string() + "'");
  const std::string encoded = read_file(file).value_or("");
  // The workflow passes it on as one line of a step output.
  EXPECT_EQ(encoded.find('\n'), std::string::npos);
  nlohmann::json json = parsed(decoded(encoded));
  EXPECT_TRUE(json.is_object()) << r.output << "\n" << encoded;
  return {r.exit_code, json};
}

double sum_of_scores(const nlohmann::json& tests, const char* key) {
  double sum = 0;
  for (const auto& t : tests) sum += t.value(key, -1000.0);
  return sum;
}

TEST(ClassroomReport, ReferenceSolutionsPassWithFullMarks) {
  TempDir root;
  auto [exit_code, j] = classroom_check(root.path(), "reference/sheet1");
  EXPECT_EQ(exit_code, 0);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["status"], "pass");
  EXPECT_DOUBLE_EQ(j["max_score"].get<double>(), 40.0);
  ASSERT_EQ(j["tests"].size(), 4u);
  EXPECT_DOUBLE_EQ(sum_of_scores(j["tests"], "score"), 40.0);
  for (const auto& t : j["tests"]) {
    EXPECT_EQ(t["status"], "pass") << t.dump();
    EXPECT_DOUBLE_EQ(t["score"].get<double>(), t["max_score"].get<double>());
    EXPECT_EQ(t["message"].get<std::string>().rfind("pass: ", 0), 0u) << t.dump();
  }
}

TEST(ClassroomReport, TemplatesFailWithNoPoints) {
  TempDir root;
  auto [exit_code, j] = classroom_check(root.path(), "student/sheet1");
  EXPECT_EQ(exit_code, 1);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["status"], "fail");
  EXPECT_DOUBLE_EQ(j["max_score"].get<double>(), 40.0);
  ASSERT_EQ(j["tests"].size(), 4u);
  EXPECT_DOUBLE_EQ(sum_of_scores(j["tests"], "score"), 0.0);
  for (const auto& t : j["tests"]) {
    EXPECT_NE(t["status"], "pass") << t.dump();
    EXPECT_LE(t["message"].get<std::string>().size(), 1000u);
    EXPECT_NE(t["message"].get<std::string>().find("Failing scenes: "), std::string::npos)
        << t.dump();
  }
}

TEST(ClassroomReport, CompileErrorIsATestInErrorWithItsMessage) {
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  auto [exit_code, j] = classroom_check(root.path(), student.string());
  EXPECT_EQ(exit_code, 1);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["status"], "fail");
  for (const auto& t : j["tests"]) {
    const std::string name = t["name"];
    const std::string message = t["message"];
    if (name.rfind("gamma:", 0) == 0) {
      EXPECT_EQ(t["status"], "error");
      EXPECT_NE(message.find("gamma.frag:4:20: error: 'N' : undeclared identifier"),
                std::string::npos)
          << message;
    } else if (name.rfind("phong:", 0) == 0) {
      EXPECT_EQ(t["status"], "fail");
      EXPECT_NE(message.find("Hint: "), std::string::npos) << message;
      EXPECT_NE(message.find("Normalise N in the fragment shader"), std::string::npos) << message;
    } else {
      EXPECT_EQ(t["status"], "pass") << t.dump();
    }
  }
}

TEST(ClassroomAndPrairieLearn, ACheckThatCannotGradeSaysSoInBothFiles) {
  // A task the sheet does not have, and a sheet that is not there.
  const std::pair<std::string, std::string> cases[] = {
      {"--task no-such-task", "there is no task 'no-such-task'"},
      {"--sheet exercises/no-such-sheet", "no-such-sheet"}};
  for (const auto& [options, message] : cases) {
    TempDir root;
    const fs::path classroom = root.path() / "classroom.b64";
    const fs::path prairielearn = root.path() / "results.json";
    CommandResult r =
        run_shadergrade("check --student reference/sheet1 " + options + " --out '" +
                        (root.path() / "out").string() + "' --classroom '" + classroom.string() +
                        "' --prairielearn '" + prairielearn.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    const nlohmann::json c = parsed(decoded(read_file(classroom).value_or("")));
    ASSERT_TRUE(c.is_object()) << r.output;
    EXPECT_EQ(c["status"], "error");
    ASSERT_EQ(c["tests"].size(), 1u);
    EXPECT_NE(c["tests"][0]["message"].get<std::string>().find(message), std::string::npos)
        << c.dump();
    const nlohmann::json p = parsed(read_file(prairielearn).value_or(""));
    ASSERT_TRUE(p.is_object()) << r.output;
    EXPECT_EQ(p["gradable"], false);
    EXPECT_NE(p["output"].get<std::string>().find(message), std::string::npos) << p.dump();
  }
}

// `check --prairielearn` for the student folder: the exit code and results.json.
std::pair<int, nlohmann::json> prairielearn_check(const fs::path& root,
                                                  const std::string& student) {
  const fs::path file = root / "results.json";
  CommandResult r =
      run_shadergrade("check --student '" + student + "' --out '" + (root / "out").string() +
                      "' --prairielearn '" + file.string() + "'");
  nlohmann::json json = parsed(read_file(file).value_or(""));
  EXPECT_TRUE(json.is_object()) << r.output;
  return {r.exit_code, json};
}

TEST(PrairieLearnReport, ReferenceSolutionsScoreOneWithoutImages) {
  TempDir root;
  auto [exit_code, j] = prairielearn_check(root.path(), "reference/sheet1");
  EXPECT_EQ(exit_code, 0);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["gradable"], true);
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 1.0);
  EXPECT_EQ(j["message"], "40 / 40 points, every task passes");
  ASSERT_EQ(j["tests"].size(), 4u);
  EXPECT_DOUBLE_EQ(sum_of_scores(j["tests"], "points"), 40.0);
  EXPECT_DOUBLE_EQ(sum_of_scores(j["tests"], "max_points"), 40.0);
  for (const auto& t : j["tests"]) {
    for (const char* key : {"name", "description", "message", "output"}) {
      EXPECT_TRUE(t.contains(key) && t[key].is_string()) << key << " " << t.dump();
    }
  }
  ASSERT_TRUE(j["images"].is_array());
  EXPECT_TRUE(j["images"].empty());
}

TEST(PrairieLearnReport, AKnownMistakeLosesPointsAndShowsTheDiffImages) {
  TempDir root;
  const fs::path student = make_student(root.path(), kBrokenGamma);
  auto [exit_code, j] = prairielearn_check(root.path(), student.string());
  EXPECT_EQ(exit_code, 1);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["gradable"], true);
  EXPECT_LT(j["score"].get<double>(), 1.0);
  EXPECT_GT(j["score"].get<double>(), 0.0);
  ASSERT_TRUE(j["images"].is_array());
  ASSERT_FALSE(j["images"].empty());
  EXPECT_LE(j["images"].size(), 8u);
  const std::string prefix = "data:image/png;base64,";
  for (const auto& image : j["images"]) {
    EXPECT_EQ(image["url"].get<std::string>().rfind(prefix, 0), 0u);
    EXPECT_EQ(image["label"].get<std::string>().rfind("phong/", 0), 0u) << image["label"];
  }
  EXPECT_LT(fs::file_size(root.path() / "results.json"), kPrairieLearnFileLimit);
  // The first image is the diff image of its scene, byte for byte.
  const std::string label = j["images"][0]["label"];
  const std::string scene = label.substr(0, label.find(':'));
  const std::string png = decoded(j["images"][0]["url"].get<std::string>().substr(prefix.size()));
  EXPECT_EQ(png.rfind("\x89PNG\r\n\x1a\n", 0), 0u);
  EXPECT_EQ(png, read_file(root.path() / "out" / (scene + "-diff.png")).value_or("")) << scene;
}

TEST(PrairieLearnReport, TemplatesStayUnderPrairieLearnsLimit) {
  // Every scene fails, and each diff image is a few hundred kilobytes.
  TempDir root;
  auto [exit_code, j] = prairielearn_check(root.path(), "student/sheet1");
  EXPECT_EQ(exit_code, 1);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["gradable"], true);
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 0.0);
  EXPECT_LT(fs::file_size(root.path() / "results.json"), kPrairieLearnFileLimit);
  ASSERT_TRUE(j["images"].is_array());
  EXPECT_FALSE(j["images"].empty());
  EXPECT_LE(j["images"].size(), kPrairieLearnImageLimit);
  EXPECT_NE(j["output"].get<std::string>().find("Diff images of "), std::string::npos)
      << j["output"];
}

TEST(ClassroomAndPrairieLearn, ConcealedHiddenScenesKeepTheirNamesAndImagesToThemselves) {
  TempDir root;
  const fs::path classroom = root.path() / "classroom.b64";
  const fs::path prairielearn = root.path() / "results.json";
  CommandResult r = run_shadergrade(
      "check --sheet grading/sheet1.toml --task phong --conceal-hidden "
      "--student reference/sheet1/mistakes/phong/light-reversed --out '" +
      (root.path() / "out").string() + "' --classroom '" + classroom.string() +
      "' --prairielearn '" + prairielearn.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string classroom_json = decoded(read_file(classroom).value_or(""));
  const std::string prairielearn_json = read_file(prairielearn).value_or("");
  for (const std::string* text : {&classroom_json, &prairielearn_json}) {
    EXPECT_TRUE(parsed(*text).is_object());
    EXPECT_NE(text->find("hidden-1"), std::string::npos) << *text;
    EXPECT_EQ(text->find("hidden-sphere-warm"), std::string::npos);
  }
  const nlohmann::json j = parsed(prairielearn_json);
  ASSERT_FALSE(j["images"].empty());
  for (const auto& image : j["images"]) {
    EXPECT_EQ(image["label"].get<std::string>().find("hidden"), std::string::npos)
        << image["label"];
  }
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
  EXPECT_NE(r.output.find("Normiere N im Fragment-Shader"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sg::e2e
