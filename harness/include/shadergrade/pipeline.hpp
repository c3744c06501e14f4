// The one path every driver (check, grade, bake, view) takes: load the
// student's sources, validate them with glslang, render each scene with the
// backend, compare with the reference render, and grade.
#pragma once

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "shadergrade/compare.hpp"
#include "shadergrade/diagnostics.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/protocol.hpp"
#include "shadergrade/render.hpp"
#include "shadergrade/spec.hpp"

namespace sg {

// How a task ended (Verdict, protocol.hpp): each has a documented exit code
// in the README.

// The known mistake (see MistakeSpec) whose render a failing scene resembles:
// within the task's tolerance of it, and closer to it than to the reference;
// or one recognised by its signature (then the errors are the reference's).
struct MistakeMatch {
  std::string id;  // a catalogue id, or several joined by '+' ("blinn+specular-not-gated")
  std::string title;
  std::string hint;
  Translations title_translations;  // by language code, as MistakeSpec's
  Translations hint_translations;
  double mean_error = 0;  // mean FLIP of the student's render against the mistake's
  double differing_share = 0;
  std::vector<std::string> parts;  // the catalogue ids: one, or those of a combination
  // Other matches whose renders the student's is as near on this scene:
  // there, their mistakes draw the same.
  std::vector<MistakeMatch> drawn_the_same;
};

struct SceneResult {
  std::string scene_id;
  std::string description;
  Translations description_translations;
  bool hidden = false;
  bool rendered = false;  // false when rendering failed (see the task's diagnostics)
  // For a scene that was tried and not rendered, the messages that say why
  // (they are among the task's too): the reports name them with the scene.
  // Empty when the task did not build, so no scene was tried.
  Diagnostics diagnostics;
  bool passed = false;
  Comparison comparison;
  Image student;  // what the student's shaders drew
  // What the reference draws; shared with the grader's memo, so a batch
  // holds each reference image once.
  std::shared_ptr<const Image> reference;
  std::string reference_origin;         // "rendered", "cached" or "baked"
  std::optional<MistakeMatch> mistake;  // for a failing scene, when one matches
  // For a failing scene with its reference, once measure_differences has run;
  // describe_difference measures for itself without it.
  std::optional<DifferenceMeasures> measures;
};

// For each scene whose match has others that draw the same there, chooses
// the one the task's other scenes' matches also hold (the first on a tie),
// and keeps the rest in its `drawn_the_same`.
void settle_equal_matches(std::vector<SceneResult>& scenes);

struct TaskResult {
  std::string task_id;
  std::string title;
  Verdict verdict = Verdict::skipped;
  double points = 0;
  double max_points = 0;
  Diagnostics diagnostics;  // compile, link, interface and render messages
  std::vector<SceneResult> scenes;
  // The reference image of some scene could not be had (the solution does
  // not build, a baked image is missing): the sheet's fault, not the student's.
  bool reference_missing = false;
  // How the task's files were found and what the student's editor left in
  // them, one short line each ("Phong.frag for phong.frag", "BOM in
  // phong.vert"), for the tutor's tasks.csv; the diagnostics say the same
  // to the student, with the file.
  std::vector<std::string> submission_notes;
  double deducted = 0;  // points the sheet's [submission] rules took off
  int scenes_passed() const;
};

struct CheckResult {
  std::string sheet_id;
  std::string sheet_version;
  std::string student_dir;
  std::string renderer;  // backend.description()
  BackendInfo backend;   // what rendered: API, renderer, driver version
  std::vector<TaskResult> tasks;
  Diagnostics diagnostics;  // problems outside any one task
  // True when a task could not be graded for a reason that is not the
  // student's (see TaskResult::reference_missing): a setup error.
  bool setup_failed() const;
  double score() const;
  double max_score() const;
  bool all_passed() const;
};

// Seconds spent in each phase, summed over a run; a benchmark reads these.
struct PhaseTimes {
  double backend_setup = 0;
  double validate = 0;
  double compile = 0;
  double render = 0;
  double reference = 0;  // rendering or loading reference images
  double compare = 0;
  double diagnose = 0;  // matching failing renders against the known mistakes
};

struct GraderOptions {
  BackendOptions backend;
  // Reference renders are cached here, keyed by the content of everything
  // that shapes them; empty disables the cache.
  std::filesystem::path cache_dir;
  bool include_hidden = false;
  int flip_threads = 1;
  // Prefer baked images even where the reference shaders are present (for
  // the references and the known mistakes alike).
  bool prefer_baked = false;
  // Match failing renders against the sheet's known mistakes.
  bool diagnose = true;
  // Keep the images and FLIP maps of passing scenes in the result. Without
  // them (when no images of passing scenes are written) a check of many
  // scenes holds and touches far less memory.
  bool keep_passing_images = true;
  // Keep the references' images in memory once read, for a process that
  // checks again (a watch, a viewer, a server whose checks are forked from
  // it). A check that runs once reads each just once: kept, every one would
  // take fresh memory, whose first touch costs more than reading the image
  // again from the cache. (Without a cache folder they are always kept.)
  bool remember_references = true;
};

// Where a task's reference image comes from: the solution shaders (rendered
// with the same backend as the student's) or a baked image.
struct ReferenceImage {
  std::shared_ptr<const Image> image;
  std::string origin;
  Diagnostics warnings;  // e.g. a baked image older than its scene
};

// Owns the backend (created on first use, once per process) and the loaded
// meshes, textures and reference images, so that a batch reuses them.
class Grader {
 public:
  Grader(SheetSpec sheet, GraderOptions options);
  ~Grader();
  Grader(const Grader&) = delete;
  Grader& operator=(const Grader&) = delete;

