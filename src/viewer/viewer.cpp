// The app loop: events → playback → evaluate → draw (mesh, overlays) → blit → panel → screenshot → swap.
#include "viewer/viewer.hpp"

#include "anim/ik/chain.hpp"
#include "anim/ik/ik.hpp"
#include "gpu/debug_lines.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"
#include "image/png_io.hpp"
#include "scene/hierarchy.hpp"
#include "skin/bounds.hpp"
#include "viewer/blend_mixer.hpp"
#include "viewer/demo_view.hpp"
#include "viewer/glfw_window.hpp"
#include "viewer/joint_names.hpp"
#include "viewer/model_state.hpp"
#include "viewer/normals_overlay.hpp"
#include "viewer/orbit_camera.hpp"
#include "viewer/panel.hpp"
#include "viewer/playback.hpp"
#include "viewer/screenshot.hpp"
#include "viewer/skeleton_overlay.hpp"
#include "viewer/view_state.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <vector>

namespace glskin::viewer {
namespace {

constexpr float kOrbitRadiansPerPixel = 0.008f;
constexpr float kZoomPerWheelStep = 0.88f;
constexpr float kPickPixels = 14.0f;
constexpr float kClickPixels = 3.0f;  // a press that moves less than this is a click (pick), not a drag
constexpr size_t kMaxNormalLines = 20000;

// "" → 0 when the file has animations (else -1); "none"; an index; a name. -2 = no such animation.
int resolve_animation(const scene::Asset& asset, const std::string& text) {
  const int count = static_cast<int>(asset.animations.size());
  if (text.empty()) return count > 0 ? 0 : -1;
  if (text == "none") return -1;
  char* end = nullptr;
  const long number = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() && *end == '\0')
    return number >= 0 && number < count ? static_cast<int>(number) : -2;
  for (int i = 0; i < count; ++i)
    if (asset.animations[i].name == text) return i;
  return -2;
}

class App {
 public:
  explicit App(const ViewerOptions& options) : options_(options) {}
  ~App();
  int run();

 private:
  // GLFW callbacks (installed before ImGui's, which chain to them).
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_scroll(GLFWwindow* w, double dx, double dy);
  static void on_drop(GLFWwindow* w, int count, const char** paths);
  static App& from(GLFWwindow* w) { return *static_cast<App*>(glfwGetWindowUserPointer(w)); }

  int open();
  bool load(const std::string& path, const std::string& animation_text);
  void select_animation(int index);
  void frame_all();
  // The camera the view is drawn with: the file's camera state_.file_camera seen from its node at the
  // current pose, or the orbit camera.
  gpu::Camera view_camera();
  void next_file_camera();  // C: orbit, then each file camera placed in the scene, then orbit again
  void handle_keys();
  void press_scripted_keys();
  void handle_mouse();
  void draw_frame();
  const anim::Pose& evaluate_pose();
  bool ik_active() const { return state_.ik.enabled && ik_ready_ && model_.asset; }
  void build_ik_chain();
  void drag_ik_target(double x, double y);
  bool write_screenshot(const std::string& path);
  void update_stats(double now);

  const ViewerOptions& options_;
  std::unique_ptr<GlfwWindow> window_;
  gpu::GlApi gl_;
  std::unique_ptr<gpu::Renderer> renderer_;
  std::unique_ptr<gpu::DebugLines> skeleton_lines_;  // drawn on top of everything
  std::unique_ptr<gpu::DebugLines> normal_lines_;    // depth-tested against the mesh
  NormalsOverlay normals_;
  std::unique_ptr<DemoView> demo_;
  bool demo_active_ = false;  // a lecture demo is on show (until a model is opened)
  bool imgui_ready_ = false;

  Model model_;
  Playback playback_;
  BlendMixer mixer_;
  anim::ik::Chain ik_chain_;
  anim::ik::Workspace ik_workspace_;
  bool ik_ready_ = false;
  bool ik_dragging_ = false;  // a ctrl + left drag moves the IK target
  OrbitCamera camera_;
  bool camera_touched_ = false;  // false: the camera re-frames when the window's aspect changes
  int file_camera_cached_ = -1, file_camera_node_ = -1;  // view_camera's node of state_.file_camera
  float model_radius_ = 1.0f;
  ViewState state_;
  Actions actions_;
  image::Image screenshot_;
  image::Image joint_names_scratch_;  // the frame read back to draw joint names on
  const anim::Pose* pose_ = nullptr;
  const anim::Pose empty_pose_;  // what the panel gets before a model is loaded

