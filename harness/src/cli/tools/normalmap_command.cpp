// `shadergrade normalmap`: a tangent-space normal map from a height map, with
// the options of the common generators (see NormalMapOptions in texture.hpp).
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/stereo.hpp"
#include "shadergrade/texture.hpp"
#include "shadergrade/uvspace.hpp"
#include "tools/normal_map_input.hpp"

namespace sg::cli {

namespace {

struct NormalMapCommandOptions {
  std::string input;
  std::string out;
  NormalMapOptions map;
  float blur = 0.0f;
  float sharpen = 0.0f;
  int bits = 8;
  std::string to_object;   // mesh: convert a tangent-space map to object space
  std::string to_tangent;  // mesh: convert an object-space map to tangent space
  // The other maps of a height-map tool, each written only when named.
  std::string displacement;
  std::string ao;
  AmbientOcclusionOptions ao_options;
  std::string specular;
  std::string specular_from = "height";
  SpecularOptions specular_options;
  // Photos instead of a height map.
  std::vector<std::string> stereo;       // LEFT RIGHT
  float detail = 0.0f;                   // the photo's fine structure added to the heights
  std::vector<std::string> photometric;  // three or more, one viewpoint
  std::string lights;
  CLI::Option* edges_option = nullptr;  // given or not: photos default to clamped edges
};

bool wants_extra_maps(const NormalMapCommandOptions& opt) {
  return !opt.displacement.empty() || !opt.ao.empty() || !opt.specular.empty();
}

// The displacement, occlusion and specular maps asked for, from the heights
// the normal map was made of and the luminance of the photo or height image.
bool write_extra_maps(const NormalMapCommandOptions& opt, const NormalMapOptions& options,
                      const FloatMap& heights, const FloatMap& luminance) {
  if (!opt.displacement.empty()) {
    if (!write_output_image(displacement_map(heights), opt.displacement, 16)) return false;
    std::cout << "wrote " << opt.displacement << " (displacement, 16-bit)\n";
  }
  if (!opt.ao.empty()) {
    const FloatMap ao =
        ambient_occlusion(heights, height_scale_in_texels(options), opt.ao_options, options.edges);
    if (!write_output_image(grey_image(ao), opt.ao, opt.bits)) return false;
    std::cout << "wrote " << opt.ao << " (ambient occlusion, radius " << opt.ao_options.radius
              << " texels)\n";
  }
  if (!opt.specular.empty()) {
    const FloatMap& source = opt.specular_from == "luminance" ? luminance : heights;
    if (!write_output_image(grey_image(specular_map(source, opt.specular_options)), opt.specular,
                            opt.bits))
      return false;
    std::cout << "wrote " << opt.specular << " (specular from " << opt.specular_from << ")\n";
  }
  return true;
}

int run_from_height(const NormalMapCommandOptions& opt) {
  auto image = read_input_image(opt.input);
  if (!image) return kExitSetup;
  NormalMapOptions options = opt.map;
  options.blur_sharpen = opt.blur > 0.0f ? opt.blur : -opt.sharpen;
  options.bits = opt.bits;
  const FloatMap luminance = height_from_image(*image);
  const Image normals = normal_map_from_height(luminance, options);
  if (!write_output_image(normals, opt.out, opt.bits)) return kExitSetup;
  std::cout << "wrote " << opt.out << " (" << normals.width << "x" << normals.height << ", "
            << opt.bits << "-bit)\n";
  if (wants_extra_maps(opt) &&
      !write_extra_maps(opt, options, prepared_heights(luminance, options), luminance))
    return kExitSetup;
  return kExitPass;
}

NormalMapOptions options_for_photos(const NormalMapCommandOptions& opt) {
  NormalMapOptions options = opt.map;
  options.blur_sharpen = opt.blur > 0.0f ? opt.blur : -opt.sharpen;
  options.bits = opt.bits;
  // A photo does not tile: its far border is another place.
  if (opt.edges_option == nullptr || opt.edges_option->count() == 0)
    options.edges = EdgeMode::clamp;
  return options;
}

int run_from_stereo(const NormalMapCommandOptions& opt) {
  const std::string& left_name = opt.stereo[0];
  const std::string& right_name = opt.stereo[1];
  auto left = read_input_image(left_name);
  auto right = read_input_image(right_name);
  if (!left || !right) return kExitSetup;
  const FloatMap luminance = height_from_image(*left);
  auto stereo = stereo_heights(luminance, height_from_image(*right), {}, left_name, right_name);
  print_diagnostics(stereo.diagnostics());
  if (!stereo) return kExitSetup;
  const StereoReport& r = stereo->report;
  std::cout << "matched " << r.inliers << " of " << r.matches << " feature pairs ("
            << r.keypoints_left << " and " << r.keypoints_right << " features); "
            << (r.rectified ? "already rectified" : "rectified by plane and parallax")
            << ", rows within " << r.rows_error << " px; disparities " << r.min_disparity << " to "
            << r.max_disparity << " px; " << static_cast<int>(r.valid_share * 100.0f + 0.5f)
            << "% of the left photo matched, the rest filled in\n";
  FloatMap heights = std::move(stereo->height);
  add_photo_detail(heights, luminance, opt.detail);
  NormalMapOptions options = options_for_photos(opt);
  // The relief spans 0..1 whatever the photo's size, so its slopes per pixel
  // shrink as the photo grows; a strength per 256 pixels keeps the normals
  // of one surface the same at any resolution.
  options.strength *= static_cast<float>(std::max(heights.width, heights.height)) / 256.0f;
  const Image normals = normal_map_from_height(heights, options);
  if (!write_output_image(normals, opt.out, opt.bits)) return kExitSetup;
  std::cout << "wrote " << opt.out << " (" << normals.width << "x" << normals.height << ", "
            << opt.bits << "-bit, from the stereo pair)\n";
  if (wants_extra_maps(opt) &&
      !write_extra_maps(opt, options, prepared_heights(heights, options), luminance))
    return kExitSetup;
  return kExitPass;
}

int run_from_photometric(const NormalMapCommandOptions& opt) {
  if (wants_extra_maps(opt)) {
    std::cerr << "normalmap: error: --photometric gives normals but no heights; --displacement, "
                 "--ao and --specular need heights (a height map or --stereo)\n";
    return kExitSetup;
  }
  std::vector<Image> photos;
  for (const std::string& path : opt.photometric) {
    auto photo = read_input_image(path);
    if (!photo) return kExitSetup;
    photos.push_back(std::move(*photo));
  }
  std::vector<glm::vec3> lights;
  if (opt.lights.empty()) {
    lights = ring_of_lights(static_cast<int>(photos.size()));
  } else {
    auto read = read_lights(opt.lights);
    print_diagnostics(read.diagnostics());
    if (!read) return kExitSetup;
    lights = std::move(*read);
  }
  auto normals = photometric_normals(photos, lights, opt.photometric);
  print_diagnostics(normals.diagnostics());
  if (!normals) return kExitSetup;
  // The inversions and the convention apply as to any normal map.
  const bool flip_y = opt.map.invert_green != (opt.map.convention == NormalConvention::directx);
  for (std::size_t i = 0; i < normals->pixels.size(); i += 3) {
    if (opt.map.invert_red) normals->pixels[i] = 1.0f - normals->pixels[i];
    if (flip_y) normals->pixels[i + 1] = 1.0f - normals->pixels[i + 1];
  }
  if (!write_output_image(*normals, opt.out, opt.bits)) return kExitSetup;
  std::cout << "wrote " << opt.out << " (" << normals->width << "x" << normals->height << ", "
            << opt.bits << "-bit, photometric stereo from " << photos.size() << " photos, "
            << (opt.lights.empty() ? "lights on a ring at 45 degrees" : "lights from " + opt.lights)
            << ")\n";
  return kExitPass;
}

// The same normals in the other frame, texel by texel, on the mesh's UV layout.
int run_convert(const NormalMapCommandOptions& opt) {
  const bool to_object = !opt.to_object.empty();
  const std::string& mesh_path = to_object ? opt.to_object : opt.to_tangent;
  auto map = read_normal_map(opt.input);
  auto mesh = read_uv_mesh(mesh_path);
  if (!map || !mesh) return kExitSetup;
  const SurfaceMap surface = rasterize_uv(*mesh, map->width, map->height);
  const std::size_t covered = surface.covered_count();
  if (covered == 0) {
    std::cerr << mesh_path << ": error: no triangle covers a texel of the " << map->width << "x"
              << map->height
              << " map: are its texture coordinates outside [0, 1] or all on a line?\n";
    return kExitSetup;
  }
  const Image out = to_object ? tangent_to_object(*map, surface) : object_to_tangent(*map, surface);
  if (!write_output_image(out, opt.out, opt.bits)) return kExitSetup;
  std::cout << "wrote " << opt.out << " (" << (to_object ? "object" : "tangent") << " space, "
            << out.width << "x" << out.height << ", " << opt.bits << "-bit; the mesh covers "
            << static_cast<double>(covered * 1000 / surface.samples.size()) / 10.0
            << "% of the texels, the rest is dilated)\n";
  return kExitPass;
}

int run_normalmap(const NormalMapCommandOptions& opt) {
  const int sources = (opt.input.empty() ? 0 : 1) + (opt.stereo.empty() ? 0 : 1) +
                      (opt.photometric.empty() ? 0 : 1);
  if (sources != 1) {
    std::cerr << "normalmap: error: give one source: a height map INPUT, --stereo LEFT RIGHT, or "
                 "--photometric IMG...\n";
    return kExitSetup;
  }
  if (opt.detail != 0.0f && opt.stereo.empty()) {
    std::cerr << "normalmap: error: --detail adds a photo's structure to stereo heights; it "
                 "needs --stereo LEFT RIGHT\n";
    return kExitSetup;
  }
  if (!opt.lights.empty() && opt.photometric.empty()) {
    std::cerr << "normalmap: error: --lights " << opt.lights << " goes with --photometric\n";
    return kExitSetup;
  }
  if (!opt.stereo.empty()) return run_from_stereo(opt);
  if (!opt.photometric.empty()) return run_from_photometric(opt);
  if (!opt.to_object.empty() || !opt.to_tangent.empty()) {
    if (!opt.displacement.empty() || !opt.ao.empty() || !opt.specular.empty()) {
      std::cerr << "normalmap: error: --displacement, --ao and --specular need heights; with "
                   "--to-object or --to-tangent "
                << opt.input << " is a normal map\n";
      return kExitSetup;
    }
    return run_convert(opt);
  }
  return run_from_height(opt);
}

}  // namespace

Command add_normalmap_command(CLI::App& app) {
  auto opt = std::make_shared<NormalMapCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "normalmap",
      "make a tangent-space normal map from a height map\n\n"
      "Height is the Rec. 709 luminance of the input. With the filter's slopes gx, gy (Sobel:\n"
      "-8 dh/dx per texel on a ramp; Scharr and central differences are scaled to the same\n"
      "gain), k = 2 strength / (1 + 2^level) and n = normalize(k gx, k gy, 1), each texel\n"
      "stores n * 0.5 + 0.5. The defaults are those of Sheet 1's normal maps.\n\n"
      "Examples:\n"
      "  shadergrade normalmap bumps-height.png -o bumps-normal.png\n"
      "  shadergrade normalmap rock.png -o rock-n.png --filter scharr --strength 4 --bits 16\n"
      "  shadergrade normalmap decal.png -o decal-n.png --edges clamp --convention directx\n\n"
      "With --to-object MESH (or --to-tangent MESH) INPUT is a tangent-space (object-space)\n"
      "normal map, converted texel by texel on the OBJ mesh's UV layout: T along increasing u\n"
      "(per triangle, orthonormalised against the interpolated normal N), B = +-N x T with the\n"
      "sign of the UV winding. Texels outside the UV islands are filled from the nearest\n"
      "covered texel.\n"
      "  shadergrade normalmap bumps-n.png --to-object knot.obj -o knot-object.png\n\n"
      "The other maps start from the heights h the normal map sees (after --invert-height,\n"
      "--blur, --sharpen):\n"
      "  --displacement D.png  h clamped to [0, 1], grey, 16-bit\n"
      "  --ao AO.png           horizon-based ambient occlusion of the surface z = 8 k h texels\n"
      "                        (the one the normals describe): along each of 8 directions d,\n"
      "                        theta_d = max(0, max over t <= radius of atan((z(p+td) - z(p)) / "
      "t)),\n"
      "                        ao = clamp(1 - ao_strength * mean_d sin(theta_d), 0, 1)\n"
      "  --specular S.png      s = clamp(contrast (v - 0.5) + 0.5 + brightness, 0, 1), v the\n"
      "                        heights or (--specular-from luminance) the input's luminance\n"
      "  shadergrade normalmap rock.png -o rock-n.png --displacement rock-d.png --ao rock-ao.png\n"
      "      --ao-radius 24 --specular rock-s.png --specular-contrast 1.5\n\n"
      "From photos of a surface (edges default to clamp):\n"
      "  --stereo LEFT RIGHT   two hand-held photos, RIGHT taken a step to the right of LEFT\n"
      "                        (swapped, bumps come out as dents). ORB features, matches\n"
      "                        consistent with one fundamental matrix (RANSAC), rectification\n"
      "                        as plane plus parallax, semi-global matching; the relief is\n"
      "                        the disparity less its mean plane, blurred by 2% of the photo's\n"
      "                        size and scaled to 0..1, then the filters above, with\n"
      "                        --strength per 256 pixels of photo (k grows with its size, so\n"
      "                        one surface gives one normal map at any resolution). --detail D "
      "adds\n"
      "                        the photo's fine structure: h' = h + D (Y - G_4(Y)), Y the left\n"
      "                        photo's luminance, G_4 a Gaussian of 4 pixels.\n"
      "  --photometric IMG...  three or more photos from one viewpoint under different lights:\n"
      "                        per pixel, least squares of I_i = rho (L_i . n) on linear\n"
      "                        (sRGB-decoded) luminance, shadowed readings left out. Lights\n"
      "                        from --lights FILE (x right, y up, z towards the camera), else\n"
      "                        a ring at 45 degrees elevation, the first from +x, then\n"
      "                        counter-clockwise.\n"
      "  shadergrade normalmap --stereo wall-l.jpg wall-r.jpg -o wall-n.png --detail 0.5\n"
      "  shadergrade normalmap --photometric p0.png p1.png p2.png p3.png -o n.png");
  cmd->add_option("INPUT", opt->input,
                  "height map (any image; colour is taken as luminance), or with --to-object "
                  "or --to-tangent a normal map");
  cmd->add_option("-o,--out", opt->out, "normal map to write (.png)")->required();
  const std::map<std::string, SlopeFilter> filters = {{"sobel", SlopeFilter::sobel},
                                                      {"scharr", SlopeFilter::scharr},
                                                      {"central", SlopeFilter::central}};
  cmd->add_option("--filter", opt->map.filter, "slope filter: sobel, scharr or central")
      ->transform(CLI::CheckedTransformer(filters, CLI::ignore_case))
      ->default_str("sobel");
  cmd->add_option("--strength", opt->map.strength, "slope scale")->capture_default_str();
  cmd->add_option("--level", opt->map.level,
                  "detail level: k = 2 strength / (1 + 2^level), each step up roughly halves the "
                  "slopes")
      ->capture_default_str();
  CLI::Option* blur =
      cmd->add_option("--blur", opt->blur, "Gaussian blur of the heights first, sigma in texels")
          ->check(CLI::Range(0.0f, 64.0f));
  cmd->add_option("--sharpen", opt->sharpen,
                  "sharpen the heights first: h' = 2 h - blur(h), sigma in texels")
      ->check(CLI::Range(0.0f, 64.0f))
      ->excludes(blur);
  cmd->add_flag("--invert-red", opt->map.invert_red, "negate x");
  cmd->add_flag("--invert-green", opt->map.invert_green, "negate y (the other convention)");
  cmd->add_flag("--invert-height", opt->map.invert_height, "dents instead of bumps");
  const std::map<std::string, NormalConvention> conventions = {
      {"opengl", NormalConvention::opengl}, {"directx", NormalConvention::directx}};
  cmd->add_option("--convention", opt->map.convention,
                  "opengl (+Y up: Blender, Unity, glTF) or directx (+Y down: Unreal)")
      ->transform(CLI::CheckedTransformer(conventions, CLI::ignore_case))
      ->default_str("opengl");
  const std::map<std::string, EdgeMode> edges = {{"wrap", EdgeMode::wrap},
                                                 {"clamp", EdgeMode::clamp}};
  opt->edges_option =
      cmd->add_option(
             "--edges", opt->map.edges,
             "wrap (tileable textures) or clamp (the border texel repeats; the default for "
             "photos)")
          ->transform(CLI::CheckedTransformer(edges, CLI::ignore_case))
          ->default_str("wrap");
  CLI::Option* object =
      cmd->add_option("--to-object", opt->to_object,
                      "convert the tangent-space normal map INPUT to object space on this OBJ");
  cmd->add_option("--to-tangent", opt->to_tangent,
                  "convert the object-space normal map INPUT to tangent space on this OBJ")
      ->excludes(object);
  cmd->add_option("--stereo", opt->stereo,
                  "heights from two photos of the surface, RIGHT taken from the right of LEFT")
      ->expected(2)
      ->type_name("LEFT RIGHT");
  cmd->add_option("--detail", opt->detail,
                  "with --stereo: add the photo's fine structure, h' = h + D (Y - G_4(Y))")
      ->capture_default_str();
  cmd->add_option("--photometric", opt->photometric,
                  "normals from three or more photos from one viewpoint under different lights")
      ->expected(3, 64)
      ->type_name("IMG...");
  cmd->add_option("--lights", opt->lights,
                  "with --photometric: one light direction \"x y z\" a line, in the photos' order");
  cmd->add_option("--displacement", opt->displacement,
                  "also write the heights as a 16-bit grey displacement map");
  cmd->add_option("--ao", opt->ao, "also write an ambient-occlusion map (see above)");
  cmd->add_option("--ao-radius", opt->ao_options.radius, "horizon search radius in texels")
      ->capture_default_str()
      ->check(CLI::Range(1.0f, 256.0f));
  cmd->add_option("--ao-strength", opt->ao_options.strength,
                  "darkening: 0 none, 1 the plain horizon estimate")
      ->capture_default_str()
      ->check(CLI::Range(0.0f, 4.0f));
  cmd->add_option("--specular", opt->specular, "also write a specular map (see above)");
  cmd->add_option("--specular-from", opt->specular_from,
                  "height or luminance: what the specular map is made of")
      ->capture_default_str()
      ->check(CLI::IsMember({"height", "luminance"}));
  cmd->add_option("--specular-contrast", opt->specular_options.contrast,
                  "contrast of the specular map around mid-grey")
      ->capture_default_str();
  cmd->add_option("--specular-brightness", opt->specular_options.brightness,
                  "added to the specular map after the contrast")
      ->capture_default_str();
  cmd->add_option("--bits", opt->bits, "bits per channel of the PNG")
      ->capture_default_str()
      ->check(CLI::IsMember({8, 16}));
  return {cmd, [opt] { return run_normalmap(*opt); }};
}

}  // namespace sg::cli
