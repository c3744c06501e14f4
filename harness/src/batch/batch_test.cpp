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

TEST(RunChild, ReportsExitCodeAndOutput) {
  const ChildOutcome o = run_child({"/bin/sh", "-c", "echo hello; echo oops >&2; exit 3"}, {});
  ASSERT_TRUE(o.started);
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_EQ(o.signal, 0);
  EXPECT_FALSE(o.killed_for_time);
  EXPECT_NE(o.output.find("hello"), std::string::npos);
  EXPECT_NE(o.output.find("oops"), std::string::npos);
}

TEST(RunChild, KillsAChildThatRunsTooLongWithItsProcessGroup) {
  ChildLimits limits;
  limits.wall_seconds = 0.5;
  // The grandchild would outlive a kill of the child alone.
  const ChildOutcome o = run_child({"/bin/sh", "-c", "sleep 30 & sleep 30"}, limits);
  EXPECT_TRUE(o.killed_for_time);
  EXPECT_EQ(o.signal, SIGKILL);
  EXPECT_LT(o.seconds, 5.0);
}

TEST(RunChild, ReportsASignal) {
  const ChildOutcome o = run_child({"/bin/sh", "-c", "kill -SEGV $$"}, {});
  EXPECT_EQ(o.signal, SIGSEGV);
}

TEST(RunChild, AppliesTheMemoryLimit) {
  ChildLimits limits;
  limits.memory_bytes = 64u << 20;
  // The shell holds 100 MB in a variable: over the limit, it cannot finish.
  const ChildOutcome o = run_child(
      {"/bin/sh", "-c", "x=$(head -c 100000000 /dev/zero | tr '\\0' a); echo length ${#x}"},
      limits);
  EXPECT_EQ(o.output.find("length 100000000"), std::string::npos) << o.output;
  EXPECT_TRUE(o.exit_code != 0 || o.signal != 0) << o.output;
}

TEST(RunChild, AMissingProgramIsExitCode127) {
  const ChildOutcome o = run_child({"/nonexistent/program"}, {});
  EXPECT_EQ(o.exit_code, 127);
}

