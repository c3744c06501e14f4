#include "render/gl_context.hpp"

namespace sg::render {

namespace {

// The context last made current on this thread through make_current(). A
// window's context (the viewer's, made current by GLFW) is not tracked
// here; the OSMesa and EGL contexts also ask their API (see bind()).
thread_local const GlContext* current_context = nullptr;

}  // namespace

GlContext::~GlContext() = default;

bool GlContext::make_current() {
  const bool switching = current_context != this;
  if (!bind(switching)) {
    current_context = nullptr;
    return false;
  }
  current_context = this;
  return true;
}

void GlContext::forget_current() {
  if (current_context == this) current_context = nullptr;
}

}  // namespace sg::render
