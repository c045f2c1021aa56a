#include "gpu/shader.hpp"

#include "gpu/program_cache.hpp"

#include <chrono>

namespace glskin::gpu {
namespace {

std::string shader_log(const GlApi& gl, GLuint shader) {
  GLint length = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) gl.GetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string compile(const GlApi& gl, GLenum stage, const char* text, GLuint& shader) {
  shader = gl.CreateShader(stage);
  if (shader == 0) return "glCreateShader failed";
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return "";
  std::string log = shader_log(gl, shader);
  gl.DeleteShader(shader);
  shader = 0;
  return (stage == GL_VERTEX_SHADER ? "vertex shader: " : "fragment shader: ") + log;
}

// Compiles and links; `retrievable` asks the driver to keep the binary for the program cache.
std::string compile_and_link(const GlApi& gl, const ProgramSource& source, bool retrievable,
                             GLuint& program) {
  program = 0;
  if (source.vertex == nullptr) return "no vertex shader";
  GLuint vertex = 0;
  GLuint fragment = 0;
  if (std::string error = compile(gl, GL_VERTEX_SHADER, source.vertex, vertex); !error.empty()) return error;
  if (source.fragment != nullptr) {
    if (std::string error = compile(gl, GL_FRAGMENT_SHADER, source.fragment, fragment); !error.empty()) {
      gl.DeleteShader(vertex);
      return error;
    }
  }
  GLuint linked = gl.CreateProgram();
  gl.AttachShader(linked, vertex);
  if (fragment != 0) gl.AttachShader(linked, fragment);
  if (!source.feedback_varyings.empty()) {
    gl.TransformFeedbackVaryings(linked, static_cast<GLsizei>(source.feedback_varyings.size()),
                                 source.feedback_varyings.data(), GL_INTERLEAVED_ATTRIBS);
  }
  if (retrievable) gl.ProgramParameteri(linked, GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
  gl.LinkProgram(linked);
  // Shaders can go once linked: the program keeps what it needs.
  gl.DeleteShader(vertex);
  if (fragment != 0) gl.DeleteShader(fragment);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(linked, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl.GetProgramiv(linked, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) gl.GetProgramInfoLog(linked, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    gl.DeleteProgram(linked);
    return "link: " + log;
  }
  program = linked;
  return "";
}

std::string build_or_load(const GlApi& gl, const ProgramSource& source, GLuint& program) {
  program = 0;
  const std::string folder = program_cache_dir();
  if (source.vertex == nullptr || !program_cache_usable(gl, folder)) {
    std::string error = compile_and_link(gl, source, false, program);
    if (error.empty()) ++program_cache_stats().compiled;
    return error;
  }
  const std::string key = program_cache_key(gl, source.vertex, source.fragment, source.feedback_varyings);
  program = load_cached_program(gl, folder, key);
  if (program != 0) return "";
  if (std::string error = compile_and_link(gl, source, true, program); !error.empty()) return error;
  ++program_cache_stats().compiled;
  store_cached_program(gl, folder, key, program);  // a failure to store only means compiling next time
  return "";
}

}  // namespace

std::string build_program(const GlApi& gl, const ProgramSource& source, GLuint& program) {
  const auto start = std::chrono::steady_clock::now();
  std::string error = build_or_load(gl, source, program);
  program_cache_stats().build_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return error;
}

}  // namespace glskin::gpu
