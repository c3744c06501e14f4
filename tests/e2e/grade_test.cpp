// `shadergrade grade` on a generated batch: correct, mistaken, broken,
// missing, endless-loop, memory-hungry and crashing submissions, folders, a
// .tar.gz and a .zip, an LMS-style name; the gradebook's content, the
// resume after a killed run, and shards.
#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "e2e_support.hpp"
#include "shadergrade/batch.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) { return read_file(p).value_or(std::string()); }

// A .zip of the files of `from`, as the folder `inside`.
void zip_folder(const fs::path& from, const std::string& inside, const fs::path& zip) {
  archive* a = archive_write_new();
  ASSERT_EQ(archive_write_set_format_zip(a), ARCHIVE_OK);
  ASSERT_EQ(archive_write_open_filename(a, zip.c_str()), ARCHIVE_OK) << archive_error_string(a);
  for (const auto& file : fs::directory_iterator(from)) {
    const std::string data = read_text(file.path());
    archive_entry* entry = archive_entry_new();
    archive_entry_set_pathname(entry, (inside + "/" + file.path().filename().string()).c_str());
    archive_entry_set_filetype(entry, AE_IFREG);
    archive_entry_set_perm(entry, 0644);
    archive_entry_set_size(entry, static_cast<la_int64_t>(data.size()));
    ASSERT_EQ(archive_write_header(a, entry), ARCHIVE_OK) << archive_error_string(a);
    ASSERT_EQ(archive_write_data(a, data.data(), data.size()),
              static_cast<la_ssize_t>(data.size()));
    archive_entry_free(entry);
  }
  ASSERT_EQ(archive_write_close(a), ARCHIVE_OK);
  archive_write_free(a);
}

// The reference phong.frag with `statements` before its output.
std::string phong_with(const std::string& statements, const std::string& output) {
  std::string frag = read_text(reference1_dir() / "phong.frag");
  const std::string line = "    fragColor = vec4(color, 1.0);";
  frag.replace(frag.find(line), line.size(), statements + "    fragColor = " + output + ";");
  return frag;
}

// The batch every test grades.
void make_batch(const fs::path& dir) {
  const fs::path reference = reference1_dir();
  copy_shaders({reference}, dir / "alice");  // correct
  // bob: the phong shaders of a known mistake, packed as a .tar.gz of sheet1/.
  const fs::path bob = dir / ".bob-staging/sheet1";
  copy_shaders({reference}, bob);
  copy_shaders({reference / "mistakes/phong/not-renormalised"}, bob);
  ASSERT_EQ(std::system(("tar -czf '" + (dir / "bob.tar.gz").string() + "' -C '" +
                         (dir / ".bob-staging").string() + "' sheet1")
                            .c_str()),
            0);
  fs::remove_all(dir / ".bob-staging");
  copy_shaders({reference}, dir / "carol");  // gamma does not compile
  std::ofstream(dir / "carol/gamma.frag") << "#version 330 core\nvoid main() { oops }\n";
  fs::create_directories(dir / "dave");    // submitted nothing
  copy_shaders({reference}, dir / "eve");  // phong never ends
  std::ofstream(dir / "eve/phong.frag") << phong_with(
      "    float k = 0.0;\n"
      "    while (uShininess > 0.0) { k += 1.0; if (k < -1.0) break; }\n",
      "vec4(color + k, 1.0)");
  copy_shaders({reference}, dir / "Doe_Frank_fdoe_sheet1");  // an LMS download's name
  // heidi: an expression 30000 terms deep, which glslang accepts and Mesa's
  // compiler recurses on until its stack (8 MiB by default) overflows; the
  // harness refuses it before Mesa sees it.
  copy_shaders({reference}, dir / "heidi");
  std::string deep = "color.r";
  for (int i = 1; i < 30000; ++i) deep += "+color.r";
  std::ofstream(dir / "heidi/phong.frag")
      << phong_with("    float deep = " + deep + ";\n", "vec4(color + deep * 0.0, 1.0)");
  // ivan: correct, as a .zip of sheet1/.
  zip_folder(reference, "sheet1", dir / "ivan.zip");
}

// A time limit of 5 s keeps the endless loop's cost down.
std::string grade_args(const fs::path& submissions, const fs::path& out,
                       const std::string& extra = "", int time_limit = 5) {
  return "grade '" + submissions.string() + "' --public-only --jobs 2 --time-limit " +
         std::to_string(time_limit) + " --out '" + out.string() + "' " + extra;
}

class GradeCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    batch_ = new TempDir;
    out_ = new TempDir;
    make_batch(batch_->path());
    first_ = new CommandResult(run_shadergrade(grade_args(batch_->path(), out_->path())));
  }
  static void TearDownTestSuite() {
    delete first_;
    delete out_;
    delete batch_;
  }
  static TempDir* batch_;
  static TempDir* out_;
  static CommandResult* first_;
};
TempDir* GradeCommand::batch_ = nullptr;
TempDir* GradeCommand::out_ = nullptr;
CommandResult* GradeCommand::first_ = nullptr;

