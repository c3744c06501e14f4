// The GL backend against a real Mesa, through OSMesa and through EGL alike:
// what the grading depends on (exact colours, orientation, texel rounding,
// error places, caching).
#include "shadergrade/render.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "render/gl_backend.hpp"

namespace sg {
namespace {

using render::GlBackend;

const char* kPassVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexCoord;
out vec3 vNormal;
out vec2 vTexCoord;
void main() {
  vNormal = aNormal;
  vTexCoord = aTexCoord;
  gl_Position = vec4(aPosition, 1.0);
}
)";

const char* kFlatFragment = R"(#version 330 core
uniform vec3 uColor;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(uColor, 1.0); }
)";

// Colour from the interpolated normal: tells meshes apart without uniforms.
const char* kNormalFragment = R"(#version 330 core
in vec3 vNormal;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(vNormal, 1.0); }
)";

const char* kTextureFragment = R"(#version 330 core
in vec2 vTexCoord;
uniform sampler2D uTexture;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(texture(uTexture, vTexCoord).rgb, 1.0); }
)";

ShaderSource vertex_source(std::string text, std::string path = "test/pass.vert") {
  return {ShaderStage::vertex, std::move(path), std::move(text)};
}
ShaderSource fragment_source(std::string text, std::string path = "test/shader.frag") {
  return {ShaderStage::fragment, std::move(path), std::move(text)};
}

Vertex vertex(float x, float y, float z, glm::vec3 normal = {0, 0, 1}, glm::vec2 uv = {0, 0}) {
  return {{x, y, z}, normal, uv};
}

