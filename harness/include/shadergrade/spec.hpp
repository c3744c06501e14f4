// The sheet spec (exercises/<sheet>/sheet.toml): tasks, the student files,
// the shader interface, the scenes and the tolerances. Every error in a spec
// is reported with the spec's path and line.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shadergrade/compare.hpp"
#include "shadergrade/diagnostics.hpp"
#include "shadergrade/glsl.hpp"
#include "shadergrade/text.hpp"

namespace sg {

struct MeshSpec {
  enum class Kind { sphere, torus, plane, cube, obj };
  Kind kind = Kind::sphere;
  int segments = 32;           // sphere, torus: around the main axis
  int rings = 16;              // sphere: pole to pole
  bool mirror_u = false;       // sphere: u runs 0 -> 1 -> 0 (a mirrored-UV half)
  int sides = 16;              // torus: around the tube
  float major_radius = 1.0f;   // torus
  float minor_radius = 0.35f;  // torus
  float size = 2.0f;           // plane, cube
  int subdivisions = 1;        // plane
  float uv_scale = 1.0f;       // plane
  std::filesystem::path obj;   // obj: resolved against the sheet folder

  // Canonical text of every field that shapes the mesh (for content hashes).
  // Files appear by name only: their bytes are hashed separately, so a sheet
  // moved to another folder keeps its hashes.
  std::string canonical() const;
};

// Scale, then rotate about x, y, z (degrees, in that order), then translate.
struct TransformSpec {
  glm::vec3 translate{0.0f};
  glm::vec3 rotate_degrees{0.0f};
  glm::vec3 scale{1.0f};
  glm::mat4 matrix() const;
};

struct CameraSpec {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_degrees = 45.0f;  // vertical
  float near_plane = 0.1f;
  float far_plane = 100.0f;
  // Above 0, an orthographic view this many units high (a render pass's
  // camera, such as a directional light's), else a perspective one.
  float ortho_height = 0.0f;
};

// An image a scene gives: a file, or (where the sheet's [image.<id>] allows
// height maps) a height map that the harness turns into a tangent-space
// normal map when it loads the scene.
struct TextureSpec {
  std::filesystem::path file;  // resolved against the sheet folder
  bool from_height = false;    // `file` is a height map
  float strength = 2.5f;       // height map: slope scale (see texture.hpp)
  std::string canonical() const;
};

// A number or a vector of 2 to 4 numbers that a scene sets ("light.position",
// "material.kd", "gamma"): the values the sheet's uniforms take per scene.
struct SceneValue {
  std::vector<double> numbers;
  int line = 0;
};

struct SceneSpec {
  std::string id;
  std::string description;
  // From <spec>.<code>.toml's [scene.<id>], beside the file that defines it.
  Translations description_translations;
  int line = 0;  // where the scene is defined in the spec
  bool hidden = false;
  MeshSpec mesh;
  TransformSpec model;
  CameraSpec camera;
  // Every other number the scene sets, by path: `light = { position = [..] }`
  // is "light.position", `ambient = [..]` is "ambient". Which paths a scene
  // may set, and which it must, is the sheet's contract.
  std::map<std::string, SceneValue> values;
  // The images the scene gives, by the sheet's image ids ("normal_map").
  std::map<std::string, TextureSpec> images;
  int width = 512;
  int height = 512;
  glm::vec3 background{0.0f};

  // The value at `path` as a vec3 (a scalar fills all three), or `fallback`.
  glm::vec3 vec3_value(const std::string& path, glm::vec3 fallback) const;
  void set_value(const std::string& path, const glm::vec3& value);

