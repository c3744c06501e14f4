// `shadergrade view TASK`: a window that shows the student's shader on a
// scene while they work. Rendering takes the same path as a check (the
// grader, OSMesa or EGL); the window (GLFW, a GLX context) only shows the images.
// The two GL contexts live in one process and share Mesa's notion of "the
// current context", so each side makes its own current before every use:
// the grader's backend does so itself, and show() below releases and binds
// the window's context (binding it again while GLX believes it current
// would be skipped), and render() releases it for an EGL grader.
//
// Keys: 1 yours, 2 reference, 3 heat map, 4 split (yours | reference),
// Tab the next view, R reload, P save what the window shows, Esc or Q quit.
// Dragging orbits the camera; with Shift it moves the light; Home resets.
//
// A save of the student's shaders wakes the window at once (SaveWaker): the
// folder is watched with inotify, and the frame that follows redraws only
// what the save changed, the student's render and its comparison; the
// reference of the view on show is kept until the camera or the light moves.
#include "viewer/glfw_library.hpp"
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/constants.hpp>
// GLM 1.0 (Debian testing) asks for this before any of its gtx headers.
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/rotate_vector.hpp>
#include <iostream>
#include <memory>
#include <set>

#include "cli_common.hpp"
#include "shadergrade/compare.hpp"
#include "shadergrade/flip.hpp"
#include "shadergrade/image.hpp"
#include "shadergrade/spec.hpp"
#include "shadergrade/text.hpp"
#include "viewer/map_view.hpp"
#include "viewer/save_waker.hpp"
#include "viewer/window_image.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

// The scene value the light is dragged by: the light of the harness's scene
// model (spec.hpp), which a sheet's uniforms may take.
constexpr const char* kLightPosition = "light.position";

struct ViewOptions {
  CommonOptions common;
  std::string task;
  std::string scene;
  std::string student;
  std::string out = "out";
  // Print when each frame after a reload was shown (bench/viewer_reload.py).
  bool frame_times = false;
  MapViewOptions map;  // with --normal-map: the map preview instead of a task
};

enum class Mode { student, reference, heatmap, split };
const char* mode_name(Mode m) {
  switch (m) {
    case Mode::student:
      return "yours";
    case Mode::reference:
      return "reference";
    case Mode::heatmap:
      return "heatmap";
    default:
      return "split";
  }
}

std::int64_t modified_time(const fs::path& file) {
  struct stat s {};
  if (stat(file.c_str(), &s) != 0) return 0;
  return static_cast<std::int64_t>(s.st_mtim.tv_sec) * 1000000000 + s.st_mtim.tv_nsec;
}

// Seconds on CLOCK_MONOTONIC, which steady_clock reads on Linux: the clock a
// benchmark in another process (Python's time.monotonic()) reads too.
double monotonic_seconds() {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  return std::chrono::duration<double>(now).count();
}

double milliseconds_since(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since)
      .count();
}

class Viewer {
 public:
  Viewer(Grader& grader, const TaskSpec& task, SceneSpec scene, fs::path student, fs::path out,
         bool frame_times, int flip_threads)
      : grader_(grader),
        task_(task),
        original_(scene),
        scene_(std::move(scene)),
        student_(std::move(student)),
        out_(std::move(out)),
        frame_times_(frame_times) {
    flip_.threads = flip_threads;
  }

