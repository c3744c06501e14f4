// The watchdog (supervise.hpp): a thread that looks at the grader's
// activity five times a second.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "shadergrade/supervise.hpp"

namespace sg {

namespace {

std::string seconds(double s) { return std::to_string(static_cast<long>(s + 0.5)); }

// The bound of a render whose shaders hold a loop the validation found
// endless: such a render either skips the loop (and takes milliseconds) or
// runs into it, which llvmpipe ends only at its iteration cap, seconds per
// scene later, a few of them within the general render bound.
constexpr double kFoundLoopSeconds = 1.0;

}  // namespace

Watchdog::Watchdog(const Grader& grader, double limit_seconds, double task_limit_seconds,
                   GiveUp give_up, double render_limit_seconds)
    : grader_(grader),
      limit_(limit_seconds),
      task_limit_(task_limit_seconds),
      render_limit_(render_limit_seconds > 0 && render_limit_seconds < limit_seconds
                        ? render_limit_seconds
                        : limit_seconds),
      give_up_(std::move(give_up)),
      thread_([this] { watch(); }) {}

Watchdog::~Watchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Watchdog::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return done_; })) {
    const Grader::Activity now = grader_.activity();
    const auto clock = std::chrono::steady_clock::now();
    const double step = std::chrono::duration<double>(clock - now.since).count();
    const double task = std::chrono::duration<double>(clock - now.task_since).count();
    std::string why;  // the same words for the same shader on any machine
    const double render_bound =
        now.endless_loop.empty() ? render_limit_ : std::min(render_limit_, kFoundLoopSeconds);
    const bool past_render_bound = now.student_render && step > render_bound;
    if (past_render_bound || (!now.what.empty() && step > limit_)) {
      const double bound = past_render_bound ? render_bound : limit_;
      if (now.student_render && !now.endless_loop.empty()) {
        std::fprintf(stderr, "error: gave up after %.0f s %s: the loop at %s does not end\n",
                     bound, now.what.c_str(), now.endless_loop.c_str());
        why = "a loop that does not end (" + now.endless_loop + "): the render was stopped " +
              "after " + seconds(bound) + " s";
      } else {
        std::fprintf(stderr,
                     "error: gave up after %.0f s %s: does a loop in the shader never end?\n",
                     bound, now.what.c_str());
        why = past_render_bound && render_bound < limit_
                  ? "stopped after " + seconds(bound) +
                        " s, the time limit of one render of your shaders "
                        "(--render-time-limit): does a loop in the shader never end?"
                  : "stopped after " + seconds(bound) +
                        " s, the time limit of one compile or render (--time-limit): does a "
                        "loop in the shader never end, or is something in it huge (a large "
                        "array, a loop the compiler unrolls)?";
      }
    } else if (task_limit_ > 0 && !now.task.empty() && task > task_limit_) {
      std::fprintf(stderr,
                   "error: gave up on task '%s' after %.0f s, its time limit, %s: does a loop "
                   "in the shader run too long?\n",
                   now.task.c_str(), task_limit_, now.what.c_str());
      why = "stopped after " + seconds(task_limit_) +
            " s, the time limit of the whole task: does a loop in the shader run too long?";
    } else {
      continue;
    }
    if (give_up_ && !now.task.empty()) {
      std::fflush(stderr);
      give_up_(now.task, why);
    }
    std::fprintf(stderr,
                 "The tasks after it were not graded; check them alone with --task ID. "
                 "--time-limit sets the limit.\n");
    // For a batch, which task ran out of time, in a line of its own.
    if (!now.task.empty()) std::fputs(protocol::timeout_task_line(now.task).c_str(), stderr);
    std::fflush(stderr);
    std::_Exit(protocol::kExitTimeout);
  }
}

}  // namespace sg
