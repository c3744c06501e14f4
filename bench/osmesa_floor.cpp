// The floor a check of freshly edited shaders is measured against: a bare
// OSMesa program that does only what no check can avoid. It makes a GL 4.5
// core context on llvmpipe, compiles Sheet 1's four reference programs from
// their files, and draws and reads back 16 float targets at 512×512 (four
// per program: a 48×24 sphere, lit, two textures bound), then exits. No
// harness code runs: no validation, no scene model, no comparison, no
// report. Not a test; bench/fresh_check.py times it beside the check.
//
//   build/bin/osmesa_floor [reference folder]
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int kSize = 512;
constexpr int kTargetsPerProgram = 4;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

GLuint compile(GLenum kind, const std::string& path) {
  const std::string source = read_file(path);
  const char* text = source.c_str();
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) std::fprintf(stderr, "osmesa_floor: %s does not compile\n", path.c_str());
  return shader;
}

GLuint link(const std::string& folder, const std::string& task) {
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, folder + "/" + task + ".vert"));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, folder + "/" + task + ".frag"));
  glBindAttribLocation(program, 0, "aPosition");
  glBindAttribLocation(program, 1, "aNormal");
  glBindAttribLocation(program, 2, "aTexCoord");
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) std::fprintf(stderr, "osmesa_floor: %s does not link\n", task.c_str());
  return program;
}

// A UV sphere of radius 1: position, normal, uv per vertex, as triangles.
std::vector<float> sphere(int segments, int rings) {
  std::vector<float> grid;
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s <= segments; ++s) {
      const float u = static_cast<float>(s) / segments, v = static_cast<float>(r) / rings;
      const float theta = u * 6.2831853f, phi = v * 3.1415927f;
      const float x = std::sin(phi) * std::cos(theta), y = std::cos(phi),
                  z = std::sin(phi) * std::sin(theta);
      grid.insert(grid.end(), {x, y, z, x, y, z, u, v});
    }
  }
  std::vector<float> triangles;
  auto vertex = [&](int r, int s) {
    const float* p = &grid[static_cast<size_t>((r * (segments + 1) + s) * 8)];
    triangles.insert(triangles.end(), p, p + 8);
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      vertex(r, s), vertex(r + 1, s), vertex(r + 1, s + 1);
      vertex(r, s), vertex(r + 1, s + 1), vertex(r, s + 1);
    }
  }
  return triangles;
}

GLuint texture(unsigned char r, unsigned char g, unsigned char b) {
  std::vector<unsigned char> pixels(static_cast<size_t>(kSize) * kSize * 4);
  for (size_t i = 0; i < pixels.size(); i += 4) {
    pixels[i] = r, pixels[i + 1] = g, pixels[i + 2] = b, pixels[i + 3] = 255;
  }
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kSize, kSize, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  return id;
}

void set_uniforms(GLuint program, float angle) {
  // Column-major: a camera 3 units back on z, a 45° perspective.
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -3, 1};
  const float f = 1.0f / std::tan(0.3927f), n = 0.1f, fa = 100.0f;
  const float projection[16] = {f, 0, 0, 0, 0, f, 0, 0, 0, 0, (fa + n) / (n - fa), -1,
                                0, 0, 2 * fa * n / (n - fa), 0};
  const float normal[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  glUniformMatrix4fv(glGetUniformLocation(program, "uModel"), 1, GL_FALSE, identity);
  glUniformMatrix4fv(glGetUniformLocation(program, "uView"), 1, GL_FALSE, view);
  glUniformMatrix4fv(glGetUniformLocation(program, "uProjection"), 1, GL_FALSE, projection);
  glUniformMatrix3fv(glGetUniformLocation(program, "uNormalMatrix"), 1, GL_FALSE, normal);
  glUniform3f(glGetUniformLocation(program, "uCameraPos"), 0, 0, 3);
  glUniform3f(glGetUniformLocation(program, "uLightPos"), 2 * std::cos(angle), 2,
              2 * std::sin(angle) + 1);
  glUniform3f(glGetUniformLocation(program, "uLightColor"), 1, 1, 1);
  glUniform3f(glGetUniformLocation(program, "uAmbient"), 0.05f, 0.05f, 0.05f);
  glUniform3f(glGetUniformLocation(program, "uKd"), 0.8f, 0.8f, 0.8f);
  glUniform3f(glGetUniformLocation(program, "uKs"), 0.5f, 0.5f, 0.5f);
  glUniform1f(glGetUniformLocation(program, "uShininess"), 32);
  glUniform1f(glGetUniformLocation(program, "uGamma"), 2.2f);
  glUniform1i(glGetUniformLocation(program, "uNormalMap"), 0);
  glUniform1i(glGetUniformLocation(program, "uAlbedoMap"), 1);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string folder = argc > 1 ? argv[1] : SHADERGRADE_SOURCE_DIR "/reference/sheet1";
  const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 4,
                            OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  std::vector<unsigned char> window(4);
  if (!context || !OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    std::fprintf(stderr, "osmesa_floor: no GL 4.5 core context\n");
    return 1;
  }

  GLuint framebuffer = 0, color = 0, depth = 0;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, kSize, kSize);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, kSize, kSize);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  glViewport(0, 0, kSize, kSize);
  glEnable(GL_DEPTH_TEST);

  const std::vector<float> mesh = sphere(48, 24);
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.size() * sizeof(float)),
               mesh.data(), GL_STATIC_DRAW);
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                          reinterpret_cast<const void*>(static_cast<uintptr_t>(a * 3 * 4)));
  }
  glActiveTexture(GL_TEXTURE0);
  texture(128, 128, 255);
  glActiveTexture(GL_TEXTURE1);
  texture(200, 160, 120);

  std::vector<float> pixels(static_cast<size_t>(kSize) * kSize * 4);
  double checksum = 0;
  for (const char* task : {"gouraud", "phong", "normalmap", "gamma"}) {
    const GLuint program = link(folder, task);
    glUseProgram(program);
    for (int target = 0; target < kTargetsPerProgram; ++target) {
      set_uniforms(program, static_cast<float>(target));
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.size() / 8));
      glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_FLOAT, pixels.data());
      checksum += pixels[static_cast<size_t>(kSize / 2 * kSize + kSize / 2) * 4];
    }
  }
  // Printed so that no read-back can be skipped as unused.
  std::printf("osmesa_floor: 16 targets, centre sum %.4f\n", checksum);
  OSMesaDestroyContext(context);
  return 0;
}
