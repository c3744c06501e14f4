// report.html: one self-contained page a student opens in a browser. The
// images are embedded as data: URLs (read back from the PNG files that
// write_scene_images made), the style and the few lines of script are
// inline, so the page can be mailed, uploaded as a CI artifact or opened
// from a zip without its folder.
#include <algorithm>
#include <map>
#include <sstream>

#include "report_text.hpp"
#include "shadergrade/files.hpp"
#include "shadergrade/flip.hpp"
#include "shadergrade/report.hpp"
#include "shadergrade/text.hpp"

namespace sg {

using namespace report_text;

namespace {

std::string esc(std::string_view text) { return markup_escape(text); }

std::string severity_label(Severity severity, const lang::Catalogue& w) {
  switch (severity) {
    case Severity::note:
      return w("html.note");
    case Severity::warning:
      return w("html.warning");
    case Severity::error:
      return w("html.error");
  }
  return w("html.error");
}

const char* verdict_class(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    case Verdict::skipped:
      return "skipped";
    default:
      return "error";
  }
}

// The magma colours as a CSS gradient: the legend is the map itself.
std::string legend_gradient() {
  const auto& map = magma_colormap();
  std::string css = "linear-gradient(to right";
  for (int i = 0; i <= 16; ++i) {
    const auto& c = map[static_cast<std::size_t>(std::min(255, i * 16))];
    char stop[64];
    std::snprintf(stop, sizeof stop, ", rgb(%d,%d,%d) %.2f%%", static_cast<int>(c[0] * 255 + 0.5f),
                  static_cast<int>(c[1] * 255 + 0.5f), static_cast<int>(c[2] * 255 + 0.5f),
                  std::min(100.0, i * 16 / 2.55));
    css += stop;
  }
  return css + ")";
}

// The lines of the source files that diagnostics point at, read once each.
class SourceLines {
 public:
  // Lines [line - 2, line + 2] of the file, the pointed-at one marked; ""
  // when the file or line is not there.
  std::string excerpt(const std::string& file, int line) {
    if (file.empty() || line <= 0) return "";
    auto [it, inserted] = files_.try_emplace(file);
    if (inserted) {
      if (auto text = read_file(file)) {
        std::istringstream in(*text);
        std::string l;
        while (std::getline(in, l)) {
          if (!l.empty() && l.back() == '\r') l.pop_back();
          it->second.push_back(std::move(l));
        }
      }
    }
    const auto& lines = it->second;
    if (line > static_cast<int>(lines.size())) return "";
    std::string out = "<pre class=source>";
    for (int n = std::max(1, line - 2); n <= std::min(static_cast<int>(lines.size()), line + 2);
         ++n) {
      std::string text = lines[static_cast<std::size_t>(n - 1)];
      if (text.size() > 300) text = text.substr(0, 300) + " ...";  // a generated monster line
      out += std::string(n == line ? "<mark>" : "<span>") + "<b>" + std::to_string(n) + "</b>" +
             esc(text) + (n == line ? "</mark>" : "</span>");  // block elements: no newline
    }
    return out + "</pre>";
  }

