#include "e2e_support.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace sg {
// Names a catalogue entry in test listings instead of dumping its bytes.
void PrintTo(const AlternativeSpec& alternative, std::ostream* out) {
  *out << alternative.task << "/" << alternative.id;
}
}  // namespace sg

namespace sg::e2e {

namespace fs = std::filesystem;

// A spec that does not load ends the binary, since every test using it
// would fail for the same reason.
std::unique_ptr<Grader> make_grader(const std::filesystem::path& spec,
                                    const std::function<void(SheetSpec&, GraderOptions&)>& adjust) {
  auto sheet = load_sheet(spec);
  if (!sheet) {
    std::fprintf(stderr, "%s", sheet.diagnostics().to_string().c_str());
    std::abort();
  }
  GraderOptions options;
  options.include_hidden = true;
  options.flip_threads = 2;
  options.cache_dir = SHADERGRADE_TEST_CACHE;
  if (adjust) adjust(sheet.value(), options);
  return std::make_unique<Grader>(std::move(sheet.value()), options);
}

namespace {

std::unique_ptr<Grader> make_grader_on(const std::filesystem::path& spec,
                                       const std::string& backend) {
  return make_grader(spec, [&](SheetSpec&, GraderOptions& options) {
    options.backend.backend = backend;
    // Both on llvmpipe, as the references were made, also beside a GPU (which
    // EGL would take); a driver named in the environment is left alone.
    if (backend == "egl" && std::getenv("GALLIUM_DRIVER") == nullptr) {
      options.backend.gallium_driver = "llvmpipe";
    }
  });
}

}  // namespace

// The shared graders live as long as the process and are never destroyed:
// with an OSMesa and an EGL context in one process, destroying them from a
// static destructor runs after Mesa's own exit handler has terminated the
// EGL display, and OSMesaMakeCurrent then crashes inside Mesa. (A command
// has one grader, destroyed before main returns.)
Grader& sheet1_grader() {
  static Grader* grader = make_grader(sheet1_dir()).release();
  return *grader;
}

Grader& grading1_grader() {
  static Grader* grader = make_grader(grading1_file()).release();
  return *grader;
}

Grader& grading_grader_on(const std::string& sheet, const std::string& backend) {
  static auto* graders = new std::map<std::string, Grader*>;
  Grader*& grader = (*graders)[sheet + "/" + backend];
  if (grader == nullptr) {
    grader = make_grader_on(source_dir() / "grading" / (sheet + ".toml"), backend).release();
  }
  return *grader;
}

Grader& sheet2_grader() {
  static Grader* grader = make_grader(sheet2_dir()).release();
  return *grader;
}

Grader& grading2_grader() {
  static Grader* grader = make_grader(grading2_file()).release();
  return *grader;
}

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::map<std::string, std::string> csv_rows_by_first_field(const std::string& csv) {
  std::map<std::string, std::string> out;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) out[line.substr(0, line.find(','))] = line;
  return out;
}

void copy_shaders(const std::vector<std::filesystem::path>& from, const std::filesystem::path& to) {
  std::filesystem::create_directories(to);
  for (const auto& dir : from) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.is_regular_file()) {
        std::filesystem::copy_file(e.path(), to / e.path().filename(),
                                   std::filesystem::copy_options::overwrite_existing);
      }
    }
  }
}

CommandResult run_command(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

CommandResult run_shadergrade(const std::string& arguments, const std::string& environment) {
  // Check runs share the test binary's reference cache (keyed by content).
  std::string args = arguments;
  if (args.rfind("check", 0) == 0) args += std::string(" --cache '") + SHADERGRADE_TEST_CACHE + "'";
  return run_command("cd '" + source_dir().string() + "' && " + environment + " '" +
                     SHADERGRADE_BINARY + "' " + args);
}

}  // namespace sg::e2e
