#include "shadergrade/parallel.hpp"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace sg {
namespace {

using Clock = std::chrono::steady_clock;

// How long a helper waits busily for the next task, and the caller for its
// helpers, before sleeping: longer than the gaps between a compare's steps
// (about a millisecond), short enough that an idle helper gives its core
// back soon.
constexpr auto kBusyWait = std::chrono::milliseconds(4);

void pause_briefly() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Busy-waits until `done()` or the wait has lasted kBusyWait; whether done.
template <class Done>
bool wait_busily(Done done) {
  const Clock::time_point until = Clock::now() + kBusyWait;
  for (int spins = 0;; ++spins) {
    if (done()) return true;
    if (spins % 64 == 63 && Clock::now() >= until) return false;
    pause_briefly();
  }
}

// One call's tasks. A task is claimed by whoever sets its flag first, a
// helper or the caller; the batch lives as long as a queue entry names it.
struct Batch {
  explicit Batch(const std::vector<std::function<void()>>& t)
      : tasks(t), count(t.size()), claimed(t.size()), failures(t.size()) {}

  bool claim(std::size_t i) { return !claimed[i].exchange(true, std::memory_order_acq_rel); }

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
  std::vector<std::atomic<bool>> claimed;
  std::vector<std::exception_ptr> failures;
  std::atomic<std::size_t> finished{0};
  std::mutex mutex;
  std::condition_variable all_done;
};

struct Entry {
  std::shared_ptr<Batch> batch;
  std::size_t task;
};

class Helpers {
 public:
  // Queues tasks [1, n) of `batch` for up to `wanted` helpers.
  void hand_over(const std::shared_ptr<Batch>& batch, int wanted) {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 1; i < batch->count; ++i) queue_.push_back({batch, i});
    queued_.store(queue_.size(), std::memory_order_release);
    while (started_ < wanted && !cannot_start_) {
      try {
        std::thread([this] { serve(); }).detach();
        ++started_;
      } catch (const std::system_error&) {
        cannot_start_ = true;  // a sandbox's limit: the caller runs what is left
      }
    }
    work_.notify_all();
  }

  std::mutex& mutex() { return mutex_; }

 private:
  bool take(Entry& entry) {
    if (queue_.empty()) return false;
    entry = std::move(queue_.front());
    queue_.pop_front();
    queued_.store(queue_.size(), std::memory_order_release);
    return true;
  }

  [[noreturn]] void serve() {
    for (;;) {
      wait_busily([this] { return queued_.load(std::memory_order_acquire) > 0; });
      Entry entry;
      {
        std::unique_lock lock(mutex_);
        work_.wait(lock, [&] { return take(entry); });
      }
      if (entry.batch->claim(entry.task)) entry.batch->run(entry.task);
    }
  }

  std::mutex mutex_;
  std::condition_variable work_;
  std::deque<Entry> queue_;
  std::atomic<std::size_t> queued_{0};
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
                   [] { helpers_instance = new Helpers; });
  });
  return *helpers_instance;
}

}  // namespace

void run_in_parallel(const std::vector<std::function<void()>>& tasks, int threads) {
  if (tasks.empty()) return;
  auto batch = std::make_shared<Batch>(tasks);
  const int wanted = std::clamp(threads, 1, static_cast<int>(tasks.size())) - 1;
  if (wanted > 0) helpers().hand_over(batch, wanted);
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (batch->claim(i)) batch->run(i);
  }
  if (!wait_busily([&] { return batch->done(); })) {
    std::unique_lock lock(batch->mutex);
    batch->all_done.wait(lock, [&] { return batch->done(); });
  }
  for (const auto& failure : batch->failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace sg