  const SheetSpec& sheet() const { return sheet_; }
  const PhaseTimes& times() const { return times_; }

  // Renders with `backend` instead of creating one from the options (a fake
  // one in tests). Call before the first render.
  void use_backend(std::unique_ptr<Backend> backend);

  // A task whose verdict is already known: a hang or a crash of an earlier
  // process on it (see supervise.hpp), so it is not run again.
  struct Settled {
    Verdict verdict = Verdict::timeout;
    std::string message;
  };

  // Makes glslang's built-in declarations for the GLSL versions that the
  // vertex and fragment shaders of the tasks (all, or those in `task_ids`)
  // in `dir` ask for (glsl.hpp). check() runs it beside the GL context's
  // creation; a server runs it before it forks. Reads only the sheet and
  // the files, so another thread may run it beside the grader's own.
  void warm_up_validation(const std::filesystem::path& dir,
                          const std::vector<std::string>& task_ids = {}) const;

  // Grades every task (or those in `task_ids`) of the student's folder; a
  // task in `settled` gets its verdict and message without being run.
  CheckResult check(const std::filesystem::path& student_dir,
                    const std::vector<std::string>& task_ids = {},
                    const std::map<std::string, Settled>& settled = {});

  // Grades one task.
  TaskResult run_task(const TaskSpec& task, const std::filesystem::path& student_dir);

  // Renders a task's shaders on one scene, with the sheet's textures or, for
  // a known mistake in the making of the textures, with `textures`.
  Result<Image> render(const TaskSpec& task, const SceneSpec& scene,
                       const std::filesystem::path& shader_dir,
                       const std::optional<TextureSettings>& textures = std::nullopt);

  // The reference image for a task and scene.
  Result<ReferenceImage> reference(const TaskSpec& task, const SceneSpec& scene);

  // The sheet's known mistakes (loaded on first use). A catalogue that does
  // not load leaves this empty and its errors in mistakes_diagnostics().
  const std::vector<MistakeSpec>& mistakes();
  const Diagnostics& mistakes_diagnostics();

  // Matches each failing, rendered scene of `result` that has no match yet
  // against the known mistakes, then settles the matches that draw the
  // same (settle_equal_matches). run_task does it unless the options turn
  // the diagnosis off; `check --watch` does it after showing the verdicts.
  void diagnose_failing_scenes(const TaskSpec& task, TaskResult& result);
  // A broken catalogue costs the diagnosis, not the grade: its errors as
  // warnings of a result in which a task fails.
  void warn_of_broken_catalogue(CheckResult& result);

  // What a known mistake draws on a scene: rendered from its shaders where
  // they are present (and cached like a reference), else its baked image.
  Result<ReferenceImage> mistake_image(const TaskSpec& task, const MistakeSpec& mistake,
                                       const SceneSpec& scene);
  // The distance from each pixel's surface point to the light, -1 where the
  // mesh does not cover the pixel: rendered by the harness's own probe
  // shaders (written under the cache folder) on the contract's uniforms.
  // `per_vertex`: the distance at the vertices, interpolated across each
  // triangle, as lighting per vertex sees it.
  Result<std::vector<float>> light_distance(const TaskSpec& task, const SceneSpec& scene,
                                            bool per_vertex = false);
  // What two known mistakes of a task draw together; an error when their
  // edits conflict or nothing can draw them.
  Result<ReferenceImage> mistake_pair_image(const TaskSpec& task, const MistakeSpec& first,
                                            const MistakeSpec& second, const SceneSpec& scene);

