// Unpacking an archive submission. Entries are written by hand rather than
// with archive_write_disk, so that every refusal can name the archive and the
// entry, and so that the byte limits count what is actually decompressed, not
// what a (possibly lying) header announces.
#include <archive.h>
#include <archive_entry.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>
#include <string_view>

#include "shadergrade/submissions.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

struct ArchiveFree {
  void operator()(archive* a) const { archive_read_free(a); }
};
using ArchivePtr = std::unique_ptr<archive, ArchiveFree>;

std::string libarchive_message(archive* a) {
  const char* message = archive_error_string(a);
  return message != nullptr ? message : "unknown libarchive error";
}

std::string in_quotes(std::string_view s) { return '"' + std::string(s) + '"'; }

// The entry's path below the extraction root, or why it is refused. An empty
// path is the root itself ("./" in a tar made with `tar czf x.tgz .`).
struct EntryPath {
  fs::path relative;
  std::string refusal;  // empty when the path is acceptable
  std::string reason;   // the refusal's SkippedEntry::reason
};

EntryPath entry_path(std::string name) {
  // Archives made on Windows may separate with '\' (libarchive converts that
  // in zips itself, not in tars); treated as '/' so that "..\evil" is seen
  // for what it is.
  for (char& c : name) {
    if (c == '\\') c = '/';
  }
  if (!name.empty() && name[0] == '/') return {{}, "it has an absolute path", "absolute"};
  if (name.size() >= 2 && name[1] == ':' && std::isalpha(static_cast<unsigned char>(name[0]))) {
    return {{}, "it has an absolute path (a drive letter)", "absolute"};
  }
  EntryPath out;
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    const std::string_view part = std::string_view(name).substr(start, end - start);
    if (part == "..") return {{}, "its path has a \"..\" component", "dotdot"};
    if (!part.empty() && part != ".") out.relative /= std::string(part);
    start = end + 1;
  }
  return out;
}

// What a special entry is, in words and as a SkippedEntry::reason.
std::pair<const char*, const char*> special_file_kind(mode_t type) {
  switch (type) {
    case AE_IFCHR:
    case AE_IFBLK:
      return {"it is a device file", "device"};
    case AE_IFIFO:
      return {"it is a named pipe", "pipe"};
    case AE_IFSOCK:
      return {"it is a socket", "socket"};
    default:
      return {"it is of an unknown file type", "special"};
  }
}

class Extraction {
 public:
  Extraction(const Submission& s, fs::path root, const UnpackLimits& limits)
      : submission_(s), archive_name_(s.source.string()), root_(std::move(root)), limits_(limits) {}

  // Extracts everything; the diagnostics hold an error when it failed.
  Diagnostics run() {
    const Submission& s = submission_;
    ArchivePtr reader(archive_read_new());
    if (!reader) return fail("cannot start libarchive");
    archive* a = reader.get();
    if (s.kind == Submission::Kind::zip) {
      // The seekable reader trusts the central directory, as unzip and every
      // file manager do, so the files seen here are the ones the student saw.
      archive_read_support_format_zip_seekable(a);
    } else {
      archive_read_support_filter_gzip(a);
      archive_read_support_format_tar(a);
    }
    if (archive_read_open_filename(a, s.source.c_str(), 64 * 1024) != ARCHIVE_OK) {
      // Usually a download cut short or another format under the name:
      // libarchive alone says only "Unrecognized archive format".
      const char* format = s.kind == Submission::Kind::zip ? ".zip" : ".tar.gz";
      return fail(std::string("cannot read this archive as a ") + format +
                  " (is it complete, and really one?): " + libarchive_message(a));
    }
    for (;;) {
      archive_entry* entry = nullptr;
      const int status = archive_read_next_header(a, &entry);
      if (status == ARCHIVE_EOF) break;
      if (status == ARCHIVE_WARN) {
        diagnostics_.warning(archive_name_, 0, libarchive_message(a));
      } else if (status != ARCHIVE_OK) {
        return fail("cannot read this archive: " + libarchive_message(a));
      }
      if (++entries_ > limits_.max_entries) {
        return fail("the archive has more than " + std::to_string(limits_.max_entries) +
                    " entries, the limit for one submission");
      }
      if (!extract(a, entry)) return diagnostics_;
    }
    if (archive_read_close(a) != ARCHIVE_OK) {
      return fail("cannot read this archive: " + libarchive_message(a));
    }
    return diagnostics_;
  }

