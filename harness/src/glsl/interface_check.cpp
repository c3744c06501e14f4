#include "glsl/interface_check.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <vector>

#include "shadergrade/lang.hpp"
#include "shadergrade/text.hpp"

namespace sg::glsl {

namespace {

const std::vector<std::string_view> kUniformWords = {"uniform"};
const std::vector<std::string_view> kInputWords = {"in", "attribute", "varying"};
const std::vector<std::string_view> kOutputWords = {"out", "varying"};

const std::vector<std::string_view>& words_for(StorageKind kind) {
  switch (kind) {
    case StorageKind::uniform:
    case StorageKind::uniform_block:
      return kUniformWords;
    case StorageKind::input:
      return kInputWords;
    case StorageKind::output:
      return kOutputWords;
  }
  return kUniformWords;
}

SourceIndex::Place place_of(const StageView& stage, const DeclaredVariable& v) {
  // A block is addressed at its block name, the name that GLSL matches.
  const std::string_view name = v.block.empty() ? std::string_view(v.name) : v.block;
  return stage.index.find_declaration(name, words_for(v.kind));
}

// A message of the catalogues' [interface] section at the declaration of `v`.
void say_at(Diagnostics& d, Severity severity, const StageView& stage, const DeclaredVariable& v,
            const std::string& key, lang::Slots slots) {
  const SourceIndex::Place p = place_of(stage, v);
  d.add(lang::message(severity, stage.path, p.line, "interface." + key, std::move(slots), p.column));
}

void error_at(Diagnostics& d, const StageView& stage, const DeclaredVariable& v,
              const std::string& key, lang::Slots slots) {
  say_at(d, Severity::error, stage, v, key, std::move(slots));
}

const InterfaceVariable* find(const std::vector<InterfaceVariable>& list, std::string_view name) {
  for (const InterfaceVariable& v : list)
    if (v.name == name) return &v;
  return nullptr;
}

const DeclaredVariable* find(const std::vector<DeclaredVariable>& list, std::string_view name,
                             StorageKind kind) {
  for (const DeclaredVariable& v : list)
    if (v.kind == kind && !v.builtin && v.name == name) return &v;
  return nullptr;
}

std::vector<std::string> names_of(const std::vector<InterfaceVariable>& list) {
  std::vector<std::string> out;
  for (const InterfaceVariable& v : list) out.push_back(v.name);
  return out;
}

std::string list_names(const std::vector<InterfaceVariable>& list, bool with_type_and_location) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i > 0) out += ", ";
    out += list[i].name;
    if (with_type_and_location) {
      out += " (" + list[i].type;
      if (list[i].location >= 0) out += ", location " + std::to_string(list[i].location);
      out += ")";
    }
  }
  return out;
}

std::string declaration(const InterfaceVariable& v, std::string_view storage) {
  std::string s;
  if (v.location >= 0) s += "layout(location = " + std::to_string(v.location) + ") ";
  s += std::string(storage) + " " + v.type + " " + v.name + ";";
  return s;
}

std::string quoted_code(std::string_view code) {
  std::string s = "`";
  s += code;
  s += '`';
  return s;
}

// The slots of a "did you mean" clause, or of the fallback advice (a key of
// the [interface] section), as {advice}.
void add_suggestion(lang::Slots& slots, std::string_view name,
                    const std::vector<InterfaceVariable>& allowed, const std::string& otherwise) {
  const std::string near = closest_name(name, names_of(allowed));
  if (!near.empty()) {
    slots.emplace_back("@advice", "interface.did_you_mean");
    slots.emplace_back("guess", near);
  } else {
    slots.emplace_back("@advice", "interface." + otherwise);
  }
}

// A float vector wider than the attribute data: GL fills the missing
// components with (0, 0, 0, 1), so "in vec4 aPosition" works.
bool is_wider_float_vector(std::string_view declared, std::string_view contract) {
  auto size_of = [](std::string_view t) -> int {
    if (t == "float") return 1;
    if (t.size() == 4 && t.starts_with("vec") && t[3] >= '2' && t[3] <= '4') return t[3] - '0';
    return 0;
  };
  const int a = size_of(declared), b = size_of(contract);
  return a > 0 && b > 0 && a > b;
}

