// The files of a new sheet (scaffold.hpp). Each is written from a template
// below in which "@ID@" and "@TITLE@" stand for the sheet's id and title.
// The exercise is the smallest that shows every part of the format: diffuse
// lighting per fragment, with a non-uniformly scaled scene so that the
// normal matrix matters.
#include "shadergrade/scaffold.hpp"

#include <algorithm>
#include <cctype>

#include "shadergrade/files.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

const char* kSheetToml = R"(# @TITLE@: the contract students write against is README.md beside this
# file; the tasks, scenes and tolerances are here. The full format is in
# exercises/writing-a-sheet.md. Paths are relative to this folder.
#
# Made by `shadergrade new-sheet`. The usual next steps:
#   shadergrade check --sheet exercises/@ID@ --student reference/@ID@
#   shadergrade bake --sheet exercises/@ID@      (the images a kit grades with)
#   shadergrade calibrate --sheet grading/@ID@.toml --alternatives \
#       tests/data/alternatives/@ID@/alternatives.toml --write
#   shadergrade check --sheet exercises/@ID@      (the templates: 0 points)
# The exercise as scaffolded, its solution and its hidden scenes are written
# in the harness's source, which every student's kit holds: make it yours
# before handing it out.

[sheet]
id = "@ID@"
title = "@TITLE@"
# Raise it whenever the scenes or the contract change: it keys the caches.
version = "1"
reference = "../../reference/@ID@"
baked_images = "../../reference/@ID@/images"
mistakes = "../../reference/@ID@/mistakes/mistakes.toml"
student = "../../student/@ID@"

# Every input a shader may declare and where its value comes from. A name
# here that a shader does not declare is fine; one a shader declares that is
# not here is reported at the shader's line.
[interface]
# The mesh streams (position, normal, uv) at the locations the shaders use.
attributes = [
  { name = "aPosition", type = "vec3", location = 0, semantic = "position" },
  { name = "aNormal",   type = "vec3", location = 1, semantic = "normal" },
]
outputs = [{ name = "fragColor", type = "vec4", location = 0 }]
uniforms = [
  # Values derived from each scene's model transform and camera.
  { name = "uModel",        type = "mat4", source = "model" },
  { name = "uView",         type = "mat4", source = "view" },
  { name = "uProjection",   type = "mat4", source = "projection" },
  { name = "uNormalMatrix", type = "mat3", source = "normal_matrix" },
  # Scene values: a scene's `light = { position = ... }` is light.position;
  # scenes that leave one out get its default.
  { name = "uLightPos",     type = "vec3", source = "light.position", default = [3, 4, 5] },
  { name = "uLightColor",   type = "vec3", source = "light.color", default = [1, 1, 1] },
  { name = "uKd",           type = "vec3", source = "material.kd", default = [0.8, 0.5, 0.3] },
  # A constant, the same in every scene.
  { name = "uAmbient",      type = "vec3", value = [0.1, 0.1, 0.1] },
]

# A scene passes when at most max_error_share of its pixels have a FLIP
# error above error_threshold (after the silhouette mask) and the mean FLIP
# error is at most max_mean_error. `shadergrade calibrate --write` sets each
# task's bounds from the alternatives and the known mistakes.
[tolerance]
error_threshold = 0.2
max_error_share = 0.001
max_mean_error = 0.05
mask_color_threshold = 0.0313725490196   # 8/255
mask_radius = 1

[[task]]
id = "diffuse"
title = "Diffuse lighting per fragment"
points = 10
vertex = "diffuse.vert"
fragment = "diffuse.frag"
scenes = ["sphere-stretched", "torus"]

# Scenes: a mesh, a model transform, a camera, and the values the uniforms
# above take. Hidden scenes live in grading/@ID@.toml, never here.
[scene.sphere-stretched]
description = "a sphere stretched along x and flattened along y, lit from the upper right"
mesh = { kind = "sphere", segments = 64, rings = 32 }
model = { scale = [1.6, 0.7, 1.0], rotate = [0, 0, 25] }
camera = { eye = [0, 0, 4.5], target = [0, 0, 0], fov = 45 }
light = { position = [4, 3, 3] }
resolution = [256, 256]

[scene.torus]
description = "a torus tilted towards the camera, a warm light to the left"
mesh = { kind = "torus", segments = 64, sides = 32, major_radius = 1, minor_radius = 0.4 }
model = { rotate = [60, 0, 0] }
camera = { eye = [0, 0, 4], target = [0, 0, 0], fov = 45 }
light = { position = [-3, 2, 4], color = [1, 0.9, 0.7] }
material = { kd = [0.3, 0.6, 0.8] }
resolution = [256, 256]
)";

const char* kReadme = R"(# @TITLE@

## Task `diffuse`: diffuse lighting per fragment (10 points)

