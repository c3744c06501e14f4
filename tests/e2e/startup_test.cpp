// What a command loads: those that do not render open no GL library (and
// with it no LLVM) and no GLFW; the renderer and the viewer open theirs when
// they first need them. Asked of the dynamic loader itself (LD_DEBUG=libs
// lists every library a process opens).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "e2e_support.hpp"

namespace sg::e2e {
namespace {

const char* const kRendering[] = {"libOSMesa", "libEGL", "libLLVM", "libglfw"};

std::string loaded_by(const std::string& arguments) {
  return run_shadergrade(arguments + " 2>&1", "LD_DEBUG=libs").output;
}

TEST(Startup, CommandsThatDoNotRenderLoadNoGlAndNoGlfw) {
  const std::string reference = "reference/sheet1/images/phong/knot.png";
  const std::string other = "reference/sheet1/images/phong/sphere-lowpoly.png";
  const std::vector<std::string> commands = {
      "--version", "--help", "check --help",
      "validate reference/sheet1/phong.frag reference/sheet1/phong.vert",
      "compare " + reference + " " + other};
  for (const std::string& arguments : commands) {
    const std::string output = loaded_by(arguments);
    ASSERT_NE(output.find("calling init"), std::string::npos) << arguments << ":\n" << output;
    for (const char* library : kRendering) {
      EXPECT_EQ(output.find(library), std::string::npos)
          << "'shadergrade " << arguments << "' loads " << library;
    }
  }
}

// The control: a command that renders does open them.
TEST(Startup, ACheckOpensTheRenderer) {
  TempDir out;
  const std::string output =
      loaded_by("check --task phong --images none --out '" + out.path().string() + "'");
  const bool osmesa = output.find("libOSMesa") != std::string::npos;
  const bool egl = output.find("libEGL") != std::string::npos;
  EXPECT_TRUE(osmesa || egl) << output.substr(0, 2000);
  EXPECT_EQ(output.find("libglfw"), std::string::npos);
}

}  // namespace
}  // namespace sg::e2e
