// `shadergrade view` in a real window: on a virtual X display (Xvfb), keys
// sent with xdotool, screenshots saved by the viewer's P key, and the
// window title after the student's file is saved broken and fixed again.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "e2e_support.hpp"
#include "shadergrade/compare.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/image.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// Starts a shell command in the background; returns its process id.
int start(const std::string& command) {
  CommandResult r = run_command("(" + command + ") >/dev/null 2>&1 & echo $!");
  return r.exit_code == 0 ? std::atoi(r.output.c_str()) : -1;
}

bool wait_for(const std::function<bool()>& ready, std::chrono::seconds limit = 20s) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (ready()) return true;
    std::this_thread::sleep_for(100ms);
  }
  return ready();
}

// Through both backends: with EGL, the window (GLX) and the grader (EGL)
// must hand glvnd's current context back and forth.
class Viewer : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    // A build without OSMesa (Mesa 25.1 removed it) has only EGL to view with.
    if (GetParam() == "osmesa") {
      CommandResult probe = run_shadergrade(
          "check --student reference/sheet1 --task gamma --backend osmesa --images none --out '" +
          out_.path().string() + "'");
      if (probe.output.find("this build has no OSMesa backend") != std::string::npos) {
        GTEST_SKIP() << probe.output;
      }
    }
    display_ = ":" + std::to_string(70 + getpid() % 200);
    xvfb_ = start("exec Xvfb " + display_ + " -screen 0 800x600x24 -nolisten tcp");
    ASSERT_GT(xvfb_, 0);
    ASSERT_TRUE(wait_for([&] { return fs::exists("/tmp/.X11-unix/X" + display_.substr(1)); }));
    // The student: the reference shaders with phong's known mistake.
    copy_shaders({reference1_dir(), reference1_dir() / "mistakes/phong/not-renormalised"},
                 student_.path());
    viewer_ = start(x("exec timeout 120 '" + std::string(SHADERGRADE_BINARY) +
                      "' view phong --scene knot --backend " + GetParam() + " --student '" +
                      student_.path().string() + "' --out '" + out_.path().string() + "'"));
    ASSERT_GT(viewer_, 0);
    CommandResult found =
        run_command(x("timeout 30 xdotool search --sync --onlyvisible --name 'shadergrade view'"));
    ASSERT_EQ(found.exit_code, 0) << found.output;
    // The window's id: the line of digits (xdotool may add remarks).
    std::istringstream lines(found.output);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos) {
        window_ = line;
      }
    }
    ASSERT_FALSE(window_.empty()) << found.output;
  }
  void TearDown() override {
    if (viewer_ > 0) kill(viewer_, SIGTERM);
    // Gone before the next test starts its own on the same display number
    // (the same process id): a new server would find the old one's lock, and
    // the old one's socket would be taken for the new one's until it ends.
    if (xvfb_ > 0 && kill(xvfb_, SIGTERM) == 0) EXPECT_TRUE(wait_for([&] { return ended(xvfb_); }));
  }
  // Ended: an orphan that is gone, or a zombie waiting for its reaper.
  static bool ended(int pid) {
    return kill(pid, 0) != 0 ||
           run_command("ps -p " + std::to_string(pid) + " -o stat= | grep -q Z").exit_code == 0;
  }

  std::string x(const std::string& command) const {
    return "cd '" + source_dir().string() + "' && DISPLAY=" + display_ + " " + command;
  }
  void key(const std::string& k) {
    // Real key presses (XTEST) into the focused window.
    CommandResult r = run_command(x("xdotool windowfocus --sync " + window_ + " key " + k));
    ASSERT_EQ(r.exit_code, 0) << window_ << ": " << r.output;
  }
  std::string title() { return run_command(x("xdotool getwindowname " + window_)).output; }
  // Presses P and waits for the screenshot of the current view.
  Image screenshot(const std::string& mode) {
    const fs::path file = out_.path() / ("view-phong-" + mode + ".png");
    fs::remove(file);
    key("p");
    EXPECT_TRUE(wait_for([&] { return fs::exists(file); })) << file;
    std::this_thread::sleep_for(200ms);  // written by rename, but be sure it is complete
    auto image = read_image(file);
    return image ? std::move(image.value()) : Image();
  }

  std::string display_;
  int xvfb_ = -1, viewer_ = -1;
  std::string window_;
  TempDir student_, out_;
};