// "aTangent", "inBitangent", "vertexBinormal", "a_tangent", ...
bool names_a_tangent(std::string_view name) {
  std::string lower(name);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return lower.find("tangent") != std::string::npos || lower.find("binormal") != std::string::npos;
}

// The slots of what the contract offers of one kind, as {allowed}: the
// clause `only` listing them in {<list_slot>}, or `none` where there are none.
void add_offered(lang::Slots& slots, const std::vector<InterfaceVariable>& offered,
                 const std::string& none, const std::string& only, const std::string& list_slot,
                 bool with_type_and_location) {
  if (offered.empty()) {
    slots.emplace_back("@allowed", "interface." + none);
  } else {
    slots.emplace_back("@allowed", "interface." + only);
    slots.emplace_back(list_slot, list_names(offered, with_type_and_location));
  }
}

// The slots of `v`'s interpolation qualifier as {<name>}: "`flat`", or
// "declared without an interpolation qualifier".
void add_qualifier(lang::Slots& slots, const std::string& name, const DeclaredVariable& v) {
  if (v.interpolation.empty()) {
    slots.emplace_back("@" + name, "interface.no_qualifier");
  } else {
    slots.emplace_back("@" + name, "interface." + name);
    slots.emplace_back(name + "_word", v.interpolation);
  }
}

}  // namespace

Diagnostics check_uniforms(const StageView& stage, const ShaderInterface& contract) {
  Diagnostics d;
  auto with_allowed = [&](lang::Slots slots) {
    add_offered(slots, contract.uniforms, "sets_no_uniforms", "sets_only", "uniforms", false);
    return slots;
  };
  for (const DeclaredVariable& v : stage.facts.globals) {
    if (v.builtin) continue;
    if (v.kind == StorageKind::uniform_block) {
      lang::Slots slots = with_allowed({{"block", v.type}});
      if (contract.uniforms.empty()) {
        slots.emplace_back("@example", "interface.nothing");
      } else {
        slots.emplace_back("@example", "interface.for_example");
        slots.emplace_back("declaration", declaration(contract.uniforms.front(), "uniform"));
      }
      error_at(d, stage, v, "uniform_block_not_in_contract", std::move(slots));
      continue;
    }
    if (v.kind != StorageKind::uniform) continue;
    const InterfaceVariable* c = find(contract.uniforms, v.name);
    if (c == nullptr) {
      lang::Slots slots = with_allowed({{"name", v.name}});
      add_suggestion(slots, v.name, contract.uniforms, "remove_uniform");
      error_at(d, stage, v, "uniform_not_in_contract", std::move(slots));
    } else if (v.type != c->type) {
      error_at(d, stage, v, "uniform_type",
               {{"name", v.name},
                {"type", v.type},
                {"contract_type", c->type},
                {"fix", declaration({c->name, c->type, -1}, "uniform")}});
    }
  }
  return d;
}

