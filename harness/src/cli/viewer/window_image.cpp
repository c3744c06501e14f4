#define GLFW_INCLUDE_GLEXT  // the PFNGL...PROC types of GL 3
#include "viewer/window_image.hpp"

#include "viewer/glfw_library.hpp"

#include <algorithm>
#include <iostream>
#include <vector>

namespace sg::cli {

struct WindowImage::Gl {
  // GL 1.x entry points have no PFN typedefs; their declarations give the types.
  decltype(&::glGenTextures) GenTextures;
  decltype(&::glBindTexture) BindTexture;
  decltype(&::glTexImage2D) TexImage2D;
  decltype(&::glTexParameteri) TexParameteri;
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer;
  PFNGLFRAMEBUFFERTEXTURE2DPROC FramebufferTexture2D;
  PFNGLBLITFRAMEBUFFERPROC BlitFramebuffer;
  decltype(&::glViewport) Viewport;
  decltype(&::glClearColor) ClearColor;
  decltype(&::glClear) Clear;
  decltype(&::glReadPixels) ReadPixels;
  decltype(&::glPixelStorei) PixelStorei;
  decltype(&::glReadBuffer) ReadBuffer;

  bool load() {
    auto get = [](const char* name) { return glfw().GetProcAddress(name); };
    GenTextures = reinterpret_cast<decltype(GenTextures)>(get("glGenTextures"));
    BindTexture = reinterpret_cast<decltype(BindTexture)>(get("glBindTexture"));
    TexImage2D = reinterpret_cast<decltype(TexImage2D)>(get("glTexImage2D"));
    TexParameteri = reinterpret_cast<decltype(TexParameteri)>(get("glTexParameteri"));
    GenFramebuffers = reinterpret_cast<PFNGLGENFRAMEBUFFERSPROC>(get("glGenFramebuffers"));
    BindFramebuffer = reinterpret_cast<PFNGLBINDFRAMEBUFFERPROC>(get("glBindFramebuffer"));
    FramebufferTexture2D =
        reinterpret_cast<PFNGLFRAMEBUFFERTEXTURE2DPROC>(get("glFramebufferTexture2D"));
    BlitFramebuffer = reinterpret_cast<PFNGLBLITFRAMEBUFFERPROC>(get("glBlitFramebuffer"));
    Viewport = reinterpret_cast<decltype(Viewport)>(get("glViewport"));
    ClearColor = reinterpret_cast<decltype(ClearColor)>(get("glClearColor"));
    Clear = reinterpret_cast<decltype(Clear)>(get("glClear"));
    ReadPixels = reinterpret_cast<decltype(ReadPixels)>(get("glReadPixels"));
    PixelStorei = reinterpret_cast<decltype(PixelStorei)>(get("glPixelStorei"));
    ReadBuffer = reinterpret_cast<decltype(ReadBuffer)>(get("glReadBuffer"));
    return GenTextures && BindTexture && TexImage2D && TexParameteri && GenFramebuffers &&
           BindFramebuffer && FramebufferTexture2D && BlitFramebuffer && Viewport && ClearColor &&
           Clear && ReadPixels && PixelStorei && ReadBuffer;
  }
};

bool WindowImage::init() {
  static Gl gl{};
  if (!gl.load()) return false;
  gl_ = &gl;
  gl_->GenTextures(1, &texture_);
  gl_->GenFramebuffers(1, &framebuffer_);
  return true;
}

void WindowImage::present(const Image& image, int width, int height) {
  gl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_->Viewport(0, 0, width, height);
  gl_->ClearColor(0.2f, 0.2f, 0.2f, 1.0f);
  gl_->Clear(GL_COLOR_BUFFER_BIT);
  if (image.empty()) return;
  std::vector<unsigned char> bytes(image.pixels.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<unsigned char>(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  gl_->BindTexture(GL_TEXTURE_2D, texture_);
  gl_->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_->TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                  bytes.data());
  gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  gl_->FramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  gl_->BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  // Image rows run top-down, GL's bottom-up: the blit flips them.
  gl_->BlitFramebuffer(0, 0, image.width, image.height, 0, height, width, 0, GL_COLOR_BUFFER_BIT,
                       GL_NEAREST);
  gl_->BindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image WindowImage::read_back(int width, int height) {
  std::vector<unsigned char> bytes(static_cast<std::size_t>(width) * height * 3);
  gl_->ReadBuffer(GL_BACK);
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_->ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width * 3; ++x) {
      image.pixels[static_cast<std::size_t>(y) * width * 3 + x] =
          bytes[static_cast<std::size_t>(height - 1 - y) * width * 3 + x] / 255.0f;
    }
  }
  return image;
}

GLFWwindow* open_viewer_window(int width, int height, const char* title, WindowImage& image) {
  if (!glfw().error.empty()) {
    std::cerr << "error: cannot open a window: " << glfw().error << " (is libglfw3 installed?)\n";
    return nullptr;
  }
  if (!glfw().Init()) {
    std::cerr << "error: cannot open a window (no display? set DISPLAY, or run under xvfb-run)\n";
    return nullptr;
  }
  glfw().WindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfw().WindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfw().WindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfw().WindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  GLFWwindow* window = glfw().CreateWindow(width, height, title, nullptr, nullptr);
  if (!window) {
    std::cerr << "error: cannot create a window with an OpenGL 3.3 core context\n";
    glfw().Terminate();
    return nullptr;
  }
  glfw().MakeContextCurrent(window);
  if (!image.init()) {
    std::cerr << "error: the window's OpenGL lacks the functions the viewer needs\n";
    glfw().Terminate();
    return nullptr;
  }
  return window;
}

}  // namespace sg::cli
