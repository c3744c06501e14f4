// The map preview's window. Like `view TASK`, the images are drawn by a
// headless backend (OSMesa or EGL) and the window (GLFW, GLX) only shows
// them, handing the current context back and forth as view_command.cpp
// explains.
//
// Keys: 1 cube, 2 sphere, 3 plane, R reload, P save what the window shows,
// Home resets the view, Esc or Q quit. Dragging orbits the camera; with
// Shift (or the right button) it moves the light.
#include "viewer/map_view.hpp"

#include "viewer/glfw_library.hpp"
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "shadergrade/image.hpp"
#include "shadergrade/pipeline.hpp"
#include "shadergrade/preview.hpp"
#include "tools/normal_map_input.hpp"
#include "viewer/save_waker.hpp"
#include "viewer/window_image.hpp"

namespace sg::cli {

namespace fs = std::filesystem;

namespace {

std::int64_t modified_time(const std::string& file) {
  struct stat s {};
  if (file.empty() || stat(file.c_str(), &s) != 0) return 0;
  return static_cast<std::int64_t>(s.st_mtim.tv_sec) * 1000000000 + s.st_mtim.tv_nsec;
}

const char* model_name(PreviewModel m) {
  switch (m) {
    case PreviewModel::sphere:
      return "sphere";
    case PreviewModel::plane:
      return "plane";
    default:
      return "cube";
  }
}

class MapViewer {
 public:
  MapViewer(const MapViewOptions& options, const BackendOptions& backend_options,
            PreviewModel model)
      : options_(options), backend_options_(backend_options), model_(model) {
    view_.displacement_scale = options.displacement_scale;
  }

