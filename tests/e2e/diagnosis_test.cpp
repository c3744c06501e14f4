// The diagnosis on submissions it has not seen: student-style shaders in
// tests/data/mistaken/sheet1, each with one catalogued misconception but
// otherwise written independently of the catalogued mistake shaders (another
// space, other names, other structure). The catalogued shaders match their
// own renders exactly, so only shaders like these show whether the
// diagnosis recognises a misconception rather than a particular file.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

// One [[case]] of tests/data/mistaken/sheet1/expected.toml.
struct MistakenCase {
  std::string task;
  std::string name;
  std::string expect;  // a mistake id of the task in reference/sheet1/mistakes/mistakes.toml
  std::string note;
  fs::path dir;
  int line = 0;
};

// Names the case in test listings instead of dumping its bytes.
void PrintTo(const MistakenCase& c, std::ostream* out) { *out << c.task << "/" << c.name; }

fs::path mistaken_dir() { return source_dir() / "tests/data/mistaken/sheet1"; }
fs::path expected_file() { return mistaken_dir() / "expected.toml"; }

struct Loaded {
  std::vector<MistakenCase> cases;
  std::string error;  // why the catalogue did not load; empty when it did
};

Loaded load_cases() {
  Loaded loaded;
  toml::table root;
  try {
    root = toml::parse_file(expected_file().string());
  } catch (const toml::parse_error& e) {
    std::ostringstream message;
    message << e;
    loaded.error = message.str();
    return loaded;
  }
  const toml::array* list = root["case"].as_array();
  if (!list) {
    loaded.error = "expected [[case]] entries";
    return loaded;
  }
  for (const auto& node : *list) {
    const toml::table* t = node.as_table();
    if (!t) {
      loaded.error = "line " + std::to_string(node.source().begin.line) + ": not a table";
      return loaded;
    }
    MistakenCase c;
    c.task = (*t)["task"].value_or(std::string());
    c.name = (*t)["name"].value_or(std::string());
    c.expect = (*t)["expect"].value_or(std::string());
    c.note = (*t)["note"].value_or(std::string());
    c.dir = mistaken_dir() / c.task / c.name;
    c.line = static_cast<int>(node.source().begin.line);
    loaded.cases.push_back(std::move(c));
  }
  return loaded;
}

// Parsed once: gtest asks for the parameters before main, and the
// catalogue test below checks the same list.
const Loaded& loaded_cases() {
  static const Loaded loaded = load_cases();
  return loaded;
}

class Diagnosis : public ::testing::TestWithParam<MistakenCase> {};

TEST_P(Diagnosis, NamesTheExpectedMistake) {
  const MistakenCase& c = GetParam();
  Grader& grader = sheet1_grader();
  const TaskSpec* task = grader.sheet().find_task(c.task);
  ASSERT_NE(task, nullptr) << c.task;
  TaskResult result = grader.run_task(*task, c.dir);
  ASSERT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.to_string();
  ASSERT_FALSE(result.scenes.empty());

  // Every scene's outcome goes into the message, so that a failure shows
  // what the diagnosis saw instead of just that it missed.
  int failed = 0, named = 0;
  std::string summary;
  for (const auto& scene : result.scenes) {
    summary += "  " + scene.scene_id + ": " + (scene.passed ? "passed" : "failed") + " (share " +
               std::to_string(scene.comparison.differing_share) + ", mean " +
               std::to_string(scene.comparison.stats.mean) + "), diagnosis ";
    if (scene.mistake) {
      summary += scene.mistake->id + " (mean " + std::to_string(scene.mistake->mean_error) +
                 ", share " + std::to_string(scene.mistake->differing_share) + ")";
    } else {
      summary += "none";
    }
    summary += "\n";
    if (scene.passed) continue;
    ++failed;
    if (scene.mistake && scene.mistake->id == c.expect) ++named;
  }
  const std::string shown = c.task + "/" + c.name + " (" + c.note + ")";
  EXPECT_GE(failed, 1) << shown << " passes every scene:\n" << summary;
  EXPECT_LT(result.points, task->points) << shown;
  EXPECT_GE(named, 1) << "no failing scene of " << shown << " names " << c.expect << ":\n"
                      << summary;
}

INSTANTIATE_TEST_SUITE_P(Sheet1, Diagnosis, ::testing::ValuesIn(loaded_cases().cases),
                         [](const ::testing::TestParamInfo<MistakenCase>& param_info) {
                           std::string name = param_info.param.task + "_" + param_info.param.name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// A broken catalogue would otherwise show only as a missing or empty suite.
TEST(DiagnosisCatalogue, ListsAtLeastTwoCasesPerTaskOfKnownMistakes) {
  const Loaded& loaded = loaded_cases();
  ASSERT_TRUE(loaded.error.empty()) << expected_file().string() << ": " << loaded.error;
  auto mistakes = load_mistakes(reference1_dir() / "mistakes/mistakes.toml");
  ASSERT_TRUE(mistakes.ok()) << mistakes.diagnostics().to_string();
  std::set<std::string> known;
  for (const auto& m : *mistakes) known.insert(m.task + "/" + m.id);

  const Grader& grader = sheet1_grader();
  std::map<std::string, int> per_task;
  std::set<std::string> seen;
  for (const auto& c : loaded.cases) {
    const std::string where = expected_file().string() + ":" + std::to_string(c.line);
    ++per_task[c.task];
    EXPECT_TRUE(seen.insert(c.task + "/" + c.name).second) << where << ": listed twice";
    EXPECT_FALSE(c.note.empty()) << where << ": no note";
    const TaskSpec* task = grader.sheet().find_task(c.task);
    ASSERT_NE(task, nullptr) << where << ": no task '" << c.task << "'";
    // A combination joins known mistakes by '+'.
    std::size_t at = 0;
    while (at <= c.expect.size()) {
      const std::size_t plus = std::min(c.expect.find('+', at), c.expect.size());
      const std::string part = c.expect.substr(at, plus - at);
      EXPECT_TRUE(known.count(c.task + "/" + part))
          << where << ": '" << part << "' is not a known mistake of " << c.task;
      at = plus + 1;
    }
    EXPECT_TRUE(fs::is_regular_file(c.dir / task->vertex_file))
        << (c.dir / task->vertex_file).string();
    EXPECT_TRUE(fs::is_regular_file(c.dir / task->fragment_file))
        << (c.dir / task->fragment_file).string();
  }
  for (const char* task : {"gouraud", "phong", "normalmap", "gamma"}) {
    EXPECT_GE(per_task[task], 2) << task;
  }
}

}  // namespace
}  // namespace sg::e2e
