// The report's words and layouts, on hand-made results (no renderer).
#include "shadergrade/report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace sg {
namespace {

SceneResult failing_scene(double luminance_delta, PixelRegion region) {
  SceneResult s;
  s.scene_id = "ball";
  s.rendered = true;
  s.reference = std::make_shared<const Image>(100, 100);
  s.student = Image(100, 100);
  s.comparison.flip = FloatMap(100, 100);
  s.comparison.differing_pixels = 250;
  s.comparison.differing_share = 0.025;
  s.comparison.differing_region = region;
  s.comparison.mean_luminance_delta = luminance_delta;
  s.comparison.mean_channel_delta[0] = luminance_delta * 3;
  s.comparison.share_ok = false;
  return s;
}

TEST(DescribeDifference, SaysHowMuchWhereAndWhichWay) {
  const std::string darker = describe_difference(failing_scene(-0.2, {5, 5, 30, 20}), {});
  EXPECT_NE(darker.find("2.50% of the pixels differ (250 px)"), std::string::npos) << darker;
  EXPECT_NE(darker.find("in the upper left (x 5-30, y 5-20)"), std::string::npos) << darker;
  EXPECT_NE(darker.find("darker there by 0.20"), std::string::npos) << darker;
  EXPECT_NE(darker.find("mostly in red"), std::string::npos) << darker;

  const std::string brighter = describe_difference(failing_scene(0.1, {60, 70, 95, 99}), {});
  EXPECT_NE(brighter.find("lower right"), std::string::npos) << brighter;
  EXPECT_NE(brighter.find("brighter"), std::string::npos) << brighter;

  const std::string band = describe_difference(failing_scene(0.1, {0, 40, 99, 60}), {});
  EXPECT_NE(band.find("in a band across the middle of the image"), std::string::npos) << band;
}

TEST(DescribeDifference, NamesAGlobalError) {
  SceneResult s = failing_scene(0.0, {});
  s.comparison.differing_pixels = 0;
  s.comparison.share_ok = true;
  s.comparison.mean_ok = false;
  s.comparison.stats.mean = 0.08;
  Tolerance tolerance;
  const std::string text = describe_difference(s, tolerance);
  EXPECT_NE(text.find("mean error 0.080 is over the limit 0.05"), std::string::npos) << text;
}

CheckResult sample_result() {
  CheckResult r;
  r.sheet_id = "sheet1";
  r.student_dir = "student/sheet1";
  TaskResult good;
  good.task_id = "phong";
  good.title = "Phong";
  good.verdict = Verdict::pass;
  good.points = good.max_points = 10;
  SceneResult pass = failing_scene(0, {});
  pass.passed = true;
  good.scenes = {pass};
  TaskResult broken;
  broken.task_id = "gamma";
  broken.title = "Gamma";
  broken.verdict = Verdict::error;
  broken.max_points = 10;
  broken.diagnostics.error("student/sheet1/gamma.frag", 12, "'x' : undeclared identifier");
  r.tasks = {good, broken};
  return r;
}

TEST(TerminalReport, ShowsVerdictPointsMessagesAndTotal) {
  SheetSpec sheet;
  sheet.title = "Sheet 1";
  const std::string text = terminal_report(sample_result(), sheet, {}, {});
  EXPECT_NE(text.find("phong  PASS    10 / 10 points"), std::string::npos) << text;
  EXPECT_NE(text.find("gamma  ERROR   0 / 10 points"), std::string::npos) << text;
  EXPECT_NE(text.find("student/sheet1/gamma.frag:12: error: 'x' : undeclared identifier"),
            std::string::npos);
  EXPECT_NE(text.find("total  10 / 20 points"), std::string::npos) << text;
  EXPECT_EQ(text.find("\033["), std::string::npos);  // no colour unless asked
  TerminalOptions coloured;
  coloured.color = true;
  EXPECT_NE(terminal_report(sample_result(), sheet, {}, coloured).find("\033["), std::string::npos);
}

TEST(GradescopeResults, HasTheLayoutGradescopeReads) {
  SheetSpec sheet;
  const nlohmann::json j = gradescope_results(sample_result(), sheet, {});
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 10.0);
  ASSERT_EQ(j["tests"].size(), 2u);
  const auto& first = j["tests"][0];
  EXPECT_EQ(first["name"], "phong: Phong");
  EXPECT_EQ(first["status"], "passed");
  EXPECT_DOUBLE_EQ(first["score"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(first["max_score"].get<double>(), 10.0);
  const auto& second = j["tests"][1];
  EXPECT_EQ(second["status"], "failed");
  EXPECT_NE(second["output"].get<std::string>().find("gamma.frag:12"), std::string::npos);
  for (const char* key : {"output", "visibility", "stdout_visibility"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

// A reference with a white spot of radius r at (cx, cy) on a grey disc.
std::shared_ptr<const Image> spot(double cx, double cy, double r) {
  auto im = std::make_shared<Image>(100, 100);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      const bool on_spot = std::hypot(x - cx, y - cy) < r;
      const bool on_disc = std::hypot(x - 50.0, y - 50.0) < 45;
      float* p = im->pixel(x, y);
      p[0] = p[1] = p[2] = on_spot ? 1.0f : (on_disc ? 0.4f : 0.0f);
    }
  }
  return im;
}

TEST(DescribeDifference, SaysWhatHappenedToTheHighlight) {
  SceneResult wide = failing_scene(0.1, {20, 20, 80, 80});
  wide.reference = spot(50, 50, 4);
  wide.student = *spot(50, 50, 9);
  EXPECT_NE(describe_difference(wide, {}).find("The highlight is too wide"), std::string::npos);

  SceneResult moved = failing_scene(0.1, {20, 20, 80, 80});
  moved.reference = spot(35, 35, 4);
  moved.student = *spot(65, 60, 4);
  const std::string text = describe_difference(moved, {});
  EXPECT_NE(text.find("The highlight sits at about (65, 60); in the reference it is at (35, 35)"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("too wide"), std::string::npos) << text;

  SceneResult missing = failing_scene(-0.1, {20, 20, 80, 80});
  missing.reference = spot(50, 50, 4);
  missing.student = Image(100, 100, 0.4f);
  EXPECT_NE(describe_difference(missing, {}).find("The highlight is missing"), std::string::npos);
}

TEST(TerminalReport, NamesAKnownMistakeOnceAndPointsBackToIt) {
  CheckResult r = sample_result();
  TaskResult& task = r.tasks[0];
  task.verdict = Verdict::fail;
  SceneResult first = failing_scene(-0.1, {5, 5, 30, 20});
  first.mistake = MistakeMatch{"not-renormalised",
                               "interpolated normal not renormalised",
                               "Your image matches a render where the interpolated normal is not "
                               "renormalised. Normalise N in the fragment shader.",
                               "",
                               0.001,
                               0};
  SceneResult second = first;
  second.scene_id = "knot";
  task.scenes = {first, second};
  const std::string text = terminal_report(r, SheetSpec{}, {}, {});
  const std::string hint = "Your image matches a render where the interpolated normal is not";
  ASSERT_NE(text.find(hint), std::string::npos) << text;
  EXPECT_EQ(text.find(hint, text.find(hint) + 1), std::string::npos) << text;
  EXPECT_NE(text.find("Same known mistake as above: interpolated normal not renormalised."),
            std::string::npos)
      << text;
  // The description of the difference still follows the hint.
  EXPECT_NE(text.find("darker there by 0.10"), std::string::npos) << text;
  EXPECT_NE(
      gradescope_results(r, SheetSpec{}, {})["tests"][0]["output"].get<std::string>().find(hint),
      std::string::npos);
}

}  // namespace
}  // namespace sg
