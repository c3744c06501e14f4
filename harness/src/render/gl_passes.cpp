// Render passes of the GL backend: the targets an earlier pass draws into
// (a colour texture, a depth texture such as a shadow map, or a cube map's
// six faces) and the samplers that later draws read them with.
#include <cstdio>

#include "render/gl_backend.hpp"

namespace sg::render {

namespace {

GLenum colour_format(PassTarget::Format format) {
  switch (format) {
    case PassTarget::Format::rgba16f:
      return GL_RGBA16F;
    case PassTarget::Format::rgba32f:
      return GL_RGBA32F;
    case PassTarget::Format::rgba8:
      break;
  }
  return GL_RGBA8;
}

const char* kind_name(PassTarget::Kind kind) {
  switch (kind) {
    case PassTarget::Kind::depth:
      return "depth";
    case PassTarget::Kind::cube:
      return "cube";
    case PassTarget::Kind::colour:
      break;
  }
  return "colour";
}

}  // namespace

GLenum GlBackend::target_binding(const LiveTarget& target) {
  return target.kind == PassTarget::Kind::cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
}

Diagnostics GlBackend::check_pass(const RenderPass& pass) const {
  Diagnostics diagnostics;
  const PassTarget& t = pass.target;
  const std::string what = "pass '" + t.name + "'";
  const std::size_t calls = t.kind == PassTarget::Kind::cube ? 6 : 1;
  if (pass.calls.size() != calls) {
    diagnostics.error({}, 0,
                      what + " has " + std::to_string(pass.calls.size()) + " draw calls; its " +
                          kind_name(t.kind) + " target takes " + std::to_string(calls));
  }
  const int height = t.kind == PassTarget::Kind::cube ? t.width : t.height;
  if (t.width < 1 || height < 1 || t.width > max_texture_size_ || height > max_texture_size_) {
    diagnostics.error({}, 0,
                      what + ": a " + std::to_string(t.width) + "x" + std::to_string(height) +
                          " target is outside 1x1 to " + std::to_string(max_texture_size_) + "x" +
                          std::to_string(max_texture_size_));
  }
  diagnostics.append(check_size(t.width, height));
  for (const DrawCall& call : pass.calls) {
    if (call.mesh == nullptr) diagnostics.error({}, 0, what + " draws without a mesh");
  }
  return diagnostics;
}

Diagnostics GlBackend::create_target(const PassTarget& target, LiveTarget& out) {
  out.name = target.name;
  out.kind = target.kind;
  const int width = target.width;
  const int height = target.kind == PassTarget::Kind::cube ? target.width : target.height;
  const GLenum binding = target_binding(out);
  gl_.GenTextures(1, &out.texture);
  gl_.BindTexture(binding, out.texture);
  if (target.kind == PassTarget::Kind::depth) {
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, width, height, 0, GL_DEPTH_COMPONENT,
                   GL_FLOAT, nullptr);
  } else {
    const GLenum format = colour_format(target.format);
    const int faces = target.kind == PassTarget::Kind::cube ? 6 : 1;
    for (int face = 0; face < faces; ++face) {
      const GLenum image = faces == 6 ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + face : GL_TEXTURE_2D;
      gl_.TexImage2D(image, 0, static_cast<GLint>(format), width, height, 0, GL_RGBA, GL_FLOAT,
                     nullptr);
    }
  }
  // Only level 0 exists until a mip chain is made: the texture is complete
  // whatever the sampler's filter.
  if (!target.mipmaps) gl_.TexParameteri(binding, GL_TEXTURE_MAX_LEVEL, 0);
  gl_.BindTexture(binding, 0);

