#include "shadergrade/shared_library.hpp"

#include <dlfcn.h>

namespace sg {

SharedLibrary::SharedLibrary(const char* soname) : soname_(soname) {
  handle_ = dlopen(soname, RTLD_NOW | RTLD_GLOBAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    error_ = "cannot load " + soname_ + (why ? std::string(": ") + why : std::string());
  }
}

void* SharedLibrary::symbol(const char* name) {
  if (handle_ == nullptr) return nullptr;
  void* found = dlsym(handle_, name);
  if (found == nullptr && error_.empty()) error_ = soname_ + " has no " + name;
  return found;
}

}  // namespace sg
