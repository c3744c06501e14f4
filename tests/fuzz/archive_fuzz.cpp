// Fuzzes the unpacking of a student's archive (unpack_submission), the one
// parser here whose input comes straight from students. The bytes are a .zip
// unless they look like a gzip or tar stream, then a .tar.gz; the limits are
// small so that one run stays fast, and the refusals of oversized entries
// are reached with small inputs.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "shadergrade/submissions.hpp"

namespace {

bool looks_like_tar_gz(const std::uint8_t* data, std::size_t size) {
  const bool gzip = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  const bool tar = size >= 262 && std::memcmp(data + 257, "ustar", 5) == 0;
  return gzip || tar;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  // Without its plugin every input would be refused alike, and the fuzzer
  // would pass having read nothing.
  if (!sg::archive_plugin_error().empty()) {
    std::fprintf(stderr, "%s\n", sg::archive_plugin_error().c_str());
    std::abort();
  }
  const fs::path& dir = sg::fuzz::scratch_dir("archive");
  sg::Submission s;
  s.kind = looks_like_tar_gz(data, size) ? sg::Submission::Kind::tar_gz : sg::Submission::Kind::zip;
  s.name = s.kind == sg::Submission::Kind::zip ? "student.zip" : "student.tar.gz";
  s.id = sg::submission_id(s.name);
  s.source = dir / s.name;
  sg::fuzz::write_bytes(s.source, data, size);

  sg::UnpackLimits limits;
  limits.max_total_bytes = 1u << 20;
  limits.max_file_bytes = 256u << 10;
  limits.max_entries = 64;
  const fs::path work = dir / "work";
  if (auto unpacked = sg::unpack_submission(s, work, limits)) {
    (void)sg::submission_content_hash(*unpacked);
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  return 0;
}
