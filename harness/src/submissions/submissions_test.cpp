#include "shadergrade/submissions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>

#include "crafted_archive.hpp"
#include "shadergrade/files.hpp"
#include "temp_dir.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

using test_support::TempDir;

void write(const fs::path& file, std::string_view bytes) {
  ASSERT_TRUE(write_file_atomically(file, {bytes}).empty()) << file;
}

using Entry = test_support::ArchiveEntry;
Entry file(std::string name, std::string data) {
  return {Entry::Type::file, std::move(name), std::move(data)};
}
Entry folder(std::string name) { return {Entry::Type::folder, std::move(name), ""}; }

// Appending rather than `"f" + std::to_string(i)`, which trips GCC 12's false
// -Wrestrict warning (GCC bug 105329) and so would fail a -Werror build.
std::string numbered(std::string prefix, int i) {
  prefix += std::to_string(i);
  return prefix;
}

void write_archive(const fs::path& path, Submission::Kind kind, const std::vector<Entry>& entries) {
  test_support::write_archive(path,
                              kind == Submission::Kind::zip ? test_support::ArchiveFormat::zip
                                                            : test_support::ArchiveFormat::tar_gz,
                              entries);
}

Submission archive_submission(const fs::path& dir, const std::string& name,
                              const std::vector<Entry>& entries) {
  const Submission::Kind kind =
      name.ends_with(".zip") ? Submission::Kind::zip : Submission::Kind::tar_gz;
  const fs::path path = dir / name;
  write_archive(path, kind, entries);
  return {submission_id(name), path, kind, name};
}

