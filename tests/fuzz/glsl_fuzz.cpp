// Fuzzes the path a student's shader takes before anything is rendered: the
// byte preparation (BOM, line ends, NUL, UTF-16, size), the #version check,
// glslang's compile and link, the log parsing that addresses messages to the
// student's lines, the source index and the interface check. The input is
// one stage, the fragment shader unless it mentions gl_Position; the other
// stage is the reference phong shader, so that linking and the interface
// check see a realistic partner.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "glsl/source_text.hpp"
#include "shadergrade/glsl.hpp"
#include "shadergrade/spec.hpp"

namespace {

std::string read_reference(const char* name) {
  const std::filesystem::path file =
      std::filesystem::path(SHADERGRADE_SOURCE_DIR) / "reference" / "sheet1" / name;
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Sheet 1's contract, from its sheet: the interface a real check uses.
sg::ShaderInterface sheet1_contract() {
  auto sheet = sg::load_sheet(std::filesystem::path(SHADERGRADE_SOURCE_DIR) / "exercises/sheet1");
  if (!sheet) {
    std::fprintf(stderr, "%s", sheet.diagnostics().to_string().c_str());
    std::abort();
  }
  return sheet->interface;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sg::ShaderSource reference_vs{sg::ShaderStage::vertex, "reference/phong.vert",
                                             read_reference("phong.vert")};
  static const sg::ShaderSource reference_fs{sg::ShaderStage::fragment, "reference/phong.frag",
                                             read_reference("phong.frag")};
  static const sg::ShaderInterface contract = sheet1_contract();

  const std::string_view raw(reinterpret_cast<const char*>(data), size);
  const bool vertex = raw.find("gl_Position") != std::string_view::npos;
  sg::ShaderSource student;
  student.stage = vertex ? sg::ShaderStage::vertex : sg::ShaderStage::fragment;
  student.path = vertex ? "student/sheet1/fuzz.vert" : "student/sheet1/fuzz.frag";
  student.text = std::string(raw);

  const sg::ValidationResult result = vertex
                                          ? sg::validate_program(student, reference_fs, contract)
                                          : sg::validate_program(reference_vs, student, contract);
  (void)result;

  // The pieces validate_program uses only partly: the index's lookups of a
  // name it did not declare, and the printable form of the raw bytes.
  const sg::glsl::PreparedSource prepared = sg::glsl::prepare_source(student.path, raw);
  const sg::glsl::SourceIndex index(prepared.text);
  (void)index.find_declaration("uKd", {"uniform"});
  (void)index.find_identifier("main");
  (void)sg::glsl::sanitize_utf8(raw.substr(0, 4096));
  return 0;
}