TEST_F(GradeCommand, GivesEveryStudentTheirVerdicts) {
  ASSERT_EQ(first_->exit_code, 0) << first_->output;
  const auto book = csv_rows_by_first_field(read_text(out_->path() / "gradebook.csv"));
  EXPECT_EQ(book.at("ID number"), "ID number,gouraud,phong,normalmap,gamma,total");
  EXPECT_EQ(book.at("alice"), "alice,10.00,10.00,10.00,10.00,40.00");
  EXPECT_EQ(book.at("fdoe"), "fdoe,10.00,10.00,10.00,10.00,40.00");
  EXPECT_EQ(book.at("carol"), "carol,10.00,10.00,10.00,0.00,30.00");
  EXPECT_EQ(book.at("dave"), "dave,0.00,0.00,0.00,0.00,0.00");
  EXPECT_EQ(book.at("eve"), "eve,10.00,0.00,10.00,10.00,30.00");
  EXPECT_EQ(book.at("heidi"), "heidi,10.00,0.00,10.00,10.00,30.00");
  EXPECT_EQ(book.at("ivan"), "ivan,10.00,10.00,10.00,10.00,40.00");
  ASSERT_EQ(book.count("bob"), 1u);
  EXPECT_EQ(book.at("bob").rfind("bob,10.00,", 0), 0u) << book.at("bob");
  EXPECT_EQ(book.size(), 9u);  // the header and eight students

  const std::string tasks = read_text(out_->path() / "tasks.csv");
  EXPECT_NE(tasks.find("eve,phong,timeout,0.00,10.00"), std::string::npos) << tasks;
  EXPECT_NE(tasks.find("carol,gamma,error,0.00,10.00"), std::string::npos) << tasks;
  EXPECT_NE(tasks.find("dave,phong,error"), std::string::npos) << tasks;
  EXPECT_NE(tasks.find(",not-renormalised,"), std::string::npos) << tasks;
  EXPECT_NE(tasks.find("heidi,phong,error,0.00,10.00"), std::string::npos) << tasks;
}

TEST_F(GradeCommand, LeavesAFolderPerStudentToHandBack) {
  for (const char* id : {"alice", "bob", "carol", "eve"}) {
    const fs::path dir = out_->path() / "students" / id;
    EXPECT_TRUE(fs::exists(dir / "results.json")) << id;
    EXPECT_TRUE(fs::exists(dir / "feedback.txt")) << id;
    EXPECT_TRUE(fs::exists(dir / "report.html")) << id;
    // The tutor's full result names hidden scenes: it stays out of the folder.
    EXPECT_FALSE(fs::exists(dir / "grades.json")) << id;
    EXPECT_TRUE(fs::exists(out_->path() / "grades" / (std::string(id) + ".json"))) << id;
  }
  // Both name the backend the children rendered with (auto: OSMesa where it works).
  auto results = nlohmann::json::parse(read_text(out_->path() / "students/alice/results.json"));
  auto grades = nlohmann::json::parse(read_text(out_->path() / "grades/alice.json"));
  for (const nlohmann::json& backend : {results["extra_data"]["backend"], grades["backend"]}) {
    EXPECT_TRUE(backend["name"] == "osmesa" || backend["name"] == "egl") << backend.dump();
    EXPECT_EQ(backend["driver_version"].get<std::string>().rfind("Mesa ", 0), 0u) << backend.dump();
  }
  EXPECT_TRUE(fs::exists(out_->path() / "students/bob/phong/knot-diff.png"));
  const std::string report = read_text(out_->path() / "students/bob/report.html");
  EXPECT_NE(report.find("Known mistake:</b> Your image matches a render where the interpolated"),
            std::string::npos);
  EXPECT_NE(read_text(out_->path() / "students/carol/feedback.txt").find("gamma.frag:2"),
            std::string::npos);
}

TEST_F(GradeCommand, WritesASummaryForTheTutor) {
  const std::string html = read_text(out_->path() / "summary.html");
  EXPECT_NE(html.find("8 submissions graded"), std::string::npos);
  EXPECT_NE(html.find("phong/not-renormalised"), std::string::npos) << html;
  EXPECT_NE(html.find("Slowest submissions"), std::string::npos);
}