std::vector<std::string> listing(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    out.push_back(e.path().lexically_relative(root).generic_string() +
                  (e.is_directory() ? "/" : ""));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------------------
// The id rule.

TEST(SubmissionId, PlainNamesAreTheIdWithoutTheArchiveExtension) {
  EXPECT_EQ(submission_id("jdoe42"), "jdoe42");
  EXPECT_EQ(submission_id("jdoe42.zip"), "jdoe42");
  EXPECT_EQ(submission_id("jdoe42.tar.gz"), "jdoe42");
  EXPECT_EQ(submission_id("jdoe42.tgz"), "jdoe42");
  EXPECT_EQ(submission_id("JDOE42.ZIP"), "JDOE42");
  EXPECT_EQ(submission_id("jdoe42.Tar.Gz"), "jdoe42");
  EXPECT_EQ(submission_id("s1234567"), "s1234567");
  EXPECT_EQ(submission_id("jane.doe@uni.example"), "jane.doe@uni.example");
  EXPECT_EQ(submission_id("jane-doe"), "jane-doe");
  EXPECT_EQ(submission_id("jane_doe"), "jane_doe");  // two fields: not the login pattern
  EXPECT_EQ(submission_id("jane_doe.zip"), "jane_doe");
}

TEST(SubmissionId, OnlyTheArchiveExtensionsAreStripped) {
  EXPECT_EQ(submission_id("jdoe.tar"), "jdoe.tar");
  EXPECT_EQ(submission_id("jdoe.gz"), "jdoe.gz");
  EXPECT_EQ(submission_id("jdoe.rar"), "jdoe.rar");
  EXPECT_EQ(submission_id("jdoe.zip.bak"), "jdoe.zip.bak");
  EXPECT_EQ(submission_id("jdoe.zip.zip"), "jdoe.zip");  // once only
  EXPECT_EQ(submission_id("sheet1.frag"), "sheet1.frag");
}

TEST(SubmissionId, MoodleBulkDownloadNamesGiveTheParticipantNumber) {
  EXPECT_EQ(submission_id("Jane Doe_12345_assignsubmission_file_"), "12345");
  EXPECT_EQ(submission_id("Jane Doe_12345_assignsubmission_onlinetext_"), "12345");
  EXPECT_EQ(submission_id("Jane Doe_12345_assignsubmission_file_sheet1.zip"), "12345");
  EXPECT_EQ(submission_id("Jane Doe_12345_assignsubmission_file_my_sheet_1.tar.gz"), "12345");
  EXPECT_EQ(submission_id("Jürgen Müller-Lüdenscheidt_7_assignsubmission_file_"), "7");
  EXPECT_EQ(submission_id("Anne_Marie Smith_555_assignsubmission_file_"), "555");
  EXPECT_EQ(submission_id("12345_assignsubmission_file_"), "12345");
}

TEST(SubmissionId, AMoodleMarkerWithoutANumberFallsBackToTheOtherRules) {
  // "assignsubmission" is then simply the third field.
  EXPECT_EQ(submission_id("Jane Doe_x12_assignsubmission_file_"), "assignsubmission");
  EXPECT_EQ(submission_id("Jane Doe__assignsubmission_file_"), "assignsubmission");
}

TEST(SubmissionId, LastnameFirstnameLoginGivesTheLogin) {
  EXPECT_EQ(submission_id("Doe_Jane_jdoe42"), "jdoe42");
  EXPECT_EQ(submission_id("Doe_Jane_jdoe42_sheet1"), "jdoe42");
  EXPECT_EQ(submission_id("Doe_Jane_jdoe42_sheet1_attempt_2.zip"), "jdoe42");
  EXPECT_EQ(submission_id("Doe_Jane_jdoe42.tgz"), "jdoe42");
  EXPECT_EQ(submission_id("van der Berg_Anna_avdberg"), "avdberg");
  EXPECT_EQ(submission_id("Doe_Jane_jane.doe@uni.example_1"), "jane.doe@uni.example");
  EXPECT_EQ(submission_id("a_b_c"), "c");
}

TEST(SubmissionId, AnEmptyThirdFieldFallsBackToTheWholeName) {
  EXPECT_EQ(submission_id("Doe_Jane__x"), "Doe_Jane__x");
  EXPECT_EQ(submission_id("Doe_Jane_"), "Doe_Jane_");
  EXPECT_EQ(submission_id("a__"), "a__");
}

TEST(SubmissionId, UnsafeCharactersBecomeDashes) {
  EXPECT_EQ(submission_id("jane doe"), "jane-doe");
  EXPECT_EQ(submission_id("jane/doe"), "jane-doe");
  EXPECT_EQ(submission_id("jane\\doe"), "jane-doe");
  EXPECT_EQ(submission_id("a:b*c?d\"e<f>g|h"), "a-b-c-d-e-f-g-h");
  EXPECT_EQ(submission_id("tab\there"), "tab-here");
  EXPECT_EQ(submission_id("$(rm -rf ~)"), "--rm--rf---");
  // One dash per UTF-8 character, not per byte.
  EXPECT_EQ(submission_id("Müller"), "M-ller");
  EXPECT_EQ(submission_id("Jürgen_Müller_jmüller"), "jm-ller");
  EXPECT_EQ(submission_id("日本"), "--");
  EXPECT_EQ(submission_id("🙂x"), "-x");
  // Broken UTF-8 still gives something safe.
  EXPECT_EQ(submission_id(std::string("a\x80\x80z")), "a-z");
  EXPECT_EQ(submission_id(std::string("a\xff")), "a-");
}

TEST(SubmissionId, IsNeverEmptyDotDotDotOrHidden) {
  EXPECT_EQ(submission_id(""), "-");
  EXPECT_EQ(submission_id(".zip"), "-");
  EXPECT_EQ(submission_id("."), "-");
  EXPECT_EQ(submission_id(".."), "-.");
  EXPECT_EQ(submission_id("..zip"), "-");
  EXPECT_EQ(submission_id("...tgz"), "-.");
  EXPECT_EQ(submission_id(".hidden"), "-hidden");
  EXPECT_EQ(submission_id("Doe_Jane_.."), "-.");
  EXPECT_EQ(submission_id("Doe_Jane_.x_y"), "-x");
}

TEST(SubmissionId, EveryIdIsASafeFileName) {
  const std::vector<std::string> names = {"",
                                          ".",
                                          "..",
                                          "/",
                                          "../..",
                                          "a/../b",
                                          "Doe_Jane_../x",
                                          "_",
                                          "__",
                                          "___",
                                          "x_y_/",
                                          "Jane Doe_1_assignsubmission_file_",
                                          "\n",
                                          std::string("\0a", 2),
                                          "ä",
                                          "..tar.gz"};
  for (const std::string& name : names) {
    const std::string id = submission_id(name);
    EXPECT_FALSE(id.empty()) << name;
    EXPECT_NE(id, ".") << name;
    EXPECT_NE(id, "..") << name;
    EXPECT_NE(id[0], '.') << name;
    for (char c : id) {
      EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '@' ||
                  c == '-')
          << name << " -> " << id;
    }
  }
}

// ---------------------------------------------------------------------------
// Discovery.

TEST(SubmissionDiscovery, FindsEveryKindSortedByIdInByteOrder) {
  TempDir t;
  const fs::path dir = t.path() / "batch";
  fs::create_directories(dir / "bob");
  fs::create_directories(dir / "Zed");
  write_archive(dir / "alice.zip", Submission::Kind::zip, {file("a.frag", "x")});
  write_archive(dir / "carol.tgz", Submission::Kind::tar_gz, {file("a.frag", "x")});
  write_archive(dir / "dave.tar.gz", Submission::Kind::tar_gz, {file("a.frag", "x")});
  write_archive(dir / "Doe_Erin_erin7_sheet1.ZIP", Submission::Kind::zip, {file("a", "x")});
  Result<std::vector<Submission>> r = discover_submissions(dir);
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_TRUE(r.diagnostics().empty()) << r.diagnostics().to_string();
  std::vector<std::string> ids;
  for (const Submission& s : *r) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"Zed", "alice", "bob", "carol", "dave", "erin7"}));
  EXPECT_EQ((*r)[0].kind, Submission::Kind::folder);
  EXPECT_EQ((*r)[1].kind, Submission::Kind::zip);
  EXPECT_EQ((*r)[1].name, "alice.zip");
  EXPECT_EQ((*r)[1].source, dir / "alice.zip");
  EXPECT_EQ((*r)[2].kind, Submission::Kind::folder);
  EXPECT_EQ((*r)[3].kind, Submission::Kind::tar_gz);
  EXPECT_EQ((*r)[4].kind, Submission::Kind::tar_gz);
  EXPECT_EQ((*r)[5].kind, Submission::Kind::zip);
  EXPECT_EQ((*r)[5].name, "Doe_Erin_erin7_sheet1.ZIP");
}

