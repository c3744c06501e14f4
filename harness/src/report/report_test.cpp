// The report's words and layouts, on hand-made results (no renderer).
#include "shadergrade/report.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>

#include "shadergrade/files.hpp"
#include "shadergrade/text.hpp"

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

// measure_differences measures the failing scenes that have their
// reference, and the reports describe them from those measures alone.
TEST(DescribeDifference, FailingScenesAreMeasuredOnceAndDescribedFromTheMeasures) {
  CheckResult result;
  TaskResult task;
  SceneResult wide = failing_scene(0.1, {20, 20, 80, 80});
  wide.reference = spot(50, 50, 4);
  wide.student = *spot(50, 50, 9);
  const std::string unmeasured = describe_difference(wide, {});
  SceneResult passing = wide;
  passing.passed = true;
  SceneResult concealed = wide;
  concealed.reference.reset();
  task.scenes = {wide, passing, concealed};
  result.tasks.push_back(task);

  measure_differences(result);
  std::vector<SceneResult>& scenes = result.tasks[0].scenes;
  ASSERT_TRUE(scenes[0].measures.has_value());
  EXPECT_FALSE(scenes[1].measures.has_value());
  EXPECT_FALSE(scenes[2].measures.has_value());
  EXPECT_EQ(describe_difference(scenes[0], {}), unmeasured);
  ASSERT_NE(unmeasured.find("The highlight is wider"), std::string::npos) << unmeasured;
  // What is described is what was measured, not measured again.
  ASSERT_TRUE(scenes[0].measures->highlight.has_value());
  scenes[0].measures->highlight->has_highlight = false;
  EXPECT_EQ(describe_difference(scenes[0], {}).find("highlight"), std::string::npos)
      << describe_difference(scenes[0], {});

  // A change of the whole image explains the highlight too: none is measured.
  Image darker = *wide.reference;
  for (float& v : darker.pixels) v *= 0.5f;
  const DifferenceMeasures halved = measure_difference(*wide.reference, darker);
  EXPECT_EQ(global_change(halved.relation), GlobalChange::intensity);
  EXPECT_FALSE(halved.highlight.has_value());
}

