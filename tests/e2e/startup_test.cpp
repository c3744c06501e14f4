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

// Only the command named first sets up its options (main.cpp); the listing
// still has every command, and each answers to the name it is listed by.
TEST(Startup, EveryCommandIsListedAndAnswersToItsName) {
  const std::vector<std::string> names = {"check",    "bake",      "compare", "calibrate",
                                          "grade",    "merge",     "kit",     "view",
                                          "validate", "normalmap", "lean",    "new-sheet"};
  const CommandResult help = run_shadergrade("--help");
  for (const std::string& name : names) {
    EXPECT_NE(help.output.find("\n  " + name + " "), std::string::npos) << name << help.output;
    const CommandResult own = run_shadergrade(name + " --help");
    EXPECT_EQ(own.exit_code, 0) << name << ":\n" << own.output;
    EXPECT_NE(own.output.find("shadergrade " + name + " [OPTIONS]"), std::string::npos)
        << name << ":\n"
        << own.output;
  }
}

TEST(Startup, AMisspeltCommandIsAUsageErrorNamingTheNearestOne) {
  const CommandResult r = run_shadergrade("chekc --task phong");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'chekc' is not a shadergrade command; did you mean 'check'?"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("new-sheet"), std::string::npos) << r.output;
}

TEST(Startup, AnOptionWhereTheCommandShouldBeIsNamed) {
  const CommandResult r = run_shadergrade("--nonsense");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown option '--nonsense'; a command comes first"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("The commands: check"), std::string::npos) << r.output;
  EXPECT_EQ(run_shadergrade("--version").exit_code, 0);
}

// A mistyped option is named with its command, the option meant where one is
// near, and where to read the options; an argument that is simply missing
// is named with its command too.
TEST(Startup, AMistypedOptionIsNamedWithTheOneMeant) {
  CommandResult r = run_shadergrade("grade --jbos 2 --backnd=egl --zzzzzz");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: shadergrade grade: The following arguments were not expected"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("'--jbos': did you mean '--jobs'?"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'--backnd': did you mean '--backend'?"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("'--zzzzzz': did you mean"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Run 'shadergrade grade --help' for its options."), std::string::npos)
      << r.output;

  r = run_shadergrade("compare only-one.png");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: shadergrade compare: TEST is required"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace sg::e2e