TEST(SubmissionDiscovery, SkipsHiddenEntriesSilentlyAndWarnsAboutStrayFiles) {
  TempDir t;
  fs::create_directories(t.path() / "alice");
  fs::create_directories(t.path() / ".git");
  write(t.path() / ".DS_Store", "x");
  write(t.path() / ".bob.zip", "x");
  write(t.path() / "notes.txt", "x");
  write(t.path() / "carol.rar", "x");
  Result<std::vector<Submission>> r = discover_submissions(t.path());
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  // carol.rar is a student's, in a format not read: a submission that unpacks to an error.
  ASSERT_EQ(r->size(), 2u);
  EXPECT_EQ((*r)[0].id, "alice");
  EXPECT_EQ((*r)[1].kind, Submission::Kind::single_file);
  auto carol = unpack_submission((*r)[1], t.path() / "work");
  EXPECT_NE(carol.diagnostics().to_string().find("a .rar archive, which the harness does not "
                                                 "unpack: resubmit it as a .zip or .tar.gz"),
            std::string::npos)
      << carol.diagnostics().to_string();
  ASSERT_EQ(r.diagnostics().size(), 1u) << r.diagnostics().to_string();
  std::vector<std::string> warned;
  for (const Diagnostic& d : r.diagnostics()) {
    EXPECT_EQ(d.severity, Severity::warning);
    EXPECT_EQ(d.message, "not a submission: expected a folder, .zip, .tar.gz or .tgz");
    warned.push_back(fs::path(d.file).filename().string());
  }
  std::sort(warned.begin(), warned.end());
  EXPECT_EQ(warned, (std::vector<std::string>{"notes.txt"}));
}

TEST(SubmissionDiscovery, AFolderNamedLikeAnArchiveIsAFolder) {
  TempDir t;
  fs::create_directories(t.path() / "alice.zip");
  Result<std::vector<Submission>> r = discover_submissions(t.path());
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ((*r)[0].kind, Submission::Kind::folder);
  EXPECT_EQ((*r)[0].id, "alice");
}

TEST(SubmissionDiscovery, FollowsASymlinkToAFolderButWarnsAboutABrokenOne) {
  TempDir t;
  fs::create_directories(t.path() / "elsewhere/alice");
  fs::create_directories(t.path() / "batch");
  fs::create_directory_symlink(t.path() / "elsewhere/alice", t.path() / "batch/alice");
  fs::create_symlink(t.path() / "gone", t.path() / "batch/bob.zip");
  Result<std::vector<Submission>> r = discover_submissions(t.path() / "batch");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ((*r)[0].id, "alice");
  EXPECT_EQ(r.diagnostics().size(), 1u);
}

std::vector<std::string> ids_and_names(const std::vector<Submission>& found) {
  std::vector<std::string> out;
  for (const Submission& s : found) out.push_back(s.id + "=" + s.name);
  return out;
}

TEST(SubmissionDiscovery, TwoEntriesWithOneIdAreBothGradedUnderIdsOfTheirOwn) {
  TempDir t;
  fs::create_directories(t.path() / "alice");
  write_archive(t.path() / "alice.zip", Submission::Kind::zip, {file("a", "x")});
  fs::create_directories(t.path() / "alice-2");  // the first free suffix is taken
  fs::create_directories(t.path() / "bob");
  write(t.path() / "notes.txt", "x");
  Result<std::vector<Submission>> r = discover_submissions(t.path());
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(ids_and_names(*r), (std::vector<std::string>{"alice=alice", "alice-2=alice-2",
                                                         "alice-3=alice.zip", "bob=bob"}));
  const std::string text = r.diagnostics().to_string();
  EXPECT_NE(text.find("\"alice\" and \"alice.zip\" both have the submission id \"alice\"; "
                      "each is graded, \"alice.zip\" as \"alice-3\""),
            std::string::npos)
      << text;
}

TEST(SubmissionDiscovery, LmsNamesThatMeetInOneIdCollideToo) {
  TempDir t;
  fs::create_directories(t.path() / "Jane Doe_12345_assignsubmission_file_");
  write(t.path() / "Jane Doe_12345_assignsubmission_file_sheet1.zip", "x");
  write(t.path() / "12345.tgz", "x");
  Result<std::vector<Submission>> r = discover_submissions(t.path());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->size(), 3u);
  const std::string text = r.diagnostics().to_string();
  EXPECT_NE(text.find("\"12345.tgz\", \"Jane Doe_12345_assignsubmission_file_\" and "
                      "\"Jane Doe_12345_assignsubmission_file_sheet1.zip\""),
            std::string::npos)
      << text;
}

