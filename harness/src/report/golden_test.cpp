// The golden-file helper (golden.hpp) and its own tests: how a mismatch
// reads, what update mode writes, what is left out of an HTML page.
#include "golden.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "shadergrade/files.hpp"

namespace sg::golden {

namespace fs = std::filesystem;

namespace {

// A text's lines without their '\n', and whether the last one had one.
struct Lines {
  std::vector<std::string_view> lines;
  bool final_newline = false;
};

Lines split(std::string_view text) {
  Lines out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      out.lines.push_back(text.substr(start));
      return out;
    }
    out.lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  out.final_newline = !text.empty();
  return out;
}

// A line as it is printed in a diff: control characters (the terminal
// report's colour codes, a stray '\r') and trailing blanks spelled out, so
// that a difference in them is visible and does not act on the terminal.
std::string visible(std::string_view line) {
  std::size_t end = line.size();
  while (end > 0 && line[end - 1] == ' ') --end;
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (c < 0x20 || c == 0x7f || i >= end) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string numbered(char mark, std::size_t number, std::string_view line) {
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, "%c%5zu | ", mark, number);
  return prefix + visible(line) + "\n";
}

// More changed lines than this are counted rather than shown.
constexpr std::size_t kShownChanges = 12;

void append_changed(std::string& out, char mark, const std::vector<std::string_view>& lines,
                    std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < from + kShownChanges; ++i) {
    out += numbered(mark, i + 1, lines[i]);
  }
  if (to - from > kShownChanges) {
    out += std::string(1, mark) + "      ... " + std::to_string(to - from - kShownChanges) +
           " more lines\n";
  }
}

std::string update_command() {
  return "If the new output is right, write it over the golden files with\n"
         "  SHADERGRADE_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden\n"
         "(or `make golden`, or SHADERGRADE_UPDATE_GOLDEN=1 build/harness/sg_report_tests "
         "--gtest_filter='Golden*') and review `git diff tests/data/golden`.";
}

}  // namespace

fs::path directory() { return fs::path(SHADERGRADE_SOURCE_DIR) / "tests" / "data" / "golden"; }

bool update_requested() {
  const char* value = std::getenv("SHADERGRADE_UPDATE_GOLDEN");
  return value && std::string_view(value) == "1";
}

std::string line_diff(std::string_view expected, std::string_view actual, std::size_t context) {
  if (expected == actual) return "";
  const Lines e = split(expected), a = split(actual);
  const std::size_t ne = e.lines.size(), na = a.lines.size();
  std::size_t prefix = 0;
  while (prefix < ne && prefix < na && e.lines[prefix] == a.lines[prefix]) ++prefix;
  if (prefix == ne && prefix == na) {
    return std::string("the lines are the same, but the expected text ") +
           (e.final_newline ? "ends" : "does not end") + " with a newline and the actual one " +
           (a.final_newline ? "does" : "does not") + "\n";
  }
  // The lines the two share at the end close the changed region, so that
  // one inserted or removed line shows as one line.
  std::size_t suffix = 0;
  while (suffix < ne - prefix && suffix < na - prefix &&
         e.lines[ne - 1 - suffix] == a.lines[na - 1 - suffix]) {
    ++suffix;
  }
  const std::size_t before = prefix - std::min(prefix, context);
  const std::size_t e_end = ne - suffix, a_end = na - suffix;
  const std::size_t after = std::min(ne, e_end + context) - e_end;

  std::string out = "@@ -" + std::to_string(before + 1) + "," +
                    std::to_string(e_end - before + after) + " +" + std::to_string(before + 1) +
                    "," + std::to_string(a_end - before + after) + " @@";
  if (prefix < ne && prefix < na) {
    // Long lines (the HTML page's) differ somewhere in the middle: say where.
    const std::string_view x = e.lines[prefix], y = a.lines[prefix];
    std::size_t column = 0;
    while (column < x.size() && column < y.size() && x[column] == y[column]) ++column;
    out += " first difference at line " + std::to_string(prefix + 1) + ", column " +
           std::to_string(column + 1);
  }
  out += "\n";
  for (std::size_t i = before; i < prefix; ++i) out += numbered(' ', i + 1, e.lines[i]);
  append_changed(out, '-', e.lines, prefix, e_end);
  append_changed(out, '+', a.lines, prefix, a_end);
  for (std::size_t i = e_end; i < e_end + after; ++i) out += numbered(' ', i + 1, e.lines[i]);
  return out;
}

std::string without_image_data(std::string_view text) {
  static constexpr std::string_view kScheme = "data:image/";
  static constexpr std::string_view kEncoding = ";base64,";
  auto is_base64 = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' ||
           c == '/' || c == '=';
  };
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t found = text.find(kScheme, at);
    const std::size_t encoding =
        found == std::string_view::npos ? found : text.find(kEncoding, found);
    // Only "data:image/<type>;base64," with nothing else in between.
    if (encoding == std::string_view::npos ||
        text.substr(found, encoding - found).find_first_of(" \"'<>;") != std::string_view::npos) {
      if (found == std::string_view::npos) break;
      out += text.substr(at, found + kScheme.size() - at);
      at = found + kScheme.size();
      continue;
    }
    std::size_t end = encoding + kEncoding.size();
    while (end < text.size() && is_base64(text[end])) ++end;
    out += text.substr(at, encoding + kEncoding.size() - at);
    out += "IMAGE";
    at = end;
  }
  out += text.substr(at);
  return out;
}