  int run() {
    window_ = open_viewer_window(scene_.width, scene_.height, "shadergrade view", window_image_);
    if (!window_) return kExitSetup;
    glfw().SetWindowUserPointer(window_, this);
    glfw().SetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
      if (action == GLFW_PRESS) static_cast<Viewer*>(glfw().GetWindowUserPointer(w))->key(key);
    });
    glfw().SetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
      static_cast<Viewer*>(glfw().GetWindowUserPointer(w))->on_button(button, action, mods);
    });
    glfw().SetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      static_cast<Viewer*>(glfw().GetWindowUserPointer(w))->on_cursor(x, y);
    });
    std::cout << "view: task '" << task_.id << "', scene '" << scene_.id
              << "'. Keys: 1 yours, 2 reference, 3 heat map, 4 split, Tab next, R reload, P "
                 "save, Esc quit; drag to orbit, Shift-drag moves the light, Home resets.\n"
              << std::flush;

    saves_ = std::make_unique<SaveWaker>(student_, watched_names());
    bool watching = saves_->watching();
    if (!watching) {
      std::cerr << "view: warning: cannot watch " << display_path(student_) << " ("
                << saves_->why_not() << "); looking for saves every 0.25 s\n";
    }
    rebuild();
    while (!glfw().WindowShouldClose(window_)) {
      // Without the watch, the timeout is the pace of looking at the files' times.
      if (watching) {
        glfw().WaitEvents();
      } else {
        glfw().WaitEventsTimeout(0.25);
      }
      const bool moved = drag();
      const bool saved = saves_->take();
      if (watching && !saves_->watching()) {
        watching = false;
        std::cerr << "view: warning: " << display_path(student_) << " is no longer watched ("
                  << saves_->why_not() << "); looking for saves every 0.25 s\n";
      }
      if (saved || (!watching && student_changed())) {
        reload_noticed_ = std::chrono::steady_clock::now();
        std::cout << "view: reloading " << display_path(student_) << "\n" << std::flush;
        rebuild();
      } else if (moved) {
        render();
      }
      if (dirty_) show();
    }
    saves_.reset();  // before GLFW ends: its thread posts GLFW's events
    glfw().DestroyWindow(window_);
    glfw().Terminate();
    return kExitPass;
  }

 private:
  void key(int key) {
    switch (key) {
      case GLFW_KEY_1:
        mode_ = Mode::student;
        break;
      case GLFW_KEY_2:
        mode_ = Mode::reference;
        break;
      case GLFW_KEY_3:
        mode_ = Mode::heatmap;
        break;
      case GLFW_KEY_4:
        mode_ = Mode::split;
        break;
      case GLFW_KEY_TAB:
        mode_ = static_cast<Mode>((static_cast<int>(mode_) + 1) % 4);
        break;
      case GLFW_KEY_R:
        reload_noticed_ = std::chrono::steady_clock::now();
        rebuild();
        break;
      case GLFW_KEY_HOME:
        scene_.camera = original_.camera;
        scene_.values = original_.values;
        render();
        break;
      case GLFW_KEY_P:
        pending_screenshot_ = true;
        break;
      case GLFW_KEY_ESCAPE:
      case GLFW_KEY_Q:
        glfw().SetWindowShouldClose(window_, GLFW_TRUE);
        break;
      default:
        return;
    }
    dirty_ = true;
  }

  // Mouse events are collected by the callbacks and applied once per turn
  // of the loop, so a quick drag (many events in one batch) is not lost.
  void on_button(int button, int action, int mods) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    dragging_ = action == GLFW_PRESS;
    drag_light_ = (mods & GLFW_MOD_SHIFT) != 0;
    glfw().GetCursorPos(window_, &last_x_, &last_y_);
  }

  void on_cursor(double x, double y) {
    if (dragging_) {
      pending_x_ += x - last_x_;
      pending_y_ += y - last_y_;
    }
    last_x_ = x;
    last_y_ = y;
  }

  // Orbits the camera (or with Shift the light) around the target; true when
  // it moved, and the view is to be drawn again.
  bool drag() {
    if (pending_x_ == 0 && pending_y_ == 0) return false;
    const float yaw = static_cast<float>(pending_x_) * -0.01f;
    const float pitch = static_cast<float>(pending_y_) * -0.01f;
    pending_x_ = pending_y_ = 0;
    // The light is the scene's "light.position", where it has one.
    const bool light = drag_light_ && scene_.values.count(kLightPosition) > 0;
    glm::vec3 point = light ? scene_.vec3_value(kLightPosition, {}) : scene_.camera.eye;
    const glm::vec3 target = scene_.camera.target;
    glm::vec3 offset = glm::rotate(point - target, yaw, scene_.camera.up);
    const glm::vec3 side = glm::normalize(glm::cross(offset, scene_.camera.up));
    const glm::vec3 tilted = glm::rotate(offset, pitch, side);
    // Not over the pole: the view would flip.
    if (std::abs(glm::dot(glm::normalize(tilted), glm::normalize(scene_.camera.up))) < 0.98f) {
      offset = tilted;
    }
    point = target + offset;
    if (light) {
      scene_.set_value(kLightPosition, point);
    } else {
      scene_.camera.eye = point;
    }
    return true;
  }

  bool student_changed() {
    const std::int64_t now =
        modified_time(student_ / task_.vertex_file) + modified_time(student_ / task_.fragment_file);
    if (now == stamp_) return false;
    stamp_ = now;
    return true;
  }

  // The names in the student's folder whose saves change what the task's
  // shaders read: theirs, and where one is a link to another file of the
  // folder, that file's too.
  std::set<std::string> watched_names() const {
    std::set<std::string> names;
    std::error_code ec;
    const fs::path folder = fs::canonical(student_, ec);
    for (const std::string& file : {task_.vertex_file, task_.fragment_file}) {
      names.insert(file);
      std::error_code link_ec;
      const fs::path target = fs::canonical(student_ / file, link_ec);
      if (!ec && !link_ec && target.parent_path() == folder) {
        names.insert(target.filename().string());
      }
    }
    return names;
  }

  // Compiles the student's shaders again; on an error the last good images stay.
  void rebuild() {
    stamp_ =
        modified_time(student_ / task_.vertex_file) + modified_time(student_ / task_.fragment_file);
    // A save may have made a shader a link, or another one.
    if (saves_) saves_->watch_for(watched_names());
    reloaded_ = true;
    render(/*reload=*/true);
  }


  // The shaders of the last version that built, kept so that orbiting and
  // moving the light still work while the student's file is broken.
  fs::path last_good() const { return out_ / ".view-last-good" / task_.id; }

  void keep_as_last_good() {
    std::error_code ec;
    fs::create_directories(last_good(), ec);
    for (const auto& file : {task_.vertex_file, task_.fragment_file}) {
      fs::copy_file(student_ / file, last_good() / file, fs::copy_options::overwrite_existing, ec);
    }
    have_last_good_ = !ec;
  }

  // Draws the view: the student's shaders (read again when `reload`), the
  // reference where the view moved since it was last drawn, and their
  // comparison. Between reloads the student's files are taken as they were
  // at the last one: a version that did not build is not compiled again for
  // every step of a drag, the last good one is drawn instead.
  void render(bool reload = false) {
    const auto started = std::chrono::steady_clock::now();
    const PhaseTimes before = grader_.times();
    // And the other way round: glvnd binds an EGL context only while no GLX
    // context is current, so the window's is released before the grader draws.
    glfw().MakeContextCurrent(nullptr);
    // The grader tells a moved view from the sheet's scene by its content:
    // it keeps the mesh and textures, and draws the view's images afresh.
    const SceneSpec& scene = scene_;
    Result<Image> drawn = Diagnostics{};
    if (!reload && !compile_error_.empty() && have_last_good_) {
      drawn = grader_.render(task_, scene, last_good());
    } else {
      drawn = grader_.render(task_, scene, student_);
      if (drawn) {
        if (reload || !have_last_good_) keep_as_last_good();
        compile_error_.clear();
      } else {
        // Printed once per new error, not again for every step of a drag.
        const std::string messages = drawn.diagnostics().to_string();
        if (messages != last_messages_) print_diagnostics(drawn.diagnostics());
        last_messages_ = messages;
        const auto& items = drawn.diagnostics().items();
        compile_error_ = "compile error";
        if (!items.empty() && items.front().line > 0) {
          compile_error_ += " (" + fs::path(items.front().file).filename().string() + ":" +
                            std::to_string(items.front().line) + ")";
        }
        if (have_last_good_) drawn = grader_.render(task_, scene, last_good());
      }
    }
    const double student_ms = milliseconds_since(started);
    std::string verdict = "nothing to show yet";
    double reference_ms = 0, compare_ms = 0;
    if (drawn) {
      student_image_ = std::move(drawn.value());
      // A save leaves the reference as it was: it is drawn again only for a
      // new view. The sheet's own views the grader keeps in memory, a moved
      // one it draws afresh every time.
      const auto reference_started = std::chrono::steady_clock::now();
      std::string view = scene.canonical();
      if (view != reference_view_) {
        auto reference = grader_.reference(task_, scene);
        // A kit has baked references of the scene's own camera only.
        reference_ = reference ? reference->image : nullptr;
        reference_view_ = std::move(view);
      }
      const bool have_reference = reference_ != nullptr;
      reference_ms = milliseconds_since(reference_started);
      const auto compare_started = std::chrono::steady_clock::now();
      const Comparison c = have_reference
                               ? compare_images(*reference_, student_image_, task_.tolerance, flip_)
                               : Comparison{};
      heatmap_ = have_reference ? magma_heatmap(c.flip)
                                : Image(student_image_.width, student_image_.height, 0.0f);
      compare_ms = milliseconds_since(compare_started);
      verdict = !have_reference ? "no reference for this view" : c.passed() ? "passes" : "differs";
    }
    title_ =
        "shadergrade view: " + task_.id + " / " + original_.id + " - " +
        (compile_error_.empty() ? verdict : compile_error_ + ", showing the last good version");
    if (compile_error_.empty()) std::cout << "view: rendered; " << verdict << "\n" << std::flush;
    if (frame_times_ && reload) {
      const PhaseTimes& after = grader_.times();
      char line[200];
      std::snprintf(line, sizeof line,
                    "student %.1f ms (validate %.1f, compile %.1f, draw %.1f), reference %.1f ms, "
                    "compare %.1f ms",
                    student_ms, 1000 * (after.validate - before.validate),
                    1000 * (after.compile - before.compile), 1000 * (after.render - before.render),
                    reference_ms, compare_ms);
      reload_times_ = line;
    }
    dirty_ = true;
  }

  const Image& shown() {
    switch (mode_) {
      case Mode::student:
        return student_image_;
      case Mode::reference:
        return reference_ ? *reference_ : heatmap_;
      case Mode::heatmap:
        return heatmap_;
      default:
        split_ = student_image_;
        if (reference_) {
          for (int y = 0; y < split_.height; ++y) {
            for (int x = split_.width / 2; x < split_.width; ++x) {
              std::copy_n(reference_->pixel(x, y), 3, split_.pixel(x, y));
            }
          }
        }
        return split_;
    }
  }

  void show() {
    dirty_ = false;
    // Release and bind: see the top of this file. glvnd binds a GLX context
    // only while no EGL context is current, so an EGL grader's is released
    // (its backend binds it again before it draws).
    release_egl_context();
    glfw().MakeContextCurrent(nullptr);
    glfw().MakeContextCurrent(window_);
    glfw().SetWindowTitle(window_, (title_ + " [" + mode_name(mode_) + "]").c_str());
    int width = 0, height = 0;
    glfw().GetFramebufferSize(window_, &width, &height);
    window_image_.present(shown(), width, height);
    if (pending_screenshot_) save_screenshot(width, height);
    glfw().SwapBuffers(window_);
    // For bench/viewer_reload.py: when the frame after a save was handed to
    // the window, on the clock the benchmark reads, and what it cost.
    if (frame_times_ && reloaded_) {
      std::printf("view: frame at %.6f s, %.1f ms after the reload was noticed; %s\n",
                  monotonic_seconds(), milliseconds_since(reload_noticed_), reload_times_.c_str());
      std::fflush(stdout);
    }
    reloaded_ = false;
  }

  // What the window shows, read back from its back buffer.
  void save_screenshot(int width, int height) {
    pending_screenshot_ = false;
    const Image image = window_image_.read_back(width, height);
    std::error_code ec;
    fs::create_directories(out_, ec);
    const fs::path file = out_ / ("view-" + task_.id + "-" + mode_name(mode_) + ".png");
    Diagnostics d = write_image(image, file);
    print_diagnostics(d);
    if (!d.has_errors()) std::cout << "view: saved " << display_path(file) << "\n" << std::flush;
  }

  Grader& grader_;
  const TaskSpec& task_;
  const SceneSpec original_;
  SceneSpec scene_;
  fs::path student_, out_;
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<SaveWaker> saves_;  // while the window is open
  WindowImage window_image_;
  Mode mode_ = Mode::student;
  Image student_image_, heatmap_, split_;
  // The reference of the view last drawn (null where there is none), and
  // that view (SceneSpec::canonical).
  std::shared_ptr<const Image> reference_;
  std::string reference_view_;
  FlipOptions flip_;
  bool have_last_good_ = false;
  std::string compile_error_;  // what the title says while the student's files do not build
  std::string last_messages_;
  std::string title_ = "shadergrade view";
  bool dirty_ = true;
  bool pending_screenshot_ = false;
  bool dragging_ = false;
  bool drag_light_ = false;
  double last_x_ = 0, last_y_ = 0;
  double pending_x_ = 0, pending_y_ = 0;
  std::int64_t stamp_ = 0;
  const bool frame_times_;
  bool reloaded_ = false;  // the student's files were read again since the last frame
  std::chrono::steady_clock::time_point reload_noticed_ = std::chrono::steady_clock::now();
  std::string reload_times_;  // what the last reload's render cost, with --frame-times
};

