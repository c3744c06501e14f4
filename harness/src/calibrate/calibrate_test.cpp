// The calibrate module without rendering: the rule's arithmetic on
// calibrations filled in by hand, and the edit that writes its bounds into a
// sheet's text.
#include "shadergrade/calibrate.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace sg {
namespace {

namespace fs = std::filesystem;

// A score by its share and mean FLIP; `usage` as the spec's bounds would
// give it (here the defaults, unless a test sets it otherwise).
CalibrationScore scored(std::string entry, std::string scene, double share, double mean,
                        std::string reference = "same renderer") {
  CalibrationScore s;
  s.entry = std::move(entry);
  s.scene = std::move(scene);
  s.reference = std::move(reference);
  s.share = share;
  s.mean = mean;
  const Tolerance defaults;
  s.usage = std::max(share / defaults.max_error_share, mean / defaults.max_mean_error);
  s.passed = s.usage <= 1;
  return s;
}

MistakeOutcome mistake(std::string id, std::optional<CalibrationScore> strongest) {
  MistakeOutcome m;
  m.id = std::move(id);
  m.strongest = std::move(strongest);
  if (m.strongest) m.diagnosed_on = m.strongest->scene;
  return m;
}

// A sound calibration: one alternative at `alternative_share` of the
// default share bound, one mistake at `mistake_share` times it.
TaskCalibration task(double alternative_share, double mistake_share) {
  TaskCalibration t;
  t.task = "phong";
  t.alternatives = 1;
  t.scenes.push_back({"sphere", false, std::nullopt, std::nullopt, 0});
  t.worst_alternative = scored("alt", "sphere", alternative_share * 0.001, 0);
  t.mistakes.push_back(mistake("flat", scored("flat", "sphere", mistake_share * 0.001, 0)));
  return t;
}

// --- The rule ---------------------------------------------------------------

TEST(WeakestMistake, IsTheOneWithTheSmallestStrongestUsage) {
  TaskCalibration t;
  t.mistakes.push_back(mistake("five", scored("five", "a", 0.005, 0)));
  t.mistakes.push_back(mistake("two", scored("two", "a", 0.002, 0)));
  t.mistakes.push_back(mistake("nine", scored("nine", "a", 0.009, 0)));
  ASSERT_NE(t.weakest_mistake(), nullptr);
  EXPECT_EQ(t.weakest_mistake()->id, "two");
}

TEST(WeakestMistake, OneThatNeverRenderedCountsAsZero) {
  TaskCalibration t;
  t.mistakes.push_back(mistake("two", scored("two", "a", 0.002, 0)));
  t.mistakes.push_back(mistake("unrendered", std::nullopt));
  ASSERT_NE(t.weakest_mistake(), nullptr);
  EXPECT_EQ(t.weakest_mistake()->id, "unrendered");
}

TEST(WeakestMistake, NoneWithoutMistakes) {
  EXPECT_EQ(TaskCalibration{}.weakest_mistake(), nullptr);
}

TEST(Margin, IsTheSmallerOfBothSides) {
  EXPECT_DOUBLE_EQ(task(0.5, 3).margin(), 2.0);   // the alternative side: 1 / 0.5
  EXPECT_DOUBLE_EQ(task(0.25, 3).margin(), 3.0);  // the mistake side
}

TEST(Margin, ExactAlternativesLeaveTheMistakeSide) { EXPECT_DOUBLE_EQ(task(0, 7).margin(), 7.0); }

TEST(Margin, ZeroWhenAnAlternativeFails) {
  TaskCalibration t = task(0.5, 3);
  t.failing_alternatives.push_back(scored("alt", "sphere", 0.002, 0));
  EXPECT_EQ(t.margin(), 0.0);
}

TEST(Margin, ZeroWithoutMistakes) {
  TaskCalibration t = task(0.5, 3);
  t.mistakes.clear();
  EXPECT_EQ(t.margin(), 0.0);
}

TEST(CentringFactor, IsTheGeometricMeanOfBothEnds) {
  EXPECT_DOUBLE_EQ(task(0.25, 4).centring_factor(), 1.0);
  EXPECT_DOUBLE_EQ(task(0.1, 3.6).centring_factor(), 0.6);
}

TEST(CentringFactor, AnExactAlternativeCountsAsOnePercent) {
  EXPECT_DOUBLE_EQ(task(0, 4).centring_factor(), 0.2);
  EXPECT_DOUBLE_EQ(task(0.001, 4).centring_factor(), 0.2);
}

TEST(CentringFactor, TakesTheLargerOfShareAndMean) {
  TaskCalibration t = task(0.01, 4);
  t.worst_alternative->mean = 0.025;    // half the default mean bound
  t.mistakes[0].strongest->mean = 0.4;  // 8 times it
  EXPECT_DOUBLE_EQ(t.centring_factor(), 2.0);
}

TEST(CentringFactor, MeasuresAgainstTheDefaultsNotTheSpecsBounds) {
  TaskCalibration t = task(0.1, 3.6);
  t.tolerance.max_error_share = 0.0005;
  t.worst_alternative->usage = 0.2;  // as the halved bound would give it
  t.mistakes[0].strongest->usage = 7.2;
  EXPECT_DOUBLE_EQ(t.centring_factor(), 0.6);
}

TEST(CentringFactor, OneWithoutAnEnd) {
  TaskCalibration t = task(0.1, 3.6);
  t.mistakes.clear();
  EXPECT_EQ(t.centring_factor(), 1.0);
  t = task(0.1, 3.6);
  t.worst_alternative.reset();
  EXPECT_EQ(t.centring_factor(), 1.0);
}

TEST(SuggestedTolerance, ScalesTheDefaults) {
  const Tolerance t = task(0.1, 3.6).suggested_tolerance();
  EXPECT_EQ(t.max_error_share, 0.0006);
  EXPECT_EQ(t.max_mean_error, 0.03);
}

TEST(SuggestedTolerance, TwoSignificantDigits) {
  // sqrt(0.3 * 2) = 0.7746: 0.00077459... and 0.038730...
  const Tolerance t = task(0.3, 2).suggested_tolerance();
  EXPECT_EQ(t.max_error_share, 0.00077);
  EXPECT_EQ(t.max_mean_error, 0.039);
  EXPECT_EQ(toml_float(t.max_error_share), "0.00077");
  EXPECT_EQ(toml_float(t.max_mean_error), "0.039");
}

TEST(SuggestedTolerance, NeverLooserThanTheDefaults) {
  const Tolerance t = task(0.5, 200).suggested_tolerance();  // factor 10
  EXPECT_EQ(t.max_error_share, 0.001);
  EXPECT_EQ(t.max_mean_error, 0.05);
}

TEST(SuggestedTolerance, NeverTighterThanTheLimit) {
  const Tolerance t = task(0, 4.1).suggested_tolerance();  // factor 0.2
  EXPECT_EQ(t.max_error_share, 0.00025);
  EXPECT_EQ(t.max_mean_error, 0.013);  // 0.0125, rounded
  EXPECT_EQ(toml_float(t.max_error_share), "0.00025");
  EXPECT_EQ(toml_float(t.max_mean_error), "0.013");
}

TEST(SuggestedTolerance, KeepsTheOtherKeys) {
  TaskCalibration c = task(0.1, 3.6);
  c.tolerance.error_threshold = 0.3;
  c.tolerance.mask_radius = 2;
  const Tolerance t = c.suggested_tolerance();
  EXPECT_EQ(t.error_threshold, 0.3);
  EXPECT_EQ(t.mask_radius, 2);
}

TEST(CheckWritable, SoundCalibrationIsWritable) {
  EXPECT_TRUE(check_writable({task(0.1, 3.6)}).empty());
}

TEST(CheckWritable, SaysWhatStopsIt) {
  TaskCalibration failing = task(0.1, 3.6);
  failing.failing_alternatives.push_back(scored("alt", "sphere", 0.002, 0, "softpipe"));
  TaskCalibration uncaught = task(0.1, 0.5);
  uncaught.task = "gamma";
  TaskCalibration empty;
  empty.task = "normalmap";
  std::vector<std::string> messages;
  for (const auto& d : check_writable({failing, uncaught, empty})) messages.push_back(d.message);
  EXPECT_EQ(messages, (std::vector<std::string>{
                          "task phong: correct alternative 'alt' fails scene 'sphere' (softpipe)",
                          "task gamma: known mistake 'flat' passes every public scene",
                          "task normalmap: no correct alternative",
                          "task normalmap: no known mistake",
                      }));
  EXPECT_TRUE(check_writable({}).has_errors());
}

// Each mistake's row says, besides where it shows most, the public scene
// that catches it most narrowly and on how many of them it fails.
TEST(CalibrationReport, NamesTheSceneThatCatchesAMistakeMostNarrowly) {
  TaskCalibration t = task(0, 0);
  t.scenes.push_back({"torus", false, std::nullopt, std::nullopt, 1});
  t.scenes.push_back({"plane", false, std::nullopt, std::nullopt, 0});
  MistakeOutcome& m = t.mistakes[0];
  m.strongest = scored("flat", "sphere", 0.02, 0.1);
  m.least_caught = scored("flat", "plane", 0.0012, 0.01);
  m.public_scenes = 3;
  m.caught_on = 2;
  const std::string report = calibration_report({t});
  EXPECT_NE(report.find("least visible where caught"), std::string::npos) << report;
  EXPECT_NE(report.find("plane: 1.20 (2 of 3)"), std::string::npos) << report;
}

// A hidden scene's long generated name widens the scene column: every row's
// second column starts where the header's does.
TEST(CalibrationReport, ALongSceneNameWidensItsColumn) {
  TaskCalibration t = task(0, 0);
  t.scenes.push_back({"torus", false, std::nullopt, std::nullopt, 1});
  t.scenes.push_back(
      {"ball-with-a-long-generated-name-7", true, scored("alt", "x", 0, 0), std::nullopt, 0});
  const std::string report = calibration_report({t});
  std::istringstream lines(report);
  std::vector<std::size_t> starts;
  bool in_scene_table = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("  scene ")) in_scene_table = true;
    if (line.starts_with("  known mistake")) break;
    if (!in_scene_table) continue;
    const std::size_t name_end = line.find_first_of(' ', 2);
    // "(hidden)" belongs to the name; the next column starts after the gap.
    const std::size_t hidden = line.find(" (hidden)");
    const std::size_t from = hidden != std::string::npos ? hidden + 9 : name_end;
    starts.push_back(line.find_first_not_of(' ', from));
  }
  ASSERT_EQ(starts.size(), 1 + t.scenes.size()) << report;
  for (std::size_t start : starts) EXPECT_EQ(start, starts[0]) << report;
  EXPECT_GE(starts[0], std::string("  ball-with-a-long-generated-name-7 (hidden)  ").size())
      << report;
}

