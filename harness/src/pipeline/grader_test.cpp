// The Grader above a fake backend (render.hpp): grading, the render cache,
// baked images standing in for absent reference shaders, views the sheet
// does not hold, render passes and the diagnosis, all without a GL driver.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "shadergrade/files.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/render.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

const char* kSheet = R"([sheet]
id = "fake"
version = "1"
reference = "reference"
student = "student"
baked_images = "images"

[interface]
attributes = [{ name = "aPos", type = "vec3", location = 0, semantic = "position" }]
outputs = [{ name = "outColor", type = "vec4", location = 0 }]
uniforms = [
  { name = "uMVP",  type = "mat4", source = "model_view_projection" },
  { name = "uTint", type = "vec3", source = "tint" },
]

[scene.a]
mesh = { kind = "cube" }
tint = [0.2, 0.3, 0.4]
resolution = [32, 32]

[scene.b]
mesh = { kind = "sphere", segments = 8, rings = 4 }
tint = [0.6, 0.1, 0.15]
resolution = [32, 32]

[[task]]
id = "t"
vertex = "t.vert"
fragment = "t.frag"
scenes = ["a", "b"]
)";

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uMVP;
void main() { gl_Position = uMVP * vec4(aPos, 1.0); }
)";

std::string fragment(const std::string& colour) {
  return "#version 330 core\nuniform vec3 uTint;\nout vec4 outColor;\nvoid main() { outColor = " +
         colour + "; }\n";
}

// A sheet in a folder of its own, with its reference and one other shader.
class FakeGrader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sg-grader-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    write(dir_ / "sheet.toml", kSheet);
    write(dir_ / "reference/t.vert", kVertex);
    write(dir_ / "reference/t.frag", fragment("vec4(uTint, 1.0)"));
    write(dir_ / "student/t.vert", kVertex);
    write(dir_ / "student/t.frag", fragment("vec4(uTint.bgr, 1.0)"));
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
  }

  SheetSpec sheet() const {
    auto loaded = load_sheet(dir_);
    EXPECT_TRUE(loaded.ok()) << loaded.diagnostics().to_string();
    return loaded.value();
  }

  // A grader on the fake backend, its calls counted in `counts`.
  std::unique_ptr<Grader> grader(std::shared_ptr<FakeBackendCounts> counts, bool cache = false,
                                 SheetSpec spec = {}) {
    GraderOptions options;
    if (cache) options.cache_dir = dir_ / "cache";
    auto g = std::make_unique<Grader>(spec.id.empty() ? sheet() : std::move(spec), options);
    g->use_backend(make_fake_backend(std::move(counts)));
    return g;
  }

  fs::path dir_;
};

TEST_F(FakeGrader, TheReferencePassesAndAnotherShaderFails) {
  auto counts = std::make_shared<FakeBackendCounts>();
  auto g = grader(counts);
  const TaskSpec& task = g->sheet().tasks[0];
  TaskResult own = g->run_task(task, dir_ / "reference");
  EXPECT_EQ(own.verdict, Verdict::pass) << own.diagnostics.to_string();
  EXPECT_EQ(own.points, task.points);
  ASSERT_EQ(own.scenes.size(), 2u);
  EXPECT_EQ(own.scenes[0].reference_origin, "rendered");
  // Each scene drawn for the reference and for the student; the reference's
  // program built once for both scenes.
  EXPECT_EQ(counts->draws, 4);

  TaskResult other = g->run_task(task, dir_ / "student");
  EXPECT_EQ(other.verdict, Verdict::fail);
  EXPECT_EQ(other.points, 0.0);
  // The references are kept in memory: only the student's scenes are drawn.
  EXPECT_EQ(counts->draws, 6);
  EXPECT_EQ(other.scenes[0].reference_origin, "rendered");
}

TEST_F(FakeGrader, ScenesDrawWhatTheirUniformsSay) {
  auto g = grader(std::make_shared<FakeBackendCounts>());
  const TaskSpec& task = g->sheet().tasks[0];
  auto a = g->reference(task, *g->sheet().find_scene("a"));
  auto b = g->reference(task, *g->sheet().find_scene("b"));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->image->pixels, b->image->pixels);
}

