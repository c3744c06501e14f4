// Every OpenGL entry point the backend calls, GL 1.1's included, fetched
// through the context's GetProcAddress (OSMesa's or EGL's).
//
// Nothing is linked against a GL library: libOSMesa's exported gl* symbols
// and glvnd's libOpenGL would clash in one process (the first one linked
// would win for both contexts), and a machine without OSMesa links nothing
// for GL 1.1. Both Mesa's OSMesaGetProcAddress and eglGetProcAddress
// (EGL_KHR_get_all_proc_addresses) return GL 1.1 functions too.
#pragma once

#include <GL/gl.h>     // the GL 1.1 prototypes, only for their types
#include <GL/glext.h>  // the PFN... types of GL 1.2 and later

#include <string>

namespace sg::gl {

// X(type, name): every function the backend calls. The member is the name
// without the "gl" prefix, called as gl.CreateShader(...). GL 1.1 has no PFN
// types in glext.h, so theirs are taken from gl.h's prototypes.
#define SG_GL_FUNCTIONS(X)                                     \
  X(decltype(&::glBindTexture), BindTexture)                   \
  X(decltype(&::glClear), Clear)                               \
  X(decltype(&::glClearColor), ClearColor)                     \
  X(decltype(&::glClearDepth), ClearDepth)                     \
  X(decltype(&::glCullFace), CullFace)                         \
  X(decltype(&::glDeleteTextures), DeleteTextures)             \
  X(decltype(&::glDepthFunc), DepthFunc)                       \
  X(decltype(&::glDisable), Disable)                           \
  X(decltype(&::glDrawBuffer), DrawBuffer)                     \
  X(decltype(&::glDrawElements), DrawElements)                 \
  X(decltype(&::glEnable), Enable)                             \
  X(decltype(&::glFinish), Finish)                             \
  X(decltype(&::glFrontFace), FrontFace)                       \
  X(decltype(&::glGenTextures), GenTextures)                   \
  X(decltype(&::glGetError), GetError)                         \
  X(decltype(&::glGetIntegerv), GetIntegerv)                   \
  X(decltype(&::glGetString), GetString)                       \
  X(decltype(&::glPixelStorei), PixelStorei)                   \
  X(decltype(&::glReadBuffer), ReadBuffer)                     \
  X(decltype(&::glReadPixels), ReadPixels)                     \
  X(decltype(&::glTexImage2D), TexImage2D)                     \
  X(decltype(&::glTexParameteri), TexParameteri)               \
  X(decltype(&::glViewport), Viewport)                         \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)           \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                           \
  X(PFNGLBINDFRAGDATALOCATIONPROC, BindFragDataLocation)       \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                 \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)               \
  X(PFNGLBINDSAMPLERPROC, BindSampler)                         \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                 \
  X(PFNGLBUFFERDATAPROC, BufferData)                           \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)   \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)         \
  X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)           \
  X(PFNGLDETACHSHADERPROC, DetachShader)                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)       \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                   \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                           \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                 \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)               \
  X(PFNGLGENSAMPLERSPROC, GenSamplers)                         \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                 \
  X(PFNGLGETACTIVEUNIFORMPROC, GetActiveUniform)               \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETUNIFORMFVPROC, GetUniformfv)                       \
  X(PFNGLGETUNIFORMIVPROC, GetUniformiv)                       \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)         \
  X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)             \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                             \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                             \
  X(PFNGLUNIFORM2FVPROC, Uniform2fv)                           \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                           \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                           \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)               \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)               \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)

// What a context's GetProcAddress returns, cast to the real type.
using ProcAddress = void (*)();
using GetProcAddress = ProcAddress (*)(const char* name, void* user);

struct Functions {
#define SG_GL_DECLARE(type, name) type name = nullptr;
  SG_GL_FUNCTIONS(SG_GL_DECLARE)
#undef SG_GL_DECLARE

  // Fetches every entry point through `get` (called with `user`) while the
  // context is current. Returns the names of those it did not get
  // ("glFoo, glBar"), empty when all are there.
  std::string load(GetProcAddress get, void* user);
};

// "GL_INVALID_OPERATION" and so on, for messages.
std::string error_name(GLenum error);

}  // namespace sg::gl
