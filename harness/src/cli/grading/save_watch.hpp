// The saves of the files in a folder (and any folders added to the watch),
// seen with inotify as they happen:
// what `check --watch` and `view` wait on. An editor saves in place (a
// write, then the file is closed) or writes a new file aside and renames it
// over the old one (after moving the old one away, or not); either way the
// folder's descriptor becomes readable within a millisecond of the save.
#pragma once

#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

namespace sg::cli {

// Which events of the folder a watch reports.
enum class WatchFor {
  // The files whose new content is whole: closed after a write, or renamed
  // into the folder. The first steps of a save (a new empty file, the old
  // one moved away or deleted) are not reported, so whoever reads a file on
  // its report never reads one half-written.
  whole_files,
  // Also the files created, deleted or moved away: every step of a save,
  // which a reader takes together by waiting a moment for the rest.
  every_step,
};

class SaveWatch {
 public:
  SaveWatch(const std::filesystem::path& folder, WatchFor what);
  ~SaveWatch();
  SaveWatch(const SaveWatch&) = delete;
  SaveWatch& operator=(const SaveWatch&) = delete;

  // Watches `folder` as well, for a submission whose files lie below its
  // top; false when it cannot be watched (the others still are). A folder
  // watched already is not added twice.
  bool also(const std::filesystem::path& folder);

  // Whether the folder is watched; if not, error() says why.
  bool ok() const { return fd_ >= 0; }
  const std::string& error() const { return error_; }
  // Readable (poll's POLLIN) while events wait; never blocks a read().
  int fd() const { return fd_; }

  // Reads every waiting event and adds the names of the files they concern;
  // false when the descriptor failed.
  bool read(std::set<std::string>& names);
  // Whether the kernel ended the watch of the first folder (it was deleted,
  // or its file system unmounted): no event comes from it any more.
  bool ended() const { return ended_; }

 private:
  int fd_ = -1;
  int top_ = -1;  // the first folder's watch
  std::uint32_t mask_ = 0;
  bool ended_ = false;
  std::string error_;
};

}  // namespace sg::cli
