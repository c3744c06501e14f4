// report.html as a student sees it: written by `check --html`, opened in a
// real browser (Debian's headless Chromium), its images shown and its
// script free of errors. The screenshot is kept in build/artifacts/.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/image.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

// A student with a passing task, a known mistake, and a compile error.
class HtmlReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    student_ = new TempDir;
    out_ = new TempDir;
    const fs::path dir = student_->path();
    copy_shaders({reference1_dir(), reference1_dir() / "mistakes/phong/light-reversed"}, dir);
    std::ofstream(dir / "gamma.frag") << "#version 330 core\nout vec4 fragColor;\nvoid main() {\n  "
                                         "fragColor = vec4(N, 1.0);\n}\n";
    result_ = new CommandResult(run_shadergrade("check --student '" + dir.string() + "' --out '" +
                                                out_->path().string() + "' --html"));
    html_ = new std::string(read_file(out_->path() / "report.html").value_or(""));
  }
  static void TearDownTestSuite() {
    delete html_;
    delete result_;
    delete out_;
    delete student_;
  }
  static TempDir* student_;
  static TempDir* out_;
  static CommandResult* result_;
  static std::string* html_;
};
TempDir* HtmlReport::student_ = nullptr;
TempDir* HtmlReport::out_ = nullptr;
CommandResult* HtmlReport::result_ = nullptr;
std::string* HtmlReport::html_ = nullptr;

TEST_F(HtmlReport, IsWrittenAndNamed) {
  EXPECT_EQ(result_->exit_code, 1) << result_->output;
  EXPECT_NE(result_->output.find("report: "), std::string::npos) << result_->output;
  ASSERT_FALSE(html_->empty());
}

TEST_F(HtmlReport, IsSelfContained) {
  // Nothing is fetched: every image is a data: URL, and nothing links out.
  const std::regex external(R"re((src|href)="(?!data:|#))re");
  EXPECT_FALSE(std::regex_search(*html_, external));
  EXPECT_EQ(occurrences(*html_, "<link"), 0);
  EXPECT_GT(occurrences(*html_, "src=\"data:image/png;base64,"), 0);
}

TEST_F(HtmlReport, ShowsVerdictsHintsAndTheOffendingSourceLine) {
  EXPECT_NE(html_->find("<span class=\"badge pass\">pass</span> gouraud"), std::string::npos);
  EXPECT_NE(html_->find("<span class=\"badge fail\">fail</span> phong"), std::string::npos);
  EXPECT_NE(html_->find("<span class=\"badge error\">error</span> gamma"), std::string::npos);
  EXPECT_NE(html_->find("Known mistake:</b> "), std::string::npos);
  EXPECT_TRUE(std::regex_search(*html_, std::regex(R"re(gamma\.frag:4(:\d+)?</code>)re")))
      << "the error's place";
  EXPECT_NE(html_->find("<mark><b>4</b>  fragColor = vec4(N, 1.0);</mark>"), std::string::npos)
      << "the offending line, marked";
  // Each failing scene with images has the wipe and the heat map's legend.
  EXPECT_EQ(occurrences(*html_, "class=wipe"), occurrences(*html_, "class=legend"));
  EXPECT_GT(occurrences(*html_, "class=wipe"), 0);
}

TEST_F(HtmlReport, CanBeHadInGerman) {
  TempDir out;
  CommandResult r =
      run_shadergrade("check --student '" + student_->path().string() + "' --out '" +
                      out.path().string() + "' --html --lang de --task phong --images none");
  const std::string html = read_file(out.path() / "report.html").value_or("");
  EXPECT_NE(html.find("<html lang=de>"), std::string::npos);
  EXPECT_NE(html.find("Phong-Shading (Beleuchtung pro Pixel)"), std::string::npos);
  EXPECT_NE(html.find("Bekannter Fehler"), std::string::npos) << r.output;
}

TEST_F(HtmlReport, LooksRightInARealBrowser) {
  const fs::path page = out_->path() / "report.html";
  const std::string chromium =
      "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --enable-logging=stderr "
      "--v=0 --virtual-time-budget=10000 ";
  CommandResult dom = run_command(chromium + "--dump-dom 'file://" + page.string() + "'");
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  // The page's own script counts the images that loaded and those that did not.
  std::smatch shown;
  ASSERT_TRUE(std::regex_search(dom.output, shown, std::regex(R"re(data-images-shown="(\d+)")re")))
      << dom.output.substr(0, 2000);
  EXPECT_EQ(std::stoi(shown[1]), occurrences(*html_, "<img ")) << "every image shows";
  EXPECT_NE(dom.output.find("data-images-broken=\"0\""), std::string::npos);
  EXPECT_EQ(dom.output.find(":CONSOLE"), std::string::npos) << "no console messages:\n"
                                                            << dom.output.substr(0, 4000);

  // The screenshot a reviewer can look at (kept as a CI artifact).
  fs::create_directories(SHADERGRADE_ARTIFACTS);
  const fs::path shot = fs::path(SHADERGRADE_ARTIFACTS) / "report-screenshot.png";
  fs::remove(shot);
  CommandResult taken = run_command(chromium + "--window-size=1280,2400 --screenshot='" +
                                    shot.string() + "' 'file://" + page.string() + "'");
  ASSERT_TRUE(fs::exists(shot)) << taken.output;
  auto image = read_image(shot);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  // Not a blank page: the renders' dark pixels and the white page are both there.
  int dark = 0, light = 0;
  for (int y = 0; y < image->height; ++y) {
    for (int x = 0; x < image->width; ++x) {
      const float v = image->pixel(x, y)[1];
      dark += v < 0.1f ? 1 : 0;
      light += v > 0.9f ? 1 : 0;
    }
  }
  const int all = image->width * image->height;
  EXPECT_GT(dark, all / 20);
  EXPECT_GT(light, all / 5);
}

}  // namespace
}  // namespace sg::e2e
