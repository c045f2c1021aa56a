#include "anim/path/frame.hpp"

#include <glm/mat3x3.hpp>

#include "math/quaternion.hpp"

namespace glskin::anim::path {

void update_orientation(Frame& frame) {
  frame.orientation = math::quat_from_mat3(glm::mat3(frame.normal, frame.binormal, frame.tangent));
}

Frame frame_from_orientation(const glm::vec3& position, const glm::quat& orientation) {
  Frame f;
  f.position = position;
  f.orientation = orientation;
  f.normal = math::quat_rotate(orientation, {1.0f, 0.0f, 0.0f});
  f.binormal = math::quat_rotate(orientation, {0.0f, 1.0f, 0.0f});
  f.tangent = math::quat_rotate(orientation, {0.0f, 0.0f, 1.0f});
  return f;
}

}  // namespace glskin::anim::path