  std::string canonical() const;
};

// How the textures a sheet's samplers read are made from a scene's images.
// The sheet declares one per sampler uniform; a known mistake may change
// some, to show what an asset made wrongly looks like.
struct TextureRecipe {
  std::string sampler;  // the sampler uniform it is bound to
  int unit = 0;         // its texture unit: the sampler's place among the sheet's samplers
  int line = 0;
  std::string image;    // the scene image it is made from (SheetSpec::images)
  // What is made of the image: "image" (as it is, mip levels averaged by the
  // backend), "averaged-normals" (unit normals, their averages down the mip
  // chain, each level rounded to `bits`: what Toksvig's filtering needs),
  // "lean-first" or "lean-second" (LEAN mapping's moment textures, see
  // lean.hpp; they also give the value "scale").
  std::string make = "image";
  int bits = 8;               // 8 or 16 per channel
  bool srgb = false;          // sampled as sRGB (8 bits only)
  bool mipmaps = true;        // trilinear with mip levels, else bilinear
  bool repeat = true;         // else clamped to the edge
  bool from_averaged_normals = false;  // lean-*: the chain from averaged normals, not moments
  // A render pass's target instead of an image (then `image` and `make` are
  // unused): the sampler reads what pass `pass` drew in this render.
  std::string pass;
  bool compare = false;  // a sampler2DShadow: depth compared with GL_LEQUAL
  bool nearest = false;  // a pass's target read without filtering

  std::string canonical() const;
  bool operator==(const TextureRecipe& other) const { return canonical() == other.canonical(); }
};

// The recipes of one render, in the sheet's sampler order.
struct TextureSettings {
  std::vector<TextureRecipe> recipes;

  const TextureRecipe* find(const std::string& sampler) const;
  std::string canonical() const;
  bool operator==(const TextureSettings& other) const { return canonical() == other.canonical(); }
};

// An image each scene may give under its id; a scene that gives none gets a
// 1x1 image of `missing` (a flat normal, a white albedo).
struct ImageSlot {
  std::string id;
  int line = 0;
  bool height_maps = false;  // may be given as { height = ..., strength = ... }
  glm::vec3 missing{1.0f};
};

// Where a uniform's value comes from.
struct UniformSource {
  enum class Kind {
    scene,    // a value the scene sets at `path`, else `numbers` (the default)
    derived,  // computed from the scene: `path` is one of derived_sources()
    constant, // `numbers`
    texture,  // a sampler: the unit of its texture (TextureSettings)
    texture_value,  // a value the recipe of sampler `texture` gives: `path` ("scale")
    pass_value,     // a value of render pass `texture`'s camera: `path` (pass_values())
  };
  Kind kind = Kind::scene;
  std::string path;
  std::string texture;
  std::vector<double> numbers;
  bool has_default = false;  // scene: `numbers` holds the default
};

// One uniform of the contract: what the shaders may declare and where the
// harness takes its value from.
struct ContractUniform {
  std::string name;
  std::string type;
  int line = 0;
  UniformSource source;
};

struct ContractAttribute {
  std::string name;
  std::string type;
  int location = 0;
  int line = 0;
  std::string semantic;  // the mesh stream it reads: "position", "normal" or "uv"
};

// Where a render pass looks from. The eye and the target are fixed points
// or scene values ("light.position"); the aspect is its target's.
struct PassCamera {
  std::string eye_path;  // a scene value, else `eye`
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  std::string target_path;
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_degrees = 60.0f;
  float ortho_height = 0.0f;  // above 0: orthographic
  float near_plane = 0.1f;
  float far_plane = 100.0f;
};

// A render pass the sheet supplies ([pass.<name>]): its own program drawn
// into a named target before a task's draw, which (like later passes) may
// sample it through a sampler whose texture is { pass = "<name>" }.
struct PassSpec {
  std::string name;
  int line = 0;
  std::filesystem::path vertex_file;  // resolved against the sheet folder
  std::filesystem::path fragment_file;
  // "colour", "depth" (a depth texture, as a shadow map is) or "cube" (six
  // colour faces drawn from the camera's eye, 90 degrees each, in GL's order
  // +X, -X, +Y, -Y, +Z, -Z).
  std::string target = "colour";
  std::string format = "rgba8";  // colour and cube: "rgba8", "rgba16f" or "rgba32f"
  int width = 1024;
  int height = 1024;  // a cube's faces are width x width
  // One triangle over the whole target (a post-process) instead of the
  // scene's mesh; its positions are in clip space, its uv 0 to 1 on screen.
  bool fullscreen = false;
  // Else the scene's own camera, as a post-process or an off-screen copy of
  // the scene wants.
  bool own_camera = false;
  PassCamera camera;
  glm::vec3 clear_color{0.0f};