Diagnostics check_attributes(const StageView& vertex, const ShaderInterface& contract) {
  Diagnostics d;
  for (const DeclaredVariable& v : vertex.facts.globals) {
    if (v.builtin || v.kind != StorageKind::input) continue;
    const InterfaceVariable* c = find(contract.attributes, v.name);
    if (c == nullptr && v.location >= 0) {
      // GL feeds an attribute by its location, whatever the shader calls it.
      for (const InterfaceVariable& a : contract.attributes)
        if (a.location == v.location && find(vertex.facts.globals, a.name, StorageKind::input) == nullptr)
          c = &a;
      if (c != nullptr && (v.type == c->type || is_wider_float_vector(v.type, c->type))) {
        say_at(d, Severity::warning, vertex, v, "attribute_fed_by_location",
               {{"name", v.name},
                {"location", std::to_string(v.location)},
                {"fed", c->name},
                {"fix", quoted_code(declaration(*c, "in"))}});
        continue;
      }
    }
    if (c == nullptr) {
      lang::Slots slots{{"name", v.name}};
      add_offered(slots, contract.attributes, "feeds_no_attributes", "feeds_only", "attributes",
                  true);
      // A vertex alone has no neighbours to take a tangent from.
      add_suggestion(slots, v.name, contract.attributes,
                     names_a_tangent(v.name) ? "no_tangent_per_vertex" : "remove_attribute");
      error_at(d, vertex, v, "attribute_not_in_contract", std::move(slots));
      continue;
    }
    const std::string fix = quoted_code(declaration(*c, "in"));
    if (v.type != c->type) {
      const bool wider = is_wider_float_vector(v.type, c->type);
      say_at(d, wider ? Severity::warning : Severity::error, vertex, v,
             wider ? "attribute_wider" : "attribute_type",
             {{"name", v.name}, {"type", v.type}, {"contract_type", c->type}, {"fix", fix}});
    }
    // Without an explicit location the renderer binds the attribute by name.
    if (v.location >= 0 && c->location >= 0 && v.location != c->location) {
      error_at(d, vertex, v, "attribute_location",
               {{"name", v.name},
                {"location", std::to_string(v.location)},
                {"contract_location", std::to_string(c->location)},
                {"fix", fix}});
    }
  }
  return d;
}

Diagnostics check_outputs(const StageView& fragment, const ShaderInterface& contract) {
  Diagnostics d;
  std::vector<const DeclaredVariable*> declared;
  for (const DeclaredVariable& v : fragment.facts.globals)
    if (!v.builtin && v.kind == StorageKind::output) declared.push_back(&v);

  // Which declaration feeds each of the contract's outputs, as GL binds
  // them: the one of that name (the harness binds it to the location), else
  // the one at the output's explicit location, else a sole output without a
  // location, which GL places at location 0.
  std::vector<const DeclaredVariable*> feeds(contract.outputs.size(), nullptr);
  std::vector<bool> taken(declared.size(), false);
  for (std::size_t i = 0; i < contract.outputs.size(); ++i) {
    for (std::size_t k = 0; k < declared.size() && feeds[i] == nullptr; ++k)
      if (!taken[k] && declared[k]->name == contract.outputs[i].name) feeds[i] = declared[k], taken[k] = true;
  }
  for (std::size_t i = 0; i < contract.outputs.size(); ++i) {
    const int location = contract.outputs[i].location;
    for (std::size_t k = 0; k < declared.size() && feeds[i] == nullptr && location >= 0; ++k)
      if (!taken[k] && declared[k]->location == location) feeds[i] = declared[k], taken[k] = true;
  }
  if (contract.outputs.size() == 1 && feeds[0] == nullptr && declared.size() == 1 &&
      declared[0]->location < 0 && contract.outputs[0].location <= 0) {
    feeds[0] = declared[0], taken[0] = true;
  }

  for (std::size_t i = 0; i < contract.outputs.size(); ++i) {
    const DeclaredVariable* v = feeds[i];
    if (v == nullptr) continue;
    const InterfaceVariable& c = contract.outputs[i];
    const std::string fix = quoted_code(declaration(c, "out"));
    if (v->type != c.type) {
      error_at(d, fragment, *v, "output_type",
               {{"name", v->name}, {"type", v->type}, {"contract_type", c.type}, {"fix", fix}});
    }
    if (v->name == c.name && v->location >= 0 && c.location >= 0 && v->location != c.location) {
      error_at(d, fragment, *v, "output_location",
               {{"name", v->name},
                {"location", std::to_string(v->location)},
                {"contract_location", std::to_string(c.location)},
                {"fix", fix}});
    }
    if (v->name != c.name) {
      lang::Slots slots{{"name", v->name}, {"contract_name", c.name}, {"fix", fix}};
      if (v->location >= 0) {
        slots.emplace_back("@how", "interface.output_at_location");
        slots.emplace_back("location", std::to_string(v->location));
      } else {
        slots.emplace_back("@how", "interface.output_only_one");
      }
      say_at(d, Severity::warning, fragment, *v, "output_read_as", std::move(slots));
    }
  }

  // gl_FragColor / gl_FragData instead of a declared output.
  bool legacy_output = false;
  for (const char* legacy : {"gl_FragColor", "gl_FragData"}) {
    const auto it = fragment.facts.used.find(legacy);
    if (it == fragment.facts.used.end()) continue;
    legacy_output = true;
    int line = it->second;
    int column = 0;
    if (line == 0 || line == fragment.index.find_identifier(legacy).line) {
      const SourceIndex::Place p = fragment.index.find_identifier(legacy);
      line = p.line, column = p.column;
    }
    lang::Slots slots{{"legacy", legacy}};
    if (contract.outputs.empty()) {
      slots.emplace_back("@fix", "interface.nothing");
    } else {
      slots.emplace_back("@fix", "interface.write_to_output_instead");
      slots.emplace_back("output", contract.outputs.front().name);
      slots.emplace_back("declaration", declaration(contract.outputs.front(), "out"));
    }
    d.add(lang::message(Severity::error, fragment.path, line, "interface.legacy_output",
                        std::move(slots), column));
  }

  std::vector<const DeclaredVariable*> extra;
  for (std::size_t k = 0; k < declared.size(); ++k)
    if (!taken[k]) extra.push_back(declared[k]);
  std::vector<const InterfaceVariable*> missing;
  for (std::size_t i = 0; i < contract.outputs.size(); ++i)
    if (feeds[i] == nullptr) missing.push_back(&contract.outputs[i]);

  auto with_allowed = [&](lang::Slots slots) {
    add_offered(slots, contract.outputs, "reads_no_outputs", "reads_only", "outputs", true);
    return slots;
  };
  auto no_output = [&](const InterfaceVariable& c) {
    d.add(lang::message(Severity::error, fragment.path, 0, "interface.no_output",
                        {{"name", c.name}, {"declaration", declaration(c, "out")}}));
  };
  if (!missing.empty() && !legacy_output) {
    const InterfaceVariable& c = *missing.front();
    if (extra.empty()) {
      no_output(c);
    } else {
      // Several outputs, none of them identifiable as the colour.
      std::string names;
      for (const DeclaredVariable* v : extra) names += (names.empty() ? "'" : ", '") + v->name + "'";
      error_at(d, fragment, *extra.front(), "no_output_is_the_colour",
               with_allowed(
                   {{"names", names}, {"name", c.name}, {"declaration", declaration(c, "out")}}));
    }
    for (std::size_t i = 1; i < missing.size(); ++i) no_output(*missing[i]);
    return d;
  }
  // An output the harness does not read is legal GLSL (a bloom pass's second
  // target, say); its value is simply discarded.
  for (const DeclaredVariable* v : extra) {
    say_at(d, Severity::warning, fragment, *v, "output_not_read", with_allowed({{"name", v->name}}));
  }
  return d;
}

