// `shadergrade compare`: FLIP and the position-tolerant mask on two image files.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_common.hpp"
#include "shadergrade/compare.hpp"
#include "shadergrade/flip.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/parallel.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct CompareOptions {
  std::string reference;
  std::string test;
  std::string heatmap;
  bool json = false;
  double ppd = kDefaultPixelsPerDegree;
  int threads = 2;
  Tolerance tolerance;
};

int run_compare(const CompareOptions& opt) {
  // The two files are decoded at once: decoding a pair takes about half as
  // long as comparing it.
  std::optional<Result<Image>> decoded_reference, decoded_test;
  run_in_parallel({[&] { decoded_reference.emplace(read_image(opt.reference)); },
                   [&] { decoded_test.emplace(read_image(opt.test)); }},
                  opt.threads);
  const Result<Image>& reference = *decoded_reference;
  const Result<Image>& test = *decoded_test;
  if (!reference || !test) {
    print_diagnostics(reference.diagnostics());
    print_diagnostics(test.diagnostics());
    return kExitSetup;
  }
  if (reference->width != test->width || reference->height != test->height) {
    std::cerr << "error: the images differ in size: " << opt.reference << " is " << reference->width
              << "x" << reference->height << ", " << opt.test << " is " << test->width << "x"
              << test->height << "\n";
    return kExitSetup;
  }
  FlipOptions flip;
  flip.pixels_per_degree = opt.ppd;
  flip.threads = opt.threads;
  const Comparison c = compare_images(*reference, *test, opt.tolerance, flip);
  if (!opt.heatmap.empty()) {
    Diagnostics d = write_image(magma_heatmap(c.flip), opt.heatmap);
    print_diagnostics(d);
    if (d.has_errors()) return kExitSetup;
  }
  const auto& s = c.stats;
  if (opt.json) {
    nlohmann::json j = {
        {"reference", opt.reference},
        {"test", opt.test},
        {"width", reference->width},
        {"height", reference->height},
        {"pixels_per_degree", opt.ppd},
        {"mean", s.mean},
        {"weighted_median", s.weighted_median},
        {"first_weighted_quartile", s.first_weighted_quartile},
        {"third_weighted_quartile", s.third_weighted_quartile},
        {"min", s.min},
        {"max", s.max},
        {"error_threshold", opt.tolerance.error_threshold},
        {"differing_pixels", c.differing_pixels},
        {"differing_share", c.differing_share},
        {"passed", c.passed()},
    };
    if (!c.differing_region.empty()) {
      j["differing_region"] = {c.differing_region.x0, c.differing_region.y0, c.differing_region.x1,
                               c.differing_region.y1};
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("FLIP (LDR) at %.2f pixels per degree, %dx%d\n", opt.ppd, reference->width,
                reference->height);
    std::printf("  mean                     %.6f\n", s.mean);
    std::printf("  weighted median          %.6f\n", s.weighted_median);
    std::printf("  1st weighted quartile    %.6f\n", s.first_weighted_quartile);
    std::printf("  3rd weighted quartile    %.6f\n", s.third_weighted_quartile);
    std::printf("  min                      %.6f\n", s.min);
    std::printf("  max                      %.6f\n", s.max);
    std::printf(
        "  differing pixels         %lld (%.4f%%) with FLIP > %.3g after the %d-pixel mask\n",
        static_cast<long long>(c.differing_pixels), c.differing_share * 100,
        opt.tolerance.error_threshold, opt.tolerance.mask_radius);
    if (!c.differing_region.empty()) {
      std::printf("  differing region         x %d-%d, y %d-%d\n", c.differing_region.x0,
                  c.differing_region.x1, c.differing_region.y0, c.differing_region.y1);
    }
    std::printf("  verdict                  %s\n", c.passed() ? "within tolerance" : "DIFFERENT");
  }
  return c.passed() ? kExitPass : kExitFail;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto opt = std::make_shared<CompareOptions>();
  CLI::App* cmd =
      app.add_subcommand("compare",
                         "compare two images with FLIP and the position-tolerant mask\n\nExample:\n"
                         "  shadergrade compare reference.png test.png --heatmap flip.png");
  cmd->add_option("REFERENCE", opt->reference, "reference image")->required();
  cmd->add_option("TEST", opt->test, "test image")->required();
  cmd->add_option("--heatmap", opt->heatmap, "write the FLIP heat map here");
  cmd->add_flag("--json", opt->json, "print the statistics as JSON");
  cmd->add_option("--ppd", opt->ppd, "pixels per degree")->capture_default_str();
  cmd->add_option("--threshold", opt->tolerance.error_threshold, "FLIP above which a pixel differs")
      ->capture_default_str();
  cmd->add_option("--max-share", opt->tolerance.max_error_share,
                  "share of differing pixels allowed")
      ->capture_default_str();
  cmd->add_option("--max-mean", opt->tolerance.max_mean_error, "mean FLIP allowed")
      ->capture_default_str();
  cmd->add_option("--threads", opt->threads, "threads for the FLIP filters")->capture_default_str();

  return {cmd, [opt] { return run_compare(*opt); }};
}

}  // namespace sg::cli
