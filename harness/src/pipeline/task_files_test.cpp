// Finding a task's files where students put them, and what their editors
// leave in them: the names and folders matched, and a corpus of real-world
// layouts graded above the fake backend, each with its verdict, points and
// the warning the student reads.
#include "shadergrade/task_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "shadergrade/lang.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/render.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

TEST(MatchTaskFile, NamesStudentsAndToolsGive) {
  EXPECT_EQ(match_task_file("phong.frag", "phong.frag"), NameMatch::exact);
  EXPECT_EQ(match_task_file("Phong.frag", "phong.frag"), NameMatch::other_case);
  EXPECT_EQ(match_task_file("PHONG.FRAG", "phong.frag"), NameMatch::other_case);
  EXPECT_EQ(match_task_file("phong.frag.txt", "phong.frag"), NameMatch::txt_suffix);
  EXPECT_EQ(match_task_file("Phong.frag.TXT", "phong.frag"), NameMatch::txt_suffix);
  EXPECT_EQ(match_task_file("phong.fs", "phong.frag"), NameMatch::alternative);
  EXPECT_EQ(match_task_file("phong.fsh", "phong.frag"), NameMatch::alternative);
  EXPECT_EQ(match_task_file("phong.frag.glsl", "phong.frag"), NameMatch::alternative);
  EXPECT_EQ(match_task_file("Phong.VS", "phong.vert"), NameMatch::alternative);
  EXPECT_EQ(match_task_file("phong.vsh.txt", "phong.vert"), NameMatch::alternative);
  EXPECT_EQ(match_task_file("phong.vert.glsl", "phong.vert"), NameMatch::alternative);
  // Another task's file, the other stage, or a mere likeness is no match.
  EXPECT_FALSE(match_task_file("gouraud.frag", "phong.frag"));
  EXPECT_FALSE(match_task_file("phong.vs", "phong.frag"));
  EXPECT_FALSE(match_task_file("phong.frag.bak", "phong.frag"));
  EXPECT_FALSE(match_task_file("myphong.frag", "phong.frag"));
  EXPECT_FALSE(match_task_file("phong.txt", "phong.frag"));
  EXPECT_FALSE(match_task_file("phong.glsl", "phong.frag"));
}

