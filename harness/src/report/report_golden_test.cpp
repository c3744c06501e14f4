// The whole text of the terminal report, the HTML page, the JUnit XML and
// Gradescope's results.json for a few fixed submissions, against the golden
// files in tests/data/golden/ (golden.hpp: SHADERGRADE_UPDATE_GOLDEN=1 or
// `make golden` rewrites them).
//
// The results are made by hand, not rendered, so that the files are the same
// with every Mesa and on every machine: the images are simple shapes drawn
// with + and * alone, and every figure a renderer or FLIP would compute
// (differing pixels, mean FLIP, ...) is set to a fixed value, as is what
// rendered (a Mesa 22.3.6 llvmpipe). The images and the student's source
// are written to a scratch folder, which is SHADERGRADE_DISPLAY_BASE while
// a case runs, so that image paths read "out/<task>/<scene>-diff.png"
// wherever the tests run. Two things are normalised before comparing, and
// only these: the scratch folder is taken off the front of the absolute
// paths the compile messages name (they then read "student/sheet3/..."),
// and the HTML page's base64 images become "IMAGE" (their bytes depend on
// the zlib that wrote them).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "golden.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/spec.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

// Three tasks, titles in English and German; two scenes of phong and one of
// gamma are hidden ones, as a grading file adds them.
const char* kSheet = R"([sheet]
id = "sheet3"
title = "Sheet 3: Lighting"
version = "3"

[interface]
attributes = [
  { name = "inPosition", type = "vec3", location = 0, semantic = "position" },
  { name = "inNormal",   type = "vec3", location = 1, semantic = "normal" },
]
outputs = [{ name = "outColor", type = "vec4", location = 0 }]
uniforms = [{ name = "uMVP", type = "mat4", source = "model_view_projection" }]

[scene.ball]
description = "a sphere lit from the upper right"
mesh = { kind = "sphere" }

[scene.torus]
description = "a torus from above"
mesh = { kind = "torus" }

[scene.knot]
mesh = { kind = "torus", minor_radius = 0.2 }

[scene.cube]
description = "a cube, one face to the light"
mesh = { kind = "cube" }

[scene.plane]
mesh = { kind = "plane" }

[scene.ball-far]
hidden = true
mesh = { kind = "sphere" }

[scene.torus-tilted]
hidden = true
mesh = { kind = "torus" }
model = { rotate = [40, 0, 0] }

[scene.plane-grazing]
hidden = true
mesh = { kind = "plane" }

[[task]]
id = "phong"
title = "Phong shading"
title_de = "Phong-Beleuchtung"
points = 10
vertex = "phong.vert"
fragment = "phong.frag"
scenes = ["ball", "torus", "knot", "ball-far", "torus-tilted"]
tolerance = { max_error_share = 0.002 }

[[task]]
id = "gamma"
title = "Gamma correction"
title_de = "Gammakorrektur"
points = 5
vertex = "gamma.vert"
fragment = "gamma.frag"
scenes = ["ball", "plane", "plane-grazing"]

[[task]]
id = "toon"
title = "Toon shading with outlines"
title_de = "Cel-Shading mit Umrissen"
points = 5
vertex = "toon.vert"
fragment = "toon.frag"
scenes = ["ball", "cube", "plane"]
)";

// The student's gamma.frag, whose line 12 the compile error points at: the
// HTML page shows the lines around it.
const char* kGammaSource = R"(#version 330 core
in vec3 vNormal;
in vec3 vColor;
out vec4 outColor;

vec3 to_srgb(vec3 linear) {
  return pow(linear, vec3(1.0 / 2.2));
}

void main() {
  vec3 c = max(vColor, 0.0);
  outColor = vec4(to_srgb(lienar), 1.0);
}
)";

const SheetSpec& sheet() {
  static const SheetSpec spec = [] {
    auto parsed = parse_sheet(kSheet, "sheet.toml", ".");
    EXPECT_TRUE(parsed.ok()) << parsed.diagnostics().to_string();
    return parsed.ok() ? parsed.value() : SheetSpec{};
  }();
  return spec;
}

BackendInfo fixed_backend() {
  BackendInfo info;
  info.name = "egl";
  info.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
  info.gl_version = "4.5 (Core Profile) Mesa 22.3.6";
  info.driver_version = "Mesa 22.3.6";
  info.vendor = "Mesa";
  info.context = "EGL 1.5 (Mesa Project), surfaceless platform";
  return info;
}

