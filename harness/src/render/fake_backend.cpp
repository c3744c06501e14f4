// A backend without GL, for tests of what sits above the renderer: it
// "draws" an image that depends only on the program's sources and the draw
// call's uniforms and textures, and counts what it was asked to do.
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <type_traits>
#include <variant>

#include "shadergrade/render.hpp"
#include "shadergrade/text.hpp"

namespace sg {

namespace {

class FakeBackend final : public Backend {
 public:
  explicit FakeBackend(std::shared_ptr<FakeBackendCounts> counts) : counts_(std::move(counts)) {}

  BackendInfo info() const override {
    BackendInfo info;
    info.name = "fake";
    info.renderer = "fake renderer";
    info.gl_version = "3.3 (Core Profile) fake";
    info.vendor = "shadergrade";
    return info;
  }

  Result<ProgramId> build_program(const ShaderSource& vertex, const ShaderSource& fragment,
                                  const ProgramBindings&) override {
    ++counts_->programs_built;
    const ProgramId id = next_id_++;
    sources_[id] = content_hash(vertex.text + '\n' + fragment.text);
    return id;
  }

  void release_program(ProgramId program) override {
    ++counts_->programs_released;
    sources_.erase(program);
  }

  // Each pixel: red from the sources, green from the uniforms and textures,
  // blue a gradient over the image, so that another shader or another
  // scene draws another image and the same ones draw the same.
  // The passes' programs and uniforms count into the image's green.
  Result<Image> draw_passes(const std::vector<RenderPass>& passes, ProgramId program,
                            const DrawCall& call) override {
    double before = 0;
    for (const RenderPass& pass : passes) {
      auto it = sources_.find(pass.program);
      if (it == sources_.end()) {
        return single_error({}, 0, "pass program " + std::to_string(pass.program) +
                                       " was not built");
      }
      ++counts_->pass_draws;
      before += static_cast<double>(it->second % 997) / 997.0;
      for (const DrawCall& c : pass.calls) before += sum_of(c);
    }
    return draw_with(program, call, before);
  }

  Result<Image> draw(ProgramId program, const DrawCall& call) override {
    return draw_with(program, call, 0.0);
  }

 private:
  static double sum_of(const DrawCall& call) {
    double uniforms = 0;
    for (const Uniform& u : call.uniforms) {
      std::visit(
          [&](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, float> || std::is_same_v<T, int>) {
              uniforms += static_cast<double>(v);
            } else {
              const float* f = glm::value_ptr(v);
              for (std::size_t i = 0; i < sizeof(T) / sizeof(float); ++i) uniforms += f[i];
            }
          },
          u.value);
    }
    for (const TextureBinding& t : call.textures) {
      if (t.image && !t.image->pixels.empty()) uniforms += t.image->pixels[0] + 0.5 * t.unit;
    }
    for (const TargetSampler& t : call.targets) uniforms += 0.25 * (t.unit + 1);
    return uniforms;
  }

  Result<Image> draw_with(ProgramId program, const DrawCall& call, double before) {
    auto it = sources_.find(program);
    if (it == sources_.end()) {
      return single_error({}, 0, "program " + std::to_string(program) + " was not built");
    }
    ++counts_->draws;
    const double uniforms = sum_of(call) + before;
    const float red = static_cast<float>(it->second % 1000) / 1000.0f;
    const float green = static_cast<float>(uniforms - std::floor(uniforms));
    Image image(call.width, call.height);
    for (int y = 0; y < call.height; ++y) {
      for (int x = 0; x < call.width; ++x) {
        float* p = image.pixel(x, y);
        p[0] = red;
        p[1] = green;
        p[2] = static_cast<float>(x + y) / static_cast<float>(call.width + call.height);
      }
    }
    if (call.to_8bit_levels) quantize_to_8bit(image);
    return image;
  }

  std::shared_ptr<FakeBackendCounts> counts_;
  std::map<ProgramId, std::uint64_t> sources_;
  ProgramId next_id_ = 1;
};

}  // namespace

std::unique_ptr<Backend> make_fake_backend(std::shared_ptr<FakeBackendCounts> counts) {
  if (!counts) counts = std::make_shared<FakeBackendCounts>();
  return std::make_unique<FakeBackend>(std::move(counts));
}

}  // namespace sg
