// OSMesa and EGL render the same: on llvmpipe, every reference solution's
// render of every public and hidden scene of every sheet agrees within its
// task's tolerance, and every correct alternative rendered through one
// backend passes against the references rendered through the other. (The
// calibration tests check the margins of the same, through the command.)
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>

#include "e2e_support.hpp"
#include "shadergrade/compare.hpp"

namespace sg {
void PrintTo(const AlternativeSpec& alternative, std::ostream* out);  // e2e_support.cpp
}  // namespace sg

namespace sg::e2e {
namespace {

// Whether both graders render here. Only a build without OSMesa is a
// reason to skip; any other failure to make a context fails the test.
bool both_backends(std::string& why) {
  for (const char* name : {"osmesa", "egl"}) {
    auto info = grading_grader_on("sheet1", name).backend_info();
    if (!info) {
      why = std::string(name) + " cannot create a context here: " + info.diagnostics().to_string();
      if (why.find("this build has no OSMesa backend") == std::string::npos) ADD_FAILURE() << why;
      return false;
    }
  }
  return true;
}

const char* const kSheets[] = {"sheet1", "sheet2", "sheet3"};

// "sheet/task" for every task of every sheet.
std::vector<std::string> task_ids() {
  std::vector<std::string> ids;
  for (const char* sheet : kSheets) {
    for (const TaskSpec& task : grading_grader_on(sheet, "osmesa").sheet().tasks) {
      ids.push_back(std::string(sheet) + "/" + task.id);
    }
  }
  return ids;
}

class BackendsAgree : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string why;
    if (!both_backends(why)) GTEST_SKIP() << why;
  }
};

TEST_P(BackendsAgree, ReferenceRendersAreWithinTheTasksTolerance) {
  const std::string sheet = GetParam().substr(0, GetParam().find('/'));
  Grader& osmesa = grading_grader_on(sheet, "osmesa");
  Grader& egl = grading_grader_on(sheet, "egl");
  EXPECT_EQ(osmesa.backend_info()->name, "osmesa");
  EXPECT_EQ(egl.backend_info()->name, "egl");
  const TaskSpec* task = osmesa.sheet().find_task(GetParam().substr(sheet.size() + 1));
  ASSERT_NE(task, nullptr);
  const auto scenes = osmesa.scenes_of(*task);
  ASSERT_FALSE(scenes.empty());
  for (const SceneSpec* scene : scenes) {
    auto a = osmesa.render(*task, *scene, osmesa.sheet().reference_dir);
    auto b = egl.render(*task, *scene, egl.sheet().reference_dir);
    ASSERT_TRUE(a.ok()) << a.diagnostics().to_string();
    ASSERT_TRUE(b.ok()) << b.diagnostics().to_string();
    const Comparison c = compare_images(*a, *b, task->tolerance);
    EXPECT_TRUE(c.passed()) << task->id << "/" << scene->id << ": share " << c.differing_share
                            << ", mean " << c.stats.mean;
    std::printf("%s/%s: FLIP mean %.2e, max %.2e between OSMesa and EGL\n", task->id.c_str(),
                scene->id.c_str(), c.stats.mean, c.stats.max);
  }
}

INSTANTIATE_TEST_SUITE_P(AllSheets, BackendsAgree, ::testing::ValuesIn(task_ids()),
                         [](const auto& param) {
                           std::string name = param.param;
                           name[name.find('/')] = '_';
                           return name;
                         });

// The correct alternatives of every sheet; AlternativeSpec::dir names the
// sheet (tests/data/alternatives/<sheet>/<task>/<id>).
std::vector<AlternativeSpec> catalogue() {
  std::vector<AlternativeSpec> all;
  for (const char* sheet : kSheets) {
    auto alternatives =
        load_alternatives(source_dir() / "tests/data/alternatives" / sheet / "alternatives.toml");
    if (alternatives) all.insert(all.end(), alternatives->begin(), alternatives->end());
  }
  return all;
}

std::string sheet_of(const AlternativeSpec& alternative) {
  return alternative.dir.parent_path().parent_path().filename().string();
}

// Each alternative rendered through one backend, against the other's reference.
class AlternativeAcrossBackends
    : public ::testing::TestWithParam<std::tuple<AlternativeSpec, std::string>> {
 protected:
  void SetUp() override {
    std::string why;
    if (!both_backends(why)) GTEST_SKIP() << why;
  }
};

TEST_P(AlternativeAcrossBackends, PassesEverySceneAgainstTheOtherBackendsReference) {
  const auto& [alternative, student_backend] = GetParam();
  const std::string sheet = sheet_of(alternative);
  Grader& student = grading_grader_on(sheet, student_backend);
  Grader& reference = grading_grader_on(sheet, student_backend == "egl" ? "osmesa" : "egl");
  const TaskSpec* task = student.sheet().find_task(alternative.task);
  ASSERT_NE(task, nullptr) << alternative.task;
  for (const SceneSpec* scene : student.scenes_of(*task)) {
    auto rendered = student.render(*task, *scene, alternative.dir);
    ASSERT_TRUE(rendered.ok()) << rendered.diagnostics().to_string();
    auto expected = reference.render(*task, *scene, reference.sheet().reference_dir);
    ASSERT_TRUE(expected.ok()) << expected.diagnostics().to_string();
    const Comparison c = compare_images(*expected, *rendered, task->tolerance);
    EXPECT_TRUE(c.passed()) << alternative.task << "/" << alternative.id << " through "
                            << student_backend << " fails " << scene->id << ": share "
                            << c.differing_share << ", mean " << c.stats.mean;
  }
}

INSTANTIATE_TEST_SUITE_P(AllSheets, AlternativeAcrossBackends,
                         ::testing::Combine(::testing::ValuesIn(catalogue()),
                                            ::testing::Values("egl", "osmesa")),
                         [](const auto& param) {
                           std::string name = sheet_of(std::get<0>(param.param)) + "_" +
                                              std::get<0>(param.param).task + "_" +
                                              std::get<0>(param.param).id + "_on_" +
                                              std::get<1>(param.param);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace sg::e2e
