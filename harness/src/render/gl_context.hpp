// A headless OpenGL core-profile context: the only part of a GL backend that
// differs between OSMesa and EGL. Everything drawn goes to the backend's own
// framebuffer object, so a context needs no surface; the backend (see
// gl_backend.hpp) does all the GL work through get_proc_address.
#pragma once

#include <memory>
#include <string>

#include "render/gl_loader.hpp"
#include "shadergrade/diagnostics.hpp"

namespace sg::render {

struct ContextRequest {
  int gl_major = 3;  // core profile, at least this version
  int gl_minor = 3;
  // "llvmpipe" or "softpipe" to force Mesa's software drivers (through
  // GALLIUM_DRIVER, and LIBGL_ALWAYS_SOFTWARE for EGL); "" for the default
  // (OSMesa: llvmpipe; EGL: the GPU's driver where there is one).
  std::string gallium_driver;
};

class GlContext {
 public:
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  // Destroys the context (the subclass does, after releasing it).
  virtual ~GlContext();

  // Makes this context current on the calling thread, unless it already is.
  // Several contexts (OSMesa's, EGL's, a viewer's window) share Mesa's one
  // current context per thread, and each API only knows its own, so whether
  // this one is current is tracked here across all of them.
  bool make_current();

  // A GL function of this context's driver (GL 1.1's included), or nullptr.
  virtual gl::ProcAddress get_proc_address(const char* name) const = 0;

  virtual std::string api() const = 0;  // "osmesa" or "egl"
  // The API's own words, e.g. "EGL 1.5 (Mesa Project), surfaceless platform".
  virtual std::string description() const = 0;

 protected:
  // The API's make-current call; `switching` when another context (of any
  // API) was made current since this one was.
  virtual bool bind(bool switching) = 0;
  // Called by subclasses' destructors before they destroy the context.
  void forget_current();
};

// Both fail with a message that says why (library missing at build time, no
// display, no core profile of that version).
Result<std::unique_ptr<GlContext>> create_osmesa_context(const ContextRequest& request);
Result<std::unique_ptr<GlContext>> create_egl_context(const ContextRequest& request);

// Open the API's library (once; the first context would) without making a
// context. Nothing where this build has no such backend.
void load_osmesa_library();
void load_egl_library();

// Whether this build has the OSMesa backend (libOSMesa was found by CMake).
bool osmesa_built();

}  // namespace sg::render
