// `shadergrade view --normal-map N.png`: a normal map (and a displacement
// map) on a model in a window, reloaded when the files change.
#pragma once

#include <string>

#include "cli_common.hpp"

namespace sg::cli {

struct MapViewOptions {
  std::string normal_map;
  std::string displacement;
  std::string model = "cube";
  float displacement_scale = 0.08f;
  std::string backend = "auto";
  std::string driver;
  std::string out = "out";
};

int run_map_view(const MapViewOptions& options);

}  // namespace sg::cli
