#include "gpu/gl_api.hpp"

namespace glskin::gpu {

std::string load_gl_api(GlApi& gl, ProcLoader loader, int required_major, int required_minor) {
  gl = GlApi{};
  if (loader == nullptr) return "no GetProcAddress function (is a context current?)";
  std::string missing;
#define GLSKIN_GL(ret, name, params)                                     \
  gl.name = reinterpret_cast<ret(APIENTRYP) params>(loader("gl" #name)); \
  if (gl.name == nullptr) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
#include "gpu/gl_functions.inc"
#undef GLSKIN_GL
  if (!missing.empty()) return "the GL driver lacks " + missing;

  // GL_MAJOR_VERSION exists since 3.0; an older context leaves the value untouched and raises an error.
  gl.GetIntegerv(GL_MAJOR_VERSION, &gl.major_version);
  gl.GetIntegerv(GL_MINOR_VERSION, &gl.minor_version);
  for (int i = 0; i < 16 && gl.GetError() != GL_NO_ERROR; ++i) {
  }
  const bool new_enough = gl.major_version > required_major ||
                          (gl.major_version == required_major && gl.minor_version >= required_minor);
  if (!new_enough) {
    const GLubyte* text = gl.GetString(GL_VERSION);
    return "OpenGL " + std::to_string(required_major) + "." + std::to_string(required_minor) +
           " core is required, the context has " + std::to_string(gl.major_version) + "." +
           std::to_string(gl.minor_version) +
           (text != nullptr ? " (\"" + std::string(reinterpret_cast<const char*>(text)) + "\")" : "");
  }
  return "";
}

}  // namespace glskin::gpu
