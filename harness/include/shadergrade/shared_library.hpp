// A system library opened when it is first needed instead of linked: the GL
// libraries (libOSMesa brings libLLVM with it) and GLFW would otherwise load
// into every process, also those of the commands that never render or open
// a window. The build names each library by its soname.
#pragma once

#include <string>

namespace sg {

class SharedLibrary {
 public:
  // Opens `soname` with RTLD_GLOBAL, as a linked library would be seen by
  // the libraries Mesa loads after it. Never closed: Mesa's drivers keep
  // pointers into it until the process ends.
  explicit SharedLibrary(const char* soname);

  // One of the harness's own plugins (OpenImageIO, OpenCV, libarchive live
  // in them, so that a process that never needs them does not load them):
  // `file_name` where plugin_path finds it (the variable `env` overrides),
  // opened with RTLD_LOCAL, so that its symbols stay its own. `what` names
  // it in the messages ("the image plugin").
  static SharedLibrary plugin(const char* env, const char* file_name, const char* built,
                              const std::string& what);

  bool loaded() const { return handle_ != nullptr; }
  // Why it could not be opened, or which function it lacks.
  const std::string& error() const { return error_; }

  // The function `name` as the type of its declaration (F is a function
  // pointer type, e.g. decltype(&OSMesaMakeCurrent)); nullptr, noted in
  // error(), where the library lacks it.
  template <class F>
  F function(const char* name) {
    return reinterpret_cast<F>(symbol(name));
  }

 private:
  SharedLibrary() = default;
  void* symbol(const char* name);

  void* handle_ = nullptr;
  std::string soname_;
  std::string error_;
};

}  // namespace sg
