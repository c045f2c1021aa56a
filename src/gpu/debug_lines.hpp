// World-space coloured line segments and points drawn over a frame: skeleton overlays, curves,
// frames in the demo pictures. Colours are sRGB (what ends up in the image), unlit.
#pragma once

#include "gpu/gl_api.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace glskin::gpu {

class DebugLines {
 public:
  explicit DebugLines(const GlApi& gl);
  ~DebugLines();
  DebugLines(const DebugLines&) = delete;
  DebugLines& operator=(const DebugLines&) = delete;

  // Empties the lists; their storage is kept, so refilling each frame allocates nothing once warm.
  void clear();
  void add_line(const glm::vec3& a, const glm::vec3& b, const glm::vec3& srgb_color);
  void add_point(const glm::vec3& p, const glm::vec3& srgb_color);
  size_t line_count() const { return line_vertices_.size() / 2; }
  size_t point_count() const { return point_vertices_.size(); }

  // Draws into the framebuffer that is bound (after Renderer::draw: its multisampled one).
  // on_top ignores the depth buffer, so the overlay shows through the mesh. Returns "" or the reason.
  std::string draw(const glm::mat4& view_projection, bool on_top, float point_size = 6.0f);

 private:
  struct Vertex {
    glm::vec3 position;
    glm::vec3 color;
  };
  std::string build();

  const GlApi& gl_;
  std::vector<Vertex> line_vertices_;
  std::vector<Vertex> point_vertices_;
  GLuint program_ = 0;
  GLuint vao_ = 0;
  GLuint buffer_ = 0;
  size_t buffer_capacity_ = 0;  // vertices
  GLint view_projection_location_ = -1;
  GLint point_size_location_ = -1;
};

}  // namespace glskin::gpu
