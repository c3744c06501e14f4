// `shadergrade validate` against glslang's own command-line validator: on a
// corpus of shaders of every version from 100 to 460 and every stage, and on
// deterministic mutations of its correct shaders, both must give the same
// verdict and the same first error line. Also: inputs that must not crash it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <future>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

fs::path corpus_dir() { return source_dir() / "tests/validate/corpus"; }

// The validator the comparison is against; setup installs it (glslang-tools),
// so its absence is a failure, not a reason to skip.
std::string glslang_validator() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path == nullptr ? "" : path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "glslangValidator";
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// glslang's stage name for a corpus file: its extension, or the one before .glsl.
std::string stage_of(const fs::path& file) {
  std::string name = file.filename().string();
  if (name.ends_with(".glsl")) name.resize(name.size() - 5);
  const std::string ext = name.substr(name.rfind('.') + 1);
  if (ext == "vs") return "vert";
  if (ext == "fs") return "frag";
  if (ext == "gs") return "geom";
  return ext;
}

// A shader's file name with `tag` before its extensions: blur.frag.glsl ->
// blur.tag.frag.glsl; and with the stage's extension replaced by `stage`.
std::string tagged_name(const fs::path& file, const std::string& tag, const std::string& stage) {
  const std::string name = file.filename().string();
  const std::string base = name.substr(0, name.find('.'));
  return base + "." + tag + "." + stage;
}

struct Case {
  std::string name;  // as shown in the table
  fs::path file;
  std::string stage;
  bool expect_valid = false;  // a corpus file not named err-*
  bool original = false;      // a corpus file, not a mutation
};

// ---------------------------------------------------------------------------
// Mutations of a correct shader, each deterministic. They make typical student
// mistakes; whether glslang rejects the result is for glslang to say.

struct Mutant {
  std::string text;
  std::string stage;  // usually the original's
};

using Mutation = std::function<std::optional<Mutant>(const std::string& text, const std::string&)>;

// Where main's body starts (after its '{'), or npos.
std::size_t main_body(const std::string& t) {
  const std::size_t m = t.find("void main");
  if (m == std::string::npos) return m;
  const std::size_t brace = t.find('{', m);
  return brace == std::string::npos ? brace : brace + 1;
}

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// Words that are types or keywords: renaming them tests nothing students do.
bool is_language_word(const std::string& w) {
  static const std::regex types(
      "(i|u|b|d)?(vec[234]|mat[234](x[234])?)|(i|u)?(sampler|image)\\w*|atomic_uint");
  static const std::set<std::string> keywords = {
      "void",      "bool",      "int",      "uint",      "float",  "double",
      "in",        "out",       "inout",    "uniform",   "buffer", "const",
      "attribute", "varying",   "layout",   "flat",      "smooth", "noperspective",
      "highp",     "mediump",   "lowp",     "precision", "struct", "return",
      "if",        "else",      "for",      "while",     "do",     "break",
      "continue",  "discard",   "true",     "false",     "shared", "patch",
      "readonly",  "writeonly", "coherent", "restrict",  "switch", "case",
      "default"};
  return keywords.count(w) > 0 || w.starts_with("gl_") || std::regex_match(w, types);
}

std::optional<Mutant> drop_semicolon(const std::string& t, const std::string& stage) {
  const std::size_t body = main_body(t);
  const std::size_t semi = body == std::string::npos ? body : t.find(';', body);
  if (semi == std::string::npos) return std::nullopt;
  return Mutant{t.substr(0, semi) + t.substr(semi + 1), stage};
}

// The first name used in main that the code before main declares, misspelt.
std::optional<Mutant> misspell_name(const std::string& t, const std::string& stage) {
  const std::size_t body = main_body(t);
  if (body == std::string::npos) return std::nullopt;
  const std::string before = t.substr(0, t.find("void main"));
  static const std::regex word("[A-Za-z_]\\w*");
  for (auto it = std::sregex_iterator(t.begin() + static_cast<long>(body), t.end(), word);
       it != std::sregex_iterator(); ++it) {
    const std::string w = it->str();
    if (is_language_word(w) || !std::regex_search(before, std::regex("\\b" + w + "\\b"))) continue;
    const std::size_t at = body + static_cast<std::size_t>(it->position());
    return Mutant{t.substr(0, at) + w + "Typo" + t.substr(at + w.size()), stage};
  }
  return std::nullopt;
}