TEST_F(FakeGrader, ASecondGraderTakesTheReferencesFromTheCache) {
  auto first = std::make_shared<FakeBackendCounts>();
  (void)grader(first, /*cache=*/true)->run_task(sheet().tasks[0], dir_ / "student");
  EXPECT_EQ(first->draws, 4);

  auto second = std::make_shared<FakeBackendCounts>();
  auto g = grader(second, /*cache=*/true);
  TaskResult result = g->run_task(g->sheet().tasks[0], dir_ / "student");
  EXPECT_EQ(result.scenes[0].reference_origin, "cached");
  EXPECT_EQ(second->draws, 2);  // the student's scenes only

  // A changed scene is another key: its reference is drawn again.
  SheetSpec changed = sheet();
  changed.scenes[0].values["tint"].numbers = {0.9, 0.9, 0.9};
  auto third = std::make_shared<FakeBackendCounts>();
  auto h = grader(third, /*cache=*/true, changed);
  TaskResult again = h->run_task(h->sheet().tasks[0], dir_ / "student");
  EXPECT_EQ(again.scenes[0].reference_origin, "rendered");
  EXPECT_EQ(again.scenes[1].reference_origin, "cached");
}

// A check that runs once does not keep the references it read: a second
// reading comes from the cache folder, not from memory, and never from a
// new render; without a cache folder they are kept all the same.
TEST_F(FakeGrader, ReferencesNotRememberedAreReadAgainFromTheCache) {
  (void)grader(std::make_shared<FakeBackendCounts>(), /*cache=*/true)
      ->run_task(sheet().tasks[0], dir_ / "student");  // fills the cache

  GraderOptions options;
  options.cache_dir = dir_ / "cache";
  options.remember_references = false;
  auto counts = std::make_shared<FakeBackendCounts>();
  Grader g(sheet(), options);
  g.use_backend(make_fake_backend(counts));
  const TaskSpec& task = g.sheet().tasks[0];
  const SceneSpec& scene = *g.sheet().find_scene("a");
  auto first = g.reference(task, scene);
  auto second = g.reference(task, scene);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ(first->origin, "cached");
  EXPECT_EQ(second->origin, "cached");
  EXPECT_NE(first->image.get(), second->image.get());  // read twice, not shared
  EXPECT_EQ(first->image->pixels, second->image->pixels);
  EXPECT_EQ(counts->draws, 0);

  GraderOptions uncached;
  uncached.remember_references = false;
  auto drawn = std::make_shared<FakeBackendCounts>();
  Grader h(sheet(), uncached);
  h.use_backend(make_fake_backend(drawn));
  auto once = h.reference(task, scene);
  auto again = h.reference(task, scene);
  ASSERT_TRUE(once.ok() && again.ok());
  EXPECT_EQ(once->image.get(), again->image.get());
  EXPECT_EQ(drawn->draws, 1);
}

TEST_F(FakeGrader, BakedImagesStandInForAbsentReferenceShaders) {
  // Bake: the references' images where a kit keeps them.
  {
    auto g = grader(std::make_shared<FakeBackendCounts>());
    const TaskSpec& task = g->sheet().tasks[0];
    for (const auto& scene : g->sheet().scenes) {
      auto image = g->reference(task, scene);
      ASSERT_TRUE(image.ok());
      const fs::path path = baked_image_path(g->sheet(), task.id, scene.id);
      fs::create_directories(path.parent_path());
      ASSERT_FALSE(write_image(*image->image, path).has_errors());
    }
  }
  fs::remove_all(dir_ / "reference");
  auto counts = std::make_shared<FakeBackendCounts>();
  auto g = grader(counts);
  TaskResult result = g->run_task(g->sheet().tasks[0], dir_ / "student");
  ASSERT_EQ(result.scenes.size(), 2u);
  for (const auto& scene : result.scenes) EXPECT_EQ(scene.reference_origin, "baked");
  EXPECT_EQ(result.verdict, Verdict::fail);
  EXPECT_EQ(counts->draws, 2);  // the student's only

  // A view the sheet does not hold has no baked image: a baked one of the
  // sheet's own camera must not stand in for it.
  SceneSpec moved = g->sheet().scenes[0];
  moved.camera.eye = {2, 2, 2};
  auto reference = g->reference(g->sheet().tasks[0], moved);
  ASSERT_FALSE(reference.ok());
  EXPECT_NE(reference.diagnostics().to_string().find("for this view of scene 'a'"),
            std::string::npos)
      << reference.diagnostics().to_string();
}

