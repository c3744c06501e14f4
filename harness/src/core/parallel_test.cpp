#include "shadergrade/parallel.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <thread>

namespace sg {
namespace {

using namespace std::chrono_literals;

// Two tasks that each wait for the other to have started: they end only if
// they run at the same time (or, after the timeout, report that they did not).
bool ran_side_by_side(int threads) {
  std::atomic<int> started{0};
  std::atomic<int> met{0};
  auto meet = [&] {
    started.fetch_add(1);
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (started.load() < 2 && std::chrono::steady_clock::now() < until) {
      std::this_thread::yield();
    }
    if (started.load() == 2) met.fetch_add(1);
  };
  run_in_parallel({meet, meet}, threads);
  return met.load() == 2;
}

TEST(Parallel, EveryTaskRunsOnce) {
  std::vector<std::atomic<int>> runs(40);
  std::vector<std::function<void()>> tasks;
  for (std::size_t i = 0; i < runs.size(); ++i) tasks.emplace_back([&runs, i] { ++runs[i]; });
  for (int threads : {1, 2, 3, 8}) {
    run_in_parallel(tasks, threads);
  }
  for (const auto& n : runs) EXPECT_EQ(n.load(), 4);
  run_in_parallel({}, 2);  // nothing to do is fine
}

TEST(Parallel, TwoThreadsRunTwoTasksAtOnce) {
  EXPECT_TRUE(ran_side_by_side(2));
  EXPECT_TRUE(ran_side_by_side(2));  // and again, on the helper made the first time
}

TEST(Parallel, NoMoreThreadsWorkAtOnceThanAskedFor) {
  std::vector<std::function<void()>> wide(8, [] { std::this_thread::sleep_for(1ms); });
  run_in_parallel(wide, 4);  // three helpers now exist
  std::atomic<int> now{0}, most{0};
  std::vector<std::function<void()>> tasks(20, [&] {
    const int n = ++now;
    for (int m = most.load(); n > m && !most.compare_exchange_weak(m, n);) {
    }
    std::this_thread::sleep_for(2ms);
    --now;
  });
  run_in_parallel(tasks, 2);
  EXPECT_LE(most.load(), 2);
  EXPECT_GE(most.load(), 1);
}

TEST(Parallel, OneThreadRunsEverythingOnTheCaller) {
  const auto caller = std::this_thread::get_id();
  std::set<std::thread::id> where;
  std::vector<std::function<void()>> tasks(5, [&] { where.insert(std::this_thread::get_id()); });
  run_in_parallel(tasks, 1);
  EXPECT_EQ(where, std::set<std::thread::id>{caller});
}

TEST(Parallel, TheFirstFailureReachesTheCallerAfterEveryTaskHasRun) {
  std::atomic<int> ran{0};
  std::vector<std::function<void()>> tasks = {
      [&] {
        ++ran;
        throw std::runtime_error("first");
      },
      [&] { ++ran; },
      [&] {
        ++ran;
        throw std::runtime_error("third");
      },
      [&] { ++ran; },
  };
  try {
    run_in_parallel(tasks, 2);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "first");
  }
  EXPECT_EQ(ran.load(), 4);
}

TEST(Parallel, ACallFromInsideATaskCompletes) {
  std::atomic<int> inner{0};
  auto nested = [&] { run_in_parallel({[&] { ++inner; }, [&] { ++inner; }, [&] { ++inner; }}, 2); };
  run_in_parallel({nested, nested}, 2);
  EXPECT_EQ(inner.load(), 6);
}

TEST(Parallel, AForkedChildHasHelpersOfItsOwn) {
  ASSERT_TRUE(ran_side_by_side(2));  // the parent's helper exists
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(ran_side_by_side(2) ? 0 : 1);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the child's two tasks did not run at once";
}

}  // namespace
}  // namespace sg
