// The Grader's diagnosis: which known mistake, or pair of them, a failing
// render resembles. The mistakes' images are drawn (or baked) like the
// reference; a cheap distance ranks them and FLIP confirms the nearest.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "edit_merge.hpp"
#include "image_cache.hpp"
#include "shadergrade/contract.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/glsl.hpp"
#include "shadergrade/lang.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/text.hpp"
#include "stopwatch.hpp"

namespace sg {

namespace fs = std::filesystem;

namespace {

// Mean absolute difference of two same-sized images over all channels: a
// cheap distance that ranks the known mistakes before FLIP confirms one.
// It runs for every known mistake of every failing scene: eight partial sums
// let the compiler use vector lanes, which one running sum forbids (float
// addition is not associative); the ranking cannot tell the difference.
// Over n values of a and b(i), summed in the same order whatever b is, so
// that an image and its cached levels are the same distance away.
template <class ValueOf>
double mean_absolute_difference_of(const float* pa, std::size_t n, const ValueOf& b) {
  constexpr std::size_t kLanes = 8;
  const std::size_t whole = n - n % kLanes;
  double lanes[kLanes] = {};
  for (std::size_t i = 0; i < whole; i += kLanes) {
    for (std::size_t k = 0; k < kLanes; ++k) lanes[k] += std::fabs(pa[i + k] - b(i + k));
  }
  double sum = 0;
  for (double lane : lanes) sum += lane;
  for (std::size_t i = whole; i < n; ++i) sum += std::fabs(pa[i] - b(i));
  return sum / static_cast<double>(n);
}

double mean_absolute_difference(const Image& a, const Image& b) {
  if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1e30;
  const float* pb = b.pixels.data();
  return mean_absolute_difference_of(a.pixels.data(), a.pixels.size(),
                                     [pb](std::size_t i) { return pb[i]; });
}

double mean_absolute_difference(const Image& a, const cache::CachedLevels& b) {
  if (a.pixels.size() != b.bytes.size() || a.pixels.empty()) return 1e30;
  const auto* bytes = reinterpret_cast<const unsigned char*>(b.bytes.data());
  const std::array<float, 256>& value = cache::level_values();
  return mean_absolute_difference_of(a.pixels.data(), a.pixels.size(),
                                     [bytes, &value](std::size_t i) { return value[bytes[i]]; });
}

}  // namespace

const std::vector<MistakeSpec>& Grader::mistakes() {
  if (!mistakes_) {
    mistakes_.emplace();
    if (!sheet_.mistakes_file.empty()) {
      auto loaded = load_mistakes(sheet_.mistakes_file, sheet_.textures);
      mistakes_diagnostics_ = loaded.diagnostics();  // the errors, or a translation's warnings
      if (loaded) *mistakes_ = std::move(loaded.value());
    }
  }
  return *mistakes_;
}

const Diagnostics& Grader::mistakes_diagnostics() {
  mistakes();
  return mistakes_diagnostics_;
}

Grader::Solution Grader::mistake_solution(const TaskSpec& task, const MistakeSpec& mistake,
                                          const SceneSpec& scene) const {
  const std::string entry = "mistakes/" + task.id + "/" + mistake.id + "/" + scene.id;
  return {entry,
          "known mistake '" + mistake.id + "'",
          mistake.dir,
          baked_mistake_path(sheet_, task.id, mistake.id, scene.id),
          entry,
          /*memoize=*/false,
          mistake.textures.value_or(sheet_.textures)};
}

Result<ReferenceImage> Grader::mistake_image(const TaskSpec& task, const MistakeSpec& mistake,
                                             const SceneSpec& scene) {
  return solution_image(task, scene, mistake_solution(task, mistake, scene));
}

fs::path pair_shader_dir(const fs::path& cache_dir, const std::string& task_id,
                         const std::string& first, const std::string& second) {
  return cache_dir / "mistake-pairs" / task_id / (first + "+" + second);
}

// The text without its line comments (GLSL has no strings to hide a "//")
// and without the blanks that ended its lines.
std::string without_line_comments(const std::string& text) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    if (const std::size_t comment = line.find("//"); comment != std::string::npos)
      line.resize(comment);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
      line.pop_back();
    out += line;
    if (end < text.size()) out += '\n';
    at = end + 1;
  }
  return out;
}

