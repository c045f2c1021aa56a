// Compiling and linking GLSL programs; errors come back as text with the driver's log.
#pragma once

#include "gpu/gl_api.hpp"

#include <string>
#include <vector>

namespace glskin::gpu {

struct ProgramSource {
  const char* vertex = nullptr;
  const char* fragment = nullptr;              // may be null (transform feedback only)
  std::vector<const char*> feedback_varyings;  // captured interleaved when non-empty
};

// Builds a program. On success returns "" and sets `program`; else returns the stage and the
// driver's info log, and `program` is 0.
std::string build_program(const GlApi& gl, const ProgramSource& source, GLuint& program);

}  // namespace glskin::gpu