 private:
  Diagnostics fail(const std::string& message) {
    diagnostics_.error(archive_name_, 0, message);
    return diagnostics_;
  }
  bool refuse(std::string_view name, const std::string& why) {
    diagnostics_.error(archive_name_, 0, "refused entry " + in_quotes(name) + ": " + why);
    return false;
  }
  // An entry that is no plain file of the tree costs only itself: it is
  // left out and named, and the grader makes the task it is a file of an
  // error (read_skipped_entries); the rest of the archive is unpacked.
  bool skip(std::string_view name, const std::string& why, std::string reason,
            std::string detail = {}) {
    diagnostics_.warning(archive_name_, 0, "skipped entry " + in_quotes(name) + ": " + why);
    std::string path(name);
    for (char& c : path) {
      if (c == '\\') c = '/';
    }
    skipped_.push_back({std::move(path), std::move(reason), std::move(detail)});
    return true;
  }

 public:
  const std::vector<SkippedEntry>& skipped() const { return skipped_; }

 private:
  bool extract(archive* a, archive_entry* entry) {
    const char* raw_name = archive_entry_pathname_utf8(entry);
    if (raw_name == nullptr) raw_name = archive_entry_pathname(entry);
    if (raw_name == nullptr || *raw_name == '\0') {
      return skip("", "its name is empty or cannot be read", "unnamed");
    }
    const std::string name(raw_name);
    const EntryPath path = entry_path(name);
    if (!path.refusal.empty()) return skip(name, path.refusal, path.reason);
    // Finder's resource forks: never the student's work, and extracting them
    // would hide the single top folder from the descent.
    if (!path.relative.empty() && *path.relative.begin() == "__MACOSX") return true;
    if (const char* target = archive_entry_hardlink(entry)) {
      return skip(name, "it is a hard link (to " + in_quotes(target) + ")", "hard_link", target);
    }
    const mode_t type = archive_entry_filetype(entry);
    if (archive_entry_symlink(entry) != nullptr || type == AE_IFLNK) {
      const char* target = archive_entry_symlink(entry);
      return skip(name,
                  "it is a symbolic link" +
                      (target != nullptr ? " (to " + in_quotes(target) + ")" : std::string()),
                  "symlink", target != nullptr ? target : "");
    }
    if (type == AE_IFDIR) return make_folder(name, root_ / path.relative);
    if (type != AE_IFREG) {
      const auto [why, reason] = special_file_kind(type);
      return skip(name, why, reason);
    }
    if (path.relative.empty()) return skip(name, "a file cannot be the archive's root", "root");
    return write_file(a, entry, name, root_ / path.relative);
  }

  bool make_folder(std::string_view name, const fs::path& folder) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return refuse(name, "cannot create " + folder.string() + ": " + ec.message());
    return true;
  }

  // One file too large is skipped (its data is never written); what the
  // whole archive unpacks to is the bomb's measure, and refuses it all.
  bool over_file_limit(std::string_view name, std::uint64_t size) {
    if (size <= limits_.max_file_bytes) return false;
    skip(name,
         "it unpacks to more than " + std::to_string(limits_.max_file_bytes) +
             " bytes, the limit for one file",
         "too_large", std::to_string(limits_.max_file_bytes));
    return true;
  }
  bool over_total_limit(std::string_view name, std::uint64_t extra) {
    if (total_bytes_ + extra <= limits_.max_total_bytes) return false;
    refuse(name, "the archive unpacks to more than " + std::to_string(limits_.max_total_bytes) +
                     " bytes, the limit for one submission");
    return true;
  }

  bool write_file(archive* a, archive_entry* entry, std::string_view name, const fs::path& file) {
    // The announced size refuses a bomb before any byte is written; the count
    // below catches one whose header lies or says nothing.
    if (archive_entry_size_is_set(entry)) {
      const auto announced =
          static_cast<std::uint64_t>(std::max<la_int64_t>(0, archive_entry_size(entry)));
      if (over_file_limit(name, announced)) return true;
      if (over_total_limit(name, announced)) return false;
    }
    if (file.has_parent_path() && !make_folder(name, file.parent_path())) return false;
    // O_NOFOLLOW as a second line of defence, should a link ever get into the
    // tree; the mode is fixed, never the archive's, so nothing extracted is
    // executable or setuid.
    const int fd =
        ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) return refuse(name, "cannot write " + file.string() + ": " + std::strerror(errno));
    bool too_large = false;
    const bool ok = copy_data(a, name, file, fd, too_large);
    if (::close(fd) != 0 && ok) {
      return refuse(name, "cannot write " + file.string() + ": " + std::strerror(errno));
    }
    if (too_large) {
      // A header that lied about the size: what was written of it goes.
      std::error_code ec;
      fs::remove(file, ec);
    }
    return ok;
  }

  bool copy_data(archive* a, std::string_view name, const fs::path& file, int fd, bool& too_large) {
    std::array<char, 64 * 1024> buffer;
    std::uint64_t written = 0;
    for (;;) {
      const la_ssize_t n = archive_read_data(a, buffer.data(), buffer.size());
      if (n == 0) return true;
      if (n < 0) return refuse(name, "cannot unpack it: " + libarchive_message(a));
      const auto size = static_cast<std::uint64_t>(n);
      if (over_file_limit(name, written + size)) {
        too_large = true;
        return true;
      }
      if (over_total_limit(name, size)) return false;
      written += size;
      total_bytes_ += size;
      for (la_ssize_t done = 0; done < n;) {
        const ssize_t w = ::write(fd, buffer.data() + done, static_cast<std::size_t>(n - done));
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
          return refuse(name, "cannot write " + file.string() + ": " + std::strerror(errno));
        }
        done += w;
      }
    }
  }

  const Submission& submission_;
  std::string archive_name_;
  fs::path root_;
  UnpackLimits limits_;
  Diagnostics diagnostics_;
  std::vector<SkippedEntry> skipped_;
  std::uint64_t entries_ = 0;
  std::uint64_t total_bytes_ = 0;
};

