// Every known mistake in reference/sheet1/mistakes loses points: it fails at
// least one public scene of its task, and on some failing scene the
// diagnosis names it. The cases are the catalogue's entries.
#include <gtest/gtest.h>

#include <cctype>
#include <map>

#include "e2e_support.hpp"

namespace sg {
// Names the case in test listings instead of dumping its bytes.
void PrintTo(const MistakeSpec& mistake, std::ostream* out) {
  *out << mistake.task << "/" << mistake.id;
}
}  // namespace sg

namespace sg::e2e {
namespace {

std::vector<MistakeSpec> catalogue() {
  auto mistakes = load_mistakes(reference1_dir() / "mistakes/mistakes.toml");
  if (!mistakes) return {};
  return mistakes.value();
}

class KnownMistake : public ::testing::TestWithParam<MistakeSpec> {};

TEST_P(KnownMistake, FailsAtLeastOnePublicScene) {
  const MistakeSpec& mistake = GetParam();
  Grader& grader = sheet1_grader();
  const TaskSpec* task = grader.sheet().find_task(mistake.task);
  ASSERT_NE(task, nullptr) << mistake.task;
  TaskResult result = grader.run_task(*task, mistake.dir);
  ASSERT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  ASSERT_FALSE(result.scenes.empty());
  int failed_public = 0, named = 0;
  std::string summary;
  for (const auto& scene : result.scenes) {
    if (!scene.passed && !scene.hidden) ++failed_public;
    if (scene.mistake && scene.mistake->id == mistake.id) ++named;
    summary += scene.scene_id + ": share " + std::to_string(scene.comparison.differing_share) +
               " mean " + std::to_string(scene.comparison.stats.mean) + ", diagnosis " +
               (scene.mistake ? scene.mistake->id : std::string("none")) + "\n";
  }
  EXPECT_GE(failed_public, 1) << mistake.task << "/" << mistake.id << " passes every scene:\n"
                              << summary;
  EXPECT_LT(result.points, task->points);
  EXPECT_GE(named, 1) << "the diagnosis never names " << mistake.task << "/" << mistake.id << ":\n"
                      << summary;
}

// The diagnosis stays quiet where it should: a passing render gets none, and
// a render unlike every known mistake (the flat-colour template) gets none.
TEST(Diagnosis, NamesNoMistakeForTheTemplates) {
  Grader& grader = sheet1_grader();
  CheckResult result = grader.check(source_dir() / "student/sheet1");
  ASSERT_FALSE(result.tasks.empty());
  for (const auto& task : result.tasks) {
    for (const auto& scene : task.scenes) {
      EXPECT_FALSE(scene.passed) << task.task_id << "/" << scene.scene_id;
      EXPECT_FALSE(scene.mistake.has_value())
          << task.task_id << "/" << scene.scene_id << " named " << scene.mistake->id;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sheet1, KnownMistake, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<MistakeSpec>& param_info) {
                           std::string name = param_info.param.task + "_" + param_info.param.id;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(MistakeCatalogue, HasAtLeastSixPerTaskWithHints) {
  std::map<std::string, int> per_task;
  for (const auto& m : catalogue()) {
    ++per_task[m.task];
    EXPECT_FALSE(m.hint_de.empty()) << m.task << "/" << m.id << " has no German hint";
  }
  for (const char* task : {"gouraud", "phong", "normalmap", "gamma"}) {
    EXPECT_GE(per_task[task], 6) << task;
  }
}

}  // namespace
}  // namespace sg::e2e
