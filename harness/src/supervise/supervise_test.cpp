#include "shadergrade/supervise.hpp"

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

}  // namespace
}  // namespace sg
