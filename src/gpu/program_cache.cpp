#include "gpu/program_cache.hpp"

#include "gpu/disk_cache.hpp"

namespace glskin::gpu {
namespace {

std::string gl_string(const GlApi& gl, GLenum name) {
  const GLubyte* s = gl.GetString(name);
  return s != nullptr ? reinterpret_cast<const char*>(s) : "";
}

void append_part(std::string& key, const char* label, const std::string& value) {
  key += label;
  key += ' ';
  key += std::to_string(value.size());
  key += '\n';
  key += value;
  key += '\n';
}

void clear_errors(const GlApi& gl) {
  while (gl.GetError() != GL_NO_ERROR) {
  }
}

}  // namespace

ProgramCacheStats& program_cache_stats() {
  static ProgramCacheStats stats;
  return stats;
}

std::string program_cache_dir() {
  return cache_dir("programs");
}

std::string driver_key(const GlApi& gl) {
  std::string key;
  append_part(key, "vendor", gl_string(gl, GL_VENDOR));
  append_part(key, "renderer", gl_string(gl, GL_RENDERER));
  append_part(key, "version", gl_string(gl, GL_VERSION));
  return key;
}

std::string program_cache_key(const GlApi& gl, const char* vertex, const char* fragment,
                              const std::vector<const char*>& feedback_varyings) {
  std::string key = "glskin program 1\n" + driver_key(gl);
  append_part(key, "vertex", vertex != nullptr ? vertex : "");
  append_part(key, "fragment", fragment != nullptr ? fragment : "");
  for (const char* v : feedback_varyings) append_part(key, "feedback", v);
  return key;
}

bool program_cache_usable(const GlApi& gl, const std::string& folder) {
  if (folder.empty()) return false;
  if (gl.major_version < 4 || (gl.major_version == 4 && gl.minor_version < 1)) return false;
  GLint formats = 0;
  gl.GetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
  clear_errors(gl);
  program_cache_stats().binary_formats = formats;
  return formats > 0;
}

std::string program_cache_file(const std::string& folder, const std::string& key) {
  return cache_file(folder, key);
}

GLuint load_cached_program(const GlApi& gl, const std::string& folder, const std::string& key) {
  uint32_t format = 0;
  std::vector<char> binary;
  const CacheRead read = read_cache_entry(folder, key, format, binary);
  if (read == CacheRead::Missing) return 0;  // not cached yet: not an error
  if (read == CacheRead::Invalid || binary.empty()) {
    ++program_cache_stats().rejected;
    return 0;
  }
  clear_errors(gl);
  const GLuint program = gl.CreateProgram();
  gl.ProgramBinary(program, static_cast<GLenum>(format), binary.data(), static_cast<GLsizei>(binary.size()));
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  // A refused binary (another Mesa build, a changed driver) sets GL_INVALID_ENUM or leaves it unlinked.
  const bool errors = gl.GetError() != GL_NO_ERROR;
  clear_errors(gl);
  if (ok != GL_TRUE || errors) {
    gl.DeleteProgram(program);
    ++program_cache_stats().rejected;
    return 0;
  }
  ++program_cache_stats().loaded;
  return program;
}

bool store_cached_program(const GlApi& gl, const std::string& folder, const std::string& key,
                          GLuint program) {
  GLint length = 0;
  gl.GetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
  if (length <= 0) return false;
  std::vector<char> binary(static_cast<size_t>(length));
  GLsizei written = 0;
  GLenum format = 0;
  gl.GetProgramBinary(program, length, &written, &format, binary.data());
  clear_errors(gl);
  if (written <= 0) return false;
  if (!write_cache_entry(folder, key, format, binary.data(), static_cast<size_t>(written))) return false;
  ++program_cache_stats().stored;
  return true;
}

}  // namespace glskin::gpu