  int run() {
    if (!load_maps()) return kExitSetup;
    window_ = open_viewer_window(view_.width, view_.height, "shadergrade view map", window_image_);
    if (!window_) return kExitSetup;
    // The renderer's context is made after the window's, as `view TASK`
    // does: with the EGL context first, Mesa 26's glvnd refuses to bind the
    // window's GLX context (BadAccess).
    glfw().MakeContextCurrent(nullptr);
    auto backend = create_backend(backend_options_);
    print_diagnostics(backend.diagnostics());
    if (!backend) {
      glfw().Terminate();
      return kExitSetup;
    }
    backend_ = std::move(*backend);
    auto preview = MapPreview::create(*backend_);
    print_diagnostics(preview.diagnostics());
    if (!preview) {
      glfw().Terminate();
      return kExitSetup;
    }
    preview_.emplace(std::move(*preview));
    glfw().SetWindowUserPointer(window_, this);
    glfw().SetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
      if (action == GLFW_PRESS) static_cast<MapViewer*>(glfw().GetWindowUserPointer(w))->key(key);
    });
    glfw().SetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
      static_cast<MapViewer*>(glfw().GetWindowUserPointer(w))->on_button(button, action, mods);
    });
    glfw().SetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      static_cast<MapViewer*>(glfw().GetWindowUserPointer(w))->on_cursor(x, y);
    });
    std::cout << "view: " << options_.normal_map
              << (options_.displacement.empty() ? "" : " displaced by " + options_.displacement)
              << ". Keys: 1 cube, 2 sphere, 3 plane, R reload, P save, Home reset, Esc quit; "
                 "drag to orbit, Shift-drag (or right-drag) moves the light.\n"
              << std::flush;
    render();
    // Each map's folder is watched, so a save is taken at once (as in `view
    // TASK`); where one cannot be, the maps' times are looked at every 0.25 s.
    std::vector<std::unique_ptr<SaveWaker>> wakers;
    for (const std::string& file : {options_.normal_map, options_.displacement}) {
      if (file.empty()) continue;
      const fs::path path(file);
      const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
      wakers.push_back(std::make_unique<SaveWaker>(folder, std::set{path.filename().string()}));
    }
    auto all_watching = [&] {
      return std::all_of(wakers.begin(), wakers.end(), [](const auto& w) { return w->watching(); });
    };
    bool watching = all_watching();
    if (!watching) {
      std::cerr << "view: warning: the maps' folder cannot be watched; looking for saves every "
                   "0.25 s\n";
    }
    while (!glfw().WindowShouldClose(window_)) {
      if (watching) {
        glfw().WaitEvents();
      } else {
        glfw().WaitEventsTimeout(0.25);
      }
      drag();
      bool saved = false;
      for (auto& waker : wakers) saved = waker->take() || saved;
      if (watching && !all_watching()) {
        watching = false;
        std::cerr << "view: warning: the maps' folder is no longer watched; looking for saves "
                     "every 0.25 s\n";
      }
      if (saved || (!watching && maps_changed())) {
        std::cout << "view: reloading " << options_.normal_map << "\n" << std::flush;
        if (load_maps()) render();
      }
      if (dirty_) show();
    }
    wakers.clear();  // before GLFW ends: their threads post GLFW's events
    glfw().DestroyWindow(window_);
    glfw().Terminate();
    return kExitPass;
  }

 private:
  // Reads both maps; on an error (a file saved half-way, say) the last good
  // ones stay and the title says so.
  bool load_maps() {
    stamp_ = modified_time(options_.normal_map) + modified_time(options_.displacement);
    auto normals = read_normal_map(options_.normal_map);
    std::optional<Image> displacement;
    if (!options_.displacement.empty()) {
      displacement = read_input_image(options_.displacement);
      if (!displacement) normals.reset();
    }
    if (!normals) {
      problem_ = "cannot read the maps, showing the last good ones";
      dirty_ = true;
      return have_maps_;
    }
    normals_ = std::move(*normals);
    if (displacement) displacement_ = std::move(*displacement);
    have_maps_ = true;
    problem_.clear();
    return true;
  }

  bool maps_changed() const {
    return modified_time(options_.normal_map) + modified_time(options_.displacement) != stamp_;
  }

  void key(int key) {
    switch (key) {
      case GLFW_KEY_1:
        set_model(PreviewModel::cube);
        break;
      case GLFW_KEY_2:
        set_model(PreviewModel::sphere);
        break;
      case GLFW_KEY_3:
        set_model(PreviewModel::plane);
        break;
      case GLFW_KEY_R:
        if (load_maps()) render();
        break;
      case GLFW_KEY_HOME: {
        PreviewView reset;
        reset.displacement_scale = view_.displacement_scale;
        view_ = reset;
        render();
        break;
      }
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

  void set_model(PreviewModel m) {
    if (m == model_) return;
    model_ = m;
    mesh_.reset();
    render();
  }

  void on_button(int button, int action, int mods) {
    if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
    dragging_ = action == GLFW_PRESS;
    drag_light_ = (mods & GLFW_MOD_SHIFT) != 0 || button == GLFW_MOUSE_BUTTON_RIGHT;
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

  // Collected by the callbacks, applied once a turn of the loop.
  void drag() {
    if (pending_x_ == 0 && pending_y_ == 0) return;
    const float yaw = static_cast<float>(pending_x_) * -0.01f;
    const float pitch = static_cast<float>(pending_y_) * 0.01f;
    pending_x_ = pending_y_ = 0;
    float& y = drag_light_ ? view_.light_yaw : view_.yaw;
    float& p = drag_light_ ? view_.light_pitch : view_.pitch;
    y += yaw;
    p = std::clamp(p + pitch, -1.5f, 1.5f);  // not over the pole: the view would flip
    render();
  }

  void render() {
    glfw().MakeContextCurrent(nullptr);  // see view_command.cpp: EGL binds only without GLX
    if (!mesh_) mesh_ = preview_mesh(model_);
    auto drawn = preview_->draw(*mesh_, normals_,
                               options_.displacement.empty() ? nullptr : &displacement_, view_);
    print_diagnostics(drawn.diagnostics());
    if (drawn) image_ = std::move(*drawn);
    title_ = std::string("shadergrade view map: ") +
             fs::path(options_.normal_map).filename().string() + " on a " + model_name(model_) +
             (problem_.empty() ? "" : " - " + problem_);
    dirty_ = true;
  }

  void show() {
    dirty_ = false;
    release_egl_context();
    glfw().MakeContextCurrent(nullptr);
    glfw().MakeContextCurrent(window_);
    glfw().SetWindowTitle(window_, title_.c_str());
    int width = 0, height = 0;
    glfw().GetFramebufferSize(window_, &width, &height);
    window_image_.present(image_, width, height);
    if (pending_screenshot_) save_screenshot(width, height);
    glfw().SwapBuffers(window_);
  }

  void save_screenshot(int width, int height) {
    pending_screenshot_ = false;
    const Image image = window_image_.read_back(width, height);
    const fs::path file =
        fs::path(options_.out) / (std::string("view-map-") + model_name(model_) + ".png");
    if (write_output_image(image, file.string(), 8))
      std::cout << "view: saved " << display_path(file) << "\n" << std::flush;
  }

  const MapViewOptions& options_;
  BackendOptions backend_options_;
  std::unique_ptr<Backend> backend_;  // made after the window: see run()
  std::optional<MapPreview> preview_;
  PreviewModel model_;
  std::optional<Mesh> mesh_;
  PreviewView view_;
  Image normals_, displacement_, image_;
  bool have_maps_ = false;
  std::string problem_;
  std::string title_ = "shadergrade view map";
  GLFWwindow* window_ = nullptr;
  WindowImage window_image_;
  bool dirty_ = true;
  bool pending_screenshot_ = false;
  bool dragging_ = false;
  bool drag_light_ = false;
  double last_x_ = 0, last_y_ = 0;
  double pending_x_ = 0, pending_y_ = 0;
  std::int64_t stamp_ = 0;
};

}  // namespace

int run_map_view(const MapViewOptions& options) {
  PreviewModel model = PreviewModel::cube;
  if (!parse_preview_model(options.model, model)) {
    std::cerr << "view: error: no model '" << options.model
              << "'; the models are cube, sphere and plane\n";
    return kExitSetup;
  }
  BackendOptions backend_options;
  backend_options.backend = options.backend;
  backend_options.gallium_driver = options.driver;
  MapViewer viewer(options, backend_options, model);
  return viewer.run();
}

}  // namespace sg::cli