 private:
  std::map<std::string, std::vector<std::string>> files_;
};

// `with_source`: show the lines it points at (once for several messages
// about the same line).
std::string diagnostic_html(const Diagnostic& d, SourceLines& sources, bool with_source,
                            const lang::Catalogue& w) {
  // file:line:column as the terminal writes it.
  const std::string where = d.location();
  std::string out = std::string("<div class=\"diagnostic ") + severity_name(d.severity) + "\">";
  if (!where.empty()) out += "<code class=where>" + esc(where) + "</code> ";
  out += "<span class=severity>" + severity_label(d.severity, w) + "</span> ";
  out += "<span class=message>" + esc(lang::in_language(d, w.code()).message) + "</span>";
  if (with_source) out += sources.excerpt(d.file, d.line);
  return out + "</div>\n";
}

std::string diagnostics_html(const Diagnostics& diagnostics, SourceLines& sources,
                             const lang::Catalogue& w) {
  std::string out;
  const std::vector<Diagnostic> all(diagnostics.begin(), diagnostics.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool last_about_line =
        i + 1 == all.size() || all[i + 1].file != all[i].file || all[i + 1].line != all[i].line;
    out += diagnostic_html(all[i], sources, last_about_line, w);
  }
  return out;
}

std::string figure(const std::string& url, const std::string& caption, const std::string& alt) {
  if (url.empty()) return "";
  return "<figure><img src=\"" + url + "\" alt=\"" + esc(alt) + "\"><figcaption>" + esc(caption) +
         "</figcaption></figure>";
}

std::string scene_card(const TaskResult& task, const SceneResult& scene, const Tolerance& tolerance,
                       const SceneImages* images, const lang::Catalogue& w, std::string_view language,
                       std::vector<std::pair<std::string, std::string>>& hinted) {
  std::string out = std::string("<article class=\"scene ") + (scene.passed ? "pass" : "fail") +
                    "\" id=\"" + esc(task.task_id + "-" + scene.scene_id) + "\">";
  out += std::string("<h3><span class=mark>") + (scene.passed ? w("html.pass_mark") : w("html.fail_mark")) +
         "</span> " + esc(scene.scene_id);
  const std::string& description = scene_description(scene, language);
  if (!description.empty()) out += " <small>" + esc(description) + "</small>";
  out += "</h3>\n";
  if (!scene.rendered) {
    return out + "<p class=difference>" + esc(w("html.not_rendered")) + ": " +
           esc(not_rendered_reason(scene, language)) + "</p>\n</article>\n";
  }
  if (!scene.passed && scene.mistake) {
    // The hint in full once per task; later scenes name the scene that showed it.
    const auto shown = std::find_if(hinted.begin(), hinted.end(),
                                    [&](const auto& h) { return h.first == scene.mistake->id; });
    const std::string& hint = mistake_hint(*scene.mistake, language);
    if (shown == hinted.end()) {
      hinted.emplace_back(scene.mistake->id, scene.scene_id);
      out += "<p class=hint><b>" + esc(w("html.known_mistake")) + ":</b> " + esc(hint) + "</p>\n";
    } else {
      out += "<p class=hint><b>" + esc(w("report.same_mistake") + " ") + "<a href=\"#" +
             esc(task.task_id + "-" + shown->second) + "\">" + esc(shown->second) + "</a>:</b> " +
             esc(mistake_title(*scene.mistake, language)) + "</p>\n";
    }
  }
  if (!scene.passed)
    out += "<p class=difference>" + esc(describe_difference(scene, tolerance, language)) + "</p>\n";
  if (images) {
    const std::string student = png_data_url(images->student);
    const std::string reference = png_data_url(images->reference);
    const std::string heat = png_data_url(images->heatmap);
    out += "<div class=figures>" +
           figure(student, w("html.student"), w("html.alt_student") + " " + scene.scene_id) +
           figure(reference, w("html.reference"),
                  w("html.alt_reference") + " " + scene.scene_id) +
           figure(heat, w("html.heatmap"), w("html.alt_heatmap") + " " + scene.scene_id);
    if (!heat.empty()) {
      out += "<div class=legend><div class=bar></div><span>" + esc(w("html.legend_same")) +
             "</span><span>" + esc(w("html.legend_different")) + "</span></div>";
    }
    out += "</div>\n";
    if (!student.empty() && !reference.empty()) {
      out += "<div class=wipe><div class=stack><img class=under src=\"" + reference + "\" alt=\"" +
             esc(w("html.alt_wipe_reference")) + "\"><img class=over src=\"" + student + "\" alt=\"" +
             esc(w("html.alt_wipe_student")) + "\"></div><label>" + esc(w("html.wipe")) +
             " <input type=range min=0 max=100 value=50></label> <button type=button "
             "data-show=100>" +
             esc(w("html.show_student")) + "</button> <button type=button data-show=0>" +
             esc(w("html.show_reference")) + "</button></div>\n";
    }
  }
  out += "<p class=stats>" + esc(scene_statistics(scene, tolerance, language)) + "</p>\n";
  return out + "</article>\n";
}

const char* kStyle = R"css(
:root { --pass: #1a7f37; --fail: #cf222e; --error: #8250df; --muted: #57606a; }
body { font: 15px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1180px; padding: 1em 1.5em 3em; color: #1f2328; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
.meta { color: var(--muted); margin-top: 0; }
.total { font-size: 1.2em; font-weight: 600; }
nav ul { list-style: none; padding: 0; display: flex; flex-wrap: wrap; gap: 0.5em; }
nav a { text-decoration: none; color: inherit; border: 1px solid #d0d7de; border-radius: 6px; padding: 0.2em 0.6em; display: inline-block; }
.badge { font-weight: 700; font-size: 0.8em; border-radius: 4px; padding: 0.1em 0.45em; color: #fff; }
.badge.pass { background: var(--pass); } .badge.fail { background: var(--fail); }
.badge.error { background: var(--error); } .badge.skipped { background: var(--muted); }
section.task { border-top: 2px solid #d0d7de; margin-top: 1.5em; }
section.task h2 { display: flex; gap: 0.6em; align-items: baseline; flex-wrap: wrap; }
.task-title { color: var(--muted); font-weight: normal; }
h2 .task-title { font-size: 0.7em; }
.diagnostic { border-left: 4px solid var(--fail); background: #fff8f8; padding: 0.4em 0.8em; margin: 0.5em 0; }
.diagnostic.warning { border-color: #bf8700; background: #fffbea; }
.diagnostic.note { border-color: var(--muted); background: #f6f8fa; }
.severity { font-weight: 700; }
pre.source { background: #f6f8fa; padding: 0.4em 0; overflow-x: auto; margin: 0.4em 0 0; }
pre.source span, pre.source mark { display: block; padding: 0 0.8em; }
pre.source mark { background: #ffd8d3; }
pre.source b { display: inline-block; width: 3.5em; color: var(--muted); font-weight: normal; user-select: none; }
article.scene { border: 1px solid #d0d7de; border-radius: 8px; padding: 0.2em 1em 0.6em; margin: 1em 0; }
article.scene.fail { border-color: #ff8182; }
article.scene h3 .mark { font-size: 0.8em; color: #fff; background: var(--fail); border-radius: 4px; padding: 0.05em 0.4em; }
article.scene.pass h3 .mark { background: var(--pass); }
article.scene h3 small { color: var(--muted); font-weight: normal; }
.hint { background: #fff8c5; border-radius: 6px; padding: 0.5em 0.8em; }
.figures { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 0.8em; align-items: start; }
@media (max-width: 640px) { .figures { grid-template-columns: 1fr; } }
figure { margin: 0; } figure img, .stack img { width: 100%; height: auto; image-rendering: pixelated; display: block; background: #000; }
figcaption { color: var(--muted); font-size: 0.9em; text-align: center; }
.legend { grid-column: 1 / -1; display: grid; grid-template-columns: 1fr 1fr; font-size: 0.85em; color: var(--muted); }
.legend .bar { grid-column: 1 / -1; height: 12px; border-radius: 3px; background: LEGEND; }
.legend span:last-child { text-align: right; }
.wipe { margin-top: 0.8em; }
.stack { position: relative; max-width: 512px; margin-bottom: 0.3em; }
.stack img.over { position: absolute; left: 0; top: 0; }
.wipe input { vertical-align: middle; width: 12em; }
.stats { color: var(--muted); font-size: 0.85em; }
ul.passing { color: var(--muted); }
img.broken { outline: 3px dashed var(--fail); min-height: 3em; }
)css";

// Wipes between the student's render and the reference, and marks images
// that fail to load (so that a broken page is visible, and a test can see it).
const char* kScript = R"js(
for (const wipe of document.querySelectorAll('.wipe')) {
  const over = wipe.querySelector('img.over');
  const range = wipe.querySelector('input');
  const show = (v) => { range.value = v; over.style.clipPath = 'inset(0 ' + (100 - v) + '% 0 0)'; };
  range.addEventListener('input', () => show(range.value));
  for (const b of wipe.querySelectorAll('button')) b.addEventListener('click', () => show(b.dataset.show));
  show(range.value);
}
window.addEventListener('load', () => {
  let shown = 0, broken = 0;
  for (const img of document.images) {
    if (img.complete && img.naturalWidth > 0) { shown++; } else { broken++; img.classList.add('broken'); }
  }
  document.body.dataset.imagesShown = shown;
  document.body.dataset.imagesBroken = broken;
});
)js";

}  // namespace

std::string html_report(const CheckResult& result, const SheetSpec& sheet, const ImageIndex& images,
                        const HtmlOptions& options) {
  const std::string& language = options.language;
  const lang::Catalogue& w = report_words(language);
  SourceLines sources;
  std::ostringstream out;
  const std::string score = points(result.score()) + " / " + points(result.max_score());
  out << "<!doctype html>\n<html lang=" << w.code()
      << "><head><meta charset=utf-8><meta name=viewport content=\"width=device-width\">"
      << "<title>" << esc(in_language(sheet.title, sheet.title_translations, language)) << ": " << score << " " << w("report.points")
      << "</title>\n<style>";
  std::string style = kStyle;
  style.replace(style.find("LEGEND"), 6, legend_gradient());
  out << style << "</style></head>\n<body>\n";
  out << "<h1>" << esc(in_language(sheet.title, sheet.title_translations, language)) << "</h1>\n<p class=meta>" << esc(result.student_dir);
  if (!result.renderer.empty()) {
    out << " &middot; <span class=renderer";
    if (!result.backend.name.empty()) {
      out << " data-backend=\"" << esc(result.backend.name) << "\" data-driver-version=\""
          << esc(result.backend.driver_version) << "\"";
    }
    out << ">" << esc(result.renderer);
    if (!result.backend.name.empty()) out << " (" << esc(backend_label(result.backend)) << ")";
    out << "</span>";
  }
  out << "</p>\n<p class=total>" << w("html.total") << ": " << score << " " << w("report.points");
  if (result.all_passed()) out << " &middot; " << w("html.every_task_passes");
  out << "</p>\n";
  out << diagnostics_html(result.diagnostics, sources, w);

  out << "<nav><ul>";
  for (const auto& task : result.tasks) {
    out << "<li><a href=\"#task-" << esc(task.task_id) << "\"><span class=\"badge "
        << verdict_class(task.verdict) << "\">" << esc(verdict_label(task.verdict, language))
        << "</span> " << esc(task.task_id) << " " << points(task.points) << "/"
        << points(task.max_points) << "</a></li>";
  }
  out << "</ul></nav>\n";

  bool any_hidden = false;
  for (const auto& task : result.tasks) {
    const TaskSpec* spec = sheet.find_task(task.task_id);
    const Tolerance tolerance = spec ? spec->tolerance : Tolerance{};
    const std::string& title = task_title(task, sheet, language);
    out << "<section class=task id=\"task-" << esc(task.task_id) << "\"><h2>" << esc(task.task_id)
        << " <span class=\"badge " << verdict_class(task.verdict) << "\">"
        << esc(verdict_label(task.verdict, language)) << "</span> <span>" << points(task.points)
        << " / " << points(task.max_points) << " " << w("report.points") << "</span>";
    if (!any_rendered(task)) {
      out << " <span class=task-title>" << w("report.no_scene_rendered") << "</span>";
    } else if (task.verdict == Verdict::pass || task.verdict == Verdict::fail) {
      out << " <span class=task-title>" << task.scenes_passed() << " / " << task.scenes.size()
          << " " << w("html.scenes_pass") << "</span>";
    }
    out << "</h2>\n<p class=task-title>" << esc(title) << "</p>\n";
    out << diagnostics_html(task.diagnostics, sources, w);

    std::vector<std::pair<std::string, std::string>> hinted;
    std::vector<const SceneResult*> passing_without_images;
    for (const auto& scene : task.scenes) {
      any_hidden = any_hidden || scene.hidden;
      if (!scene.rendered) {
        if (listed_as_not_rendered(task, scene)) {
          out << scene_card(task, scene, tolerance, nullptr, w, language, hinted);
        }
        continue;
      }
      // A hidden scene's images would show it to the student (check
      // --conceal-hidden writes none); its verdict and figures are shown.
      auto it = images.find(scene_key(task, scene));
      const SceneImages* scene_images = it == images.end() || scene.hidden ? nullptr : &it->second;
      if (scene.passed && !scene_images) {
        passing_without_images.push_back(&scene);
        continue;
      }
      out << scene_card(task, scene, tolerance, scene_images, w, language, hinted);
    }
    if (!passing_without_images.empty()) {
      out << "<p>" << w("html.passing_scenes") << ":</p><ul class=passing>";
      for (const SceneResult* scene : passing_without_images) {
        out << "<li>" << esc(scene->scene_id);
        const std::string& description = scene_description(*scene, language);
        if (!description.empty()) out << " (" << esc(description) << ")";
        out << " &middot; " << esc(scene_statistics(*scene, tolerance, language)) << "</li>";
      }
      out << "</ul>\n";
    }
    out << "</section>\n";
  }
  if (any_hidden) out << "<p class=meta>" << w("html.hidden_note") << "</p>\n";
  out << "<script>" << kScript << "</script>\n</body></html>\n";
  return out.str();
}

}  // namespace sg