TEST(SubmissionDiscovery, ALoneShaderOrAnUnreadableArchiveIsASubmissionThatCannotBeGraded) {
  TempDir t;
  write(t.path() / "mallory.frag", "void main() {}");
  write(t.path() / "Jane Doe_12345_assignsubmission_file_sheet1.rar", "Rar!");
  write(t.path() / "grades.csv", "x");
  Result<std::vector<Submission>> r = discover_submissions(t.path());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(ids_and_names(*r),
            (std::vector<std::string>{"12345=Jane Doe_12345_assignsubmission_file_sheet1.rar",
                                      "mallory.frag=mallory.frag"}));
  auto unpacked = unpack_submission(r->at(1), t.path() / "work");
  ASSERT_FALSE(unpacked.ok());
  EXPECT_NE(unpacked.diagnostics().to_string().find("a single file, not a folder"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(t.path() / "work"));
}

TEST(SubmissionDiscovery, AnEmptyFolderIsAnEmptyBatch) {
  TempDir t;
  Result<std::vector<Submission>> r = discover_submissions(t.path());
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->empty());
  EXPECT_TRUE(r.diagnostics().empty());
}

TEST(SubmissionDiscovery, AMissingFolderOrAFileIsAnError) {
  TempDir t;
  Result<std::vector<Submission>> missing = discover_submissions(t.path() / "nope");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.diagnostics().items()[0].file, (t.path() / "nope").string());
  write(t.path() / "f.zip", "x");
  EXPECT_FALSE(discover_submissions(t.path() / "f.zip").ok());
}

// ---------------------------------------------------------------------------
// Unpacking.

TEST(SubmissionUnpack, AFolderIsReturnedAsIsWithoutACopy) {
  TempDir t;
  fs::create_directories(t.path() / "batch/alice/sheet1");
  write(t.path() / "batch/alice/sheet1/a.frag", "x");
  const Submission s{"alice", t.path() / "batch/alice", Submission::Kind::folder, "alice"};
  Result<fs::path> r = unpack_submission(s, t.path() / "work");
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(*r, t.path() / "batch/alice");  // no descent into a student's own folder
  EXPECT_FALSE(fs::exists(t.path() / "work"));
}

TEST(SubmissionUnpack, AFolderHoldingOnlyAnArchiveIsThatArchive) {
  // Moodle's "download submissions in folders": the uploaded zip alone in a folder.
  TempDir t;
  fs::create_directories(t.path() / "batch/Jane Doe_12345_assignsubmission_file_");
  const fs::path dir = t.path() / "batch/Jane Doe_12345_assignsubmission_file_";
  write_archive(dir / "sheet1.zip", Submission::Kind::zip,
                {folder("sheet1"), file("sheet1/phong.frag", "x")});
  write(dir / ".DS_Store", "");  // hidden entries do not count
  const Submission s{"12345", dir, Submission::Kind::folder, dir.filename().string()};
  Result<fs::path> r = unpack_submission(s, t.path() / "work");
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(*r, t.path() / "work/12345/sheet1");
  EXPECT_EQ(read_file(*r / "phong.frag"), "x");

  // Beside a shader, the archive is just a file of the folder.
  write(dir / "phong.vert", "y");
  Result<fs::path> mixed = unpack_submission(s, t.path() / "work");
  ASSERT_TRUE(mixed.ok());
  EXPECT_EQ(*mixed, dir);
}

TEST(SubmissionUnpack, AMissingFolderIsAnError) {
  TempDir t;
  const Submission s{"alice", t.path() / "alice", Submission::Kind::folder, "alice"};
  EXPECT_FALSE(unpack_submission(s, t.path() / "work").ok());
}

TEST(SubmissionUnpack, ExtractsAZipAndATarGzIntoWorkDirById) {
  TempDir t;
  for (const std::string name : {"alice.zip", "alice.tar.gz"}) {
    SCOPED_TRACE(name);
    const Submission s = archive_submission(
        t.path(), name,
        {file("phong.vert", "void main() {}\n"), folder("textures"),
         file("textures/n.png", std::string("\x89PNG\0\x01", 6)), file("lib/util.glsl", "//")});
    Result<fs::path> r = unpack_submission(s, t.path() / "work");
    ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
    EXPECT_TRUE(r.diagnostics().empty()) << r.diagnostics().to_string();
    EXPECT_EQ(*r, t.path() / "work/alice");
    EXPECT_EQ(listing(*r), (std::vector<std::string>{"lib/", "lib/util.glsl", "phong.vert",
                                                     "textures/", "textures/n.png"}));
    EXPECT_EQ(read_file(*r / "phong.vert"), "void main() {}\n");
    EXPECT_EQ(read_file(*r / "textures/n.png"), std::string("\x89PNG\0\x01", 6));
  }
}

