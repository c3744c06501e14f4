#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "shadergrade/spec.hpp"
#include "temp_dir.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

fs::path source_dir() { return SHADERGRADE_SOURCE_DIR; }

// A scene value as a vec3, NaN where the scene has none.
glm::vec3 v3(const SceneSpec& scene, const std::string& path) {
  return scene.vec3_value(path, glm::vec3(std::nanf("")));
}
float num(const SceneSpec& scene, const std::string& path) { return v3(scene, path).x; }

// An overlay as it would stand in grading/: its `sheet` is the course's
// public Sheet 1.
const char* kOverlay = R"(
[grading]
sheet = "../exercises/sheet1"

[scene.hidden-ball]
description = "a ball under an orange light"
mesh = { kind = "sphere", segments = 20, rings = 10 }
light = { position = [-2, 1, 3], color = [1, 0.5, 0.25] }

[[hidden]]
task = "phong"
scenes = ["hidden-ball"]

[[generate]]
tasks = ["gouraud", "phong"]
from = "sphere-lowpoly"
count = 2
seed = 31337
light.position = { min = [-3, 1, 1], max = [3, 4, 4] }
material.shininess = { min = 8, max = 128 }
)";

Result<SheetSpec> parse(const std::string& text) {
  return parse_sheet(text, "grading.toml", source_dir() / "grading");
}