// The shader of a pair: the reference's file with both mistakes' edits.
// Comments do not draw; without them, two mistakes' notes on one line (or
// their headers) cannot conflict.
std::optional<std::string> merged_shader(const fs::path& reference, const fs::path& first,
                                         const fs::path& second) {
  auto base = read_file(reference), a = read_file(first), b = read_file(second);
  if (!base || !a || !b) return std::nullopt;
  return merge_edits(without_line_comments(*base), without_line_comments(*a),
                     without_line_comments(*b));
}

Result<ReferenceImage> Grader::mistake_pair_image(const TaskSpec& task, const MistakeSpec& first,
                                                  const MistakeSpec& second,
                                                  const SceneSpec& scene) {
  const std::string id = first.id + "+" + second.id;
  const std::string entry = "mistakes/" + task.id + "/" + id + "/" + scene.id;
  fs::path dir;
  // A mistake in the textures draws the reference's shaders; pairs are of
  // mistakes in the shaders, whose edits can be merged.
  if (!options_.cache_dir.empty() && !first.textures && !second.textures) {
    dir = pair_shader_dir(options_.cache_dir, task.id, first.id, second.id);
    std::error_code ec;
    if (!fs::is_regular_file(dir / task.fragment_file, ec)) {
      auto vertex = merged_shader(sheet_.reference_dir / task.vertex_file,
                                  first.dir / task.vertex_file, second.dir / task.vertex_file);
      auto fragment = merged_shader(sheet_.reference_dir / task.fragment_file,
                                    first.dir / task.fragment_file,
                                    second.dir / task.fragment_file);
      // The fragment shader last: its presence says the pair is complete,
      // also to another process grading beside this one.
      if (vertex && fragment) {
        if (write_file_atomically(dir / task.vertex_file, {*vertex}).has_errors() ||
            write_file_atomically(dir / task.fragment_file, {*fragment}).has_errors()) {
          dir.clear();
        }
      } else {
        dir.clear();  // the edits conflict, or a file is missing
      }
    }
  }
  return solution_image(task, scene,
                        {entry, "known mistakes '" + first.id + "' and '" + second.id + "'", dir,
                         baked_mistake_path(sheet_, task.id, id, scene.id), entry,
                         /*memoize=*/false, sheet_.textures});
}

