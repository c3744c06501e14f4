// unpack_submission and write_zip as the rest of the harness calls them:
// they open the archive plugin on first use and call its functions (see
// archive_plugin.hpp for why archives live in a plugin).
#include <dlfcn.h>

#include <string>

#include "archive_plugin.hpp"
#include "shadergrade/files.hpp"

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
    const std::string path =
        plugin_path("SHADERGRADE_ARCHIVE_PLUGIN", kPluginName, SHADERGRADE_ARCHIVE_PLUGIN);
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      p.error = "cannot load the archive plugin " + path + (why ? std::string(": ") + why : "");
      return p;
    }
    using Entry = const ArchiveFunctions* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "sg_archive_functions"));
    p.functions = entry ? entry() : nullptr;
    if (p.functions == nullptr || !p.functions->unpack || !p.functions->write) {
      p.error = "the archive plugin " + path + " lacks its entry point";
      p.functions = nullptr;
    }
    return p;
  }();
  return loaded;
}

}  // namespace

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
