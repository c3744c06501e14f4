#include "cli_common.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <vector>

#include "shadergrade/files.hpp"

namespace sg::cli {

void print_diagnostics(const Diagnostics& diagnostics) {
  for (const auto& d : diagnostics) std::cerr << d.to_string() << "\n";
}

bool write_output(const std::filesystem::path& path, const std::string& text) {
  const Diagnostics d = write_file_atomically(path, {text});
  print_diagnostics(d);
  return !d.has_errors();
}

bool use_color(const std::string& mode) {
  if (mode == "always") return true;
  if (mode == "never") return false;
  return std::getenv("NO_COLOR") == nullptr && isatty(STDOUT_FILENO) != 0;
}

namespace {

// sheet1 in `exercises`, or the only sheet there; "" when neither.
std::string sheet_in(const std::filesystem::path& exercises) {
  std::error_code ec;
  const std::filesystem::path first = exercises / "sheet1";
  if (std::filesystem::exists(first / "sheet.toml", ec)) return first.generic_string();
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(exercises, ec)) {
    if (std::filesystem::exists(entry.path() / "sheet.toml", ec)) {
      found.push_back(entry.path().generic_string());
    }
  }
  return found.size() == 1 ? found.front() : "";
}

}  // namespace

std::string default_sheet() {
  if (std::string here = sheet_in("exercises"); !here.empty()) return here;
  // The installed command (the .deb: bin/shadergrade and
  // share/shadergrade/exercises) run outside a repository or kit.
  std::error_code ec;
  if (!std::filesystem::exists("exercises", ec)) {
    const auto bin = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
    if (!ec) {
      if (std::string installed = sheet_in(bin.parent_path() / "share/shadergrade/exercises");
          !installed.empty())
        return installed;
    }
  }
  return "exercises/sheet1";
}

void add_common(CLI::App* app, CommonOptions& common) {
  app->add_option("--sheet", common.sheet, "sheet folder or spec file")->capture_default_str();
  app->add_option("--driver", common.driver, "Mesa Gallium driver: llvmpipe (default) or softpipe")
      ->check(CLI::IsMember({"", "llvmpipe", "softpipe"}));
  app->add_option("--backend", common.backend,
                  "how to make the GL context: osmesa, egl, or auto (OSMesa where it works, "
                  "else EGL)")
      ->capture_default_str()
      ->check(CLI::IsMember(backend_names()));
  app->add_option("--threads", common.threads, "threads for the FLIP filters")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app->add_option("--time-limit", common.time_limit,
                  "seconds one compile or render may take before the run is stopped")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 3600.0));
}

GraderOptions grader_options(const CommonOptions& common) {
  GraderOptions options;
  options.backend.gallium_driver = common.driver;
  options.backend.backend = common.backend;
  options.flip_threads = common.threads;
  return options;
}

}  // namespace sg::cli