TEST(SubmissionUnpack, UnpackingAgainReplacesTheEarlierExtraction) {
  TempDir t;
  Submission s = archive_submission(t.path(), "alice.zip", {file("old.frag", "1")});
  ASSERT_TRUE(unpack_submission(s, t.path() / "work").ok());
  s = archive_submission(t.path(), "alice.zip", {file("new.frag", "2")});
  Result<fs::path> r = unpack_submission(s, t.path() / "work");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(listing(*r), (std::vector<std::string>{"new.frag"}));
}

TEST(SubmissionUnpack, DescendsIntoASingleTopFolderRepeatedly) {
  TempDir t;
  const Submission one =
      archive_submission(t.path(), "a.zip", {folder("sheet1/"), file("sheet1/x.frag", "x")});
  Result<fs::path> r = unpack_submission(one, t.path() / "work");
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(*r, t.path() / "work/a/sheet1");

  // Without folder entries, as many zip tools write them; and a "./" prefix,
  // as `tar czf x.tgz .` writes it.
  const Submission two = archive_submission(
      t.path(), "b.tgz",
      {folder("./"), file("./outer/inner/x.frag", "x"), file("./outer/inner/y.frag", "y")});
  r = unpack_submission(two, t.path() / "work");
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(*r, t.path() / "work/b/outer/inner");
}

TEST(SubmissionUnpack, StaysAtTheTopWhenThereIsAFileOrMoreThanOneFolder) {
  TempDir t;
  const Submission with_file =
      archive_submission(t.path(), "a.zip", {file("sheet1/x.frag", "x"), file("README.txt", "hi")});
  Result<fs::path> r = unpack_submission(with_file, t.path() / "work");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, t.path() / "work/a");

  const Submission two_folders = archive_submission(
      t.path(), "b.zip", {file("sheet1/x.frag", "x"), file("sheet2/y.frag", "y")});
  r = unpack_submission(two_folders, t.path() / "work");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, t.path() / "work/b");

  const Submission only_file = archive_submission(t.path(), "c.zip", {file("x.frag", "x")});
  r = unpack_submission(only_file, t.path() / "work");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, t.path() / "work/c");

  const Submission empty_folder = archive_submission(t.path(), "d.zip", {folder("sheet1/")});
  r = unpack_submission(empty_folder, t.path() / "work");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, t.path() / "work/d/sheet1");
}

TEST(SubmissionUnpack, MacOsMetadataIsNotExtractedAndHiddenFilesDoNotStopTheDescent) {
  TempDir t;
  const Submission s =
      archive_submission(t.path(), "a.zip",
                         {file("sheet1/x.frag", "x"), file("__MACOSX/sheet1/._x.frag", "fork"),
                          file(".DS_Store", "finder"), file("sheet1/.DS_Store", "finder")});
  Result<fs::path> r = unpack_submission(s, t.path() / "work");
  ASSERT_TRUE(r.ok()) << r.diagnostics().to_string();
  EXPECT_EQ(*r, t.path() / "work/a/sheet1");
  EXPECT_FALSE(fs::exists(t.path() / "work/a/__MACOSX"));
  EXPECT_EQ(listing(*r), (std::vector<std::string>{".DS_Store", "x.frag"}));
}

// A hostile archive: the error names the archive and the entry, nothing lands
// outside the work folder, and nothing of the extraction is left.
void expect_refused(const TempDir& t, const Submission& s, const std::string& entry,
                    const std::string& why, const UnpackLimits& limits = {}) {
  Result<fs::path> r = unpack_submission(s, t.path() / "work", limits);
  ASSERT_FALSE(r.ok());
  const std::string text = r.diagnostics().to_string();
  ASSERT_TRUE(r.diagnostics().has_errors());
  EXPECT_EQ(r.diagnostics().items().back().file, s.source.string()) << text;
  if (!entry.empty()) {
    EXPECT_NE(text.find("refused entry \"" + entry + "\""), std::string::npos) << text;
  }
  EXPECT_NE(text.find(why), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(t.path() / "work" / s.id)) << text;
  EXPECT_FALSE(fs::exists(t.path() / "evil"));
  EXPECT_FALSE(fs::exists(t.path() / "work/evil"));
}

// An entry that is no plain file of the tree: the rest is unpacked, a
// warning names the archive and the entry, the list for the grader holds
// it, and nothing lands outside the work folder.
std::vector<SkippedEntry> expect_skipped(const TempDir& t, const Submission& s,
                                         const std::string& entry, const std::string& why,
                                         const std::string& reason,
                                         const UnpackLimits& limits = {}) {
  Result<fs::path> r = unpack_submission(s, t.path() / "work", limits);
  EXPECT_FALSE(t.path().empty());
  if (!r.ok()) {
    ADD_FAILURE() << r.diagnostics().to_string();
    return {};
  }
  const std::string text = r.diagnostics().to_string();
  EXPECT_FALSE(r.diagnostics().has_errors()) << text;
  EXPECT_NE(text.find(s.source.string() + ": warning: skipped entry \"" + entry + "\""),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(why), std::string::npos) << text;
  const std::vector<SkippedEntry> skipped = read_skipped_entries(*r);
  EXPECT_TRUE(std::any_of(skipped.begin(), skipped.end(), [&](const SkippedEntry& e) {
    return e.reason == reason;
  })) << reason;
  EXPECT_FALSE(fs::exists(t.path() / "evil"));
  EXPECT_FALSE(fs::exists(t.path() / "work/evil"));
  return skipped;
}

