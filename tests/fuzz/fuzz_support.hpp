// What the fuzz targets share: a scratch folder of their own, for the
// parsers that take a path rather than bytes.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace sg::fuzz {

// A folder for this process alone (the process id in its name, since
// libFuzzer may run several jobs at once), made on first use and removed
// when the process exits normally.
inline const std::filesystem::path& scratch_dir(const std::string& target) {
  static const std::filesystem::path dir = [&] {
    auto d = std::filesystem::temp_directory_path() /
             ("shadergrade-fuzz-" + target + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }();
  static const bool cleanup_registered = [] {
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    });
    return true;
  }();
  (void)cleanup_registered;
  return dir;
}

inline void write_bytes(const std::filesystem::path& path, const std::uint8_t* data,
                        std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace sg::fuzz