// Where `pattern` first matches in main's body, else anywhere; npos if nowhere.
std::size_t first_match(const std::string& t, const std::regex& pattern) {
  const std::size_t body = main_body(t);
  std::smatch m;
  if (body != std::string::npos) {
    const std::string rest = t.substr(body);
    if (std::regex_search(rest, m, pattern)) return body + static_cast<std::size_t>(m.position());
  }
  if (std::regex_search(t, m, pattern)) return static_cast<std::size_t>(m.position());
  return std::string::npos;
}

// The first vec3/vec4 declared (in main if it has one) becomes a vec2.
std::optional<Mutant> narrow_type(const std::string& t, const std::string& stage) {
  static const std::regex declaration("\\bvec[34] [A-Za-z_]");
  const std::size_t at = first_match(t, declaration);
  if (at == std::string::npos) return std::nullopt;
  std::string out = t;
  out[at + 3] = '2';
  return Mutant{out, stage};
}

std::optional<Mutant> drop_version(const std::string& t, const std::string& stage) {
  const std::size_t v = t.find("#version");
  if (v == std::string::npos) return std::nullopt;
  const std::size_t end = t.find('\n', v);
  return Mutant{t.substr(0, v) + t.substr(end), stage};  // the line stays, empty
}

// Two versions earlier, where many features are missing.
std::optional<Mutant> older_version(const std::string& t, const std::string& stage) {
  static const std::vector<std::pair<std::string, std::string>> older = {
      {"#version 120", "#version 110"},       {"#version 130", "#version 110"},
      {"#version 140", "#version 120"},       {"#version 150", "#version 130"},
      {"#version 330", "#version 140"},       {"#version 400", "#version 150"},
      {"#version 410", "#version 330"},       {"#version 420", "#version 400"},
      {"#version 430", "#version 410"},       {"#version 440", "#version 420"},
      {"#version 450", "#version 430"},       {"#version 460", "#version 440"},
      {"#version 300 es", "#version 100"},    {"#version 310 es", "#version 300 es"},
      {"#version 320 es", "#version 310 es"},
  };
  for (const auto& [from, to] : older) {
    const std::size_t v = t.find(from);
    if (v != std::string::npos && !is_word_char(t[v + from.size()]) &&
        (from.ends_with("es") || t.compare(v + from.size(), 3, " es") != 0)) {
      return Mutant{t.substr(0, v) + to + t.substr(v + from.size()), stage};
    }
  }
  return std::nullopt;
}

std::optional<Mutant> drop_last_brace(const std::string& t, const std::string& stage) {
  const std::size_t b = t.rfind('}');
  if (b == std::string::npos) return std::nullopt;
  return Mutant{t.substr(0, b) + t.substr(b + 1), stage};
}

std::optional<Mutant> misspell_main(const std::string& t, const std::string& stage) {
  const std::size_t m = t.find("void main");
  if (m == std::string::npos) return std::nullopt;
  return Mutant{t.substr(0, m) + "void mian" + t.substr(m + 9), stage};
}

// The first float declared (in main if it has one) becomes an int: GLSL
// converts no float to an int implicitly.
std::optional<Mutant> float_to_int(const std::string& t, const std::string& stage) {
  static const std::regex declaration("\\bfloat [A-Za-z_]");
  const std::size_t at = first_match(t, declaration);
  if (at == std::string::npos) return std::nullopt;
  return Mutant{t.substr(0, at) + "int" + t.substr(at + 5), stage};
}

// The same source given as another stage, as a misnamed file is.
std::optional<Mutant> other_stage(const std::string& t, const std::string& stage) {
  static const std::map<std::string, std::string> other = {{"vert", "frag"}, {"frag", "vert"},
                                                           {"geom", "vert"}, {"tesc", "tese"},
                                                           {"tese", "tesc"}, {"comp", "frag"}};
  return Mutant{t, other.at(stage)};
}