namespace {

// The probes: the distance to the light, over 64 so that it stays within
// the [0, 1] a render keeps; blue marks the pixels the mesh covers. One
// measures it at each pixel, the other at the vertices and interpolates it,
// as lighting per vertex does. They are written in the sheet's own names,
// so they pass its validation; a contract without a position stream, the
// model, view and projection matrices or the light's position has none.
constexpr float kProbeDistanceScale = 64.0f;

struct ProbeSources {
  std::string vertex, fragment;
};

std::optional<ProbeSources> light_distance_probe(const SheetSpec& sheet, bool per_vertex) {
  const Contract& contract = sheet.contract;
  const ContractAttribute* position = nullptr;
  for (const auto& a : contract.attributes)
    if (a.semantic == "position" && a.type == "vec3") position = &a;
  const ContractUniform* model = contract.uniform_from("model");
  const ContractUniform* view = contract.uniform_from("view");
  const ContractUniform* projection = contract.uniform_from("projection");
  const ContractUniform* light = contract.uniform_from("light.position");
  if (!position || !model || !view || !projection || !light || light->type != "vec3" ||
      sheet.interface.outputs.size() != 1 || sheet.interface.outputs[0].type != "vec4") {
    return std::nullopt;
  }
  const std::string output = sheet.interface.outputs[0].name;
  ProbeSources probe;
  probe.vertex = "#version 330 core\n"
                 "layout(location = " + std::to_string(position->location) + ") in vec3 " +
                 position->name + ";\n"
                 "uniform mat4 " + model->name + ";\n"
                 "uniform mat4 " + view->name + ";\n"
                 "uniform mat4 " + projection->name + ";\n"
                 "uniform vec3 " + light->name + ";\n"
                 "out vec3 vWorld;\n"
                 "out float vDistance;\n"
                 "void main() {\n"
                 "    vec4 world = " + model->name + " * vec4(" + position->name + ", 1.0);\n"
                 "    vWorld = world.xyz;\n"
                 "    vDistance = length(" + light->name + " - world.xyz);\n"
                 "    gl_Position = " + projection->name + " * " + view->name + " * world;\n"
                 "}\n";
  const std::string distance =
      per_vertex ? std::string("vDistance") : "length(" + light->name + " - vWorld)";
  probe.fragment = "#version 330 core\n"
                   "in vec3 vWorld;\n"
                   "in float vDistance;\n" +
                   (per_vertex ? std::string() : "uniform vec3 " + light->name + ";\n") +
                   "layout(location = 0) out vec4 " + output + ";\n"
                   "void main() {\n"
                   "    " + output + " = vec4(" + distance + " / 64.0, 0.0, 1.0, 1.0);\n"
                   "}\n";
  return probe;
}

}  // namespace

Result<std::vector<float>> Grader::light_distance(const TaskSpec& task, const SceneSpec& scene,
                                                  bool per_vertex) {
  if (options_.cache_dir.empty()) {
    return single_error("", 0, "the light-distance probe needs a cache folder");
  }
  const auto sources = light_distance_probe(sheet_, per_vertex);
  if (!sources) return single_error("", 0, "the contract has no light position to probe");
  const std::string name = per_vertex ? "light-distance-per-vertex" : "light-distance";
  // Named by content: a sheet whose names change gets probes of its own.
  const fs::path dir = options_.cache_dir / "probes" / task.id /
                       (name + "-" + hex64(content_hash(sources->vertex + sources->fragment)));
  std::error_code ec;
  if (!fs::is_regular_file(dir / task.fragment_file, ec)) {
    Diagnostics written = write_file_atomically(dir / task.vertex_file, {sources->vertex});
    written.append(write_file_atomically(dir / task.fragment_file, {sources->fragment}));
    if (written.has_errors()) return written;
  }
  const std::string entry = "probes/" + task.id + "/" + name + "/" + scene.id;
  auto image = solution_image(task, scene,
                              {entry, "the light-distance probe", dir, fs::path(), entry,
                               /*memoize=*/true, sheet_.textures});
  if (!image) return image.diagnostics();
  const Image& probe = *image->image;
  std::vector<float> distance(static_cast<std::size_t>(probe.width) * probe.height, -1.0f);
  for (std::size_t i = 0; i < distance.size(); ++i) {
    const float* p = &probe.pixels[3 * i];
    if (p[2] > 0.99f && p[1] < 0.01f) distance[i] = p[0] * kProbeDistanceScale;
  }
  return distance;
}