// Covers clip space [-1, 1]^2, uv (0, 0) at the bottom left.
Mesh full_screen_quad() {
  Mesh m;
  m.vertices = {vertex(-1, -1, 0, {0, 0, 1}, {0, 0}), vertex(1, -1, 0, {0, 0, 1}, {1, 0}),
                vertex(1, 1, 0, {0, 0, 1}, {1, 1}), vertex(-1, 1, 0, {0, 0, 1}, {0, 1})};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// A triangle in the upper-left quadrant of clip space (y > 0 is up in GL).
Mesh upper_left_triangle() {
  Mesh m;
  m.vertices = {vertex(-0.9f, 0.1f, 0), vertex(-0.1f, 0.1f, 0), vertex(-0.5f, 0.9f, 0)};
  m.indices = {0, 1, 2};
  return m;
}

bool same_color(const Image& image, int x, int y, glm::vec3 expected, float tolerance = 0.0f) {
  const float* p = image.pixel(x, y);
  return std::abs(p[0] - expected.r) <= tolerance && std::abs(p[1] - expected.g) <= tolerance &&
         std::abs(p[2] - expected.b) <= tolerance;
}

std::string color_at(const Image& image, int x, int y) {
  const float* p = image.pixel(x, y);
  std::ostringstream out;
  out << "(" << p[0] << ", " << p[1] << ", " << p[2] << ") at " << x << "," << y;
  return out.str();
}

std::string read_text(const std::string& relative) {
  std::ifstream in(std::string(SHADERGRADE_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool default_driver_is_llvmpipe() {
  const char* driver = std::getenv("GALLIUM_DRIVER");
  return driver == nullptr || std::string(driver) == "llvmpipe";
}

render::GlBackend::ContextFactory context_factory(const std::string& api) {
  return api == "egl" ? render::create_egl_context : render::create_osmesa_context;
}

Result<std::unique_ptr<Backend>> create_named(const std::string& api,
                                              const BackendOptions& options = {}) {
  BackendOptions named = options;
  named.backend = api;
  return create_backend(named);
}

// One backend per API for the whole suite, as in a grading run; every test
// runs through both.
class BackendTest : public testing::TestWithParam<std::string> {
 protected:
  static void TearDownTestSuite() {
    for (auto& [api, backend] : backends_) delete backend;
    backends_.clear();
    backend_ = nullptr;
  }
  void SetUp() override {
    if (GetParam() == "osmesa" && !render::osmesa_built()) {
      GTEST_SKIP() << "this build has no OSMesa (libOSMesa was not found)";
    }
    GlBackend*& backend = backends_[GetParam()];
    if (backend == nullptr) {
      // llvmpipe, which the exact colours below are for, also where EGL
      // would take a GPU; a driver named in the environment is left alone.
      BackendOptions options;
      if (GetParam() == "egl" && std::getenv("GALLIUM_DRIVER") == nullptr) {
        options.gallium_driver = "llvmpipe";
      }
      auto created = GlBackend::create(options, context_factory(GetParam()));
      ASSERT_TRUE(created.ok()) << created.diagnostics().to_string();
      backend = created.value().release();
    }
    backend_ = backend;
  }

  static ProgramId build(const std::string& fragment, const std::string& vertex = kPassVertex) {
    auto program = backend_->build_program(vertex_source(vertex), fragment_source(fragment), {});
    EXPECT_TRUE(program.ok()) << program.diagnostics().to_string();
    EXPECT_FALSE(program.diagnostics().has_errors());
    return program.ok() ? program.value() : -1;
  }

  static std::map<std::string, GlBackend*> backends_;
  static GlBackend* backend_;
};

std::map<std::string, GlBackend*> BackendTest::backends_;
GlBackend* BackendTest::backend_ = nullptr;

INSTANTIATE_TEST_SUITE_P(Apis, BackendTest, testing::Values("osmesa", "egl"),
                         [](const auto& param) { return param.param; });

TEST_P(BackendTest, InfoNamesTheApiRendererAndDriver) {
  const BackendInfo info = backend_->info();
  EXPECT_EQ(info.name, GetParam());
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_NE(info.gl_version.find("Core Profile"), std::string::npos) << info.gl_version;
  EXPECT_EQ(info.driver_version.rfind("Mesa ", 0), 0u) << info.driver_version;
  EXPECT_NE(info.context.find(GetParam() == "egl" ? "EGL" : "OSMesa"), std::string::npos)
      << info.context;
  EXPECT_EQ(backend_->renderer(), info.renderer + "; OpenGL " + info.gl_version);
}

TEST_P(BackendTest, RendererIsLlvmpipeCoreProfile) {
  const std::string renderer = backend_->renderer();
  EXPECT_NE(renderer.find("Core Profile"), std::string::npos) << renderer;
  EXPECT_NE(renderer.find("Mesa"), std::string::npos) << renderer;
  if (!default_driver_is_llvmpipe()) GTEST_SKIP() << "GALLIUM_DRIVER is set in the environment";
  EXPECT_NE(renderer.find("llvmpipe"), std::string::npos) << renderer;
}

TEST_P(BackendTest, FlatColourFillsTheImageExactly) {
  const ProgramId program = build(kFlatFragment);
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = 32;
  call.height = 24;
  call.uniforms = {{"uColor", glm::vec3(0.25f, 0.5f, 0.75f)}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(image.diagnostics().empty()) << image.diagnostics().to_string();
  ASSERT_EQ(image->width, 32);
  ASSERT_EQ(image->height, 24);
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x)
      ASSERT_TRUE(same_color(*image, x, y, {0.25f, 0.5f, 0.75f})) << color_at(*image, x, y);
  backend_->release_program(program);
}

TEST_P(BackendTest, ColoursAreClampedToTheUnitRange) {
  const ProgramId program = build(kFlatFragment);
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 4;
  call.uniforms = {{"uColor", glm::vec3(1.5f, -0.5f, 0.125f)}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 1, 1, {1.0f, 0.0f, 0.125f})) << color_at(*image, 1, 1);
  backend_->release_program(program);
}

// Rounded as it is read back, an image is what quantize_to_8bit makes of the
// same draw unrounded, bit for bit: over fine steps between the levels (the
// halves among them), outside [0, 1] and NaN, and in the last column, which
// the read-back converts on its own.
TEST_P(BackendTest, ARenderRoundedAsItIsReadIsTheUnroundedOneQuantized) {
  const ProgramId program = build(R"(#version 330 core
uniform float uZero;
layout(location = 0) out vec4 fragColor;
void main() {
  float i = floor(gl_FragCoord.y) * 61.0 + floor(gl_FragCoord.x);
  float v = i / (61.0 * 17.0) * 1.2 - 0.1;
  fragColor = vec4(v, (floor(i / 2.0) + 0.5) / 255.0, i == 7.0 ? uZero / uZero : 1.0 - v, 1.0);
}
)");
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = 61;
  call.height = 17;
  call.uniforms = {{"uZero", 0.0f}};
  Result<Image> unrounded = backend_->draw(program, call);
  call.to_8bit_levels = true;
  const Result<Image> rounded = backend_->draw(program, call);
  ASSERT_TRUE(unrounded.ok()) << unrounded.diagnostics().to_string();
  ASSERT_TRUE(rounded.ok()) << rounded.diagnostics().to_string();
  Image expected = *unrounded;
  quantize_to_8bit(expected);
  ASSERT_NE(expected.pixels, unrounded->pixels);  // the draw has values between the levels
  ASSERT_EQ(rounded->pixels.size(), expected.pixels.size());
  EXPECT_EQ(std::memcmp(rounded->pixels.data(), expected.pixels.data(),
                        expected.pixels.size() * sizeof(float)),
            0);
  backend_->release_program(program);
}

TEST_P(BackendTest, NonFiniteColoursAreCountedAndShownAsADisplayWould) {
  // NaN and infinities in chosen pixels: the first column, the middle one and
  // the last (which the read-back converts on its own); alpha is not counted.
  const ProgramId program = build(R"(#version 330 core
uniform float uZero;
layout(location = 0) out vec4 fragColor;
void main() {
  float nan = uZero / uZero;
  float inf = 1.0 / uZero;
  int x = int(gl_FragCoord.x);
  if (x == 0) fragColor = vec4(nan, 0.5, -inf, 1.0);
  else if (x == 3) fragColor = vec4(inf, -2.0, 0.75, nan);
  else if (x == 6) fragColor = vec4(0.25, inf, nan, 1.0);
  else fragColor = vec4(0.5, 0.25, 2.0, 1.0);
}
)");
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = 7;
  call.height = 3;
  call.uniforms = {{"uZero", 0.0f}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  // Two in the first column, one in the middle, two in the last: 5 a row.
  EXPECT_NE(image.diagnostics().to_string().find("15 colour values the shaders computed are NaN "
                                                 "or infinite"),
            std::string::npos)
      << image.diagnostics().to_string();
  for (int y = 0; y < 3; ++y) {
    EXPECT_TRUE(same_color(*image, 0, y, {0.0f, 0.5f, 0.0f})) << color_at(*image, 0, y);
    EXPECT_TRUE(same_color(*image, 3, y, {1.0f, 0.0f, 0.75f})) << color_at(*image, 3, y);
    EXPECT_TRUE(same_color(*image, 6, y, {0.25f, 1.0f, 0.0f})) << color_at(*image, 6, y);
    for (int x : {1, 2, 4, 5}) {
      EXPECT_TRUE(same_color(*image, x, y, {0.5f, 0.25f, 1.0f})) << color_at(*image, x, y);
    }
  }
  backend_->release_program(program);
}

TEST_P(BackendTest, ClearColourShowsWhereNothingIsDrawn) {
  const ProgramId program = build(kFlatFragment);
  const Mesh triangle = upper_left_triangle();
  DrawCall call;
  call.mesh = &triangle;
  call.width = call.height = 64;
  call.clear_color = {0.125f, 0.25f, 0.375f};
  call.uniforms = {{"uColor", glm::vec3(1.0f, 1.0f, 1.0f)}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  for (auto [x, y] : {std::pair{0, 0}, {63, 0}, {0, 63}, {63, 63}, {48, 48}})
    EXPECT_TRUE(same_color(*image, x, y, call.clear_color)) << color_at(*image, x, y);
  EXPECT_TRUE(same_color(*image, 16, 19, {1, 1, 1})) << color_at(*image, 16, 19);
  backend_->release_program(program);
}

TEST_P(BackendTest, RowZeroIsTheTop) {
  const ProgramId program = build(kFlatFragment);
  const Mesh triangle = upper_left_triangle();
  DrawCall call;
  call.mesh = &triangle;
  call.width = call.height = 64;
  call.uniforms = {{"uColor", glm::vec3(1.0f, 0.0f, 0.0f)}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  // Clip (-0.5, 0.4) is pixel (16, 19) with row 0 at the top.
  EXPECT_TRUE(same_color(*image, 16, 19, {1, 0, 0})) << color_at(*image, 16, 19);
  // Its mirror images, below and to the right, are empty.
  EXPECT_TRUE(same_color(*image, 16, 44, {0, 0, 0})) << color_at(*image, 16, 44);
  EXPECT_TRUE(same_color(*image, 47, 19, {0, 0, 0})) << color_at(*image, 47, 19);
  int top = 0, bottom = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) (y < 32 ? top : bottom) += image->pixel(x, y)[0] > 0.5f;
  EXPECT_GT(top, 200);
  EXPECT_EQ(bottom, 0);
  backend_->release_program(program);
}

TEST_P(BackendTest, UndeclaredUniformsAreIgnored) {
  const ProgramId program = build(kFlatFragment);
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 8;
  call.uniforms = {{"uNotDeclared", 2.0f},
                   {"uColor", glm::vec3(0.0f, 1.0f, 0.0f)},
                   {"uModel", glm::mat4(1.0f)},
                   {"uNormalMatrix", glm::mat3(1.0f)},
                   {"uSampler", 3}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(image.diagnostics().empty()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 4, 4, {0, 1, 0})) << color_at(*image, 4, 4);
  backend_->release_program(program);
}

TEST_P(BackendTest, UniformOfTheWrongTypeIsReportedByName) {
  const ProgramId program = build(kFlatFragment);
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 8;
  call.uniforms = {{"uColor", 1.0f}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_FALSE(image.ok());
  ASSERT_TRUE(image.diagnostics().has_errors());
  const std::string message = image.diagnostics().items()[0].message;
  EXPECT_NE(message.find("uColor"), std::string::npos) << message;
  EXPECT_NE(message.find("vec3"), std::string::npos) << message;
  backend_->release_program(program);
}

TEST_P(BackendTest, UniformValuesDoNotLeakIntoTheNextDraw) {
  // The initialiser is the value a draw that does not set uColor must see.
  const ProgramId program = build(R"(#version 330 core
uniform vec3 uColor = vec3(0.25, 0.5, 1.0);
uniform float uScale;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(uColor * (1.0 - uScale), 1.0); }
)");
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 4;
  call.uniforms = {{"uColor", glm::vec3(1.0f, 0.0f, 0.0f)}, {"uScale", 0.5f}};
  Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 1, 1, {0.5f, 0, 0})) << color_at(*image, 1, 1);
  call.uniforms.clear();
  image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 1, 1, {0.25f, 0.5f, 1.0f})) << color_at(*image, 1, 1);
  backend_->release_program(program);
}

TEST_P(BackendTest, TextureTexelsAreRoundedTo8Bits) {
  const ProgramId program = build(kTextureFragment);
  const Mesh quad = full_screen_quad();
  const glm::vec3 stored(0.33f, 0.5f, 0.8f);
  Image texture(4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) texture.pixel(x, y)[c] = stored[c];
  for (bool mipmaps : {false, true}) {
    DrawCall call;
    call.mesh = &quad;
    call.width = call.height = 16;
    call.uniforms = {{"uTexture", 2}};
    call.textures = {{2, &texture, mipmaps, /*repeat=*/true}};
    const Result<Image> image = backend_->draw(program, call);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    glm::vec3 expected;
    for (int c = 0; c < 3; ++c) expected[c] = std::floor(stored[c] * 255.0f + 0.5f) / 255.0f;
    EXPECT_EQ(expected.r, 84.0f / 255.0f);  // 0.33 is not a multiple of 1/255
    for (auto [x, y] : {std::pair{0, 0}, {8, 8}, {15, 15}})
      EXPECT_TRUE(same_color(*image, x, y, expected, 1e-6f))
          << color_at(*image, x, y) << " mipmaps " << mipmaps;
  }
  backend_->release_program(program);
}

TEST_P(BackendTest, TextureRowZeroIsTheTopOfTheImageAtVOne) {
  const ProgramId program = build(kTextureFragment);
  const Mesh quad = full_screen_quad();
  Image texture(2, 2);
  for (int x = 0; x < 2; ++x) {
    texture.pixel(x, 0)[0] = 1.0f;  // top row red
    texture.pixel(x, 1)[1] = 1.0f;  // bottom row green
  }
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 16;
  call.textures = {{0, &texture, /*mipmaps=*/false, /*repeat=*/false}};
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  // The quad has v = 1 at the top of the screen.
  EXPECT_TRUE(same_color(*image, 8, 0, {1, 0, 0}, 1e-6f)) << color_at(*image, 8, 0);
  EXPECT_TRUE(same_color(*image, 8, 15, {0, 1, 0}, 1e-6f)) << color_at(*image, 8, 15);
  backend_->release_program(program);
}

TEST_P(BackendTest, MipmapsAreSampledWhenTheTextureIsMinified) {
  // A 40x40 checkerboard drawn 8x8: each pixel centre falls on a texel centre
  // (uv * 40 - 0.5 = 5x + 2), so without mipmaps a pixel is black or white;
  // trilinear filtering reads the small levels, which are grey.
  const ProgramId program = build(kTextureFragment);
  const Mesh quad = full_screen_quad();
  Image texture(40, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x)
      for (int c = 0; c < 3; ++c) texture.pixel(x, y)[c] = (x + y) % 2 ? 1.0f : 0.0f;
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 8;
  for (bool mipmaps : {false, true}) {
    call.textures = {{0, &texture, mipmaps, true}};
    const Result<Image> image = backend_->draw(program, call);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    for (auto [x, y] : {std::pair{1, 1}, {4, 5}, {7, 0}}) {
      const float value = image->pixel(x, y)[0];
      if (mipmaps) {
        EXPECT_NEAR(value, 0.5f, 1.0f / 255) << color_at(*image, x, y);
      } else {
        EXPECT_TRUE(value < 1e-5f || value > 1 - 1e-5f) << color_at(*image, x, y);
      }
    }
  }
  backend_->release_program(program);
}

// Amplifies the texel's distance from 0.5, so that 16-bit precision shows.
const char* kAmplifyFragment = R"(#version 330 core
in vec2 vTexCoord;
uniform sampler2D uTexture;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4((texture(uTexture, vTexCoord).rgb - 0.5) * 256.0, 1.0); }
)";