TEST(NormaliseEditorHabits, BomAndLineEndingsGoAndLinesStay) {
  std::string text = "\xEF\xBB\xBF#version 330 core\r\nvoid main()\r{\r\n}\n";
  const EditorHabits habits = normalise_editor_habits(text);
  EXPECT_TRUE(habits.bom);
  EXPECT_EQ(habits.crlf, 2);
  EXPECT_EQ(habits.lone_cr, 1);
  EXPECT_EQ(text, "#version 330 core\nvoid main()\n{\n}\n");

  std::string plain = "#version 330 core\nvoid main() {}\n";
  const EditorHabits none = normalise_editor_habits(plain);
  EXPECT_FALSE(none.bom || none.any_line_endings());
  EXPECT_EQ(plain, "#version 330 core\nvoid main() {}\n");
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

class TempFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sg-task-files-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

using FindTaskFiles = TempFolder;

TEST_F(FindTaskFiles, TheSheetsLayoutIsTheOnePlace) {
  write(dir_ / "phong.vert", "v");
  write(dir_ / "phong.frag", "f");
  write(dir_ / "copy/phong.vert", "v");
  write(dir_ / "copy/phong.frag", "f");
  const auto places = find_task_files(dir_, "phong.vert", "phong.frag", "sheet1");
  ASSERT_EQ(places.size(), 1u);
  EXPECT_TRUE(places[0].relative.empty());
  EXPECT_EQ(places[0].fragment->match, NameMatch::exact);
}

TEST_F(FindTaskFiles, AnExactNameWinsInAFolderAndFoldersAreRankedByMatch) {
  write(dir_ / "a/Phong.vert", "v");
  write(dir_ / "a/phong.frag.txt", "f");
  write(dir_ / "b/phong.vert", "v");
  write(dir_ / "b/phong.frag", "f");
  write(dir_ / "b/Phong.frag", "f");
  write(dir_ / "c/phong.frag", "f");  // no vertex shader beside it
  const auto places = find_task_files(dir_, "phong.vert", "phong.frag", "sheet1");
  ASSERT_EQ(places.size(), 3u);
  EXPECT_EQ(places[0].relative, "b");
  EXPECT_EQ(places[0].fragment->path.filename(), "phong.frag");
  EXPECT_EQ(places[1].relative, "a");
  EXPECT_EQ(places[1].vertex->match, NameMatch::other_case);
  EXPECT_EQ(places[1].fragment->match, NameMatch::txt_suffix);
  EXPECT_EQ(places[2].relative, "c");
  EXPECT_FALSE(places[2].complete());
}

TEST_F(FindTaskFiles, TheRepositorysStudentFolderComesBeforeOthers) {
  for (const char* folder :
       {"course-main/reference/sheet1", "course-main/student/sheet1", "course-main/exercises/x"}) {
    write(dir_ / folder / "phong.vert", "v");
    write(dir_ / folder / "phong.frag", "f");
  }
  write(dir_ / "course-main/.git/phong.vert", "v");
  write(dir_ / "course-main/.git/phong.frag", "f");
  write(dir_ / "__MACOSX/phong.vert", "v");
  write(dir_ / "__MACOSX/phong.frag", "f");
  const auto places = find_task_files(dir_, "phong.vert", "phong.frag", "sheet1");
  ASSERT_EQ(places.size(), 3u);
  EXPECT_EQ(places[0].relative, "course-main/student/sheet1");
  EXPECT_TRUE(places[0].sheet_folder);
}

TEST_F(FindTaskFiles, DepthAndEntriesAreBounded) {
  fs::path deep = dir_;
  for (int i = 0; i < 8; ++i) deep /= "d";
  write(deep / "phong.vert", "v");
  write(deep / "phong.frag", "f");
  EXPECT_TRUE(find_task_files(dir_, "phong.vert", "phong.frag", "sheet1").empty());
  TaskFileSearch far;
  far.max_depth = 10;
  EXPECT_EQ(find_task_files(dir_, "phong.vert", "phong.frag", "sheet1", far).size(), 1u);
}

TEST_F(FindTaskFiles, LinksToFoldersAreNotEntered) {
  write(dir_ / "outside/phong.vert", "v");
  write(dir_ / "outside/phong.frag", "f");
  fs::create_directories(dir_ / "submission");
  fs::create_directory_symlink(dir_ / "outside", dir_ / "submission/link");
  EXPECT_TRUE(find_task_files(dir_ / "submission", "phong.vert", "phong.frag", "s").empty());
}

// --- the corpus: layouts graded above the fake backend ----------------------

const char* kSheet = R"([sheet]
id = "fake"
version = "1"
reference = "reference"

[interface]
attributes = [{ name = "aPos", type = "vec3", location = 0, semantic = "position" }]
outputs = [{ name = "outColor", type = "vec4", location = 0 }]
uniforms = [
  { name = "uMVP",  type = "mat4", source = "model_view_projection" },
  { name = "uTint", type = "vec3", source = "tint" },
]

[scene.a]
mesh = { kind = "cube" }
tint = [0.2, 0.3, 0.4]
resolution = [32, 32]

[[task]]
id = "t"
vertex = "t.vert"
fragment = "t.frag"
scenes = ["a"]
)";

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uMVP;
void main() { gl_Position = uMVP * vec4(aPos, 1.0); }
)";

const std::string kFragment =
    "#version 330 core\nuniform vec3 uTint;\nout vec4 outColor;\n"
    "void main() { outColor = vec4(uTint, 1.0); }\n";
// Compiles, and draws another colour.
const std::string kOtherFragment =
    "#version 330 core\nuniform vec3 uTint;\nout vec4 outColor;\n"
    "void main() { outColor = vec4(uTint.bgr, 1.0); }\n";
// Does not compile: the error is on line 4.
const std::string kBrokenFragment =
    "#version 330 core\nuniform vec3 uTint;\nout vec4 outColor;\n"
    "void main() { outColor = vec4(uTint, 1.0) }\n";

std::string windows(std::string text) {
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 2)) {
    text.insert(at, "\r");
  }
  return "\xEF\xBB\xBF" + text;
}

class Layouts : public TempFolder {
 protected:
  void SetUp() override {
    TempFolder::SetUp();
    write(dir_ / "reference/t.vert", kVertex);
    write(dir_ / "reference/t.frag", kFragment);
  }

  // Grades the submission folder `sub` with the sheet and `extra` added
  // to it (a [submission] table).
  TaskResult grade(const std::string& extra = "") {
    write(dir_ / "sheet.toml", std::string(kSheet) + extra);
    auto sheet = load_sheet(dir_);
    EXPECT_TRUE(sheet.ok()) << sheet.diagnostics().to_string();
    if (!sheet) return {};
    Grader grader(sheet.value(), {});
    grader.use_backend(make_fake_backend(std::make_shared<FakeBackendCounts>()));
    return grader.run_task(grader.sheet().tasks[0], dir_ / "sub");
  }