::testing::AssertionResult check_file(const fs::path& dir, const std::string& name,
                                      const std::string& actual, bool update) {
  const fs::path file = dir / name;
  const std::optional<std::string> expected = read_file(file);
  if (update) {
    if (expected == actual) return ::testing::AssertionSuccess();
    const Diagnostics written = write_file_atomically(file, {actual});
    if (written.has_errors()) {
      return ::testing::AssertionFailure()
             << "could not write the golden file " << file.generic_string() << ":\n"
             << written.to_string();
    }
    std::printf("golden file %s %s\n", file.generic_string().c_str(),
                expected ? "updated" : "written");
    return ::testing::AssertionSuccess();
  }
  if (!expected) {
    return ::testing::AssertionFailure()
           << "the golden file " << file.generic_string() << " is missing.\n"
           << update_command();
  }
  if (*expected == actual) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the output differs from the golden file "
                                       << file.generic_string() << " ('-' expected, '+' actual):\n"
                                       << line_diff(*expected, actual) << update_command();
}

::testing::AssertionResult matches(const std::string& name, const std::string& actual) {
  return check_file(directory(), name, actual, update_requested());
}

namespace {

TEST(GoldenHelper, LineDiffShowsContextAndBothSidesWithTheirLineNumbers) {
  const std::string expected = "a\nb\nc\nd\ne\nf\ng\nh\n";
  const std::string actual = "a\nb\nc\nd\nE\nf\ng\nh\n";
  EXPECT_EQ(line_diff(expected, actual, 2),
            "@@ -3,5 +3,5 @@ first difference at line 5, column 1\n"
            "     3 | c\n"
            "     4 | d\n"
            "-    5 | e\n"
            "+    5 | E\n"
            "     6 | f\n"
            "     7 | g\n");
  EXPECT_EQ(line_diff(expected, expected), "");
}

TEST(GoldenHelper, LineDiffOfAnInsertedLineShowsOnlyThatLine) {
  const std::string diff = line_diff("one\ntwo\nthree\n", "one\ntwo\nnew\nthree\n", 1);
  EXPECT_EQ(diff,
            "@@ -2,2 +2,3 @@ first difference at line 3, column 1\n"
            "     2 | two\n"
            "+    3 | new\n"
            "     3 | three\n");
}

TEST(GoldenHelper, LineDiffSpellsOutWhatAnEyeCannotSee) {
  EXPECT_NE(line_diff("x\n", "x \n").find("+    1 | x\\x20"), std::string::npos);
  EXPECT_NE(line_diff("x\n", "\033[1mx\n").find("\\x1b[1mx"), std::string::npos);
  EXPECT_NE(line_diff("x\n", "x").find("does not"), std::string::npos);
}

TEST(GoldenHelper, ImagePayloadsGiveWayToAPlaceholder) {
  EXPECT_EQ(without_image_data("<img src=\"data:image/png;base64,iVBORw0+/==\" alt=x>"),
            "<img src=\"data:image/png;base64,IMAGE\" alt=x>");
  EXPECT_EQ(without_image_data("a data:image/ b; c;base64,xyz"), "a data:image/ b; c;base64,xyz");
  EXPECT_EQ(without_image_data("data:image/jpeg;base64,AA data:image/png;base64,BB"),
            "data:image/jpeg;base64,IMAGE data:image/png;base64,IMAGE");
}

// A fresh folder under the system's temporary folder, removed after.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "sg-golden-test-XXXXXX").string();
    if (::mkdtemp(pattern.data())) path = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

TEST(GoldenHelper, AMissingFileFailsUnlessUpdatingWhichWritesIt) {
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  const ::testing::AssertionResult missing = check_file(dir.path, "out.txt", "one\n", false);
  EXPECT_FALSE(missing);
  EXPECT_NE(std::string(missing.message()).find("is missing"), std::string::npos);
  EXPECT_NE(std::string(missing.message()).find("SHADERGRADE_UPDATE_GOLDEN=1 ctest"),
            std::string::npos);

  EXPECT_TRUE(check_file(dir.path, "out.txt", "one\n", true));
  EXPECT_EQ(read_file(dir.path / "out.txt"), "one\n");
  EXPECT_TRUE(check_file(dir.path, "out.txt", "one\n", false));

  const ::testing::AssertionResult changed = check_file(dir.path, "out.txt", "two\n", false);
  EXPECT_FALSE(changed);
  EXPECT_NE(std::string(changed.message()).find("-    1 | one\n+    1 | two\n"), std::string::npos)
      << changed.message();
  EXPECT_EQ(read_file(dir.path / "out.txt"), "one\n");  // a comparison writes nothing

  EXPECT_TRUE(check_file(dir.path, "out.txt", "two\n", true));
  EXPECT_EQ(read_file(dir.path / "out.txt"), "two\n");
}

}  // namespace
}  // namespace sg::golden
