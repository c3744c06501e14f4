// Shaders ported from public tutorials and engines with the fewest changes
// (tests/data/ported/sheet1/ported.toml): each gets the verdict the contract
// gives it on the tutors' scenes, public and hidden; where an entry says
// `named = true`, a failing scene names one of the misconceptions the source
// really has (or a catalogued mistake that draws the same, `also_named`).
// And none of them, whose licences are the sources', reaches a student kit
// unless its licence allows.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/licence.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

struct Port {
  std::string task, name, source, licence, expect, note;
  std::vector<std::string> mistakes, also_named;
  bool named = false;
  fs::path dir;
  int line = 0;
};

void PrintTo(const Port& p, std::ostream* out) { *out << p.task << "/" << p.name; }

fs::path ported_dir() { return source_dir() / "tests/data/ported/sheet1"; }

std::vector<std::string> strings(const toml::table& t, const char* key) {
  std::vector<std::string> out;
  if (const toml::array* a = t[key].as_array())
    for (const auto& v : *a) out.push_back(v.value_or(std::string()));
  return out;
}

struct Loaded {
  std::vector<Port> ports;
  std::string error;
};

const Loaded& loaded() {
  static const Loaded result = [] {
    Loaded l;
    toml::table root;
    try {
      root = toml::parse_file((ported_dir() / "ported.toml").string());
    } catch (const toml::parse_error& e) {
      std::ostringstream m;
      m << e;
      l.error = m.str();
      return l;
    }
    const toml::array* list = root["port"].as_array();
    if (!list) {
      l.error = "expected [[port]] entries";
      return l;
    }
    for (const auto& node : *list) {
      const toml::table* t = node.as_table();
      if (!t) continue;
      Port p;
      p.task = (*t)["task"].value_or(std::string());
      p.name = (*t)["name"].value_or(std::string());
      p.source = (*t)["source"].value_or(std::string());
      p.licence = (*t)["licence"].value_or(std::string());
      p.expect = (*t)["expect"].value_or(std::string());
      p.note = (*t)["note"].value_or(std::string());
      p.mistakes = strings(*t, "mistakes");
      p.also_named = strings(*t, "also_named");
      p.named = (*t)["named"].value_or(false);
      p.dir = ported_dir() / p.task / p.name;
      p.line = static_cast<int>(node.source().begin.line);
      l.ports.push_back(std::move(p));
    }
    return l;
  }();
  return result;
}

// Whether a failing scene's diagnosis names only misconceptions the port has.
bool names_a_real_mistake(const SceneResult& scene, const Port& p) {
  if (scene.passed || !scene.mistake) return false;
  const std::vector<std::string>& parts = scene.mistake->parts;
  return !parts.empty() && std::all_of(parts.begin(), parts.end(), [&](const std::string& id) {
    return std::count(p.mistakes.begin(), p.mistakes.end(), id) > 0 ||
           std::count(p.also_named.begin(), p.also_named.end(), id) > 0;
  });
}

// Each port graded once for the binary, on the tutors' grading file.
const TaskResult& graded(const Port& p) {
  static std::map<std::string, TaskResult> results;
  const std::string key = p.task + "/" + p.name;
  if (auto it = results.find(key); it != results.end()) return it->second;
  Grader& grader = grading1_grader();
  const TaskSpec* task = grader.sheet().find_task(p.task);
  TaskResult result;
  if (task != nullptr) {
    result = grader.run_task(*task, p.dir);
  } else {
    result.diagnostics.error("ported.toml", p.line, "no task '" + p.task + "'");
  }
  return results.emplace(key, std::move(result)).first->second;
}

class Ported : public ::testing::TestWithParam<Port> {};

TEST_P(Ported, GetsTheContractsVerdict) {
  const Port& p = GetParam();
  const TaskResult& result = graded(p);
  ASSERT_FALSE(result.diagnostics.has_errors()) << p.name << ":\n" << result.diagnostics.to_string();
  std::string summary;
  bool named = false;
  for (const SceneResult& s : result.scenes) {
    summary += "  " + s.scene_id + (s.passed ? ": passed" : ": failed") + ", diagnosis " +
               (s.mistake ? s.mistake->id : std::string("none")) + "\n";
    named = named || names_a_real_mistake(s, p);
  }
  const bool passed = result.verdict == Verdict::pass;
  EXPECT_EQ(passed, p.expect == "pass") << p.task << "/" << p.name << " (" << p.note << "):\n"
                                        << summary;
  if (p.named) {
    EXPECT_TRUE(named) << p.task << "/" << p.name << " should be named one of its mistakes:\n"
                       << summary;
  }
}

