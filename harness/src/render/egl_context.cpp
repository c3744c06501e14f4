// The EGL context: a core-profile context without any surface, on Mesa's
// surfaceless platform (EGL_MESA_platform_surfaceless) or, where that is
// missing, on the first suitable EGL device (EGL_EXT_device_enumeration).
// Both need no window system and no render node: without a GPU, Mesa falls
// back to its software drivers, as OSMesa always does.
//
// Software drivers: GALLIUM_DRIVER picks llvmpipe or softpipe as for OSMesa;
// on a machine with a GPU, EGL would use the GPU's driver instead, so asking
// for a software driver also sets LIBGL_ALWAYS_SOFTWARE. Both are read once,
// when Mesa creates the display's screen.
//
// The display is initialised once per process and never terminated:
// eglTerminate ends every context on it, including another backend's.

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "render/gl_context.hpp"

namespace sg::render {

namespace {

bool has_extension(const char* extensions, const char* name) {
  if (extensions == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = extensions; (p = std::strstr(p, name)) != nullptr; p += length) {
    const bool starts = p == extensions || p[-1] == ' ';
    const bool ends = p[length] == '\0' || p[length] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

std::string egl_error_name(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(error);
  }
}

struct Display {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;  // "surfaceless platform", "device platform"
  std::string error;     // why there is none
};

// The device platform's choice: a software device (llvmpipe) when software
// is asked for, else the first device.
EGLDisplay device_display(PFNEGLGETPLATFORMDISPLAYEXTPROC get_display, bool software) {
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  if (query_devices == nullptr) return EGL_NO_DISPLAY;
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count < 1) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  if (!query_devices(count, devices.data(), &count)) return EGL_NO_DISPLAY;
  EGLDeviceEXT chosen = devices[0];
  if (software && query_string != nullptr) {
    for (EGLint i = 0; i < count; ++i) {
      const char* extensions = query_string(devices[static_cast<std::size_t>(i)], EGL_EXTENSIONS);
      if (has_extension(extensions, "EGL_MESA_device_software")) {
        chosen = devices[static_cast<std::size_t>(i)];
        break;
      }
    }
  }
  return get_display(EGL_PLATFORM_DEVICE_EXT, chosen, nullptr);
}

// Once per process (see the top of the file).
const Display& initialised_display(bool software) {
  static const Display display = [software] {
    Display d;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (client == nullptr || get_display == nullptr) {
      d.error = "the EGL library offers no platform displays (EGL_EXT_platform_base)";
      return d;
    }
    if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
      d.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      d.platform = "surfaceless platform";
    }
    if (d.display == EGL_NO_DISPLAY && has_extension(client, "EGL_EXT_platform_device")) {
      d.display = device_display(get_display, software);
      d.platform = "device platform";
    }
    if (d.display == EGL_NO_DISPLAY) {
      d.error =
          "EGL has neither the surfaceless platform (EGL_MESA_platform_surfaceless) nor a "
          "device (EGL_EXT_platform_device); is Mesa's EGL (libegl-mesa0) installed?";
      return d;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d.display, &major, &minor)) {
      d.error =
          "eglInitialize failed on the " + d.platform + " (" + egl_error_name(eglGetError()) + ")";
      d.display = EGL_NO_DISPLAY;
    }
    return d;
  }();
  return display;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context, std::string platform)
      : display_(display), context_(context), platform_(std::move(platform)) {}
  ~EglContext() override {
    forget_current();
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
  }

  gl::ProcAddress get_proc_address(const char* name) const override {
    return eglGetProcAddress(name);
  }
  std::string api() const override { return "egl"; }
  std::string description() const override {
    const char* version = eglQueryString(display_, EGL_VERSION);
    const char* vendor = eglQueryString(display_, EGL_VENDOR);
    return "EGL " + std::string(version ? version : "?") + " (" + (vendor ? vendor : "?") + "), " +
           platform_;
  }

 protected:
  bool bind(bool switching) override {
    if (eglGetCurrentContext() == context_) {
      if (!switching) return true;
      // EGL still believes it current while OSMesa (or GLX) took Mesa's
      // current context over; binding again would be skipped, so release first.
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string platform_;
};

}  // namespace

Result<std::unique_ptr<GlContext>> create_egl_context(const ContextRequest& request) {
  const char* environment_driver = std::getenv("GALLIUM_DRIVER");
  const std::string driver = !request.gallium_driver.empty()
                                 ? request.gallium_driver
                                 : (environment_driver ? environment_driver : "");
  if (!request.gallium_driver.empty()) {
    if (request.gallium_driver != "llvmpipe" && request.gallium_driver != "softpipe") {
      return single_error({}, 0,
                          "unknown Gallium driver '" + request.gallium_driver +
                              "': the software drivers are llvmpipe and softpipe");
    }
    // Before the display exists, which is when Mesa reads them.
    setenv("GALLIUM_DRIVER", request.gallium_driver.c_str(), 1);
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
  }
  const Display& display = initialised_display(!driver.empty());
  if (display.display == EGL_NO_DISPLAY) return single_error({}, 0, display.error);

  const std::string wanted = "OpenGL " + std::to_string(request.gl_major) + "." +
                             std::to_string(request.gl_minor) + " core profile context";
  const char* extensions = eglQueryString(display.display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    return single_error({}, 0,
                        "EGL on the " + display.platform +
                            " cannot make a context current without a surface "
                            "(EGL_KHR_surfaceless_context)");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    return single_error({}, 0, "EGL on the " + display.platform + " offers no desktop OpenGL");
  }
  // No surface is ever made, so any config that renders OpenGL does; with
  // EGL_KHR_no_config_context none is needed at all.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display.display, config_attributes, &config, 1, &count) || count < 1) {
      return single_error({}, 0, "EGL on the " + display.platform + " has no OpenGL config");
    }
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               request.gl_major,
                               EGL_CONTEXT_MINOR_VERSION,
                               request.gl_minor,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  EGLContext context = eglCreateContext(display.display, config, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    return single_error({}, 0,
                        "EGL could not create an " + wanted + " on the " + display.platform + " (" +
                            egl_error_name(eglGetError()) +
                            "; softpipe offers at most 3.3, llvmpipe 4.5)");
  }
  std::unique_ptr<GlContext> result =
      std::make_unique<EglContext>(display.display, context, display.platform);
  if (!result->make_current()) {
    return single_error(
        {}, 0,
        "eglMakeCurrent failed for a new " + wanted + " (" + egl_error_name(eglGetError()) + ")");
  }
  return result;
}

}  // namespace sg::render