Write `diffuse.vert` and `diffuse.frag` in your copy of `student/@ID@/`.
The vertex shader passes the world-space position and normal on; the
fragment shader lights each fragment with one point light:

    N = normalize(interpolated world-space normal)
    L = normalize(uLightPos - P)
    color = uAmbient * uKd + uLightColor * uKd * max(dot(N, L), 0)

and writes `vec4(color, 1.0)` to `fragColor`. No gamma encoding.

## What the harness gives your shaders

| input | type | meaning |
|---|---|---|
| `aPosition` (location 0) | vec3 | object-space position |
| `aNormal` (location 1) | vec3 | object-space unit normal |
| `uModel`, `uView`, `uProjection` | mat4 | object to world, world to eye, eye to clip |
| `uNormalMatrix` | mat3 | transpose(inverse(mat3(uModel))): normals to world space |
| `uLightPos` | vec3 | the point light, world space |
| `uLightColor` | vec3 | its colour, linear RGB |
| `uKd` | vec3 | the diffuse reflectance |
| `uAmbient` | vec3 | the ambient light |

The scenes scale their models non-uniformly: transform normals with
`uNormalMatrix`, not with `uModel`.

## Checking your work

    shadergrade check --sheet exercises/@ID@

shows per task whether your images match the reference, and where they
differ, with a hint when your image looks like a known mistake.
)";

const char* kReferenceVert = R"(#version 330 core
// Sheet @ID@, task "diffuse": model solution, vertex shader.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vWorldPos;
out vec3 vWorldNormal;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPos = world.xyz;
    // The normal matrix keeps normals perpendicular under non-uniform scale.
    vWorldNormal = uNormalMatrix * aNormal;
    gl_Position = uProjection * uView * world;
}
)";

const char* kReferenceFrag = R"(#version 330 core
// Sheet @ID@, task "diffuse": model solution, fragment shader.

in vec3 vWorldPos;
in vec3 vWorldNormal;

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uKd;
uniform vec3 uAmbient;

layout(location = 0) out vec4 fragColor;

void main() {
    // Interpolation shortens unit vectors: normalise again.
    vec3 N = normalize(vWorldNormal);
    vec3 L = normalize(uLightPos - vWorldPos);
    vec3 color = uAmbient * uKd + uLightColor * uKd * max(dot(N, L), 0.0);
    fragColor = vec4(color, 1.0);
}
)";

const char* kTemplateVert = R"(#version 330 core
// Sheet @ID@, task "diffuse": vertex shader. See README.md of the sheet.
// As handed out, it only places the mesh on screen.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

// TODO 1: declare outputs for the world-space position and normal.

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    // TODO 2: write the world-space position and the world-space normal
    //         (transformed with uNormalMatrix) to your outputs.
    gl_Position = uProjection * uView * world;
}
)";

const char* kTemplateFrag = R"(#version 330 core
// Sheet @ID@, task "diffuse": fragment shader. See README.md of the sheet.
// As handed out, it writes the flat colour uKd.

// TODO 1: declare the inputs matching the outputs of diffuse.vert.

uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uKd;
uniform vec3 uAmbient;

layout(location = 0) out vec4 fragColor;

void main() {
    // TODO 2: N (the interpolated normal, normalised again) and L (from the
    //         fragment towards uLightPos).
    // TODO 3: color = uAmbient * uKd + uLightColor * uKd * max(dot(N, L), 0)
    fragColor = vec4(uKd, 1.0);
}
)";

const char* kMistakesToml = R"(# Known mistakes of @TITLE@. Each entry names a shader pair in
# mistakes/<task>/<id>/: the reference with one deliberate misconception. A
# failing submission whose image is closer to one of these renders than to
# the reference is told the entry's hint. Every mistake must fail a public
# scene and be recognised there (the conformance suite checks both).

[[mistake]]
task = "diffuse"
id = "model-matrix-normals"
title = "normals transformed with mat3(uModel) instead of uNormalMatrix"
hint = "Your image matches a render where normals are transformed with the model matrix. Under non-uniform scaling that tilts them; transform normals with uNormalMatrix."

[[mistake]]
task = "diffuse"
id = "light-vector-reversed"
title = "the light vector points from the light to the surface"
hint = "Your image matches a render where L points from the light towards the surface, so the side facing away from the light is lit. Use L = normalize(uLightPos - P)."
)";

// The German texts: a language is a file beside the one it translates.
const char* kSheetGermanToml = R"(# The German texts of @TITLE@ (sheet.toml): [sheet] gives its title,
# [task.<id>] a task's title, [scene.<id>] a scene's description. A text not
# given here reads in English in a German report (--lang de). Its title is
# the English one until you write it in German.

[sheet]
title = "@TITLE@"

[task.diffuse]
title = "Diffuse Beleuchtung pro Fragment"

