// The hostile submission corpus, made afresh for the test (links, pipes and
// crafted archives cannot live in a repository): one batch holds them all
// beside a correct control, and `shadergrade grade` must read nothing
// outside each submission, write nothing outside its output folder, grade
// every other submission, and name every bad one in the gradebook.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <random>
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

// The reference shaders as archive entries below `folder`.
std::vector<Entry> reference_entries(const std::string& folder) {
  std::vector<Entry> entries;
  for (const auto& f : fs::directory_iterator(reference1_dir())) {
    if (!f.is_regular_file()) continue;
    entries.push_back(
        {Entry::Type::file, folder + f.path().filename().string(), *read_file(f.path())});
  }
  return entries;
}

std::vector<std::string> listing(const fs::path& root) {
  std::vector<std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    out.push_back(it->path().lexically_relative(root).generic_string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class HostileSubmissions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new TempDir;
    const fs::path subs = submissions();
    fs::create_directories(subs);
    std::random_device random;
    marker_ = "sg-escaped-" + std::to_string(random());

    copy_shaders({reference1_dir()}, subs / "alice");  // the control

    // Links out of the submission: to the reference solution, to /etc, to a device.
    copy_shaders({reference1_dir()}, subs / "link-reference");
    for (const char* f : {"phong.frag", "phong.vert"}) {
      fs::remove(subs / "link-reference" / f);
      fs::create_symlink(reference1_dir() / f, subs / "link-reference" / f);
    }
    copy_shaders({reference1_dir()}, subs / "link-etc");
    fs::remove(subs / "link-etc/gouraud.frag");
    fs::create_symlink("/etc/passwd", subs / "link-etc/gouraud.frag");
    copy_shaders({reference1_dir()}, subs / "link-dev");
    fs::remove(subs / "link-dev/gamma.frag");
    fs::create_symlink("/dev/zero", subs / "link-dev/gamma.frag");

    // A named pipe where a shader should be: reading it would block forever.
    copy_shaders({reference1_dir()}, subs / "fifo");
    fs::remove(subs / "fifo/normalmap.frag");
    ASSERT_EQ(mkfifo((subs / "fifo/normalmap.frag").c_str(), 0644), 0);

    // A real device node, where the system lets us make one (root can).
    copy_shaders({reference1_dir()}, subs / "device");
    fs::remove(subs / "device/normalmap.frag");
    made_device_ =
        mknod((subs / "device/normalmap.frag").c_str(), S_IFCHR | 0644, makedev(1, 3)) == 0;
    if (!made_device_) fs::remove_all(subs / "device");

    // Archives that try to write outside their folder, or to be too much.
    auto with = [](std::vector<Entry> entries, Entry extra) {
      entries.push_back(std::move(extra));
      return entries;
    };
    write_archive(subs / "dotdot.tar.gz",
                  with(reference_entries("sheet1/"),
                       {Entry::Type::file, "sheet1/../../" + marker_ + ".frag", "x"}));
    write_archive(subs / "absolute.zip",
                  with(reference_entries(""), {Entry::Type::file, absolute_target(), "x"}));
    write_archive(subs / "symlink-entry.tar.gz",
                  with(reference_entries(""), {Entry::Type::symlink, "evil.frag", "/etc/passwd"}));
    write_archive(subs / "device-entry.tar.gz",
                  with(reference_entries(""), {Entry::Type::device, "tty.frag", ""}));
    // Each file under the limit for one (16 MiB), together over the 64 MiB
    // of a submission: a bomb, refused whole. (One file over its limit is
    // only skipped.)
    std::vector<Entry> bomb = reference_entries("");
    for (int i = 0; i < 5; ++i) {
      bomb.push_back(
          {Entry::Type::file, "padding" + std::to_string(i), std::string(15u << 20, '\0')});
    }
    write_archive(subs / "bomb.zip", bomb);
    std::vector<Entry> many = reference_entries("");
    for (int i = 0; i < 3000; ++i) many.push_back({Entry::Type::file, "f" + std::to_string(i), ""});
    write_archive(subs / "many.tar.gz", many);

    // Names with spaces, quotes and non-ASCII letters, outside and inside.
    write_archive(subs / "Zo\xc3\xab O'Brien \"final\".zip",
                  reference_entries("Blatt 1 'endg\xc3\xbcltig' (v2)/"));
    copy_shaders({reference1_dir()}, subs / "J\xc3\xa9r\xc3\xb4me d'Arc");

    // A lone shader, and two entries that meet in one id.
    std::ofstream(subs / "mallory.frag") << *read_file(reference1_dir() / "phong.frag");
    copy_shaders({reference1_dir()}, subs / "jdoe");
    write_archive(subs / "jdoe.zip", reference_entries(""));

    before_ = listing(subs);
    result_ = new CommandResult(run_shadergrade("grade '" + subs.string() +
                                                "' --public-only --jobs 2 --time-limit 5 --out '" +
                                                out().string() + "'"));
  }

  static void TearDownTestSuite() {
    delete result_;
    delete root_;
    std::error_code ec;
    fs::remove(absolute_target(), ec);
  }

  static fs::path submissions() { return root_->path() / "submissions"; }
  static fs::path out() { return root_->path() / "grades"; }
  static std::string absolute_target() { return "/tmp/" + marker_ + "-absolute.frag"; }
  static std::string row(const std::string& entry_name) {
    const auto rows = csv_rows_by_first_field(*read_file(out() / "gradebook.csv"));
    const auto it = rows.find(submission_id(entry_name));
    return it == rows.end() ? "(no row for " + submission_id(entry_name) + ")" : it->second;
  }
  static std::string tasks_csv() { return *read_file(out() / "tasks.csv"); }

  static TempDir* root_;
  static std::string marker_;
  static bool made_device_;
  static std::vector<std::string> before_;
  static CommandResult* result_;
};