const std::vector<std::pair<std::string, Mutation>>& mutations() {
  static const std::vector<std::pair<std::string, Mutation>> all = {
      {"nosemi", drop_semicolon},  {"typo", misspell_name},  {"vec2", narrow_type},
      {"noversion", drop_version}, {"older", older_version}, {"nobrace", drop_last_brace},
      {"mian", misspell_main},     {"int", float_to_int},    {"stage", other_stage},
  };
  return all;
}

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(corpus_dir())) {
    if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The corpus files as they are, then every mutation of each correct one
// written under `dir`.
std::vector<Case> build_cases(const fs::path& dir) {
  std::vector<Case> cases;
  for (const fs::path& file : corpus_files()) {
    const std::string rel = fs::relative(file, corpus_dir()).string();
    const bool valid = !file.filename().string().starts_with("err-");
    cases.push_back({rel, file, stage_of(file), valid, true});
  }
  const std::size_t originals = cases.size();
  for (std::size_t i = 0; i < originals; ++i) {
    if (!cases[i].expect_valid) continue;
    const std::string text = read_file(cases[i].file).value_or("");
    for (const auto& [tag, mutate] : mutations()) {
      const std::optional<Mutant> m = mutate(text, cases[i].stage);
      if (!m) continue;
      const fs::path out =
          dir / cases[i].file.parent_path().filename() / tagged_name(cases[i].file, tag, m->stage);
      write_text(out, m->text);
      cases.push_back({cases[i].name + " [" + tag + "]", out, m->stage, false, false});
    }
  }
  return cases;
}

// ---------------------------------------------------------------------------

struct Verdict {
  bool compiles = true;
  int first_error_line = -1;  // -1: no error
  std::string first_error;
  // glslang could not parse its own built-in declarations (a compute shader
  // of GLSL 1.10 to 1.40): its first error is about those, not about the file.
  bool builtins_failed = false;
};

// Calls fn(0) ... fn(n - 1) on two threads: the machine has two cores, and
// each call mostly waits for a process.
void on_two_threads(std::size_t n, const std::function<void(std::size_t)>& fn) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) fn(i);
  };
  auto other = std::async(std::launch::async, work);
  work();
  other.get();
}

// Reads one glslangValidator message into `v` unless it has one already.
void take_message(const std::string& line, Verdict& v) {
  if (line.find("Unable to parse built-ins") != std::string::npos) v.builtins_failed = true;
  if (!line.starts_with("ERROR: ")) return;
  v.compiles = false;
  if (v.first_error_line >= 0) return;
  // "ERROR: 0:12: message", "ERROR: name:12: message" or "ERROR: Linking ...".
  static const std::regex located("^ERROR: [^ ]*:([0-9]+): (.*)$");
  std::smatch m;
  if (std::regex_match(line, m, located)) {
    v.first_error_line = std::stoi(m[1]);
    v.first_error = m[2];
  } else {
    v.first_error_line = 0;
    v.first_error = line.substr(7);
  }
}

// `glslangValidator -l -d -S STAGE FILE`: the stage linked alone, 1.10 without #version.
Verdict glslang_linked_verdict(const std::string& validator, const Case& c) {
  const CommandResult r =
      run_command(quoted(validator) + " -l -d -S " + c.stage + " " + quoted(c.file.string()));
  Verdict v;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) take_message(line, v);
  if (r.exit_code != 0 && v.compiles) {
    v.compiles = false;
    v.first_error = "(exit code " + std::to_string(r.exit_code) + ", no ERROR line) " + r.output;
  }
  return v;
}

// Whether glslangValidator knows the stage from the file's name.
bool glslang_names_stage(const fs::path& file) {
  const std::string ext = file.extension().string();
  return ext != ".vs" && ext != ".fs" && ext != ".gs";
}

