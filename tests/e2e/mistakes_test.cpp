// Sheet 1's catalogue of known mistakes holds what the sheet promises (that
// each fails a public scene and is named is the conformance suite's).
#include <gtest/gtest.h>

#include <map>

#include "e2e_support.hpp"


namespace sg::e2e {
namespace {

std::vector<MistakeSpec> catalogue() {
  auto mistakes = load_mistakes(reference1_dir() / "mistakes/mistakes.toml");
  if (!mistakes) return {};
  return mistakes.value();
}

TEST(MistakeCatalogue, HasAtLeastSixPerTaskWithHints) {
  std::map<std::string, int> per_task;
  for (const auto& m : catalogue()) {
    ++per_task[m.task];
    EXPECT_TRUE(m.hint_translations.count("de")) << m.task << "/" << m.id << " has no German hint";
    EXPECT_TRUE(m.title_translations.count("de")) << m.task << "/" << m.id << " has no German title";
  }
  for (const char* task : {"gouraud", "phong", "normalmap", "gamma"}) {
    EXPECT_GE(per_task[task], 6) << task;
  }
}

}  // namespace
}  // namespace sg::e2e