const char* kLodFragment = R"(#version 330 core
in vec2 vTexCoord;
uniform sampler2D uTexture;
uniform float uLod;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(textureLod(uTexture, vTexCoord, uLod).rgb, 1.0); }
)";

TEST_P(BackendTest, SixteenBitTexturesKeepWhatEightBitsRound) {
  const ProgramId program = build(kAmplifyFragment);
  const Mesh quad = full_screen_quad();
  const float stored = 0.5f + 1.0f / 1024;  // 127.75 in 8 bits, 32831.4 in 16
  Image texture(16, 16, stored);
  DrawCall call;
  call.mesh = &quad;
  // One draw magnified (level 0), one minified (the computed 16-bit levels).
  for (int size : {32, 4}) {
    call.width = call.height = size;
    for (int bits : {16, 8}) {
      call.textures = {{.unit = 0, .image = &texture, .bits = bits}};
      const Result<Image> image = backend_->draw(program, call);
      ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
      // llvmpipe filters 16-bit texels in 2^-17 steps: 0.248 reads as 0.252.
      // 8 bits would give 0.502, an 8-bit step more or less a whole 1.0.
      const float expected =
          bits == 16 ? (32831.0f / 65535 - 0.5f) * 256 : (128.0f / 255 - 0.5f) * 256;
      EXPECT_NEAR(image->pixel(1, 1)[0], expected, bits == 16 ? 5e-3f : 1e-3f)
          << bits << " bits, " << size << " pixels: " << color_at(*image, 1, 1);
    }
  }
  backend_->release_program(program);
}

TEST_P(BackendTest, SrgbTexturesAreDecodedWhenSampled) {
  const ProgramId program = build(kTextureFragment);
  const Mesh quad = full_screen_quad();
  Image texture(4, 4, 0.5f);
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 8;
  for (bool srgb : {true, false}) {
    call.textures = {{.unit = 0, .image = &texture, .srgb = srgb}};
    const Result<Image> image = backend_->draw(program, call);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    // 128/255 decoded: ((0.50196 + 0.055) / 1.055)^2.4.
    const float expected = srgb ? 0.2158f : 128.0f / 255;
    EXPECT_NEAR(image->pixel(4, 4)[1], expected, 2e-3f)
        << "srgb " << srgb << ": " << color_at(*image, 4, 4);
  }
  call.textures = {{.unit = 0, .image = &texture, .bits = 16, .srgb = true}};
  const Result<Image> refused = backend_->draw(program, call);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.diagnostics().to_string().find("sRGB textures have 8"), std::string::npos)
      << refused.diagnostics().to_string();
  backend_->release_program(program);
}

