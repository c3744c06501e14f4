// Grades a generated course with `shadergrade grade --jobs 2` and reports
// submissions per second, the peak memory of a worker (one child process)
// and the share of the children's time spent in Mesa (compiling and
// rendering) against the harness (validation, references, FLIP,
// diagnosis). Not a test.
//
//   build/bin/grade_bench [submissions=200] [jobs=2] [--public-only] [--layouts]
//
// The course: 60% correct submissions (the reference solutions), 30% with a
// known mistake in one task, 10% with a task that does not compile; half of
// them folders, a quarter .zip-less .tar.gz archives, a quarter folders
// named like an LMS download. With --layouts, five in six also carry one of
// the habits real uploads have, in turn: a Windows editor's BOM and CR LF
// line endings, names in another case, a trailing .txt, the .vs/.fs
// extensions, or the files inside a downloaded repository's
// shadergrade-main/student/sheet1/.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shadergrade/batch.hpp"
#include "shadergrade/files.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = SHADERGRADE_SOURCE_DIR;

void copy_shaders(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(from)) {
    if (e.is_regular_file()) {
      fs::copy_file(e.path(), to / e.path().filename(), fs::copy_options::overwrite_existing);
    }
  }
}

enum class Habit { bom_and_crlf, other_case, txt_suffix, vs_fs, repository, none };

// Rewrites the shaders in `folder` as the habit leaves them.
void apply_habit(const fs::path& folder, Habit habit) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
  for (const fs::path& file : files) {
    std::string name = file.filename().string();
    const std::string stem = file.stem().string(), ext = file.extension().string();
    switch (habit) {
      case Habit::bom_and_crlf: {
        std::string text = *sg::read_file(file), out = "\xEF\xBB\xBF";
        for (char c : text) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
        std::ofstream(file, std::ios::binary) << out;
        continue;
      }
      case Habit::other_case:
        name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
        break;
      case Habit::txt_suffix:
        name += ".txt";
        break;
      case Habit::vs_fs:
        if (ext == ".vert") name = stem + ".vs";
        if (ext == ".frag") name = stem + ".fs";
        break;
      default:
        continue;
    }
    fs::rename(file, folder / name);
  }
}

void make_course(const fs::path& dir, int count, bool layouts) {
  const fs::path reference = kSource / "reference/sheet1";
  const char* mistakes[] = {"phong/not-renormalised",  "gouraud/blinn",
                            "normalmap/green-flipped", "gamma/no-encode",
                            "phong/light-reversed",    "gamma/kd-decoded"};
  for (int i = 0; i < count; ++i) {
    char id[32];
    std::snprintf(id, sizeof id, "s%04d", i);
    const bool lms = i % 4 == 3, archive = i % 4 == 2;
    const std::string name = lms ? std::string("Student_") + id + "_" + id + "_sheet1" : id;
    const Habit habit = layouts ? static_cast<Habit>(i % 6) : Habit::none;
    const fs::path top = archive ? dir / ".staging" / id / "sheet1" : dir / name;
    const fs::path folder =
        habit == Habit::repository ? top / "shadergrade-main" / "student" / "sheet1" : top;
    copy_shaders(reference, folder);
    if (i % 10 >= 6 && i % 10 <= 8) {
      copy_shaders(reference / "mistakes" / mistakes[i % 6], folder);
    } else if (i % 10 == 9) {
      std::ofstream(folder / "gamma.frag") << "#version 330 core\nvoid main() { oops }\n";
    }
    apply_habit(folder, habit);
    if (archive) {
      const std::string cmd = "tar -czf '" + (dir / (name + ".tar.gz")).string() + "' -C '" +
                              (dir / ".staging" / id).string() + "' sheet1";
      if (std::system(cmd.c_str()) != 0) std::exit(2);
    }
  }
  fs::remove_all(dir / ".staging");
}

int correct_submissions(int count) {
  int correct = 0;
  for (int i = 0; i < count; ++i) correct += i % 10 < 6;
  return correct;
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 200;
  const int jobs = argc > 2 ? std::atoi(argv[2]) : 2;
  bool public_only = false, layouts = false;
  for (int i = 3; i < argc; ++i) {
    public_only = public_only || std::string(argv[i]) == "--public-only";
    layouts = layouts || std::string(argv[i]) == "--layouts";
  }
  const fs::path root =
      fs::temp_directory_path() / ("shadergrade-grade-bench-" + std::to_string(getpid()));
  make_course(root / "submissions", count, layouts);
  const fs::path binary = fs::read_symlink("/proc/self/exe").parent_path() / "shadergrade";

  std::vector<std::string> args = {
      binary.string(),      "grade", (root / "submissions").string(), "--jobs",
      std::to_string(jobs), "--out", (root / "grades").string()};
  if (public_only) args.push_back("--public-only");
  fs::current_path(kSource);  // grading/sheet1.toml is found from the repository root
  sg::ChildLimits limits;
  limits.wall_seconds = 3600;
  const sg::ChildOutcome run = sg::run_child(args, limits);
  if (run.exit_code != 0) {
    std::fprintf(stderr, "grade failed (%d):\n%s\n", run.exit_code, run.output.c_str());
    return 1;
  }

  // The workers' figures, from the journal and the children's grades.json.
  long peak_rss = 0;
  double mesa = 0, harness = 0, setup = 0;
  std::ifstream journal(root / "grades/journal.jsonl");
  std::string line;
  int graded = 0, full_marks = 0;
  while (std::getline(journal, line)) {
    auto j = nlohmann::json::parse(line)["grade"];
    peak_rss = std::max(peak_rss, j.value("max_rss_kb", 0L));
    ++graded;
    double points = 0, max_points = 0;
    for (const auto& t : j.value("tasks", nlohmann::json::array())) {
      points += t.value("points", 0.0);
      max_points += t.value("max_points", 0.0);
    }
    if (max_points > 0 && points >= max_points) ++full_marks;
    auto text = sg::read_file(root / "grades/grades" / (j.value("id", "") + ".json"));
    if (!text) continue;
    auto g = nlohmann::json::parse(*text, nullptr, false);
    if (g.is_discarded() || !g.contains("times")) continue;
    const auto& t = g["times"];
    mesa += t.value("compile", 0.0) + t.value("render", 0.0);
    harness += t.value("validate", 0.0) + t.value("reference", 0.0) + t.value("compare", 0.0) +
               t.value("diagnose", 0.0);
    setup += t.value("setup", 0.0);
  }
  const double in_children = mesa + harness + setup;
  std::printf("%d submissions (%s scenes%s), --jobs %d: %.1f s, %.2f submissions per second\n",
              graded, public_only ? "public" : "public and hidden",
              layouts ? ", real-world layouts" : "", jobs, run.seconds, graded / run.seconds);
  std::printf("full marks: %d of %d (the course's correct submissions: %d)\n", full_marks,
              graded, correct_submissions(count));
  std::printf(
      "peak memory of one worker: %.0f MiB (max RSS of a check, counting the pages it shares "
      "with its server)\n",
      peak_rss / 1024.0);
  std::printf(
      "time inside the children's grading: Mesa (compile + render) %.0f%%, harness (validate, "
      "references, FLIP, diagnosis) %.0f%%, GL context setup %.0f%%\n",
      100 * mesa / in_children, 100 * harness / in_children, 100 * setup / in_children);
  std::printf(
      "(the rest of the workers' time is unpacking and hashing submissions, forking the "
      "checks from the prepared server, and writing images, reports and results: %.1f s of "
      "%.1f s)\n",
      run.seconds * jobs - in_children, run.seconds * jobs);
  fs::remove_all(root);
  return 0;
}
