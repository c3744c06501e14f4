// What both viewers do with their window: show an Image in it and read back
// what it shows. The images are drawn elsewhere (a headless backend); the
// window's own GL context only uploads and blits them.
#pragma once

#include "shadergrade/image.hpp"

struct GLFWwindow;

namespace sg::cli {

class WindowImage {
 public:
  // With the window's context current: loads the few GL functions needed
  // from it (the process also has the grader's, which must not be called on
  // it) and makes a texture and a framebuffer. False if the GL lacks any.
  bool init();

  // Clears the window's framebuffer of width x height and shows `image` in
  // it, stretched to fill it (nothing but the clear colour if it is empty).
  void present(const Image& image, int width, int height);

  // What the back buffer holds now, row 0 at the top.
  Image read_back(int width, int height);

 private:
  struct Gl;
  Gl* gl_ = nullptr;  // owned by a static: the functions stay valid for the process
  unsigned texture_ = 0, framebuffer_ = 0;
};

// Starts GLFW and opens a fixed-size window with an OpenGL 3.3 core context,
// made current, and `image` set up in it. On failure it says why on stderr,
// ends GLFW and gives null.
GLFWwindow* open_viewer_window(int width, int height, const char* title, WindowImage& image);

}  // namespace sg::cli