// The 1-based line of `text` that holds `fragment` (its `nth` occurrence).
int line_with(const std::string& text, const std::string& fragment, int nth = 1) {
  std::size_t at = std::string::npos;
  for (int i = 0; i < nth; ++i) at = text.find(fragment, at == std::string::npos ? 0 : at + 1);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

bool has_message(const Diagnostics& d, const std::string& file, int line,
                 const std::string& fragment) {
  for (const auto& m : d)
    if (m.file == file && m.line == line && m.message.find(fragment) != std::string::npos)
      return true;
  return false;
}

bool has_error(const Diagnostics& d, int line, const std::string& fragment) {
  return has_message(d, "grading.toml", line, fragment);
}

std::vector<const SceneSpec*> hidden_of(const SheetSpec& sheet, const TaskSpec& task) {
  std::vector<const SceneSpec*> out;
  for (const auto& id : task.scenes)
    if (const SceneSpec* s = sheet.find_scene(id); s && s->hidden) out.push_back(s);
  return out;
}

using test_support::TempDir;

TEST(Grading, AnOverlayIsThePublicSheetWithHiddenScenesAppended) {
  auto public_sheet = load_sheet(source_dir() / "exercises/sheet1");
  ASSERT_TRUE(public_sheet.ok()) << public_sheet.diagnostics().to_string();
  auto sheet = parse(kOverlay);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_TRUE(sheet.diagnostics().empty()) << sheet.diagnostics().to_string();

  EXPECT_EQ(sheet->file, "grading.toml");
  EXPECT_EQ(sheet->grading_file, "grading.toml");
  EXPECT_TRUE(public_sheet->grading_file.empty());
  // Inherited: everything but the baked images, which would mix hidden
  // images into the students' folder.
  EXPECT_EQ(sheet->id, public_sheet->id);
  EXPECT_EQ(sheet->version, public_sheet->version);
  EXPECT_EQ(sheet->reference_dir, public_sheet->reference_dir);
  EXPECT_EQ(sheet->default_student_dir, public_sheet->default_student_dir);
  EXPECT_EQ(sheet->mistakes_file, public_sheet->mistakes_file);
  EXPECT_EQ(sheet->interface.uniforms.size(), public_sheet->interface.uniforms.size());
  EXPECT_FALSE(public_sheet->baked_images_dir.empty());
  EXPECT_TRUE(sheet->baked_images_dir.empty());

  ASSERT_EQ(sheet->tasks.size(), public_sheet->tasks.size());
  for (std::size_t i = 0; i < sheet->tasks.size(); ++i) {
    const TaskSpec& task = sheet->tasks[i];
    const TaskSpec& original = public_sheet->tasks[i];
    EXPECT_DOUBLE_EQ(task.tolerance.max_error_share, original.tolerance.max_error_share);
    // The public scenes first, unchanged, then the hidden ones.
    ASSERT_GE(task.scenes.size(), original.scenes.size());
    EXPECT_TRUE(std::equal(original.scenes.begin(), original.scenes.end(), task.scenes.begin()));
    for (const auto& id : original.scenes) EXPECT_FALSE(sheet->find_scene(id)->hidden) << id;
  }
  const TaskSpec* phong = sheet->find_task("phong");
  const std::vector<std::string> phong_hidden(phong->scenes.end() - 3, phong->scenes.end());
  EXPECT_EQ(phong_hidden, (std::vector<std::string>{"hidden-ball", "sphere-lowpoly-seed31337-1",
                                                    "sphere-lowpoly-seed31337-2"}));
  EXPECT_EQ(hidden_of(*sheet, *sheet->find_task("gouraud")).size(), 2u);
  EXPECT_TRUE(hidden_of(*sheet, *sheet->find_task("gamma")).empty());

  const SceneSpec* ball = sheet->find_scene("hidden-ball");
  ASSERT_NE(ball, nullptr);
  EXPECT_TRUE(ball->hidden);
  EXPECT_EQ(ball->line, line_with(kOverlay, "[scene.hidden-ball]"));
  EXPECT_EQ(ball->mesh.segments, 20);
  EXPECT_FLOAT_EQ(v3(*ball, "light.color").z, 0.25f);

  // A drawn scene is its base with the varied keys replaced.
  const SceneSpec* base = sheet->find_scene("sphere-lowpoly");
  const SceneSpec* drawn = sheet->find_scene("sphere-lowpoly-seed31337-1");
  ASSERT_NE(drawn, nullptr);
  EXPECT_TRUE(drawn->hidden);
  EXPECT_EQ(drawn->line, line_with(kOverlay, "[[generate]]"));
  EXPECT_EQ(drawn->mesh.canonical(), base->mesh.canonical());
  EXPECT_EQ(v3(*drawn, "light.color"), v3(*base, "light.color"));
  EXPECT_EQ(v3(*drawn, "material.kd"), v3(*base, "material.kd"));
  EXPECT_NE(v3(*drawn, "light.position"), v3(*base, "light.position"));
  EXPECT_NE(drawn->description.find("seed 31337"), std::string::npos) << drawn->description;
  for (int i = 1; i <= 2; ++i) {
    const SceneSpec* s = sheet->find_scene("sphere-lowpoly-seed31337-" + std::to_string(i));
    ASSERT_NE(s, nullptr);
    EXPECT_GE(num(*s, "material.shininess"), 8.0f);
    EXPECT_LT(num(*s, "material.shininess"), 128.0f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(v3(*s, "light.position")[c], glm::vec3(-3, 1, 1)[c]);
      EXPECT_LT(v3(*s, "light.position")[c], glm::vec3(3, 4, 4)[c]);
    }
  }
}

TEST(Grading, BakedImagesOfTheOverlayResolveAgainstIt) {
  auto sheet = parse(replaced(kOverlay, "[grading]\n", "[grading]\nbaked_images = \"images\"\n"));
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_EQ(sheet->baked_images_dir, (source_dir() / "grading/images").lexically_normal());
}

TEST(Grading, TheSameSeedDrawsTheSameScenesAndAnotherSeedOthers) {
  auto a = parse(kOverlay);
  auto b = parse(kOverlay);
  auto c = parse(replaced(kOverlay, "seed = 31337", "seed = 31338"));
  ASSERT_TRUE(a.ok() && b.ok() && c.ok()) << c.diagnostics().to_string();
  for (int i = 1; i <= 2; ++i) {
    const std::string n = std::to_string(i);
    const SceneSpec* sa = a->find_scene("sphere-lowpoly-seed31337-" + n);
    const SceneSpec* sb = b->find_scene("sphere-lowpoly-seed31337-" + n);
    const SceneSpec* sc = c->find_scene("sphere-lowpoly-seed31338-" + n);
    ASSERT_TRUE(sa && sb && sc);
    EXPECT_EQ(sa->canonical(), sb->canonical());
    EXPECT_NE(v3(*sa, "light.position"), v3(*sc, "light.position"));
    EXPECT_NE(num(*sa, "material.shininess"), num(*sc, "material.shininess"));
  }
  EXPECT_NE(v3(*a->find_scene("sphere-lowpoly-seed31337-1"), "light.position"),
            v3(*a->find_scene("sphere-lowpoly-seed31337-2"), "light.position"));

  // Drawing more scenes, or varying one more key, leaves the values drawn
  // before as they were: a tutor can extend a set without changing it.
  auto more = parse(replaced(replaced(kOverlay, "count = 2", "count = 3"), "material.shininess = {",
                             "material.ks = { min = [0, 0, 0], max = [1, 1, 1] }\nmaterial.shininess = {"));
  ASSERT_TRUE(more.ok()) << more.diagnostics().to_string();
  for (const char* id : {"sphere-lowpoly-seed31337-1", "sphere-lowpoly-seed31337-2"}) {
    EXPECT_EQ(v3(*more->find_scene(id), "light.position"), v3(*a->find_scene(id), "light.position")) << id;
    EXPECT_EQ(num(*more->find_scene(id), "material.shininess"), num(*a->find_scene(id), "material.shininess")) << id;
  }
  EXPECT_NE(more->find_scene("sphere-lowpoly-seed31337-3"), nullptr);
}

TEST(Grading, TheDrawIsPinnedToTheStandardsSequence) {
  // std::mt19937's outputs are fixed by the C++ standard; for seed 5489 the
  // first three are 3499211612, 581869302 and 3890346734. Their top 24 bits
  // give the light position of the first scene: the same on every machine.
  auto sheet =
      parse(replaced(replaced(kOverlay, "seed = 31337", "seed = 5489"),
                     "min = [-3, 1, 1], max = [3, 4, 4]", "min = [0, 0, 0], max = [1, 1, 1]"));
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  const SceneSpec* s = sheet->find_scene("sphere-lowpoly-seed5489-1");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(v3(*s, "light.position").x, static_cast<float>(3499211612u >> 8) * 0x1p-24f);
  EXPECT_EQ(v3(*s, "light.position").y, static_cast<float>(581869302u >> 8) * 0x1p-24f);
  EXPECT_EQ(v3(*s, "light.position").z, static_cast<float>(3890346734u >> 8) * 0x1p-24f);
}

TEST(Grading, UnknownKeysAreReportedWithLineAndSuggestion) {
  std::string text = replaced(kOverlay, "light.position = {", "light.positon = {");
  text = replaced(text, "sheet = ", "baked_image = \"x\"\nsheet = ");
  text = replaced(text, "[[hidden]]", "[[hiden]]");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "light.positon"), "did you mean 'light.position'"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "baked_image = "), "did you mean 'baked_images'"));
  EXPECT_TRUE(has_error(d, line_with(text, "[[hiden]]"), "did you mean 'hidden'"));
}