  gl_.GenFramebuffers(1, &out.framebuffer);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, out.framebuffer);
  if (target.kind == PassTarget::Kind::depth) {
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, out.texture, 0);
    gl_.DrawBuffer(GL_NONE);  // what the pass's fragment shader writes is not kept
    gl_.ReadBuffer(GL_NONE);
  } else {
    const GLenum first = target.kind == PassTarget::Kind::cube ? GL_TEXTURE_CUBE_MAP_POSITIVE_X
                                                                : GL_TEXTURE_2D;
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, first, out.texture, 0);
    gl_.GenRenderbuffers(1, &out.depth_buffer);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, out.depth_buffer);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, 0);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                out.depth_buffer);
  }
  const GLenum status = gl_.CheckFramebufferStatus(GL_FRAMEBUFFER);
  Diagnostics diagnostics = drain_errors("making the " + std::string(kind_name(target.kind)) +
                                         " target of pass '" + target.name + "'");
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", status);
    diagnostics.error({}, 0,
                      "the " + std::string(kind_name(target.kind)) + " target of pass '" +
                          target.name + "' is incomplete (status " + text + ")");
  }
  return diagnostics;
}

void GlBackend::delete_target(LiveTarget& target) {
  if (target.framebuffer != 0) gl_.DeleteFramebuffers(1, &target.framebuffer);
  if (target.depth_buffer != 0) gl_.DeleteRenderbuffers(1, &target.depth_buffer);
  if (target.texture != 0) gl_.DeleteTextures(1, &target.texture);
  target = LiveTarget{};
}

void GlBackend::configure_target_sampler(GLuint sampler, const TargetSampler& how) {
  GLint min_filter = GL_LINEAR;
  GLint mag_filter = GL_LINEAR;
  if (how.filter == TargetSampler::Filter::nearest) min_filter = mag_filter = GL_NEAREST;
  if (how.filter == TargetSampler::Filter::trilinear) min_filter = GL_LINEAR_MIPMAP_LINEAR;
  gl_.SamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, min_filter);
  gl_.SamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, mag_filter);
  const GLint wrap = how.repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  for (GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    gl_.SamplerParameteri(sampler, axis, wrap);
  if (how.compare) {
    gl_.SamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl_.SamplerParameteri(sampler, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  }
}

Diagnostics GlBackend::draw_pass(const RenderPass& pass, std::vector<LiveTarget>& targets) {
  Diagnostics diagnostics;
  Program* program = program_of(pass.program, diagnostics);
  if (program == nullptr) return diagnostics;
  LiveTarget target;
  diagnostics.append(create_target(pass.target, target));
  // What this pass may sample: the passes before it, never its own target.
  const std::vector<LiveTarget> earlier = targets;
  targets.push_back(target);
  if (diagnostics.has_errors()) return diagnostics;

  const bool cube = pass.target.kind == PassTarget::Kind::cube;
  const int width = pass.target.width;
  const int height = cube ? width : pass.target.height;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  for (std::size_t face = 0; face < pass.calls.size(); ++face) {
    const DrawCall& call = pass.calls[face];
    if (cube) {
      gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                               GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(face),
                               target.texture, 0);
    }
    gl_.Viewport(0, 0, width, height);
    gl_.ClearColor(call.clear_color.r, call.clear_color.g, call.clear_color.b, 1.0f);
    gl_.ClearDepth(1.0);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    Diagnostics drawn = draw_call(*program, call, earlier);
    if (drawn.has_errors()) {
      Diagnostics out;
      out.error({}, 0, "pass '" + pass.target.name + "' could not be drawn:");
      out.append(drawn);
      diagnostics.append(out);
      break;
    }
    diagnostics.append(drawn);
    ++stats_.pass_draws;
  }
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!diagnostics.has_errors() && pass.target.mipmaps &&
      pass.target.kind != PassTarget::Kind::depth) {
    const GLenum binding = target_binding(target);
    gl_.BindTexture(binding, target.texture);
    gl_.GenerateMipmap(binding);
    gl_.BindTexture(binding, 0);
  }
  diagnostics.append(drain_errors("drawing pass '" + pass.target.name + "'"));
  return diagnostics;
}

}  // namespace sg::render
