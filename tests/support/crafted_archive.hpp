// Archives written entry by entry with libarchive's write API, hostile ones
// included (links, devices, pipes, paths out of the tree), for the unit and
// end-to-end tests of how submissions are unpacked: the reader is tested
// against what the library itself (like bsdtar and most zip tools) writes.
#pragma once

#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sg::test_support {

// One entry; what an honest or a hostile student might pack.
struct ArchiveEntry {
  enum class Type { file, folder, symlink, hardlink, device, fifo } type = Type::file;
  std::string name;
  std::string data;  // the file's bytes, or the link's target
};

enum class ArchiveFormat { zip, tar_gz };

// Fails the test when libarchive refuses (a header it only warns about is
// written).
inline void write_archive(const std::filesystem::path& path, ArchiveFormat format,
                          const std::vector<ArchiveEntry>& entries) {
  archive* a = archive_write_new();
  if (format == ArchiveFormat::zip) {
    ASSERT_EQ(archive_write_set_format_zip(a), ARCHIVE_OK);
  } else {
    ASSERT_EQ(archive_write_set_format_pax_restricted(a), ARCHIVE_OK);
    ASSERT_EQ(archive_write_add_filter_gzip(a), ARCHIVE_OK);
  }
  ASSERT_EQ(archive_write_open_filename(a, path.c_str()), ARCHIVE_OK) << archive_error_string(a);
  for (const ArchiveEntry& e : entries) {
    archive_entry* entry = archive_entry_new();
    archive_entry_set_pathname(entry, e.name.c_str());
    archive_entry_set_perm(entry, 0644);
    switch (e.type) {
      case ArchiveEntry::Type::file:
        archive_entry_set_filetype(entry, AE_IFREG);
        archive_entry_set_size(entry, static_cast<la_int64_t>(e.data.size()));
        break;
      case ArchiveEntry::Type::folder:
        archive_entry_set_filetype(entry, AE_IFDIR);
        archive_entry_set_perm(entry, 0755);
        break;
      case ArchiveEntry::Type::symlink:
        archive_entry_set_filetype(entry, AE_IFLNK);
        archive_entry_set_symlink(entry, e.data.c_str());
        break;
      case ArchiveEntry::Type::hardlink:
        archive_entry_set_filetype(entry, AE_IFREG);
        archive_entry_set_hardlink(entry, e.data.c_str());
        break;
      case ArchiveEntry::Type::device:
        archive_entry_set_filetype(entry, AE_IFCHR);
        archive_entry_set_rdevmajor(entry, 1);
        archive_entry_set_rdevminor(entry, 3);
        break;
      case ArchiveEntry::Type::fifo:
        archive_entry_set_filetype(entry, AE_IFIFO);
        break;
    }
    ASSERT_GE(archive_write_header(a, entry), ARCHIVE_WARN) << archive_error_string(a);
    if (e.type == ArchiveEntry::Type::file && !e.data.empty()) {
      ASSERT_EQ(archive_write_data(a, e.data.data(), e.data.size()),
                static_cast<la_ssize_t>(e.data.size()));
    }
    archive_entry_free(entry);
  }
  ASSERT_EQ(archive_write_close(a), ARCHIVE_OK) << archive_error_string(a);
  archive_write_free(a);
}

// A .zip where `path` ends so, else a .tar.gz.
inline void write_archive(const std::filesystem::path& path,
                          const std::vector<ArchiveEntry>& entries) {
  write_archive(path, path.extension() == ".zip" ? ArchiveFormat::zip : ArchiveFormat::tar_gz,
                entries);
}

}  // namespace sg::test_support