TEST(CalibrationComment, NamesBothEndsAndTheRule) {
  TaskCalibration t = task(0, 0);
  t.scenes.push_back({"torus-seed3-1", true, std::nullopt, std::nullopt, 0});
  t.worst_alternative = scored("per-vertex", "torus-seed3-1", 0.00011, 0.001, "softpipe");
  t.mistakes[0].strongest = scored("flat", "sphere", 0.0031, 0.02);
  EXPECT_EQ(calibration_comment(t),
            "Calibrated: worst alternative per-vertex at 11% of the defaults (a hidden scene "
            "vs softpipe); weakest mistake flat at 3.1 times the defaults (scene sphere); the "
            "rule gives 0.58.");
}

TEST(CalibrationComment, ExactAlternativesAndTheLimits) {
  EXPECT_EQ(calibration_comment(task(0, 4.1)),
            "Calibrated: alternatives exact; weakest mistake flat at 4.1 times the defaults "
            "(scene sphere); the rule gives 0.2, held at 0.25.");
  EXPECT_EQ(calibration_comment(task(0.001, 132)),
            "Calibrated: worst alternative alt at 0.1% of the defaults (scene sphere, counted "
            "as 1%); weakest mistake flat at 132 times the defaults (scene sphere); the rule "
            "gives 1.1, held at the defaults.");
}