namespace {

// The vertex output a fragment input reads, as GLSL matches them: a block
// by its block name (the instance names may differ), a variable with an
// explicit location by that location, any other variable by its name.
const DeclaredVariable* matching_output(const StageFacts& vertex, const DeclaredVariable& in) {
  for (const DeclaredVariable& out : vertex.globals) {
    if (out.builtin || out.kind != StorageKind::output) continue;
    if (!in.block.empty() || !out.block.empty()) {
      if (in.block == out.block) return &out;
    } else if (in.location >= 0 && out.location >= 0) {
      if (in.location == out.location) return &out;
    } else if (in.name == out.name) {
      return &out;
    }
  }
  return nullptr;
}

// Whether the fragment shader reads the input: an anonymous block's members
// are read by their own names.
bool is_read(const StageFacts& fragment, const DeclaredVariable& in) {
  if (fragment.used.count(in.name) > 0) return true;
  if (in.block.empty() || in.name != in.block) return false;
  return std::any_of(in.member_names.begin(), in.member_names.end(),
                     [&](const std::string& m) { return fragment.used.count(m) > 0; });
}

std::string array_part(const std::string& type) {
  const std::size_t bracket = type.find('[');
  return bracket == std::string::npos ? std::string() : type.substr(bracket);
}

// The vertex shader's declaration that feeds `in`, as valid GLSL.
std::string output_declaration(const DeclaredVariable& in) {
  std::string s;
  if (in.location >= 0) s += "layout(location = " + std::to_string(in.location) + ") ";
  if (!in.interpolation.empty()) s += in.interpolation + " ";
  if (!in.block.empty()) {
    const std::string instance = in.name == in.block ? "" : " " + in.name;
    return s + "out " + in.block + " { " + in.members + " }" + instance + array_part(in.type) +
           ";";
  }
  const std::string base = in.type.substr(0, in.type.find('['));
  return s + "out " + base + " " + in.name + array_part(in.type) + ";";
}

// Why nothing feeds the fragment input `in`, and what to write: the key of
// its message in the [interface] section and the slots.
std::pair<std::string, lang::Slots> missing_output_message(const StageView& vertex,
                                                           const DeclaredVariable& in) {
  std::vector<InterfaceVariable> vertex_outputs;
  std::vector<std::string> vertex_blocks;
  for (const DeclaredVariable& v : vertex.facts.globals) {
    if (v.builtin || v.kind != StorageKind::output) continue;
    if (v.block.empty()) {
      vertex_outputs.push_back({v.name, v.type, v.location});
    } else {
      vertex_blocks.push_back(v.block);
    }
  }
  const std::string fix = quoted_code(output_declaration(in));
  if (!in.block.empty()) {
    lang::Slots slots{{"block", in.block}, {"fix", fix}, {"vertex_file", vertex.path}};
    if (in.name != in.block) {
      slots.emplace_back("@instance", "interface.block_instance");
      slots.emplace_back("instance_name", in.name);
    } else {
      slots.emplace_back("@instance", "interface.nothing");
    }
    std::string near = closest_name(in.block, vertex_blocks);
    if (near.empty() && vertex_blocks.size() == 1) near = vertex_blocks.front();
    if (!near.empty()) {
      slots.emplace_back("near", near);
      return {"block_named_otherwise", std::move(slots)};
    }
    return {"block_not_written", std::move(slots)};
  }
  lang::Slots slots{{"name", in.name}, {"fix", fix}, {"vertex_file", vertex.path}};
  // {also}: another way out, where there is one.
  std::string also = "interface.nothing";
  if (in.location >= 0) {
    slots.emplace_back("location", std::to_string(in.location));
    for (const InterfaceVariable& o : vertex_outputs) {
      if (o.name == in.name && o.location >= 0) {
        also = "interface.or_same_location";
        slots.emplace_back("other_location", std::to_string(o.location));
        break;  // names are unique among a stage's outputs
      }
    }
    slots.emplace_back("@also", also);
    return {"input_location_not_written", std::move(slots)};
  }
  const std::string near = closest_name(in.name, names_of(vertex_outputs));
  if (!near.empty()) {
    also = "interface.or_read_output";
    slots.emplace_back("near", near);
  }
  slots.emplace_back("@also", also);
  return {"input_not_written", std::move(slots)};
}

}  // namespace

