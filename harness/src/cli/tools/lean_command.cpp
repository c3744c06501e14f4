// `shadergrade lean`: the two LEAN mapping textures of a tangent-space normal
// map, with their mip chains and a JSON file that says how to unpack them.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/lean.hpp"
#include "tools/normal_map_input.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

struct LeanCommandOptions {
  std::string input;
  std::string prefix;
  int bits = 16;
  bool average_normals = false;
};

std::string level_name(const std::string& stem, const char* which, std::size_t level) {
  return stem + "-" + which + (level == 0 ? "" : ".mip" + std::to_string(level)) + ".png";
}

int run_lean(const LeanCommandOptions& opt) {
  auto map = read_normal_map(opt.input);
  if (!map) return kExitSetup;
  if (opt.bits == 8) {
    std::cerr << "warning: --bits 8 stores the moments in 8 bits: the variance M - B B^T cancels "
                 "badly there, so these textures are wrong on purpose (a lecture's example); "
                 "use 16 bits for real use\n";
  }
  if (opt.average_normals) {
    std::cerr << "warning: --average-normals builds the chain from averaged normals: the coarse "
                 "levels lose their variance, so these textures are wrong on purpose (a "
                 "lecture's example); leave it out for real use\n";
  }
  LeanOptions options;
  options.bits = opt.bits;
  options.average_normals = opt.average_normals;
  const LeanTextures lean = make_lean_textures(*map, options);

  const fs::path prefix(opt.prefix);
  const fs::path dir = prefix.parent_path();
  const std::string stem = prefix.filename().string();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);

  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < lean.first.size(); ++k) {
    const std::string first = level_name(stem, "first", k);
    const std::string second = level_name(stem, "second", k);
    for (const auto& [image, name] :
         {std::pair{&lean.first[k], first}, {&lean.second[k], second}}) {
      const Diagnostics d = write_image(*image, dir / name, opt.bits);
      print_diagnostics(d);
      if (d.has_errors()) return kExitSetup;
    }
    levels.push_back({{"level", k},
                      {"width", lean.first[k].width},
                      {"height", lean.first[k].height},
                      {"first", first},
                      {"second", second}});
  }
  const nlohmann::ordered_json info = {
      {"source", opt.input},
      {"scale", lean.scale},
      {"bits", opt.bits},
      {"chain",
       opt.average_normals ? "averaged normals (wrong: loses the variance)" : "averaged moments"},
      {"slopes",
       "B = (nx / nz, ny / nz) of the decoded normal n = normalize(2 rgb - 1), nz >= 1e-3"},
      {"packing",
       {{"first", "R = Bx / (2 s) + 0.5, G = By / (2 s) + 0.5, B = 0"},
        {"second", "R = Bx^2 / s^2, G = By^2 / s^2, B = Bx By / (2 s^2) + 0.5"}}},
      {"unpacking",
       {{"B", "(first.rg - 0.5) * 2 s"},
        {"M", "(second.r s^2, second.g s^2, (second.b - 0.5) * 2 s^2) = (Mxx, Myy, Mxy)"},
        {"variance", "Sigma = M - B B^T"}}},
      {"mip_filter",
       "2x2 box average of the level above in float, OpenGL level sizes; at an odd "
       "size the last texel averages three"},
      {"levels", levels}};
  const fs::path json_path = dir / (stem + ".json");
  if (!write_output(json_path, info.dump(2) + "\n")) return kExitSetup;
  std::cout << "wrote " << lean.first.size() << " levels of "
            << (dir / level_name(stem, "first", 0)).string() << " and "
            << (dir / level_name(stem, "second", 0)).string() << ", scale " << lean.scale
            << ", described in " << json_path.string() << "\n";
  return kExitPass;
}

}  // namespace

Command add_lean_command(CLI::App& app) {
  auto opt = std::make_shared<LeanCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "lean",
      "LEAN mapping textures of a tangent-space normal map: first moments B and second moments\n"
      "M of the slopes, each with a mip chain that averages the moments\n\n"
      "Writes PREFIX-first.png and PREFIX-second.png (level 0), PREFIX-first.mipK.png and\n"
      "PREFIX-second.mipK.png for each level K >= 1, and PREFIX.json with the scale s, the\n"
      "packing and the levels. Packing: first = (Bx / 2s + 0.5, By / 2s + 0.5, 0), second =\n"
      "(Bx^2 / s^2, By^2 / s^2, Bx By / 2s^2 + 0.5), B = (nx / nz, ny / nz).\n\n"
      "Example:\n  shadergrade lean bumps-normal.png -o lean/bumps");
  cmd->add_option("NORMALMAP", opt->input, "tangent-space normal map (n * 0.5 + 0.5)")->required();
  cmd->add_option("-o,--out", opt->prefix, "prefix of the files written")->required();
  cmd->add_option("--bits", opt->bits,
                  "bits per stored value; 8 is wrong on purpose, to show the loss")
      ->capture_default_str()
      ->check(CLI::IsMember({8, 16}));
  cmd->add_flag("--average-normals", opt->average_normals,
                "build the chain by averaging the normals: wrong on purpose, to show the loss");
  return {cmd, [opt] { return run_lean(*opt); }};
}

}  // namespace sg::cli
