// A perspective look-at camera, and an automatic one that frames a bounding box.
#pragma once

#include <glm/glm.hpp>

namespace glskin::gpu {

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_degrees = 45.0f;  // vertical field of view
  float z_near = 0.1f;
  float z_far = 100.0f;

  glm::mat4 view() const;
  // Right-handed, clip z in [-1, 1] (OpenGL); `aspect` = width / height.
  glm::mat4 projection(float aspect) const;
};

// Looks at the centre of the box [min, max] from a 3/4 front view: from +Z, turned 25 degrees about
// +Y and raised 15 degrees, looking down. The distance fits the box's bounding sphere inside both
// the vertical and the horizontal field of view; near/far hug that sphere. A degenerate or
// invalid box (min > max, NaN) is framed as the unit sphere at the centre (or at the origin).
Camera frame_bounds(const glm::vec3& min, const glm::vec3& max, float aspect);

}  // namespace glskin::gpu
