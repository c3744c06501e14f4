// The hostile shader corpus (tests/hostile/shaders/cases.toml): every case
// takes the place of one shader in an otherwise correct submission and is
// checked by the real command. Its task must end as the case says, with the
// words it names, within its time limit, and the other task checked beside
// it must still pass: one bad shader spoils nothing else.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cctype>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

constexpr int kTimeLimit = 3;  // seconds of one compile or render
// A timeout costs the limit, a fresh process and the other task; anything
// slower than this did not stop in time.
constexpr double kWorstAllowedSeconds = 30;

fs::path corpus_dir() { return source_dir() / "tests/hostile/shaders"; }

struct HostileCase {
  std::string name;      // the file's or the generator's, as gtest shows it
  std::string file;      // in corpus_dir(), or empty
  std::string generate;  // or the generator
  std::string replaces = "phong.frag";
  std::string verdict;
  // The verdict on renderers that behave otherwise where GLSL leaves the
  // behaviour open (see cases.toml), or "".
  std::string verdict_elsewhere;
  std::string message;
};

void PrintTo(const HostileCase& c, std::ostream* out) { *out << c.name; }

std::vector<HostileCase> load_cases() {
  std::vector<HostileCase> cases;
  toml::table doc;
  try {
    doc = toml::parse_file((corpus_dir() / "cases.toml").string());
  } catch (const toml::parse_error& e) {
    ADD_FAILURE() << "cases.toml: " << e.description();
    return cases;
  }
  const toml::array* list = doc["case"].as_array();
  if (!list) return cases;
  for (const toml::node& node : *list) {
    const toml::table& t = *node.as_table();
    HostileCase c;
    c.file = t["file"].value_or(std::string());
    c.generate = t["generate"].value_or(std::string());
    c.replaces = t["replaces"].value_or(c.replaces);
    c.verdict = t["verdict"].value_or(std::string());
    c.verdict_elsewhere = t["verdict_elsewhere"].value_or(std::string());
    c.message = t["message"].value_or(std::string());
    c.name = c.file.empty() ? c.generate : c.file;
    for (char& ch : c.name) {
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string reference_phong() { return *read_file(reference1_dir() / "phong.frag"); }

// The reference fragment shader with `statement` added at the end of main().
std::string phong_with(const std::string& statement) {
  std::string s = reference_phong();
  const auto end = s.rfind('}');
  return s.substr(0, end) + statement + "}\n";
}

std::string repeated(const std::string& part, int times, const std::string& separator) {
  std::string out;
  out.reserve((part.size() + separator.size()) * static_cast<std::size_t>(times));
  for (int i = 0; i < times; ++i) {
    if (i > 0) out += separator;
    out += part;
  }
  return out;
}

// Inputs too large or too binary to keep in the corpus folder.
std::string generated(const std::string& name) {
  if (name == "ten-megabytes") {
    std::string s = reference_phong();
    const std::string line = "// " + std::string(76, 'x') + "\n";
    while (s.size() < (10u << 20)) s += line;
    return s;
  }
  if (name == "one-megabyte-line") {
    std::string s = reference_phong();
    return s.insert(s.find("void main()"), "// " + std::string(1u << 20, 'y') + "\n");
  }
  if (name == "deep-sum") {
    return phong_with("    float deep = " + repeated("P.x", 30000, " + ") +
                      ";\n    if (deep > 1.0e30) discard;\n");
  }
  if (name == "deep-calls") {
    return phong_with("    float deep = " + repeated("abs(", 3000, "") + "P.x" +
                      std::string(3000, ')') + ";\n    if (deep > 1.0e30) discard;\n");
  }
  if (name == "deep-parentheses") {
    return phong_with("    float deep = " + std::string(20000, '(') + "P.x" +
                      std::string(20000, ')') + ";\n    if (deep > 1.0e30) discard;\n");
  }
  if (name == "many-errors") {
    std::string errors;
    for (int i = 0; i < 5000; ++i) errors += "    undeclared" + std::to_string(i) + " = 1.0;\n";
    return phong_with(errors);
  }
  if (name == "binary") {
    std::string s(4096, '\0');
    std::uint32_t state = 12345;  // a fixed LCG: the same bytes every run
    for (std::size_t i = 0; i < s.size(); i += 2) {
      state = state * 1664525u + 1013904223u;
      s[i] = static_cast<char>(state >> 24);
    }
    return s;
  }
  ADD_FAILURE() << "no generator named '" << name << "'";
  return {};
}

std::string case_bytes(const HostileCase& c) {
  if (!c.generate.empty()) return generated(c.generate);
  auto bytes = read_file(corpus_dir() / c.file);
  if (!bytes) ADD_FAILURE() << "cannot read " << c.file;
  return bytes.value_or("");
}

class HostileShader : public ::testing::TestWithParam<HostileCase> {};

TEST_P(HostileShader, EndsAsTheCorpusSaysAndSpoilsNoOtherTask) {
  const HostileCase& c = GetParam();
  ASSERT_TRUE(c.verdict == "pass" || c.verdict == "fail" || c.verdict == "error" ||
              c.verdict == "timeout")
      << c.name << ": the verdict a hostile case may end with, not '" << c.verdict << "'";
  TempDir student, out;
  copy_shaders({reference1_dir()}, student.path());
  ASSERT_TRUE(write_file_atomically(student.path() / c.replaces, {case_bytes(c)}).empty());

  const fs::path grades = out.path() / "grades.json";
  const auto started = std::chrono::steady_clock::now();
  const CommandResult r =
      run_shadergrade("check --task phong --task gamma --color never --time-limit " +
                      std::to_string(kTimeLimit) + " --student '" + student.path().string() +
                      "' --out '" + out.path().string() + "' --grades '" + grades.string() + "'");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  auto text = read_file(grades);
  ASSERT_TRUE(text.has_value()) << c.name << ": no grades file\n" << r.output;
  const auto j = nlohmann::json::parse(*text);
  std::map<std::string, nlohmann::json> tasks;
  for (const auto& t : j.at("tasks")) tasks[t.at("id").get<std::string>()] = t;
  ASSERT_EQ(tasks.count("phong"), 1u) << r.output;
  std::string messages;
  for (const auto& m : tasks["phong"].at("messages")) messages += m.get<std::string>() + "\n";

  const std::string verdict = tasks["phong"].at("verdict").get<std::string>();
  if (verdict != c.verdict && !c.verdict_elsewhere.empty()) {
    EXPECT_EQ(verdict, c.verdict_elsewhere) << c.name << "\n" << messages << r.output;
  } else {
    EXPECT_EQ(verdict, c.verdict) << c.name << "\n" << messages << r.output;
  }
  EXPECT_NE(messages.find(c.message), std::string::npos)
      << c.name << ": expected the messages to contain\n  " << c.message << "\nbut they are\n"
      << messages;
  EXPECT_EQ(tasks["gamma"].at("verdict"), "pass") << c.name << ": the other task\n" << r.output;
  EXPECT_LT(seconds, kWorstAllowedSeconds) << c.name;

  // For the corpus's figures: how each case ended and how long it took.
  const fs::path record = fs::path(SHADERGRADE_ARTIFACTS) / "hostile-shaders" / (c.name + ".txt");
  fs::create_directories(record.parent_path());
  std::ofstream(record) << c.name << " " << verdict << " "
                        << (verdict == c.verdict || verdict == c.verdict_elsewhere ? "as-intended"
                                                                                 : "NOT-as-intended") << " "
                        << seconds << "\n";
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileShader, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<HostileCase>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace sg::e2e