TEST_P(BackendTest, SuppliedMipLevelsAreWhatAMinifiedDrawSamples) {
  const ProgramId program = build(kLodFragment);
  const Mesh quad = full_screen_quad();
  const Image base(8, 8, 0.0f);  // black; each level below has its own colour
  auto solid = [](int size, glm::vec3 colour) {
    Image level(size, size);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        for (int c = 0; c < 3; ++c) level.pixel(x, y)[c] = colour[c];
    return level;
  };
  const std::vector<glm::vec3> colours = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<Image> levels = {solid(4, colours[0]), solid(2, colours[1]),
                                     solid(1, colours[2])};
  const std::vector<Image> short_chain = {solid(4, colours[0])};
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 8;
  for (int lod = 0; lod <= 3; ++lod) {
    call.uniforms = {{"uLod", static_cast<float>(lod)}};
    call.textures = {{.unit = 0, .image = &base, .levels = &levels}};
    Result<Image> image = backend_->draw(program, call);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    const glm::vec3 expected = lod == 0 ? glm::vec3(0.0f) : colours[lod - 1];
    EXPECT_TRUE(same_color(*image, 4, 4, expected, 1e-6f)) << lod << ": " << color_at(*image, 4, 4);

    // Stopping after level 1: GL_TEXTURE_MAX_LEVEL clamps the rest to it.
    call.textures = {{.unit = 0, .image = &base, .levels = &short_chain}};
    image = backend_->draw(program, call);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    EXPECT_TRUE(same_color(*image, 4, 4, lod == 0 ? glm::vec3(0.0f) : colours[0], 1e-6f))
        << lod << " (short chain): " << color_at(*image, 4, 4);

    // The same level 0 without levels: the computed chain, black throughout.
    call.textures = {{.unit = 0, .image = &base}};
    image = backend_->draw(program, call);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    EXPECT_TRUE(same_color(*image, 4, 4, glm::vec3(0.0f), 1e-6f))
        << lod << " (computed): " << color_at(*image, 4, 4);
  }
  backend_->release_program(program);

  // texture() on a draw half the texture's size reads level 1.
  const ProgramId plain = build(kTextureFragment);
  call.width = call.height = 4;
  call.uniforms.clear();
  call.textures = {{.unit = 0, .image = &base, .levels = &levels}};
  const Result<Image> minified = backend_->draw(plain, call);
  ASSERT_TRUE(minified.ok()) << minified.diagnostics().to_string();
  EXPECT_TRUE(same_color(*minified, 2, 2, colours[0], 1e-6f)) << color_at(*minified, 2, 2);
  backend_->release_program(plain);
}

TEST_P(BackendTest, AWrongMipLevelSizeIsAClearError) {
  const ProgramId program = build(kTextureFragment);
  const Mesh quad = full_screen_quad();
  const Image base(8, 6, 0.5f);
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 4;
  struct Case {
    std::vector<Image> levels;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{Image(4, 4)}, "mip level 1 is 4x4; it must be 4x3"},
      {{Image(4, 3), Image(2, 2)}, "mip level 2 is 2x2; it must be 2x1"},
      {{Image(4, 3), Image(2, 1), Image(1, 1), Image(1, 1)}, "more than its 3 down to 1x1"},
  };
  for (const Case& c : cases) {
    call.textures = {{.unit = 0, .image = &base, .levels = &c.levels}};
    const Result<Image> image = backend_->draw(program, call);
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.diagnostics().to_string().find(c.message), std::string::npos)
        << image.diagnostics().to_string();
  }
  // Sizes that fit: drawn.
  const std::vector<Image> good = {Image(4, 3), Image(2, 1), Image(1, 1)};
  call.textures = {{.unit = 0, .image = &base, .levels = &good}};
  EXPECT_TRUE(backend_->draw(program, call).ok());
  backend_->release_program(program);
}

TEST_P(BackendTest, TexturesAndMeshesAreUploadedOncePerContent) {
  const ProgramId program = build(kTextureFragment);
  Mesh quad = full_screen_quad();
  // Contents no other test uses, so that earlier draws have not cached them.
  for (Vertex& v : quad.vertices) v.position.z = 0.0123f;
  Image texture(8, 8, 0.4321f);
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 8;
  call.textures = {{0, &texture, true, true}};
  const GlBackend::Stats before = backend_->stats();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(backend_->draw(program, call).ok());
  EXPECT_EQ(backend_->stats().mesh_uploads, before.mesh_uploads + 1);
  EXPECT_EQ(backend_->stats().texture_uploads, before.texture_uploads + 1);
  EXPECT_EQ(backend_->stats().mipmap_generations, before.mipmap_generations + 1);

  // Same objects, new contents: what a stale pointer would get wrong.
  texture.pixels.assign(texture.pixels.size(), 1.0f);
  for (Vertex& v : quad.vertices) v.position.x = v.position.x < 0 ? -1.0f : 0.0f;  // left half
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_EQ(backend_->stats().mesh_uploads, before.mesh_uploads + 2);
  EXPECT_EQ(backend_->stats().texture_uploads, before.texture_uploads + 2);
  EXPECT_TRUE(same_color(*image, 1, 4, {1, 1, 1})) << color_at(*image, 1, 4);
  EXPECT_TRUE(same_color(*image, 6, 4, {0, 0, 0})) << color_at(*image, 6, 4);
  backend_->release_program(program);
}

TEST_P(BackendTest, RebuildingTheSameSourcesReusesTheLinkedProgram) {
  // Mesa warns that x is used uninitialised, but only when its shader cache
  // is cold: driver warnings are not reported, so the result is the same
  // either way.
  const std::string fragment = R"(#version 330 core
uniform vec3 uColor;
layout(location = 0) out vec4 fragColor;
void main() { float x; fragColor = vec4(uColor, 1.0) + vec4(x * 0.0); }
)";
  const auto vs = vertex_source(kPassVertex, "test/reuse.vert");
  const auto fs = fragment_source(fragment, "test/reuse.frag");
  const GlBackend::Stats before = backend_->stats();
  Result<ProgramId> first = backend_->build_program(vs, fs, {});
  ASSERT_TRUE(first.ok()) << first.diagnostics().to_string();
  EXPECT_TRUE(first.diagnostics().empty()) << first.diagnostics().to_string();
  EXPECT_EQ(backend_->stats().program_links, before.program_links + 1);

  Result<ProgramId> second = backend_->build_program(vs, fs, {});
  ASSERT_TRUE(second.ok());
  EXPECT_NE(*first, *second);
  EXPECT_EQ(backend_->stats().program_links, before.program_links + 1);
  EXPECT_EQ(backend_->stats().program_reuses, before.program_reuses + 1);
  EXPECT_TRUE(second.diagnostics().empty());

  // Released handles are gone, but the program is kept for the next build.
  backend_->release_program(*first);
  backend_->release_program(*second);
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 4;
  call.uniforms = {{"uColor", glm::vec3(0.5f)}};
  EXPECT_FALSE(backend_->draw(*first, call).ok());
  Result<ProgramId> third = backend_->build_program(vs, fs, {});
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(backend_->stats().program_links, before.program_links + 1);
  const Result<Image> image = backend_->draw(*third, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 1, 1, glm::vec3(0.5f)));

  // Another path is another program: its errors would name that path.
  Result<ProgramId> other =
      backend_->build_program(vs, fragment_source(fragment, "test/other.frag"), {});
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(backend_->stats().program_links, before.program_links + 2);
  backend_->release_program(*third);
  backend_->release_program(*other);
}

