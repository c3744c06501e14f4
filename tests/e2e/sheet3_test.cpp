// Sheet 3 (shadow mapping, environment mapping, a microfacet BRDF and tone
// mapping): what its catalogues promise, and that the passes the sheet draws
// are what its tasks read. What every sheet must hold (the references, baked
// images, alternatives, known mistakes and templates) is the conformance
// suite's, conformance_test.cpp; the margins are the calibration tests'.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

fs::path sheet3_dir() { return source_dir() / "exercises/sheet3"; }
fs::path reference3_dir() { return source_dir() / "reference/sheet3"; }

Grader& sheet3_grader() {
  static Grader* grader = make_grader(sheet3_dir()).release();
  return *grader;
}

std::vector<MistakeSpec> mistakes() {
  const SheetSpec& sheet = sheet3_grader().sheet();
  auto loaded = load_mistakes(sheet.mistakes_file, sheet.textures);
  EXPECT_TRUE(loaded.ok()) << loaded.diagnostics().to_string();
  return loaded ? loaded.value() : std::vector<MistakeSpec>{};
}

std::vector<AlternativeSpec> alternatives() {
  auto loaded =
      load_alternatives(source_dir() / "tests/data/alternatives/sheet3/alternatives.toml");
  EXPECT_TRUE(loaded.ok()) << loaded.diagnostics().to_string();
  return loaded ? loaded.value() : std::vector<AlternativeSpec>{};
}

// The bar of Sheets 1 and 2: five correct alternatives and eight known
// mistakes a task, each mistake with its German title and hint.
TEST(Sheet3Catalogues, HoldFiveAlternativesAndEightMistakesATask) {
  std::map<std::string, int> mistaken, correct;
  for (const auto& m : mistakes()) {
    ++mistaken[m.task];
    EXPECT_TRUE(m.title_translations.count("de")) << m.task << "/" << m.id;
    EXPECT_TRUE(m.hint_translations.count("de")) << m.task << "/" << m.id;
  }
  for (const auto& a : alternatives()) ++correct[a.task];
  for (const auto& task : sheet3_grader().sheet().tasks) {
    EXPECT_GE(mistaken[task.id], 8) << task.id;
    EXPECT_GE(correct[task.id], 5) << task.id;
  }
}

// The misconceptions the sheet is written to catch are in the catalogue.
TEST(Sheet3Catalogues, NameTheMisconceptionsTheSheetTeaches) {
  std::set<std::string> ids;
  for (const auto& m : mistakes()) ids.insert(m.task + "/" + m.id);
  for (const char* id : {
           "shadowmap/no-bias", "shadowmap/constant-bias", "shadowmap/no-divide-by-w",
           "shadowmap/no-remap", "shadowmap/pcf-texel-size", "shadowmap/comparison-reversed",
           "envmap/incident-reversed", "envmap/eye-space", "envmap/no-normal-matrix",
           "envmap/ior-inverted", "envmap/wrong-f0", "envmap/unnormalised-position",
           "microfacet/no-inverse-pi", "microfacet/roughness-not-squared",
           "microfacet/no-denominator", "microfacet/f0-not-metallic", "microfacet/no-n-dot-l",
           "microfacet/diffuse-not-reduced", "tonemap/gamma-before-curve",
           "tonemap/clamp-before-curve", "tonemap/exposure-twice", "tonemap/exposure-after-curve",
           "tonemap/not-encoded", "tonemap/per-luminance"}) {
    EXPECT_TRUE(ids.count(id)) << id << " is not in the catalogue";
  }
}

// Each task reads what a pass of the sheet draws, and only the tone-mapping
// task draws a full-screen triangle.
TEST(Sheet3Passes, EachTaskDrawsThePassesItReads) {
  const SheetSpec& sheet = sheet3_grader().sheet();
  const std::map<std::string, std::vector<std::string>> expected = {
      {"shadowmap", {"shadow"}}, {"envmap", {"environment"}}, {"microfacet", {}},
      {"tonemap", {"hdr"}}};
  for (const auto& [id, passes] : expected) {
    const TaskSpec* task = sheet.find_task(id);
    ASSERT_NE(task, nullptr) << id;
    EXPECT_EQ(task->passes, passes) << id;
    EXPECT_EQ(task->fullscreen, id == "tonemap") << id;
  }
}

// The passes matter: the reference solutions, drawn without the pass they
// read (the shadow map, the cube map, the float image), fail against the
// baked images, which were drawn with it.
TEST(Sheet3Passes, WithoutTheirPassTheReferencesFail) {
  for (const char* id : {"shadowmap", "envmap", "tonemap"}) {
    auto grader = make_grader(sheet3_dir(), [&](SheetSpec& spec, GraderOptions& options) {
      for (auto& task : spec.tasks)
        if (task.id == id) task.passes.clear();
      options.prefer_baked = true;
      options.cache_dir.clear();
    });
    const TaskSpec* task = grader->sheet().find_task(id);
    ASSERT_NE(task, nullptr) << id;
    TaskResult result = grader->run_task(*task, reference3_dir());
    EXPECT_LT(result.points, task->points) << id;
    for (const auto& scene : result.scenes)
      EXPECT_EQ(scene.reference_origin, "baked") << id << "/" << scene.scene_id;
  }
}

}  // namespace
}  // namespace sg::e2e