TEST(Grading, AHiddenIdMustNotBeAPublicOne) {
  const std::string text = replaced(kOverlay, "[scene.hidden-ball]", "[scene.knot]");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_error(sheet.diagnostics(), line_with(text, "[scene.knot]"),
                        "hidden scene 'knot' has the id of a public scene"))
      << sheet.diagnostics().to_string();
}

TEST(Grading, UnknownTasksAndScenesAreReported) {
  std::string text = replaced(kOverlay, "task = \"phong\"", "task = \"phnog\"");
  text = replaced(text, "scenes = [\"hidden-ball\"]", "scenes = [\"hidden-bal\", \"knot\"]");
  text = replaced(text, "tasks = [\"gouraud\", \"phong\"]", "tasks = [\"gouraud\", \"gama\"]");
  text = replaced(text, "from = \"sphere-lowpoly\"", "from = \"sphere-lowpolly\"");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "\"phnog\""),
                        "task 'phnog' is not defined; did you "
                        "mean 'phong'?"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "\"hidden-bal\""),
                        "hidden scene 'hidden-bal' is not defined; did you mean 'hidden-ball'?"));
  EXPECT_TRUE(has_error(d, line_with(text, "\"hidden-bal\""), "'knot' is a public scene"));
  EXPECT_TRUE(has_error(d, line_with(text, "\"gama\""), "did you mean 'gamma'?"));
  EXPECT_TRUE(has_error(d, line_with(text, "sphere-lowpolly"),
                        "scene 'sphere-lowpolly' is not defined; did you mean 'sphere-lowpoly'?"));
}

