// A perspective look-at camera, an automatic one that frames a bounding box, and the file's own
// glTF cameras placed by their nodes.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

namespace glskin::gpu {

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_degrees = 45.0f;  // vertical field of view
  float z_near = 0.1f;
  float z_far = 100.0f;  // 0 = infinitely far (a glTF perspective camera without zfar)
  // A glTF orthographic camera: half the view's height (ymag); its width follows the image's aspect.
  bool orthographic = false;
  float half_height = 1.0f;
  // A glTF camera's view comes from its node's world matrix, not from eye/target/up (which are
  // still filled in: the eye, a point one unit ahead, and the camera's up).
  bool has_view_matrix = false;
  glm::mat4 view_matrix{1.0f};

  glm::mat4 view() const;
  // Right-handed, clip z in [-1, 1] (OpenGL); `aspect` = width / height.
  glm::mat4 projection(float aspect) const;
};

// The glTF camera `lens` seen from a node whose world matrix is `world` (spec 3.10: the camera looks
// down its local −Z with +Y up and +X to the right). Scale in `world` is removed (the columns are
// orthonormalized, X then Y), so only the node's position and orientation place the view. A
// degenerate `world` (zero or parallel axes) leaves the view at the node's position looking down −Z.
Camera camera_from_gltf(const scene::Camera& lens, const glm::mat4& world);

// Looks at the centre of the box [min, max] from a 3/4 front view: from +Z, turned 25 degrees about
// +Y and raised 15 degrees, looking down. The distance fits the box's bounding sphere inside both
// the vertical and the horizontal field of view; near/far hug that sphere. A degenerate or
// invalid box (min > max, NaN) is framed as the unit sphere at the centre (or at the origin).
Camera frame_bounds(const glm::vec3& min, const glm::vec3& max, float aspect);

}  // namespace glskin::gpu