// --- Writing the bounds -----------------------------------------------------

const std::string kSheet =
    "# A sheet's header comment.\n"
    "[sheet]\n"
    "id = \"s\"\n"
    "\n"
    "# Defaults for every task.\n"
    "[tolerance]\n"
    "max_error_share = 0.001\n"
    "\n"
    "[[task]]\n"
    "id = \"one\"\n"
    "scenes = [\"a\", \"b\"]\n"
    "# Calibrated: old words\n"
    "# that go.\n"
    "tolerance = { max_error_share = 0.001, max_mean_error = 0.05 }\n"
    "\n"
    "[[task]]\n"
    "id = \"two\"  # a trailing comment\n"
    "scenes = [\n"
    "  \"a\",\n"
    "  \"b\",\n"
    "]\n"
    "\n"
    "[[task]]\n"
    "id = \"three\"\n"
    "scenes = [\"a\"]\n"
    "# A decision that stays.\n"
    "tolerance = { error_threshold = 0.3, max_mean_error = 0.1 }  # why\n";

ToleranceEdit edit(std::string task, double share, double mean, std::string comment) {
  return {std::move(task), share, mean, std::move(comment)};
}

std::string rewritten(const std::string& text, const std::vector<ToleranceEdit>& edits) {
  auto r = edit_tolerances(text, "sheet.toml", edits);
  EXPECT_TRUE(r) << r.diagnostics().to_string();
  return r ? r->text : std::string();
}

