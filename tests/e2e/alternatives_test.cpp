// Every correct alternative in tests/data/alternatives/sheet1 gets full
// marks: it passes every public and hidden scene of its task. (Against
// references from other renderers it is checked by the calibration tests.)
#include <gtest/gtest.h>

#include <cctype>
#include <map>

#include "e2e_support.hpp"

namespace sg {
void PrintTo(const AlternativeSpec& alternative, std::ostream* out) {
  *out << alternative.task << "/" << alternative.id;
}
}  // namespace sg

namespace sg::e2e {
namespace {

std::filesystem::path catalogue_file() {
  return source_dir() / "tests/data/alternatives/sheet1/alternatives.toml";
}

std::vector<AlternativeSpec> catalogue() {
  auto alternatives = load_alternatives(catalogue_file());
  if (!alternatives) return {};
  return alternatives.value();
}

class CorrectAlternative : public ::testing::TestWithParam<AlternativeSpec> {};

TEST_P(CorrectAlternative, PassesEveryPublicAndHiddenScene) {
  const AlternativeSpec& alternative = GetParam();
  Grader& grader = grading1_grader();
  const TaskSpec* task = grader.sheet().find_task(alternative.task);
  ASSERT_NE(task, nullptr) << alternative.task;
  TaskResult result = grader.run_task(*task, alternative.dir);
  ASSERT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  int hidden = 0;
  for (const auto& scene : result.scenes) {
    hidden += scene.hidden ? 1 : 0;
    EXPECT_TRUE(scene.passed) << alternative.task << "/" << alternative.id << " fails "
                              << scene.scene_id << ": share " << scene.comparison.differing_share
                              << ", mean " << scene.comparison.stats.mean;
  }
  EXPECT_GE(hidden, 1) << "no hidden scene was graded";
  EXPECT_EQ(result.points, task->points);
}

INSTANTIATE_TEST_SUITE_P(Sheet1, CorrectAlternative, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<AlternativeSpec>& param_info) {
                           std::string name = param_info.param.task + "_" + param_info.param.id;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(AlternativeCatalogue, LoadsAndHasAtLeastFivePerTask) {
  auto loaded = load_alternatives(catalogue_file());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics().to_string();
  std::map<std::string, int> per_task;
  for (const auto& a : *loaded) ++per_task[a.task];
  for (const char* task : {"gouraud", "phong", "normalmap", "gamma"}) {
    EXPECT_GE(per_task[task], 5) << task;
  }
}

}  // namespace
}  // namespace sg::e2e