namespace {

// A count in words where the catalogue has them ("two", "zwei"), else in digits.
std::string count_in(const lang::Catalogue& words, std::size_t n) {
  const std::string key = "diagnose.count_" + std::to_string(n);
  return words.has(key) ? words(key) : std::to_string(n);
}

// Each language the report may be written in, English first; `each` gets
// its code and its catalogue.
template <class F>
void for_each_language(F&& each) {
  for (const std::string& code : lang::codes()) each(code, lang::catalogue(code));
}

// Whether every text of `parts` is translated into `code`: a combination's
// wording is given in a language only then, so that no report mixes two.
bool all_translated(const std::vector<const MistakeSpec*>& parts, const std::string& code) {
  return std::all_of(parts.begin(), parts.end(), [&](const MistakeSpec* part) {
    return part->title_translations.count(code) && part->hint_translations.count(code);
  });
}

// The match of one catalogued mistake, or of several at once (their ids
// joined by '+'), by the comparison of the student's render with theirs.
MistakeMatch combined_match(const std::vector<const MistakeSpec*>& parts, const Comparison& c) {
  MistakeMatch m;
  m.mean_error = c.stats.mean;
  m.differing_share = c.differing_share;
  for (const MistakeSpec* part : parts) {
    m.id.append(m.id.empty() ? "" : "+").append(part->id);
    m.parts.push_back(part->id);
  }
  if (parts.size() == 1) {
    m.title = parts[0]->title;
    m.title_translations = parts[0]->title_translations;
    m.hint = parts[0]->hint;
    m.hint_translations = parts[0]->hint_translations;
    return m;
  }
  for_each_language([&](const std::string& code, const lang::Catalogue& words) {
    if (code != "en" && !all_translated(parts, code)) return;
    std::string titles, hints;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const MistakeSpec& part = *parts[i];
      if (i > 0) titles += words("diagnose.and_separator");
      titles += in_language(part.title, part.title_translations, code);
      hints.append(" (").append(std::to_string(i + 1)).append(") ");
      hints += in_language(part.hint, part.hint_translations, code);
    }
    const std::string count = count_in(words, parts.size());
    text_to_write(m.title, m.title_translations, code) =
        words("diagnose.combined_title", {{"count", count}, {"titles", titles}});
    text_to_write(m.hint, m.hint_translations, code) =
        words("diagnose.combined_hint", {{"count", count}, {"titles", titles}}) + hints;
  });
  return m;
}

// Two matches whose renders the student's is equally near: on this scene
// their mistakes draw the same, and only the other scenes can tell them
// apart (settle_equal_matches).
bool equally_near(const MistakeMatch& a, const MistakeMatch& b) {
  return std::abs(a.mean_error - b.mean_error) <= 1e-4 + 0.05 * std::max(a.mean_error, b.mean_error);
}

}  // namespace

