#include "viewer/glfw_library.hpp"

#include "shadergrade/shared_library.hpp"

namespace sg::cli {

const GlfwApi& glfw() {
  static const GlfwApi api = [] {
    GlfwApi a;
    SharedLibrary library(SHADERGRADE_GLFW_SONAME);
#define SG_TAKE(name) a.name = library.function<decltype(a.name)>("glfw" #name)
    SG_TAKE(Init);
    SG_TAKE(Terminate);
    SG_TAKE(WindowHint);
    SG_TAKE(CreateWindow);
    SG_TAKE(DestroyWindow);
    SG_TAKE(MakeContextCurrent);
    SG_TAKE(GetProcAddress);
    SG_TAKE(SwapBuffers);
    SG_TAKE(WaitEvents);
    SG_TAKE(WaitEventsTimeout);
    SG_TAKE(PostEmptyEvent);
    SG_TAKE(WindowShouldClose);
    SG_TAKE(SetWindowShouldClose);
    SG_TAKE(SetWindowTitle);
    SG_TAKE(GetFramebufferSize);
    SG_TAKE(GetCursorPos);
    SG_TAKE(SetWindowUserPointer);
    SG_TAKE(GetWindowUserPointer);
    SG_TAKE(SetKeyCallback);
    SG_TAKE(SetMouseButtonCallback);
    SG_TAKE(SetCursorPosCallback);
#undef SG_TAKE
    a.error = library.error();
    return a;
  }();
  return api;
}

}  // namespace sg::cli