TEST_P(BackendTest, CompileErrorsCarryTheFileAndLine) {
  const std::string fragment =
      "#version 330 core\n"                         // 1
      "layout(location = 0) out vec4 fragColor;\n"  // 2
      "void main() {\n"                             // 3
      "  vec3 c = vec3(1.0);\n"                     // 4
      "  fragColor = vec4(c, 1.0);\n"               // 5
      "  fragColor.x = undefinedThing;\n"           // 6
      "}\n";
  const std::string vertex =
      "#version 330 core\n"
      "layout(location = 0) in vec3 aPosition;\n"
      "void main() {\n"
      "  gl_Position = vec4(aPosition, 1.0) +;\n"  // 4
      "}\n";
  const Result<ProgramId> program =
      backend_->build_program(vertex_source(vertex, "student/sheet1/broken.vert"),
                              fragment_source(fragment, "student/sheet1/broken.frag"), {});
  ASSERT_FALSE(program.ok());
  bool vertex_seen = false, fragment_seen = false;
  for (const Diagnostic& d : program.diagnostics()) {
    if (d.severity != Severity::error) continue;
    if (d.file == "student/sheet1/broken.frag") {
      EXPECT_EQ(d.line, 6) << d.to_string();
      EXPECT_GT(d.column, 0) << d.to_string();
      EXPECT_NE(d.message.find("undefinedThing"), std::string::npos) << d.to_string();
      fragment_seen = true;
    } else if (d.file == "student/sheet1/broken.vert") {
      EXPECT_EQ(d.line, 4) << d.to_string();
      vertex_seen = true;
    } else {
      ADD_FAILURE() << "unexpected " << d.to_string();
    }
  }
  EXPECT_TRUE(vertex_seen) << program.diagnostics().to_string();
  EXPECT_TRUE(fragment_seen) << program.diagnostics().to_string();
}

TEST_P(BackendTest, LinkErrorsAreReported) {
  const Result<ProgramId> program =
      backend_->build_program(vertex_source(kPassVertex),
                              fragment_source(R"(#version 330 core
layout(location = 0) out vec4 fragColor;
vec3 shade();
void main() { fragColor = vec4(shade(), 1.0); }
)",
                                              "student/sheet1/link.frag"),
                              {});
  ASSERT_FALSE(program.ok());
  ASSERT_TRUE(program.diagnostics().has_errors());
  const Diagnostic& d = program.diagnostics().items()[0];
  EXPECT_EQ(d.file, "student/sheet1/link.frag") << d.to_string();
  EXPECT_NE(d.message.find("shade"), std::string::npos) << d.to_string();
}

TEST_P(BackendTest, AttributesWithoutLayoutAreBoundByName) {
  const std::string vertex = R"(#version 330 core
in vec2 texcoord;
in vec3 position;
out vec2 vTexCoord;
void main() { vTexCoord = texcoord; gl_Position = vec4(position, 1.0); }
)";
  const std::string fragment = R"(#version 330 core
in vec2 vTexCoord;
out vec4 fragColor;
void main() { fragColor = vec4(vTexCoord, 0.0, 1.0); }
)";
  const Result<ProgramId> program = backend_->build_program(
      vertex_source(vertex), fragment_source(fragment),
      {{{"position", 0}, {"normal", 1}, {"texcoord", 2}}, {{"fragColor", 0}}});
  ASSERT_TRUE(program.ok()) << program.diagnostics().to_string();
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 2;
  const Result<Image> image = backend_->draw(*program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  // Pixel centres at uv 0.25 and 0.75; top-right is (0.75, 0.75).
  EXPECT_TRUE(same_color(*image, 1, 0, {0.75f, 0.75f, 0}, 1e-5f)) << color_at(*image, 1, 0);
  EXPECT_TRUE(same_color(*image, 0, 1, {0.25f, 0.25f, 0}, 1e-5f)) << color_at(*image, 0, 1);
  backend_->release_program(*program);
}

TEST_P(BackendTest, DepthTestKeepsTheNearerSurface) {
  const ProgramId program = build(kNormalFragment);
  Mesh two;
  // Near red quad first, far green quad second, overlapping in the middle.
  for (auto [z, normal] : {std::pair{-0.5f, glm::vec3(1, 0, 0)}, {0.5f, glm::vec3(0, 1, 0)}}) {
    const auto base = static_cast<std::uint32_t>(two.vertices.size());
    two.vertices.push_back(vertex(-1, -1, z, normal));
    two.vertices.push_back(vertex(1, -1, z, normal));
    two.vertices.push_back(vertex(1, 1, z, normal));
    two.vertices.push_back(vertex(-1, 1, z, normal));
    two.indices.insert(two.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  DrawCall call;
  call.mesh = &two;
  call.width = call.height = 8;
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 4, 4, {1, 0, 0})) << color_at(*image, 4, 4);
  backend_->release_program(program);
}

TEST_P(BackendTest, BackFaceCullingIsOptional) {
  const ProgramId program = build(kFlatFragment);
  Mesh clockwise = full_screen_quad();
  clockwise.indices = {0, 2, 1, 0, 3, 2};
  DrawCall call;
  call.mesh = &clockwise;
  call.width = call.height = 4;
  call.uniforms = {{"uColor", glm::vec3(1.0f)}};
  Result<Image> image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 2, 2, {1, 1, 1}));
  call.cull_back_faces = true;
  image = backend_->draw(program, call);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  EXPECT_TRUE(same_color(*image, 2, 2, {0, 0, 0})) << color_at(*image, 2, 2);
  backend_->release_program(program);
}

