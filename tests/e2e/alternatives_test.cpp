// Sheet 1's catalogue of correct alternatives holds what the sheet promises
// (that each passes every scene is the conformance suite's; against
// references from other renderers the calibration tests check them).
#include <gtest/gtest.h>

#include <map>

#include "e2e_support.hpp"


namespace sg::e2e {
namespace {

std::filesystem::path catalogue_file() {
  return source_dir() / "tests/data/alternatives/sheet1/alternatives.toml";
}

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
