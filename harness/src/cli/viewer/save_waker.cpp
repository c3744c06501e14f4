// The saves that wake a viewer's window (save_waker.hpp).
#include "viewer/save_waker.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>

#include "viewer/glfw_library.hpp"

namespace sg::cli {

SaveWaker::SaveWaker(const std::filesystem::path& folder, std::set<std::string> names)
    : watch_(folder, WatchFor::whole_files), names_(std::move(names)) {
  if (!watch_.ok()) return;
  stop_ = eventfd(0, EFD_CLOEXEC);
  if (stop_ >= 0) thread_ = std::thread([this] { wait(); });
}

SaveWaker::~SaveWaker() {
  if (thread_.joinable()) {
    const std::uint64_t one = 1;
    if (write(stop_, &one, sizeof one) == sizeof one) {
      thread_.join();
    } else {
      thread_.detach();  // cannot happen with an eventfd; never block the exit on it
    }
  }
  if (stop_ >= 0) close(stop_);
}

std::string SaveWaker::why_not() const {
  return watch_.ok() ? "the folder is no longer there" : watch_.error();
}

void SaveWaker::watch_for(std::set<std::string> names) {
  const std::lock_guard<std::mutex> lock(mutex_);
  names_ = std::move(names);
}

void SaveWaker::wait() {
  std::array<pollfd, 2> waits = {pollfd{watch_.fd(), POLLIN, 0}, pollfd{stop_, POLLIN, 0}};
  for (;;) {
    if (poll(waits.data(), waits.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (waits[1].revents != 0) return;
    std::set<std::string> names;
    const bool ok = watch_.read(names);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (std::any_of(names.begin(), names.end(),
                    [&](const std::string& name) { return names_.count(name) > 0; })) {
      saved_ = true;
      glfw().PostEmptyEvent();
    }
    if (!ok || watch_.ended()) break;
  }
  ended_ = true;
  glfw().PostEmptyEvent();  // the loop now looks at the files' times itself
}

}  // namespace sg::cli