TEST_P(BackendTest, DrawsAtDifferentSizes) {
  const ProgramId program = build(kFlatFragment);
  const Mesh triangle = upper_left_triangle();
  DrawCall call;
  call.mesh = &triangle;
  call.uniforms = {{"uColor", glm::vec3(1.0f)}};
  const int allocations = backend_->stats().target_allocations;
  int expected_allocations = allocations;
  int last_width = -1, last_height = -1;
  for (auto [w, h] : {std::pair{64, 32}, {17, 45}, {17, 45}, {200, 100}, {64, 32}}) {
    call.width = w;
    call.height = h;
    const Result<Image> image = backend_->draw(program, call);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    ASSERT_EQ(image->width, w);
    ASSERT_EQ(image->height, h);
    ASSERT_EQ(image->pixels.size(), static_cast<std::size_t>(w * h * 3));
    // Clip (-0.5, 0.4) in the triangle; (0.5, -0.4) outside, whatever the size.
    const int x_in = w / 4, y_in = h * 3 / 10;
    const int x_out = w * 3 / 4, y_out = h * 7 / 10;
    EXPECT_TRUE(same_color(*image, x_in, y_in, {1, 1, 1})) << color_at(*image, x_in, y_in);
    EXPECT_TRUE(same_color(*image, x_out, y_out, {0, 0, 0})) << color_at(*image, x_out, y_out);
    if (w != last_width || h != last_height) ++expected_allocations;
    last_width = w;
    last_height = h;
  }
  // The target was already allocated (at some size) by earlier tests; a size
  // equal to the current one reuses it.
  EXPECT_LE(backend_->stats().target_allocations, expected_allocations);
  EXPECT_GE(backend_->stats().target_allocations, expected_allocations - 1);
  backend_->release_program(program);
}

TEST_P(BackendTest, BadCallsAreDiagnosedNotDrawn) {
  const ProgramId program = build(kFlatFragment);
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  EXPECT_FALSE(backend_->draw(12345, call).ok());
  call.width = 0;
  EXPECT_FALSE(backend_->draw(program, call).ok());
  call.width = 8;
  call.mesh = nullptr;
  EXPECT_FALSE(backend_->draw(program, call).ok());
  Mesh broken = full_screen_quad();
  broken.indices.push_back(99);
  broken.indices.push_back(0);
  broken.indices.push_back(1);
  call.mesh = &broken;
  const Result<Image> image = backend_->draw(program, call);
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.diagnostics().to_string().find("99"), std::string::npos);
  call.mesh = &quad;
  call.textures = {{0, nullptr, true, true}};
  EXPECT_FALSE(backend_->draw(program, call).ok());
  // The backend is still usable afterwards.
  call.textures.clear();
  call.uniforms = {{"uColor", glm::vec3(0.5f)}};
  const Result<Image> good = backend_->draw(program, call);
  ASSERT_TRUE(good.ok()) << good.diagnostics().to_string();
  EXPECT_TRUE(same_color(*good, 0, 0, glm::vec3(0.5f)));
  backend_->release_program(program);
  EXPECT_FALSE(backend_->draw(program, call).ok());  // released
}

TEST_P(BackendTest, TwoBackendsInOneProcessEachUseTheirOwnContext) {
  auto second = create_named(GetParam());
  ASSERT_TRUE(second.ok()) << second.diagnostics().to_string();
  const Mesh quad = full_screen_quad();
  const ProgramId mine = build(kFlatFragment);
  auto theirs =
      (*second)->build_program(vertex_source(kPassVertex), fragment_source(kNormalFragment), {});
  ASSERT_TRUE(theirs.ok()) << theirs.diagnostics().to_string();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 4;
  call.uniforms = {{"uColor", glm::vec3(0.5f, 0.25f, 0.0f)}};
  for (int i = 0; i < 2; ++i) {
    const Result<Image> a = backend_->draw(mine, call);
    const Result<Image> b = (*second)->draw(*theirs, call);
    ASSERT_TRUE(a.ok()) << a.diagnostics().to_string();
    ASSERT_TRUE(b.ok()) << b.diagnostics().to_string();
    EXPECT_TRUE(same_color(*a, 1, 1, {0.5f, 0.25f, 0.0f})) << color_at(*a, 1, 1);
    EXPECT_TRUE(same_color(*b, 1, 1, {0, 0, 1})) << color_at(*b, 1, 1);
  }
  backend_->release_program(mine);
}

TEST_P(BackendTest, AnotherDriverAfterTheFirstContextIsAClearError) {
  if (!default_driver_is_llvmpipe()) GTEST_SKIP() << "GALLIUM_DRIVER is set in the environment";
  const char* before = std::getenv("GALLIUM_DRIVER");
  const std::string saved = before ? before : "";
  BackendOptions options;
  options.gallium_driver = "softpipe";
  auto other = create_named(GetParam(), options);
  if (saved.empty()) {
    unsetenv("GALLIUM_DRIVER");
  } else {
    setenv("GALLIUM_DRIVER", saved.c_str(), 1);
  }
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.diagnostics().to_string().find("once per process"), std::string::npos)
      << other.diagnostics().to_string();
}

// Render passes: a target drawn first, then sampled by the last draw.

// Draws uColor into the pass's target, as it is (values above 1 included).
const char* kFillFragment = R"(#version 330 core
uniform vec4 uColor;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = uColor; }
)";

// The last draw: a quarter of what the pass's target holds at vTexCoord.
const char* kQuarterFragment = R"(#version 330 core
in vec2 vTexCoord;
uniform sampler2D uTarget;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(texture(uTarget, vTexCoord).rgb / 4.0, 1.0); }
)";

RenderPass fill_pass(ProgramId program, const Mesh& mesh, PassTarget::Format format,
                     glm::vec4 colour) {
  RenderPass pass;
  pass.program = program;
  pass.target.name = "hdr";
  pass.target.format = format;
  pass.target.width = pass.target.height = 16;
  DrawCall call;
  call.mesh = &mesh;
  call.uniforms = {{"uColor", colour}};
  pass.calls.push_back(call);
  return pass;
}

TEST_P(BackendTest, FloatTargetsKeepWhatAnEightBitTargetClamps) {
  const ProgramId fill = build(kFillFragment);
  const ProgramId quarter = build(kQuarterFragment);
  const Mesh quad = full_screen_quad();
  DrawCall last;
  last.mesh = &quad;
  last.width = last.height = 8;
  last.uniforms = {{"uTarget", 0}};
  last.targets = {{0, "hdr"}};
  const glm::vec4 bright(3.0f, 0.5f, 0.25f, 1.0f);
  for (auto format : {PassTarget::Format::rgba16f, PassTarget::Format::rgba32f}) {
    auto image = backend_->draw_passes({fill_pass(fill, quad, format, bright)}, quarter, last);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    EXPECT_TRUE(same_color(*image, 4, 4, {0.75f, 0.125f, 0.0625f}, 1e-3f))
        << color_at(*image, 4, 4);
  }
  auto clamped = backend_->draw_passes({fill_pass(fill, quad, PassTarget::Format::rgba8, bright)},
                                       quarter, last);
  ASSERT_TRUE(clamped.ok()) << clamped.diagnostics().to_string();
  EXPECT_TRUE(same_color(*clamped, 4, 4, {0.25f, 0.125f, 0.0625f}, 2e-3f))
      << color_at(*clamped, 4, 4);
  // The targets live for one render: a draw without the pass cannot sample it.
  const Result<Image> without = backend_->draw(quarter, last);
  ASSERT_FALSE(without.ok());
  EXPECT_NE(without.diagnostics().to_string().find("samples target 'hdr', which no earlier pass"),
            std::string::npos)
      << without.diagnostics().to_string();
  EXPECT_GE(backend_->stats().pass_draws, 3);
  backend_->release_program(fill);
  backend_->release_program(quarter);
}