[scene.sphere-stretched]
description = "eine Kugel, entlang x gestreckt und entlang y abgeflacht, Licht von rechts oben"

[scene.torus]
description = "ein zur Kamera geneigter Torus, ein warmes Licht links"
)";

const char* kGradingGermanToml = R"(# The German description of the hidden scene of @TITLE@ (@ID@.toml).

[scene.hidden-@ID@-cube-low-light]
description = "ein abgeflachter Würfel, um zwei Achsen gedreht, das Licht tief links"
)";

const char* kMistakesGermanToml = R"(# The German texts of the known mistakes of @TITLE@ (mistakes.toml): each
# [mistake.<task>.<id>] gives that mistake's title and hint.

[mistake.diffuse.model-matrix-normals]
title = "Normalen mit mat3(uModel) statt mit uNormalMatrix transformiert"
hint = "Dein Bild entspricht einem Rendering, bei dem die Normalen mit der Modellmatrix transformiert werden. Bei nicht-uniformer Skalierung kippt das die Normalen; transformiere Normalen mit uNormalMatrix."

[mistake.diffuse.light-vector-reversed]
title = "der Lichtvektor zeigt vom Licht zur Oberfläche"
hint = "Dein Bild entspricht einem Rendering, bei dem L vom Licht zur Oberfläche zeigt, sodass die vom Licht abgewandte Seite beleuchtet ist. Verwende L = normalize(uLightPos - P)."
)";

const char* kAlternativesToml = R"(# Correct solutions of @TITLE@ written differently from the reference:
# each entry names a shader pair in <task>/<id>/ and must get full marks on
# every public and hidden scene.

[[alternative]]
task = "diffuse"
id = "eye-space"
title = "lighting in eye space: position, normal and light transformed with uView"
)";

// The eye-space alternative: uView is rigid, so its upper 3x3 carries
// world-space normals into eye space unchanged in length.
const char* kEyeSpaceVert = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

out vec3 vEyePos;
out vec3 vEyeNormal;

void main() {
    vec4 eye = uView * (uModel * vec4(aPosition, 1.0));
    vEyePos = eye.xyz;
    vEyeNormal = mat3(uView) * (uNormalMatrix * aNormal);
    gl_Position = uProjection * eye;
}
)";

const char* kEyeSpaceFrag = R"(#version 330 core
in vec3 vEyePos;
in vec3 vEyeNormal;

uniform mat4 uView;
uniform vec3 uLightPos;
uniform vec3 uLightColor;
uniform vec3 uKd;
uniform vec3 uAmbient;

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 lightEye = (uView * vec4(uLightPos, 1.0)).xyz;
    vec3 N = normalize(vEyeNormal);
    vec3 L = normalize(lightEye - vEyePos);
    float lambert = clamp(dot(N, L), 0.0, 1.0);
    fragColor = vec4(uKd * (uAmbient + uLightColor * lambert), 1.0);
}
)";

const char* kGradingToml = R"(# Grading file of @TITLE@: the hidden scenes tutors grade with. No
# student kit holds this file. A shader that hard-codes a public scene's
# light passes that scene and fails these. The keys are documented at the
# top of grading/sheet1.toml.
#
# Change these scenes before students see the sheet: every student's kit
# holds the harness's source, and with it the scaffold these came from.

[grading]
sheet = "../exercises/@ID@"

[[hidden]]
task = "diffuse"
scenes = ["hidden-@ID@-cube-low-light"]

# Two more scenes drawn from the seed, each with its own light.
[[generate]]
tasks = ["diffuse"]
from = "sphere-stretched"
count = 2
seed = 1
light.position = { min = [-4, -2, 2], max = [4, 4, 5] }

[scene.hidden-@ID@-cube-low-light]
description = "a flattened cube turned on two axes, the light low to the left"
mesh = { kind = "cube", size = 1.4 }
model = { scale = [1.3, 0.6, 1.0], rotate = [30, 40, 0] }
camera = { eye = [0, 1, 4], target = [0, 0, 0], fov = 45 }
light = { position = [-4, 0.5, 2] }
resolution = [256, 256]
)";

// A known mistake: the reference's text with one passage changed, so that
// it reads as the reference with one deliberate misconception.
std::string mistaken(std::string text, const std::string& what, const std::string& passage,
                     const std::string& instead) {
  const std::string solution = "model solution";
  text.replace(text.find(solution), solution.size(), "known mistake (" + what + ")");
  text.replace(text.find(passage), passage.size(), instead);
  return text;
}

std::string filled(std::string text, const std::string& id, const std::string& title) {
  for (const auto& [mark, value] : {std::pair{std::string("@ID@"), id},
                                    std::pair{std::string("@TITLE@"), title}}) {
    for (std::size_t at = text.find(mark); at != std::string::npos;
         at = text.find(mark, at + value.size())) {
      text.replace(at, mark.size(), value);
    }
  }
  return text;
}