int run_view(const ViewOptions& opt) {
  if (!opt.map.normal_map.empty()) {
    if (!opt.task.empty()) {
      std::cerr << "view: error: give a task or --normal-map, not both\n";
      return kExitSetup;
    }
    MapViewOptions map = opt.map;
    map.backend = opt.common.backend;
    map.driver = opt.common.driver;
    map.out = opt.out;
    return run_map_view(map);
  }
  if (opt.task.empty()) {
    std::cerr << "view: error: name a task (e.g. phong), or a map with --normal-map N.png\n";
    return kExitSetup;
  }
  auto sheet = load_sheet(opt.common.sheet);
  if (!sheet) {
    print_diagnostics(sheet.diagnostics());
    return kExitSetup;
  }
  const TaskSpec* task = sheet->find_task(opt.task);
  if (!task) {
    std::vector<std::string> ids;
    for (const auto& t : sheet->tasks) ids.push_back(t.id);
    std::cerr << "error: no task '" << opt.task << "' in " << display_path(sheet->file)
              << "; the tasks are " << join_names(ids) << "\n";
    return kExitSetup;
  }
  const std::string scene_id = opt.scene.empty() ? task->scenes.front() : opt.scene;
  const SceneSpec* scene = sheet->find_scene(scene_id);
  if (!scene ||
      std::find(task->scenes.begin(), task->scenes.end(), scene_id) == task->scenes.end()) {
    std::cerr << "error: task '" << task->id << "' has no scene '" << scene_id
              << "'; its scenes are " << join_names(task->scenes) << "\n";
    return kExitSetup;
  }
  fs::path student = opt.student.empty() ? sheet->default_student_dir : fs::path(opt.student);
  GraderOptions options = grader_options(opt.common);
  options.cache_dir = fs::path(opt.out) / ".cache";
  Grader grader(sheet.value(), options);
  const TaskSpec* graded_task = grader.sheet().find_task(opt.task);
  Viewer viewer(grader, *graded_task, *grader.sheet().find_scene(scene_id), student, opt.out,
                opt.frame_times, opt.common.threads);
  return viewer.run();
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto opt = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "show your shader on a scene in a window, reloaded whenever you save\n\n"
      "Keys: 1 yours, 2 reference, 3 heat map, 4 split, Tab next, R reload, P save a\n"
      "screenshot to OUT/, Esc quit. Drag to orbit the camera, Shift-drag to move the light.\n\n"
      "Examples:\n  shadergrade view phong\n  shadergrade view normalmap --scene bumps-torus\n\n"
      "With --normal-map N.png instead of a task: the map on a cube, sphere or plane (keys 1,\n"
      "2, 3), reloaded whenever N.png or the displacement map changes; R reload, P save a\n"
      "screenshot to OUT/view-map-MODEL.png, Home reset. Drag to orbit, Shift-drag or\n"
      "right-drag to move the light. --displacement D.png moves each vertex of the\n"
      "tessellated model along its normal by --displacement-scale * D (red channel).\n"
      "  shadergrade view --normal-map rock-n.png --displacement rock-d.png --model sphere");
  add_common(cmd, opt->common);
  cmd->add_option("task", opt->task, "the task (e.g. phong)");
  cmd->add_option("--normal-map", opt->map.normal_map,
                  "preview this tangent-space normal map instead of a task");
  cmd->add_option("--displacement", opt->map.displacement,
                  "with --normal-map: displace the model's vertices by this height map");
  cmd->add_option("--displacement-scale", opt->map.displacement_scale,
                  "model units at displacement 1 (the model is about 2 units across)")
      ->capture_default_str();
  cmd->add_option("--model", opt->map.model, "with --normal-map: cube, sphere or plane")
      ->capture_default_str()
      ->check(CLI::IsMember({"cube", "sphere", "plane"}));
  cmd->add_option("--scene", opt->scene, "the scene (default: the task's first)");
  cmd->add_option("--student", opt->student, "the student's folder (default: the sheet's)");
  cmd->add_option("--out", opt->out, "folder for screenshots and the cache")->capture_default_str();
  cmd->add_flag("--frame-times", opt->frame_times,
                "print when each frame after a reload is shown (CLOCK_MONOTONIC)")
      ->group("");  // for bench/viewer_reload.py: not in --help
  return {cmd, [opt] { return run_view(*opt); }};
}

}  // namespace sg::cli