constexpr int kSize = 100;

// An orange disc on black, brighter to the right, with a white highlight at
// (62, 38); `gain` scales it all, `shadow` darkens the upper left quarter.
// Only + and * (no libm), so every machine draws the same pixels.
Image lit_disc(double gain = 1.0, double shadow = 1.0) {
  Image im(kSize, kSize);
  const double tint[3] = {0.8, 0.45, 0.3};
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double dx = x - 50.0, dy = y - 50.0;
      if (dx * dx + dy * dy >= 40.0 * 40.0) continue;
      const double diffuse = 0.1 + 0.5 * x / kSize;
      const double hx = x - 62.0, hy = y - 38.0;
      const double fall = 1 - (hx * hx + hy * hy) / 36.0;
      const double spot = fall > 0 ? 0.5 * fall * fall : 0.0;
      const double dim = x < 50 && y < 50 ? shadow : 1.0;
      float* p = im.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<float>(gain * dim * (diffuse * tint[c] + spot));
    }
  }
  return im;
}

// A scene of the sheet, rendered: student and reference alike (it passes)
// with the figures of a close match.
SceneResult passing(const std::string& id) {
  SceneResult s;
  const SceneSpec* spec = sheet().find_scene(id);
  s.scene_id = id;
  s.description = spec ? spec->description : "";
  s.hidden = spec && spec->hidden;
  s.rendered = true;
  s.passed = true;
  s.reference = std::make_shared<const Image>(lit_disc());
  s.student = lit_disc();
  s.reference_origin = "baked";
  s.comparison.flip = FloatMap(kSize, kSize);
  s.comparison.stats.mean = 0.0031;
  s.comparison.stats.weighted_median = 0.0012;
  s.comparison.stats.max = 0.184;
  s.comparison.differing_pixels = 0;
  s.comparison.differing_share = 0;
  return s;
}

// The same scene failing: `student` drawn instead, with the figures given.
SceneResult failing(const std::string& id, const Image& student, std::int64_t differing,
                    PixelRegion region, double luminance_delta, double mean_flip) {
  SceneResult s = passing(id);
  s.passed = false;
  s.student = student;
  Comparison& c = s.comparison;
  c.differing_pixels = differing;
  c.differing_share = static_cast<double>(differing) / (kSize * kSize);
  c.differing_region = region;
  c.mean_luminance_delta = luminance_delta;
  c.mean_channel_delta[0] = luminance_delta * 1.2;
  c.mean_channel_delta[1] = luminance_delta;
  c.mean_channel_delta[2] = luminance_delta * 0.8;
  c.stats.mean = mean_flip;
  c.stats.weighted_median = mean_flip * 0.6;
  c.stats.max = 0.732;
  c.share_ok = false;
  c.mean_ok = mean_flip <= 0.05;
  return s;
}

// Not rendered, with the messages that say why (none when its task did
// not build), as the pipeline keeps them.
SceneResult unrendered(const std::string& id, const Diagnostics& why = {}) {
  SceneResult s = passing(id);
  s.rendered = false;
  s.passed = false;
  s.reference.reset();
  s.student = Image();
  s.comparison = Comparison{};
  s.diagnostics = why;
  return s;
}

MistakeMatch not_renormalised() {
  MistakeMatch m;
  m.id = "not-renormalised";
  m.title = "interpolated normal not renormalised";
  m.title_translations["de"] = "interpolierte Normale nicht neu normiert";
  m.hint =
      "Your image matches a render where the interpolated normal is not renormalised: "
      "normalize(vNormal) in the fragment shader before you light with it.";
  m.hint_translations["de"] =
      "Dein Bild gleicht einem Bild, in dem die interpolierte Normale nicht neu normiert wird: "
      "normalize(vNormal) im Fragment-Shader, bevor du damit beleuchtest.";
  m.mean_error = 0.0042;
  m.differing_share = 0.0003;
  m.parts = {m.id};
  return m;
}

TaskResult task(const std::string& id, Verdict verdict, double points_got) {
  TaskResult t;
  const TaskSpec* spec = sheet().find_task(id);
  t.task_id = id;
  t.title = spec ? spec->title : id;
  t.max_points = spec ? spec->points : 0;
  t.points = points_got;
  t.verdict = verdict;
  return t;
}