TEST(EditTolerances, ReplacesTheBoundsAndTheCalibratedComment) {
  auto r = edit_tolerances(kSheet, "sheet.toml",
                           {edit("one", 0.00025, 0.013, "Calibrated: new words.")});
  ASSERT_TRUE(r) << r.diagnostics().to_string();
  EXPECT_EQ(r->changed, std::vector<std::string>{"one"});
  std::string expected = kSheet;
  const std::string before =
      "# Calibrated: old words\n"
      "# that go.\n"
      "tolerance = { max_error_share = 0.001, max_mean_error = 0.05 }\n";
  expected.replace(expected.find(before), before.size(),
                   "# Calibrated: new words.\n"
                   "tolerance = { max_error_share = 0.00025, max_mean_error = 0.013 }\n");
  EXPECT_EQ(r->text, expected);
}

TEST(EditTolerances, InsertsALineAfterTheLastKey) {
  std::string expected = kSheet;
  const std::string after = "  \"b\",\n]\n";
  expected.insert(expected.find(after) + after.size(),
                  "# Calibrated: inserted.\n"
                  "tolerance = { max_error_share = 0.0006, max_mean_error = 0.03 }\n");
  EXPECT_EQ(rewritten(kSheet, {edit("two", 0.0006, 0.03, "Calibrated: inserted.")}), expected);
}

TEST(EditTolerances, KeepsOtherKeysAndOtherComments) {
  std::string expected = kSheet;
  const std::string before =
      "# A decision that stays.\n"
      "tolerance = { error_threshold = 0.3, max_mean_error = 0.1 }  # why\n";
  expected.replace(expected.find(before), before.size(),
                   "# A decision that stays.\n"
                   "# Calibrated: below the decision.\n"
                   "tolerance = { error_threshold = 0.3, max_mean_error = 0.05, "
                   "max_error_share = 0.001 }  # why\n");
  EXPECT_EQ(rewritten(kSheet, {edit("three", 0.001, 0.05, "Calibrated: below the decision.")}),
            expected);
}