// What `glslangValidator -l -d` says of every case. Starting it once per file
// costs up to 0.3 s (it parses its built-ins for every stage of a version
// afresh), so the files are first compiled in a few runs without -l, where
// each file's messages follow a line naming it; only the files that compile
// are then linked one by one. Files named for their stage go in two runs
// (the older and the newer versions), the others in one run per stage.
std::vector<Verdict> glslang_verdicts(const std::string& validator,
                                      const std::vector<Case>& cases) {
  std::vector<Verdict> out(cases.size());
  std::vector<std::size_t> named_stage;
  std::map<std::string, std::vector<std::size_t>> by_stage;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (glslang_names_stage(cases[i].file)) {
      named_stage.push_back(i);
    } else {
      by_stage[cases[i].stage].push_back(i);
    }
  }
  // Sorted by path, which starts with the version's folder.
  std::sort(named_stage.begin(), named_stage.end(), [&](std::size_t a, std::size_t b) {
    return cases[a].file.parent_path().filename() < cases[b].file.parent_path().filename();
  });
  const auto middle = named_stage.begin() + static_cast<long>(named_stage.size() / 2);
  std::vector<std::pair<std::string, std::vector<std::size_t>>> runs = {
      {"", {named_stage.begin(), middle}}, {"", {middle, named_stage.end()}}};
  runs.insert(runs.end(), by_stage.begin(), by_stage.end());
  on_two_threads(runs.size(), [&](std::size_t s) {
    const auto& [stage, indices] = runs[s];
    std::string command = quoted(validator) + " -d" + (stage.empty() ? "" : " -S " + stage);
    std::map<std::string, std::size_t> named;
    for (std::size_t i : indices) {
      command += " " + quoted(cases[i].file.string());
      named[cases[i].file.string()] = i;
    }
    const CommandResult r = run_command(command);
    std::istringstream lines(r.output);
    Verdict* current = nullptr;
    for (std::string line; std::getline(lines, line);) {
      if (auto it = named.find(line); it != named.end()) {
        current = &out[it->second];
      } else if (current != nullptr) {
        take_message(line, *current);
      }
    }
  });
  std::vector<std::size_t> compiled;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (out[i].compiles) compiled.push_back(i);
  }
  on_two_threads(compiled.size(), [&](std::size_t k) {
    out[compiled[k]] = glslang_linked_verdict(validator, cases[compiled[k]]);
  });
  return out;
}

// `shadergrade validate` on every case, in a few invocations. Its lines are
// "FILE:LINE: severity: message".
std::vector<Verdict> shadergrade_verdicts(const std::vector<Case>& cases, std::string& problems) {
  std::vector<Verdict> out(cases.size());
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < cases.size(); ++i) index[cases[i].file.string()] = i;
  static const std::regex message("^(.*):([0-9]+): (error|warning|note): (.*)$");
  // One process: each one parses glslang's built-ins of every version anew.
  constexpr std::size_t kBatch = 2000;
  for (std::size_t first = 0; first < cases.size(); first += kBatch) {
    std::string args = "validate";
    for (std::size_t i = first; i < std::min(cases.size(), first + kBatch); ++i) {
      args += " " + quoted(cases[i].file.string());
    }
    const CommandResult r = run_shadergrade(args);
    if (r.exit_code != 0 && r.exit_code != 1) {
      problems += "exit code " + std::to_string(r.exit_code) + " on the batch from " +
                  cases[first].name + ":\n" + r.output + "\n";
    }
    std::istringstream lines(r.output);
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_match(line, m, message) || index.count(m[1]) == 0) {
        problems += "unexpected line: " + line + "\n";
        continue;
      }
      Verdict& v = out[index[m[1]]];
      if (m[3] != "error") continue;
      if (v.compiles) {
        v.first_error_line = std::stoi(m[2]);
        v.first_error = m[4];
      }
      v.compiles = false;
    }
  }
  return out;
}

std::string describe(const Verdict& v) {
  if (v.compiles) return "compiles";
  return "error at line " + std::to_string(v.first_error_line) + ": " + v.first_error;
}