TempDir* HostileSubmissions::root_ = nullptr;
std::string HostileSubmissions::marker_;
bool HostileSubmissions::made_device_ = false;
std::vector<std::string> HostileSubmissions::before_;
CommandResult* HostileSubmissions::result_ = nullptr;

TEST_F(HostileSubmissions, TheBatchFinishesAndTheControlPasses) {
  EXPECT_EQ(result_->exit_code, 0) << result_->output;
  EXPECT_EQ(row("alice"), "alice,10.00,10.00,10.00,10.00,40.00");
}

TEST_F(HostileSubmissions, LinksOutOfTheSubmissionAreNotFollowed) {
  // Following the links to the reference would have given full points.
  EXPECT_EQ(row("link-reference"), "link-reference,10.00,0.00,10.00,10.00,30.00");
  EXPECT_EQ(row("link-etc"), "link-etc,0.00,10.00,10.00,10.00,30.00");
  EXPECT_EQ(row("link-dev"), "link-dev,10.00,10.00,10.00,0.00,30.00");
  const std::string tasks = tasks_csv();
  EXPECT_NE(tasks.find("outside the submission's folder"), std::string::npos) << tasks;
  EXPECT_EQ(tasks.find("root:x:0:0"), std::string::npos) << "/etc/passwd was read";
  const std::string feedback = *read_file(out() / "students/link-etc/feedback.txt");
  EXPECT_NE(feedback.find("a symbolic link to /etc/passwd, outside the submission's folder"),
            std::string::npos)
      << feedback;
}

TEST_F(HostileSubmissions, PipesAndDevicesAreNotRead) {
  EXPECT_EQ(row("fifo"), "fifo,10.00,10.00,0.00,10.00,30.00");
  const std::string feedback = *read_file(out() / "students/fifo/feedback.txt");
  EXPECT_NE(feedback.find("not a regular file (a device, a named pipe or a socket)"),
            std::string::npos)
      << feedback;
  if (made_device_) {
    EXPECT_EQ(row("device"), "device,10.00,10.00,0.00,10.00,30.00");
  } else {
    std::cout << "[ note ] no device node: mknod needs privileges this run does not have\n";
  }
}

TEST_F(HostileSubmissions, ArchiveEntriesThatReachOutAreSkippedByName) {
  // None is a task's file: the rest of each archive is graded.
  for (const auto& [name, why] :
       {std::pair{"dotdot.tar.gz", "its path has a \"..\" component"},
        {"absolute.zip", "it has an absolute path"},
        {"symlink-entry.tar.gz", "it is a symbolic link"},
        {"device-entry.tar.gz", "it is a device file"}}) {
    EXPECT_EQ(row(name), submission_id(name) + ",10.00,10.00,10.00,10.00,40.00") << name;
    const std::string feedback =
        read_file(out() / "students" / submission_id(name) / "feedback.txt").value_or("");
    EXPECT_NE(feedback.find("was not unpacked: " + std::string(why)), std::string::npos)
        << name << ":\n"
        << feedback;
  }
  EXPECT_FALSE(fs::exists(absolute_target()));
  for (fs::path p = out(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    EXPECT_FALSE(fs::exists(p / (marker_ + ".frag"))) << "written outside: " << p;
  }
}

TEST_F(HostileSubmissions, ArchivesThatAreTooMuchAreRefusedByName) {
  for (const char* name : {"bomb.zip", "many.tar.gz"}) {
    EXPECT_EQ(row(name), submission_id(name) + ",0.00,0.00,0.00,0.00,0.00") << name;
  }
  const std::string tasks = tasks_csv();
  for (const char* why : {"the limit for one submission", "more than 2000 entries"}) {
    EXPECT_NE(tasks.find(why), std::string::npos) << why << "\n" << tasks;
  }
  EXPECT_FALSE(fs::exists(absolute_target()));
  for (fs::path p = out(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    EXPECT_FALSE(fs::exists(p / (marker_ + ".frag"))) << "written outside: " << p;
  }
}

TEST_F(HostileSubmissions, OddNamesAreGradedUnderSafeIds) {
  EXPECT_EQ(row("Zo\xc3\xab O'Brien \"final\".zip"),
            submission_id("Zo\xc3\xab O'Brien \"final\".zip") + ",10.00,10.00,10.00,10.00,40.00");
  EXPECT_EQ(row("J\xc3\xa9r\xc3\xb4me d'Arc"),
            submission_id("J\xc3\xa9r\xc3\xb4me d'Arc") + ",10.00,10.00,10.00,10.00,40.00");
}

TEST_F(HostileSubmissions, ALoneFileAndDuplicateIdsAreAllInTheGradebook) {
  EXPECT_EQ(row("mallory.frag"), "mallory.frag,0.00,0.00,0.00,0.00,0.00");
  EXPECT_NE(tasks_csv().find("a single file, not a folder"), std::string::npos);
  const auto rows = csv_rows_by_first_field(*read_file(out() / "gradebook.csv"));
  EXPECT_EQ(rows.at("jdoe"), "jdoe,10.00,10.00,10.00,10.00,40.00");
  EXPECT_EQ(rows.at("jdoe-2"), "jdoe-2,10.00,10.00,10.00,10.00,40.00");
  EXPECT_NE(result_->output.find("\"jdoe\" and \"jdoe.zip\" both have the submission id \"jdoe\""),
            std::string::npos)
      << result_->output;
}

TEST_F(HostileSubmissions, NothingIsWrittenIntoTheSubmissions) {
  EXPECT_EQ(listing(submissions()), before_);
}

}  // namespace
}  // namespace sg::e2e
