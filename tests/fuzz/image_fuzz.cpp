// Fuzzes read_image on PNG files, which libpng decodes inside the process
// (png_codec.cpp: its setjmp error handling, the transformations to RGB and
// the sample conversion). Other formats go to OpenImageIO's plugin and are
// not fuzzed here. An input without the PNG signature gets it prepended, so
// that every input reaches the decoder.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include "fuzz_support.hpp"
#include "shadergrade/image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> bytes;
  if (size < sizeof kSignature || std::memcmp(data, kSignature, sizeof kSignature) != 0) {
    bytes.assign(kSignature, kSignature + sizeof kSignature);
  }
  bytes.insert(bytes.end(), data, data + size);
  const std::filesystem::path file = sg::fuzz::scratch_dir("image") / "input.png";
  sg::fuzz::write_bytes(file, bytes.data(), bytes.size());
  (void)sg::read_image(file);
  return 0;
}