TEST(Grading, RangesAndCountsAreChecked) {
  std::string text = replaced(kOverlay, "max = [3, 4, 4]", "max = [3, 0, 4]");
  text = replaced(text, "min = 8, max = 128", "min = 200, max = 128");
  text += "\n[[generate]]\ntasks = [\"phong\"]\nfrom = \"knot\"\ncount = 0\nseed = 1\n";
  text += "\n[[generate]]\ntasks = [\"phong\"]\nfrom = \"knot\"\ncount = 65\nseed = -1\n";
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "max = [3, 0, 4]"),
                        "'light.position' of [[generate]] #1: min 1 exceeds max 0 (component y)"))
      << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "min = 200"), "min 200 exceeds max 128"));
  EXPECT_TRUE(has_error(d, line_with(text, "count = 0"), "'count' in [[generate]] #2 is 0"));
  EXPECT_TRUE(has_error(d, line_with(text, "count = 65"), "must lie between 1 and 64"));
  EXPECT_TRUE(has_error(d, line_with(text, "seed = -1"), "'seed' in [[generate]] #3"));
}

TEST(Grading, EveryErrorIsReportedAtOnce) {
  std::string text = replaced(kOverlay, "task = \"phong\"", "task = \"phnog\"");
  text = replaced(text, "count = 2", "count = 99");
  text = replaced(text, "description =", "descripton =");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_error(d, line_with(text, "phnog"), "'phnog'")) << d.to_string();
  EXPECT_TRUE(has_error(d, line_with(text, "count = 99"), "'count'"));
  EXPECT_TRUE(has_error(d, line_with(text, "descripton"), "did you mean 'description'"));
}

TEST(Grading, ScenesOfAGradingFileAreAlwaysHidden) {
  std::string text = replaced(kOverlay, "mesh = { kind = \"sphere\", segments = 20",
                              "hidden = false\nmesh = { kind = \"sphere\", segments = 20");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_error(sheet.diagnostics(), line_with(text, "hidden = false"), "drop 'hidden"))
      << sheet.diagnostics().to_string();
}

TEST(Grading, TheSameTaskAndSceneTwiceIsAnError) {
  std::string text = kOverlay;
  text += "\n[[hidden]]\ntask = \"phong\"\nscenes = [\"hidden-ball\"]\n";
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_error(sheet.diagnostics(), line_with(text, "scenes = [\"hidden-ball\"]", 2),
                        "task 'phong' already grades with scene 'hidden-ball'"))
      << sheet.diagnostics().to_string();
}

TEST(Grading, AGeneratedIdThatIsTakenIsAnError) {
  std::string text = kOverlay;
  text +=
      "\n[[generate]]\ntasks = [\"phong\"]\nfrom = \"sphere-lowpoly\"\ncount = 1\n"
      "seed = 31337\n";
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(has_error(sheet.diagnostics(), line_with(text, "[[generate]]", 2),
                        "'sphere-lowpoly-seed31337-1' is taken"))
      << sheet.diagnostics().to_string();
}

