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
#include "shadergrade/shared_library.hpp"

namespace sg::render {

namespace {

// The functions of libEGL this backend calls, taken once, when the first
// EGL context is made (shadergrade/shared_library.hpp): named as EGL names
// them without the prefix, so that egl().MakeCurrent(...) reads as
// eglMakeCurrent(...).
struct EglApi {
  decltype(&eglQueryString) QueryString = nullptr;
  decltype(&eglGetProcAddress) GetProcAddress = nullptr;
  decltype(&eglInitialize) Initialize = nullptr;
  decltype(&eglGetError) GetError = nullptr;
  decltype(&eglGetCurrentContext) GetCurrentContext = nullptr;
  decltype(&eglGetCurrentDisplay) GetCurrentDisplay = nullptr;
  decltype(&eglMakeCurrent) MakeCurrent = nullptr;
  decltype(&eglDestroyContext) DestroyContext = nullptr;
  decltype(&eglBindAPI) BindAPI = nullptr;
  decltype(&eglChooseConfig) ChooseConfig = nullptr;
  decltype(&eglCreateContext) CreateContext = nullptr;
  std::string error;  // why the library is unusable; empty when it is
};

const EglApi& egl() {
  static const EglApi api = [] {
    EglApi a;
    SharedLibrary library(SHADERGRADE_EGL_SONAME);
    a.QueryString = library.function<decltype(a.QueryString)>("eglQueryString");
    a.GetProcAddress = library.function<decltype(a.GetProcAddress)>("eglGetProcAddress");
    a.Initialize = library.function<decltype(a.Initialize)>("eglInitialize");
    a.GetError = library.function<decltype(a.GetError)>("eglGetError");
    a.GetCurrentContext = library.function<decltype(a.GetCurrentContext)>("eglGetCurrentContext");
    a.GetCurrentDisplay = library.function<decltype(a.GetCurrentDisplay)>("eglGetCurrentDisplay");
    a.MakeCurrent = library.function<decltype(a.MakeCurrent)>("eglMakeCurrent");
    a.DestroyContext = library.function<decltype(a.DestroyContext)>("eglDestroyContext");
    a.BindAPI = library.function<decltype(a.BindAPI)>("eglBindAPI");
    a.ChooseConfig = library.function<decltype(a.ChooseConfig)>("eglChooseConfig");
    a.CreateContext = library.function<decltype(a.CreateContext)>("eglCreateContext");
    a.error = library.error();
    return a;
  }();
  return api;
}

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
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl().GetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      egl().GetProcAddress("eglQueryDeviceStringEXT"));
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
    const char* client = egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        egl().GetProcAddress("eglGetPlatformDisplayEXT"));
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
    if (!egl().Initialize(d.display, &major, &minor)) {
      d.error = "eglInitialize failed on the " + d.platform + " (" +
                egl_error_name(egl().GetError()) + ")";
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
    if (egl().GetCurrentContext() == context_) {
      egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    egl().DestroyContext(display_, context_);
  }

  gl::ProcAddress get_proc_address(const char* name) const override {
    return egl().GetProcAddress(name);
  }
  std::string api() const override { return "egl"; }
  std::string description() const override {
    const char* version = egl().QueryString(display_, EGL_VERSION);
    const char* vendor = egl().QueryString(display_, EGL_VENDOR);
    return "EGL " + std::string(version ? version : "?") + " (" + (vendor ? vendor : "?") + "), " +
           platform_;
  }

 protected:
  bool bind(bool switching) override {
    if (egl().GetCurrentContext() == context_) {
      if (!switching) return true;
      // EGL still believes it current while OSMesa (or GLX) took Mesa's
      // current context over; binding again would be skipped, so release first.
      egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    return egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE;
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  std::string platform_;
};

// Whether this process made an EGL context; until then none can be current
// and libEGL need not be loaded to say so.
bool egl_context_made = false;

}  // namespace

void load_egl_library() { (void)egl(); }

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
  if (!egl().error.empty()) return single_error({}, 0, "EGL is not usable: " + egl().error);
  const Display& display = initialised_display(!driver.empty());
  if (display.display == EGL_NO_DISPLAY) return single_error({}, 0, display.error);

  const std::string wanted = "OpenGL " + std::to_string(request.gl_major) + "." +
                             std::to_string(request.gl_minor) + " core profile context";
  const char* extensions = egl().QueryString(display.display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    return single_error({}, 0,
                        "EGL on the " + display.platform +
                            " cannot make a context current without a surface "
                            "(EGL_KHR_surfaceless_context)");
  }
  if (!egl().BindAPI(EGL_OPENGL_API)) {
    return single_error({}, 0, "EGL on the " + display.platform + " offers no desktop OpenGL");
  }
  // No surface is ever made, so any config that renders OpenGL does; with
  // EGL_KHR_no_config_context none is needed at all.
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!egl().ChooseConfig(display.display, config_attributes, &config, 1, &count) || count < 1) {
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
  EGLContext context = egl().CreateContext(display.display, config, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    return single_error({}, 0,
                        "EGL could not create an " + wanted + " on the " + display.platform + " (" +
                            egl_error_name(egl().GetError()) +
                            "; softpipe offers at most 3.3, llvmpipe 4.5)");
  }
  egl_context_made = true;
  std::unique_ptr<GlContext> result =
      std::make_unique<EglContext>(display.display, context, display.platform);
  if (!result->make_current()) {
    return single_error({}, 0,
                        "eglMakeCurrent failed for a new " + wanted + " (" +
                            egl_error_name(egl().GetError()) + ")");
  }
  return result;
}

}  // namespace sg::render

namespace sg {

void release_egl_context() {
  if (!render::egl_context_made) return;
  const auto& api = render::egl();
  if (api.GetCurrentContext() != EGL_NO_CONTEXT) {
    api.MakeCurrent(api.GetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

}  // namespace sg