INSTANTIATE_TEST_SUITE_P(Sheet1, Ported, ::testing::ValuesIn(loaded().ports),
                         [](const ::testing::TestParamInfo<Port>& param) {
                           std::string name = param.param.task + "_" + param.param.name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

// The figure the corpus is for: of the failing ports, how many are named.
TEST(PortedCorpus, ReportsHowManyFailingPortsAreNamed) {
  const Loaded& l = loaded();
  ASSERT_TRUE(l.error.empty()) << l.error;
  int failing = 0, named = 0, promised = 0;
  // Scene by scene: of the failing scenes given a diagnosis, how many name
  // only mistakes the port has (the rest mislead in part).
  int diagnosed_scenes = 0, rightly_diagnosed_scenes = 0;
  for (const Port& p : l.ports) {
    if (p.expect != "fail") continue;
    ++failing;
    promised += p.named ? 1 : 0;
    const TaskResult& result = graded(p);
    const bool is_named = std::any_of(result.scenes.begin(), result.scenes.end(),
                                      [&](const SceneResult& s) { return names_a_real_mistake(s, p); });
    named += is_named ? 1 : 0;
    // What the failing scenes were told, for the reader of the figure.
    std::set<std::string> told;
    for (const SceneResult& s : result.scenes) {
      if (s.passed) continue;
      told.insert(s.mistake ? s.mistake->id : "(none)");
      diagnosed_scenes += s.mistake ? 1 : 0;
      rightly_diagnosed_scenes += names_a_real_mistake(s, p) ? 1 : 0;
    }
    std::string list;
    for (const std::string& id : told) list += (list.empty() ? "" : ", ") + id;
    std::cout << (is_named ? "  named    " : "  unnamed  ") << p.task << "/" << p.name << ": "
              << list << "\n";
  }
  std::cout << "ported corpus: " << l.ports.size() << " ports, " << failing << " failing, "
            << named << " of them named a misconception they have; " << diagnosed_scenes
            << " failing scenes given a diagnosis, " << rightly_diagnosed_scenes
            << " of them naming only misconceptions the port has\n";
  EXPECT_GE(named, promised);
}

// Every entry says where it comes from and under which licence, and its
// files carry that licence as an SPDX tag, which the kit builder reads.
TEST(PortedCorpus, EachPortNamesItsSourceAndLicenceInItsFiles) {
  const Loaded& l = loaded();
  ASSERT_TRUE(l.error.empty()) << l.error;
  ASSERT_GE(l.ports.size(), 20u);
  std::set<std::string> seen;
  for (const Port& p : l.ports) {
    const std::string where = "ported.toml:" + std::to_string(p.line);
    EXPECT_TRUE(seen.insert(p.task + "/" + p.name).second) << where << ": listed twice";
    EXPECT_TRUE(p.source.starts_with("https://") || p.source.starts_with("http://"))
        << where << ": " << p.source;
    EXPECT_FALSE(p.licence.empty()) << where;
    EXPECT_TRUE(p.expect == "pass" || p.expect == "fail") << where << ": " << p.expect;
    EXPECT_EQ(p.expect == "pass", p.mistakes.empty()) << where;
    const std::string tag = p.licence == "unknown" ? "LicenseRef-unknown" : p.licence;
    for (const char* ext : {".vert", ".frag"}) {
      const auto text = read_file(p.dir / (p.task + ext));
      ASSERT_TRUE(text.has_value()) << (p.dir / (p.task + ext)).string();
      EXPECT_EQ(spdx_licence(*text), tag) << (p.dir / (p.task + ext)).string();
    }
  }
}

// A tutor who drops a non-commercial port into the templates gets no kit.
TEST(PortedCorpus, TheKitBuilderRefusesAPortWhoseLicenceForbidsIt) {
  const Loaded& l = loaded();
  const auto nc = std::find_if(l.ports.begin(), l.ports.end(), [](const Port& p) {
    return p.licence.find("-NC") != std::string::npos;
  });
  ASSERT_NE(nc, l.ports.end());
  const auto permissive = std::find_if(l.ports.begin(), l.ports.end(),
                                       [](const Port& p) { return p.licence == "MIT"; });
  ASSERT_NE(permissive, l.ports.end());

  // A repository of the sheet's parts: the sheet, its templates and its
  // references.
  auto make_repository = [](const fs::path& root, const Port& port) {
    fs::create_directories(root / "harness");
    std::ofstream(root / "CMakeLists.txt") << "# stands in for the project's\n";
    fs::create_directories(root / "exercises");
    fs::create_directories(root / "student");
    fs::copy(sheet1_dir(), root / "exercises/sheet1", fs::copy_options::recursive);
    fs::copy(source_dir() / "student/sheet1", root / "student/sheet1", fs::copy_options::recursive);
    fs::create_directories(root / "reference");
    fs::copy(reference1_dir(), root / "reference/sheet1", fs::copy_options::recursive);
    for (const char* ext : {".vert", ".frag"}) {
      fs::copy_file(port.dir / (port.task + ext), root / "student/sheet1" / (port.task + ext),
                    fs::copy_options::overwrite_existing);
    }
  };
  TempDir refused_dir;
  make_repository(refused_dir.path() / "repo", *nc);
  const CommandResult refused =
      run_shadergrade("kit --sheet '" + (refused_dir.path() / "repo/exercises/sheet1").string() +
                      "' --out '" + (refused_dir.path() / "kit").string() + "'");
  EXPECT_NE(refused.exit_code, 0) << refused.output;
  EXPECT_NE(refused.output.find("is licensed " + nc->licence + ", non-commercial"),
            std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(refused_dir.path() / "kit/student/sheet1" / (nc->task + ".frag")));

  TempDir allowed_dir;
  make_repository(allowed_dir.path() / "repo", *permissive);
  const CommandResult allowed =
      run_shadergrade("kit --sheet '" + (allowed_dir.path() / "repo/exercises/sheet1").string() +
                      "' --out '" + (allowed_dir.path() / "kit").string() + "'");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
}

}  // namespace
}  // namespace sg::e2e