TEST_F(FakeGrader, ASceneThatIsNotRenderedKeepsTheMessagesThatSayWhy) {
  // No reference shaders and no baked images: no scene can be compared.
  fs::remove_all(dir_ / "reference");
  auto g = grader(std::make_shared<FakeBackendCounts>());
  TaskResult result = g->run_task(g->sheet().tasks[0], dir_ / "student");
  ASSERT_EQ(result.scenes.size(), 2u);
  for (const auto& scene : result.scenes) {
    EXPECT_FALSE(scene.rendered);
    ASSERT_FALSE(scene.diagnostics.empty()) << scene.scene_id;
    // Its own messages, among the task's.
    EXPECT_NE(scene.diagnostics.to_string().find("scene '" + scene.scene_id + "'"),
              std::string::npos)
        << scene.diagnostics.to_string();
    EXPECT_NE(result.diagnostics.to_string().find(scene.diagnostics.to_string()),
              std::string::npos);
  }

  // A task that does not build tries no scene: nothing of its own to say.
  write(dir_ / "student/t.frag", "#version 330 core\nvoid main() { undeclared = 1; }\n");
  TaskResult broken = g->run_task(g->sheet().tasks[0], dir_ / "student");
  EXPECT_EQ(broken.verdict, Verdict::error);
  for (const auto& scene : broken.scenes) EXPECT_TRUE(scene.diagnostics.empty());
}

TEST_F(FakeGrader, AViewTheSheetDoesNotHoldIsDrawnAfreshAndNeverCached) {
  auto counts = std::make_shared<FakeBackendCounts>();
  auto g = grader(counts, /*cache=*/true);
  const TaskSpec& task = g->sheet().tasks[0];
  SceneSpec moved = g->sheet().scenes[0];
  auto files_in_cache = [&] {
    std::error_code ec;
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir_ / "cache", ec))
      n += e.is_regular_file() ? 1 : 0;
    return n;
  };
  for (int i = 0; i < 5; ++i) {
    moved.camera.eye.x += 0.1f;
    auto image = g->reference(task, moved);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    EXPECT_EQ(image->origin, "rendered");
  }
  EXPECT_EQ(counts->draws, 5);
  EXPECT_EQ(files_in_cache(), 0);
  // The sheet's own scene is drawn once and kept.
  (void)g->reference(task, g->sheet().scenes[0]);
  (void)g->reference(task, g->sheet().scenes[0]);
  EXPECT_EQ(counts->draws, 6);
  EXPECT_EQ(files_in_cache(), 1);
}

// A sheet whose task draws over a render pass of the sheet's own.
class FakeGraderWithAPass : public FakeGrader {
 protected:
  void SetUp() override {
    FakeGrader::SetUp();
    std::string text = kSheet;
    const std::string interface = "[interface]";
    text.insert(text.find(interface),
                "[pass.shadow]\nvertex = \"passes/depth.vert\"\nfragment = \"passes/depth.frag\"\n"
                "target = \"depth\"\nsize = 64\n"
                "camera = { eye = [0, 5, 0], target = [0, 0, 0], up = [0, 0, -1], ortho = 4 }\n\n");
    const std::string last_uniform = "  { name = \"uTint\", type = \"vec3\", source = \"tint\" },\n";
    text.insert(text.find(last_uniform) + last_uniform.size(),
                "  { name = \"uLight\", type = \"mat4\", source = \"pass.shadow.view_projection\" },\n"
                "  { name = \"uShadow\", type = \"sampler2DShadow\", texture = { pass = \"shadow\" } },\n");
    text += "passes = [\"shadow\"]\n";
    write(dir_ / "sheet.toml", text);
    write(dir_ / "passes/depth.vert", kVertex);
    write(dir_ / "passes/depth.frag", "#version 330 core\nvoid main() {}\n");
  }
};

