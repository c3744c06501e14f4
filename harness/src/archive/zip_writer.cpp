// Writing a folder as a .zip, for files handed to a course system (the
// Gradescope autograder). The reading side is archive.cpp.
#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <vector>

#include "shadergrade/submissions.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

struct WriterFree {
  void operator()(archive* a) const { archive_write_free(a); }
};
struct EntryFree {
  void operator()(archive_entry* e) const { archive_entry_free(e); }
};

}  // namespace

Diagnostics write_zip(const fs::path& folder, const fs::path& zip) {
  Diagnostics d;
  std::error_code ec;
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec)) files.push_back(it->path());
  }
  if (ec) {
    d.error(folder.string(), 0, "cannot list the folder to zip: " + ec.message());
    return d;
  }
  // The same bytes for the same folder: entries in name order.
  std::sort(files.begin(), files.end());
  std::unique_ptr<archive, WriterFree> a(archive_write_new());
  if (!a || archive_write_set_format_zip(a.get()) != ARCHIVE_OK ||
      archive_write_open_filename(a.get(), zip.c_str()) != ARCHIVE_OK) {
    const char* why = a ? archive_error_string(a.get()) : nullptr;
    d.error(zip.string(), 0, std::string("cannot write the zip: ") + (why ? why : "libarchive"));
    return d;
  }
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      d.error(file.string(), 0, "cannot read it into the zip");
      return d;
    }
    const fs::perms perms = fs::status(file, ec).permissions();
    const bool executable = (perms & fs::perms::owner_exec) != fs::perms::none;
    std::unique_ptr<archive_entry, EntryFree> entry(archive_entry_new());
    archive_entry_set_pathname(entry.get(), fs::relative(file, folder).generic_string().c_str());
    archive_entry_set_size(entry.get(), static_cast<la_int64_t>(bytes.size()));
    archive_entry_set_filetype(entry.get(), AE_IFREG);
    archive_entry_set_perm(entry.get(), executable ? 0755 : 0644);
    archive_entry_set_mtime(entry.get(), 0, 0);
    if (archive_write_header(a.get(), entry.get()) != ARCHIVE_OK ||
        archive_write_data(a.get(), bytes.data(), bytes.size()) !=
            static_cast<la_ssize_t>(bytes.size())) {
      d.error(zip.string(), 0,
              "cannot add " + file.string() + ": " + archive_error_string(a.get()));
      return d;
    }
  }
  if (archive_write_close(a.get()) != ARCHIVE_OK) {
    d.error(zip.string(), 0,
            std::string("cannot finish the zip: ") + archive_error_string(a.get()));
  }
  return d;
}

}  // namespace sg