  std::string canonical() const;
};

// The whole contract between a sheet and its shaders: everything the
// harness binds, by the sheet's names.
struct Contract {
  std::vector<ContractAttribute> attributes;
  std::vector<ContractUniform> uniforms;
  std::vector<ImageSlot> images;
  std::vector<PassSpec> passes;

  const PassSpec* find_pass(const std::string& name) const;

  const ContractUniform* find_uniform(const std::string& name) const;
  const ImageSlot* find_image(const std::string& id) const;
  // The uniform fed by the scene value or derived source `path`, if any.
  const ContractUniform* uniform_from(const std::string& path) const;
  std::string canonical() const;
};

// The derived sources a uniform may name, with their GLSL types.
const std::vector<std::pair<std::string, std::string>>& derived_sources();

// What a uniform may take of a render pass's camera ("pass.<name>.<value>"),
// with their GLSL types: view, projection, view_projection, eye.
const std::vector<std::pair<std::string, std::string>>& pass_values();

struct TaskSpec {
  std::string id;
  std::string title;
  Translations title_translations;  // from sheet.<code>.toml's [task.<id>]
  int line = 0;
  double points = 10.0;
  std::string vertex_file;  // relative to the student's folder
  std::string fragment_file;
  std::vector<std::string> scenes;  // ids into SheetSpec::scenes, in order
  // The sheet's render passes drawn, in this order, before the task's own
  // shaders; the student writes the last draw, the sheet the ones before.
  std::vector<std::string> passes;
  bool fullscreen = false;  // the task draws one full-screen triangle (a post-process)
  Tolerance tolerance;
};

// What a sheet does about a habit of students' editors or uploads (the
// [submission] table): a file saved with a byte-order mark, one with Windows
// or old Mac line endings, a task's file under another name, or in a folder
// below the submission's top. Graded as if written plainly, each is
// accepted silently, accepted with a warning (the default: students learn
// of it without losing points), costs the task `deduction` points, or
// makes the task an error.
enum class HabitPolicy { accept, warn, deduct, refuse };

struct HabitRule {
  HabitPolicy policy = HabitPolicy::warn;
  double deduction = 0;  // points off the task, for deduct
};

struct SubmissionRules {
  HabitRule bom;           // a UTF-8 byte-order mark at the start of a shader
  HabitRule line_endings;  // CRLF or lone CR line endings
  HabitRule file_name;     // found by case, a trailing .txt or an alternative extension
  HabitRule folder;        // found in a folder below the submission's top
  // The rules as text, for keys that decide a grade (the batch's journal).
  std::string canonical() const;
};

// "accept", "warn", "deduct", "refuse".
const char* habit_policy_name(HabitPolicy policy);

struct SheetSpec {
  std::filesystem::path file;  // the spec file as given
  std::filesystem::path dir;   // its folder; relative paths resolve here
  // The grading file this spec was loaded from (then the same as `file`);
  // empty for a public sheet. Its hidden scenes are what no student has seen.
  std::filesystem::path grading_file;
  std::string id;
  std::string title;
  Translations title_translations;  // from sheet.<code>.toml's [sheet] title
  std::string version;  // bumped when scenes or tolerances change
  double pixels_per_degree = 67.0206;
  std::filesystem::path reference_dir;     // solution shaders (may be absent)
  std::filesystem::path baked_images_dir;  // baked reference images
  std::filesystem::path default_student_dir;
  // The known-mistakes catalogue (see MistakeSpec); may be absent, and its
  // shaders may be absent where baked images of them stand in.
  std::filesystem::path mistakes_file;
  ShaderInterface interface;  // what validation checks, made from `contract`
  Contract contract;
  // The GLSL version and profile every task's shaders must declare; the
  // grader and `shadergrade validate --sheet` both check them from here.
  ValidationOptions validation;
  TextureSettings textures;
  SubmissionRules submission;  // the [submission] table
  std::vector<TaskSpec> tasks;
  std::vector<SceneSpec> scenes;