TEST_F(FakeGraderWithAPass, ThePassIsDrawnBeforeEveryRenderAndBuiltOnce) {
  auto counts = std::make_shared<FakeBackendCounts>();
  auto g = grader(counts);
  const TaskSpec& task = g->sheet().tasks[0];
  ASSERT_EQ(task.passes, std::vector<std::string>{"shadow"});
  TaskResult own = g->run_task(task, dir_ / "reference");
  EXPECT_EQ(own.verdict, Verdict::pass) << own.diagnostics.to_string();
  EXPECT_EQ(counts->draws, 4);
  EXPECT_EQ(counts->pass_draws, 4);
  TaskResult other = g->run_task(task, dir_ / "student");
  EXPECT_EQ(other.verdict, Verdict::fail);
  EXPECT_EQ(counts->pass_draws, 6);
  // Each submission's program, the reference's as the solution, and the
  // pass's once for all.
  EXPECT_EQ(counts->programs_built, 4);
}

TEST_F(FakeGraderWithAPass, EditingAPassShaderDrawsTheReferencesAnew) {
  (void)grader(std::make_shared<FakeBackendCounts>(), /*cache=*/true)
      ->run_task(sheet().tasks[0], dir_ / "student");
  {
    auto g = grader(std::make_shared<FakeBackendCounts>(), /*cache=*/true);
    TaskResult again = g->run_task(g->sheet().tasks[0], dir_ / "student");
    EXPECT_EQ(again.scenes[0].reference_origin, "cached");
  }
  write(dir_ / "passes/depth.frag", "#version 330 core\nvoid main() { gl_FragDepth = 0.5; }\n");
  auto g = grader(std::make_shared<FakeBackendCounts>(), /*cache=*/true);
  TaskResult edited = g->run_task(g->sheet().tasks[0], dir_ / "student");
  for (const auto& scene : edited.scenes) EXPECT_EQ(scene.reference_origin, "rendered");
}

TEST_F(FakeGraderWithAPass, APassThatCannotBeReadIsTheSheetsErrorSaidOnce) {
  SheetSpec spec = sheet();
  fs::remove(dir_ / "passes/depth.frag");
  auto counts = std::make_shared<FakeBackendCounts>();
  auto g = grader(counts, /*cache=*/false, spec);
  TaskResult result = g->run_task(g->sheet().tasks[0], dir_ / "reference");
  EXPECT_EQ(result.verdict, Verdict::error);
  EXPECT_TRUE(result.reference_missing);
  const std::string said = result.diagnostics.to_string();
  EXPECT_NE(said.find("the sheet's pass 'shadow' does not build"), std::string::npos) << said;
  EXPECT_EQ(said.find("does not build"), said.rfind("does not build")) << said;
  EXPECT_EQ(counts->draws, 0);
  ASSERT_EQ(result.scenes.size(), 2u);
}

// The sheet with a catalogue of known mistakes: the diagnosis names the
// one a failing render is drawn like.
class FakeGraderWithMistakes : public FakeGrader {
 protected:
  void SetUp() override {
    FakeGrader::SetUp();
    std::string text = kSheet;
    text.replace(text.find("baked_images = \"images\"\n"), 0,
                 "mistakes = \"mistakes/mistakes.toml\"\n");
    write(dir_ / "sheet.toml", text);
    write(dir_ / "mistakes/mistakes.toml",
          "[[mistake]]\ntask = \"t\"\nid = \"swapped\"\ntitle = \"red and blue swapped\"\n"
          "hint = \"Swap them back.\"\nhint_de = \"Tausche sie zurueck.\"\n\n"
          "[[mistake]]\ntask = \"t\"\nid = \"grey\"\ntitle = \"no tint\"\n"
          "hint = \"Use uTint.\"\n\n"
          "[[mistake]]\ntask = \"t\"\nid = \"also-grey\"\ntitle = \"the tint's mean\"\n"
          "hint = \"Use uTint itself.\"\n");
    for (const char* id : {"swapped", "grey", "also-grey"}) {
      write(dir_ / "mistakes/t" / id / "t.vert", kVertex);
    }
    write(dir_ / "mistakes/t/swapped/t.frag", fragment("vec4(uTint.bgr, 1.0)"));
    // The fake backend draws a program by its sources' hash: these two draw
    // the same, as two mistakes can on a scene.
    write(dir_ / "mistakes/t/grey/t.frag", fragment("vec4(vec3(0.5), 1.0)"));
    write(dir_ / "mistakes/t/also-grey/t.frag", fragment("vec4(vec3(0.5), 1.0)"));
    write(dir_ / "grey/t.vert", kVertex);
    write(dir_ / "grey/t.frag", fragment("vec4(vec3(0.5), 1.0)"));
    write(dir_ / "unlike/t.vert", kVertex);
    write(dir_ / "unlike/t.frag", fragment("vec4(uTint.gbr * 0.25, 1.0)"));
  }
};

