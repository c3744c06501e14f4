// The real command on real folders: what a student sees.
#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <nlohmann/json.hpp>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) { return read_file(path).value_or(std::string()); }

// A copy of Sheet 1's folder (spec and assets), for tests that change it;
// `to` may exist already (a TempDir) or not, nor its parent.
void copy_sheet1(const fs::path& to) {
  fs::create_directories(to.parent_path());
  fs::copy(sheet1_dir(), to, fs::copy_options::recursive);
}

// Replaces the first `from` in the sheet.toml in `sheet_dir` by `to`.
void edit_spec(const fs::path& sheet_dir, const std::string& from, const std::string& to) {
  std::string spec = read_text(sheet_dir / "sheet.toml");
  const std::size_t at = spec.find(from);
  ASSERT_NE(at, std::string::npos) << "the spec no longer says: " << from;
  spec.replace(at, from.size(), to);
  std::ofstream(sheet_dir / "sheet.toml") << spec;
}

const std::string kReferenceLine = "reference = \"../../reference/sheet1\"";
const std::string kBakedLine = "baked_images = \"../../reference/sheet1/images\"";
const std::string kMistakesLine = "mistakes = \"../../reference/sheet1/mistakes/mistakes.toml\"";

// A student folder holding copies of the reference solutions.
void copy_reference_solutions(const fs::path& to) {
  for (const auto& entry : fs::directory_iterator(reference1_dir())) {
    if (entry.is_regular_file()) fs::copy_file(entry.path(), to / entry.path().filename());
  }
}

