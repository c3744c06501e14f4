// GLFW, opened when a viewer first makes its window instead of linked, so
// that the commands that open none do not load it and the X11 libraries it
// brings (shadergrade/shared_library.hpp). The functions the viewer calls
// are named as GLFW names them without the prefix: glfw().PollEvents()
// reads as glfwPollEvents().
#pragma once

#include <GLFW/glfw3.h>

#include <string>

namespace sg::cli {

struct GlfwApi {
  decltype(&glfwInit) Init = nullptr;
  decltype(&glfwTerminate) Terminate = nullptr;
  decltype(&glfwWindowHint) WindowHint = nullptr;
  decltype(&glfwCreateWindow) CreateWindow = nullptr;
  decltype(&glfwDestroyWindow) DestroyWindow = nullptr;
  decltype(&glfwMakeContextCurrent) MakeContextCurrent = nullptr;
  decltype(&glfwGetProcAddress) GetProcAddress = nullptr;
  decltype(&glfwSwapBuffers) SwapBuffers = nullptr;
  decltype(&glfwWaitEvents) WaitEvents = nullptr;
  decltype(&glfwWaitEventsTimeout) WaitEventsTimeout = nullptr;
  decltype(&glfwPostEmptyEvent) PostEmptyEvent = nullptr;  // the one of these any thread may call
  decltype(&glfwWindowShouldClose) WindowShouldClose = nullptr;
  decltype(&glfwSetWindowShouldClose) SetWindowShouldClose = nullptr;
  decltype(&glfwSetWindowTitle) SetWindowTitle = nullptr;
  decltype(&glfwGetFramebufferSize) GetFramebufferSize = nullptr;
  decltype(&glfwGetCursorPos) GetCursorPos = nullptr;
  decltype(&glfwSetWindowUserPointer) SetWindowUserPointer = nullptr;
  decltype(&glfwGetWindowUserPointer) GetWindowUserPointer = nullptr;
  decltype(&glfwSetKeyCallback) SetKeyCallback = nullptr;
  decltype(&glfwSetMouseButtonCallback) SetMouseButtonCallback = nullptr;
  decltype(&glfwSetCursorPosCallback) SetCursorPosCallback = nullptr;
  std::string error;  // why GLFW cannot be used; empty when it can
};

// Loaded on the first call; check error() before the first window.
const GlfwApi& glfw();

}  // namespace sg::cli