  fs::path sub() const { return dir_ / "sub"; }
};

// The one diagnostic of `key`, or a failure naming what there was.
Diagnostic with_key(const TaskResult& r, const std::string& key) {
  for (const Diagnostic& d : r.diagnostics) {
    if (d.key == key) return d;
  }
  ADD_FAILURE() << "no " << key << " in:\n" << r.diagnostics.to_string();
  return {};
}

bool has_key(const TaskResult& r, const std::string& key) {
  for (const Diagnostic& d : r.diagnostics) {
    if (d.key == key) return true;
  }
  return false;
}

TEST_F(Layouts, TheSheetsOwnLayoutIsGradedWithoutAWord) {
  write(sub() / "t.vert", kVertex);
  write(sub() / "t.frag", kFragment);
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::pass) << r.diagnostics.to_string();
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.to_string();
  EXPECT_TRUE(r.submission_notes.empty());
}

TEST_F(Layouts, AWindowsEditorsBomAndCrlfAreGradedWithAWarning) {
  write(sub() / "t.vert", windows(kVertex));
  write(sub() / "t.frag", windows(kFragment));
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::pass) << r.diagnostics.to_string();
  EXPECT_EQ(r.points, 10);
  const Diagnostic bom = with_key(r, "files.bom");
  EXPECT_EQ(bom.severity, Severity::warning);
  EXPECT_NE(bom.file.find("t.vert"), std::string::npos);
  EXPECT_EQ(with_key(r, "files.crlf").severity, Severity::warning);
  EXPECT_FALSE(r.diagnostics.has_errors());
  EXPECT_NE(std::find(r.submission_notes.begin(), r.submission_notes.end(), "BOM in t.frag"),
            r.submission_notes.end());
}

TEST_F(Layouts, AnErrorInAWindowsFileIsAtItsOwnLine) {
  write(sub() / "t.vert", windows(kVertex));
  write(sub() / "t.frag", windows(kBrokenFragment));
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::error);
  bool at_line_4 = false;
  for (const Diagnostic& d : r.diagnostics) {
    if (d.severity == Severity::error && d.file.ends_with("t.frag")) at_line_4 |= d.line == 4;
  }
  EXPECT_TRUE(at_line_4) << r.diagnostics.to_string();
}

TEST_F(Layouts, RenamedFilesAreGradedWithAWarningNamingTheRename) {
  for (const auto& [vertex, fragment] : {std::pair{"T.vert", "T.frag"},
                                         {"t.vert.txt", "t.frag.txt"},
                                         {"t.vs", "t.fs"},
                                         {"t.vsh", "t.fsh"},
                                         {"t.vert.glsl", "t.frag.glsl"}}) {
    fs::remove_all(sub());
    write(sub() / vertex, kVertex);
    write(sub() / fragment, kFragment);
    const TaskResult r = grade();
    EXPECT_EQ(r.verdict, Verdict::pass) << fragment << ": " << r.diagnostics.to_string();
    const Diagnostic d = with_key(r, "files.renamed");
    EXPECT_NE(d.message.find(std::string("'") + vertex + "'"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("'t.vert'"), std::string::npos) << d.message;
    EXPECT_EQ(r.submission_notes.size(), 2u) << fragment;
  }
}

TEST_F(Layouts, ADownloadedRepositoryIsGradedFromItsStudentFolder) {
  write(sub() / "course-main/README.md", "# course");
  write(sub() / "course-main/student/fake/t.vert", kVertex);
  write(sub() / "course-main/student/fake/t.frag", kFragment);
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::pass) << r.diagnostics.to_string();
  EXPECT_NE(with_key(r, "files.in_folder").message.find("course-main/student/fake/"),
            std::string::npos);
}

TEST_F(Layouts, OfTwoPlacesTheOneThatCompilesIsGradedAndBothAreNamed) {
  write(sub() / "a/t.vert", kVertex);
  write(sub() / "a/t.frag", kBrokenFragment);
  write(sub() / "b/t.vert", kVertex);
  write(sub() / "b/t.frag", kFragment);
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::pass) << r.diagnostics.to_string();
  const Diagnostic d = with_key(r, "files.places_one_compiles");
  EXPECT_NE(d.message.find("\"a/\" and \"b/\""), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("'b/'"), std::string::npos) << d.message;
  ASSERT_FALSE(r.submission_notes.empty());
  EXPECT_NE(r.submission_notes[0].find("b/ graded"), std::string::npos);
}