TEST(SubmissionUnpackSafety, SkipsDotDotComponents) {
  TempDir t;
  for (const std::string name : {"m.zip", "m.tgz"}) {
    SCOPED_TRACE(name);
    const Submission s =
        archive_submission(t.path(), name, {file("ok.frag", "x"), file("../evil", "x")});
    expect_skipped(t, s, "../evil", "\"..\" component", "dotdot");
    EXPECT_TRUE(fs::exists(t.path() / "work" / s.id / "ok.frag"));  // the rest is there
    expect_skipped(
        t, archive_submission(t.path(), name, {file("ok.frag", "x"), file("a/../../../evil", "x")}),
        "a/../../../evil", "\"..\" component", "dotdot");
  }
  // Windows-style separators: libarchive's zip reader turns them into '/'
  // itself; in a tar the extraction does, so the ".." is caught either way.
  expect_skipped(t, archive_submission(t.path(), "w.zip", {file("..\\..\\evil", "x")}),
                 "../../evil", "\"..\" component", "dotdot");
  const auto tar =
      expect_skipped(t, archive_submission(t.path(), "w.tgz", {file("..\\..\\evil", "x")}),
                     "..\\..\\evil", "\"..\" component", "dotdot");
  ASSERT_EQ(tar.size(), 1u);
  EXPECT_EQ(tar[0].path, "../../evil");  // as the grader matches it
}

TEST(SubmissionUnpackSafety, SkipsAbsolutePaths) {
  TempDir t;
  for (const std::string name : {"m.zip", "m.tgz"}) {
    SCOPED_TRACE(name);
    expect_skipped(t,
                   archive_submission(t.path(), name, {file("ok.frag", "x"), file("/etc/x", "x")}),
                   "/etc/x", "absolute path", "absolute");
  }
  expect_skipped(t, archive_submission(t.path(), "w.zip", {file("C:\\Windows\\x", "x")}),
                 "C:/Windows/x", "absolute path", "absolute");
  expect_skipped(t, archive_submission(t.path(), "w.tgz", {file("C:\\Windows\\x", "x")}),
                 "C:\\Windows\\x", "absolute path", "absolute");
}

TEST(SubmissionUnpackSafety, SkipsSymlinksAndHardLinks) {
  TempDir t;
  for (const std::string name : {"m.zip", "m.tgz"}) {
    SCOPED_TRACE(name);
    const auto skipped = expect_skipped(
        t,
        archive_submission(
            t.path(), name,
            {file("ok.frag", "x"), {Entry::Type::symlink, "link.frag", "/etc/passwd"}}),
        "link.frag", "symbolic link (to \"/etc/passwd\")", "symlink");
    ASSERT_EQ(skipped.size(), 1u);
    EXPECT_EQ(skipped[0].path, "link.frag");
    EXPECT_EQ(skipped[0].detail, "/etc/passwd");
    EXPECT_FALSE(fs::exists(fs::symlink_status(t.path() / "work/m/link.frag")));
  }
  expect_skipped(
      t,
      archive_submission(t.path(), "h.tgz",
                         {file("a.frag", "x"), {Entry::Type::hardlink, "b.frag", "/etc/passwd"}}),
      "b.frag", "hard link", "hard_link");
}

TEST(SubmissionUnpackSafety, SkipsDevicesAndPipes) {
  TempDir t;
  expect_skipped(t,
                 archive_submission(t.path(), "d.tgz",
                                    {file("ok.frag", "x"), {Entry::Type::device, "null", ""}}),
                 "null", "device file", "device");
  expect_skipped(t,
                 archive_submission(t.path(), "p.tgz",
                                    {file("ok.frag", "x"), {Entry::Type::fifo, "pipe", ""}}),
                 "pipe", "named pipe", "pipe");
}

TEST(SubmissionUnpackSafety, SkipsAFileOverTheLimitForOneFile) {
  TempDir t;
  UnpackLimits limits;
  limits.max_file_bytes = 1000;
  for (const std::string name : {"m.zip", "m.tgz"}) {
    SCOPED_TRACE(name);
    const Submission s = archive_submission(
        t.path(), name,
        {file("small.frag", std::string(1000, 'a')), file("big.frag", std::string(1001, 'a'))});
    expect_skipped(t, s, "big.frag", "limit for one file", "too_large", limits);
    EXPECT_TRUE(fs::exists(t.path() / "work/m/small.frag"));
    EXPECT_FALSE(fs::exists(t.path() / "work/m/big.frag"));
  }
  // The defaults: one 20 MiB file of zeros, a few KiB packed, is never written.
  const Submission zeros = archive_submission(
      t.path(), "zeros.zip", {file("ok.frag", "x"), file("zeros", std::string(20u << 20, '\0'))});
  expect_skipped(t, zeros, "zeros", "limit for one file", "too_large");
  EXPECT_FALSE(fs::exists(t.path() / "work/zeros/zeros"));
}

