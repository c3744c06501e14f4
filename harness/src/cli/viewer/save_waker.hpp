// The saves of some files of a folder, as they happen, for a window's loop:
// what `view TASK` and `view --normal-map` reload on.
#pragma once

#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "grading/save_watch.hpp"

namespace sg::cli {

// A thread waits on the folder's inotify descriptor and wakes the window's
// loop with an empty event, so the loop can block in glfwWaitEvents until
// there is input or a save. GLFW waits on the X connection only, and polling
// the descriptor from the loop instead (a short timeout of the wait) would
// still add up to that timeout to each reload and wake an idle window many
// times a second. Only a file's whole new content is reported
// (WatchFor::whole_files), so a reload never reads a save half-done and need
// not wait for the rest of it. GLFW must be initialised for as long as the
// waker lives: destroy it before glfwTerminate.
class SaveWaker {
 public:
  SaveWaker(const std::filesystem::path& folder, std::set<std::string> names);
  ~SaveWaker();
  SaveWaker(const SaveWaker&) = delete;
  SaveWaker& operator=(const SaveWaker&) = delete;

  // Whether saves wake the loop; if not (no inotify, or the folder went),
  // the loop must look at the files itself.
  bool watching() const { return thread_.joinable() && !ended_; }
  std::string why_not() const;
  // Whether a file was saved since the last call.
  bool take() { return saved_.exchange(false); }
  // The files whose saves count from now on.
  void watch_for(std::set<std::string> names);

 private:
  void wait();

  SaveWatch watch_;
  std::mutex mutex_;  // guards names_, which the window's loop changes
  std::set<std::string> names_;
  int stop_ = -1;  // an eventfd: written when the window closes
  std::atomic<bool> saved_{false};
  std::atomic<bool> ended_{false};
  std::thread thread_;
};

}  // namespace sg::cli
