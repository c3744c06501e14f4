// Real-world submission layouts, made afresh for the test: what students'
// editors, file managers, repositories and archivers produce. One batch
// holds them all beside a correct control; each must get its gradebook row
// and its warning, and `check` must tell a student the same before upload.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "crafted_archive.hpp"
#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/submissions.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

using Entry = test_support::ArchiveEntry;
using test_support::write_archive;

// The Sheet 1 reference shaders, by file name.
std::map<std::string, std::string> reference_files() {
  std::map<std::string, std::string> out;
  for (const auto& f : fs::directory_iterator(reference1_dir())) {
    if (f.is_regular_file()) out[f.path().filename().string()] = *read_file(f.path());
  }
  return out;
}

std::vector<Entry> entries_below(const std::string& folder,
                                 const std::map<std::string, std::string>& files) {
  std::vector<Entry> entries;
  for (const auto& [name, text] : files)
    entries.push_back({Entry::Type::file, folder + name, text});
  return entries;
}

void write_files(const fs::path& folder, const std::map<std::string, std::string>& files) {
  fs::create_directories(folder);
  for (const auto& [name, text] : files) std::ofstream(folder / name, std::ios::binary) << text;
}

// What a Windows editor saves: a byte-order mark, and CR LF after each line.
std::string windows(const std::string& text) {
  std::string out = "\xEF\xBB\xBF";
  for (char c : text) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

class SubmissionLayouts : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new TempDir;
    const fs::path subs = submissions();
    const auto reference = reference_files();
    write_files(subs / "alice", reference);  // the control

    auto saved_on_windows = reference;
    for (auto& [name, text] : saved_on_windows) text = windows(text);
    write_files(subs / "windows", saved_on_windows);

    auto renamed = [&](std::map<std::string, std::string> files,
                       std::initializer_list<std::pair<const char*, const char*>> names) {
      for (const auto& [from, to] : names) {
        files[to] = files[from];
        files.erase(from);
      }
      return files;
    };
    write_files(subs / "capitals",
                renamed(reference, {{"phong.frag", "Phong.frag"}, {"phong.vert", "Phong.vert"}}));
    write_files(subs / "txt", renamed(reference, {{"phong.frag", "phong.frag.txt"}}));
    write_files(subs / "vsfs",
                renamed(reference, {{"phong.frag", "phong.fs"}, {"phong.vert", "phong.vs"}}));

    // GitHub's "Download ZIP" of a student's repository.
    std::vector<Entry> repository = entries_below("shadergrade-main/student/sheet1/", reference);
    repository.push_back({Entry::Type::file, "shadergrade-main/README.md", "# shaders\n"});
    repository.push_back({Entry::Type::file, "shadergrade-main/CMakeLists.txt", "project(x)\n"});
    write_archive(subs / "repository.zip", repository);

    // Two copies, the first with a phong.frag that does not compile.
    auto broken = reference;
    broken["phong.frag"] += "\nthis is not GLSL\n";
    write_files(subs / "twofolders/a", broken);
    write_files(subs / "twofolders/b", reference);

    // A tar whose extra entry is a hard link: it alone is skipped.
    std::vector<Entry> tar = entries_below("sheet1/", reference);
    tar.push_back({Entry::Type::hardlink, "sheet1/phong.frag.bak", "sheet1/phong.frag"});
    write_archive(subs / "hardlink.tar.gz", tar);

    // A zip whose gamma.frag is a link to a file the student may not read.
    std::vector<Entry> zip;
    for (Entry& e : entries_below("", reference)) {
      if (e.name != "gamma.frag") zip.push_back(std::move(e));
    }
    zip.push_back({Entry::Type::symlink, "gamma.frag", "/etc/shadow"});
    write_archive(subs / "symlink.zip", zip);

    // macOS Finder's and Windows Explorer's zips, which already grade.
    std::vector<Entry> finder = entries_below("sheet1/", reference);
    finder.push_back({Entry::Type::file, "__MACOSX/sheet1/._phong.frag", "fork"});
    finder.push_back({Entry::Type::file, "sheet1/.DS_Store", "finder"});
    write_archive(subs / "finder.zip", finder);
    write_archive(subs / "backslash.zip", entries_below("sheet1\\", reference));

    result_ = new CommandResult(run_shadergrade("grade '" + subs.string() +
                                                "' --public-only --jobs 2 --time-limit 5 --out '" +
                                                out().string() + "'"));
  }

  static void TearDownTestSuite() {
    delete result_;
    delete root_;
  }

  static fs::path submissions() { return root_->path() / "submissions"; }
  static fs::path out() { return root_->path() / "grades"; }
  static std::string row(const std::string& id) {
    const auto rows = csv_rows_by_first_field(*read_file(out() / "gradebook.csv"));
    const auto it = rows.find(id);
    return it == rows.end() ? "(no row for " + id + ")" : it->second;
  }
  // The task's line of tasks.csv (its first line, where a message spans more).
  static std::string task_row(const std::string& id, const std::string& task) {
    const std::string csv = *read_file(out() / "tasks.csv");
    const std::size_t at = csv.find("\n" + id + "," + task + ",");
    if (at == std::string::npos) return "(no " + task + " row for " + id + ")";
    return csv.substr(at + 1, csv.find('\n', at + 1) - at - 1);
  }
  static std::string feedback(const std::string& id) {
    return read_file(out() / "students" / id / "feedback.txt").value_or("(no feedback)");
  }

  static TempDir* root_;
  static CommandResult* result_;
};