Diagnostics check_varyings(const StageView& vertex, const StageView& fragment) {
  Diagnostics d;
  for (const DeclaredVariable& in : fragment.facts.globals) {
    if (in.builtin || in.kind != StorageKind::input) continue;
    const DeclaredVariable* out = matching_output(vertex.facts, in);
    if (out == nullptr) {
      if (!is_read(fragment.facts, in)) continue;  // declared, never read: harmless
      auto [key, slots] = missing_output_message(vertex, in);
      error_at(d, fragment, in, key, std::move(slots));
      continue;
    }
    const SourceIndex::Place there = place_of(vertex, *out);
    const std::string where = vertex.path + ":" + std::to_string(there.line);
    // glslang's link compares the types of variables matched by name and the
    // members of blocks; one matched by location is compared here.
    if (in.block.empty() && in.name != out->name && in.type != out->type) {
      error_at(d, fragment, in, "input_type_at_location",
               {{"name", in.name},
                {"location", std::to_string(in.location)},
                {"type", in.type},
                {"output", out->name},
                {"where", where},
                {"output_type", out->type}});
    }
    if (out->interpolation != in.interpolation) {
      lang::Slots slots{{"name", in.name},
                        {"where", where},
                        {"fix", in.interpolation.empty() ? out->interpolation : in.interpolation}};
      add_qualifier(slots, "qualifier", in);
      add_qualifier(slots, "output_qualifier", *out);
      error_at(d, fragment, in, "interpolation_differs", std::move(slots));
    }
  }
  return d;
}

