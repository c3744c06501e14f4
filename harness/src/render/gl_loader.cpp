#include "render/gl_loader.hpp"

#include <cstdio>

namespace sg::gl {

std::string Functions::load(GetProcAddress get, void* user) {
  std::string missing;
  // ProcAddress is void (*)(), which converts to any function pointer type.
#define SG_GL_LOAD(type, name)                          \
  name = reinterpret_cast<type>(get("gl" #name, user)); \
  if (name == nullptr) missing += std::string(missing.empty() ? "" : ", ") + "gl" #name;
  SG_GL_FUNCTIONS(SG_GL_LOAD)
#undef SG_GL_LOAD
  return missing;
}

std::string error_name(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      break;
  }
  char text[32];
  std::snprintf(text, sizeof text, "GL error 0x%04X", error);
  return text;
}

}  // namespace sg::gl