TEST_F(FakeGraderWithMistakes, AFailingRenderDrawnLikeAMistakeIsToldItsHint) {
  auto counts = std::make_shared<FakeBackendCounts>();
  auto g = grader(counts, /*cache=*/true);
  ASSERT_EQ(g->mistakes().size(), 3u) << g->mistakes_diagnostics().to_string();
  TaskResult result = g->run_task(g->sheet().tasks[0], dir_ / "student");  // uTint.bgr
  EXPECT_EQ(result.verdict, Verdict::fail);
  for (const SceneResult& scene : result.scenes) {
    ASSERT_TRUE(scene.mistake.has_value()) << scene.scene_id;
    EXPECT_EQ(scene.mistake->id, "swapped");
    EXPECT_EQ(scene.mistake->hint, "Swap them back.");
    EXPECT_EQ(in_language(scene.mistake->hint, scene.mistake->hint_translations, "de"), "Tausche sie zurueck.");
    EXPECT_TRUE(scene.mistake->drawn_the_same.empty());
  }
  // The mistakes' images are not kept in memory but in the cache: a second
  // student drawn like the same mistake draws only their own scenes.
  const int draws = counts->draws;
  (void)g->run_task(g->sheet().tasks[0], dir_ / "student");
  EXPECT_EQ(counts->draws, draws + 2);
}

TEST_F(FakeGraderWithMistakes, TwoMistakesThatDrawTheSameAreBothNamedAndTheHintSaysSo) {
  auto g = grader(std::make_shared<FakeBackendCounts>());
  TaskResult result = g->run_task(g->sheet().tasks[0], dir_ / "grey");
  for (const SceneResult& scene : result.scenes) {
    ASSERT_TRUE(scene.mistake.has_value()) << scene.scene_id;
    std::vector<std::string> named{scene.mistake->id};
    for (const auto& same : scene.mistake->drawn_the_same) named.push_back(same.id);
    std::sort(named.begin(), named.end());
    EXPECT_EQ(named, (std::vector<std::string>{"also-grey", "grey"})) << scene.scene_id;
    EXPECT_NE(scene.mistake->hint.find("looks the same"), std::string::npos)
        << scene.mistake->hint;
  }
}

// The second time, the mistakes are ranked from their cached 8-bit levels,
// the nearest read as images only then: the same matches, ties and errors.
TEST_F(FakeGraderWithMistakes, ADiagnosisFromTheCachedLevelsIsTheOneFromTheImages) {
  auto g = grader(std::make_shared<FakeBackendCounts>(), /*cache=*/true);
  auto matches = [&](const std::string& student) {
    std::vector<std::string> out;
    for (const SceneResult& scene : g->run_task(g->sheet().tasks[0], dir_ / student).scenes) {
      if (!scene.mistake) {
        out.push_back(scene.scene_id + ": none");
        continue;
      }
      std::string line = scene.scene_id + ": " + scene.mistake->id + " " +
                         std::to_string(scene.mistake->mean_error);
      for (const auto& same : scene.mistake->drawn_the_same) line += " = " + same.id;
      out.push_back(line);
    }
    return out;
  };
  for (const char* student : {"grey", "student", "unlike"}) {
    const std::vector<std::string> from_images = matches(student);
    ASSERT_FALSE(from_images.empty());
    EXPECT_EQ(matches(student), from_images) << student;
  }
}

TEST_F(FakeGraderWithMistakes, ARenderLikeNoMistakeIsToldNone) {
  auto g = grader(std::make_shared<FakeBackendCounts>());
  TaskResult result = g->run_task(g->sheet().tasks[0], dir_ / "unlike");
  EXPECT_EQ(result.verdict, Verdict::fail);
  for (const SceneResult& scene : result.scenes) {
    EXPECT_FALSE(scene.mistake.has_value()) << scene.scene_id << " named " << scene.mistake->id;
  }
  // The reference is never taken for a mistake.
  TaskResult own = g->run_task(g->sheet().tasks[0], dir_ / "reference");
  for (const SceneResult& scene : own.scenes) EXPECT_FALSE(scene.mistake.has_value());
}

}  // namespace
}  // namespace sg
