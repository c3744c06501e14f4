// `shadergrade view --normal-map` in a real window on a virtual X display
// (Xvfb): keys and drags sent with xdotool, screenshots saved by its P key,
// the map rewritten while it runs.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>
#include <thread>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/texture.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

int start_in_background(const std::string& command) {
  CommandResult r = run_command("(" + command + ") >/dev/null 2>&1 & echo $!");
  return r.exit_code == 0 ? std::atoi(r.output.c_str()) : -1;
}

bool wait_until(const std::function<bool()>& ready, std::chrono::seconds limit = 20s) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (ready()) return true;
    std::this_thread::sleep_for(100ms);
  }
  return ready();
}

float mean_difference(const Image& a, const Image& b) {
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1.0f;
  double d = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) d += std::fabs(a.pixels[i] - b.pixels[i]);
  return static_cast<float>(d / static_cast<double>(a.pixels.size()));
}

// Pixels unlike the corner's background.
int covered(const Image& im) {
  int n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (std::fabs(im.pixel(x, y)[0] - im.pixel(0, 0)[0]) > 0.02f) ++n;
  return n;
}

class MapViewer : public ::testing::Test {
 protected:
  void SetUp() override {
    // Bumps, and a displacement that lifts everything by the same amount.
    FloatMap h(128, 128);
    for (int y = 0; y < 128; ++y)
      for (int x = 0; x < 128; ++x)
        h.at(x, y) = 0.5f + 0.5f * std::sin(static_cast<float>(x) * 0.3f) *
                                std::sin(static_cast<float>(y) * 0.3f);
    ASSERT_FALSE(write_image(normal_map_from_height(h, 6.0f), normals()).has_errors());
    ASSERT_FALSE(write_image(Image(16, 16, 1.0f), displacement(), 16).has_errors());
    display_ = ":" + std::to_string(20 + getpid() % 40 + 300);
    xvfb_ = start_in_background("exec Xvfb " + display_ + " -screen 0 800x600x24 -nolisten tcp");
    ASSERT_GT(xvfb_, 0);
    ASSERT_TRUE(wait_until([&] { return fs::exists("/tmp/.X11-unix/X" + display_.substr(1)); }));
    viewer_ = start_in_background(
        x("exec timeout 120 '" + std::string(SHADERGRADE_BINARY) + "' view --normal-map '" +
          normals().string() + "' --displacement '" + displacement().string() +
          "' --displacement-scale 0.3 --model sphere --out '" + dir_.path().string() + "'"));
    ASSERT_GT(viewer_, 0);
    CommandResult found =
        run_command(x("timeout 30 xdotool search --sync --onlyvisible --name 'shadergrade view map'"));
    ASSERT_EQ(found.exit_code, 0) << found.output;
    std::istringstream lines(found.output);
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos)
        window_ = line;
    ASSERT_FALSE(window_.empty()) << found.output;
  }
  void TearDown() override {
    if (viewer_ > 0) kill(viewer_, SIGTERM);
    if (xvfb_ > 0) kill(xvfb_, SIGTERM);
  }

  fs::path normals() const { return dir_.path() / "n.png"; }
  fs::path displacement() const { return dir_.path() / "d.png"; }
  std::string x(const std::string& command) const { return "DISPLAY=" + display_ + " " + command; }
  void key(const std::string& k) {
    // A window just mapped may refuse the focus for a moment (BadMatch
    // without a window manager): a few tries.
    CommandResult r;
    for (int attempt = 0; attempt < 5; ++attempt) {
      r = run_command(x("xdotool windowfocus --sync " + window_ + " key " + k));
      if (r.exit_code == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  void drag(int dx, bool light) {
    std::vector<std::string> steps = {
        "mousemove --window " + window_ + " 200 250", "mousedown " + std::string(light ? "3" : "1"),
        "mousemove --window " + window_ + " " + std::to_string(200 + dx / 2) + " 252",
        "mousemove --window " + window_ + " " + std::to_string(200 + dx) + " 255",
        "mouseup " + std::string(light ? "3" : "1")};
    for (const std::string& step : steps) {
      ASSERT_EQ(run_command(x("xdotool " + step)).exit_code, 0) << step;
      std::this_thread::sleep_for(150ms);
    }
    std::this_thread::sleep_for(1s);
  }
  Image screenshot(const std::string& model) {
    const fs::path file = dir_.path() / ("view-map-" + model + ".png");
    fs::remove(file);
    key("p");
    EXPECT_TRUE(wait_until([&] { return fs::exists(file); })) << file;
    std::this_thread::sleep_for(200ms);
    auto image = read_image(file);
    return image ? std::move(image.value()) : Image();
  }

  TempDir dir_;
  std::string display_;
  int xvfb_ = -1, viewer_ = -1;
  std::string window_;
};

TEST_F(MapViewer, OrbitsMovesTheLightSwitchesModelsAndReloads) {
  const Image first = screenshot("sphere");
  ASSERT_EQ(first.width, 512);
  EXPECT_GT(covered(first), 512 * 512 / 6);

  drag(80, /*light=*/true);
  const Image lit = screenshot("sphere");
  EXPECT_GT(mean_difference(first, lit), 0.01f) << "moving the light changes the shading";
  // A sphere looks the same from everywhere but for its map: orbiting shows other bumps.
  drag(120, /*light=*/false);
  const Image orbited = screenshot("sphere");
  EXPECT_GT(mean_difference(lit, orbited), 0.005f);

  key("1");
  const Image cube = screenshot("cube");
  EXPECT_GT(mean_difference(orbited, cube), 0.02f);
  key("2");

  // The displacement map goes flat (0): the sphere shrinks from radius 1.3 to 1.
  const int displaced = covered(screenshot("sphere"));
  std::this_thread::sleep_for(1100ms);  // a new modification time, whatever the file system
  ASSERT_FALSE(write_image(Image(16, 16, 0.0f), displacement(), 16).has_errors());
  Image shrunk;
  EXPECT_TRUE(wait_until([&] {
    shrunk = screenshot("sphere");
    return covered(shrunk) < displaced * 9 / 10;
  })) << covered(shrunk)
      << " of " << displaced;
  const float ratio = static_cast<float>(displaced) / static_cast<float>(covered(shrunk));
  EXPECT_GT(ratio, 1.4f);
  EXPECT_LT(ratio, 2.0f);

  // Saved as editors do, written aside and renamed over the old file, and
  // with the old file's time: only the folder's watch can see it, not the
  // times. The map back at full height, the sphere grows again.
  const fs::path aside = dir_.path() / "displacement-new.png";
  ASSERT_FALSE(write_image(Image(16, 16, 1.0f), aside, 16).has_errors());
  fs::last_write_time(aside, fs::last_write_time(displacement()));
  fs::rename(aside, displacement());
  Image grown;
  EXPECT_TRUE(wait_until([&] {
    grown = screenshot("sphere");
    return covered(grown) > covered(shrunk) * 12 / 10;
  })) << covered(grown)
      << " of " << covered(shrunk);
}

}  // namespace
}  // namespace sg::e2e
