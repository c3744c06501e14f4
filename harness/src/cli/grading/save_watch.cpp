#include "grading/save_watch.hpp"

#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace sg::cli {

SaveWatch::SaveWatch(const std::filesystem::path& folder, WatchFor what) {
  mask_ = IN_CLOSE_WRITE | IN_MOVED_TO;
  if (what == WatchFor::every_step) mask_ |= IN_CREATE | IN_DELETE | IN_MOVED_FROM;
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ >= 0 && (top_ = inotify_add_watch(fd_, folder.c_str(), mask_)) >= 0) return;
  error_ = std::strerror(errno);
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

bool SaveWatch::also(const std::filesystem::path& folder) {
  // The kernel gives a folder watched already its existing descriptor.
  return fd_ >= 0 && inotify_add_watch(fd_, folder.c_str(), mask_) >= 0;
}

SaveWatch::~SaveWatch() {
  if (fd_ >= 0) close(fd_);
}

bool SaveWatch::read(std::set<std::string>& names) {
  if (fd_ < 0) return false;
  alignas(inotify_event) std::array<char, 8192> buffer{};
  for (;;) {
    const ssize_t length = ::read(fd_, buffer.data(), buffer.size());
    if (length < 0) return errno == EAGAIN || errno == EINTR;
    if (length == 0) return true;
    for (ssize_t at = 0; at < length;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer.data() + at);
      if ((event->mask & IN_IGNORED) && event->wd == top_) ended_ = true;
      if (event->len > 0) names.insert(event->name);
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
}

}  // namespace sg::cli