TEST_P(Viewer, ShowsYoursTheReferenceAndTheHeatMapAndReloadsOnSave) {
  ASSERT_TRUE(wait_for([&] { return title().find("differs") != std::string::npos; })) << title();

  const Image yours = screenshot("yours");
  key("2");
  const Image reference = screenshot("reference");
  key("3");
  const Image heat = screenshot("heatmap");
  ASSERT_EQ(yours.width, 512);
  ASSERT_EQ(reference.width, 512);

  // The reference view is the baked reference of the scene.
  auto baked = read_image(reference1_dir() / "images/phong/knot.png");
  ASSERT_TRUE(baked.ok());
  EXPECT_TRUE(compare_images(*baked, reference, Tolerance{}).passed());
  // Yours is the mistake, which does not pass against it.
  EXPECT_FALSE(compare_images(*baked, yours, Tolerance{}).passed());
  // The heat map: mostly dark, bright where the highlights differ.
  int bright = 0, dark = 0;
  for (int y = 0; y < heat.height; ++y) {
    for (int x = 0; x < heat.width; ++x) {
      const float* p = heat.pixel(x, y);
      bright += (p[0] > 0.8f && p[1] > 0.5f) ? 1 : 0;
      dark += (p[0] + p[1] + p[2] < 0.3f) ? 1 : 0;
    }
  }
  EXPECT_GT(bright, 20);
  EXPECT_GT(dark, heat.width * heat.height / 2);

  // Dragging orbits the camera: the render changes.
  key("1");
  const Image before = screenshot("yours");
  for (const std::string& step :
       std::vector<std::string>{"mousemove --window " + window_ + " 200 250", "mousedown 1",
                                "mousemove --window " + window_ + " 260 255",
                                "mousemove --window " + window_ + " 320 260", "mouseup 1"}) {
    ASSERT_EQ(run_command(x("xdotool " + step)).exit_code, 0) << step;
    std::this_thread::sleep_for(150ms);
  }
  std::this_thread::sleep_for(1s);
  const Image orbited = screenshot("yours");
  EXPECT_FALSE(compare_images(before, orbited, Tolerance{}).passed()) << "the view moved";

  // Saved broken: the title says so and names the line; the last good
  // version still draws. Saved fixed (the reference solution): it passes.
  std::ofstream(student_.path() / "phong.frag") << "#version 330 core\nvoid main() { oops }\n";
  EXPECT_TRUE(wait_for([&] {
    return title().find("compile error (phong.frag:2)") != std::string::npos;
  })) << title();
  key("Home");  // back at the scene's camera, drawn with the last good version
  std::this_thread::sleep_for(1s);
  EXPECT_TRUE(compare_images(before, screenshot("yours"), Tolerance{}).passed());
  fs::copy_file(reference1_dir() / "phong.frag", student_.path() / "phong.frag",
                fs::copy_options::overwrite_existing);
  fs::copy_file(reference1_dir() / "phong.vert", student_.path() / "phong.vert",
                fs::copy_options::overwrite_existing);
  EXPECT_TRUE(wait_for([&] { return title().find("passes") != std::string::npos; })) << title();

  key("Escape");
  EXPECT_TRUE(wait_for([&] { return ended(viewer_); }));
}

// A save written aside and renamed over the student's file, keeping the old
// file's modification time (as a tool that keeps times does, or a file
// system whose times are coarser than two saves apart): the folder's watch
// sees it where a look at the files' times would not, and it wakes the
// window by itself, with no X event sent to it.
TEST_P(Viewer, ReloadsASaveRenamedOverTheFileWithItsOldTimeWithoutAnyInput) {
  ASSERT_TRUE(wait_for([&] { return title().find("differs") != std::string::npos; })) << title();
  // Both files of the solution (the mistake's vertex shader differs too).
  for (const std::string name : {"phong.vert", "phong.frag"}) {
    const fs::path file = student_.path() / name;
    const fs::path aside = student_.path() / ("." + name + ".new");
    fs::copy_file(reference1_dir() / name, aside);
    fs::last_write_time(aside, fs::last_write_time(file));
    fs::rename(aside, file);
  }
  EXPECT_TRUE(wait_for([&] { return title().find("passes") != std::string::npos; })) << title();
}

// The student's shader a link to another file of the folder: a save of that
// file, which names it and not the task's file, is taken too.
TEST_P(Viewer, ReloadsWhenTheFileALinkLeadsToIsSaved) {
  ASSERT_TRUE(wait_for([&] { return title().find("differs") != std::string::npos; })) << title();
  const fs::path folder = student_.path();
  fs::copy_file(reference1_dir() / "phong.vert", folder / "phong.vert",
                fs::copy_options::overwrite_existing);
  // First a version that does not build, so that the title shows the link was read.
  std::ofstream(folder / "mine.frag") << "#version 330 core\nvoid main() { oops }\n";
  fs::create_symlink("mine.frag", folder / "phong.frag.link");
  fs::rename(folder / "phong.frag.link", folder / "phong.frag");
  ASSERT_TRUE(wait_for([&] { return title().find("compile error") != std::string::npos; }))
      << title();
  fs::copy_file(reference1_dir() / "phong.frag", folder / "mine.frag",
                fs::copy_options::overwrite_existing);
  EXPECT_TRUE(wait_for([&] { return title().find("passes") != std::string::npos; })) << title();
}

INSTANTIATE_TEST_SUITE_P(Backends, Viewer, ::testing::Values("osmesa", "egl"),
                         [](const auto& param) { return param.param; });

}  // namespace
}  // namespace sg::e2e
