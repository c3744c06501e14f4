// The parts of the pipeline that need no GL context: the grading rule, the
// contract's uniforms, reading shader files.
#include "shadergrade/pipeline.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <optional>
#include <stdexcept>

namespace sg {
namespace {

namespace fs = std::filesystem;

TEST(GradingRule, PointsAreTheShareOfPassingScenes) {
  EXPECT_DOUBLE_EQ(task_points(10, 4, 4), 10.0);
  EXPECT_DOUBLE_EQ(task_points(10, 3, 4), 7.5);
  EXPECT_DOUBLE_EQ(task_points(10, 0, 4), 0.0);
  EXPECT_DOUBLE_EQ(task_points(10, 0, 0), 0.0);
}

TEST(GradingRule, Verdicts) {
  EXPECT_EQ(task_verdict(4, 4, false), Verdict::pass);
  EXPECT_EQ(task_verdict(3, 4, false), Verdict::fail);
  EXPECT_EQ(task_verdict(3, 4, true), Verdict::fail);
  EXPECT_EQ(task_verdict(0, 4, true), Verdict::error);
  EXPECT_EQ(task_verdict(0, 0, false), Verdict::fail);
  EXPECT_STREQ(verdict_name(Verdict::timeout), "timeout");
}

TEST(CheckResult, TotalsAndAllPassed) {
  CheckResult r;
  EXPECT_FALSE(r.all_passed());  // nothing graded is not a pass
  TaskResult a, b;
  a.verdict = Verdict::pass;
  a.points = a.max_points = 10;
  b.verdict = Verdict::fail;
  b.points = 2.5;
  b.max_points = 10;
  r.tasks = {a, b};
  EXPECT_DOUBLE_EQ(r.score(), 12.5);
  EXPECT_DOUBLE_EQ(r.max_score(), 20.0);
  EXPECT_FALSE(r.all_passed());
  r.tasks[1].verdict = Verdict::pass;
  EXPECT_TRUE(r.all_passed());
}

MistakeMatch match_of(const std::string& id, double mean) {
  MistakeMatch m;
  m.id = id, m.title = id, m.hint = "hint " + id, m.hint_translations["de"] = "Hinweis " + id;
  m.mean_error = mean;
  std::size_t at = 0;
  while (at <= id.size()) {
    const std::size_t plus = std::min(id.find('+', at), id.size());
    m.parts.push_back(id.substr(at, plus - at));
    at = plus + 1;
  }
  return m;
}

SceneResult failing_scene(const std::string& id, std::optional<MistakeMatch> m) {
  SceneResult s;
  s.scene_id = id;
  s.mistake = std::move(m);
  return s;
}

// Two mistakes that draw the same on one scene: the one the other scenes
// show is named there, and the student is told of the other.
TEST(SettleEqualMatches, TheOtherScenesDecideATie) {
  MistakeMatch tie = match_of("view-reversed", 0.001);
  tie.drawn_the_same.push_back(match_of("specular-missing", 0.001));
  MistakeMatch pair_tie = match_of("view-reversed+never-normalised", 0.002);
  pair_tie.drawn_the_same.push_back(match_of("specular-missing+never-normalised", 0.002));
  std::vector<SceneResult> scenes{failing_scene("a", tie), failing_scene("b", pair_tie),
                                  failing_scene("c", match_of("specular-missing", 0.0)),
                                  failing_scene("d", std::nullopt)};
  settle_equal_matches(scenes);
  ASSERT_TRUE(scenes[0].mistake);
  EXPECT_EQ(scenes[0].mistake->id, "specular-missing");
  ASSERT_EQ(scenes[0].mistake->drawn_the_same.size(), 1u);
  EXPECT_EQ(scenes[0].mistake->drawn_the_same[0].id, "view-reversed");
  EXPECT_NE(scenes[0].mistake->hint.find("looks the same: view-reversed."), std::string::npos)
      << scenes[0].mistake->hint;
  EXPECT_NE(scenes[0].mistake->hint_translations["de"].find("gleich aus: view-reversed."),
            std::string::npos);
  // The pair whose single part scene c shows.
  EXPECT_EQ(scenes[1].mistake->id, "specular-missing+never-normalised");
  // A match without a tie and a scene without a match stay as they were.
  EXPECT_EQ(scenes[2].mistake->hint, "hint specular-missing");
  EXPECT_FALSE(scenes[3].mistake);
}

TEST(SettleEqualMatches, TheGermanHintNamesTheOthersByTheirGermanTitles) {
  MistakeMatch tie = match_of("blinn", 0.001);
  MistakeMatch other = match_of("view-reversed", 0.001);
  other.title = "view vector reversed";
  other.title_translations["de"] = "Blickvektor umgekehrt";
  tie.drawn_the_same.push_back(other);
  std::vector<SceneResult> scenes{failing_scene("only", tie)};
  settle_equal_matches(scenes);
  EXPECT_NE(scenes[0].mistake->hint.find("looks the same: view vector reversed."),
            std::string::npos)
      << scenes[0].mistake->hint;
  const std::string& german = scenes[0].mistake->hint_translations["de"];
  EXPECT_NE(german.find("gleich aus: Blickvektor umgekehrt."), std::string::npos) << german;
}

TEST(SettleEqualMatches, WithNothingToDecideTheFirstStays) {
  MistakeMatch tie = match_of("blinn", 0.001);
  tie.drawn_the_same.push_back(match_of("view-reversed", 0.001));
  std::vector<SceneResult> scenes{failing_scene("only", tie)};
  settle_equal_matches(scenes);
  EXPECT_EQ(scenes[0].mistake->id, "blinn");
  EXPECT_EQ(scenes[0].mistake->drawn_the_same.size(), 1u);
}

TEST(ReadShader, MissingFileNamesIt) {
  auto r = read_shader("/nonexistent/phong.frag", ShaderStage::fragment);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics().items()[0].file, "/nonexistent/phong.frag");
  EXPECT_NE(r.diagnostics().items()[0].message.find("not found"), std::string::npos);
}

TEST(ReadShader, DirectoryIsNotAShader) {
  auto r = read_shader("/tmp", ShaderStage::fragment);
  ASSERT_FALSE(r.ok());
}

// A folder of its own under the system's temporary folder, removed after.
struct Scratch {
  fs::path path =
      fs::temp_directory_path() / ("sg-read-shader-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Scratch() { fs::create_directories(path / "submission"); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string message_of(const Result<ShaderSource>& r) {
  return r.ok() ? "" : r.diagnostics().items().at(0).message;
}

TEST(ReadShader, ALinkOutOfTheSubmissionIsRefusedAndOneInsideIsRead) {
  Scratch s;
  const fs::path sub = s.path / "submission";
  std::ofstream(s.path / "solution.frag") << "the reference";
  std::ofstream(sub / "mine.frag") << "my own";
  fs::create_symlink(s.path / "solution.frag", sub / "phong.frag");
  fs::create_symlink("mine.frag", sub / "gamma.frag");
  fs::create_symlink("/etc/passwd", sub / "etc.frag");

  auto outside = read_shader(sub / "phong.frag", ShaderStage::fragment, sub);
  EXPECT_FALSE(outside.ok());
  EXPECT_NE(message_of(outside).find("outside the submission's folder"), std::string::npos);
  EXPECT_FALSE(read_shader(sub / "etc.frag", ShaderStage::fragment, sub).ok());
  auto inside = read_shader(sub / "gamma.frag", ShaderStage::fragment, sub);
  ASSERT_TRUE(inside.ok());
  EXPECT_EQ(inside->text, "my own");
  // Without a root (a trusted folder) links are followed.
  EXPECT_TRUE(read_shader(sub / "phong.frag", ShaderStage::fragment).ok());
}

TEST(ReadShader, ANamedPipeIsNotReadAndAHugeFileIsRefusedUnread) {
  Scratch s;
  const fs::path pipe = s.path / "submission/phong.frag";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0);
  auto r = read_shader(pipe, ShaderStage::fragment, s.path / "submission");
  EXPECT_NE(message_of(r).find("not a regular file"), std::string::npos) << message_of(r);

  const fs::path huge = s.path / "submission/huge.frag";
  { std::ofstream(huge) << "x"; }
  fs::resize_file(huge, std::uintmax_t{10} << 30);  // 10 GiB, sparse: reading it would hurt
  auto big = read_shader(huge, ShaderStage::fragment, s.path / "submission");
  EXPECT_NE(message_of(big).find("the file is 10240 MiB"), std::string::npos) << message_of(big);

  fs::create_symlink("nowhere.frag", s.path / "submission/dangling.frag");
  auto dangling = read_shader(s.path / "submission/dangling.frag", ShaderStage::fragment,
                              s.path / "submission");
  EXPECT_NE(message_of(dangling).find("does not exist"), std::string::npos) << message_of(dangling);
}

}  // namespace
}  // namespace sg