TEST_P(BackendTest, ADepthTargetIsReadAsDepthAndComparedBySampler2DShadow) {
  const ProgramId depth_only = build(kFlatFragment);
  // The left half of the target at NDC depth 0.2 (window depth 0.6), the
  // right half left at the cleared 1.
  Mesh left;
  left.vertices = {vertex(-1, -1, 0.2f), vertex(0, -1, 0.2f), vertex(0, 1, 0.2f),
                   vertex(-1, 1, 0.2f)};
  left.indices = {0, 1, 2, 0, 2, 3};
  RenderPass pass;
  pass.program = depth_only;
  pass.target.name = "shadow";
  pass.target.kind = PassTarget::Kind::depth;
  pass.target.width = pass.target.height = 32;
  DrawCall into;
  into.mesh = &left;
  into.uniforms = {{"uColor", glm::vec3(1.0f)}};
  pass.calls.push_back(into);

  const ProgramId read = build(R"(#version 330 core
in vec2 vTexCoord;
uniform sampler2D uDepth;
uniform sampler2DShadow uShadow;
layout(location = 0) out vec4 fragColor;
void main() {
  fragColor = vec4(texture(uDepth, vTexCoord).r, texture(uShadow, vec3(vTexCoord, 0.7)), 0.0, 1.0);
})");
  const Mesh quad = full_screen_quad();
  DrawCall last;
  last.mesh = &quad;
  last.width = last.height = 16;
  last.uniforms = {{"uDepth", 0}, {"uShadow", 1}};
  TargetSampler plain{0, "shadow", TargetSampler::Filter::nearest};
  TargetSampler compared{1, "shadow", TargetSampler::Filter::nearest};
  compared.compare = true;
  last.targets = {plain, compared};
  auto image = backend_->draw_passes({pass}, read, last);
  ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
  // 0.7 <= 0.6 fails on the left (in shadow), 0.7 <= 1 holds on the right.
  EXPECT_TRUE(same_color(*image, 3, 8, {0.6f, 0.0f, 0.0f}, 2e-3f)) << color_at(*image, 3, 8);
  EXPECT_TRUE(same_color(*image, 12, 8, {1.0f, 1.0f, 0.0f}, 2e-3f)) << color_at(*image, 12, 8);
  // Comparison asks for a depth target.
  RenderPass colour = fill_pass(depth_only, quad, PassTarget::Format::rgba8, glm::vec4(1.0f));
  colour.target.name = "shadow";
  colour.calls[0].uniforms = {{"uColor", glm::vec3(1.0f)}};
  const Result<Image> refused = backend_->draw_passes({colour}, read, last);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.diagnostics().to_string().find("holds no depth to compare with"),
            std::string::npos)
      << refused.diagnostics().to_string();
  backend_->release_program(depth_only);
  backend_->release_program(read);
}

TEST_P(BackendTest, TheSixFacesOfACubeTargetLieInGlsOrder) {
  const ProgramId fill = build(kFillFragment);
  const Mesh quad = full_screen_quad();
  RenderPass pass;
  pass.program = fill;
  pass.target.name = "sky";
  pass.target.kind = PassTarget::Kind::cube;
  pass.target.width = 8;
  const glm::vec4 colours[6] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1},
                                {1, 1, 0, 1}, {0, 1, 1, 1}, {1, 0, 1, 1}};
  for (const glm::vec4& c : colours) {
    DrawCall face;
    face.mesh = &quad;
    face.uniforms = {{"uColor", c}};
    pass.calls.push_back(face);
  }
  const ProgramId look = build(R"(#version 330 core
uniform samplerCube uSky;
uniform vec3 uDirection;
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(texture(uSky, uDirection).rgb, 1.0); }
)");
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int face = 0; face < 6; ++face) {
    DrawCall last;
    last.mesh = &quad;
    last.width = last.height = 4;
    last.uniforms = {{"uSky", 0}, {"uDirection", axes[face]}};
    last.targets = {{0, "sky"}};
    auto image = backend_->draw_passes({pass}, look, last);
    ASSERT_TRUE(image.ok()) << image.diagnostics().to_string();
    EXPECT_TRUE(same_color(*image, 2, 2, glm::vec3(colours[face]), 1e-3f))
        << "face " << face << ": " << color_at(*image, 2, 2);
  }
  // Six calls or none: a cube with one face drawn is refused.
  pass.calls.resize(1);
  DrawCall last;
  last.mesh = &quad;
  const Result<Image> refused = backend_->draw_passes({pass}, look, last);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.diagnostics().to_string().find("its cube target takes 6"), std::string::npos)
      << refused.diagnostics().to_string();
  backend_->release_program(fill);
  backend_->release_program(look);
}

// Tests that make their own backends (no shared one).
class ApiTest : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "osmesa" && !render::osmesa_built()) {
      GTEST_SKIP() << "this build has no OSMesa (libOSMesa was not found)";
    }
  }
};

INSTANTIATE_TEST_SUITE_P(Apis, ApiTest, testing::Values("osmesa", "egl"),
                         [](const auto& param) { return param.param; });

TEST_P(ApiTest, UnknownDriverIsAnErrorNotACrash) {
  // Mesa's OSMesa would crash on this name; the backend refuses it first.
  BackendOptions options;
  options.gallium_driver = "nosuchpipe";
  auto backend = create_named(GetParam(), options);
  ASSERT_FALSE(backend.ok());
  EXPECT_NE(backend.diagnostics().to_string().find("nosuchpipe"), std::string::npos);
}

TEST_P(ApiTest, CoreProfileBelow33IsRaisedTo33) {
  BackendOptions options;
  options.gl_major = 2;
  options.gl_minor = 1;
  auto backend = create_named(GetParam(), options);
  ASSERT_TRUE(backend.ok()) << backend.diagnostics().to_string();
  EXPECT_FALSE(backend.diagnostics().has_errors());
  EXPECT_NE((*backend)->renderer().find("Core Profile"), std::string::npos);
}

TEST(CreateBackend, AutoTakesOsmesaWhereItIsBuiltAndUnknownNamesAreErrors) {
  auto automatic = create_backend({});
  ASSERT_TRUE(automatic.ok()) << automatic.diagnostics().to_string();
  EXPECT_EQ((*automatic)->info().name, render::osmesa_built() ? "osmesa" : "egl");
  BackendOptions options;
  options.backend = "vulkan";
  auto unknown = create_backend(options);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.diagnostics().to_string().find("use auto, osmesa or egl"), std::string::npos)
      << unknown.diagnostics().to_string();
}