TEST(EditTolerances, IsIdempotent) {
  const std::vector<ToleranceEdit> edits = {
      edit("three", 0.001, 0.05,
           "Calibrated: a sentence long enough to take two lines of "
           "comment, since it says a great deal about the task."),
      edit("one", 0.00025, 0.013, "Calibrated: one."),
      edit("two", 0.0006, 0.03, "Calibrated: two."),
  };
  auto first = edit_tolerances(kSheet, "sheet.toml", edits);
  ASSERT_TRUE(first) << first.diagnostics().to_string();
  EXPECT_EQ(first->changed, (std::vector<std::string>{"three", "one", "two"}));
  auto second = edit_tolerances(first->text, "sheet.toml", edits);
  ASSERT_TRUE(second) << second.diagnostics().to_string();
  EXPECT_EQ(second->text, first->text);
  EXPECT_TRUE(second->changed.empty());
}

TEST(EditTolerances, UnchangedBoundsChangeNothing) {
  const std::string once = rewritten(kSheet, {edit("one", 0.00025, 0.013, "Calibrated: x.")});
  auto r = edit_tolerances(once, "sheet.toml", {edit("one", 0.00025, 0.013, "Calibrated: x.")});
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->changed.empty());
  EXPECT_EQ(r->text, once);
}

TEST(EditTolerances, WrapsTheCommentUnder80Columns) {
  const std::string text = rewritten(
      kSheet,
      {edit("one", 0.00058, 0.029,
            "Calibrated: worst alternative normalise-per-vertex at 11% of the defaults (hidden "
            "scene torus-seed3-1 vs softpipe); weakest mistake specular-not-gated at 3.1 times "
            "the defaults (scene sphere-lowpoly); the rule gives 0.58.")});
  const std::string block =
      "scenes = [\"a\", \"b\"]\n"
      "# Calibrated: worst alternative normalise-per-vertex at 11% of the defaults\n"
      "# (hidden scene torus-seed3-1 vs softpipe); weakest mistake specular-not-gated\n"
      "# at 3.1 times the defaults (scene sphere-lowpoly); the rule gives 0.58.\n"
      "tolerance = { max_error_share = 0.00058, max_mean_error = 0.029 }\n";
  EXPECT_NE(text.find(block), std::string::npos) << text;
}

TEST(EditTolerances, KeepsCrlfLineEndsAndAMissingLastNewline) {
  const std::string text =
      "[[task]]\r\n"
      "id = \"one\"\r\n"
      "tolerance = { max_error_share = 0.001 }\r\n"
      "\r\n"
      "[[task]]\r\n"
      "id = \"two\"";
  EXPECT_EQ(rewritten(text, {edit("one", 0.0006, 0.03, "Calibrated: a."),
                             edit("two", 0.0006, 0.03, "Calibrated: b.")}),
            "[[task]]\r\n"
            "id = \"one\"\r\n"
            "# Calibrated: a.\r\n"
            "tolerance = { max_error_share = 0.0006, max_mean_error = 0.03 }\r\n"
            "\r\n"
            "[[task]]\r\n"
            "id = \"two\"\r\n"
            "# Calibrated: b.\r\n"
            "tolerance = { max_error_share = 0.0006, max_mean_error = 0.03 }");
}

TEST(EditTolerances, FillsAnEmptyTable) {
  EXPECT_EQ(rewritten("[[task]]\nid = \"one\"\ntolerance = {}\n",
                      {edit("one", 0.0006, 0.03, "Calibrated: a.")}),
            "[[task]]\nid = \"one\"\n# Calibrated: a.\n"
            "tolerance = { max_error_share = 0.0006, max_mean_error = 0.03 }\n");
}