bool hidden(const fs::path& path) {
  const std::string name = path.filename().string();
  return !name.empty() && name[0] == '.';
}

// Archives commonly wrap the work in a folder ("sheet1/..."); the work is
// wherever the tree first holds more than one visible thing, or a file.
fs::path descend(fs::path folder) {
  for (;;) {
    std::optional<fs::path> only_folder;
    int visible = 0;
    std::error_code ec;
    fs::directory_iterator it(folder, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
      if (hidden(it->path())) continue;
      ++visible;
      std::error_code type_ec;
      if (it->symlink_status(type_ec).type() == fs::file_type::directory) only_folder = it->path();
    }
    if (ec || visible != 1 || !only_folder) return folder;
    folder = *only_folder;
  }
}

}  // namespace

Result<fs::path> unpack_submission(const Submission& s, const fs::path& work_dir,
                                   const UnpackLimits& limits) {
  std::error_code ec;
  if (s.kind == Submission::Kind::folder) {
    if (!fs::is_directory(s.source, ec)) {
      return single_error(s.source.string(), 0, "submission folder not found");
    }
    // A folder with nothing in it but one archive is that archive.
    std::vector<fs::path> entries;
    for (const auto& entry : fs::directory_iterator(s.source, ec)) {
      if (entry.path().filename().string().rfind('.', 0) != 0) entries.push_back(entry.path());
    }
    if (entries.size() == 1 && fs::is_regular_file(entries.front(), ec)) {
      const Submission::Kind kind = kind_of_name(entries.front().filename().string());
      if (kind != Submission::Kind::folder) {
        return unpack_submission({s.id, entries.front(), kind, s.name}, work_dir, limits);
      }
    }
    return s.source;
  }
  if (s.kind == Submission::Kind::single_file) {
    std::string ext = s.source.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".rar" || ext == ".7z") {
      return single_error(s.source.string(), 0,
                          "a " + ext +
                              " archive, which the harness does not unpack: resubmit it as a "
                              ".zip or .tar.gz");
    }
    return single_error(s.source.string(), 0,
                        "a single file, not a folder or a .zip or .tar.gz of the sheet's "
                        "shaders: nothing to grade");
  }
  // The id names a folder below work_dir that is removed first: an id that
  // could reach outside it must never get that far.
  if (s.id.empty() || s.id == "." || s.id == ".." || s.id.find('/') != std::string::npos) {
    return single_error(s.source.string(), 0,
                        "unsafe submission id " + in_quotes(s.id) + " for an extraction folder");
  }
  const fs::path root = work_dir / s.id;
  fs::remove_all(root, ec);
  if (ec) {
    return single_error(root.string(), 0, "cannot clear an earlier extraction: " + ec.message());
  }
  fs::create_directories(root, ec);
  if (ec) return single_error(root.string(), 0, "cannot create this folder: " + ec.message());

  Extraction extraction(s, root, limits);
  Diagnostics diagnostics = extraction.run();
  if (diagnostics.has_errors()) {
    // Half an archive must not be graded, nor be mistaken for a result later.
    std::error_code ignored;
    fs::remove_all(root, ignored);
    return diagnostics;
  }
  const fs::path folder = descend(root);
  diagnostics.append(write_skipped_entries(folder, extraction.skipped()));
  if (diagnostics.has_errors()) return diagnostics;
  return {folder, std::move(diagnostics)};
}

}  // namespace sg