namespace {

// Identifiers inside '...' or "..." of a glslang message, in order.
std::vector<std::string> quoted_identifiers(std::string_view m) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i] != '\'' && m[i] != '"') continue;
    const std::size_t end = m.find(m[i], i + 1);
    if (end == std::string_view::npos) break;
    const std::string_view q = m.substr(i + 1, end - i - 1);
    for (std::size_t k = 0; k < q.size();) {
      if (std::isalpha(static_cast<unsigned char>(q[k])) != 0 || q[k] == '_') {
        std::size_t e = k;
        while (e < q.size() && (std::isalnum(static_cast<unsigned char>(q[e])) != 0 || q[e] == '_'))
          ++e;
        out.emplace_back(q.substr(k, e - k));
        k = e;
      } else {
        ++k;
      }
    }
    i = end;
  }
  return out;
}

// The catalogue key of a stage's name ("vertex shader").
std::string stage_key(const StageView& stage) {
  return stage.name.starts_with("vertex") ? "interface.vertex_shader" : "interface.fragment_shader";
}

const DeclaredVariable* find_any(const StageFacts& facts, std::string_view name) {
  const DeclaredVariable* found = nullptr;
  for (const DeclaredVariable& v : facts.globals) {
    if (v.builtin || v.name != name) continue;
    // A fragment input is what a cross-stage message is about; prefer it over
    // a uniform of the same name.
    if (found == nullptr || v.kind == StorageKind::input || v.kind == StorageKind::output)
      found = &v;
  }
  return found;
}

}  // namespace

Diagnostics address_link_log(const std::vector<LogEntry>& log, const StageView& vertex,
                             const StageView& fragment) {
  Diagnostics d;
  for (const LogEntry& e : log) {
    const std::string_view m = e.message;
    const bool about_vertex = m.starts_with("Linking vertex stage");
    const bool about_fragment = m.starts_with("Linking fragment stage");
    const StageView* home = about_vertex ? &vertex : &fragment;
    const StageView* other = about_vertex || about_fragment ? nullptr : &vertex;

    const DeclaredVariable* here = nullptr;
    const DeclaredVariable* there = nullptr;
    for (const std::string& name : quoted_identifiers(m)) {
      const DeclaredVariable* a = find_any(home->facts, name);
      const DeclaredVariable* b = other != nullptr ? find_any(other->facts, name) : nullptr;
      if (a == nullptr && b != nullptr) {
        std::swap(home, other);
        std::swap(a, b);
      }
      if (a != nullptr) {
        here = a, there = b;
        break;
      }
    }

    Diagnostic diag;
    diag.severity = e.severity;
    diag.file = home->path;
    diag.message = e.message;
    if (here != nullptr) {
      const SourceIndex::Place p = place_of(*home, *here);
      diag.line = p.line, diag.column = p.column;
    }
    d.add(diag);

    if (here != nullptr && there != nullptr && other != nullptr) {
      const SourceIndex::Place p = place_of(*other, *there);
      const bool same_type = there->type == here->type;
      lang::Slots slots{{"name", there->name},
                        {"@stage", stage_key(*other)},
                        {"type", there->type}};
      if (!same_type) {
        slots.emplace_back("@home_stage", stage_key(*home));
        slots.emplace_back("home_type", here->type);
      }
      d.add(lang::message(Severity::note, other->path, p.line,
                          same_type ? "interface.declared_there" : "interface.declared_there_as",
                          std::move(slots), p.column));
    }
    if (m.find("Missing entry point") != std::string_view::npos) {
      d.add(lang::message(Severity::note, home->path, 0, "interface.entry_point"));
    }
  }
  return d;
}

}  // namespace sg::glsl