  const TaskSpec* find_task(const std::string& id) const;
  const SceneSpec* find_scene(const std::string& id) const;
};

// Parses and checks a spec. `path` is a sheet folder (its sheet.toml is read)
// or the spec file itself. Unknown keys, wrong types, missing scenes, missing
// asset files and duplicate ids are errors with file and line; all of them
// are reported, not only the first.
//
// A file with a [grading] table is a tutor's grading file (grading/<sheet>.toml):
// an overlay that names a public sheet and adds hidden scenes, written out or
// drawn from a seed, to its tasks. The result is the public sheet with those
// scenes appended (SceneSpec::hidden set, their ids added to the tasks'
// `scenes`), `file` and `grading_file` naming the grading file, and
// `baked_images_dir` taken from the grading file alone, so that baking the
// overlay never writes hidden images among the students' baked ones.
Result<SheetSpec> load_sheet(const std::filesystem::path& path);

// Same, from text already in memory; `display_path` names it in messages and
// `dir` resolves its relative paths.
Result<SheetSpec> parse_sheet(const std::string& text, const std::string& display_path,
                              const std::filesystem::path& dir);

// The translations of a file of texts a student reads (a sheet.toml, a
// grading file, a mistakes catalogue): each <stem>.<code>.toml beside it,
// <code> two lowercase letters, as in sheet.de.toml. Loading the file reads
// them; a kit copies them with it.
std::vector<std::filesystem::path> translations_of(const std::filesystem::path& file);

}  // namespace sg

namespace sg {

// A known mistake: the reference solution of one task with one deliberate
// misconception, and the hint a student gets whose image looks like it.
struct MistakeSpec {
  std::string task;
  std::string id;
  std::string title;
  std::string hint;
  // From the catalogue's mistakes.<code>.toml, [mistake.<task>.<id>].
  Translations title_translations;
  Translations hint_translations;
  std::filesystem::path dir;  // holds <task>.vert and <task>.frag (the task's file names)
  int line = 0;
  // Set for a mistake in the making of the textures rather than in the
  // shaders (`textures = { ... }` in the catalogue): these settings replace
  // the sheet's, and `dir` usually names the reference solution
  // (`shaders = "..."`, relative to the catalogue's folder).
  std::optional<TextureSettings> textures;
  // A mistake that no single render stands for, because real code varies
  // its constants, recognised by what it does to the image instead:
  // "light-distance-falloff", the light dimmed by any falloff 1 / (a + b d +
  // c d^2) with the distance to the light (attenuation); "light-gain", the
  // light's part scaled by one factor (a light power). Empty for none.
  std::string signature;
};

// The signatures a catalogue may name.
inline constexpr const char* kLightDistanceFalloff = "light-distance-falloff";
inline constexpr const char* kLightGain = "light-gain";

// Reads a mistakes catalogue (reference/<sheet>/mistakes/mistakes.toml); each
// entry's shaders live in <catalogue folder>/<task>/<id>/ (or its `shaders`
// folder), where a student kit has none (its baked images stand in). An
// entry's `textures` table overrides `sheet_textures`, the sheet's own.
Result<std::vector<MistakeSpec>> load_mistakes(const std::filesystem::path& file,
                                               const TextureSettings& sheet_textures = {});

// A correct solution written differently from the reference (another space,
// another formula): it must get full marks on every scene and renderer.
struct AlternativeSpec {
  std::string task;
  std::string id;
  std::string title;
  std::filesystem::path dir;  // holds the task's shader files
  int line = 0;
};

// Reads a catalogue of correct alternatives ([[alternative]] entries with
// task, id, title); each entry's shaders live in <catalogue folder>/<task>/<id>/.
Result<std::vector<AlternativeSpec>> load_alternatives(const std::filesystem::path& file);

}  // namespace sg
