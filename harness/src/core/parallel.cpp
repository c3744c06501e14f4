#include "shadergrade/parallel.hpp"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

namespace sg {
namespace {

// One call's tasks, taken in turn by whoever works on the batch: the caller
// and the helpers it was handed to. The batch lives as long as a queue entry
// names it; one that comes late finds nothing left to take.
struct Batch {
  explicit Batch(const std::vector<std::function<void()>>& t)
      : tasks(t), count(t.size()), failures(t.size()) {}

  void work() {
    for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) run(i);
  }

  void run(std::size_t i) {
    try {
      tasks[i]();
    } catch (...) {
      failures[i] = std::current_exception();
    }
    // `tasks` may be gone once the last one is counted: the caller returns.
    if (finished.fetch_add(1, std::memory_order_acq_rel) + 1 == count) {
      std::lock_guard lock(mutex);
      all_done.notify_all();
    }
  }

  bool done() const { return finished.load(std::memory_order_acquire) == count; }

  const std::vector<std::function<void()>>& tasks;  // the caller's, valid until done()
  const std::size_t count;
  std::vector<std::exception_ptr> failures;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> finished{0};
  std::mutex mutex;
  std::condition_variable all_done;
};

class Helpers {
 public:
  // Lets up to `wanted` helpers work on `batch` beside the caller.
  void hand_over(const std::shared_ptr<Batch>& batch, int wanted) {
    std::lock_guard lock(mutex_);
    while (started_ < wanted && !cannot_start_) {
      try {
        std::thread([this] { serve(); }).detach();
        ++started_;
      } catch (const std::system_error&) {
        cannot_start_ = true;  // a sandbox's limit: the caller does what is left
      }
    }
    const int helping = std::min(wanted, started_);
    for (int i = 0; i < helping; ++i) queue_.push_back(batch);
    if (helping == 1) work_.notify_one();
    if (helping > 1) work_.notify_all();
  }

  std::mutex& mutex() { return mutex_; }

  Helpers* parents = nullptr;  // after a fork, the parent's, left as they were

 private:
  [[noreturn]] void serve() {
    for (;;) {
      std::shared_ptr<Batch> batch;
      {
        std::unique_lock lock(mutex_);
        work_.wait(lock, [&] { return !queue_.empty(); });
        batch = std::move(queue_.front());
        queue_.pop_front();
      }
      batch->work();
    }
  }

  std::mutex mutex_;
  std::condition_variable work_;
  std::deque<std::shared_ptr<Batch>> queue_;
  int started_ = 0;
  bool cannot_start_ = false;
};

Helpers* helpers_instance = nullptr;
std::once_flag helpers_made;

// Never destroyed: a helper may still be waiting on it when the program ends.
Helpers& helpers() {
  std::call_once(helpers_made, [] {
    helpers_instance = new Helpers;
    // A fork copies the caller alone: the child gets a fresh set (the
    // parent's, whose threads it lacks, is left as it was). The lock held
    // across the fork keeps the queue from being copied mid-change.
    pthread_atfork([] { helpers_instance->mutex().lock(); },
                   [] { helpers_instance->mutex().unlock(); },
                   [] {
                     Helpers* parents = helpers_instance;
                     helpers_instance = new Helpers;
                     helpers_instance->parents = parents;  // reachable, for leak checkers
                   });
  });
  return *helpers_instance;
}

}  // namespace

void run_in_parallel(const std::vector<std::function<void()>>& tasks, int threads) {
  if (tasks.empty()) return;
  auto batch = std::make_shared<Batch>(tasks);
  const int wanted = std::clamp(threads, 1, static_cast<int>(tasks.size())) - 1;
  if (wanted > 0) helpers().hand_over(batch, wanted);
  batch->work();
  std::unique_lock lock(batch->mutex);
  batch->all_done.wait(lock, [&] { return batch->done(); });
  for (const auto& failure : batch->failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace sg
