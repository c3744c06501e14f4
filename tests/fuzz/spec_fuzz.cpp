// Fuzzes the TOML parsers of the spec module: a sheet spec or grading file
// (parse_sheet), and the two shader catalogues (load_mistakes,
// load_alternatives), which read the same bytes from a file. Specs are
// written by tutors, but a broken one must give messages, never a crash.
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "shadergrade/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Relative paths resolve where the repository's own files make them mean
  // something: a grading file's `sheet` against grading/, a public sheet's
  // assets against exercises/sheet1/.
  const fs::path source = SHADERGRADE_SOURCE_DIR;
  const bool grading = text.find("grading") != std::string::npos;
  const fs::path dir = grading ? source / "grading" : source / "exercises" / "sheet1";
  (void)sg::parse_sheet(text, "fuzz.toml", dir);

  const fs::path catalogue = sg::fuzz::scratch_dir("spec") / "catalogue.toml";
  sg::fuzz::write_bytes(catalogue, data, size);
  (void)sg::load_mistakes(catalogue);
  (void)sg::load_alternatives(catalogue);
  return 0;
}
