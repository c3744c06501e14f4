// The submissions of a batch: a tutor downloads every student's submission
// from the course system into one folder, one entry per student (a folder, a
// .zip, or a .tar.gz/.tgz). This module finds them, names each by the
// student's identifier, unpacks archives safely and fingerprints the result.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "shadergrade/diagnostics.hpp"

namespace sg {

// One entry of a submissions folder.
struct Submission {
  std::string id;                // submission_id(name): unique in its batch, safe as a file name
  std::filesystem::path source;  // the entry itself: a folder or an archive
  // single_file: one file that is no archive we read (a lone shader, a
  // .rar or .7z); it is in the batch so that its student gets a reason.
  enum class Kind { folder, zip, tar_gz, single_file } kind = Kind::folder;
  std::string name;  // the entry's file name, as the tutor sees it in the folder
};

// Every submission in `dir` (not recursive), sorted by id in byte order so
// that every run on every machine grades them in the same order.
//  - Hidden entries (starting with '.') are skipped without a word: they are
//    the file manager's or the course system's, never a student's.
//  - A folder is a folder submission (symlinks to folders too); a file ending
//    in .zip, .tar.gz or .tgz (any case) is an archive submission; a shader
//    (.vert, .frag, .glsl, .vs, .fs), a .rar or .7z, or a file named like
//    an LMS upload is a single_file submission, which unpacks to an error;
//    any other file is a warning ("not a submission") and is left out.
//  - Entries with the same id would overwrite each other's results: the
//    first by name keeps the id, the others get "<id>-2", "<id>-3" ..., and
//    a warning names them all.
// An empty folder gives an empty list; a missing one is an error.
Result<std::vector<Submission>> discover_submissions(const std::filesystem::path& dir);

// The student's identifier for a submissions folder entry:
//  1. A trailing ".zip", ".tar.gz" or ".tgz" (any case) is removed.
//  2. Moodle bulk downloads: a name containing "_assignsubmission_" whose text
//     before it ends in "_<digits>" ("Jane Doe_12345_assignsubmission_file_",
//     "Jane Doe_12345_assignsubmission_onlinetext_", and with "download in
//     folders" off also "..._assignsubmission_file_sheet1.zip") gives the
//     participant number: "12345". Moodle's full names are not unique and may
//     change; the number is stable for the course.
//  3. Otherwise a name of three or more '_'-separated fields,
//     "Lastname_Firstname_login[_rest]", gives its third field, the login:
//     "Doe_Jane_jdoe42_sheet1" gives "jdoe42". When that field is empty
//     ("Doe_Jane__x") the rule does not apply.
//  4. Otherwise the name itself: "jdoe42", "jane_doe".
// The result is then made safe as a file name: every character outside
// [A-Za-z0-9._@-] becomes '-' (a multi-byte UTF-8 character becomes one
// '-'), a leading '.' becomes '-' (so an id is never ".", ".." or hidden),
// and an empty id becomes "-".
std::string submission_id(const std::string& entry_name);

// The kind of archive a file name ends in (.zip, .tar.gz, .tgz; any case),
// or folder when it names no archive.
Submission::Kind kind_of_name(const std::string& file_name);

// Bounds on what one archive may unpack to, so that a zip bomb or a
// mistakenly uploaded home folder cannot fill the disk or take the night.
struct UnpackLimits {
  std::uint64_t max_total_bytes = 64u << 20;  // all files together, as extracted
  std::uint64_t max_file_bytes = 16u << 20;   // one file, as extracted
  std::uint64_t max_entries = 2000;           // headers read, folders included
};

// An archive entry that was not unpacked: it costs only itself, unless it
// is (or replaces) a file of a task, which the grader then makes an error.
struct SkippedEntry {
  std::string path;  // as the archive names it, '\\' read as '/'
  // Why, as the key of its sentence under [archive] in the message
  // catalogues: absolute, dotdot, hard_link, symlink, device, pipe, socket,
  // special, too_large, unnamed, root.
  std::string reason;
  std::string detail;  // a link's target, or the limit in bytes
};

// The hidden file in an unpacked submission's folder that lists its skipped
// entries, for the grader in the child process that grades the folder.
inline constexpr const char* kSkippedEntriesFile = ".shadergrade-skipped";

// Writes `entries` to `folder`/kSkippedEntriesFile (nothing when empty), one
// line each, "reason<TAB>detail<TAB>path", control characters as '?'.
Diagnostics write_skipped_entries(const std::filesystem::path& folder,
                                  const std::vector<SkippedEntry>& entries);

// The entries that file lists; none when there is no such file. Lines that
// are not of the form above are ignored.
std::vector<SkippedEntry> read_skipped_entries(const std::filesystem::path& folder);

// The folder that holds the submission's files.
//  - A folder submission is its own folder, returned as is (nothing copied),
//    unless it holds nothing but one archive (besides hidden entries): then
//    it is that archive. Moodle's "download submissions in folders" puts the
//    file a student uploaded, often a .zip, alone in the student's folder.
//  - An archive is extracted with libarchive into `work_dir/<id>/`, replacing
//    whatever an earlier run left there, so a resubmission never mixes with
//    its predecessor. Entries with an absolute path or a ".." component,
//    symlinks, hard links, device or other special files and files over
//    `limits.max_file_bytes` are skipped: a warning names each, and the
//    list is written to the returned folder (write_skipped_entries) for the
//    grader. Going over the total or the entry limit (a bomb, a home
//    folder), and a corrupt archive, are errors for the whole archive, with
//    libarchive's message. After an error nothing of the extraction is left
//    behind.
//    macOS Finder's "__MACOSX/" metadata tree is not extracted, since it is
//    never part of the work and would hide the top folder below.
//  - The returned folder is the extraction root, descended while it holds
//    exactly one folder and no files (an archive of "sheet1/" gives
//    `work_dir/<id>/sheet1`); hidden entries do not count. No file names are
//    looked for: which shaders must be there is the caller's business.
Result<std::filesystem::path> unpack_submission(const Submission& s,
                                                const std::filesystem::path& work_dir,
                                                const UnpackLimits& limits = {});

// Why archives cannot be read or written in this process (the archive
// plugin that unpack_submission and write_zip open could not be loaded), or
// empty when they can.
const std::string& archive_plugin_error();

// Writes every file below `folder` into the .zip `zip`, named relative to
// the folder, in name order, with owner-executable files kept executable
// (0755, else 0644) and no timestamps, so the same folder gives the same
// bytes.
Diagnostics write_zip(const std::filesystem::path& folder, const std::filesystem::path& zip);

// XXH64 (hex) over the sorted relative paths and the bytes of every regular
// file below `folder`, symlinks not followed and ignored: the key of a results
// journal, so that a changed submission is graded again while an untouched
// one, even unpacked again with new mtimes, is not. Folders alone and file
// times do not count. A file that cannot be read counts as a distinct marker,
// so the hash still differs from that of the readable file.
std::string submission_content_hash(const std::filesystem::path& folder);

}  // namespace sg
