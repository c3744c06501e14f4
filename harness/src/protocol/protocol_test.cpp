#include "shadergrade/protocol.hpp"

#include <gtest/gtest.h>

namespace sg {
namespace {

TEST(Protocol, EveryVerdictHasANameThatReadsBack) {
  for (Verdict v : {Verdict::pass, Verdict::fail, Verdict::error, Verdict::timeout,
                    Verdict::crash, Verdict::skipped}) {
    EXPECT_EQ(verdict_from_name(verdict_name(v)), v) << verdict_name(v);
  }
  EXPECT_FALSE(verdict_from_name("PASS"));
  EXPECT_FALSE(verdict_from_name(""));
}

TEST(Protocol, TheTimeoutLineNamesItsTask) {
  const std::string output = "grading...\nerror: gave up\n" + protocol::timeout_task_line("phong");
  EXPECT_EQ(protocol::timed_out_task(output), "phong");
  EXPECT_EQ(protocol::timed_out_task(protocol::timeout_task_line("a") + "more\n" +
                                     protocol::timeout_task_line("gamma")),
            "gamma");
  EXPECT_FALSE(protocol::timed_out_task("no marker here\n"));
  // Only at the start of a line: a shader's message may quote the words.
  EXPECT_FALSE(protocol::timed_out_task("phong.frag:3: 'timeout-task: x' in a comment\n"));
  EXPECT_FALSE(protocol::timed_out_task("timeout-task: \n"));
}

TEST(Protocol, OutOfMemoryIsRecognisedInTheOutput) {
  EXPECT_TRUE(protocol::reports_out_of_memory("terminate called after throwing std::bad_alloc"));
  EXPECT_TRUE(protocol::reports_out_of_memory("mmap: Cannot allocate memory"));
  EXPECT_FALSE(protocol::reports_out_of_memory("phong: fail"));
}

TEST(Protocol, AGradesFileRoundTrips) {
  protocol::GradesFile grades;
  grades.sheet = "sheet1";
  grades.sheet_version = "2";
  grades.renderer = "llvmpipe; OpenGL 4.5";
  grades.backend = {{"name", "osmesa"}};
  grades.score = 15;
  grades.max_score = 20;
  grades.messages = {"student/x: warning: w"};
  protocol::GradedTask phong;
  phong.id = "phong";
  phong.verdict = Verdict::fail;
  phong.points = 5;
  phong.max_points = 10;
  phong.messages = {"m1", "m2"};
  phong.scenes = {{"knot", false, true, false, 0.25, 0.125, "blinn"},
                  {"hidden-1", true, true, true, 0.0, 0.01, ""},
                  {"broken", false, false, false, 0, 0, ""}};
  protocol::GradedTask gamma;
  gamma.id = "gamma";
  gamma.verdict = Verdict::timeout;
  grades.tasks = {phong, gamma};

  const nlohmann::json written = protocol::to_json(grades);
  const auto read = protocol::grades_from_json(nlohmann::json::parse(written.dump()));
  ASSERT_TRUE(read);
  EXPECT_EQ(protocol::to_json(*read), written);
  EXPECT_EQ(read->tasks[0].verdict, Verdict::fail);
  EXPECT_EQ(read->tasks[0].scenes[0].mistake, "blinn");
  EXPECT_DOUBLE_EQ(read->tasks[0].scenes[0].mean_error, 0.125);
  EXPECT_EQ(read->tasks[1].verdict, Verdict::timeout);
  // An unrendered scene carries no statistics.
  EXPECT_FALSE(written["tasks"][0]["scenes"][2].contains("mean_error"));
}

TEST(Protocol, WhatIsNotAGradesFileIsRefusedAndAStrangeVerdictIsAnError) {
  EXPECT_FALSE(protocol::grades_from_json(nlohmann::json::array()));
  EXPECT_FALSE(protocol::grades_from_json({{"sheet", "s"}}));
  auto odd = protocol::grades_from_json(
      nlohmann::json::parse(R"({"tasks": [{"id": "a", "verdict": "maybe", "points": "3"}]})"));
  ASSERT_TRUE(odd);
  EXPECT_EQ(odd->tasks[0].verdict, Verdict::error);
  EXPECT_EQ(odd->tasks[0].points, 0.0);
}

}  // namespace
}  // namespace sg