// The title inside a TOML basic string.
std::string toml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

bool valid_id(const std::string& id) {
  return !id.empty() && std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
}

}  // namespace

Result<SheetLayout> sheet_layout(const fs::path& sheet_dir) {
  std::error_code ec;
  const fs::path dir = fs::absolute(sheet_dir, ec).lexically_normal();
  const fs::path trimmed = dir.has_filename() ? dir : dir.parent_path();
  SheetLayout layout;
  layout.id = trimmed.filename().string();
  if (trimmed.parent_path().filename() != "exercises") {
    return single_error(sheet_dir.string(), 0,
                        "a new sheet goes in the course's exercises folder, as exercises/<id>: "
                        "its reference, templates and grading file are laid out beside it");
  }
  if (!valid_id(layout.id)) {
    return single_error(sheet_dir.string(), 0,
                        "'" + layout.id +
                            "' cannot be a sheet id: use letters, digits, '-' and '_' only");
  }
  layout.course = trimmed.parent_path().parent_path();
  layout.sheet_dir = trimmed;
  layout.reference_dir = layout.course / "reference" / layout.id;
  layout.student_dir = layout.course / "student" / layout.id;
  layout.grading_file = layout.course / "grading" / (layout.id + ".toml");
  layout.alternatives_dir = layout.course / "tests/data/alternatives" / layout.id;
  return layout;
}

Result<std::vector<fs::path>> scaffold_sheet(const SheetLayout& layout,
                                             const ScaffoldOptions& options) {
  const std::string title = options.title.empty() ? "Sheet " + layout.id : options.title;
  if (title.find_first_of("\r\n") != std::string::npos) {
    return single_error({}, 0, "a sheet's title is one line");
  }
  const fs::path mistakes = layout.reference_dir / "mistakes";
  const fs::path alternative = layout.alternatives_dir / "diffuse/eye-space";
  const std::string model_matrix_normals = mistaken(
      kReferenceVert, "normals transformed with the model matrix",
      "    // The normal matrix keeps normals perpendicular under non-uniform scale.\n"
      "    vWorldNormal = uNormalMatrix * aNormal;",
      "    vWorldNormal = mat3(uModel) * aNormal;");
  const std::string light_reversed =
      mistaken(kReferenceFrag, "L from the light towards the surface",
               "normalize(uLightPos - vWorldPos)", "normalize(vWorldPos - uLightPos)");
  const std::vector<std::pair<fs::path, std::string>> files = {
      {layout.sheet_dir / "sheet.toml", kSheetToml},
      {layout.sheet_dir / "sheet.de.toml", kSheetGermanToml},
      {layout.sheet_dir / "README.md", kReadme},
      {layout.reference_dir / "diffuse.vert", kReferenceVert},
      {layout.reference_dir / "diffuse.frag", kReferenceFrag},
      {layout.student_dir / "diffuse.vert", kTemplateVert},
      {layout.student_dir / "diffuse.frag", kTemplateFrag},
      {mistakes / "mistakes.toml", kMistakesToml},
      {mistakes / "mistakes.de.toml", kMistakesGermanToml},
      {mistakes / "diffuse/model-matrix-normals/diffuse.vert", model_matrix_normals},
      {mistakes / "diffuse/model-matrix-normals/diffuse.frag", kReferenceFrag},
      {mistakes / "diffuse/light-vector-reversed/diffuse.vert", kReferenceVert},
      {mistakes / "diffuse/light-vector-reversed/diffuse.frag", light_reversed},
      {layout.alternatives_dir / "alternatives.toml", kAlternativesToml},
      {alternative / "diffuse.vert", kEyeSpaceVert},
      {alternative / "diffuse.frag", kEyeSpaceFrag},
      {layout.grading_file, kGradingToml},
      {layout.grading_file.parent_path() / (layout.grading_file.stem().string() + ".de.toml"),
       kGradingGermanToml},
  };
  // All or nothing: a sheet half written over a tutor's own files helps no one.
  Diagnostics diagnostics;
  std::error_code ec;
  for (const auto& [path, text] : files) {
    if (fs::exists(path, ec)) {
      diagnostics.error(path.string(), 0, "exists already; new-sheet writes over nothing");
    }
  }
  if (diagnostics.has_errors()) return diagnostics;
  std::vector<fs::path> written;
  for (const auto& [path, text] : files) {
    fs::create_directories(path.parent_path(), ec);
    const bool toml = path.extension() == ".toml";
    const std::string text_of = filled(text, layout.id, toml ? toml_escaped(title) : title);
    Diagnostics wrote = write_file_atomically(path, {text_of});
    if (wrote.has_errors()) return wrote;
    written.push_back(path);
  }
  return written;
}

}  // namespace sg
