// `shadergrade check --watch` driven as a student drives it: the real
// command in a child process, its standard input a pipe, and real saves in
// its folder (written in place, and written aside then renamed over the
// file, as many editors save).
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <string>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

class Watch {
 public:
  Watch(const fs::path& student, const fs::path& out) {
    int in[2], from[2];
    if (pipe(in) != 0 || pipe(from) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(in[0], STDIN_FILENO);
      dup2(from[1], STDOUT_FILENO);
      dup2(from[1], STDERR_FILENO);
      close(in[1]);
      close(from[0]);
      if (chdir(source_dir().c_str()) != 0) _exit(127);
      const std::string cache = std::string(SHADERGRADE_TEST_CACHE);
      execl(SHADERGRADE_BINARY, SHADERGRADE_BINARY, "check", "--watch", "--color", "never",
            "--images", "none", "--student", student.c_str(), "--out", out.c_str(), "--cache",
            cache.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(in[0]);
    close(from[1]);
    to_ = in[1];
    from_ = from[0];
  }
  ~Watch() {
    if (to_ >= 0) close(to_);
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (from_ >= 0) close(from_);
  }

  // Reads until the output since the last call holds `text` `times` times
  // (or 120 s pass); returns that output.
  std::string until(const std::string& text, int times = 1) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (occurrences(fresh_, text) < times && std::chrono::steady_clock::now() < deadline) {
      pollfd wait{from_, POLLIN, 0};
      if (poll(&wait, 1, 200) <= 0) continue;
      char buffer[4096];
      const ssize_t n = read(from_, buffer, sizeof buffer);
      if (n <= 0) break;
      fresh_.append(buffer, static_cast<std::size_t>(n));
    }
    std::string seen = fresh_;
    fresh_.clear();
    return seen;
  }

  void type(const std::string& line) {
    const std::string text = line + "\n";
    ASSERT_EQ(write(to_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }

  int exit_code() {
    close(to_);
    to_ = -1;
    int status = 0;
    waitpid(pid_, &status, 0);
    reaped_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int to_ = -1, from_ = -1;
  std::string fresh_;
};

const char* const kPrompt = "for saves; Enter: the full report, q Enter: quit";

TEST(CheckWatch, ChecksAgainTheTaskWhoseShaderIsSavedAndEndsOnQ) {
  TempDir dir;
  const fs::path student = dir.path() / "student";
  copy_shaders({reference1_dir()}, student);
  Watch watch(student, dir.path() / "out");

  const std::string first = watch.until(kPrompt);
  EXPECT_NE(first.find("total  40 / 40 points"), std::string::npos) << first;

  // Saved in place: only phong is checked again, and fails with its hint.
  const auto blinn = reference1_dir() / "mistakes/phong/blinn/phong.frag";
  fs::copy_file(blinn, student / "phong.frag", fs::copy_options::overwrite_existing);
  const std::string failed = watch.until(kPrompt);
  EXPECT_NE(failed.find("checked again: phong ("), std::string::npos) << failed;
  EXPECT_NE(failed.find("phong      FAIL"), std::string::npos) << failed;
  EXPECT_NE(failed.find("gouraud    PASS"), std::string::npos) << failed;
  EXPECT_NE(failed.find("total  30 / 40 points"), std::string::npos) << failed;

  // Enter: the full report of the last check, with the mistake's hint.
  watch.type("");
  const std::string full = watch.until(kPrompt);
  EXPECT_NE(full.find("Blinn-Phong half vector"), std::string::npos) << full;

  // A file no task reads changes nothing; an editor's save (written aside,
  // renamed over the file) is seen.
  std::ofstream(student / "notes.txt") << "to do\n";
  {
    std::ofstream(student / ".phong.frag.swp")
        << read_file(reference1_dir() / "phong.frag").value_or("");
  }
  fs::rename(student / ".phong.frag.swp", student / "phong.frag");
  const std::string fixed = watch.until(kPrompt);
  EXPECT_EQ(fixed.find("notes"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("checked again: phong ("), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("total  40 / 40 points"), std::string::npos) << fixed;

  watch.type("q");
  EXPECT_EQ(watch.exit_code(), 0);
}

// A repository checked out whole: the files are two folders down, and a
// save there is seen as a save of its task.
TEST(CheckWatch, SeesSavesInTheFolderBelowWhereTheFilesWereFound) {
  TempDir dir;
  const fs::path checkout = dir.path() / "shadergrade-main";
  const fs::path files = checkout / "student" / "sheet1";
  copy_shaders({reference1_dir()}, files);
  Watch watch(checkout, dir.path() / "out");
  const std::string first = watch.until(kPrompt);
  EXPECT_NE(first.find("total  40 / 40 points"), std::string::npos) << first;

  const auto blinn = reference1_dir() / "mistakes/phong/blinn/phong.frag";
  fs::copy_file(blinn, files / "phong.frag", fs::copy_options::overwrite_existing);
  const std::string failed = watch.until(kPrompt);
  EXPECT_NE(failed.find("checked again: phong ("), std::string::npos) << failed;
  EXPECT_NE(failed.find("phong      FAIL"), std::string::npos) << failed;
  EXPECT_NE(failed.find("total  30 / 40 points"), std::string::npos) << failed;

  watch.type("q");
  EXPECT_EQ(watch.exit_code(), 1);
}

TEST(CheckWatch, EndsWithTheLastVerdictWhenItsInputEnds) {
  TempDir dir;
  const fs::path student = dir.path() / "student";
  copy_shaders({reference1_dir(), reference1_dir() / "mistakes/gouraud/ambient-missing"}, student);
  Watch watch(student, dir.path() / "out");
  const std::string first = watch.until(kPrompt);
  EXPECT_NE(first.find("gouraud    FAIL"), std::string::npos) << first;
  EXPECT_EQ(watch.exit_code(), 1);
}

}  // namespace
}  // namespace sg::e2e