  // The known mistake a student's failing render resembles, if any: the
  // render must be within the task's tolerance of the mistake's render and
  // closer to it (by mean FLIP) than to the reference. When no single
  // mistake matches, pairs of the six mistakes nearest to the student's
  // render are tried: their shaders merged (each mistake's edit of the
  // reference applied together), written under the cache folder and
  // rendered once (so only with a cache folder, and only where the
  // mistakes' shaders are present), or their baked images. A mistake with a
  // signature is also recognised by it, alone or on top of a single mistake
  // or a pair: the reference's render, or the mistakes', darkened by a
  // falloff with the distance to the light (fit_falloff) or with the light's
  // part scaled by one factor (fit_light_gain). Matches that draw the same
  // here are kept in `drawn_the_same`.
  std::optional<MistakeMatch> diagnose(const TaskSpec& task, const SceneSpec& scene,
                                       const Image& student, const Comparison& against_reference);

  // A hash of everything a scene's look depends on besides the shaders: its
  // definition and the bytes of its mesh and texture files. Baked images
  // record it so that a stale one is noticed.
  Result<std::string> scene_hash(const SceneSpec& scene);

  // The renderer's description (creates the backend if needed):
  // backend_info().description(), which keys the cached references.
  Result<std::string> renderer();
  Result<BackendInfo> backend_info();

  // Takes the renderer's description as given (learnt by a probe in another
  // process), so that cache keys are had without making a GL context here.
  void assume_backend(BackendInfo info);

  // Prepares every graded scene (its mesh and the textures the sheet makes
  // of its images) and reads every reference image that the
  // cache or the baked images hold, without rendering anything and without
  // a GL context: a process that forks a child per submission does this
  // once, and the children share the images. What is missing is left for
  // the children to render.
  void preload_references();

  // The scenes of a task that this grader grades (public, plus hidden ones when asked).
  std::vector<const SceneSpec*> scenes_of(const TaskSpec& task) const;

  // What the grader is doing now and since when, for a watchdog on another
  // thread: a shader with an endless loop never returns from the driver.
  struct Activity {
    std::string what;  // e.g. "rendering scene 'knot' of task 'phong'"
    std::chrono::steady_clock::time_point since;
    std::string task;  // the task being graded, empty between tasks
    std::chrono::steady_clock::time_point task_since;
    // A draw of the student's own shaders (not a compile, a reference or a
    // known mistake): what the render bound (Watchdog) applies to.
    bool student_render = false;
    // Where the validation of the student's shaders found a loop that does
    // not end ("phong.frag:12"), empty if it found none.
    std::string endless_loop;
  };
  Activity activity() const;

  // The index in sheet().tasks of the task being graded, or -1: lock-free,
  // for a signal handler that must know which task crashed the process.
  int task_index() const noexcept { return task_index_.load(std::memory_order_relaxed); }

 private:
  struct PreparedScene;
  struct DerivedTextures;
  struct Program;
  Result<Backend*> backend();
  // Keyed by what the mesh and images are made from, not by scene id.
  Result<const PreparedScene*> prepare(const SceneSpec& scene);
  std::string content_hash_of(const SceneSpec& scene, const PreparedScene& prepared) const;
  // Whether `scene` is one of the sheet's own (same id and content): only
  // those are memoised, cached on disk and answered by baked images.
  bool of_the_sheet(const SceneSpec& scene) const;
  // The textures made from a prepared scene's normal map with `settings`,
  // made once per scene and settings.
  const DerivedTextures& derived(const PreparedScene& scene, const TextureSettings& settings);
  Result<ProgramId> build(const TaskSpec& task, const std::filesystem::path& dir,
                          Diagnostics& diagnostics);
  Result<ProgramId> build_sources(const TaskSpec& task, const ShaderSource& vertex,
                                  const ShaderSource& fragment, const std::filesystem::path& dir,
                                  Diagnostics& diagnostics);
  // A student's shaders of a task: found where the student put them
  // (find_task_files; of several complete sets, the one that passes
  // validation), read, and freed of the editor's habits under the sheet's
  // [submission] rules, each said in `result`. Nothing when the task cannot
  // be graded, with the errors in `result`.
  struct StudentSources {
    ShaderSource vertex;
    ShaderSource fragment;
    std::filesystem::path folder;
  };
  std::optional<StudentSources> student_sources(const TaskSpec& task,
                                                const std::filesystem::path& dir,
                                                TaskResult& result) const;
  // Warnings in `result` for the archive entries that unpacking left out of
  // `dir` (read_skipped_entries) and that are no task's file.
  void tell_skipped_entries(const std::filesystem::path& dir, CheckResult& result) const;
  // Draws the task's passes, then `program` over them: the one path every
  // render of a task takes.
  Result<Image> draw(const TaskSpec& task, ProgramId program, const SceneSpec& scene,
                     const TextureSettings& textures);
  // The program of a sheet's render pass, built once (a failure, too, is
  // kept); build_passes builds those of a task.
  Result<ProgramId> pass_program(const PassSpec& pass);
  Diagnostics build_passes(const TaskSpec& task);
  // Where an image of a task's solution (the reference, or a known mistake)
  // comes from, and how messages name it.
  struct Solution {
    std::string memo;                  // key in images_
    std::string name;                  // "the reference solution", "known mistake 'x'"
    std::filesystem::path shader_dir;  // may lack the shaders
    std::filesystem::path baked_path;  // the baked image of this scene
    std::string manifest_entry;        // its entry in the baked manifest
    // Keep the image for the grader's lifetime: references, which every
    // submission of a batch needs, but not the many mistakes' images, which
    // only failing scenes need and the cache returns quickly.
    bool memoize = true;
    TextureSettings textures;  // the sheet's, or a known mistake's
  };
  Result<ReferenceImage> solution_image(const TaskSpec& task, const SceneSpec& scene,
                                        const Solution& solution);
  // Whether both of the task's shaders are in the solution's folder.
  bool has_shaders(const TaskSpec& task, const Solution& solution) const;
  // The render cache's file for the solution's render of the scene; nothing
  // without a cache folder, or for a scene the sheet does not hold.
  std::optional<std::filesystem::path> render_cache_file(const TaskSpec& task,
                                                         const SceneSpec& scene,
                                                         const Solution& solution);
  // That file, where solution_image would look there before anywhere else
  // (nothing remembered, no baked image preferred or needed); nothing
  // otherwise. Whatever the file holds is then what solution_image returns.
  std::optional<std::filesystem::path> cache_file_read_first(const TaskSpec& task,
                                                             const SceneSpec& scene,
                                                             const Solution& solution);
  Solution mistake_solution(const TaskSpec& task, const MistakeSpec& mistake,
                            const SceneSpec& scene) const;
  Result<ReferenceImage> baked_image(const TaskSpec& task, const SceneSpec& scene,
                                     const Solution& solution);
  void set_activity(std::string what, bool student_render = false);
  void set_task(const std::string& task_id);
  std::string render_key(const TaskSpec& task, const SceneSpec& scene,
                         const std::filesystem::path& shader_dir, const TextureSettings& textures);

