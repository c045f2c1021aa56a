// A GL context behind one small interface: headless EGL, headless OSMesa, or a GLFW window.
//
// Headless contexts have no default framebuffer worth using: glskin renders into its own
// framebuffer object (gpu::Framebuffer) and reads pixels back from it, the same on every backend.
// No GL header here: callers load the functions they need through proc_loader() (gpu/gl_api.hpp).
#pragma once

#include <memory>
#include <string>

namespace glskin::context {

using ProcAddress = void (*)();
using ProcLoader = ProcAddress (*)(const char* name);

enum class Backend { Auto, Egl, OsMesa };

// "auto", "egl", "osmesa" → Backend; returns false for anything else.
bool parse_backend(const std::string& text, Backend& out);

class Context {
 public:
  virtual ~Context() = default;
  // "egl (surfaceless)", "egl (device)", "osmesa", "glfw" — for logs and `info`.
  virtual std::string backend_name() const = 0;
  virtual ProcLoader proc_loader() const = 0;
  virtual void make_current() = 0;
};

// A headless OpenGL 3.3+ core-profile context, current on the calling thread when returned.
// Auto tries EGL (device platform when a real GPU is present, else surfaceless), then OSMesa.
// On failure returns nullptr and sets *error to a one-line reason naming what was tried.
std::unique_ptr<Context> create_headless(Backend backend, std::string* error);

}  // namespace glskin::context