TEST(SubmissionUnpackSafety, RefusesAZipBombOverTheTotalLimit) {
  TempDir t;
  UnpackLimits limits;
  limits.max_total_bytes = 64 * 1024;
  std::vector<Entry> entries;
  // Each file is under the per-file limit; together they are over the total.
  for (int i = 0; i < 8; ++i) {
    entries.push_back(file(numbered("f", i), std::string(10 * 1024, '\0')));
  }
  for (const std::string name : {"m.zip", "m.tgz"}) {
    SCOPED_TRACE(name);
    const Submission s = archive_submission(t.path(), name, entries);
    EXPECT_LT(fs::file_size(s.source), 8u * 1024);  // it really is compressed
    expect_refused(t, s, "f6", "limit for one submission", limits);
  }
}

TEST(SkippedEntries, RoundTripThroughTheFolderAndIgnoreWhatIsNotALine) {
  TempDir t;
  EXPECT_TRUE(write_skipped_entries(t.path(), {}).empty());
  EXPECT_FALSE(fs::exists(t.path() / kSkippedEntriesFile));  // nothing to say, no file
  ASSERT_TRUE(write_skipped_entries(t.path(), {{"a/b\nc.frag", "symlink", "/etc/shadow"},
                                               {"x.frag", "too_large", "16"}})
                  .empty());
  std::ofstream(t.path() / kSkippedEntriesFile, std::ios::app) << "no tabs here\n";
  const std::vector<SkippedEntry> read = read_skipped_entries(t.path());
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].path, "a/b?c.frag");  // a newline cannot split the list
  EXPECT_EQ(read[0].reason, "symlink");
  EXPECT_EQ(read[0].detail, "/etc/shadow");
  EXPECT_EQ(read[1].reason, "too_large");
}

TEST(SubmissionUnpackSafety, RefusesTooManyEntries) {
  TempDir t;
  UnpackLimits limits;
  limits.max_entries = 5;
  std::vector<Entry> entries;
  for (int i = 0; i < 5; ++i) entries.push_back(file(numbered("f", i), "x"));
  const Submission fits = archive_submission(t.path(), "ok.tgz", entries);
  EXPECT_TRUE(unpack_submission(fits, t.path() / "work", limits).ok());
  entries.push_back(file("f5", "x"));
  for (const std::string name : {"m.zip", "m.tgz"}) {
    SCOPED_TRACE(name);
    expect_refused(t, archive_submission(t.path(), name, entries), "", "more than 5 entries",
                   limits);
  }
}

TEST(SubmissionUnpackSafety, ATruncatedOrCorruptArchiveIsAnErrorWithLibarchivesMessage) {
  TempDir t;
  const Submission zip = archive_submission(
      t.path(), "t.zip", {file("a.frag", std::string(5000, 'a')), file("b.frag", "b")});
  fs::resize_file(zip.source, fs::file_size(zip.source) / 2);
  expect_refused(t, zip, "",
                 "cannot read this archive as a .zip (is it complete, and really one?): ");

  const Submission tgz = archive_submission(
      t.path(), "t.tgz", {file("a.frag", std::string(50000, 'a')), file("b.frag", "b")});
  fs::resize_file(tgz.source, fs::file_size(tgz.source) / 2);
  Result<fs::path> r = unpack_submission(tgz, t.path() / "work");
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(fs::exists(t.path() / "work/t"));

  write(t.path() / "junk.zip", "this is not a zip file at all");
  const Submission junk{"junk", t.path() / "junk.zip", Submission::Kind::zip, "junk.zip"};
  expect_refused(t, junk, "", "Unrecognized archive format");

  // A tar.gz named .zip is not read as one: the kind decides the format.
  write_archive(t.path() / "fake.zip", Submission::Kind::tar_gz, {file("a.frag", "x")});
  const Submission fake{"fake", t.path() / "fake.zip", Submission::Kind::zip, "fake.zip"};
  expect_refused(t, fake, "", "cannot read this archive as a .zip");
}

TEST(SubmissionUnpackSafety, RefusesAnUnsafeIdBeforeTouchingTheDisk) {
  TempDir t;
  fs::create_directories(t.path() / "work");
  write(t.path() / "keep", "x");
  Submission s = archive_submission(t.path(), "a.zip", {file("x", "x")});
  s.id = "..";
  EXPECT_FALSE(unpack_submission(s, t.path() / "work").ok());
  EXPECT_TRUE(fs::exists(t.path() / "keep"));
}

// ---------------------------------------------------------------------------
// The content hash.