TEST(ValidateCorpus, CoversEveryVersionAndStage) {
  const std::map<std::string, std::set<std::string>> stages = {
      {"100", {"vert", "frag"}},
      {"110", {"vert", "frag"}},
      {"120", {"vert", "frag"}},
      {"130", {"vert", "frag"}},
      {"140", {"vert", "frag"}},
      {"150", {"vert", "frag", "geom"}},
      {"300es", {"vert", "frag"}},
      {"310es", {"vert", "frag", "comp"}},
      {"320es", {"vert", "frag", "geom", "tesc", "tese", "comp"}},
      {"330", {"vert", "frag", "geom"}},
      {"400", {"vert", "frag", "geom", "tesc", "tese"}},
      {"410", {"vert", "frag", "geom", "tesc", "tese"}},
      {"420", {"vert", "frag", "geom", "tesc", "tese"}},
      {"430", {"vert", "frag", "geom", "tesc", "tese", "comp"}},
      {"440", {"vert", "frag", "geom", "tesc", "tese", "comp"}},
      {"450", {"vert", "frag", "geom", "tesc", "tese", "comp"}},
      {"460", {"vert", "frag", "geom", "tesc", "tese", "comp"}},
  };
  std::map<std::string, std::set<std::string>> correct, broken;
  const std::vector<fs::path> files = corpus_files();
  for (const fs::path& f : files) {
    const std::string version = f.parent_path().filename().string();
    auto& into = f.filename().string().starts_with("err-") ? broken : correct;
    into[version].insert(stage_of(f));
  }
  EXPECT_GE(files.size(), 150u);
  for (const auto& [version, wanted] : stages) {
    for (const std::string& stage : wanted) {
      EXPECT_TRUE(correct[version].count(stage))
          << "no correct " << stage << " shader for " << version;
    }
    EXPECT_FALSE(broken[version].empty()) << "no broken shader for " << version;
  }
}

TEST(ValidateCorpus, AgreesWithGlslangValidator) {
  const std::string validator = glslang_validator();
  ASSERT_FALSE(validator.empty())
      << "glslangValidator is not on PATH; scripts/setup.sh --test installs it (glslang-tools)";
  TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Case> cases = build_cases(dir.path());
  std::string problems;
  // One process of ours beside glslangValidator's.
  auto ours_later =
      std::async(std::launch::async, [&] { return shadergrade_verdicts(cases, problems); });
  const std::vector<Verdict> theirs = glslang_verdicts(validator, cases);
  const std::vector<Verdict> ours = ours_later.get();
  EXPECT_EQ(problems, "");

  std::string table;
  std::string mislabelled;
  int disagreements = 0, rejected = 0, builtins_failed = 0;
  std::map<std::string, std::pair<int, int>> per_mutation;  // cases, rejected
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Verdict& a = ours[i];
    const Verdict& b = theirs[i];
    rejected += b.compiles ? 0 : 1;
    if (!cases[i].original) {
      const std::string tag = cases[i].name.substr(cases[i].name.rfind('['));
      ++per_mutation[tag].first;
      per_mutation[tag].second += b.compiles ? 0 : 1;
    }
    if (cases[i].original && b.compiles != cases[i].expect_valid) {
      mislabelled += "  " + cases[i].name + ": glslangValidator says " + describe(b) + "\n";
    }
    // glslang's line is then in its own built-ins: only the verdicts can agree.
    if (b.builtins_failed) ++builtins_failed;
    const bool lines_agree = b.builtins_failed || a.first_error_line == b.first_error_line;
    if (a.compiles == b.compiles && lines_agree) continue;
    ++disagreements;
    table += "  " + cases[i].name + " (" + cases[i].file.string() +
             ")\n    glslangValidator: " + describe(b) + "\n    shadergrade:      " + describe(a) +
             "\n";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%zu cases (%zu corpus files and their mutations), %d rejected by glslang (%d of them "
      "failing on its built-ins, verdicts compared only), %.1f s\n",
      cases.size(), corpus_files().size(), rejected, builtins_failed, seconds);
  for (const auto& [tag, counts] : per_mutation) {
    std::printf("  %-12s %3d mutants, %3d rejected\n", tag.c_str(), counts.first, counts.second);
  }
  EXPECT_EQ(mislabelled, "") << "corpus files whose name (err-*) says the opposite:\n"
                             << mislabelled;
  EXPECT_EQ(disagreements, 0) << disagreements << " of " << cases.size() << " cases disagree:\n"
                              << table;
  // The mutations must make mistakes, not only harmless edits.
  EXPECT_GT(rejected, static_cast<int>(cases.size()) / 2);
}

