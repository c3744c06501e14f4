// OSMesa and EGL render the same: on llvmpipe, every reference solution's
// render of every public and hidden scene agrees within its task's
// tolerance, and every correct alternative rendered through one backend
// passes against the references rendered through the other. (The
// calibration tests check the margins of the same, through the command.)
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>

#include "e2e_support.hpp"
#include "shadergrade/compare.hpp"

namespace sg {
void PrintTo(const AlternativeSpec& alternative, std::ostream* out);  // alternatives_test.cpp
}  // namespace sg

namespace sg::e2e {
namespace {

// Whether both graders render here. Only a build without OSMesa is a
// reason to skip; any other failure to make a context fails the test.
bool both_backends(std::string& why) {
  for (const char* name : {"osmesa", "egl"}) {
    auto info = grading1_grader_on(name).backend_info();
    if (!info) {
      why = std::string(name) + " cannot create a context here: " + info.diagnostics().to_string();
      if (why.find("this build has no OSMesa backend") == std::string::npos) ADD_FAILURE() << why;
      return false;
    }
  }
  return true;
}

std::vector<std::string> task_ids() {
  std::vector<std::string> ids;
  for (const TaskSpec& task : grading1_grader_on("osmesa").sheet().tasks) ids.push_back(task.id);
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
  Grader& osmesa = grading1_grader_on("osmesa");
  Grader& egl = grading1_grader_on("egl");
  EXPECT_EQ(osmesa.backend_info()->name, "osmesa");
  EXPECT_EQ(egl.backend_info()->name, "egl");
  const TaskSpec* task = osmesa.sheet().find_task(GetParam());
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

INSTANTIATE_TEST_SUITE_P(Sheet1, BackendsAgree, ::testing::ValuesIn(task_ids()),
                         [](const auto& param) { return param.param; });

std::vector<AlternativeSpec> catalogue() {
  auto alternatives =
      load_alternatives(source_dir() / "tests/data/alternatives/sheet1/alternatives.toml");
  if (!alternatives) return {};
  return alternatives.value();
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
  Grader& student = grading1_grader_on(student_backend);
  Grader& reference = grading1_grader_on(student_backend == "egl" ? "osmesa" : "egl");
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

INSTANTIATE_TEST_SUITE_P(Sheet1, AlternativeAcrossBackends,
                         ::testing::Combine(::testing::ValuesIn(catalogue()),
                                            ::testing::Values("egl", "osmesa")),
                         [](const auto& param) {
                           std::string name = std::get<0>(param.param).task + "_" +
                                              std::get<0>(param.param).id + "_on_" +
                                              std::get<1>(param.param);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace sg::e2e
