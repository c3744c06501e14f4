// The viewer's memory while orbiting: what `shadergrade view` does for each
// camera move (the student's render, the reference's, their comparison on
// the viewer's default two threads, the heat map), `moves` times around a
// scene of Sheet 1, printing the process's resident memory and the size of
// the render cache every 100 moves. With --ids each view gets an id of its
// own, as the viewer gave them before the caches were keyed by content. Not
// a test.
//
//   build/bin/orbit_bench [moves] [--ids]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
// rotate_vector is an extension that newer GLM releases (Debian testing)
// give only on request, as view_command.cpp asks.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/rotate_vector.hpp>
#include <string>

#include "shadergrade/compare.hpp"
#include "shadergrade/flip.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/spec.hpp"

namespace fs = std::filesystem;

namespace {

long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

long long folder_bytes(const fs::path& dir) {
  long long total = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.is_regular_file(ec)) total += static_cast<long long>(e.file_size(ec));
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  int moves = 500;
  bool ids = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--ids") == 0) {
      ids = true;
    } else {
      moves = std::atoi(argv[i]);
    }
  }
  const fs::path source = SHADERGRADE_SOURCE_DIR;
  auto sheet = sg::load_sheet(source / "exercises/sheet1");
  if (!sheet) {
    std::fprintf(stderr, "%s", sheet.diagnostics().to_string().c_str());
    return 2;
  }
  const fs::path cache = fs::temp_directory_path() / "sg-orbit-bench-cache";
  fs::remove_all(cache);
  sg::GraderOptions options;
  options.cache_dir = cache;
  options.flip_threads = 2;
  sg::Grader grader(sheet.value(), options);
  const sg::TaskSpec& task = *grader.sheet().find_task("phong");
  sg::SceneSpec scene = *grader.sheet().find_scene("knot");
  sg::FlipOptions flip;
  flip.threads = options.flip_threads;
  const std::string id = scene.id;
  const glm::vec3 eye = scene.camera.eye;
  std::printf("moves  rss_MiB  cache_MiB\n");
  for (int i = 0; i <= moves; ++i) {
    scene.camera.eye = scene.camera.target + glm::rotate(eye - scene.camera.target, 0.01f * i,
                                                         scene.camera.up);
    if (ids) scene.id = id + "@view" + std::to_string(i);
    auto student = grader.render(task, scene, source / "reference/sheet1");
    auto reference = grader.reference(task, scene);
    if (!student || !reference) {
      std::fprintf(stderr, "%s%s", student.diagnostics().to_string().c_str(),
                   reference.diagnostics().to_string().c_str());
      return 1;
    }
    const sg::Comparison c = sg::compare_images(*reference->image, *student, task.tolerance, flip);
    (void)sg::magma_heatmap(c.flip);
    if (i % 100 == 0) {
      std::printf("%5d  %7.1f  %9.1f\n", i, resident_kib() / 1024.0,
                  static_cast<double>(folder_bytes(cache)) / (1024.0 * 1024.0));
      std::fflush(stdout);
    }
  }
  fs::remove_all(cache);
  return 0;
}