std::optional<MistakeMatch> Grader::diagnose(const TaskSpec& task, const SceneSpec& scene,
                                             const Image& student,
                                             const Comparison& against_reference) {
  Stopwatch watch(times_.diagnose);
  set_activity("matching scene '" + scene.id + "' of task '" + task.id +
               "' against the known mistakes");
  auto reference_image = reference(task, scene);
  if (!reference_image) return std::nullopt;
  const double to_reference = mean_absolute_difference(student, *reference_image->image);

  // Rank by the cheap distance; only the nearest few are worth a FLIP.
  struct Candidate {
    std::vector<const MistakeSpec*> parts;
    // Null for a single mistake ranked from its cached levels: read when
    // it is looked at (image_of).
    std::shared_ptr<const Image> image;
    double distance;
  };
  auto image_of = [&](Candidate& c) -> const Image* {
    if (!c.image) {
      auto read = mistake_image(task, *c.parts.front(), scene);
      if (!read) return nullptr;
      c.image = read->image;
    }
    return c.image.get();
  };
  auto nearest_first = [](std::vector<Candidate>& candidates) {
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  };
  FlipOptions flip;
  flip.pixels_per_degree = sheet_.pixels_per_degree;
  flip.threads = options_.flip_threads;
  // The nearest two get a FLIP, and any about as near as the nearest (two
  // mistakes that draw the same here), so that a tie is seen as one.
  auto confirm = [&](std::vector<Candidate> candidates) -> std::optional<MistakeMatch> {
    nearest_first(candidates);
    constexpr std::size_t kConfirmed = 2, kMostConfirmed = 6;
    std::vector<MistakeMatch> matches;
    for (std::size_t i = 0; i < candidates.size() && i < kMostConfirmed; ++i) {
      Candidate& c = candidates[i];
      if (i >= kConfirmed && c.distance > 1.02 * candidates[0].distance + 1e-6) break;
      const Image* image = image_of(c);
      if (image == nullptr) continue;
      const Comparison to_mistake = compare_images(*image, student, task.tolerance, flip);
      if (!to_mistake.passed() || to_mistake.stats.mean >= against_reference.stats.mean) continue;
      matches.push_back(combined_match(c.parts, to_mistake));
    }
    if (matches.empty()) return std::nullopt;
    std::stable_sort(matches.begin(), matches.end(), [](const MistakeMatch& a, const MistakeMatch& b) {
      return a.mean_error < b.mean_error;
    });
    MistakeMatch best = matches.front();
    for (std::size_t i = 1; i < matches.size(); ++i)
      if (equally_near(best, matches[i])) best.drawn_the_same.push_back(matches[i]);
    return best;
  };
  // A render that matches a mistake is much nearer to it than to the
  // reference; one about as far from both (a flat-colour template) is not
  // worth a FLIP.
  auto near_enough = [&](double distance) { return distance < 0.5 * to_reference; };
  auto near_ones = [&](const std::vector<Candidate>& all) {
    std::vector<Candidate> out;
    for (const Candidate& c : all)
      if (near_enough(c.distance)) out.push_back(c);
    return out;
  };

  std::vector<const MistakeSpec*> of_task, signed_mistakes;
  std::vector<Candidate> singles;
  // Ranked from the cached 8-bit levels where the cache holds a mistake's
  // render: a task's catalogue is some twenty renders of a failing scene,
  // and only the nearest few are looked at as images.
  cache::CachedLevels levels;
  for (const MistakeSpec& mistake : mistakes()) {
    if (mistake.task != task.id) continue;
    of_task.push_back(&mistake);
    if (!mistake.signature.empty()) signed_mistakes.push_back(&mistake);
    if (auto file = cache_file_read_first(task, scene, mistake_solution(task, mistake, scene));
        file && cache::read_cached_levels(*file, levels)) {
      singles.push_back({{&mistake}, nullptr, mean_absolute_difference(student, levels)});
      continue;
    }
    // A mistake without an image here (no shaders, not baked) cannot be
    // matched; that is the sheet's gap, not the student's problem.
    auto image = mistake_image(task, mistake, scene);
    if (!image) continue;
    singles.push_back({{&mistake}, image->image, mean_absolute_difference(student, *image->image)});
  }
  std::stable_partition(signed_mistakes.begin(), signed_mistakes.end(),
                        [](const MistakeSpec* m) { return m->signature == kLightDistanceFalloff; });
  nearest_first(singles);
  if (auto single = confirm(near_ones(singles))) return single;
  // A combination is named in the catalogue's order, whichever way it was
  // found, so that one set of mistakes has one id.
  auto in_catalogue_order = [&](std::vector<const MistakeSpec*> parts) {
    auto position = [&](const MistakeSpec* m) {
      for (std::size_t i = 0; i < of_task.size(); ++i)
        if (of_task[i]->id == m->id) return i;
      return of_task.size();
    };
    std::stable_sort(parts.begin(), parts.end(), [&](const MistakeSpec* a, const MistakeSpec* b) {
      return position(a) < position(b);
    });
    return parts;
  };

  // Mistakes whose constants vary from one shader to the next are
  // recognised by their effect: the student's render is the reference, or
  // a known mistake's render, darkened by some falloff 1 / (a + b d + c d^2)
  // with the distance to the light (attenuation), or with the light's part
  // scaled by one factor (a light power). A falloff is tried first: over a
  // scene's distances a falloff can look like a gain, not the reverse; a
  // gain only after the pairs, whose renders match more closely than a fit.

  // The distance at the pixel, then the one interpolated from the vertices
  // (attenuation computed per vertex); empty where no probe could draw it
  // (no cache, or a contract without the light).
  std::optional<std::vector<float>> distance_maps[2];
  auto distance_map = [&](int per_vertex) -> const std::vector<float>& {
    if (!distance_maps[per_vertex]) {
      auto distance = light_distance(task, scene, per_vertex == 1);
      distance_maps[per_vertex] = distance ? std::move(distance.value()) : std::vector<float>();
    }
    return *distance_maps[per_vertex];
  };
  auto signature_over = [&](std::vector<Candidate>& bases,
                            const char* signature) -> std::optional<MistakeMatch> {
    for (const MistakeSpec* signed_mistake : signed_mistakes) {
      if (signature != nullptr && signed_mistake->signature != signature) continue;
      const bool falloff = signed_mistake->signature == kLightDistanceFalloff;
      if (falloff && distance_map(0).empty()) continue;
      const Candidate* best = nullptr;
      double best_rms = 0, gain = 1;
      for (Candidate& base : bases) {
        // Not on top of a render of a mistake known by a signature (its own
        // included): a gain on a falloff is just another falloff.
        if (std::any_of(base.parts.begin(), base.parts.end(),
                        [](const MistakeSpec* part) { return !part->signature.empty(); }))
          continue;
        const Image* image = image_of(base);
        if (image == nullptr) continue;
        double rms = 0, fitted_gain = 1;
        bool explains = false;
        if (falloff) {
          for (int per_vertex = 0; per_vertex < 2 && !explains; ++per_vertex) {
            if (distance_map(per_vertex).empty()) continue;
            const FalloffFit fit = fit_falloff(*image, student, distance_map(per_vertex));
            explains = fit.explains, rms = fit.relative_rms;
          }
        } else {
          const GainFit fit = fit_light_gain(*image, student);
          explains = fit.explains, rms = fit.rms, fitted_gain = fit.gain;
        }
        // The fewest other mistakes that let it explain the render, then the
        // closest fit: a gain on the reference is not a gain on "ambient
        // missing" that fits a little better.
        const bool better = !best || base.parts.size() < best->parts.size() ||
                            (base.parts.size() == best->parts.size() && rms < best_rms);
        if (explains && better) best = &base, best_rms = rms, gain = fitted_gain;
      }
      if (!best) continue;
      // Its title says what was seen, beside the other parts', in each
      // language its catalogue entry is translated into.
      MistakeSpec seen = *signed_mistake;
      seen.title_translations.clear(), seen.hint_translations.clear();
      for_each_language([&](const std::string& code, const lang::Catalogue& words) {
        if (code != "en" && !all_translated({signed_mistake}, code)) return;
        const std::string& title =
            in_language(signed_mistake->title, signed_mistake->title_translations, code);
        const std::string& hint =
            in_language(signed_mistake->hint, signed_mistake->hint_translations, code);
        std::string seen_title, seen_hint = hint;
        if (falloff) {
          seen_title = words("diagnose.title_with_falloff", {{"title", title}});
        } else {
          std::ostringstream factor;
          factor.precision(2);
          factor << gain;
          std::string number = factor.str();
          std::replace(number.begin(), number.end(), '.', words("diagnose.decimal_point").front());
          seen_title = words("diagnose.title_with_gain", {{"title", title}, {"gain", number}});
          seen_hint = words("diagnose.hint_with_gain", {{"hint", hint}, {"gain", number}});
        }
        text_to_write(seen.title, seen.title_translations, code) = std::move(seen_title);
        text_to_write(seen.hint, seen.hint_translations, code) = std::move(seen_hint);
      });
      std::vector<const MistakeSpec*> parts = best->parts;
      parts.push_back(&seen);
      return combined_match(in_catalogue_order(parts), against_reference);
    }
    return std::nullopt;
  };
  std::vector<Candidate> reference_and_singles{{{}, reference_image->image, to_reference}};
  reference_and_singles.insert(reference_and_singles.end(), singles.begin(), singles.end());
  if (auto attenuated = signature_over(reference_and_singles, kLightDistanceFalloff))
    return attenuated;

  // Pairs of the mistakes nearest to the student's render: a render with
  // two mistakes lies nearer to each of them than to the others, so the
  // nearest few hold both (and 15 renders of a pair per scene are cheap
  // beside all pairs of a catalogue).
  constexpr std::size_t kPairedSingles = 6;
  std::vector<Candidate> pairs;
  for (std::size_t i = 0; i < singles.size() && i < kPairedSingles; ++i) {
    for (std::size_t j = i + 1; j < singles.size() && j < kPairedSingles; ++j) {
      const MistakeSpec& a = *singles[i].parts[0];
      const MistakeSpec& b = *singles[j].parts[0];
      // Two mistakes known by a signature stand for any constants: their
      // renders together are one arbitrary choice of two.
      if (!a.signature.empty() && !b.signature.empty()) continue;
      // The catalogue's order names a pair, so that its render is cached once.
      const bool in_order = std::find(of_task.begin(), of_task.end(), &a) <
                            std::find(of_task.begin(), of_task.end(), &b);
      const MistakeSpec& first = in_order ? a : b;
      const MistakeSpec& second = in_order ? b : a;
      auto image = mistake_pair_image(task, first, second, scene);
      if (!image) continue;
      pairs.push_back({{&first, &second}, image->image,
                       mean_absolute_difference(student, *image->image)});
    }
  }
  if (auto pair = confirm(near_ones(pairs))) return pair;
  if (auto scaled = signature_over(reference_and_singles, kLightGain)) return scaled;
  nearest_first(pairs);
  if (pairs.size() > kPairedSingles) pairs.resize(kPairedSingles);
  return signature_over(pairs, nullptr);
}

