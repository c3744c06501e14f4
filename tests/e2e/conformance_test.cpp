// The conformance suite: what every sheet under exercises/ must hold, run on
// each one that is there. A new sheet is tested by adding its files; no test
// code names it.
//
// For each sheet (its grading/<sheet>.toml when there is one, for the hidden
// scenes):
// - the reference passes every public and hidden scene, exactly;
// - the reference draws what the committed baked images show;
// - every known mistake fails a public scene and is named on one;
// - every correct alternative passes every scene;
// - the templates score 0, without crashing, and are taken for no mistake;
// - the kit holds no solution and names no hidden scene;
// - its German titles and hints address the student with du.
// The calibration margin is the calibration tests' (tests/CMakeLists.txt),
// which are made for every sheet found likewise.
//
// The sheets are this repository's, or with SHADERGRADE_COURSE set those of
// that course folder (laid out as this one: exercises/, reference/,
// grading/, tests/data/alternatives/), as the test of `new-sheet` runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <regex>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

fs::path course_dir() {
  const char* course = std::getenv("SHADERGRADE_COURSE");
  return course && *course ? fs::path(course) : source_dir();
}

bool own_course() { return course_dir() == source_dir(); }

// The sheets: every folder of exercises/ with a sheet.toml, by name.
std::vector<std::string> sheets() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(course_dir() / "exercises", ec)) {
    if (e.is_directory() && fs::is_regular_file(e.path() / "sheet.toml")) {
      out.push_back(e.path().filename().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

fs::path grading_file(const std::string& sheet) {
  return course_dir() / "grading" / (sheet + ".toml");
}

// The sheet with its hidden scenes where it has a grading file.
fs::path graded_spec(const std::string& sheet) {
  std::error_code ec;
  return fs::is_regular_file(grading_file(sheet), ec) ? grading_file(sheet)
                                                       : course_dir() / "exercises" / sheet;
}

const SheetSpec& public_sheet(const std::string& sheet) {
  static auto* loaded = new std::map<std::string, SheetSpec>;
  auto it = loaded->find(sheet);
  if (it == loaded->end()) {
    auto spec = load_sheet(course_dir() / "exercises" / sheet);
    it = loaded->emplace(sheet, spec ? spec.value() : SheetSpec{}).first;
  }
  return it->second;
}

// One grader per sheet for the binary (see e2e_support.cpp on why they
// live to the end).
Grader& graded(const std::string& sheet) {
  static auto* graders = new std::map<std::string, Grader*>;
  Grader*& grader = (*graders)[sheet];
  if (grader == nullptr) grader = make_grader(graded_spec(sheet)).release();
  return *grader;
}

Grader& public_grader(const std::string& sheet) {
  static auto* graders = new std::map<std::string, Grader*>;
  Grader*& grader = (*graders)[sheet];
  if (grader == nullptr) grader = make_grader(course_dir() / "exercises" / sheet).release();
  return *grader;
}

std::string case_name(std::string name) {
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

std::string summary(const TaskResult& result) {
  std::string out;
  for (const auto& scene : result.scenes) {
    out += scene.scene_id + (scene.hidden ? " (hidden)" : "") + ": share " +
           std::to_string(scene.comparison.differing_share) + " mean " +
           std::to_string(scene.comparison.stats.mean) + ", diagnosis " +
           (scene.mistake ? scene.mistake->id : std::string("none")) + "\n";
  }
  return out;
}

struct TaskCase {
  std::string sheet, task;
};
struct MistakeCase {
  std::string sheet;
  MistakeSpec mistake;
};
struct AlternativeCase {
  std::string sheet;
  AlternativeSpec alternative;
};

std::vector<TaskCase> task_cases() {
  std::vector<TaskCase> out;
  for (const auto& sheet : sheets())
    for (const auto& task : public_sheet(sheet).tasks) out.push_back({sheet, task.id});
  return out;
}

std::vector<MistakeCase> mistake_cases() {
  std::vector<MistakeCase> out;
  for (const auto& sheet : sheets()) {
    const SheetSpec& spec = public_sheet(sheet);
    if (spec.mistakes_file.empty()) continue;
    auto loaded = load_mistakes(spec.mistakes_file, spec.textures);
    if (!loaded) continue;
    for (const auto& m : *loaded) out.push_back({sheet, m});
  }
  return out;
}

std::vector<AlternativeCase> alternative_cases() {
  std::vector<AlternativeCase> out;
  for (const auto& sheet : sheets()) {
    auto loaded = load_alternatives(course_dir() / "tests/data/alternatives" / sheet /
                                    "alternatives.toml");
    if (!loaded) continue;
    for (const auto& a : *loaded) out.push_back({sheet, a});
  }
  return out;
}

// Names the cases in test listings instead of dumping their bytes.
void PrintTo(const TaskCase& c, std::ostream* out) { *out << c.sheet << "/" << c.task; }
void PrintTo(const MistakeCase& c, std::ostream* out) {
  *out << c.sheet << "/" << c.mistake.task << "/" << c.mistake.id;
}
void PrintTo(const AlternativeCase& c, std::ostream* out) {
  *out << c.sheet << "/" << c.alternative.task << "/" << c.alternative.id;
}

TEST(Conformance, FindsEverySheet) {
  const auto found = sheets();
  ASSERT_GE(found.size(), own_course() ? 2u : 1u) << course_dir();
  for (const auto& sheet : found) {
    auto spec = load_sheet(course_dir() / "exercises" / sheet);
    EXPECT_TRUE(spec.ok()) << sheet << ": " << spec.diagnostics().to_string();
    auto graded_sheet = load_sheet(graded_spec(sheet));
    EXPECT_TRUE(graded_sheet.ok()) << sheet << ": " << graded_sheet.diagnostics().to_string();
  }
}

class ConformanceReference : public ::testing::TestWithParam<TaskCase> {};

TEST_P(ConformanceReference, PassesEveryPublicAndHiddenSceneExactly) {
  Grader& grader = graded(GetParam().sheet);
  const TaskSpec* task = grader.sheet().find_task(GetParam().task);
  ASSERT_NE(task, nullptr);
  TaskResult result = grader.run_task(*task, grader.sheet().reference_dir);
  EXPECT_TRUE(result.diagnostics.empty()) << result.diagnostics.to_string();
  EXPECT_EQ(result.verdict, Verdict::pass) << summary(result);
  EXPECT_DOUBLE_EQ(result.points, task->points);
  for (const auto& scene : result.scenes) {
    // Rendered twice through the same path, the images agree exactly.
    EXPECT_EQ(scene.comparison.differing_pixels, 0) << scene.scene_id;
    EXPECT_LT(scene.comparison.stats.mean, 1e-6) << scene.scene_id;
  }
}

// The baked images a student's kit grades against are what the reference
// draws now: a change to a scene, an asset, the contract or the texture code
// that forgot `shadergrade bake` fails here.
TEST_P(ConformanceReference, DrawsWhatItsBakedImagesShow) {
  auto grader = make_grader(course_dir() / "exercises" / GetParam().sheet,
                            [](SheetSpec&, GraderOptions& options) {
                              options.prefer_baked = true;
                              options.cache_dir.clear();
                            });
  const TaskSpec* task = grader->sheet().find_task(GetParam().task);
  ASSERT_NE(task, nullptr);
  TaskResult result = grader->run_task(*task, grader->sheet().reference_dir);
  EXPECT_TRUE(result.diagnostics.empty()) << result.diagnostics.to_string();
  for (const auto& scene : result.scenes) {
    EXPECT_EQ(scene.reference_origin, "baked") << scene.scene_id;
    EXPECT_TRUE(scene.passed) << scene.scene_id << "\n" << summary(result);
  }
}

INSTANTIATE_TEST_SUITE_P(EverySheet, ConformanceReference, ::testing::ValuesIn(task_cases()),
                         [](const ::testing::TestParamInfo<TaskCase>& info) {
                           return case_name(info.param.sheet + "_" + info.param.task);
                         });

class ConformanceMistake : public ::testing::TestWithParam<MistakeCase> {};

TEST_P(ConformanceMistake, FailsAPublicSceneAndIsNamed) {
  const std::string& sheet = GetParam().sheet;
  const MistakeSpec& mistake = GetParam().mistake;
  // A mistake in the textures is the reference's shaders drawn with the
  // mistaken textures, graded against the references baked with the right
  // ones (as a tutor's own wrongly made assets would be).
  std::unique_ptr<Grader> own;
  if (mistake.textures) {
    own = make_grader(course_dir() / "exercises" / sheet,
                      [&](SheetSpec& spec, GraderOptions& options) {
                        spec.textures = *mistake.textures;
                        options.prefer_baked = true;
                      });
  }
  Grader& grader = own ? *own : public_grader(sheet);
  const TaskSpec* task = grader.sheet().find_task(mistake.task);
  ASSERT_NE(task, nullptr) << mistake.task;
  TaskResult result = grader.run_task(*task, mistake.dir);
  ASSERT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  ASSERT_FALSE(result.scenes.empty());
  int failed_public = 0, named = 0;
  for (const auto& scene : result.scenes) {
    if (!scene.passed && !scene.hidden) ++failed_public;
    if (scene.mistake && scene.mistake->id == mistake.id) ++named;
  }
  EXPECT_GE(failed_public, 1) << mistake.id << " passes every public scene:\n" << summary(result);
  EXPECT_LT(result.points, task->points);
  EXPECT_GE(named, 1) << "the diagnosis never names " << mistake.id << ":\n" << summary(result);
}

INSTANTIATE_TEST_SUITE_P(EverySheet, ConformanceMistake, ::testing::ValuesIn(mistake_cases()),
                         [](const ::testing::TestParamInfo<MistakeCase>& info) {
                           return case_name(info.param.sheet + "_" + info.param.mistake.task +
                                            "_" + info.param.mistake.id);
                         });

class ConformanceAlternative : public ::testing::TestWithParam<AlternativeCase> {};

TEST_P(ConformanceAlternative, PassesEveryPublicAndHiddenScene) {
  const AlternativeSpec& alternative = GetParam().alternative;
  Grader& grader = graded(GetParam().sheet);
  const TaskSpec* task = grader.sheet().find_task(alternative.task);
  ASSERT_NE(task, nullptr) << alternative.task;
  TaskResult result = grader.run_task(*task, alternative.dir);
  ASSERT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  for (const auto& scene : result.scenes) {
    EXPECT_TRUE(scene.passed) << alternative.id << " fails " << scene.scene_id << "\n"
                              << summary(result);
  }
  EXPECT_EQ(result.points, task->points);
}

INSTANTIATE_TEST_SUITE_P(EverySheet, ConformanceAlternative,
                         ::testing::ValuesIn(alternative_cases()),
                         [](const ::testing::TestParamInfo<AlternativeCase>& info) {
                           return case_name(info.param.sheet + "_" +
                                            info.param.alternative.task + "_" +
                                            info.param.alternative.id);
                         });

class ConformanceSheet : public ::testing::TestWithParam<std::string> {};

// The diagnosis stays quiet where it should: a template is unlike every
// known mistake.
TEST_P(ConformanceSheet, TemplatesScoreZeroWithoutCrashingAndResembleNoMistake) {
  Grader& grader = public_grader(GetParam());
  ASSERT_FALSE(grader.sheet().default_student_dir.empty());
  CheckResult result = grader.check(grader.sheet().default_student_dir);
  ASSERT_EQ(result.tasks.size(), grader.sheet().tasks.size());
  for (const auto& task : result.tasks) {
    EXPECT_NE(task.verdict, Verdict::crash) << task.task_id;
    EXPECT_NE(task.verdict, Verdict::timeout) << task.task_id;
    EXPECT_EQ(task.points, 0.0) << task.task_id;
    for (const auto& scene : task.scenes) {
      EXPECT_FALSE(scene.passed) << task.task_id << "/" << scene.scene_id;
      EXPECT_FALSE(scene.mistake.has_value())
          << task.task_id << "/" << scene.scene_id << " named " << scene.mistake->id;
    }
  }
}

TEST_P(ConformanceSheet, ItsKitHoldsNoSolutionAndNamesNoHiddenScene) {
  const std::string sheet = GetParam();
  TempDir dir;
  const fs::path kit = dir.path() / "kit";
  CommandResult made = run_shadergrade("kit --sheet '" +
                                       (course_dir() / "exercises" / sheet).string() +
                                       "' --out '" + kit.string() + "'");
  ASSERT_EQ(made.exit_code, 0) << made.output;
  std::vector<std::string> secret;
  const fs::path reference = public_sheet(sheet).reference_dir;
  for (const auto& e : fs::recursive_directory_iterator(reference)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".vert" || ext == ".frag")) {
      secret.push_back(read_file(e.path()).value_or(""));
    }
  }
  ASSERT_FALSE(secret.empty());
  std::vector<std::string> hidden;
  for (const auto& scene : graded(sheet).sheet().scenes)
    if (scene.hidden) hidden.push_back(scene.id);
  for (const auto& e : fs::recursive_directory_iterator(kit)) {
    if (!e.is_regular_file()) continue;
    const std::string text = read_file(e.path()).value_or("");
    const auto ext = e.path().extension();
    if (ext == ".vert" || ext == ".frag") {
      for (const auto& s : secret) EXPECT_NE(text, s) << e.path() << " is a solution";
    }
    for (const auto& id : hidden) {
      EXPECT_EQ(text.find(id), std::string::npos) << e.path() << " names " << id;
    }
  }
}

// The German report addresses the student one way, with du: so must the
// sheet's German texts, wherever they are written.
TEST_P(ConformanceSheet, ItsGermanTextsSayDu) {
  const std::regex formal(
      R"((^|[^A-Za-zÄÖÜäöüß])(Sie|Ihr|Ihre|Ihrem|Ihren|Ihrer|Ihres|Ihnen)([^A-Za-zÄÖÜäöüß]|$))");
  auto expect_du = [&](const Translations& texts, const std::string& what) {
    const auto german = texts.find("de");
    if (german == texts.end()) return;
    EXPECT_FALSE(std::regex_search(german->second, formal)) << what << ": " << german->second;
  };
  const SheetSpec& sheet = graded(GetParam()).sheet();
  for (const auto& task : sheet.tasks) expect_du(task.title_translations, task.id);
  for (const auto& scene : sheet.scenes) expect_du(scene.description_translations, scene.id);
  if (sheet.mistakes_file.empty()) return;
  auto mistakes = load_mistakes(sheet.mistakes_file, sheet.textures);
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  for (const auto& m : *mistakes) {
    expect_du(m.title_translations, m.task + "/" + m.id);
    expect_du(m.hint_translations, m.task + "/" + m.id);
  }
}

// A translation that names a text the sheet does not have is a tutor's slip
// that the sheet's loading only warns about: the suite holds it to none.
TEST_P(ConformanceSheet, ItsTranslationsTranslateWhatItHas) {
  auto sheet = load_sheet(graded_spec(GetParam()));
  ASSERT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
  EXPECT_TRUE(sheet.diagnostics().empty()) << sheet.diagnostics().to_string();
  if (sheet->mistakes_file.empty()) return;
  auto mistakes = load_mistakes(sheet->mistakes_file, sheet->textures);
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  EXPECT_TRUE(mistakes.diagnostics().empty()) << mistakes.diagnostics().to_string();
}

INSTANTIATE_TEST_SUITE_P(EverySheet, ConformanceSheet, ::testing::ValuesIn(sheets()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return case_name(info.param);
                         });

}  // namespace
}  // namespace sg::e2e