CheckResult result_of(std::vector<TaskResult> tasks) {
  CheckResult r;
  r.sheet_id = "sheet3";
  r.sheet_version = "3";
  r.student_dir = "student/sheet3";
  r.backend = fixed_backend();
  r.renderer = r.backend.description();
  r.tasks = std::move(tasks);
  return r;
}

// Every task passes, on the public scenes.
CheckResult all_passing() {
  TaskResult phong = task("phong", Verdict::pass, 10);
  phong.scenes = {passing("ball"), passing("torus"), passing("knot")};
  TaskResult gamma = task("gamma", Verdict::pass, 5);
  gamma.scenes = {passing("ball"), passing("plane")};
  TaskResult toon = task("toon", Verdict::pass, 5);
  toon.scenes = {passing("ball"), passing("cube"), passing("plane")};
  return result_of({phong, gamma, toon});
}

// phong matches a known mistake on two scenes; gamma does not compile
// (the error at `gamma_source`, line 12); toon is uniformly too dark on
// one scene and does not render another.
CheckResult with_failures(const fs::path& gamma_source) {
  TaskResult phong = task("phong", Verdict::fail, 10.0 / 3);
  SceneResult torus = failing("torus", lit_disc(1.0, 0.7), 412, {12, 14, 47, 45}, -0.12, 0.0187);
  torus.mistake = not_renormalised();
  SceneResult knot = failing("knot", lit_disc(1.0, 0.7), 377, {15, 13, 48, 44}, -0.11, 0.0171);
  knot.mistake = not_renormalised();
  phong.scenes = {passing("ball"), torus, knot};

  TaskResult gamma = task("gamma", Verdict::error, 0);
  const std::string file = gamma_source.generic_string();
  gamma.diagnostics.error(file, 12, "'lienar' : undeclared identifier", 27);
  gamma.diagnostics.error(file, 12, "'to_srgb' : no matching overloaded function found", 19);
  gamma.diagnostics.warning(file, 11, "'c' : variable is set but never used", 8);
  gamma.scenes = {unrendered("ball"), unrendered("plane")};

  TaskResult toon = task("toon", Verdict::fail, 5.0 / 3);
  Diagnostics draw_error;
  draw_error.error("", 0, "OpenGL reported GL_INVALID_OPERATION while drawing scene 'plane'");
  toon.diagnostics.append(draw_error);
  const SceneResult cube = failing("cube", lit_disc(0.65), 2380, {10, 10, 89, 89}, -0.09, 0.061);
  toon.scenes = {passing("ball"), cube, unrendered("plane", draw_error)};
  return result_of({phong, gamma, toon});
}

// With the grading file's hidden scenes, concealed as `check
// --conceal-hidden` hands them back (numbered, no description, no images):
// phong fails one hidden scene, gamma passes all, toon ran out of time.
CheckResult with_hidden_scenes() {
  auto concealed = [](SceneResult s, int n) {
    s.scene_id = "hidden-" + std::to_string(n);
    s.description = "a hidden scene";
    s.reference.reset();
    return s;
  };
  TaskResult phong = task("phong", Verdict::fail, 8);
  const SceneResult tilted =
      failing("torus-tilted", lit_disc(1.0, 0.7), 96, {30, 20, 52, 41}, -0.14, 0.0094);
  phong.scenes = {passing("ball"), passing("torus"), passing("knot"),
                  concealed(passing("ball-far"), 1), concealed(tilted, 2)};
  TaskResult gamma = task("gamma", Verdict::pass, 5);
  gamma.scenes = {passing("ball"), passing("plane"), concealed(passing("plane-grazing"), 1)};
  TaskResult toon = task("toon", Verdict::timeout, 0);
  toon.diagnostics.error("student/sheet3", 0,
                         "stopped at the time limit of 10 s per task: does a loop in the shader "
                         "never end?");
  return result_of({phong, gamma, toon});
}

