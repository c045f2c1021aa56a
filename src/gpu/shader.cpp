#include "gpu/shader.hpp"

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

}  // namespace

std::string build_program(const GlApi& gl, const ProgramSource& source, GLuint& program) {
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

}  // namespace glskin::gpu