TEST(Isolation, AChildWorksInAFreshFolderThatIsRemovedAfterwards) {
  ChildLimits limits;
  limits.isolate = true;
  const ChildOutcome o =
      run_child({"/bin/sh", "-c", "pwd; echo \"tmp=$TMPDIR\"; echo left > stray.txt"}, limits);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string folder = o.output.substr(0, o.output.find('\n'));
  EXPECT_NE(folder.find("shadergrade-child-"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("tmp=" + folder), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(folder)) << "the child's folder is left behind";

  const ChildOutcome forked = run_forked(
      [] {
        std::printf("%s\n", fs::current_path().c_str());
        return 0;
      },
      limits);
  EXPECT_NE(forked.output.find("shadergrade-child-"), std::string::npos) << forked.output;
}

// A TCP server of the test's own on the loopback: an isolated child must
// not reach it, a plain one must (or the first assertion proves nothing).
TEST(Isolation, AnIsolatedChildHasNoNetworkWhereTheSystemAllowsIt) {
  const IsolationSupport support = isolation_support();
  if (!support.network_namespace) {
    GTEST_SKIP() << support.how;
  }
  const int server = socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(server, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(listen(server, 4), 0);
  socklen_t length = sizeof address;
  getsockname(server, reinterpret_cast<sockaddr*>(&address), &length);
  auto try_connect = [address] {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    const int rc = connect(s, reinterpret_cast<const sockaddr*>(&address), sizeof address);
    std::printf("%s\n", rc == 0 ? "connected" : std::strerror(errno));
    return rc == 0 ? 0 : 1;
  };
  ChildLimits plain;
  EXPECT_EQ(run_forked(try_connect, plain).exit_code, 0);
  ChildLimits isolated;
  isolated.isolate = true;
  const ChildOutcome o = run_forked(try_connect, isolated);
  EXPECT_EQ(o.exit_code, 1) << o.output;
  close(server);
}

TEST(Isolation, ResourceLimitsEndARunaway) {
  ChildLimits limits;
  limits.file_bytes = 1 << 20;
  limits.isolate = true;  // the file lands in the child's own folder, not the checkout
  const ChildOutcome big = run_child(
      {"/bin/sh", "-c", "trap '' XFSZ; head -c 3000000 /dev/zero > big; echo rc=$?"}, limits);
  EXPECT_EQ(big.output.find("rc=0"), std::string::npos) << big.output;

  limits = {};
  limits.cpu_seconds = 1;
  const ChildOutcome spin = run_child({"/bin/sh", "-c", "while :; do :; done"}, limits);
  EXPECT_EQ(spin.signal, SIGXCPU) << spin.output;
  EXPECT_FALSE(spin.killed_for_time);

  limits = {};
  limits.open_files = 16;
  const ChildOutcome files = run_forked(
      [] {
        int opened = 0;
        while (opened < 64 && open("/dev/null", O_RDONLY) >= 0) ++opened;
        std::printf("opened %d\n", opened);
        return opened < 16 ? 0 : 1;
      },
      limits);
  EXPECT_EQ(files.exit_code, 0) << files.output;
}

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

TEST(Isolation, GradingLimitsSetEveryLimit) {
  const ChildLimits l = grading_limits(30, 1u << 30);
  EXPECT_EQ(l.wall_seconds, 30);
  EXPECT_EQ(l.memory_bytes, 1u << 30);
  EXPECT_GE(l.cpu_seconds, 60);
  EXPECT_GT(l.file_bytes, 0u);
  EXPECT_GT(l.open_files, 0u);
  EXPECT_GT(l.processes, 512u);
  EXPECT_TRUE(l.isolate);
}

StudentGrade sample(const std::string& id, double phong) {
  StudentGrade g;
  g.id = id;
  g.content_hash = "h-" + id;
  g.tasks = {{"gouraud", Verdict::pass, 10, 10, {}, {}, ""},
             {"phong",
              phong == 10 ? Verdict::pass : Verdict::fail,
              phong,
              10,
              {"knot", "sphere-scaled"},
              {"not-renormalised"},
              ""}};
  return g;
}

TEST(RunForked, RunsTheBodyInAChildWithItsOutputAndLimits) {
  const ChildOutcome ok = run_forked(
      [] {
        std::printf("from the child\n");
        return 4;
      },
      {});
  EXPECT_TRUE(ok.started);
  EXPECT_EQ(ok.exit_code, 4);
  EXPECT_EQ(ok.output, "from the child\n");
  ChildLimits limits;
  limits.wall_seconds = 0.3;
  const ChildOutcome slow = run_forked(
      [] {
        for (;;) pause();
        return 0;
      },
      limits);
  EXPECT_TRUE(slow.killed_for_time);
}

// A check server that cannot start says why and is given up on, so that
// the batch grades in fresh processes instead.
TEST(CheckServer, ThatNeverGetsReadyIsNotStartedAndSaysWhy) {
  CheckServer server({"/bin/sh", "-c", "echo not-json"});
  CheckRequest request;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const ChildOutcome o = server.check(request);
    EXPECT_FALSE(o.started);
  }
  EXPECT_NE(server.why_not().find("ended before it was ready"), std::string::npos)
      << server.why_not();
}

TEST(CheckServer, ProtocolRoundTripsRequestsAndOutcomes) {
  CheckRequest request;
  request.student = "s";
  request.out = "o";
  request.tasks = {"phong"};
  request.limits.wall_seconds = 7;
  request.limits.memory_bytes = 1 << 30;
  const CheckRequest back = check_request_from_json(to_json(request));
  EXPECT_EQ(back.student, "s");
  EXPECT_EQ(back.tasks, std::vector<std::string>{"phong"});
  EXPECT_EQ(back.limits.wall_seconds, 7);
  EXPECT_EQ(back.limits.memory_bytes, std::size_t{1} << 30);
  ChildOutcome outcome;
  outcome.started = true;
  outcome.signal = 11;
  outcome.output = "line\n";
  const ChildOutcome again = child_outcome_from_json(to_json(outcome));
  EXPECT_TRUE(again.started);
  EXPECT_EQ(again.signal, 11);
  EXPECT_EQ(again.output, "line\n");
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
  const std::string csv = task_details_csv({g});
  EXPECT_NE(csv.find("adam,phong,fail,2.50,10.00,knot sphere-scaled,not-renormalised,"
                     "\"line one\nsaid \"\"no\"\", twice\""),
            std::string::npos)
      << csv;
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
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
  adam_after.tasks[1] = {"phong", Verdict::pass, 10, 10, {}, {}, ""};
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