TEST_F(GradeCommand, ARegradeWithDiffListsWhoMovedAndWhy) {
  // alice resubmits with a mistake in phong; everyone else is unchanged and
  // comes from the journal of the copied output.
  TempDir batch, out;
  fs::copy(batch_->path(), batch.path(), fs::copy_options::recursive);
  fs::copy(out_->path(), out.path(), fs::copy_options::recursive);
  copy_shaders({reference1_dir() / "mistakes/phong/light-reversed"}, batch.path() / "alice");
  CommandResult r = run_shadergrade(grade_args(batch.path(), out.path()) + " --diff '" +
                                    out_->path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("graded 1 submissions, 7 from the journal"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("1 students changed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("alice: 40.00 -> "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  phong: pass 10.00 -> fail"), std::string::npos) << r.output;
  EXPECT_NE(read_text(out.path() / "diff.txt").find("alice"), std::string::npos);
}

TEST_F(GradeCommand, ASecondRunTakesEveryResultFromTheJournal) {
  const std::string before = read_text(out_->path() / "gradebook.csv");
  CommandResult again = run_shadergrade(grade_args(batch_->path(), out_->path()));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("graded 0 submissions, 8 from the journal"), std::string::npos)
      << again.output;
  EXPECT_EQ(read_text(out_->path() / "gradebook.csv"), before);
}

TEST_F(GradeCommand, AKilledRunResumesToTheSameGradebook) {
  TempDir out;
  // Killed (SIGKILL, its whole process group) part-way through the batch.
  std::vector<std::string> argv = {SHADERGRADE_BINARY, "grade",  batch_->path().string(),
                                   "--public-only",    "--jobs", "2",
                                   "--time-limit",     "5",      "--out",
                                   out.path().string()};
  ChildLimits limits;
  limits.wall_seconds = 4;
  const ChildOutcome killed = run_child(argv, limits);
  ASSERT_TRUE(killed.killed_for_time) << killed.output;
  CommandResult resumed = run_shadergrade(grade_args(batch_->path(), out.path()));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(out.path() / "gradebook.csv"), read_text(out_->path() / "gradebook.csv"));
  EXPECT_EQ(read_text(out.path() / "tasks.csv"), read_text(out_->path() / "tasks.csv"));
}

TEST_F(GradeCommand, ShardsTogetherGradeEveryoneOnceAndMergeToOneRun) {
  TempDir one, two;
  ASSERT_EQ(run_shadergrade(grade_args(batch_->path(), one.path(), "--shard 1/2")).exit_code, 0);
  ASSERT_EQ(run_shadergrade(grade_args(batch_->path(), two.path(), "--shard 2/2")).exit_code, 0);
  auto a = csv_rows_by_first_field(read_text(one.path() / "gradebook.csv"));
  auto b = csv_rows_by_first_field(read_text(two.path() / "gradebook.csv"));
  const auto all = csv_rows_by_first_field(read_text(out_->path() / "gradebook.csv"));
  EXPECT_EQ(a.size() + b.size(), all.size() + 1);  // both have a header
  for (const auto& [id, row] : all) {
    const bool in_a = a.count(id) > 0, in_b = b.count(id) > 0;
    if (id == "ID number") continue;
    EXPECT_NE(in_a, in_b) << id;
    EXPECT_EQ(in_a ? a.at(id) : b.at(id), row);
  }
  TempDir merged;
  CommandResult merge =
      run_shadergrade("merge '" + one.path().string() + "' '" + two.path().string() +
                      "' --public-only --out '" + merged.path().string() + "'");
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_EQ(read_text(merged.path() / "gradebook.csv"), read_text(out_->path() / "gradebook.csv"));
  EXPECT_EQ(read_text(merged.path() / "tasks.csv"), read_text(out_->path() / "tasks.csv"));
}

// A shader that would need more memory than a child may have (LLVM needs
// gigabytes to compile this array) is refused at validation, so that its
// verdict and message are the same on every machine and under any memory
// limit; the rest of the batch is graded.
TEST(GradeCommandLimits, AShaderThatWouldExhaustMemoryIsAnErrorAndTheOthersAreGraded) {
  TempDir batch;
  copy_shaders({reference1_dir()}, batch.path() / "judy");
  copy_shaders({reference1_dir()}, batch.path() / "grace");
  std::ofstream(batch.path() / "grace/phong.frag") << phong_with(
      "    float big[20000000];\n"
      "    for (int i = 0; i < 3; ++i) big[i * 7919 + int(gl_FragCoord.x)] = color.r;\n",
      "vec4(color + big[int(gl_FragCoord.y)], 1.0)");
  for (const char* limit : {"--memory-limit 1024", "--memory-limit 4096"}) {
    TempDir run_out;
    CommandResult r = run_shadergrade(grade_args(batch.path(), run_out.path(), limit, 60));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto book = csv_rows_by_first_field(read_text(run_out.path() / "gradebook.csv"));
    EXPECT_EQ(book.at("judy"), "judy,10.00,10.00,10.00,10.00,40.00") << limit;
    EXPECT_EQ(book.at("grace"), "grace,10.00,0.00,10.00,10.00,30.00") << limit;
    const std::string tasks = read_text(run_out.path() / "tasks.csv");
    EXPECT_NE(tasks.find("grace,phong,error,0.00,10.00,"), std::string::npos) << tasks;
    EXPECT_NE(tasks.find("'big' is a large array: 20000000 values"), std::string::npos)
        << limit << "\n"
        << tasks;
  }
}

}  // namespace
}  // namespace sg::e2e