TempDir* SubmissionLayouts::root_ = nullptr;
CommandResult* SubmissionLayouts::result_ = nullptr;

const char* kFull = ",10.00,10.00,10.00,10.00,40.00";

TEST_F(SubmissionLayouts, TheBatchFinishesAndTheControlPassesWithoutAWarning) {
  EXPECT_EQ(result_->exit_code, 0) << result_->output;
  EXPECT_EQ(row("alice"), std::string("alice") + kFull);
  EXPECT_EQ(feedback("alice").find("warning"), std::string::npos) << feedback("alice");
  EXPECT_EQ(task_row("alice", "phong"), "alice,phong,pass,10.00,10.00,,,,");
}

TEST_F(SubmissionLayouts, AWindowsEditorsFilesGetFullPointsAndAWarning) {
  EXPECT_EQ(row("windows"), std::string("windows") + kFull);
  const std::string text = feedback("windows");
  EXPECT_NE(text.find("phong.frag:1: warning: the file starts with a UTF-8 byte-order mark"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("phong.frag: warning: the file has Windows line endings"), std::string::npos);
  EXPECT_NE(task_row("windows", "gamma").find("BOM in gamma.vert; CRLF in gamma.vert"),
            std::string::npos)
      << task_row("windows", "gamma");
}

TEST_F(SubmissionLayouts, RenamedFilesAreGradedAndTheRenameNamed) {
  for (const char* id : {"capitals", "txt", "vsfs"}) {
    EXPECT_EQ(row(id), id + std::string(kFull)) << feedback(id);
  }
  EXPECT_NE(feedback("capitals").find("the sheet names this file 'phong.frag', not 'Phong.frag'"),
            std::string::npos)
      << feedback("capitals");
  EXPECT_NE(task_row("txt", "phong").find("phong.frag.txt for phong.frag"), std::string::npos)
      << task_row("txt", "phong");
  EXPECT_NE(task_row("vsfs", "phong").find("phong.vs for phong.vert; phong.fs for phong.frag"),
            std::string::npos)
      << task_row("vsfs", "phong");
  // Only the renamed task is told.
  EXPECT_EQ(task_row("vsfs", "gouraud"), "vsfs,gouraud,pass,10.00,10.00,,,,");
}

TEST_F(SubmissionLayouts, ARepositoryDownloadedAsAZipIsGradedFromItsStudentFolder) {
  EXPECT_EQ(row("repository"), std::string("repository") + kFull) << feedback("repository");
  // The single top folder is entered on unpacking; the search finds the rest.
  EXPECT_NE(task_row("repository", "phong").find("in student/sheet1/"), std::string::npos)
      << task_row("repository", "phong");
}

TEST_F(SubmissionLayouts, OfTwoFoldersTheCompilingSetIsGradedAndBothAreNamed) {
  EXPECT_EQ(row("twofolders"), std::string("twofolders") + kFull) << feedback("twofolders");
  EXPECT_NE(task_row("twofolders", "phong")
                .find("\"\"a/\"\" and \"\"b/\"\": b/ graded, the others do not compile"),
            std::string::npos)
      << task_row("twofolders", "phong");
  EXPECT_NE(feedback("twofolders").find("only those in 'b/' compile"), std::string::npos)
      << feedback("twofolders");
  EXPECT_NE(task_row("twofolders", "gamma").find("a/ graded, the same files"), std::string::npos)
      << task_row("twofolders", "gamma");
}

TEST_F(SubmissionLayouts, AHardLinkedExtraEntryIsSkippedWithAWarning) {
  EXPECT_EQ(row("hardlink"), std::string("hardlink") + kFull) << feedback("hardlink");
  EXPECT_NE(feedback("hardlink")
                .find("'sheet1/phong.frag.bak' was not unpacked: it is a hard "
                      "link (to 'sheet1/phong.frag')"),
            std::string::npos)
      << feedback("hardlink");
}

TEST_F(SubmissionLayouts, ALinkInPlaceOfATasksFileCostsThatTaskAlone) {
  EXPECT_EQ(row("symlink"), "symlink,10.00,10.00,10.00,0.00,30.00") << feedback("symlink");
  const std::string gamma = task_row("symlink", "gamma");
  EXPECT_NE(gamma.find("symlink,gamma,error,"), std::string::npos) << gamma;
  EXPECT_NE(feedback("symlink").find("'gamma.frag' in the submission's archive is a file of this "
                                     "task, but it was not unpacked: it is a symbolic link (to "
                                     "'/etc/shadow')"),
            std::string::npos)
      << feedback("symlink");
}

TEST_F(SubmissionLayouts, FinderAndExplorerZipsStillGrade) {
  EXPECT_EQ(row("finder"), std::string("finder") + kFull) << feedback("finder");
  EXPECT_EQ(row("backslash"), std::string("backslash") + kFull) << feedback("backslash");
  EXPECT_EQ(feedback("finder").find("warning"), std::string::npos) << feedback("finder");
}

TEST_F(SubmissionLayouts, CheckTellsAStudentTheSameBeforeUpload) {
  const CommandResult r =
      run_shadergrade("check --sheet '" + sheet1_dir().string() + "' --student '" +
                      (submissions() / "vsfs").string() + "' --color never");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the sheet names this file 'phong.vert', not 'phong.vs'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("40 / 40"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sg::e2e