TEST_F(Layouts, TwoPlacesThatBothCompileAskTheStudentWhichIsMeant) {
  write(sub() / "a/t.vert", kVertex);
  write(sub() / "a/t.frag", kFragment);
  write(sub() / "b/t.vert", kVertex);
  write(sub() / "b/t.frag", kOtherFragment);
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::pass) << r.diagnostics.to_string();
  EXPECT_NE(with_key(r, "files.places_all_compile").message.find("which do you mean?"),
            std::string::npos);
  ASSERT_FALSE(r.submission_notes.empty());
  EXPECT_NE(r.submission_notes[0].find("student asked"), std::string::npos);
}

TEST_F(Layouts, TheSameFilesInTwoPlacesAreNoQuestion) {
  for (const char* folder : {"a", "b"}) {
    write(sub() / folder / "t.vert", kVertex);
    write(sub() / folder / "t.frag", kFragment);
  }
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::pass);
  EXPECT_TRUE(has_key(r, "files.places_same")) << r.diagnostics.to_string();
  EXPECT_FALSE(has_key(r, "files.places_all_compile"));
}

TEST_F(Layouts, HalfATaskElsewhereIsNamedInTheError) {
  write(sub() / "t.vert", kVertex);
  write(sub() / "shaders/t.frag", kFragment);
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::error);
  const Diagnostic d = with_key(r, "files.incomplete");
  EXPECT_EQ(d.severity, Severity::error);
  EXPECT_NE(d.message.find("'t.frag'"), std::string::npos) << d.message;
}

TEST_F(Layouts, AFileMissingAtTheTopIsNamedAsBefore) {
  write(sub() / "t.vert", kVertex);
  const TaskResult r = grade();
  EXPECT_EQ(r.verdict, Verdict::error);
  ASSERT_EQ(r.diagnostics.size(), 1u) << r.diagnostics.to_string();
  EXPECT_NE(r.diagnostics.items()[0].message.find("file not found"), std::string::npos);
  EXPECT_TRUE(r.diagnostics.items()[0].file.ends_with("t.frag"));
}

TEST_F(Layouts, TheSheetDecidesWhatAHabitCosts) {
  write(sub() / "t.vert", windows(kVertex));
  write(sub() / "T.frag", kFragment);

  const TaskResult deducted =
      grade("\n[submission]\nbom = \"deduct\"\nbom_deduction = 2.5\nfile_names = \"accept\"\n");
  EXPECT_EQ(deducted.verdict, Verdict::pass) << deducted.diagnostics.to_string();
  EXPECT_DOUBLE_EQ(deducted.points, 7.5);
  EXPECT_NE(with_key(deducted, "submission.deducted").message.find("2.5 of the 10 points"),
            std::string::npos);
  EXPECT_FALSE(has_key(deducted, "files.renamed"));  // accepted without a word
  EXPECT_TRUE(has_key(deducted, "files.crlf"));      // the default: a warning

  const TaskResult refused = grade("\n[submission]\nline_endings = \"refuse\"\n");
  EXPECT_EQ(refused.verdict, Verdict::error);
  EXPECT_EQ(refused.points, 0);
  const Diagnostic refusal = with_key(refused, "submission.refused");
  EXPECT_EQ(refusal.severity, Severity::error);
  EXPECT_TRUE(refusal.file.ends_with("t.vert")) << refusal.file;
  EXPECT_NE(refusal.message.find("does not accept Windows (CR LF) or old Mac (CR) line endings"),
            std::string::npos)
      << refusal.message;
  EXPECT_FALSE(has_key(refused, "files.crlf"));  // its "it is graded" would not hold
  // Worded again in German from its slots, as a German report does.
  EXPECT_NE(lang::in_language(refusal, "de").message.find("nimmt Windows- (CR LF)"),
            std::string::npos)
      << lang::in_language(refusal, "de").message;

  const TaskResult renamed = grade("\n[submission]\nfile_names = \"refuse\"\n");
  EXPECT_EQ(renamed.verdict, Verdict::error);
  EXPECT_NE(with_key(renamed, "submission.refused")
                .message.find("does not accept 'T.frag' for 't.frag', so task 't' is not graded: "
                              "rename it to 't.frag' and submit again"),
            std::string::npos);
}

}  // namespace
}  // namespace sg