// What the softpipe child process checks; its exit code says what failed.
[[noreturn]] void render_with_softpipe(const std::string& api) {
  BackendOptions options;
  options.gallium_driver = "softpipe";
  auto backend = create_named(api, options);
  if (!backend.ok()) {
    std::fprintf(stderr, "%s", backend.diagnostics().to_string().c_str());
    std::exit(2);
  }
  std::fprintf(stderr, "renderer: %s\n", (*backend)->renderer().c_str());
  if ((*backend)->renderer().find("softpipe") == std::string::npos) std::exit(3);
  auto program =
      (*backend)->build_program(vertex_source(kPassVertex), fragment_source(kFlatFragment), {});
  if (!program.ok()) std::exit(4);
  const Mesh quad = full_screen_quad();
  DrawCall call;
  call.mesh = &quad;
  call.width = call.height = 16;
  call.uniforms = {{"uColor", glm::vec3(0.25f, 0.5f, 0.75f)}};
  auto image = (*backend)->draw(*program, call);
  if (!image.ok() || !same_color(*image, 5, 5, {0.25f, 0.5f, 0.75f})) std::exit(5);
  std::exit(0);
}

// Mesa picks its driver once per process, so softpipe runs in a child: the
// threadsafe death-test style re-executes this binary for just this test,
// with no llvmpipe context created before.
TEST_P(ApiTest, SoftpipeRendersInItsOwnProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(render_with_softpipe(GetParam()), testing::ExitedWithCode(0), "renderer: softpipe");
}

// Process CPU time (all threads) in ms: steadier than wall time on a loaded machine.
double cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) / 1e3;
  };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

// Timings for the report, printed, not asserted (they depend on the machine).
// Run alone so that the context is the process's first:
//   sg_render_tests --gtest_also_run_disabled_tests --gtest_filter='*Timing*osmesa'
// (or *egl), and with MESA_SHADER_CACHE_DISABLE=true for a cold Mesa shader
// cache.
TEST_P(ApiTest, DISABLED_TimingOfContextProgramAndDraw) {
  using Clock = std::chrono::steady_clock;
  struct Span {
    Clock::time_point wall = Clock::now();
    double cpu = cpu_ms();
    std::string done(int count = 1) const {
      const double w = std::chrono::duration<double, std::milli>(Clock::now() - wall).count();
      char text[64];
      std::snprintf(text, sizeof text, "%.1f ms wall, %.1f ms CPU", w / count,
                    (cpu_ms() - cpu) / count);
      return text;
    }
  };

  Span span;
  auto created = create_named(GetParam());
  const std::string context_time = span.done();
  ASSERT_TRUE(created.ok()) << created.diagnostics().to_string();
  Backend& backend = **created;

  // Eight distinct programs (a comment apart), as eight tasks would be.
  constexpr int kPrograms = 8;
  const std::string vertex_text = read_text("reference/sheet1/phong.vert");
  const std::string fragment_text = read_text("reference/sheet1/phong.frag");
  ASSERT_FALSE(vertex_text.empty());
  std::vector<ProgramId> programs;
  span = Span();
  for (int i = 0; i < kPrograms; ++i) {
    const std::string tag = "\n// program " + std::to_string(i) + "\n";
    auto program = backend.build_program(
        {ShaderStage::vertex, "reference/sheet1/phong.vert", vertex_text + tag},
        {ShaderStage::fragment, "reference/sheet1/phong.frag", fragment_text + tag}, {});
    ASSERT_TRUE(program.ok()) << program.diagnostics().to_string();
    programs.push_back(*program);
  }
  const std::string build_time = span.done(kPrograms);

  const Mesh sphere = make_sphere(64, 32);
  glm::mat4 projection(1.0f);
  projection[2][2] = -0.5f;  // keeps the unit sphere inside the depth range
  DrawCall call;
  call.mesh = &sphere;
  call.width = call.height = 512;
  call.clear_color = glm::vec3(0.1f);
  call.uniforms = {{"uModel", glm::mat4(1.0f)},
                   {"uView", glm::mat4(1.0f)},
                   {"uProjection", projection},
                   {"uNormalMatrix", glm::mat3(1.0f)},
                   {"uCameraPos", glm::vec3(0, 0, 3)},
                   {"uLightPos", glm::vec3(2, 2, 3)},
                   {"uLightColor", glm::vec3(1)},
                   {"uAmbient", glm::vec3(0.1f)},
                   {"uKd", glm::vec3(0.7f, 0.2f, 0.2f)},
                   {"uKs", glm::vec3(0.5f)},
                   {"uShininess", 32.0f}};
  span = Span();
  auto first = backend.draw(programs[0], call);
  const std::string first_draw_time = span.done();
  ASSERT_TRUE(first.ok()) << first.diagnostics().to_string();
  EXPECT_GT(first->pixel(256, 256)[0], 0.2f);  // the sphere covers the middle
  EXPECT_EQ(first->pixel(0, 0)[0], 0.1f);      // but not the corner
  span = Span();
  for (int i = 1; i < kPrograms; ++i) ASSERT_TRUE(backend.draw(programs[i], call).ok());
  const std::string other_first_draws_time = span.done(kPrograms - 1);

  constexpr int kDraws = 30;
  span = Span();
  for (int i = 0; i < kDraws; ++i) ASSERT_TRUE(backend.draw(programs[0], call).ok());
  const std::string steady_time = span.done(kDraws);

  // A new Mesh object each time: the content cache still hits.
  span = Span();
  for (int i = 0; i < kDraws; ++i) {
    const Mesh copy = sphere;
    DrawCall c = call;
    c.mesh = &copy;
    ASSERT_TRUE(backend.draw(programs[0], c).ok());
  }
  const std::string copied_time = span.done(kDraws);

  // Fixed cost of a draw (clear, read back, convert): a mesh that covers nothing.
  Mesh nothing;
  nothing.vertices = {Vertex{}, Vertex{}, Vertex{}};
  nothing.indices = {0, 1, 2};
  DrawCall empty = call;
  empty.mesh = &nothing;
  ASSERT_TRUE(backend.draw(programs[0], empty).ok());
  span = Span();
  for (int i = 0; i < kDraws; ++i) ASSERT_TRUE(backend.draw(programs[0], empty).ok());
  const std::string empty_time = span.done(kDraws);

  std::printf("renderer: %s\n", backend.renderer().c_str());
  std::printf("context creation (first in process):     %s\n", context_time.c_str());
  std::printf("build_program, phong, each of %d:         %s\n", kPrograms, build_time.c_str());
  std::printf("first 512x512 draw, 64x32 sphere, phong: %s\n", first_draw_time.c_str());
  std::printf("first draw of each other program:        %s\n", other_first_draws_time.c_str());
  std::printf("steady 512x512 draw (mean of %d):        %s\n", kDraws, steady_time.c_str());
  std::printf("steady draw, mesh object copied:         %s\n", copied_time.c_str());
  std::printf("512x512 draw covering nothing:           %s\n", empty_time.c_str());
  for (ProgramId p : programs) backend.release_program(p);
}

}  // namespace
}  // namespace sg