// The folder a case writes its images and the student's source to, named
// the same in every output once normalised (see the top of the file).
class GoldenReport : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "sg-golden-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    scratch_ = pattern;
    // Image paths are shown relative to this base: the scratch folder's
    // own, so that they do not depend on the folder the tests run in.
    if (const char* base = std::getenv("SHADERGRADE_DISPLAY_BASE")) saved_base_ = base;
    ::setenv("SHADERGRADE_DISPLAY_BASE", scratch_.c_str(), 1);
    fs::create_directories(scratch_ / "student" / "sheet3");
    std::ofstream(scratch_ / "student" / "sheet3" / "gamma.frag") << kGammaSource;
  }
  void TearDown() override {
    if (saved_base_) {
      ::setenv("SHADERGRADE_DISPLAY_BASE", saved_base_->c_str(), 1);
    } else {
      ::unsetenv("SHADERGRADE_DISPLAY_BASE");
    }
    std::error_code ec;
    if (!scratch_.empty()) fs::remove_all(scratch_, ec);
  }

  fs::path gamma_source() const { return scratch_ / "student" / "sheet3" / "gamma.frag"; }

  // The failing scenes' images, as `check` writes them by default.
  ImageIndex images_of(const CheckResult& result) {
    ImageIndex images;
    const Diagnostics written =
        write_scene_images(result, scratch_ / "out", ImagePolicy::failing, images);
    EXPECT_FALSE(written.has_errors()) << written.to_string();
    return images;
  }

  // The output with the scratch folder taken off the front of its paths.
  std::string normalised(const std::string& text) const {
    const std::string prefix = scratch_.generic_string() + "/";
    std::string out = text;
    for (std::size_t at = out.find(prefix); at != std::string::npos; at = out.find(prefix, at)) {
      out.erase(at, prefix.size());
    }
    return out;
  }

  void expect_terminal(const std::string& file, const CheckResult& result,
                       const TerminalOptions& options) {
    EXPECT_TRUE(golden::matches(
        file, normalised(terminal_report(result, sheet(), images_of(result), options))));
  }

  void expect_html(const std::string& file, const CheckResult& result,
                   const std::string& language) {
    HtmlOptions options;
    options.language = language;
    EXPECT_TRUE(golden::matches(file, golden::without_image_data(normalised(html_report(
                                          result, sheet(), images_of(result), options)))));
  }

  void expect_junit(const std::string& file, const CheckResult& result) {
    EXPECT_TRUE(golden::matches(file, normalised(junit_xml(result, sheet(), images_of(result)))));
  }

  // Dumped as `check --json` writes it (which adds execution_time after).
  void expect_gradescope(const std::string& file, const CheckResult& result) {
    EXPECT_TRUE(golden::matches(
        file, normalised(gradescope_results(result, sheet(), images_of(result)).dump(2) + "\n")));
  }

  fs::path scratch_;
  std::optional<std::string> saved_base_;
};

TEST_F(GoldenReport, TerminalWhenEveryTaskPasses) {
  expect_terminal("terminal-passing.en.txt", all_passing(), {});
  TerminalOptions verbose;
  verbose.verbose = true;
  expect_terminal("terminal-passing.verbose.txt", all_passing(), verbose);
}

TEST_F(GoldenReport, TerminalWithFailures) {
  const CheckResult result = with_failures(gamma_source());
  expect_terminal("terminal-failing.en.txt", result, {});
  TerminalOptions german;
  german.language = "de";
  expect_terminal("terminal-failing.de.txt", result, german);
  TerminalOptions quiet;
  quiet.quiet = true;
  expect_terminal("terminal-failing.quiet.txt", result, quiet);
  TerminalOptions colour;
  colour.color = true;
  expect_terminal("terminal-failing.colour.txt", result, colour);
}

TEST_F(GoldenReport, TerminalWithHiddenScenes) {
  expect_terminal("terminal-hidden.en.txt", with_hidden_scenes(), {});
}

TEST_F(GoldenReport, HtmlWhenEveryTaskPasses) {
  expect_html("report-passing.html", all_passing(), "en");
}

TEST_F(GoldenReport, HtmlWithFailures) {
  const CheckResult result = with_failures(gamma_source());
  expect_html("report-failing.html", result, "en");
  expect_html("report-failing.de.html", result, "de");
}

TEST_F(GoldenReport, HtmlWithHiddenScenes) {
  expect_html("report-hidden.html", with_hidden_scenes(), "en");
}

TEST_F(GoldenReport, JunitXml) {
  expect_junit("junit-passing.xml", all_passing());
  expect_junit("junit-failing.xml", with_failures(gamma_source()));
  expect_junit("junit-hidden.xml", with_hidden_scenes());
}

TEST_F(GoldenReport, GradescopeResults) {
  expect_gradescope("gradescope-passing.json", all_passing());
  expect_gradescope("gradescope-failing.json", with_failures(gamma_source()));
  expect_gradescope("gradescope-hidden.json", with_hidden_scenes());
}

}  // namespace
}  // namespace sg
