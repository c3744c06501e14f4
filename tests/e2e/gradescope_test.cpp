// `shadergrade kit --gradescope`: the autograder's zip holds what
// Gradescope's specification names and no solution, and what it holds
// grades a submission with the hidden scenes kept back until publication.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/submissions.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) { return read_file(path).value_or(std::string()); }

// One autograder for the whole suite: baking every scene takes a while.
const fs::path& autograder_source() {
  static const TempDir out;  // removed when the process ends
  static const fs::path source = [] {
    CommandResult r = run_shadergrade("kit --gradescope --sheet exercises/sheet1 --out '" +
                                      out.path().string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    Submission zip;
    zip.id = "autograder";
    zip.source = out.path() / "autograder.zip";
    zip.kind = Submission::Kind::zip;
    auto root = unpack_submission(zip, out.path() / "unzipped");
    EXPECT_TRUE(root) << root.diagnostics().to_string();
    return root ? *root : fs::path();
  }();
  return source;
}

TEST(GradescopeKit, HoldsTheScriptsTheHarnessAndTheGradingFileButNoSolution) {
  const fs::path& source = autograder_source();
  ASSERT_FALSE(source.empty());
  for (const char* file : {"setup.sh", "run_autograder", "CMakeLists.txt", "scripts/setup.sh",
                           "exercises/sheet1/sheet.toml", "grading/sheet1.toml",
                           "reference/sheet1/mistakes/mistakes.toml"}) {
    EXPECT_TRUE(fs::is_regular_file(source / file)) << file;
  }
  const std::string run = read_text(source / "run_autograder");
  EXPECT_NE(run.find("/autograder/submission"), std::string::npos);
  EXPECT_NE(run.find("/autograder/results/results.json"), std::string::npos);
  EXPECT_NE(run.find("student/sheet1"), std::string::npos);
  EXPECT_NE(run.find("--conceal-hidden"), std::string::npos);
  int shaders = 0, hidden_images = 0;
  for (const auto& entry : fs::recursive_directory_iterator(source)) {
    const std::string ext = entry.path().extension().string();
    if (entry.path().string().find("/reference/") != std::string::npos &&
        (ext == ".frag" || ext == ".vert"))
      ++shaders;
    if (ext == ".png" && entry.path().filename().string().starts_with("hidden-")) ++hidden_images;
  }
  EXPECT_EQ(shaders, 0);
  EXPECT_GT(hidden_images, 0);
  EXPECT_FALSE(fs::exists(source / "tests"));
  EXPECT_NE(read_text(source / "grading/sheet1.toml").find("baked_images = \"sheet1-images\""),
            std::string::npos);
}

// What run_autograder runs, on what the zip holds: the solutions get every
// point, the public scenes visible at once and the hidden ones after
// publication, under neutral names.
TEST(GradescopeKit, GradesFromItsBakedImagesWithHiddenScenesAfterPublication) {
  const fs::path& source = autograder_source();
  ASSERT_FALSE(source.empty());
  TempDir out;
  const fs::path results = out.path() / "results.json";
  CommandResult r = run_shadergrade(
      "check --sheet '" + (source / "grading/sheet1.toml").string() +
      "' --baked --conceal-hidden --student reference/sheet1 --images none --out '" +
      out.path().string() + "' --json '" + results.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(read_text(results));
  EXPECT_DOUBLE_EQ(json["score"].get<double>(), 40.0);
  double visible = 0, after = 0;
  for (const auto& test : json["tests"]) {
    (test["visibility"] == "visible" ? visible : after) += test["max_score"].get<double>();
    EXPECT_DOUBLE_EQ(test["score"].get<double>(), test["max_score"].get<double>()) << test.dump();
  }
  EXPECT_GT(after, 0.0);
  EXPECT_DOUBLE_EQ(visible + after, 40.0);
  EXPECT_EQ(json.dump().find("hidden-sphere-warm"), std::string::npos);
  EXPECT_NE(json["output"].get<std::string>().find("Public scenes:"), std::string::npos);
}

}  // namespace
}  // namespace sg::e2e
