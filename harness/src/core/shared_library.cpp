#include "shadergrade/shared_library.hpp"

#include <dlfcn.h>

#include "shadergrade/files.hpp"

namespace sg {

SharedLibrary::SharedLibrary(const char* soname) : soname_(soname) {
  handle_ = dlopen(soname, RTLD_NOW | RTLD_GLOBAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    error_ = "cannot load " + soname_ + (why ? std::string(": ") + why : std::string());
  }
}

SharedLibrary SharedLibrary::plugin(const char* env, const char* file_name, const char* built,
                                    const std::string& what) {
  SharedLibrary library;
  const std::string path = plugin_path(env, file_name, built);
  library.soname_ = what + " " + path;
  library.handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library.handle_ == nullptr) {
    const char* why = dlerror();
    library.error_ = "cannot load " + library.soname_ + (why ? std::string(": ") + why : "");
  }
  return library;
}

void* SharedLibrary::symbol(const char* name) {
  if (handle_ == nullptr) return nullptr;
  void* found = dlsym(handle_, name);
  if (found == nullptr && error_.empty()) error_ = soname_ + " has no " + name;
  return found;
}

}  // namespace sg