  SheetSpec sheet_;
  GraderOptions options_;
  PhaseTimes times_;
  std::unique_ptr<Backend> backend_;
  Diagnostics backend_error_;
  bool backend_tried_ = false;
  std::map<std::string, std::unique_ptr<PreparedScene>> scenes_;
  // By the texture settings and the images they are made of; made on first use.
  std::map<std::string, std::unique_ptr<DerivedTextures>> derived_;
  std::map<std::string, ReferenceImage> images_;  // references and mistakes, by Solution::memo
  std::map<std::string, ProgramId> solution_programs_;  // by task and shader folder
  std::map<std::string, ProgramId> pass_programs_;      // by pass name
  std::map<std::string, Diagnostics> pass_failures_;    // passes that did not build
  std::optional<nlohmann::json> baked_manifest_;
  std::optional<BackendInfo> assumed_backend_;
  bool offline_ = false;  // while preloading: nothing may be rendered
  std::optional<std::vector<MistakeSpec>> mistakes_;
  Diagnostics mistakes_diagnostics_;
  mutable std::mutex activity_mutex_;
  Activity activity_;
  std::atomic<int> task_index_{-1};
};

// The grading rule: a task's points are its points times the share of its
// scenes that pass; a task that does not build scores 0.
double task_points(double max_points, int scenes_passed, int scenes_total);

// pass when every scene passes, fail when some does not, error when no scene
// could be compared because rendering or the reference failed.
Verdict task_verdict(int scenes_passed, int scenes_total, bool any_scene_error);

// Reads a shader file; a missing or unreadable file is an error naming it,
// as is a file that is not a regular one (a FIFO would block the read), one
// over kMaxShaderSourceBytes (not read at all), and, when `root` is given, a
// symbolic link that leads outside `root`.
Result<ShaderSource> read_shader(const std::filesystem::path& path, ShaderStage stage,
                                 const std::filesystem::path& root = {});

// How a path is shown to the user: relative to the working directory (or to
// $SHADERGRADE_DISPLAY_BASE, which a batch sets for its children) when it
// lies below it, else as given.
std::string display_path(const std::filesystem::path& path);

// Name of a baked reference image: <dir>/<task>/<scene>.png
std::filesystem::path baked_image_path(const SheetSpec& sheet, const std::string& task_id,
                                       const std::string& scene_id);

// Name of a baked image of a known mistake: <dir>/mistakes/<task>/<id>/<scene>.png
std::filesystem::path baked_mistake_path(const SheetSpec& sheet, const std::string& task_id,
                                         const std::string& mistake_id,
                                         const std::string& scene_id);

}  // namespace sg