// glslangValidator honours `#line`; `validate` ignores it, as grading does,
// and reports the file's own lines, which is what an editor needs to jump to.
TEST(ValidateCommand, ReportsPhysicalLinesWhereGlslangHonoursLineDirectives) {
  const std::string validator = glslang_validator();
  ASSERT_FALSE(validator.empty());
  TempDir dir;
  const fs::path file = dir.path() / "lines.frag";
  write_text(file,
             "#version 330 core\n"
             "#line 100\n"
             "out vec4 color;\n"
             "void main() {\n"
             "  color = vec4(undeclared);\n"  // line 5 of the file
             "}\n");
  const CommandResult ours = run_shadergrade("validate " + quoted(file.string()));
  EXPECT_EQ(ours.exit_code, 1);
  EXPECT_NE(ours.output.find(file.string() + ":5: error: 'undeclared'"), std::string::npos)
      << ours.output;
  const Verdict theirs = glslang_linked_verdict(validator, {"lines", file, "frag"});
  EXPECT_EQ(theirs.first_error_line, 102) << theirs.first_error;

  // Every #line is ignored, a malformed one too: line numbers stay the file's.
  const fs::path malformed = dir.path() / "malformed.frag";
  write_text(malformed,
             "#version 330 core\n"
             "#line 10 5 6\n"
             "out vec4 color;\n"
             "void main() { color = vec4(1.0); }\n");
  const CommandResult passes = run_shadergrade("validate " + quoted(malformed.string()));
  EXPECT_EQ(passes.exit_code, 0) << passes.output;
  EXPECT_FALSE(glslang_linked_verdict(validator, {"malformed", malformed, "frag"}).compiles);
}

TEST(ValidateCommand, AllGoodIsSilentAndExitsZero) {
  const CommandResult r = run_shadergrade(
      "validate tests/validate/corpus/330/phong.vert tests/validate/corpus/330/phong.frag "
      "tests/validate/corpus/120/blur.frag.glsl tests/validate/corpus/120/point.vs "
      "tests/validate/corpus/450/reduce.comp tests/validate/corpus/300es/particles.frag");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
}

TEST(ValidateCommand, EveryErrorOfEveryFileAsFileLineError) {
  const CommandResult r = run_shadergrade(
      "validate tests/validate/corpus/330/err-undeclared.frag "
      "tests/validate/corpus/330/phong.frag tests/validate/corpus/110/err-no-main.frag");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("tests/validate/corpus/330/err-undeclared.frag:9: error: 'uKd' : "
                          "undeclared identifier"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("tests/validate/corpus/110/err-no-main.frag:0: error: Linking fragment "
                          "stage: Missing entry point"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("phong.frag"), std::string::npos) << r.output;
}

TEST(ValidateCommand, MissingFilesAndUnknownStagesAreNamedAndTheRestChecked) {
  TempDir dir;
  write_text(dir.path() / "notes.txt", "void main() {}\n");
  const std::string notes = (dir.path() / "notes.txt").string();
  const CommandResult r = run_shadergrade("validate missing.frag " + quoted(notes) +
                                          " tests/validate/corpus/330/err-undeclared.frag");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.frag:0: error: no such file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(notes + ":0: error: cannot tell the shader stage"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("err-undeclared.frag:9: error:"), std::string::npos) << r.output;
  // --stage names the stage of every file.
  const CommandResult staged = run_shadergrade("validate --stage frag " + quoted(notes));
  EXPECT_EQ(staged.exit_code, 0) << staged.output;
  EXPECT_EQ(run_shadergrade("validate --stage fragment " + quoted(notes)).exit_code, 2);
  EXPECT_EQ(run_shadergrade("validate").exit_code, 2);
}

TEST(ValidateCommand, TaskRulesLinkTheTasksShadersAndCheckTheInterface) {
  const CommandResult good = run_shadergrade(
      "validate --sheet exercises/sheet1 --task phong reference/sheet1/phong.vert "
      "reference/sheet1/phong.frag");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_EQ(good.output, "");

  TempDir dir;
  std::string frag = read_file(reference1_dir() / "phong.frag").value_or("");
  const std::size_t at = frag.find("uniform vec3 uKd;");
  ASSERT_NE(at, std::string::npos);
  frag.replace(at, 17, "uniform vec4 uKd;");
  write_text(dir.path() / "phong.frag", frag);
  const std::string shown = (dir.path() / "phong.frag").string();
  const CommandResult bad = run_shadergrade(
      "validate --sheet exercises/sheet1 --task phong "
      "reference/sheet1/phong.vert " +
      quoted(shown));
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(
      bad.output.find("uniform 'uKd' is declared as vec4 but the contract defines it as vec3"),
      std::string::npos)
      << bad.output;

  // The sheet's #version rule, which plain `validate` does not have.
  const CommandResult version = run_shadergrade(
      "validate --sheet exercises/sheet1 --task phong tests/validate/corpus/450/reduce.comp");
  EXPECT_EQ(version.exit_code, 1) << version.output;
  EXPECT_NE(version.output.find("reduce.comp:1: error: the shader declares `#version 450`"),
            std::string::npos)
      << version.output;
  EXPECT_EQ(run_shadergrade("validate tests/validate/corpus/450/reduce.comp").exit_code, 0);

  const CommandResult unknown =
      run_shadergrade("validate --sheet exercises/sheet1 --task nope reference/sheet1/phong.vert");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("no task 'nope'"), std::string::npos) << unknown.output;
}

