// unpack_submission and write_zip as the rest of the harness calls them:
// they open the archive plugin on first use and call its functions (see
// archive_plugin.hpp for why archives live in a plugin).
#include <string>

#include "archive_plugin.hpp"
#include "shadergrade/shared_library.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPluginName = "libshadergrade_archive.so";

struct LoadedPlugin {
  const ArchiveFunctions* functions = nullptr;
  std::string error;  // why it could not be loaded
};

const LoadedPlugin& plugin() {
  static const LoadedPlugin loaded = [] {
    LoadedPlugin p;
    SharedLibrary plugin = SharedLibrary::plugin("SHADERGRADE_ARCHIVE_PLUGIN", kPluginName,
                                                 SHADERGRADE_ARCHIVE_PLUGIN, "the archive plugin");
    const auto entry = plugin.function<decltype(&sg_archive_functions)>("sg_archive_functions");
    p.functions = entry ? entry() : nullptr;
    if (p.functions == nullptr || !p.functions->unpack || !p.functions->write) {
      p.error = plugin.loaded() && entry ? "the archive plugin has no functions" : plugin.error();
      p.functions = nullptr;
    }
    return p;
  }();
  return loaded;
}

}  // namespace

const std::string& archive_plugin_error() { return plugin().error; }

Result<fs::path> unpack_submission(const Submission& s, const fs::path& work_dir,
                                   const UnpackLimits& limits) {
  const LoadedPlugin& p = plugin();
  if (p.functions == nullptr) return single_error(s.source.string(), 0, p.error);
  return p.functions->unpack(s, work_dir, limits);
}

Diagnostics write_zip(const fs::path& folder, const fs::path& zip) {
  const LoadedPlugin& p = plugin();
  if (p.functions == nullptr) return single_error(zip.string(), 0, p.error);
  return p.functions->write(folder, zip);
}

}  // namespace sg
