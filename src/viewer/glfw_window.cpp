#include "viewer/glfw_window.hpp"

#include "context/sanitizer_support.hpp"

#include <GLFW/glfw3.h>

namespace glskin::viewer {
namespace {

// GLFW reports errors through a callback; the last one becomes the reason create_window returns.
std::string& last_glfw_error() {
  static std::string error;
  return error;
}

void on_glfw_error(int, const char* description) {
  last_glfw_error() = description ? description : "unknown";
}

int g_windows = 0;

context::ProcAddress get_proc(const char* name) {
  return glfwGetProcAddress(name);
}

}  // namespace

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  if (--g_windows == 0) glfwTerminate();
}

context::ProcLoader GlfwWindow::proc_loader() const {
  return get_proc;
}

void GlfwWindow::make_current() {
  glfwMakeContextCurrent(window_);
}

bool GlfwWindow::should_close() const {
  return glfwWindowShouldClose(window_);
}

void GlfwWindow::swap_buffers() {
  glfwSwapBuffers(window_);
}

void GlfwWindow::framebuffer_size(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

void GlfwWindow::set_vsync(bool on) {
  vsync_ = on;
  glfwSwapInterval(on ? 1 : 0);
}

std::unique_ptr<GlfwWindow> create_window(int width, int height, const std::string& title,
                                          std::string* error) {
  glfwSetErrorCallback(on_glfw_error);
  last_glfw_error().clear();
  if (g_windows == 0 && !glfwInit()) {
    if (error)
      *error = "cannot open a window: " + (last_glfw_error().empty() ? "glfwInit failed" : last_glfw_error());
    return nullptr;
  }
  ++g_windows;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // glskin renders into its own multisampled framebuffer and blits; the window needs no samples
  // and no depth of its own.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    if (error)
      *error = "cannot create an OpenGL 3.3 core window: " +
               (last_glfw_error().empty() ? std::string("glfwCreateWindow failed") : last_glfw_error());
    if (--g_windows == 0) glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  context::pin_loaded_libraries_for_leak_reports();  // libGL and the GLX driver (ASan builds only)
  std::unique_ptr<GlfwWindow> result(new GlfwWindow(window));
  result->set_vsync(true);
  return result;
}

}  // namespace glskin::viewer