  std::array<int, 64> keys_{};  // key presses since the last frame (a fixed queue: no allocation)
  int key_count_ = 0;
  bool shift_held_ = false;
  double scroll_ = 0.0;
  std::vector<std::string> dropped_;

  int drag_button_ = -1;
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  bool dragged_ = false;

  int width_ = 0, height_ = 0;  // the default framebuffer
  int view_width_ = 0;          // the 3D view: the window less the docked panel
  double last_time_ = 0.0, fps_time_ = 0.0;
  int fps_frames_ = 0;
  bool quit_ = false;
};

App::~App() {
  if (imgui_ready_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  // GL objects go before the context does.
  demo_.reset();
  normal_lines_.reset();
  skeleton_lines_.reset();
  renderer_.reset();
}

void App::on_key(GLFWwindow* w, int key, int, int action, int mods) {
  App& app = from(w);
  app.shift_held_ = (mods & GLFW_MOD_SHIFT) != 0;
  if (action == GLFW_RELEASE) return;
  if (app.key_count_ < static_cast<int>(app.keys_.size())) app.keys_[app.key_count_++] = key;
}

void App::on_scroll(GLFWwindow* w, double, double dy) {
  from(w).scroll_ += dy;
}

void App::on_drop(GLFWwindow* w, int count, const char** paths) {
  for (int i = 0; i < count; ++i) from(w).dropped_.emplace_back(paths[i]);
}

int App::open() {
  std::string error;
  window_ = create_window(options_.width, options_.height, "glskin view", &error);
  if (!window_) {
    std::fprintf(stderr, "glskin view: %s (no display? 'glskin render' draws frames headless)\n",
                 error.c_str());
    return 2;
  }
  if (std::string e = gpu::load_gl_api(gl_, reinterpret_cast<gpu::ProcLoader>(window_->proc_loader()));
      !e.empty()) {
    std::fprintf(stderr, "glskin view: glfw: %s\n", e.c_str());
    return 2;
  }
  auto text = [&](GLenum name) {
    const GLubyte* s = gl_.GetString(name);
    return std::string(s ? reinterpret_cast<const char*>(s) : "unknown");
  };
  state_.stats.backend = "glfw (OpenGL " + std::to_string(gl_.major_version) + "." +
                         std::to_string(gl_.minor_version) + " core)";
  state_.stats.gl_renderer = text(GL_RENDERER);
  state_.stats.gl_version = text(GL_VERSION);
  renderer_ = std::make_unique<gpu::Renderer>(gl_);
  skeleton_lines_ = std::make_unique<gpu::DebugLines>(gl_);
  normal_lines_ = std::make_unique<gpu::DebugLines>(gl_);
  demo_ = std::make_unique<DemoView>(gl_, *renderer_);

  GLFWwindow* w = window_->handle();
  glfwSetWindowUserPointer(w, this);
  glfwSetKeyCallback(w, on_key);
  glfwSetScrollCallback(w, on_scroll);
  glfwSetDropCallback(w, on_drop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in whatever folder the viewer ran from
  ImGui::StyleColorsDark();
  // The OpenGL3 backend loads its own GL functions (imgl3w: dlopen libGL.so.1, glXGetProcAddress),
  // which is the same libGL GLFW's context came from; nothing of it is linked at build time.
  if (!ImGui_ImplGlfw_InitForOpenGL(w, true) || !ImGui_ImplOpenGL3_Init("#version 330 core")) {
    std::fprintf(stderr, "glskin view: Dear ImGui could not initialise its OpenGL 3 backend\n");
    return 2;
  }
  imgui_ready_ = true;
  if (options_.no_ui) state_.show_panel = false;
  state_.skinning = options_.skinning;
  state_.vsync = window_->vsync();
  window_->framebuffer_size(width_, height_);
  view_width_ = state_.show_panel ? std::max(1, width_ - static_cast<int>(kPanelWidth)) : width_;
  return 0;
}

bool App::load(const std::string& path, const std::string& animation_text) {
  Model next;
  std::string error = load_model_file(path, next, options_.resource_root);
  int animation = -1;
  if (error.empty()) {
    animation = resolve_animation(*next.asset, animation_text);
    if (animation == -2) error = path + ": --animation '" + animation_text + "': no such animation";
  }
  if (error.empty()) {
    if (std::string e = renderer_->upload(*next.asset); !e.empty()) {
      error = path + ": " + e;
      // The renderer dropped the old asset's buffers; put them back so the old model still draws.
      if (model_.asset) renderer_->upload(*model_.asset);
    }
  }
  if (!error.empty()) {
    state_.error = error;
    state_.path_field = path;  // there to fix a typo and press Open again
    if (!options_.quiet) std::fprintf(stderr, "glskin view: %s\n", error.c_str());
    return false;
  }
  model_ = std::move(next);
  mixer_.reset(*model_.asset);
  state_.blend_weights.assign(model_.asset->animations.size(), 0.0f);
  if (animation >= 0) state_.blend_weights[animation] = 1.0f;
  demo_active_ = false;
  state_.error.clear();
  state_.path_field = path;
  state_.selected_joint = -1;
  state_.file_camera = -1;
  state_.ik = ViewState::Ik{};
  ik_ready_ = false;
  glfwSetWindowTitle(window_->handle(),
                     ("glskin view: " + std::filesystem::path(path).filename().string()).c_str());
  for (const std::string& warning : model_.asset->warnings)
    if (!options_.quiet) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  select_animation(animation);
  frame_all();
  return true;
}

void App::select_animation(int index) {
  playback_.select(*model_.asset, index);
  pose_ = &evaluate_pose();
}

const anim::Pose& App::evaluate_pose() {
  anim::Evaluator& evaluator = *model_.evaluator;
  const bool blend = state_.blend && !playback_.bind_pose && mixer_.ready();
  if (!ik_active()) {
    if (blend) return mixer_.evaluate(state_.blend_weights, playback_.time(), evaluator);
    return evaluator.evaluate(playback_.evaluated_animation(), playback_.time());
  }
  // As `render --ik-*`: the solver needs the world matrices above the chain, then works on local TRS.
  if (blend) {
    mixer_.evaluate(state_.blend_weights, playback_.time(), evaluator);
  } else {
    evaluator.sample_local(playback_.evaluated_animation(), playback_.time());
    evaluator.update_world();
  }
  ViewState::Ik& ik = state_.ik;
  anim::ik::Target target;
  target.position = ik.target;
  anim::ik::Options options;
  options.weight = ik.weight;
  const anim::ik::Solver solver =
      ik.solver >= 0
          ? static_cast<anim::ik::Solver>(ik.solver)
          : (ik_chain_.nodes.size() == 3 ? anim::ik::Solver::TwoBone : anim::ik::Solver::JacobianDls);
  const anim::ik::Result result =
      anim::ik::solve_pose(ik_chain_, evaluator.mutable_pose(), target, solver, options, ik_workspace_);
  ik.iterations = result.iterations;
  ik.distance = result.error;
  ik.reached = result.reached;
  return evaluator.finish();
}

void App::build_ik_chain() {
  ViewState::Ik& ik = state_.ik;
  ik_ready_ = false;
  ik.error.clear();
  if (!model_.asset || ik.root < 0 || ik.tip < 0) return;
  anim::ik::Chain chain;
  if (std::string e = anim::ik::make_chain(*model_.asset, ik.root, ik.tip, chain); !e.empty()) {
    ik.error = e;
    return;
  }
  ik_chain_ = std::move(chain);
  ik_workspace_.prepare(ik_chain_.nodes.size());
  ik_ready_ = true;
  if (!ik.has_target && pose_ && static_cast<size_t>(ik.tip) < pose_->world.size()) {
    ik.target = glm::vec3(pose_->world[ik.tip][3]);  // where the tip is now: nothing jumps
    ik.has_target = true;
  }
}

void App::drag_ik_target(double x, double y) {
  // Cursor coordinates are in window units; the view is the framebuffer's left view_width_ pixels.
  int ww = 1, wh = 1;
  glfwGetWindowSize(window_->handle(), &ww, &wh);
  const float px = static_cast<float>(x) * width_ / std::max(ww, 1),
              py = static_cast<float>(y) * height_ / std::max(wh, 1);
  const glm::vec2 ndc(2.0f * px / std::max(view_width_, 1) - 1.0f, 1.0f - 2.0f * py / std::max(height_, 1));
  state_.ik.target = drag_in_view_plane(view_camera(), static_cast<float>(view_width_) / std::max(height_, 1),
                                        ndc, state_.ik.target);
}

gpu::Camera App::view_camera() {
  if (state_.file_camera < 0 || !model_.asset || !pose_) return camera_.camera();
  if (file_camera_cached_ != state_.file_camera) {  // the node search allocates: once per choice
    file_camera_cached_ = state_.file_camera;
    file_camera_node_ = scene::camera_node(*model_.asset, model_.scene, state_.file_camera);
  }
  if (file_camera_node_ < 0 || static_cast<size_t>(file_camera_node_) >= pose_->world.size() ||
      static_cast<size_t>(state_.file_camera) >= model_.asset->cameras.size())
    return camera_.camera();
  return gpu::camera_from_gltf(model_.asset->cameras[static_cast<size_t>(state_.file_camera)],
                               pose_->world[static_cast<size_t>(file_camera_node_)]);
}

void App::next_file_camera() {
  // Orbit → camera 0 → 1 → ... → orbit, skipping cameras no node of the scene places.
  const int count = model_.asset ? static_cast<int>(model_.asset->cameras.size()) : 0;
  for (int c = state_.file_camera + 1; c < count; ++c)
    if (scene::camera_node(*model_.asset, model_.scene, c) >= 0) {
      state_.file_camera = c;
      return;
    }
  state_.file_camera = -1;
}

void App::frame_all() {
  glm::vec3 lo(0.0f), hi(0.0f);
  // As `render --camera auto`: the bounds over the whole clip on show (the rest pose when the bind
  // pose is on); nothing to bound frames the origin. A blend of one clip is that clip; a blend of
  // several is framed as `render --blend` frames it: the blended pose on show.
  int animation = playback_.evaluated_animation();
  bool blended = false;
  if (state_.blend && !playback_.bind_pose) {
    animation = single_clip(state_.blend_weights);
    blended = animation < 0 && std::any_of(state_.blend_weights.begin(), state_.blend_weights.end(),
                                           [](float w) { return w > anim::kBlendThreshold; });
  }
  bool any = false;
  if (ik_active()) blended = true;  // as `render --ik-*` frames it: the solved pose on show
  if (blended) {
    lo = glm::vec3(std::numeric_limits<float>::infinity());
    hi = -lo;
    any = skin::extend_bounds(*model_.asset, model_.scene, evaluate_pose(), lo, hi);
  } else {
    any = model_bounds(model_, animation, lo, hi);
  }
  if (!any) lo = hi = glm::vec3(0.0f);
  camera_.frame(lo, hi, height_ > 0 ? static_cast<float>(view_width_) / height_ : 1.0f);
  model_radius_ = std::max(0.5f * glm::length(hi - lo), 1e-3f);
  camera_touched_ = false;
}

void App::handle_keys() {
  const bool typing = imgui_ready_ && ImGui::GetIO().WantCaptureKeyboard;
  for (int i = 0; i < key_count_; ++i) {
    if (typing) break;
    switch (keys_[i]) {
      case GLFW_KEY_SPACE:
        if (!playback_.loop && playback_.time() >= playback_.end()) playback_.set_time(playback_.start());
        playback_.playing = !playback_.playing;
        break;
      case GLFW_KEY_LEFT:
        playback_.step(-1);
        break;
      case GLFW_KEY_RIGHT:
        playback_.step(1);
        break;
      case GLFW_KEY_HOME:
        playback_.set_time(playback_.start());
        break;
      case GLFW_KEY_L:
        playback_.loop = !playback_.loop;
        break;
      case GLFW_KEY_B:
        playback_.bind_pose = !playback_.bind_pose;
        break;
      case GLFW_KEY_F:
        actions_.frame_all = true;
        break;
      case GLFW_KEY_P:
        actions_.screenshot = true;
        break;
      case GLFW_KEY_K:
        state_.show_skeleton = !state_.show_skeleton;
        break;
      case GLFW_KEY_X:
        state_.show_axes = !state_.show_axes;
        break;
      case GLFW_KEY_J:
        state_.show_joint_names = !state_.show_joint_names;
        break;
      case GLFW_KEY_W:
        state_.wireframe = !state_.wireframe;
        break;
      case GLFW_KEY_N:
        state_.show_normals = !state_.show_normals;
        break;
      case GLFW_KEY_C:
        next_file_camera();
        break;
      case GLFW_KEY_D:
        state_.skinning = state_.skinning == gpu::Skinning::Dqs ? gpu::Skinning::Lbs : gpu::Skinning::Dqs;
        break;
      case GLFW_KEY_V:
        state_.vsync = !state_.vsync;
        actions_.set_vsync = true;
        break;
      case GLFW_KEY_TAB:
        state_.show_panel = !state_.show_panel;
        break;
      case GLFW_KEY_H:
      case GLFW_KEY_F1:
        state_.show_help = !state_.show_help;
        break;
      case GLFW_KEY_ESCAPE:
      case GLFW_KEY_Q:
        quit_ = true;
        break;
      default:
        break;
    }
  }
  key_count_ = 0;
}

void App::press_scripted_keys() {
  // --keys: letters and digits are their keys; ' ' Space, '<' Left, '>' Right, '?' F1, '^' Home.
  for (char c : options_.keys) {
    int key = GLFW_KEY_UNKNOWN;
    if (c >= 'a' && c <= 'z') key = GLFW_KEY_A + (c - 'a');
    if (c >= 'A' && c <= 'Z') key = GLFW_KEY_A + (c - 'A');
    if (c >= '0' && c <= '9') key = GLFW_KEY_0 + (c - '0');
    if (c == ' ') key = GLFW_KEY_SPACE;
    if (c == '<') key = GLFW_KEY_LEFT;
    if (c == '>') key = GLFW_KEY_RIGHT;
    if (c == '?') key = GLFW_KEY_F1;
    if (c == '^') key = GLFW_KEY_HOME;
    if (key != GLFW_KEY_UNKNOWN && key_count_ < static_cast<int>(keys_.size())) keys_[key_count_++] = key;
  }
}

void App::handle_mouse() {
  GLFWwindow* w = window_->handle();
  const bool ui_mouse = imgui_ready_ && ImGui::GetIO().WantCaptureMouse;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  if (scroll_ != 0.0 && !ui_mouse) {
    state_.file_camera = -1;  // moving the view: back to the orbit camera
    camera_.zoom(std::pow(kZoomPerWheelStep, static_cast<float>(scroll_)));
    camera_touched_ = true;
  }
  scroll_ = 0.0;

  if (drag_button_ < 0) {
    // A drag starts only on a press outside the panel.
    for (int button : {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE})
      if (glfwGetMouseButton(w, button) == GLFW_PRESS && !ui_mouse) {
        drag_button_ = button;
        press_x_ = last_x_ = x;
        press_y_ = last_y_ = y;
        dragged_ = false;
        ik_dragging_ = button == GLFW_MOUSE_BUTTON_LEFT && ik_active() &&
                       (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                        glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS);
        break;
      }
    return;
  }
  if (glfwGetMouseButton(w, drag_button_) == GLFW_RELEASE) {
    if (!dragged_ && !ik_dragging_ && drag_button_ == GLFW_MOUSE_BUTTON_LEFT && model_.asset && pose_) {
      // Cursor coordinates are in window units; scale them to framebuffer pixels for the pick.
      int ww = 1, wh = 1;
      glfwGetWindowSize(w, &ww, &wh);
      const float sx = static_cast<float>(width_) / std::max(ww, 1),
                  sy = static_cast<float>(height_) / std::max(wh, 1);
      const gpu::Camera camera = view_camera();
      const glm::mat4 vp =
          camera.projection(static_cast<float>(view_width_) / std::max(height_, 1)) * camera.view();
      state_.selected_joint = pick_joint(model_, *pose_, vp, view_width_, height_, static_cast<float>(x) * sx,
                                         static_cast<float>(y) * sy, kPickPixels);
    }
    drag_button_ = -1;
    ik_dragging_ = false;
    return;
  }
  if (ik_dragging_) {
    if (x != last_x_ || y != last_y_) drag_ik_target(x, y);
    last_x_ = x;
    last_y_ = y;
    return;
  }
  const double dx = x - last_x_, dy = y - last_y_;
  last_x_ = x;
  last_y_ = y;
  if (std::hypot(x - press_x_, y - press_y_) >= kClickPixels) dragged_ = true;
  if (!dragged_ || (dx == 0.0 && dy == 0.0)) return;
  int ww = 1, wh = 1;
  glfwGetWindowSize(w, &ww, &wh);
  const bool pan = drag_button_ != GLFW_MOUSE_BUTTON_LEFT ||
                   glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                   glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  state_.file_camera = -1;  // moving the view: back to the orbit camera
  if (pan)
    camera_.pan(static_cast<float>(-dx / std::max(wh, 1)), static_cast<float>(dy / std::max(wh, 1)));
  else
    camera_.orbit(static_cast<float>(-dx) * kOrbitRadiansPerPixel,
                  static_cast<float>(dy) * kOrbitRadiansPerPixel);
  camera_touched_ = true;
}

bool App::write_screenshot(const std::string& path) {
  read_back_buffer(gl_, width_, height_, screenshot_);
  if (std::string e = image::write_png(path, screenshot_); !e.empty()) {
    state_.message = e;
    if (!options_.quiet) std::fprintf(stderr, "glskin view: %s\n", e.c_str());
    return false;
  }
  state_.message = "saved " + path;
  if (!options_.quiet) std::printf("screenshot: %s (%dx%d)\n", path.c_str(), width_, height_);
  return true;
}

void App::update_stats(double now) {
  state_.stats.frame_ms = 1000.0 * (now - last_time_);
  last_time_ = now;
  ++fps_frames_;
  if (now - fps_time_ >= 0.5) {
    state_.stats.fps = fps_frames_ / (now - fps_time_);
    fps_frames_ = 0;
    fps_time_ = now;
  }
  state_.stats.width = width_;
  state_.stats.height = height_;
}

void App::draw_frame() {
  gpu::RenderOptions render_options;
  render_options.width = view_width_;
  render_options.height = height_;
  render_options.background = options_.background;
  render_options.skinning = state_.skinning;
  render_options.shading.environment = options_.environment;  // as render: it replaces the ambient
  if (options_.environment) render_options.shading.ambient = 0.0f;
  const float aspect = static_cast<float>(view_width_) / height_;
  gpu::Framebuffer& fb = renderer_->framebuffer();

  if (demo_active_) {
    if (std::string e = demo_->render(playback_.time(), view_width_, height_); !e.empty()) state_.error = e;
  } else if (model_.asset) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    pose_ = &evaluate_pose();
    // KHR_node_visibility (animated by the clip's pointers): hidden nodes' meshes are not drawn.
    if (model_.pointers)
      render_options.visible =
          &model_.pointers->evaluate(playback_.evaluated_animation(), playback_.time()).visible;
    state_.stats.evaluate_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();

    // Wireframe is a raster state around the mesh draw; Renderer clears with glClear, which
    // polygon mode does not touch.
    if (state_.wireframe) gl_.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    std::string error = renderer_->draw(*model_.asset, model_.scene, *pose_, view_camera(), render_options);
    if (state_.wireframe) gl_.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    if (!error.empty()) state_.error = error;

    const gpu::Camera camera = view_camera();
    const glm::mat4 vp = camera.projection(aspect) * camera.view();
    if (state_.show_normals) {
      normal_lines_->clear();
      normals_.add(*model_.asset, model_.scene, *pose_, state_.skinning, state_.normal_length * model_radius_,
                   kMaxNormalLines, *normal_lines_);
      normal_lines_->draw(vp, false, 1.0f);
    }
    const bool skeleton = state_.show_skeleton || state_.selected_joint >= 0;
    const bool ik_marker = ik_active() && state_.ik.has_target;
    if ((skeleton || ik_marker) && !options_.no_ui) {
      skeleton_lines_->clear();
      if (skeleton)
        add_skeleton(model_, *pose_, state_.selected_joint, 0.08f * model_radius_, state_.show_axes,
                     *skeleton_lines_);
      if (ik_marker) {
        // The target: a cross and a point (ctrl + left drag moves it), and a line from the tip to it.
        const glm::vec3 p = state_.ik.target, orange(1.0f, 0.55f, 0.1f);
        const float r = 0.06f * model_radius_;
        for (int axis = 0; axis < 3; ++axis) {
          glm::vec3 d(0.0f);
          d[axis] = r;
          skeleton_lines_->add_line(p - d, p + d, orange);
        }
        skeleton_lines_->add_point(p, orange);
        skeleton_lines_->add_line(glm::vec3(pose_->world[ik_chain_.nodes.back()][3]), p, glm::vec3(0.6f));
      }
      skeleton_lines_->draw(vp, true, 7.0f);
      if (skeleton && state_.show_joint_names)
        draw_joint_names(model_, *pose_, vp, state_.selected_joint, fb, joint_names_scratch_);
    }
  } else {
    // Nothing loaded: a cleared frame of the background colour.
    fb.resize(view_width_, height_);
    fb.bind();
    const uint32_t c = options_.background;
    gl_.ClearColor(((c >> 16) & 255) / 255.0f, ((c >> 8) & 255) / 255.0f, (c & 255) / 255.0f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  // The view goes to the left of the panel; the panel's strip is cleared for ImGui to draw on.
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.Viewport(0, 0, width_, height_);
  if (view_width_ < width_) {
    gl_.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT);
  }
  fb.blit_to(0, view_width_, height_);
  // blit_to leaves the multisampled framebuffer bound; ImGui draws into whatever is bound.
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.Viewport(0, 0, width_, height_);
}

int App::run() {
  if (int rc = open(); rc != 0) return rc;
  if (!options_.demo.empty()) {
    if (std::string e = demo_->select(options_.demo); !e.empty()) {
      std::fprintf(stderr, "glskin view: %s\n", e.c_str());
      return 2;
    }
    demo_active_ = true;
    playback_.set_range(0.0f, demo_->duration());
    playback_.loop = demo_->loops();
    playback_.set_time(demo_->default_time());
    playback_.playing = demo_->duration() > 0.0f;
    glfwSetWindowTitle(window_->handle(), (std::string("glskin view: demo ") + demo_->name()).c_str());
  }
  if (!options_.model.empty() && !load(options_.model, options_.animation) && !model_.asset &&
      state_.error.find("--animation") != std::string::npos) {
    // A bad --animation is bad usage, not a bad file.
    return 2;
  }
  if (options_.camera >= 0 && model_.asset) {
    const int count = static_cast<int>(model_.asset->cameras.size());
    if (options_.camera >= count || scene::camera_node(*model_.asset, model_.scene, options_.camera) < 0) {
      std::fprintf(stderr, "glskin view: --camera %d: %s\n", options_.camera,
                   options_.camera >= count ? ("the file has " + std::to_string(count) + " cameras").c_str()
                                            : "no node of the scene uses it");
      return 2;
    }
    state_.file_camera = options_.camera;
  }
  if (!options_.joint.empty() && model_.asset) {
    for (size_t i = 0; i < model_.joint_nodes.size(); ++i)
      if (model_.asset->nodes[model_.joint_nodes[i]].name == options_.joint ||
          std::to_string(model_.joint_nodes[i]) == options_.joint)
        state_.selected_joint = static_cast<int>(i);
    if (state_.selected_joint < 0)
      state_.error = "--joint " + options_.joint + ": no joint of that name or node index";
  }
  if (options_.time) {
    playback_.playing = false;
    playback_.set_time(*options_.time);
  }
  if (!options_.blend_weights.empty() && model_.asset) {
    const size_t n = state_.blend_weights.size();
    for (size_t i = 0; i < n; ++i)
      state_.blend_weights[i] = i < options_.blend_weights.size() ? options_.blend_weights[i] : 0.0f;
    state_.blend = true;
    frame_all();  // at the time on show: a blend of several clips is framed as it looks then
  }
  if (!options_.ik_chain.empty() && model_.asset) {
    const size_t comma = options_.ik_chain.find(',');
    anim::ik::Chain chain;
    std::string e = comma == std::string::npos
                        ? "expected ROOT_JOINT,TIP_JOINT"
                        : anim::ik::find_chain(*model_.asset, options_.ik_chain.substr(0, comma),
                                               options_.ik_chain.substr(comma + 1), chain);
    if (!e.empty()) {
      std::fprintf(stderr, "glskin view: --ik-chain %s: %s\n", options_.ik_chain.c_str(), e.c_str());
      return 2;
    }
    state_.ik.root = chain.nodes.front();
    state_.ik.tip = chain.nodes.back();
    state_.ik.target = glm::vec3(options_.ik_target[0], options_.ik_target[1], options_.ik_target[2]);
    state_.ik.has_target = true;
    state_.ik.enabled = true;
    build_ik_chain();
    frame_all();  // as render frames an IK pose: the solved pose on show
  }
  last_time_ = fps_time_ = glfwGetTime();
  for (int frame = 0; !quit_ && !window_->should_close(); ++frame) {
    glfwPollEvents();
    if (frame == 1 && !options_.then_open.empty()) dropped_.push_back(options_.then_open);
    if (frame == 1) press_scripted_keys();
    if (frame == 1 && options_.then_width > 0)
      glfwSetWindowSize(window_->handle(), options_.then_width, options_.then_height);
    for (const std::string& path : dropped_) load(path, "");
    dropped_.clear();

    int w = 0, h = 0;
    window_->framebuffer_size(w, h);
    if (w <= 0 || h <= 0) {  // minimised: nothing to draw into
      glfwWaitEventsTimeout(0.1);
      continue;
    }
    const int view_width =
        state_.show_panel && !options_.no_ui ? std::max(1, w - static_cast<int>(kPanelWidth)) : w;
    if (w != width_ || h != height_ || view_width != view_width_) {
      width_ = w;
      height_ = h;
      view_width_ = view_width;
      if (model_.asset && !camera_touched_) frame_all();
    }

    const double now = glfwGetTime();
    playback_.advance(static_cast<float>(now - last_time_));
    update_stats(now);

    handle_keys();
    handle_mouse();
    draw_frame();

    if (!options_.no_ui) {
      const DemoInfo demo_info{demo_->name(), demo_->summary(), &demo_->legend(), demo_->duration()};
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      if (state_.show_panel)
        draw_panel(state_, model_, playback_, pose_ ? *pose_ : empty_pose_, actions_,
                   demo_active_ ? &demo_info : nullptr);
      else if (!state_.error.empty())
        ImGui::SetTooltip("%s", state_.error.c_str());
      if (state_.show_help) draw_help(state_);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }

    if (actions_.screenshot) {
      const std::string path = next_free_path(".", "glskin_view");
      if (path.empty())
        state_.message = "no free screenshot name (glskin_view_0001..9999.png all exist)";
      else
        write_screenshot(path);
    }
    const bool last = options_.exit_after_frames > 0 && frame + 1 >= options_.exit_after_frames;
    if (last && !options_.screenshot.empty() && !write_screenshot(options_.screenshot)) return 2;

    if (actions_.set_vsync) window_->set_vsync(state_.vsync);
    if (actions_.frame_all && model_.asset) frame_all();
    if (actions_.open_path) load(state_.path_field, "");
    if (actions_.ik_chain) build_ik_chain();
    if (actions_.select_animation != -2 && model_.asset) {
      select_animation(actions_.select_animation);
      playback_.playing = true;
    }
    actions_ = Actions{};

    window_->swap_buffers();
    if (last) break;
  }
  return 0;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  App app(options);
  return app.run();
}

}  // namespace glskin::viewer
