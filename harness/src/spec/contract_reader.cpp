// The contract of a sheet: the [image.<id>] tables and [interface]'s
// attributes, outputs and uniforms with their sources and texture recipes
// (see spec.hpp, Contract), and a known mistake's changes to the recipes.
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "shadergrade/spec.hpp"
#include "shadergrade/text.hpp"
#include "spec/spec_reader.hpp"

namespace sg {
namespace spec_detail {

std::size_t components_of(const std::string& type) {
  if (type == "float" || type == "int" || type == "bool") return 1;
  if (type == "vec2") return 2;
  if (type == "vec3") return 3;
  if (type == "vec4") return 4;
  if (type == "mat3") return 9;
  if (type == "mat4") return 16;
  return 0;
}

std::optional<std::vector<double>> numbers_of(const toml::node& node) {
  auto finite = [](double v) { return std::abs(v) <= std::numeric_limits<float>::max(); };
  if (auto b = node.value_exact<bool>()) return std::vector<double>{*b ? 1.0 : 0.0};
  if (auto v = node.value<double>()) {
    if (!finite(*v)) return std::nullopt;
    return std::vector<double>{*v};
  }
  const toml::array* a = node.as_array();
  if (!a || a->empty() || a->size() > 16) return std::nullopt;
  std::vector<double> out;
  for (const auto& e : *a) {
    auto v = e.value<double>();
    if (!v || !finite(*v)) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

namespace {

bool is_sampler(const std::string& type) { return type.starts_with("sampler"); }

bool check_type(const std::string& type, const std::vector<std::string>& allowed,
                const std::string& what, const std::string& file, int line,
                Diagnostics& diagnostics) {
  if (type.empty() || std::find(allowed.begin(), allowed.end(), type) != allowed.end()) return true;
  diagnostics.error(file, line,
                    "'" + type + "' is not a type the harness binds to " + what + " (" +
                        join_names(allowed, " or ") + ")");
  return false;
}

// The types a contract's variables may have: GLSL 3.30's that a sheet needs.
const std::vector<std::string> kUniformTypes = {
    "float", "int", "bool", "vec2", "vec3", "vec4", "mat3", "mat4",
    "sampler2D", "samplerCube", "sampler2DShadow"};
const std::vector<std::string> kAttributeTypes = {"float", "vec2", "vec3", "vec4"};
const std::vector<std::string> kOutputTypes = {"float", "vec2", "vec3", "vec4"};
const std::vector<std::string> kSemantics = {"position", "normal", "uv"};
const std::vector<std::string> kRecipes = {"image", "averaged-normals", "lean-first",
                                           "lean-second"};

TextureRecipe read_recipe_keys(TableReader& r, TextureRecipe recipe, const std::string& file,
                               Diagnostics& diagnostics) {
  if (const toml::node* n = r.node("image")) {
    if (auto v = n->value<std::string>()) recipe.image = *v;
    else diagnostics.error(file, line_of(*n), "'image' in " + r.context() + " must be a string");
  }
  std::string make = recipe.make;
  r.string("make", make);
  if (std::find(kRecipes.begin(), kRecipes.end(), make) == kRecipes.end()) {
    diagnostics.error(file, r.line(),
                      "'make' in " + r.context() + " is '" + make + "'; the harness makes " +
                          join_names(kRecipes, " or "));
  } else {
    recipe.make = make;
  }
  if (const toml::node* n = r.node("bits")) {
    auto v = n->value<double>();
    if (v && (*v == 8 || *v == 16)) {
      recipe.bits = static_cast<int>(*v);
    } else {
      diagnostics.error(file, line_of(*n), "'bits' in " + r.context() + " must be 8 or 16");
    }
  }
  // Each of these keys is one of two words, the default first; `flag` is
  // whether it is `flag_word`.
  auto either = [&](const char* key, const char* first, const char* second,
                    const char* flag_word, bool& flag) {
    const std::string other = flag_word == std::string(first) ? second : first;
    std::string word = flag ? flag_word : other;
    r.string(key, word);
    if (word != first && word != second) {
      diagnostics.error(file, r.line(),
                        "'" + std::string(key) + "' in " + r.context() + " must be \"" + first +
                            "\" or \"" + second + "\"");
    }
    flag = word == flag_word;
  };
  either("encoding", "linear", "srgb", "srgb", recipe.srgb);
  either("filter", "trilinear", "bilinear", "trilinear", recipe.mipmaps);
  either("wrap", "repeat", "clamp", "repeat", recipe.repeat);
  r.boolean("from_averaged_normals", recipe.from_averaged_normals);
  if (recipe.srgb && recipe.bits != 8) {
    diagnostics.error(file, r.line(),
                      r.context() + ": sRGB textures have 8 bits; set bits = 8 with encoding = "
                                    "\"srgb\"");
  }
  return recipe;
}

// The keys of a sampler that reads a render pass's target: which pass, and
// how it is filtered (bilinear by default: a target has no mip chain unless
// a sampler asks for trilinear) and wrapped (clamped by default).
TextureRecipe read_target_keys(TableReader& r, TextureRecipe recipe, const std::string& file,
                               Diagnostics& diagnostics) {
  r.string("pass", recipe.pass, recipe.pass.empty());
  std::string filter = recipe.nearest ? "nearest" : recipe.mipmaps ? "trilinear" : "bilinear";
  r.string("filter", filter);
  if (filter != "nearest" && filter != "bilinear" && filter != "trilinear") {
    diagnostics.error(file, r.line(),
                      "'filter' in " + r.context() +
                          " must be \"nearest\", \"bilinear\" or \"trilinear\"");
  } else {
    recipe.nearest = filter == "nearest";
    recipe.mipmaps = filter == "trilinear";
  }
  std::string wrap = recipe.repeat ? "repeat" : "clamp";
  r.string("wrap", wrap);
  if (wrap != "repeat" && wrap != "clamp") {
    diagnostics.error(file, r.line(),
                      "'wrap' in " + r.context() + " must be \"clamp\" or \"repeat\"");
  }
  recipe.repeat = wrap == "repeat";
  return recipe;
}

}  // namespace

// `uniforms` of [interface]: each with exactly one of source, value, texture.
void read_uniforms(const toml::array& list, Contract& contract, TextureSettings& textures,
                   const std::string& file, Diagnostics& diagnostics) {
  std::set<std::string> seen;
  for (const auto& entry : list) {
    const toml::table* t = entry.as_table();
    if (!t) {
      diagnostics.error(file, line_of(entry),
                        "each entry of interface.uniforms must be a table { name = ..., type = "
                        "..., source = ... }");
      continue;
    }
    ContractUniform u;
    u.line = line_of(*t);
    TableReader r(*t, "interface.uniforms", file, diagnostics);
    r.string("name", u.name, true);
    r.string("type", u.type, true);
    const std::string context = "uniform '" + u.name + "'";
    if (!u.name.empty() && !seen.insert(u.name).second) {
      diagnostics.error(file, u.line, context + " is declared twice");
    }
    const bool known_type = check_type(u.type, kUniformTypes, "a uniform", file, u.line,
                                       diagnostics);
    const toml::node* source = r.node("source");
    const toml::node* value = r.node("value");
    const toml::node* texture = r.node("texture");
    const toml::node* fallback = r.node("default");
    const int given = (source != nullptr) + (value != nullptr) + (texture != nullptr);
    if (given != 1) {
      diagnostics.error(file, u.line,
                        context + (given == 0 ? " has no source" : " has more than one source") +
                            ": give exactly one of 'source' (a scene value such as "
                            "\"light.position\", or a derived value such as \"normal_matrix\"), "
                            "'value' (a constant) or 'texture' (for a sampler)");
      continue;
    }
    const std::size_t components = components_of(u.type);
    auto numbers_for = [&](const toml::node& n, const std::string& key)
        -> std::optional<std::vector<double>> {
      auto numbers = numbers_of(n);
      if (!numbers || numbers->size() != components) {
        diagnostics.error(file, line_of(n),
                          "'" + key + "' of " + context + " must be " +
                              (components == 1 ? std::string("one finite number")
                                               : std::to_string(components) + " finite numbers") +
                              " for its type " + u.type);
        return std::nullopt;
      }
      return numbers;
    };
    if (texture) {
      u.source.kind = UniformSource::Kind::texture;
      const toml::table* tt = texture->as_table();
      if (!tt) {
        diagnostics.error(file, line_of(*texture),
                          "'texture' of " + context +
                              " must be a table { image = ... } or { pass = ... }");
        continue;
      }
      const bool of_pass = tt->contains("pass");
      if (known_type && !of_pass && u.type != "sampler2D") {
        diagnostics.error(file, u.line,
                          context + " is a " + u.type +
                              ": textures made from scene images are 2D; a " + u.type +
                              " reads a render pass's target: texture = { pass = \"<name>\" }");
        continue;
      }
      TableReader tr(*tt, "the texture of " + context, file, diagnostics);
      TextureRecipe recipe;
      recipe.sampler = u.name;
      recipe.line = line_of(*tt);
      recipe.unit = static_cast<int>(textures.recipes.size());
      if (of_pass) {
        recipe.compare = u.type == "sampler2DShadow";
        recipe.mipmaps = false;
        recipe.repeat = false;
        recipe = read_target_keys(tr, recipe, file, diagnostics);
      } else {
        recipe = read_recipe_keys(tr, recipe, file, diagnostics);
        if (recipe.image.empty()) {
          diagnostics.error(file, recipe.line, "the texture of " + context + " needs 'image'");
        }
      }
      textures.recipes.push_back(recipe);
      u.source.texture = u.name;
    } else if (is_sampler(u.type)) {
      diagnostics.error(file, u.line, context + " is a sampler: give it a 'texture'");
      continue;
    } else if (value) {
      u.source.kind = UniformSource::Kind::constant;
      if (auto numbers = numbers_for(*value, "value")) u.source.numbers = *numbers;
    } else if (auto path = source->value<std::string>()) {
      u.source.path = *path;
      const auto& derived = derived_sources();
      auto it = std::find_if(derived.begin(), derived.end(),
                             [&](const auto& d) { return d.first == *path; });
      if (path->starts_with("pass.")) {
        // "pass.<name>.<value>": of a render pass's camera.
        u.source.kind = UniformSource::Kind::pass_value;
        const std::size_t dot = path->rfind('.');
        u.source.texture = dot > 5 ? path->substr(5, dot - 5) : std::string();
        u.source.path = path->substr(dot + 1);
        const auto& values = pass_values();
        auto known = std::find_if(values.begin(), values.end(),
                                  [&](const auto& v) { return v.first == u.source.path; });
        if (u.source.texture.empty() || known == values.end()) {
          std::vector<std::string> names;
          for (const auto& v : values) names.push_back(v.first);
          diagnostics.error(file, line_of(*source),
                            "'source' of " + context + " is '" + *path +
                                "'; a pass gives pass.<name>.<value>, the value one of " +
                                join_names(names, " or "));
        } else if (known_type && known->second != u.type) {
          diagnostics.error(file, line_of(*source),
                            context + " is declared " + u.type + ", but '" + *path + "' is a " +
                                known->second);
        }
      } else if (it != derived.end()) {
        u.source.kind = UniformSource::Kind::derived;
        if (known_type && it->second != u.type) {
          diagnostics.error(file, line_of(*source),
                            context + " is declared " + u.type + ", but '" + *path + "' is a " +
                                it->second);
        }
      } else if (const std::size_t dot = path->find('.');
                 dot != std::string::npos && path->substr(dot + 1) == "scale") {
        // A value a texture's recipe gives: "<sampler>.scale".
        u.source.kind = UniformSource::Kind::texture_value;
        u.source.texture = path->substr(0, dot);
        u.source.path = "scale";
      } else {
        u.source.kind = UniformSource::Kind::scene;
        if (path->empty() || path->front() == '.' || path->back() == '.') {
          diagnostics.error(file, line_of(*source),
                            "'source' of " + context + " is not a scene value's path");
        }
        if (known_type && components == 0) {
          diagnostics.error(file, u.line, context + " of type " + u.type +
                                              " cannot take a scene value");
        } else if (known_type && components > 4) {
          diagnostics.error(file, line_of(*source),
                            context + " is a " + u.type + "; matrices come from derived sources (" +
                                "model, view, projection, normal_matrix ...), not from scenes");
        }
      }
    } else {
      diagnostics.error(file, line_of(*source),
                        "'source' of " + context + " must be a string such as \"light.position\"");
    }
    if (fallback) {
      if (u.source.kind != UniformSource::Kind::scene || !source) {
        diagnostics.error(file, line_of(*fallback),
                          "'default' of " + context + " is for scene values only");
      } else if (auto numbers = numbers_for(*fallback, "default")) {
        u.source.numbers = *numbers;
        u.source.has_default = true;
      }
    }
    contract.uniforms.push_back(std::move(u));
  }
  // A value of a texture must name a sampler whose recipe gives it.
  for (const auto& u : contract.uniforms) {
    if (u.source.kind != UniformSource::Kind::texture_value) continue;
    const TextureRecipe* recipe = textures.find(u.source.texture);
    if (!recipe) {
      diagnostics.error(file, u.line,
                        "uniform '" + u.name + "' takes '" + u.source.texture +
                            ".scale', but no sampler '" + u.source.texture + "' has a texture");
    } else if (!recipe->make.starts_with("lean-")) {
      diagnostics.error(file, u.line,
                        "uniform '" + u.name + "' takes the scale of '" + u.source.texture +
                            "', whose texture (make = \"" + recipe->make + "\") has none; only "
                            "the LEAN textures give a scale");
    } else if (u.type != "float") {
      diagnostics.error(file, u.line, "uniform '" + u.name + "' takes a scale: declare it float");
    }
  }
}

void read_attributes(const toml::array& list, Contract& contract, const std::string& file,
                     Diagnostics& diagnostics) {
  std::set<int> locations;
  for (const auto& entry : list) {
    const toml::table* t = entry.as_table();
    if (!t) {
      diagnostics.error(file, line_of(entry),
                        "each entry of interface.attributes must be a table { name = ..., type "
                        "= ..., location = ..., semantic = ... }");
      continue;
    }
    ContractAttribute a;
    a.line = line_of(*t);
    TableReader r(*t, "interface.attributes", file, diagnostics);
    r.string("name", a.name, true);
    r.string("type", a.type, true);
    r.number("location", a.location, 0, 15, true);
    r.string("semantic", a.semantic, true);
    check_type(a.type, kAttributeTypes, "a vertex attribute", file, a.line, diagnostics);
    if (!a.semantic.empty() &&
        std::find(kSemantics.begin(), kSemantics.end(), a.semantic) == kSemantics.end()) {
      diagnostics.error(file, a.line,
                        "attribute '" + a.name + "' reads '" + a.semantic +
                            "'; the meshes give " + join_names(kSemantics, " or "));
    }
    if (!locations.insert(a.location).second) {
      diagnostics.error(file, a.line,
                        "attribute '" + a.name + "' takes location " + std::to_string(a.location) +
                            ", which another attribute has");
    }
    contract.attributes.push_back(a);
  }
}

void read_outputs(const toml::array& list, std::vector<InterfaceVariable>& out,
                  const std::string& file, Diagnostics& diagnostics) {
  for (const auto& entry : list) {
    const toml::table* t = entry.as_table();
    if (!t) {
      diagnostics.error(file, line_of(entry),
                        "each entry of interface.outputs must be a table { name = ..., type = "
                        "..., location = ... }");
      continue;
    }
    InterfaceVariable v;
    TableReader r(*t, "interface.outputs", file, diagnostics);
    r.string("name", v.name, true);
    r.string("type", v.type, true);
    r.number("location", v.location, 0, 15);
    check_type(v.type, kOutputTypes, "a fragment output", file, line_of(*t), diagnostics);
    out.push_back(v);
  }
}

void read_image_slots(const toml::table& images, Contract& contract, const std::string& file,
                      Diagnostics& diagnostics) {
  for (const auto& [key, node] : images) {
    ImageSlot slot;
    slot.id = std::string(key.str());
    slot.line = line_of(node);
    const toml::table* t = node.as_table();
    if (!t) {
      diagnostics.error(file, slot.line, "image '" + slot.id + "' must be a table");
      continue;
    }
    TableReader r(*t, "image '" + slot.id + "'", file, diagnostics);
    r.boolean("height_maps", slot.height_maps);
    r.vec3("missing", slot.missing, true);
    contract.images.push_back(slot);
  }
}

void read_texture_settings(const toml::table& t, const std::string& context,
                           const std::string& file, Diagnostics& diagnostics,
                           TextureSettings& out) {
  std::vector<std::string> samplers;
  for (const auto& recipe : out.recipes) samplers.push_back(recipe.sampler);
  for (const auto& [key, node] : t) {
    const std::string sampler(key.str());
    TextureRecipe* recipe = nullptr;
    for (auto& r : out.recipes)
      if (r.sampler == sampler) recipe = &r;
    if (!recipe) {
      std::string message = context + " changes the texture of '" + sampler +
                            "', but the sheet binds no texture to such a sampler";
      if (std::string guess = closest_name(sampler, samplers); !guess.empty()) {
        message += "; did you mean '" + guess + "'?";
      } else if (!samplers.empty()) {
        message += " (its samplers are " + join_names(samplers) + ")";
      }
      diagnostics.error(file, line_of(node), message);
      continue;
    }
    const toml::table* changes = node.as_table();
    if (!changes) {
      diagnostics.error(file, line_of(node),
                        "'" + sampler + "' in " + context + " must be a table such as { bits = 8 }");
      continue;
    }
    TableReader r(*changes, "the texture of '" + sampler + "' in " + context, file, diagnostics);
    *recipe = recipe->pass.empty() ? read_recipe_keys(r, *recipe, file, diagnostics)
                                   : read_target_keys(r, *recipe, file, diagnostics);
  }
}

}  // namespace spec_detail

std::string TextureRecipe::canonical() const {
  std::ostringstream s;
  s << "texture " << sampler << " unit=" << unit << " image=" << image << " make=" << make
    << " bits=" << bits << " srgb=" << srgb << " mipmaps=" << mipmaps << " repeat=" << repeat
    << " averaged=" << from_averaged_normals;
  // Only where set, so that the sheets without passes keep their hashes.
  if (!pass.empty()) s << " pass=" << pass << " compare=" << compare << " nearest=" << nearest;
  return s.str();
}

const TextureRecipe* TextureSettings::find(const std::string& sampler) const {
  for (const auto& r : recipes)
    if (r.sampler == sampler) return &r;
  return nullptr;
}

std::string TextureSettings::canonical() const {
  std::string out;
  for (const auto& r : recipes) out += r.canonical() + '\n';
  return out;
}

const ContractUniform* Contract::find_uniform(const std::string& name) const {
  for (const auto& u : uniforms)
    if (u.name == name) return &u;
  return nullptr;
}

const ImageSlot* Contract::find_image(const std::string& id) const {
  for (const auto& i : images)
    if (i.id == id) return &i;
  return nullptr;
}

const ContractUniform* Contract::uniform_from(const std::string& path) const {
  for (const auto& u : uniforms) {
    if ((u.source.kind == UniformSource::Kind::scene ||
         u.source.kind == UniformSource::Kind::derived) &&
        u.source.path == path) {
      return &u;
    }
  }
  return nullptr;
}

namespace spec_detail {
std::ostream& write_numbers(std::ostream& s, const std::vector<double>& numbers) {
  s << '[';
  for (std::size_t i = 0; i < numbers.size(); ++i)
    s << (i ? "," : "") << static_cast<float>(numbers[i]);
  return s << ']';
}
}  // namespace spec_detail

std::string Contract::canonical() const {
  std::ostringstream s;
  s.precision(9);
  for (const auto& a : attributes)
    s << "attribute " << a.name << ' ' << a.type << " @" << a.location << ' ' << a.semantic
      << '\n';
  for (const auto& u : uniforms) {
    s << "uniform " << u.name << ' ' << u.type << " kind=" << static_cast<int>(u.source.kind)
      << " path=" << u.source.path << " texture=" << u.source.texture
      << " default=" << u.source.has_default << ' ';
    spec_detail::write_numbers(s, u.source.numbers) << '\n';
  }
  for (const auto& i : images) {
    s << "image " << i.id << " height=" << i.height_maps << " missing=";
    spec_detail::write_numbers(s, {i.missing.r, i.missing.g, i.missing.b}) << '\n';
  }
  for (const auto& p : passes) s << p.canonical() << '\n';
  return s.str();
}

const PassSpec* Contract::find_pass(const std::string& name) const {
  for (const auto& p : passes)
    if (p.name == name) return &p;
  return nullptr;
}

const std::vector<std::pair<std::string, std::string>>& pass_values() {
  static const std::vector<std::pair<std::string, std::string>> values = {
      {"view", "mat4"},
      {"projection", "mat4"},
      {"view_projection", "mat4"},  // world space to the pass's clip space
      {"eye", "vec3"},
  };
  return values;
}

const std::vector<std::pair<std::string, std::string>>& derived_sources() {
  static const std::vector<std::pair<std::string, std::string>> sources = {
      {"model", "mat4"},
      {"view", "mat4"},
      {"projection", "mat4"},
      {"model_view", "mat4"},
      {"view_projection", "mat4"},
      {"model_view_projection", "mat4"},
      {"inverse_view", "mat4"},
      {"normal_matrix", "mat3"},       // transpose(inverse(mat3(model))): world space
      {"view_normal_matrix", "mat3"},  // transpose(inverse(mat3(view * model))): eye space
      {"camera.position", "vec3"},
      {"camera.target", "vec3"},
      {"camera.direction", "vec3"},    // unit vector from the eye to the target
      {"viewport", "vec2"},            // width and height in pixels
  };
  return sources;
}

}  // namespace sg