TEST(CheckCommand, TemplatesScoreLowButNeverCrash) {
  TempDir out;
  CommandResult r =
      run_shadergrade("check --student student/sheet1 --color never --out '" + out.path().string() +
                      "' --json '" + (out.path() / "results.json").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  for (const char* task : {"gouraud", "phong", "normalmap", "gamma"}) {
    EXPECT_NE(r.output.find(std::string("  ") + task), std::string::npos) << r.output;
  }
  EXPECT_NE(r.output.find("FAIL"), std::string::npos);
  EXPECT_NE(r.output.find("total"), std::string::npos);
  // Failing scenes name their diff images, and the images exist.
  EXPECT_NE(r.output.find("sphere-lowpoly-diff.png"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out.path() / "phong/sphere-lowpoly-diff.png"));
  EXPECT_TRUE(fs::exists(out.path() / "phong/sphere-lowpoly-heatmap.png"));

  auto json = nlohmann::json::parse(read_text(out.path() / "results.json"));
  ASSERT_TRUE(json.contains("score"));
  ASSERT_TRUE(json["tests"].is_array());
  ASSERT_EQ(json["tests"].size(), 4u);
  double sum = 0;
  for (const auto& t : json["tests"]) {
    for (const char* key : {"name", "score", "max_score", "status", "output"}) {
      EXPECT_TRUE(t.contains(key)) << key;
    }
    EXPECT_EQ(t["status"], "failed");
    EXPECT_EQ(t["max_score"], 10.0);
    sum += t["score"].get<double>();
  }
  EXPECT_DOUBLE_EQ(json["score"].get<double>(), sum);
  EXPECT_GT(json["execution_time"].get<double>(), 0.0);
  EXPECT_LT(sum, 40.0);
}

TEST(CheckCommand, ReferenceSolutionsPassWithExitZero) {
  TempDir out;
  CommandResult r = run_shadergrade("check --student reference/sheet1 --color never --out '" +
                                    out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("40 / 40 points"), std::string::npos) << r.output;
}

TEST(CheckCommand, MissingFileAndCompileErrorAreReportedAndTheRestIsGraded) {
  TempDir student, out;
  copy_reference_solutions(student.path());
  fs::remove(student.path() / "gouraud.frag");
  {
    // Two undeclared identifiers: both are reported, at their own lines.
    std::ofstream broken(student.path() / "phong.frag");
    broken << "#version 330 core\n"
              "layout(location = 0) out vec4 fragColor;\n"
              "void main() {\n"
              "  vec3 c = colour;\n"
              "  fragColor = vec4(c * brightness, 1.0);\n"
              "}\n";
  }
  CommandResult r = run_shadergrade("check --color never --student '" + student.path().string() +
                                    "' --out '" + out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string dir = student.path().generic_string();
  EXPECT_NE(r.output.find(dir + "/gouraud.frag: error: file not found"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(dir + "/phong.frag:4:12: error: 'colour' : undeclared identifier"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(dir + "/phong.frag:5:24: error: 'brightness' : undeclared identifier"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("gouraud    ERROR"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("phong      ERROR"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("normalmap  PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gamma      PASS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("20 / 40 points"), std::string::npos) << r.output;
}

// The stuck process cannot go on; a fresh one grades the other tasks.
TEST(CheckCommand, AnEndlessLoopIsATimeoutAndTheOtherTasksAreStillGraded) {
  TempDir student, out;
  copy_reference_solutions(student.path());
  std::string frag = read_text(student.path() / "phong.frag");
  // A loop whose exit depends on a uniform that never lets it end.
  frag.replace(frag.find("    fragColor = vec4(color, 1.0);"), 33,
               "    float k = 0.0;\n"
               "    while (uShininess > 0.0) { k += 1.0; if (k < -1.0) break; }\n"
               "    fragColor = vec4(color + k, 1.0);");
  std::ofstream(student.path() / "phong.frag") << frag;
  CommandResult r =
      run_shadergrade("check --time-limit 3 --color never --student '" + student.path().string() +
                      "' --out '" + out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("error: gave up after 3 s rendering scene 'sphere-lowpoly' of task "
                          "'phong': does a loop in the shader never end?"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("phong      TIMEOUT 0 / 10 points"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stopped after 3 s, the time limit of one compile or render"),
            std::string::npos)
      << r.output;
  for (const char* other : {"gouraud    PASS", "normalmap  PASS", "gamma      PASS"}) {
    EXPECT_NE(r.output.find(other), std::string::npos) << other << "\n" << r.output;
  }
  EXPECT_NE(r.output.find("30 / 40 points"), std::string::npos) << r.output;
}

// A loop the validation finds endless (its counter runs away from its
// bound) is named at its task with its line, once one render of it has run
// past the render bound, not after the driver's own loop cap (some 20 s).
TEST(CheckCommand, ALoopThatDoesNotEndIsNamedWithItsLineInSeconds) {
  TempDir student, out;
  copy_reference_solutions(student.path());
  std::string frag = read_text(student.path() / "phong.frag");
  const std::string::size_type at = frag.find("    fragColor = vec4(color, 1.0);");
  frag.replace(at, 33,
               "    float k = 0.0;\n"
               "    for (int i = 0; i < 4; i--) { k += uShininess; }\n"
               "    fragColor = vec4(color + k * 1e-9, 1.0);");
  const int loop_line =
      1 + static_cast<int>(std::count(frag.begin(), frag.begin() + static_cast<long>(at), '\n')) + 1;
  std::ofstream(student.path() / "phong.frag") << frag;
  CommandResult r = run_shadergrade("check --render-time-limit 1 --color never --student '" +
                                    student.path().string() + "' --out '" +
                                    out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  const std::string where = "phong.frag:" + std::to_string(loop_line);
  EXPECT_NE(r.output.find("a loop that does not end (" + where + ")"), std::string::npos)
      << where << "\n" << r.output;
  EXPECT_NE(r.output.find("phong      TIMEOUT 0 / 10 points"), std::string::npos) << r.output;
  for (const char* other : {"gouraud    PASS", "normalmap  PASS", "gamma      PASS"}) {
    EXPECT_NE(r.output.find(other), std::string::npos) << other << "\n" << r.output;
  }
}

// A real SIGSEGV during a task (sent from outside, while the first task's
// endless loop keeps the process inside it): the crash handler starts the
// check again with that task settled as a crash, and the rest is graded.
TEST(CheckCommand, ACrashDuringATaskIsACrashAndTheOtherTasksAreStillGraded) {
  TempDir student, out;
  copy_reference_solutions(student.path());
  std::string frag = read_text(student.path() / "gouraud.frag");
  frag.replace(frag.find("    fragColor = vec4(vColor, 1.0);"), 34,
               "    float k = 0.0;\n"
               "    while (uLightPos.x > -1.0e9) { k += 1.0; if (k < -1.0) break; }\n"
               "    fragColor = vec4(vColor + k, 1.0);");
  frag.replace(frag.find("void main() {"), 13, "uniform vec3 uLightPos;\nvoid main() {");
  std::ofstream(student.path() / "gouraud.frag") << frag;
  // The output goes to a file: the crashing process must not be the one
  // the shell's `wait` outlives with its pipe still open.
  const fs::path log = out.path() / "log.txt";
  CommandResult r =
      run_command("cd '" + source_dir().string() + "' && { '" + SHADERGRADE_BINARY +
                  "' check --time-limit 60 --color never " + "--student '" +
                  student.path().string() + "' --out '" + out.path().string() + "' > '" +
                  log.string() + "' 2>&1 & pid=$!; sleep 3; kill -SEGV $pid; wait $pid; }");
  r.output = read_text(log);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("gouraud    CRASH   0 / 10 points"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the grader crashed on this task (SIGSEGV, Segmentation fault)"),
            std::string::npos)
      << r.output;
  for (const char* other : {"phong      PASS", "normalmap  PASS", "gamma      PASS"}) {
    EXPECT_NE(r.output.find(other), std::string::npos) << other << "\n" << r.output;
  }
}

// What the crash handler settles when the memory limit was nearly reached:
// the task is an error that names the limit, the others are graded.
TEST(CheckCommand, ATaskSettledAsOutOfMemoryIsAnErrorNamingTheLimit) {
  TempDir out;
  CommandResult r = run_shadergrade(
      "check --color never --student reference/sheet1 --settled phong=oom:1024 --out '" +
      out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("phong      ERROR   0 / 10 points"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ran out of memory (limit 1024 MiB) while compiling or drawing"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("gamma      PASS"), std::string::npos) << r.output;
}

TEST(CheckCommand, ABrokenReferenceSolutionIsASetupError) {
  TempDir sheet, reference, out;
  copy_sheet1(sheet.path());
  copy_reference_solutions(reference.path());
  std::ofstream(reference.path() / "gamma.frag") << "#version 330 core\nvoid main() { oops }\n";
  edit_spec(sheet.path(), kReferenceLine, "reference = \"" + reference.path().string() + "\"");
  CommandResult r = run_shadergrade("check --task gamma --color never --no-cache --sheet '" +
                                    sheet.path().string() + "' --student reference/sheet1 --out '" +
                                    out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the reference solution of task 'gamma' does not build"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(reference.path().string() + "/gamma.frag:2"), std::string::npos)
      << r.output;
}

TEST(CheckCommand, CompareOnTheWrittenImagesReproducesTheFigures) {
  TempDir out;
  CommandResult check = run_shadergrade(
      "check --task normalmap --color never --student "
      "reference/sheet1/mistakes/normalmap/green-flipped --out '" +
      out.path().string() + "'");
  ASSERT_EQ(check.exit_code, 1) << check.output;
  const std::string dir = (out.path() / "normalmap").string();
  CommandResult compare = run_shadergrade("compare '" + dir + "/bumps-plane-reference.png' '" +
                                          dir + "/bumps-plane-student.png' --json");
  auto j = nlohmann::json::parse(compare.output);
  std::string count = std::to_string(j["differing_pixels"].get<long long>());
  if (count.size() > 3) count.insert(count.size() - 3, ",");
  const std::size_t scene = check.output.find("FAIL bumps-plane");
  ASSERT_NE(scene, std::string::npos) << check.output;
  EXPECT_EQ(check.output.find("(" + count + " px)", scene),
            check.output.find(" px)", scene) - count.size() - 1)
      << "compare counts " << count << " differing pixels; check said:\n"
      << check.output;
}

TEST(CheckCommand, OneTaskOnly) {
  TempDir out;
  CommandResult r = run_shadergrade(
      "check --task gamma --student reference/sheet1 --color never "
      "--out '" +
      out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("phong"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("10 / 10 points"), std::string::npos) << r.output;
}

TEST(CheckCommand, UnknownTaskIsAUsageError) {
  CommandResult r = run_shadergrade("check --task phnog --out /tmp/sg-unused");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("there is no task 'phnog'"), std::string::npos) << r.output;
}

TEST(CheckCommand, MalformedSpecIsASetupErrorWithItsLine) {
  TempDir sheet;
  copy_sheet1(sheet.path());
  edit_spec(sheet.path(), "[scene.knot]\n", "[scene.knot]\nscnee = 1\n");
  CommandResult r = run_shadergrade("check --sheet '" + sheet.path().string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("sheet.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown key 'scnee' in scene 'knot'"), std::string::npos) << r.output;
}

TEST(BakedReferences, AreUsedWhenTheSolutionsAreAbsent) {
  // A student kit: the sheet without reference shaders, with baked images.
  TempDir kit, out;
  copy_sheet1(kit.path() / "exercises/sheet1");
  CommandResult bake = run_shadergrade("bake --out '" + (kit.path() / "images").string() + "'");
  ASSERT_EQ(bake.exit_code, 0) << bake.output;
  auto manifest = nlohmann::json::parse(read_text(kit.path() / "images/manifest.json"));
  EXPECT_NE(manifest["renderer"].get<std::string>().find("OpenGL"), std::string::npos);
  EXPECT_TRUE(fs::exists(kit.path() / "images/phong/knot.png"));

  // Point the copied sheet at the baked images and at no reference folder.
  edit_spec(kit.path() / "exercises/sheet1", kReferenceLine, "reference = \"none\"");
  edit_spec(kit.path() / "exercises/sheet1", kBakedLine, "baked_images = \"../../images\"");
  CommandResult r =
      run_shadergrade("check --color never --sheet '" + (kit.path() / "exercises/sheet1").string() +
                      "' --student reference/sheet1 --out '" + out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(kit.path() / "images/mistakes/normalmap/green-flipped/bumps-plane.png"));

  // The kit's mistakes catalogue has the hints but none of the mistakes'
  // shaders: their baked images stand in, and the diagnosis still works.
  fs::create_directories(kit.path() / "mistakes");
  fs::copy_file(reference1_dir() / "mistakes/mistakes.toml", kit.path() / "mistakes/mistakes.toml");
  edit_spec(kit.path() / "exercises/sheet1", kMistakesLine,
            "mistakes = \"../../mistakes/mistakes.toml\"");
  CommandResult mistaken =
      run_shadergrade("check --color never --task normalmap --sheet '" +
                      (kit.path() / "exercises/sheet1").string() +
                      "' --student reference/sheet1/mistakes/normalmap/green-flipped --out '" +
                      out.path().string() + "'");
  EXPECT_EQ(mistaken.exit_code, 1) << mistaken.output;
  EXPECT_NE(mistaken.output.find("the green (y) component of the tangent-space normal is negated"),
            std::string::npos)
      << mistaken.output;
}

TEST(BakedReferences, AStaleImageIsNamedWithAWarning) {
  TempDir sheet, out;
  copy_sheet1(sheet.path());
  fs::copy(reference1_dir() / "images", sheet.path() / "images", fs::copy_options::recursive);
  edit_spec(sheet.path(), kBakedLine, "baked_images = \"images\"");
  edit_spec(sheet.path(), kReferenceLine, "reference = \"" + reference1_dir().string() + "\"");
  auto manifest = nlohmann::json::parse(read_text(sheet.path() / "images/manifest.json"));
  manifest["images"]["gamma/albedo-cube"]["scene_hash"] = "0000000000000000";
  std::ofstream(sheet.path() / "images/manifest.json") << manifest.dump();

  CommandResult r =
      run_shadergrade("check --baked --task gamma --color never --sheet '" + sheet.path().string() +
                      "' --student reference/sheet1 --out '" + out.path().string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("albedo-cube.png: warning: this baked image was made for an earlier "
                          "version of scene 'albedo-cube'"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("albedo-sphere.png: warning"), std::string::npos) << r.output;
}

TEST(CompareCommand, IdenticalImagesAndAHeatMap) {
  TempDir out;
  CommandResult bake = run_shadergrade("bake --out '" + out.path().string() + "'");
  ASSERT_EQ(bake.exit_code, 0) << bake.output;
  const std::string a = (out.path() / "phong/sphere-lowpoly.png").string();
  const std::string b = (out.path() / "gouraud/sphere-lowpoly.png").string();
  CommandResult same = run_shadergrade("compare '" + a + "' '" + a + "' --json");
  EXPECT_EQ(same.exit_code, 0) << same.output;
  auto j = nlohmann::json::parse(same.output);
  EXPECT_EQ(j["mean"].get<double>(), 0.0);
  CommandResult differ = run_shadergrade("compare '" + a + "' '" + b + "' --heatmap '" +
                                         (out.path() / "heat.png").string() + "'");
  EXPECT_EQ(differ.exit_code, 1) << differ.output;
  EXPECT_NE(differ.output.find("weighted median"), std::string::npos);
  EXPECT_TRUE(fs::exists(out.path() / "heat.png"));
}

// PNG is read in-process; every other format needs the OpenImageIO plugin.
TEST(CompareCommand, AMissingImagePluginIsASetupErrorThatSaysSo) {
  TempDir dir;
  const std::string image = (dir.path() / "render.tga").string();
  std::ofstream(image) << "a Targa file, as far as the name goes";
  CommandResult r = run_shadergrade("compare " + image + " " + image,
                                    "SHADERGRADE_OIIO_PLUGIN=/nonexistent/libshadergrade_oiio.so");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot load the image plugin /nonexistent/libshadergrade_oiio.so"),
            std::string::npos)
      << r.output;
}

TEST(CompareCommand, PngNeedsNoImagePlugin) {
  CommandResult r = run_shadergrade(
      "compare exercises/sheet1/assets/albedo.png exercises/sheet1/assets/albedo.png",
      "SHADERGRADE_OIIO_PLUGIN=/nonexistent/libshadergrade_oiio.so");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(CompareCommand, AMissingFileIsNamed) {
  CommandResult r = run_shadergrade("compare nothing-here.png exercises/sheet1/assets/albedo.png");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nothing-here.png: error: image file not found"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace sg::e2e

namespace sg::e2e {
namespace {

TEST(CheckCommand, ConcealedHiddenScenesKeepTheirNamesOnlyInTheGradesFile) {
  TempDir out;
  CommandResult r = run_shadergrade(
      "check --sheet grading/sheet1.toml --task phong --conceal-hidden --color never "
      "--student reference/sheet1/mistakes/phong/light-reversed --out '" +
      out.path().string() + "' --json '" + (out.path() / "results.json").string() + "' --grades '" +
      (out.path() / "grades.json").string() + "' --html");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL hidden-1 (a hidden scene)"), std::string::npos) << r.output;
  const std::string report = read_text(out.path() / "report.html");
  EXPECT_NE(report.find("hidden-1"), std::string::npos);
  EXPECT_EQ(report.find("hidden-sphere-warm"), std::string::npos);
  // No image of a hidden scene is embedded.
  EXPECT_EQ(report.find("render of hidden"), std::string::npos);
  EXPECT_EQ(r.output.find("hidden-sphere-warm"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(out.path() / "results.json").find("hidden-sphere-warm"), std::string::npos);
  EXPECT_NE(read_text(out.path() / "grades.json").find("hidden-sphere-warm"), std::string::npos);
  EXPECT_TRUE(fs::exists(out.path() / "phong/knot-diff.png"));
  for (const auto& entry : fs::directory_iterator(out.path() / "phong")) {
    EXPECT_EQ(entry.path().filename().string().find("hidden"), std::string::npos) << entry.path();
  }
  // In German the stand-in's description is German too, and the real
  // scene's German description is not shown.
  CommandResult german = run_shadergrade(
      "check --sheet grading/sheet1.toml --task phong --conceal-hidden --color never --lang de "
      "--baked --images none --student reference/sheet1/mistakes/phong/light-reversed --out '" +
      out.path().string() + "'");
  EXPECT_NE(german.output.find("hidden-1 (eine versteckte Szene)"), std::string::npos)
      << german.output;
  EXPECT_EQ(german.output.find("warmes Licht"), std::string::npos) << german.output;
}

}  // namespace
}  // namespace sg::e2e