TEST(SubmissionHash, ChangesWithABytePathOrFileButNotWithTimes) {
  TempDir t;
  const fs::path a = t.path() / "a";
  write(a / "x.frag", "void main() {}");
  write(a / "sub/y.vert", "vert");
  const std::string h = submission_content_hash(a);
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(submission_content_hash(a), h);

  // The same files elsewhere: the hash is of the content, not the place.
  const fs::path b = t.path() / "b";
  fs::copy(a, b, fs::copy_options::recursive);
  EXPECT_EQ(submission_content_hash(b), h);

  fs::last_write_time(b / "x.frag", fs::file_time_type::clock::now() - std::chrono::hours(24));
  fs::last_write_time(b / "sub", fs::file_time_type::clock::now() - std::chrono::hours(48));
  EXPECT_EQ(submission_content_hash(b), h);

  write(b / "x.frag", "void main() {}\n");
  EXPECT_NE(submission_content_hash(b), h);
  write(b / "x.frag", "void main() {}");
  EXPECT_EQ(submission_content_hash(b), h);
  write(b / "x.frag", "void main() {)");
  EXPECT_NE(submission_content_hash(b), h);
  write(b / "x.frag", "void main() {}");

  fs::rename(b / "sub/y.vert", b / "sub/z.vert");
  EXPECT_NE(submission_content_hash(b), h);
  fs::rename(b / "sub/z.vert", b / "sub/y.vert");

  write(b / "extra.txt", "");
  EXPECT_NE(submission_content_hash(b), h);
  fs::remove(b / "extra.txt");
  EXPECT_EQ(submission_content_hash(b), h);
}

TEST(SubmissionHash, MovingBytesBetweenFilesChangesIt) {
  TempDir t;
  write(t.path() / "a/1", "ab");
  write(t.path() / "a/2", "c");
  write(t.path() / "b/1", "a");
  write(t.path() / "b/2", "bc");
  EXPECT_NE(submission_content_hash(t.path() / "a"), submission_content_hash(t.path() / "b"));
}

TEST(SubmissionHash, IgnoresSymlinksAndEmptyFolders) {
  TempDir t;
  write(t.path() / "a/x.frag", "x");
  write(t.path() / "outside/secret", "s");
  const std::string h = submission_content_hash(t.path() / "a");
  fs::create_symlink(t.path() / "outside/secret", t.path() / "a/link");
  fs::create_directory_symlink(t.path() / "outside", t.path() / "a/dirlink");
  fs::create_directories(t.path() / "a/empty");
  EXPECT_EQ(submission_content_hash(t.path() / "a"), h);
}

TEST(SubmissionHash, AnUnpackedArchiveHashesLikeTheFolderItCameFrom) {
  TempDir t;
  write(t.path() / "folder/x.frag", "x");
  write(t.path() / "folder/lib/y.glsl", "y");
  const Submission s = archive_submission(
      t.path(), "alice.tgz", {file("sheet1/x.frag", "x"), file("sheet1/lib/y.glsl", "y")});
  Result<fs::path> first = unpack_submission(s, t.path() / "work");
  ASSERT_TRUE(first.ok());
  const std::string h = submission_content_hash(*first);
  EXPECT_EQ(h, submission_content_hash(t.path() / "folder"));
  Result<fs::path> again = unpack_submission(s, t.path() / "work");  // new mtimes
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(submission_content_hash(*again), h);
}

}  // namespace
}  // namespace sg

namespace sg {
namespace {

TEST(WriteZip, AFolderZippedUnpacksToTheSameFiles) {
  TempDir t;
  const fs::path folder = t.path() / "autograder";
  fs::create_directories(folder / "scripts");
  write(folder / "run_autograder", "#!/bin/sh\necho hi\n");
  fs::permissions(folder / "run_autograder", fs::perms::owner_all, fs::perm_options::add);
  write(folder / "scripts/data.txt", std::string(100000, 'x'));
  const fs::path zip = t.path() / "autograder.zip";
  const Diagnostics d = write_zip(folder, zip);
  ASSERT_TRUE(d.empty()) << d.to_string();

  Submission s;
  s.id = "zipped";
  s.source = zip;
  s.kind = Submission::Kind::zip;
  auto root = unpack_submission(s, t.path() / "work");
  ASSERT_TRUE(root) << root.diagnostics().to_string();
  EXPECT_EQ(read_file(*root / "run_autograder").value_or(""), "#!/bin/sh\necho hi\n");
  EXPECT_EQ(read_file(*root / "scripts/data.txt").value_or("").size(), 100000u);

  // The same folder gives the same bytes.
  const fs::path again = t.path() / "again.zip";
  ASSERT_TRUE(write_zip(folder, again).empty());
  EXPECT_EQ(read_file(zip), read_file(again));
}

TEST(WriteZip, AMissingFolderOrUnwritableZipIsAnError) {
  TempDir t;
  EXPECT_TRUE(write_zip(t.path() / "nothing", t.path() / "a.zip").has_errors());
  fs::create_directories(t.path() / "f");
  EXPECT_TRUE(write_zip(t.path() / "f", t.path() / "no/such/dir/a.zip").has_errors());
}

}  // namespace
}  // namespace sg