TEST(Grading, AnUngradedHiddenSceneIsAWarning) {
  std::string text = kOverlay;
  text += "\n[scene.spare]\nmesh = { kind = \"cube\" }\n";
  auto sheet = parse(text);
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_TRUE(has_message(sheet.diagnostics(), "grading.toml", line_with(text, "[scene.spare]"),
                          "graded by no task"))
      << sheet.diagnostics().to_string();
  EXPECT_TRUE(sheet->find_scene("spare")->hidden);
}

TEST(Grading, AnOverlayThatNamesItselfIsAnError) {
  const std::string text = replaced(kOverlay, "\"../exercises/sheet1\"", "\"grading.toml\"");
  auto sheet = parse(text);
  ASSERT_FALSE(sheet.ok());
  EXPECT_TRUE(
      has_error(sheet.diagnostics(), line_with(text, "sheet = "), "names this grading file itself"))
      << sheet.diagnostics().to_string();
}

TEST(Grading, ABrokenPublicSheetPassesItsDiagnosticsThrough) {
  TempDir dir;
  std::string public_text = "[sheet]\nid = \"x\"\nversion = \"1\"\nttile = \"typo\"\n";
  dir.write("public/sheet.toml", public_text);
  const std::string text =
      replaced(kOverlay, "\"../exercises/sheet1\"", "\"../public\"") + "\n[[hiden]]\n";
  dir.write("grading/sheet.toml", text);
  auto sheet = load_sheet(dir.path() / "grading/sheet.toml");
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  const std::string public_file = (dir.path() / "public/sheet.toml").string();
  const std::string grading_file = (dir.path() / "grading/sheet.toml").string();
  EXPECT_TRUE(has_message(d, public_file, 4, "did you mean 'title'")) << d.to_string();
  EXPECT_TRUE(has_message(d, grading_file, line_with(text, "sheet = "), "does not load"));
  // The overlay's own mistakes are still found.
  EXPECT_TRUE(has_message(d, grading_file, line_with(text, "[[hiden]]"), "unknown key 'hiden'"));
}

TEST(Grading, GradingFilesDoNotStack) {
  TempDir dir;
  dir.write("a.toml", "[grading]\nsheet = \"b.toml\"\n");
  dir.write("b.toml", "[grading]\nsheet = \"a.toml\"\n");
  auto sheet = load_sheet(dir.path() / "a.toml");
  ASSERT_FALSE(sheet.ok());
  const Diagnostics& d = sheet.diagnostics();
  EXPECT_TRUE(has_message(d, (dir.path() / "b.toml").string(), 1, "grading files do not stack"))
      << d.to_string();
  EXPECT_TRUE(has_message(d, (dir.path() / "a.toml").string(), 2, "does not load"));
}

TEST(Grading, TheCourseGradingFileLoads) {
  auto sheet = load_sheet(source_dir() / "grading/sheet1.toml");
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_TRUE(sheet.diagnostics().empty()) << sheet.diagnostics().to_string();
  EXPECT_TRUE(sheet->baked_images_dir.empty());
  std::set<std::string> ids;
  for (const auto& scene : sheet->scenes) EXPECT_TRUE(ids.insert(scene.id).second) << scene.id;
  ASSERT_EQ(sheet->tasks.size(), 4u);
  for (const auto& task : sheet->tasks) {
    const auto hidden = hidden_of(*sheet, task);
    int written = 0;
    for (const SceneSpec* s : hidden) written += s->id.find("-seed") == std::string::npos;
    EXPECT_GE(written, 3) << task.id;
    EXPECT_GE(hidden.size(), 4u) << task.id;
    EXPECT_LE(hidden.size(), 7u) << task.id;
    for (const SceneSpec* s : hidden) {
      // A normal-mapping or gamma scene without its texture tests nothing.
      if (task.id == "normalmap") {
        EXPECT_TRUE(s->images.count("normal_map")) << s->id;
      }
      if (task.id == "gamma") {
        EXPECT_TRUE(s->images.count("albedo_map")) << s->id;
      }
    }
  }
}

}  // namespace
}  // namespace sg