// glslang prints its built-in declarations on stdout when they fail to parse,
// as they do for a compute shader of GLSL 1.10 to 1.40; none of that may reach
// the editor reading the messages.
TEST(ValidateCommand, OnlyMessagesEvenWhenGlslangsBuiltinsFail) {
  TempDir dir;
  const fs::path file = dir.path() / "old.comp";
  write_text(file, "#version 130\nlayout(local_size_x = 1) in;\nvoid main() {}\n");
  const CommandResult r = run_shadergrade("validate " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 1);
  std::istringstream lines(r.output);
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    EXPECT_TRUE(line.starts_with(file.string() + ":")) << line;
  }
  EXPECT_GT(n, 0);
  EXPECT_LT(n, 10) << r.output.substr(0, 2000);
}

// Inputs no shader is made of: each must end in a message and exit code 1 or
// 2, never in a crash or a hang.
TEST(ValidateCommand, NastyInputsGiveMessagesNotCrashes) {
  TempDir dir;
  const fs::path d = dir.path();
  std::map<std::string, std::string> files = {
      {"empty.frag", ""},
      {"blank.vert", "\n\n   \n"},
      {"nul.frag", std::string("#version 330 core\nvoid main() {\0}\n", 34)},
      {"binary.frag", std::string(4096, '\0')},
      {"parens.frag", "#version 330 core\nvoid main() { float x = " + std::string(2000000, '(')},
      {"braces.vert", "#version 330 core\nvoid main() " + std::string(200000, '{')},
      {"huge.frag", std::string(3u << 20, ' ')},
      {"utf8.frag", "#version 330 core\nvoid main() { float \xC3\x28 = 1.0; }\n"},
      {"utf16.frag", std::string("\xFF\xFE#\0v\0", 6)},
      {"endless-if.frag", "#version 330 core\n#if 1\nvoid main() {}\n"},
      {"macro.frag",
       "#version 330 core\n#define A A A\n#define B(x) B(x) x\nvoid main() { A; B(1); }\n"},
      {"version-only.comp", "#version 460"},
      {"bad-version.frag", "#version 99999999999999999999 core\nvoid main() {}\n"},
      {"include.frag", "#version 330 core\n#include \"other.glsl\"\nvoid main() {}\n"},
  };
  for (const auto& [name, text] : files) write_text(d / name, text);
  fs::create_directories(d / "folder.frag");
  mkfifo((d / "pipe.frag").c_str(), 0600);
  files["folder.frag"] = "";
  files["pipe.frag"] = "";

  for (const auto& [name, text] : files) {
    const std::string path = (d / name).string();
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = run_shadergrade("validate " + quoted(path));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << name << ": exit " << r.exit_code << "\n"
                                                      << r.output.substr(0, 2000);
    EXPECT_NE(r.output.find(path + ":"), std::string::npos) << name << ":\n"
                                                            << r.output.substr(0, 2000);
    EXPECT_NE(r.output.find("error: "), std::string::npos) << name;
    EXPECT_LT(seconds, 20) << name;
  }
}

// A Windows editor's byte-order mark is said, and the shader after it read.
TEST(ValidateCommand, AByteOrderMarkIsAWarning) {
  TempDir dir;
  const fs::path file = dir.path() / "bom.frag";
  write_text(file, "\xEF\xBB\xBF#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n");
  const CommandResult r = run_shadergrade("validate " + quoted(file.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":1: warning: the file starts with a UTF-8 byte-order"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace sg::e2e
