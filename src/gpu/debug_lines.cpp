#include "gpu/debug_lines.hpp"

#include "gpu/shader.hpp"
#include "gpu/shader_sources.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cstdint>

namespace glskin::gpu {

DebugLines::DebugLines(const GlApi& gl) : gl_(gl) {}

DebugLines::~DebugLines() {
  if (program_ != 0) gl_.DeleteProgram(program_);
  if (vao_ != 0) gl_.DeleteVertexArrays(1, &vao_);
  if (buffer_ != 0) gl_.DeleteBuffers(1, &buffer_);
}

void DebugLines::clear() {
  line_vertices_.clear();
  point_vertices_.clear();
}

void DebugLines::add_line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& srgb_color) {
  line_vertices_.push_back({a, srgb_color});
  line_vertices_.push_back({b, srgb_color});
}

void DebugLines::add_point(const glm::vec3& p, const glm::vec3& srgb_color) {
  point_vertices_.push_back({p, srgb_color});
}

std::string DebugLines::build() {
  if (program_ != 0) return "";
  ProgramSource source;
  source.vertex = shaders::kLinesVert;
  source.fragment = shaders::kLinesFrag;
  if (std::string error = build_program(gl_, source, program_); !error.empty())
    return "lines program: " + error;
  view_projection_location_ = gl_.GetUniformLocation(program_, "u_view_projection");
  point_size_location_ = gl_.GetUniformLocation(program_, "u_point_size");
  gl_.GenVertexArrays(1, &vao_);
  gl_.GenBuffers(1, &buffer_);
  return "";
}

std::string DebugLines::draw(const glm::mat4& view_projection, bool on_top, float point_size) {
  if (std::string error = build(); !error.empty()) return error;
  const size_t total = line_vertices_.size() + point_vertices_.size();
  if (total == 0) return "";

  gl_.BindVertexArray(vao_);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffer_);
  if (total > buffer_capacity_) {
    // Grow geometrically so a slowly growing overlay reallocates rarely.
    buffer_capacity_ = total > 2 * buffer_capacity_ ? total : 2 * buffer_capacity_;
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(buffer_capacity_ * sizeof(Vertex)), nullptr,
                   GL_STREAM_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(static_cast<uintptr_t>(offsetof(Vertex, color))));
    gl_.EnableVertexAttribArray(0);
    gl_.EnableVertexAttribArray(1);
  }
  const size_t line_bytes = line_vertices_.size() * sizeof(Vertex);
  if (line_bytes > 0) {
    gl_.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(line_bytes), line_vertices_.data());
  }
  if (!point_vertices_.empty()) {
    gl_.BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(line_bytes),
                      static_cast<GLsizeiptr>(point_vertices_.size() * sizeof(Vertex)),
                      point_vertices_.data());
  }

  gl_.UseProgram(program_);
  gl_.UniformMatrix4fv(view_projection_location_, 1, GL_FALSE, glm::value_ptr(view_projection));
  gl_.Uniform1f(point_size_location_, point_size);
  gl_.Enable(GL_PROGRAM_POINT_SIZE);
  gl_.Disable(GL_CULL_FACE);
  if (on_top) {
    gl_.Disable(GL_DEPTH_TEST);
  } else {
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LEQUAL);
  }
  if (!line_vertices_.empty()) gl_.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(line_vertices_.size()));
  if (!point_vertices_.empty()) {
    gl_.DrawArrays(GL_POINTS, static_cast<GLint>(line_vertices_.size()),
                   static_cast<GLsizei>(point_vertices_.size()));
  }
  gl_.Disable(GL_PROGRAM_POINT_SIZE);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.BindVertexArray(0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
  gl_.UseProgram(0);
  return "";
}

}  // namespace glskin::gpu
