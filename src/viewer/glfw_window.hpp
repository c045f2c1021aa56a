// A GLFW window with an OpenGL 3.3+ core context, behind the same context::Context interface as the
// headless backends, plus what only a window has (events, swap, size, vsync).
//
// GLFW 3.3 on Linux needs an X server; without one create_window fails with a reason that says so.
#pragma once

#include "context/context.hpp"

#include <memory>
#include <string>

struct GLFWwindow;

namespace glskin::viewer {

class GlfwWindow : public context::Context {
 public:
  ~GlfwWindow() override;
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  std::string backend_name() const override { return "glfw"; }
  context::ProcLoader proc_loader() const override;
  void make_current() override;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void swap_buffers();
  // Size of the default framebuffer in pixels (differs from the window size on HiDPI screens).
  void framebuffer_size(int& width, int& height) const;
  void set_vsync(bool on);
  bool vsync() const { return vsync_; }

 private:
  friend std::unique_ptr<GlfwWindow> create_window(int, int, const std::string&, std::string*);
  explicit GlfwWindow(GLFWwindow* window) : window_(window) {}

  GLFWwindow* window_ = nullptr;
  bool vsync_ = true;
};

// Opens a window of width x height with a current OpenGL 3.3+ core-profile context and vsync on.
// On failure returns nullptr and sets *error to a one-line reason (no display, no GL 3.3, ...).
// GLFW is initialised on the first call and terminated when the last window goes.
std::unique_ptr<GlfwWindow> create_window(int width, int height, const std::string& title,
                                          std::string* error);

}  // namespace glskin::viewer
