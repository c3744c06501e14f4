#include "shadergrade/batch.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace sg {
namespace {

namespace fs = std::filesystem;

// A grading child that dies is a crash with its signal; one that runs out
// of CPU time a timeout; one that exits is left to its grades file.
TEST(AbnormalEnd, ADyingChildIsACrashNamingItsSignal) {
  // A shell that kills itself: a forked body would have its SIGSEGV caught
  // by AddressSanitizer's handler in a sanitizer build, and end by exit(1).
  const ChildOutcome segv =
      run_child({"/bin/sh", "-c", "echo compiling...; kill -SEGV $$"}, ChildLimits{});
  ASSERT_EQ(segv.signal, SIGSEGV);
  auto crash = abnormal_end(segv, "phong", 10, 5, 1u << 30);
  ASSERT_TRUE(crash.has_value());
  EXPECT_EQ(crash->verdict, Verdict::crash);
  EXPECT_EQ(crash->max_points, 10);
  EXPECT_NE(crash->message.find("ended by signal 11 (Segmentation fault)"), std::string::npos)
      << crash->message;
  EXPECT_NE(crash->message.find("compiling..."), std::string::npos) << crash->message;

  ChildLimits cpu;
  cpu.cpu_seconds = 1;
  auto spin = abnormal_end(run_child({"/bin/sh", "-c", "while :; do :; done"}, cpu), "gamma", 10, 5,
                           1u << 30);
  ASSERT_TRUE(spin.has_value());
  EXPECT_EQ(spin->verdict, Verdict::timeout);

  EXPECT_FALSE(abnormal_end(run_child({"/bin/true"}, {}), "gamma", 10, 5, 0).has_value());
  EXPECT_FALSE(abnormal_end(run_child({"/bin/false"}, {}), "gamma", 10, 5, 0).has_value());
}

StudentGrade sample(const std::string& id, double phong) {
  StudentGrade g;
  g.id = id;
  g.content_hash = "h-" + id;
  g.tasks = {{"gouraud", Verdict::pass, 10, 10, {}, {}, "", {}},
             {"phong",
              phong == 10 ? Verdict::pass : Verdict::fail,
              phong,
              10,
              {"knot", "sphere-scaled"},
              {"not-renormalised"},
              "",
              {}}};
  return g;
}

TEST(Gradebook, HasTheIdColumnATaskColumnEachAndTheTotalSortedById) {
  const std::string csv =
      gradebook_csv({sample("zoe", 10), sample("adam", 2.5)}, {"gouraud", "phong"}, "ID number");
  EXPECT_EQ(csv,
            "ID number,gouraud,phong,total\n"
            "adam,10.00,2.50,12.50\n"
            "zoe,10.00,10.00,20.00\n");
}

TEST(Gradebook, TaskDetailsListFailingScenesAndMistakesAndQuoteWhatNeedsIt) {
  StudentGrade g = sample("adam", 2.5);
  g.tasks[1].message = "line one\nsaid \"no\", twice";
  g.tasks[1].submission = {"Phong.frag for phong.frag", "BOM in phong.vert"};
  const std::string csv = task_details_csv({g});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,task,verdict,points,max_points,failing_scenes,mistakes,submission,message");
  EXPECT_NE(csv.find("adam,phong,fail,2.50,10.00,knot sphere-scaled,not-renormalised,"
                     "\"Phong.frag for phong.frag; BOM in phong.vert\","
                     "\"line one\nsaid \"\"no\"\", twice\""),
            std::string::npos)
      << csv;
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
}

TEST(Journal, KeepsHowATasksFilesWereFound) {
  StudentGrade g = sample("adam", 10);
  g.tasks[1].submission = {"phong.fs for phong.frag"};
  const StudentGrade back = student_grade_from_json(to_json(g));
  ASSERT_EQ(back.tasks.size(), 2u);
  EXPECT_EQ(back.tasks[1].submission, g.tasks[1].submission);
  EXPECT_TRUE(back.tasks[0].submission.empty());
}

TEST(Journal, KeepsResultsAcrossRunsAndIgnoresATornLineAndOtherSheets) {
  const fs::path file = fs::temp_directory_path() / ("sg-journal-" + std::to_string(getpid()));
  fs::remove(file);
  {
    Journal j(file, "sheet1@2");
    j.load();
    ASSERT_TRUE(j.append(sample("adam", 2.5)).empty());
  }
  {
    std::ofstream(file, std::ios::app) << "{\"sheet\":\"sheet1@2\",\"grade\":{\"id\":\"zo";  // torn
  }
  Journal again(file, "sheet1@2");
  again.load();
  const StudentGrade* adam = again.find("adam", "h-adam");
  ASSERT_NE(adam, nullptr);
  EXPECT_DOUBLE_EQ(adam->total(), 12.5);
  EXPECT_EQ(adam->tasks[1].mistakes, std::vector<std::string>{"not-renormalised"});
  EXPECT_EQ(again.find("adam", "another-hash"), nullptr);  // the submission changed
  Journal other(file, "sheet1@3");
  other.load();
  EXPECT_EQ(other.find("adam", "h-adam"), nullptr);  // the sheet changed
  fs::remove(file);
}

TEST(Journal, RoundTripsAGrade) {
  StudentGrade g = sample("adam", 2.5);
  g.problem = "x";
  g.seconds = 1.5;
  const StudentGrade back = student_grade_from_json(to_json(g));
  EXPECT_EQ(to_json(back), to_json(g));
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(GradeDiff, ListsWhoChangedAndWhy) {
  StudentGrade adam = sample("adam", 2.5), zoe = sample("zoe", 10);
  StudentGrade adam_after = adam;
  adam_after.tasks[1] = {"phong", Verdict::pass, 10, 10, {}, {}, "", {}};
  StudentGrade new_one = sample("mia", 10);
  const std::string diff = grade_diff({adam, zoe}, {adam_after, zoe, new_one});
  EXPECT_NE(diff.find("2 students changed"), std::string::npos) << diff;
  EXPECT_NE(diff.find("adam: 12.50 -> 20.00\n  phong: fail 2.50 -> pass 10.00; now passing knot, "
                      "sphere-scaled"),
            std::string::npos)
      << diff;
  EXPECT_NE(diff.find("mia: new, 20.00"), std::string::npos) << diff;
  EXPECT_EQ(diff.find("zoe"), std::string::npos) << diff;
}

TEST(Summary, ShowsScoresPassRatesMistakesAndTheSlowest) {
  StudentGrade slow = sample("adam", 2.5);
  slow.seconds = 9.5;
  StudentGrade zoe = sample("zoe", 10);
  zoe.tasks[1].failing_scenes.clear();  // she passes
  zoe.tasks[1].mistakes.clear();
  const std::string html = summary_html({slow, zoe}, {"gouraud", "phong"},
                                        {{"gouraud", 10}, {"phong", 10}}, "Sheet <1>");
  EXPECT_NE(html.find("<title>Sheet &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("2 submissions graded"), std::string::npos);
  EXPECT_NE(html.find("phong/not-renormalised"), std::string::npos);
  EXPECT_NE(html.find("knot (1)"), std::string::npos);
  EXPECT_NE(html.find("<td>adam</td><td class=num>9.5</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("50%"), std::string::npos);  // phong's pass rate
}

}  // namespace
}  // namespace sg
