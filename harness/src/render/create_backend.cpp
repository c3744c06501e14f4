// Choosing a backend by name. "auto" prefers OSMesa, which the reference
// images were made with, and takes EGL where OSMesa is missing (not built,
// or a Mesa of 25.1 or later without libOSMesa) or cannot make a context.

#include <utility>

#include "render/gl_backend.hpp"
#include "render/gl_context.hpp"

namespace sg {

namespace {

Result<std::unique_ptr<Backend>> on(const BackendOptions& options,
                                    render::GlBackend::ContextFactory factory) {
  auto backend = render::GlBackend::create(options, factory);
  if (!backend.ok()) return std::move(backend.diagnostics());
  std::unique_ptr<Backend> base = std::move(backend.value());
  return Result<std::unique_ptr<Backend>>(std::move(base), std::move(backend.diagnostics()));
}

// The errors' messages, joined: for one line that names both backends.
std::string messages(const Diagnostics& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    if (d.severity != Severity::error) continue;
    text += (text.empty() ? "" : "; ") + d.message;
  }
  return text;
}

}  // namespace

const std::vector<std::string>& backend_names() {
  static const std::vector<std::string> names = {"auto", "osmesa", "egl"};
  return names;
}

Result<std::unique_ptr<Backend>> create_osmesa_backend(const BackendOptions& options) {
  return on(options, render::create_osmesa_context);
}

Result<std::unique_ptr<Backend>> create_egl_backend(const BackendOptions& options) {
  return on(options, render::create_egl_context);
}

void load_backend_library(const std::string& name) {
  if (name == "osmesa") render::load_osmesa_library();
  if (name == "egl") render::load_egl_library();
}

Result<std::unique_ptr<Backend>> create_backend(const BackendOptions& options) {
  if (options.backend == "osmesa") return create_osmesa_backend(options);
  if (options.backend == "egl") return create_egl_backend(options);
  if (options.backend != "auto" && !options.backend.empty()) {
    return single_error({}, 0,
                        "unknown backend '" + options.backend + "': use auto, osmesa or egl");
  }
  auto osmesa = create_osmesa_backend(options);
  if (osmesa.ok()) return osmesa;
  auto egl = create_egl_backend(options);
  if (egl.ok()) return egl;
  Diagnostics both;
  both.error({}, 0,
             "no backend could render. OSMesa: " + messages(osmesa.diagnostics()) +
                 ". EGL: " + messages(egl.diagnostics()));
  return both;
}

}  // namespace sg