TEST(DescribeDifference, SaysWhatHappenedToTheHighlight) {
  SceneResult wide = failing_scene(0.1, {20, 20, 80, 80});
  wide.reference = spot(50, 50, 4);
  wide.student = *spot(50, 50, 9);
  EXPECT_NE(describe_difference(wide, {}).find("The highlight is wider"), std::string::npos)
      << describe_difference(wide, {});

  SceneResult moved = failing_scene(0.1, {20, 20, 80, 80});
  moved.reference = spot(35, 35, 4);
  moved.student = *spot(65, 60, 4);
  const std::string text = describe_difference(moved, {});
  EXPECT_NE(text.find("The highlight sits at about (65, 60); in the reference it is at (35, 35)"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("wider"), std::string::npos) << text;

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
                               {},
                               {},
                               0.001,
                               0,
                               {},
                               {}};
  SceneResult second = first;
  second.scene_id = "knot";
  task.scenes = {first, second};
  const std::string text = terminal_report(r, SheetSpec{}, {}, {});
  const std::string hint = "Your image matches a render where the interpolated normal is not";
  ASSERT_NE(text.find(hint), std::string::npos) << text;
  EXPECT_EQ(text.find(hint, text.find(hint) + 1), std::string::npos) << text;
  EXPECT_NE(text.find("Same known mistake as in ball: interpolated normal not renormalised."),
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

namespace sg {
namespace {

namespace fs = std::filesystem;

// The phong task failing two scenes of three with a known mistake, and a
// third scene with none.
CheckResult result_with_a_known_mistake() {
  CheckResult r = sample_result();
  TaskResult& task = r.tasks[0];
  task.verdict = Verdict::fail;
  task.points = 0;
  SceneResult knot = failing_scene(-0.1, {5, 5, 30, 20});
  knot.scene_id = "knot";
  knot.mistake = MistakeMatch{"not-renormalised",
                              "interpolated normal not renormalised",
                              "Normalise N in the fragment shader.",
                              {},
                              {},
                              0.001,
                              0,
                              {},
                              {}};
  SceneResult torus = knot;
  torus.scene_id = "torus";
  SceneResult cube = failing_scene(0.2, {60, 70, 95, 99});
  cube.scene_id = "cube";
  task.scenes.insert(task.scenes.end(), {knot, torus, cube});
  return r;
}

TEST(ClassroomResults, HasTheLayoutTheReporterReads) {
  const nlohmann::json j = classroom_results(sample_result(), SheetSpec{});
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["status"], "fail");  // gamma does not build
  EXPECT_DOUBLE_EQ(j["max_score"].get<double>(), 20.0);
  ASSERT_EQ(j["tests"].size(), 2u);
  const auto& phong = j["tests"][0];
  EXPECT_EQ(phong["name"], "phong: Phong");
  EXPECT_EQ(phong["status"], "pass");
  EXPECT_DOUBLE_EQ(phong["score"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(phong["max_score"].get<double>(), 10.0);
  EXPECT_EQ(phong["message"], "pass: 1 of 1 scenes pass");
  const auto& gamma = j["tests"][1];
  EXPECT_EQ(gamma["status"], "error");
  EXPECT_DOUBLE_EQ(gamma["score"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(gamma["max_score"].get<double>(), 10.0);
  EXPECT_EQ(gamma["message"],
            "error\nstudent/sheet1/gamma.frag:12: error: 'x' : undeclared identifier");
}

TEST(ClassroomResults, StatusIsPassOnlyWhenEveryTaskPassesAndErrorWhenSetupFailed) {
  CheckResult r = sample_result();
  r.tasks.pop_back();
  EXPECT_EQ(classroom_results(r, SheetSpec{})["status"], "pass");

  for (Verdict v : {Verdict::timeout, Verdict::crash}) {
    r.tasks[0].verdict = v;
    EXPECT_EQ(classroom_results(r, SheetSpec{})["tests"][0]["status"], "error");
    EXPECT_EQ(classroom_results(r, SheetSpec{})["status"], "fail");
  }

  CheckResult missing = sample_result();
  missing.tasks[0].reference_missing = true;
  EXPECT_EQ(classroom_results(missing, SheetSpec{})["status"], "error");

  // A problem outside any task comes as a test of its own, worth nothing.
  CheckResult broken;
  broken.diagnostics.error("exercises/sheet1/sheet.toml", 3, "unknown key 'scenez'");
  const nlohmann::json j = classroom_results(broken, SheetSpec{});
  EXPECT_EQ(j["status"], "error");
  EXPECT_DOUBLE_EQ(j["max_score"].get<double>(), 0.0);
  ASSERT_EQ(j["tests"].size(), 1u);
  EXPECT_EQ(j["tests"][0]["status"], "error");
  EXPECT_DOUBLE_EQ(j["tests"][0]["max_score"].get<double>(), 0.0);
  EXPECT_NE(j["tests"][0]["message"].get<std::string>().find("unknown key 'scenez'"),
            std::string::npos);
}

TEST(ClassroomResults, MessageNamesTheFailingScenesAndEachHintOnce) {
  const nlohmann::json j = classroom_results(result_with_a_known_mistake(), SheetSpec{});
  const std::string message = j["tests"][0]["message"];
  EXPECT_EQ(message.rfind("fail: 1 of 4 scenes pass\nFailing scenes: knot, torus and cube\n", 0),
            0u)
      << message;
  const std::string hint = "Hint: Normalise N in the fragment shader.";
  ASSERT_NE(message.find(hint), std::string::npos) << message;
  EXPECT_EQ(message.find(hint, message.find(hint) + 1), std::string::npos) << message;
  // The scene no known mistake explains says what differs.
  EXPECT_NE(message.find("cube: 2.50% of the pixels differ"), std::string::npos) << message;
  EXPECT_NE(message.find("lower right"), std::string::npos) << message;
}

TEST(ClassroomResults, MessageStaysShortAndValidUtf8) {
  CheckResult r = result_with_a_known_mistake();
  TaskResult& task = r.tasks[0];
  for (int i = 0; i < 40; ++i) {
    task.diagnostics.error("phong.frag", i + 1, "'N' : undeclared identifier");
  }
  // A hint of three-byte characters after 0, 1 and 2 bytes: one of them
  // puts the limit inside a character.
  for (const std::string pad : {"", "a", "aa"}) {
    std::string long_hint = pad;
    while (long_hint.size() < 3000) long_hint += "\xE2\x82\xAC";  // the euro sign
    task.scenes[1].mistake->hint = long_hint;
    const std::string message = classroom_results(r, SheetSpec{})["tests"][0]["message"];
    EXPECT_LE(message.size(), kClassroomMessageLimit);
    EXPECT_GT(message.size(), kClassroomMessageLimit - 8);
    EXPECT_EQ(message.substr(message.size() - 3), "...");
    EXPECT_EQ(valid_utf8(message), message) << pad.size();
    EXPECT_NE(message.find("phong.frag:3: error"), std::string::npos) << message;
    EXPECT_EQ(message.find("phong.frag:4: error"), std::string::npos) << message;
    EXPECT_NE(message.find("(37 more messages in the log)"), std::string::npos) << message;
  }
}

TEST(PrairieLearnResults, HasTheLayoutPrairieLearnReads) {
  const nlohmann::json j = prairielearn_results(sample_result(), SheetSpec{}, {});
  EXPECT_EQ(j["gradable"], true);
  EXPECT_DOUBLE_EQ(j["score"].get<double>(), 0.5);
  EXPECT_EQ(j["message"], "10 / 20 points, 1 of 2 tasks need work");
  EXPECT_NE(j["output"].get<std::string>().find("Total 10 / 20"), std::string::npos);
  ASSERT_EQ(j["tests"].size(), 2u);
  const auto& gamma = j["tests"][1];
  EXPECT_EQ(gamma["name"], "gamma");
  EXPECT_EQ(gamma["description"], "Gamma");
  EXPECT_DOUBLE_EQ(gamma["points"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(gamma["max_points"].get<double>(), 10.0);
  EXPECT_EQ(gamma["message"].get<std::string>().rfind("error\n", 0), 0u);
  EXPECT_NE(gamma["output"].get<std::string>().find("gamma.frag:12"), std::string::npos);
  EXPECT_TRUE(j["images"].is_array());
  EXPECT_TRUE(j["images"].empty());
}

TEST(PrairieLearnResults, IsNotGradableOnlyWhenSetupFailed) {
  CheckResult r = sample_result();
  r.tasks[1].reference_missing = true;
  const nlohmann::json j = prairielearn_results(r, SheetSpec{}, {});
  EXPECT_EQ(j["gradable"], false);
  EXPECT_NE(j["message"].get<std::string>().find("could not be graded"), std::string::npos);
  EXPECT_DOUBLE_EQ(prairielearn_results(CheckResult{}, SheetSpec{}, {})["score"].get<double>(),
                   0.0);
  EXPECT_EQ(prairielearn_results(CheckResult{}, SheetSpec{}, {})["gradable"], true);
}

// A fresh folder under the system's temporary folder, removed after.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "sg-report-test-XXXXXX").string();
    if (::mkdtemp(pattern.data())) path = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

TEST(PrairieLearnResults, EmbedsTheDiffImagesOfTheFirstFailingScenes) {
  CheckResult r = result_with_a_known_mistake();
  TaskResult& task = r.tasks[0];
  for (int i = 0; i < 10; ++i) {
    SceneResult s = failing_scene(0.1, {0, 0, 10, 10});
    s.scene_id = "extra-" + std::to_string(i);
    task.scenes.push_back(s);
  }
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  ImageIndex images;
  ASSERT_FALSE(write_scene_images(r, dir.path, ImagePolicy::all, images).has_errors());
  const nlohmann::json j = prairielearn_results(r, SheetSpec{}, images);
  ASSERT_EQ(j["images"].size(), kPrairieLearnImageLimit);
  // The passing scene "ball" has images too, but only failing ones are embedded.
  EXPECT_EQ(j["images"][0]["label"].get<std::string>().rfind("phong/knot: your render", 0), 0u)
      << j["images"][0]["label"];
  EXPECT_EQ(j["images"][7]["label"].get<std::string>().rfind("phong/extra-4:", 0), 0u);
  for (const auto& image : j["images"]) {
    EXPECT_EQ(image["label"].get<std::string>().find("ball"), std::string::npos);
  }
  const std::string png = read_file(images["phong/knot"].strip).value_or("");
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(j["images"][0]["url"], "data:image/png;base64," + base64(png));
  EXPECT_NE(j["output"].get<std::string>().find("Diff images of 8 of 13 failing scenes are shown"),
            std::string::npos)
      << j["output"];
}

// An image of noise, which PNG cannot compress.
Image noise(int width, int height, std::uint32_t seed) {
  Image image(width, height);
  for (float& v : image.pixels) {
    seed = seed * 1664525u + 1013904223u;
    v = static_cast<float>(seed >> 8) / 16777216.0f;
  }
  return image;
}

TEST(PrairieLearnResults, EmbedsOnlyWhatFitsUnderPrairieLearnsLimit) {
  CheckResult r = sample_result();
  TaskResult& task = r.tasks[0];
  task.verdict = Verdict::fail;
  for (std::uint32_t i = 0; i < 6; ++i) {
    SceneResult s = failing_scene(0.1, {0, 0, 10, 10});
    s.scene_id = "noisy-" + std::to_string(i);
    s.student = noise(200, 200, 2 * i + 1);
    s.reference = std::make_shared<const Image>(noise(200, 200, 2 * i + 2));
    s.comparison.flip = FloatMap(200, 200);
    task.scenes.push_back(s);
  }
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  ImageIndex images;
  ASSERT_FALSE(write_scene_images(r, dir.path, ImagePolicy::failing, images).has_errors());
  // Each diff image is some 350 KB of base64: six would be over 2 MB.
  ASSERT_GT(fs::file_size(images["phong/noisy-0"].strip), 200u * 1000);
  const nlohmann::json j = prairielearn_results(r, SheetSpec{}, images);
  EXPECT_LT(j.dump().size(), kPrairieLearnFileLimit);
  EXPECT_GE(j["images"].size(), 1u);
  EXPECT_LT(j["images"].size(), 6u);
  EXPECT_NE(j["output"].get<std::string>().find(
                "Diff images of " + std::to_string(j["images"].size()) + " of 6 failing scenes"),
            std::string::npos)
      << j["output"];
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

// A lit ball on black: diffuse shading from 0.05 to 0.6 across, and a
// specular spot of the given peak, colour and radius at (60, 40). Nothing
// reaches 1, so every pixel of the ball can be fitted.
Image lit_ball(double spot_peak, const float (&spot_colour)[3] = {1, 1, 1}, double spot_radius = 6) {
  Image im(100, 100);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      if (std::hypot(x - 50.0, y - 50.0) >= 45) continue;
      const double diffuse = 0.05 + 0.55 * (x / 100.0);
      const double d = std::hypot(x - 60.0, y - 40.0) / spot_radius;
      const double spec = spot_peak * std::exp(-d * d);
      const float tint[3] = {0.8f, 0.45f, 0.3f};
      float* p = im.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<float>(diffuse * tint[c] + spec * spot_colour[c]);
    }
  }
  return im;
}

SceneResult scene_of(const Image& reference, const Image& student) {
  SceneResult s = failing_scene(0, {10, 10, 90, 90});
  s.reference = std::make_shared<const Image>(reference);
  s.student = student;
  return s;
}

Image mapped(const Image& im, const std::function<float(float, int)>& f) {
  Image out = im;
  for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = f(out.pixels[i], static_cast<int>(i % 3));
  return out;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(DescribeDifference, AUniformChangeOfIntensityIsSaidAsSuch) {
  const Image ref = lit_ball(0.35);
  const std::string text =
      describe_difference(scene_of(ref, mapped(ref, [](float v, int) { return 0.65f * v; })), {});
  EXPECT_TRUE(has(text, "Everywhere it is lit, your image is about 35% darker than the reference "
                        "(0.65 times its colours): a uniform change of intensity."))
      << text;
  EXPECT_FALSE(has(text, "highlight")) << text;
  EXPECT_FALSE(has(text, "hue")) << text;
}

TEST(DescribeDifference, AHueShiftNamesEachChannelsFactor) {
  const Image ref = lit_ball(0.35);
  const float k[3] = {1.0f, 0.8f, 0.7f};
  const std::string text =
      describe_difference(scene_of(ref, mapped(ref, [&](float v, int c) { return k[c] * v; })), {});
  EXPECT_TRUE(has(text, "your image has another hue: its red, green and blue are 1.00, 0.80 and "
                        "0.70 times the reference's."))
      << text;
  EXPECT_FALSE(has(text, "uniform change")) << text;
}

TEST(DescribeDifference, AGammaTooManyOrTooFewIsSaidAsAPower) {
  const Image ref = lit_ball(0.35);
  const std::string encoded = describe_difference(
      scene_of(ref, mapped(ref, [](float v, int) { return std::pow(v, 1 / 2.2f); })), {});
  EXPECT_TRUE(has(encoded, "Your image is about pow(reference, 1/2.2) everywhere it is lit: it is "
                           "gamma-encoded once more than the reference."))
      << encoded;
  EXPECT_FALSE(has(encoded, "highlight")) << encoded;
  const std::string decoded = describe_difference(
      scene_of(ref, mapped(ref, [](float v, int) { return std::pow(v, 2.2f); })), {});
  EXPECT_TRUE(has(decoded, "pow(reference, 2.2)")) << decoded;
  EXPECT_TRUE(has(decoded, "gamma-decoded once more")) << decoded;
}

TEST(DescribeDifference, ADimmerTintedHighlightIsDimmerNotNarrowerOrMoved) {
  // The specular term multiplied by the diffuse colour: half as bright, red.
  const float red[3] = {0.9f, 0.35f, 0.2f};
  const Image ref = lit_ball(0.9);
  const Image student = lit_ball(0.9 * 0.6, red);
  const std::string text = describe_difference(scene_of(ref, student), {});
  EXPECT_TRUE(has(text, "The highlight is dimmer (about")) << text;
  EXPECT_TRUE(has(text, "and tinted (more red)")) << text;
  EXPECT_FALSE(has(text, "narrower")) << text;
  EXPECT_FALSE(has(text, "sits at")) << text;
  EXPECT_FALSE(has(text, "everywhere")) << text;  // the diffuse part is the same
}

TEST(DescribeDifference, AWiderOrNarrowerHighlightOfTheSameBrightness) {
  const Image ref = lit_ball(0.9);
  const std::string wider = describe_difference(scene_of(ref, lit_ball(0.9, {1, 1, 1}, 12)), {});
  EXPECT_TRUE(has(wider, "The highlight is wider (")) << wider;
  EXPECT_FALSE(has(wider, "dimmer")) << wider;
  const std::string narrower = describe_difference(scene_of(ref, lit_ball(0.9, {1, 1, 1}, 3)), {});
  EXPECT_TRUE(has(narrower, "The highlight is narrower (")) << narrower;
  EXPECT_FALSE(has(narrower, "sits at")) << narrower;
}

TEST(DescribeDifference, ALightFallingOffWithDistanceIsNoUniformChange) {
  // Attenuation: darker the farther from the light at the upper right.
  const Image ref = lit_ball(0.35);
  Image student = ref;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x) {
      const double a = 1 / (1 + 0.0004 * (std::pow(x - 100.0, 2) + y * y));
      for (int c = 0; c < 3; ++c) student.pixel(x, y)[c] = static_cast<float>(student.pixel(x, y)[c] * a);
    }
  const std::string text = describe_difference(scene_of(ref, student), {});
  EXPECT_FALSE(has(text, "everywhere")) << text;
  EXPECT_FALSE(has(text, "wider")) << text;
  EXPECT_FALSE(has(text, "narrower")) << text;
}

TEST(DescribeDifference, AnImageLeftInTheDarkIsNoUniformChange) {
  // The light from the wrong side: only the ambient term remains where the
  // reference is lit. Small in absolute terms, it is no "0.07 times".
  const Image ref = lit_ball(0.35);
  Image student = ref;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if (std::hypot(x - 50.0, y - 50.0) < 45)
        for (int c = 0; c < 3; ++c) student.pixel(x, y)[c] = 0.03f;
  const std::string text = describe_difference(scene_of(ref, student), {});
  EXPECT_FALSE(has(text, "everywhere")) << text;
  EXPECT_TRUE(has(text, "The highlight is missing")) << text;
}

TEST(DescribeDifference, ARegionalErrorGetsNoGlobalSentence) {
  const Image ref = lit_ball(0.35);
  Image student = ref;
  for (int y = 50; y < 100; ++y)
    for (int x = 0; x < 50; ++x)
      for (int c = 0; c < 3; ++c) student.pixel(x, y)[c] *= 0.3f;
  const std::string text = describe_difference(scene_of(ref, student), {});
  EXPECT_FALSE(has(text, "everywhere")) << text;
  EXPECT_FALSE(has(text, "highlight")) << text;
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

// phong with two public scenes and one hidden one; `public_pass` and
// `hidden_pass` say which of them pass.
CheckResult with_a_hidden_scene(bool public_pass, bool hidden_pass) {
  CheckResult r = sample_result();
  r.tasks.pop_back();
  TaskResult& task = r.tasks[0];
  SceneResult ball = failing_scene(0, {});
  ball.passed = public_pass;
  SceneResult knot = ball;
  knot.scene_id = "knot";
  SceneResult hidden = failing_scene(0, {});
  hidden.scene_id = "hidden-1";
  hidden.hidden = true;
  hidden.passed = hidden_pass;
  task.scenes = {ball, knot, hidden};
  const int passed = task.scenes_passed();
  task.points = task.max_points * passed / 3;
  task.verdict = passed == 3 ? Verdict::pass : Verdict::fail;
  return r;
}

TEST(GradescopeResults, ThePublicScenesTestSaysNothingOfTheHiddenOnes) {
  const nlohmann::json j = gradescope_results(with_a_hidden_scene(true, false), SheetSpec{}, {});
  ASSERT_EQ(j["tests"].size(), 2u);
  const auto& shown = j["tests"][0];
  EXPECT_EQ(shown["visibility"], "visible");
  EXPECT_EQ(shown["status"], "passed") << shown.dump();
  EXPECT_EQ(shown["tags"], nlohmann::json::array({"pass"}));
  EXPECT_EQ(shown["output"].get<std::string>().rfind("pass: 2 of 2 scenes pass\n", 0), 0u)
      << shown["output"];
  const auto& after = j["tests"][1];
  EXPECT_EQ(after["visibility"], "after_published");
  EXPECT_EQ(after["status"], "failed");
  EXPECT_EQ(after["tags"], nlohmann::json::array({"fail"}));
  EXPECT_EQ(after["output"].get<std::string>().rfind("fail: 0 of 1 scenes pass\n", 0), 0u)
      << after["output"];

  // And the other way round: the hidden scenes' test passes on its own.
  const nlohmann::json k = gradescope_results(with_a_hidden_scene(false, true), SheetSpec{}, {});
  EXPECT_EQ(k["tests"][0]["status"], "failed");
  EXPECT_EQ(k["tests"][1]["status"], "passed");
  EXPECT_EQ(k["tests"][1]["tags"], nlohmann::json::array({"pass"}));
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

// No figure in the dumped JSON has more than two decimals (four for a share).
bool has_long_decimals(const nlohmann::json& j) {
  const std::string text = j.dump();
  for (std::size_t at = text.find('.'); at != std::string::npos; at = text.find('.', at + 1)) {
    std::size_t digits = 0;
    while (at + 1 + digits < text.size() &&
           std::isdigit(static_cast<unsigned char>(text[at + 1 + digits])))
      ++digits;
    if (digits > 4 && at > 0 && std::isdigit(static_cast<unsigned char>(text[at - 1]))) return true;
  }
  return false;
}

TEST(MachineReadablePoints, AreRoundedToTwoDecimals) {
  // One scene of three passes: 10/3 points; the hidden scene is a third.
  CheckResult r = with_a_hidden_scene(true, false);
  r.tasks[0].scenes[1].passed = false;
  r.tasks[0].points = 10.0 / 3;
  const nlohmann::json gradescope = gradescope_results(r, SheetSpec{}, {});
  EXPECT_FALSE(has_long_decimals(gradescope)) << gradescope.dump(2);
  EXPECT_EQ(gradescope["score"].get<double>(), 3.33);
  EXPECT_EQ(gradescope["tests"][0]["score"].get<double>(), 3.33);
  EXPECT_EQ(gradescope["tests"][0]["max_score"].get<double>(), 6.67);
  // The hidden share is what the public one leaves: the two add up to the task.
  EXPECT_EQ(gradescope["tests"][1]["score"].get<double>(), 0.0);
  EXPECT_EQ(gradescope["tests"][1]["max_score"].get<double>(), 3.33);

  const nlohmann::json classroom = classroom_results(r, SheetSpec{});
  EXPECT_FALSE(has_long_decimals(classroom)) << classroom.dump(2);
  EXPECT_EQ(classroom["tests"][0]["score"].get<double>(), 3.33);

  const nlohmann::json prairielearn = prairielearn_results(r, SheetSpec{}, {});
  EXPECT_FALSE(has_long_decimals(prairielearn)) << prairielearn.dump(2);
  EXPECT_EQ(prairielearn["tests"][0]["points"].get<double>(), 3.33);
  EXPECT_EQ(prairielearn["score"].get<double>(), 0.3333);

  // Whole points stay whole.
  r.tasks[0].points = 10;
  EXPECT_EQ(gradescope_results(r, SheetSpec{}, {})["score"].get<double>(), 10.0);
  EXPECT_EQ(classroom_results(r, SheetSpec{})["max_score"].get<double>(), 10.0);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(HtmlPage, NamesAMessagesPlaceByFileLineAndColumn) {
  CheckResult r = sample_result();
  r.tasks[1].diagnostics.error("student/sheet1/gamma.frag", 14, "'y' : undeclared identifier", 9);
  const std::string html = html_report(r, SheetSpec{}, {}, {});
  EXPECT_NE(html.find("<code class=where>student/sheet1/gamma.frag:14:9</code>"), std::string::npos)
      << html;
  // Without a column, file:line as before.
  EXPECT_NE(html.find("<code class=where>student/sheet1/gamma.frag:12</code>"), std::string::npos);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(HtmlPage, ShowsNoImageOfAHiddenSceneAndSaysWhatItShows) {
  CheckResult r = with_a_hidden_scene(false, false);
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  ImageIndex images;
  ASSERT_FALSE(write_scene_images(r, dir.path, ImagePolicy::failing, images).has_errors());
  ASSERT_EQ(images.count("phong/hidden-1"), 1u);
  const std::string html = html_report(r, SheetSpec{}, images, {});
  // The public scenes' images are there, the hidden one's are not.
  EXPECT_NE(html.find("alt=\"student render of ball\""), std::string::npos);
  EXPECT_EQ(html.find("render of hidden-1"), std::string::npos) << html;
  const std::size_t card = html.find("id=\"phong-hidden-1\"");
  ASSERT_NE(card, std::string::npos);
  EXPECT_EQ(html.find("<img", card), std::string::npos);
  EXPECT_EQ(html.find("not shown"), std::string::npos);
  EXPECT_NE(html.find("listed here without their images"), std::string::npos);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

// phong renders one scene and fails to render another; gamma does not
// build, so its scene is not tried.
CheckResult with_unrendered_scenes() {
  CheckResult r = sample_result();
  TaskResult& phong = r.tasks[0];
  phong.verdict = Verdict::fail;
  phong.points = 5;
  SceneResult plane;
  plane.scene_id = "plane";
  plane.diagnostics.error("", 0, "OpenGL reported GL_INVALID_OPERATION while drawing");
  phong.diagnostics.append(plane.diagnostics);
  phong.scenes.push_back(plane);
  SceneResult ball;
  ball.scene_id = "ball";
  r.tasks[1].scenes = {ball};
  return r;
}

TEST(JunitXml, ASceneThatWasNotRenderedIsAnErrorWithItsMessage) {
  const std::string xml = junit_xml(with_unrendered_scenes(), SheetSpec{}, {});
  EXPECT_NE(xml.find("<testcase classname=\"sheet1.phong\" name=\"plane\"><error type=\"render\" "
                     "message=\"not rendered: OpenGL reported GL_INVALID_OPERATION while "
                     "drawing\">error: OpenGL reported GL_INVALID_OPERATION while drawing"),
            std::string::npos)
      << xml;
  // The scene of a task that does not build is there, skipped: the build
  // testcase has the error.
  EXPECT_NE(xml.find("<testcase classname=\"sheet1.gamma\" name=\"ball\"><skipped "
                     "message=\"not rendered: the task does not build\"/></testcase>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("tests=\"5\" failures=\"0\" errors=\"2\" skipped=\"1\""), std::string::npos)
      << xml;
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(NoSceneRendered, IsSaidInsteadOfACountOfNothing) {
  // gamma does not build: its scene is not rendered. phong has no scene at all.
  CheckResult r = with_unrendered_scenes();
  TaskResult empty = r.tasks[0];
  empty.task_id = "toon";
  empty.verdict = Verdict::timeout;
  empty.points = 0;
  empty.scenes.clear();
  r.tasks.push_back(empty);
  const std::string text = terminal_report(r, SheetSpec{}, {}, {});
  EXPECT_NE(text.find("gamma  ERROR   0 / 10 points   no scene rendered   Gamma"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("toon   TIMEOUT 0 / 10 points   no scene rendered"), std::string::npos)
      << text;
  EXPECT_NE(text.find("phong  FAIL    5 / 10 points   1 of 2 scenes"), std::string::npos) << text;
  const std::string html = html_report(r, SheetSpec{}, {}, {});
  EXPECT_NE(html.find("<span class=task-title>no scene rendered</span>"), std::string::npos)
      << html;
  const nlohmann::json j = gradescope_results(r, SheetSpec{}, {});
  EXPECT_EQ(j["tests"][1]["output"].get<std::string>().rfind("error: no scene rendered\n", 0), 0u)
      << j["tests"][1]["output"];
  EXPECT_EQ(j["tests"][2]["output"].get<std::string>().rfind("timeout: no scene rendered\n", 0), 0u)
      << j["tests"][2]["output"];
  for (const std::string& out : {text, html, j.dump()}) {
    EXPECT_EQ(out.find("0 of 0"), std::string::npos) << out;
    EXPECT_EQ(out.find("0 / 0 "), std::string::npos) << out;
  }
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(NotRendered, AnUnrenderedSceneIsListedWithWhy) {
  const CheckResult r = with_unrendered_scenes();
  const std::string why = "OpenGL reported GL_INVALID_OPERATION while drawing";
  const std::string text = terminal_report(r, SheetSpec{}, {}, {});
  EXPECT_NE(text.find("    FAIL plane\n         not rendered: " + why + "\n"), std::string::npos)
      << text;
  TerminalOptions german;
  german.language = "de";
  EXPECT_NE(terminal_report(r, SheetSpec{}, {}, german).find("nicht gerendert: " + why),
            std::string::npos);
  const std::string html = html_report(r, SheetSpec{}, {}, {});
  EXPECT_NE(html.find("<article class=\"scene fail\" id=\"phong-plane\"><h3><span "
                      "class=mark>FAIL</span> plane</h3>\n<p class=difference>Not rendered: " +
                      why + "</p>\n</article>"),
            std::string::npos)
      << html;
  EXPECT_NE(gradescope_results(r, SheetSpec{}, {})["tests"][0]["output"].get<std::string>().find(
                "FAIL plane: not rendered: " + why + "\n"),
            std::string::npos);
  // The scene of a task that does not build is not listed: the task's line
  // and messages say it all.
  EXPECT_EQ(text.find("FAIL ball"), std::string::npos) << text;
  EXPECT_EQ(html.find("id=\"gamma-ball\""), std::string::npos);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(GermanReport, NamesAKnownMistakeByItsGermanTitleWhereItHasOne) {
  CheckResult r = result_with_a_known_mistake();
  for (auto& scene : r.tasks[0].scenes) {
    if (scene.mistake) scene.mistake->title_translations["de"] = "interpolierte Normale nicht neu normiert";
  }
  TerminalOptions german;
  german.language = "de";
  const std::string text = terminal_report(r, SheetSpec{}, {}, german);
  EXPECT_NE(
      text.find("Derselbe bekannte Fehler wie in knot: interpolierte Normale nicht neu normiert."),
      std::string::npos)
      << text;
  HtmlOptions html_german;
  html_german.language = "de";
  const std::string html = html_report(r, SheetSpec{}, {}, html_german);
  EXPECT_NE(html.find("knot</a>:</b> interpolierte Normale nicht neu normiert</p>"),
            std::string::npos)
      << html;
  // In English, and in German where the catalogue has no German title, the English one.
  EXPECT_NE(terminal_report(r, SheetSpec{}, {}, {})
                .find("Same known mistake as in knot: interpolated normal not renormalised."),
            std::string::npos);
  for (auto& scene : r.tasks[0].scenes) {
    if (scene.mistake) scene.mistake->title_translations.clear();
  }
  EXPECT_NE(
      terminal_report(r, SheetSpec{}, {}, german)
          .find("Derselbe bekannte Fehler wie in knot: interpolated normal not renormalised."),
      std::string::npos);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(GermanReport, HasNoEnglishLabels) {
  CheckResult r = result_with_a_known_mistake();
  r.tasks[1].diagnostics.warning("student/sheet1/gamma.frag", 3, "'c' : unused", 5);
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  ImageIndex images;
  ASSERT_FALSE(write_scene_images(r, dir.path, ImagePolicy::all, images).has_errors());
  TerminalOptions terminal;
  terminal.language = "de";
  terminal.verbose = true;
  const std::string text = terminal_report(r, SheetSpec{}, images, terminal);
  EXPECT_NE(text.find("phong  NICHT BESTANDEN 0 / 10 Punkte   1 von 4 Szenen"), std::string::npos)
      << text;
  EXPECT_NE(text.find("gamma  FEHLER          0 / 10 Punkte"), std::string::npos) << text;
  EXPECT_NE(text.find("gesamt  0 / 20 Punkte   2 von 2 Aufgaben brauchen noch Arbeit"),
            std::string::npos)
      << text;
  // What differs stays English, as the compiler's messages do: only the labels are checked.
  for (const char* english : {"student folder", "renderer:", " points", " of 4 scenes", "FAIL",
                              "mean FLIP", "images:", "student |", "total", "tasks need work"}) {
    EXPECT_EQ(text.find(english), std::string::npos) << english << "\n" << text;
  }
  HtmlOptions html_options;
  html_options.language = "de";
  const std::string html = html_report(r, SheetSpec{}, images, html_options);
  EXPECT_NE(html.find("<span class=\"badge fail\">nicht bestanden</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"badge error\">Fehler</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=severity>Warnung</span>"), std::string::npos);
  EXPECT_NE(html.find("alt=\"dein Bild von knot\""), std::string::npos);
  for (const char* english :
       {">fail<", ">error<", ">warning<", ">FAIL<", "render of", "heat map of", "alt=\"yours\"",
        "alt=\"reference\"", "mean FLIP", " points"}) {
    EXPECT_EQ(html.find(english), std::string::npos) << english;
  }
}

}  // namespace
}  // namespace sg
