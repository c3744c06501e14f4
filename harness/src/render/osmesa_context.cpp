// The OSMesa context: Mesa's off-screen API (removed from Mesa in 25.1).
// Built only where CMake found libOSMesa; elsewhere creating one is an error
// that names the EGL backend instead. The library is opened with the first
// context (shadergrade/shared_library.hpp), not linked.

#include <cstdlib>
#include <vector>

#include "render/gl_context.hpp"

#ifdef SHADERGRADE_HAVE_OSMESA
#include <GL/osmesa.h>

#include "shadergrade/shared_library.hpp"
#endif

namespace sg::render {

#ifdef SHADERGRADE_HAVE_OSMESA

bool osmesa_built() { return true; }

namespace {

constexpr int kDummySize = 16;

// The five functions of libOSMesa this backend calls, taken once.
struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetCurrentContext) get_current_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  std::string error;  // why the library is unusable; empty when it is
};

const OsmesaApi& osmesa() {
  static const OsmesaApi api = [] {
    OsmesaApi a;
    SharedLibrary library(SHADERGRADE_OSMESA_SONAME);
    a.create_context_attribs =
        library.function<decltype(a.create_context_attribs)>("OSMesaCreateContextAttribs");
    a.destroy_context = library.function<decltype(a.destroy_context)>("OSMesaDestroyContext");
    a.make_current = library.function<decltype(a.make_current)>("OSMesaMakeCurrent");
    a.get_current_context =
        library.function<decltype(a.get_current_context)>("OSMesaGetCurrentContext");
    a.get_proc_address = library.function<decltype(a.get_proc_address)>("OSMesaGetProcAddress");
    a.error = library.error();
    return a;
  }();
  return api;
}

class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(OSMesaContext context)
      : context_(context), dummy_buffer_(static_cast<std::size_t>(kDummySize) * kDummySize * 4) {}
  ~OsmesaContext() override {
    forget_current();
    osmesa().destroy_context(context_);
  }

  gl::ProcAddress get_proc_address(const char* name) const override {
    return osmesa().get_proc_address(name);  // OSMESAproc is void (*)() too
  }
  std::string api() const override { return "osmesa"; }
  std::string description() const override {
    return "OSMesa " + std::to_string(OSMESA_MAJOR_VERSION) + "." +
           std::to_string(OSMESA_MINOR_VERSION);
  }

 protected:
  bool bind(bool switching) override {
    // OSMesaGetCurrentContext reads Mesa's current context, which a GLX or
    // EGL context in the same process replaces.
    if (!switching && osmesa().get_current_context() == context_) return true;
    return osmesa().make_current(context_, dummy_buffer_.data(), GL_UNSIGNED_BYTE, kDummySize,
                             kDummySize) == GL_TRUE;
  }

 private:
  OSMesaContext context_;
  // The buffer OSMesa calls the default framebuffer. Nothing is drawn into it
  // (scenes go to the backend's FBO) but MakeCurrent needs one.
  std::vector<unsigned char> dummy_buffer_;
};

}  // namespace

Result<std::unique_ptr<GlContext>> create_osmesa_context(const ContextRequest& request) {
  // Mesa 22.3's OSMesa crashes (instead of failing) on a driver name it does
  // not know, so only the two software drivers it has are let through, from
  // the request or from the environment.
  const char* environment_driver = std::getenv("GALLIUM_DRIVER");
  const std::string driver = !request.gallium_driver.empty()
                                 ? request.gallium_driver
                                 : (environment_driver ? environment_driver : "");
  if (!driver.empty() && driver != "llvmpipe" && driver != "softpipe") {
    return single_error({}, 0,
                        "unknown Gallium driver '" + driver + "'" +
                            (request.gallium_driver.empty() ? " (from GALLIUM_DRIVER)" : "") +
                            ": OSMesa offers llvmpipe and softpipe");
  }
  if (!osmesa().error.empty()) {
    return single_error({}, 0, "OSMesa is not usable: " + osmesa().error + "; use --backend egl");
  }
  if (!request.gallium_driver.empty()) {
    // Must happen before Mesa creates its screen, i.e. before the first context.
    setenv("GALLIUM_DRIVER", request.gallium_driver.c_str(), 1);
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,  // depth lives in the FBO
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            request.gl_major,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            request.gl_minor,
                            0};
  const std::string wanted = "OpenGL " + std::to_string(request.gl_major) + "." +
                             std::to_string(request.gl_minor) + " core profile context";
  const std::string driver_text = request.gallium_driver.empty()
                                      ? std::string("Mesa's default driver")
                                      : "GALLIUM_DRIVER=" + request.gallium_driver;
  OSMesaContext context = osmesa().create_context_attribs(attributes, nullptr);
  if (context == nullptr) {
    return single_error({}, 0,
                        "OSMesa could not create an " + wanted + " with " + driver_text +
                            " (softpipe offers at most 3.3, llvmpipe 4.5)");
  }
  std::unique_ptr<GlContext> result = std::make_unique<OsmesaContext>(context);
  if (!result->make_current()) {
    return single_error({}, 0, "OSMesaMakeCurrent failed for a new " + wanted);
  }
  return result;
}

void load_osmesa_library() { (void)osmesa(); }

#else  // no OSMesa in this build

void load_osmesa_library() {}

bool osmesa_built() { return false; }

Result<std::unique_ptr<GlContext>> create_osmesa_context(const ContextRequest&) {
  return single_error({}, 0,
                      "this build has no OSMesa backend (libOSMesa was not found when it was "
                      "configured, and Mesa 25.1 and later do not have it): use --backend egl");
}

#endif

}  // namespace sg::render