TEST(EditTolerances, CountsColumnsInCodePoints) {
  EXPECT_EQ(
      rewritten("[[task]]\nid = \"one\"\ntolerance = { \"\xc3\xa4\" = 1, max_mean_error = 0.05 }\n",
                {edit("one", 0.0006, 0.03, "Calibrated: a.")}),
      "[[task]]\nid = \"one\"\n# Calibrated: a.\n"
      "tolerance = { \"\xc3\xa4\" = 1, max_mean_error = 0.03, max_error_share = 0.0006 }\n");
}

TEST(EditTolerances, ReportsAMalformedFileWithItsLine) {
  std::string text = kSheet;
  text.replace(text.find("max_mean_error = 0.05 }"), 23, "max_mean_error = }");
  auto r = edit_tolerances(text, "sheet.toml", {edit("one", 0.0006, 0.03, "Calibrated: a.")});
  ASSERT_FALSE(r);
  ASSERT_EQ(r.diagnostics().size(), 1u);
  const Diagnostic& d = *r.diagnostics().begin();
  EXPECT_EQ(d.file, "sheet.toml");
  EXPECT_EQ(d.line, 14);
  EXPECT_EQ(d.severity, Severity::error);
}

TEST(EditTolerances, ReportsAMissingTask) {
  auto r = edit_tolerances(kSheet, "sheet.toml", {edit("four", 0.0006, 0.03, "Calibrated: a.")});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.diagnostics().to_string(), "sheet.toml: error: no [[task]] with id 'four' here\n");
}

TEST(EditTolerances, ReportsAToleranceThatIsNoInlineTable) {
  const std::string text =
      "[[task]]\n"
      "id = \"one\"\n"
      "\n"
      "[task.tolerance]\n"
      "max_mean_error = 0.05\n";
  auto r = edit_tolerances(text, "sheet.toml", {edit("one", 0.0006, 0.03, "Calibrated: a.")});
  ASSERT_FALSE(r);
  ASSERT_EQ(r.diagnostics().size(), 1u);
  EXPECT_EQ(r.diagnostics().begin()->line, 4);
  EXPECT_NE(r.diagnostics().begin()->message.find("not an inline table on one line"),
            std::string::npos);
}

TEST(TomlFloat, ShortestFormThatReadsBack) {
  EXPECT_EQ(toml_float(0.00025), "0.00025");
  EXPECT_EQ(toml_float(0.05), "0.05");
  EXPECT_EQ(toml_float(0.000025), "0.000025");
  EXPECT_EQ(toml_float(1), "1.0");
}

class TaskFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sg-calibrate-" + std::to_string(getpid()));
    fs::create_directories(dir_ / "exercises" / "s1");
    fs::create_directories(dir_ / "grading");
    std::ofstream(dir_ / "exercises" / "s1" / "sheet.toml") << "[sheet]\nid = \"s1\"\n";
    std::ofstream(dir_ / "grading" / "s1.toml") << "[grading]\nsheet = \"../exercises/s1\"\n";
    std::ofstream(dir_ / "grading" / "bad.toml") << "[grading]\nbaked_images = \"x\"\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TaskFile, IsThePublicSheet) {
  const fs::path sheet = dir_ / "exercises" / "s1" / "sheet.toml";
  auto folder = task_file_of(dir_ / "exercises" / "s1");
  ASSERT_TRUE(folder);
  EXPECT_EQ(*folder, sheet);
  auto file = task_file_of(sheet);
  ASSERT_TRUE(file);
  EXPECT_EQ(*file, sheet);
  auto grading = task_file_of(dir_ / "grading" / "s1.toml");
  ASSERT_TRUE(grading) << grading.diagnostics().to_string();
  EXPECT_EQ(*grading, sheet);
}

TEST_F(TaskFile, AGradingFileWithoutSheetIsAnError) {
  auto r = task_file_of(dir_ / "grading" / "bad.toml");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.diagnostics().begin()->line, 1);
}

}  // namespace
}  // namespace sg