// Where a scene's match has others that draw the same there, the one the
// task's other scenes also show is meant: a highlight that is missing
// because the specular term is and one missing because the view vector
// points away look alike on one scene, not on all.
void settle_equal_matches(std::vector<SceneResult>& scenes) {
  // How often the match's mistakes appear in the other scenes' matches (or
  // in what draws the same there): each part once per scene.
  auto shown_elsewhere = [&](const MistakeMatch& m, const SceneResult& here) {
    int count = 0;
    for (const SceneResult& other : scenes) {
      if (&other == &here || !other.mistake) continue;
      for (const std::string& id : m.parts) {
        auto holds = [&](const MistakeMatch& o) {
          return std::count(o.parts.begin(), o.parts.end(), id) > 0;
        };
        const MistakeMatch& o = *other.mistake;
        if (holds(o) || std::any_of(o.drawn_the_same.begin(), o.drawn_the_same.end(), holds))
          ++count;
      }
    }
    return count;
  };
  for (SceneResult& scene : scenes) {
    if (!scene.mistake || scene.mistake->drawn_the_same.empty()) continue;
    std::vector<MistakeMatch> all{*scene.mistake};
    all.front().drawn_the_same.clear();
    all.insert(all.end(), scene.mistake->drawn_the_same.begin(),
               scene.mistake->drawn_the_same.end());
    std::size_t best = 0;
    int best_count = shown_elsewhere(all[0], scene);
    for (std::size_t i = 1; i < all.size(); ++i) {
      const int count = shown_elsewhere(all[i], scene);
      if (count > best_count) best = i, best_count = count;
    }
    MistakeMatch chosen = all[best];
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (i != best) chosen.drawn_the_same.push_back(all[i]);
    }
    // The student is told that the image alone cannot decide here, in every
    // language the chosen match's hint is given in.
    for_each_language([&](const std::string& code, const lang::Catalogue& words) {
      if (code != "en" && !chosen.hint_translations.count(code)) return;
      std::string others;
      for (const MistakeMatch& other : chosen.drawn_the_same) {
        if (!others.empty()) others += words("diagnose.or_separator");
        others += in_language(other.title, other.title_translations, code);
      }
      text_to_write(chosen.hint, chosen.hint_translations, code) +=
          words("diagnose.drawn_the_same", {{"others", others}});
    });
    scene.mistake = std::move(chosen);
  }
}

}  // namespace sg
