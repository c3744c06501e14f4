// Every result file names the backend that rendered, its renderer and its
// driver version, and --backend picks the backend.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "e2e_support.hpp"
#include "shadergrade/files.hpp"

namespace sg::e2e {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) { return read_file(path).value_or(std::string()); }

class BackendReport : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendReport, EveryResultFileOfACheckNamesIt) {
  const std::string backend = GetParam();
  TempDir out;
  const fs::path json = out.path() / "results.json";
  const fs::path junit = out.path() / "junit.xml";
  const fs::path html = out.path() / "report.html";
  CommandResult r =
      run_shadergrade("check --student reference/sheet1 --task phong --color never --backend " +
                      backend + " --out '" + out.path().string() + "' --json '" + json.string() +
                      "' --junit '" + junit.string() + "' --html '" + html.string() + "'");
  if (r.output.find("this build has no OSMesa backend") != std::string::npos) {
    GTEST_SKIP() << r.output;
  }
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(" + backend + ": "), std::string::npos) << r.output;

  auto results = nlohmann::json::parse(read_text(json));
  const auto& info = results["extra_data"]["backend"];
  EXPECT_EQ(info["name"], backend);
  EXPECT_NE(info["renderer"].get<std::string>(), "");
  EXPECT_NE(info["gl_version"].get<std::string>().find("Core Profile"), std::string::npos);
  EXPECT_EQ(info["driver_version"].get<std::string>().rfind("Mesa ", 0), 0u) << info.dump();
  EXPECT_NE(results["extra_data"]["renderer"].get<std::string>().find("OpenGL"), std::string::npos);

  const std::string xml = read_text(junit);
  EXPECT_NE(xml.find("<property name=\"backend\" value=\"" + backend + "\"/>"), std::string::npos)
      << xml.substr(0, 800);
  EXPECT_NE(xml.find("<property name=\"driver_version\" value=\"Mesa "), std::string::npos);

  const std::string page = read_text(html);
  EXPECT_NE(page.find("data-backend=\"" + backend + "\""), std::string::npos);
}

TEST_P(BackendReport, TheBakedManifestNamesIt) {
  const std::string backend = GetParam();
  TempDir out;
  // The references only: what the manifest describes is the same.
  CommandResult r = run_shadergrade("bake --no-mistakes --backend " + backend + " --out '" +
                                    out.path().string() + "'");
  if (r.output.find("this build has no OSMesa backend") != std::string::npos) {
    GTEST_SKIP() << r.output;
  }
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto manifest = nlohmann::json::parse(read_text(out.path() / "manifest.json"));
  EXPECT_EQ(manifest["backend"]["name"], backend);
  EXPECT_EQ(manifest["backend"]["driver_version"].get<std::string>().rfind("Mesa ", 0), 0u);
  EXPECT_EQ(manifest["renderer"].get<std::string>(),
            manifest["backend"]["renderer"].get<std::string>() + "; OpenGL " +
                manifest["backend"]["gl_version"].get<std::string>());
}

INSTANTIATE_TEST_SUITE_P(Backends, BackendReport, ::testing::Values("osmesa", "egl"),
                         [](const auto& param) { return param.param; });

TEST(BackendOption, AnUnknownBackendIsRefusedByTheCommandLine) {
  CommandResult r = run_shadergrade("check --backend vulkan");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("vulkan"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sg::e2e
