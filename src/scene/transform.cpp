#include "scene/asset.hpp"

namespace glskin::scene {

glm::mat4 Transform::matrix() const {
  // T * R * S written out: the rotation's columns scaled by the scale, translation in column 3.
  const glm::mat3 r = glm::mat3_cast(rotation);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(r[0] * scale.x, 0.0f);
  m[1] = glm::vec4(r[1] * scale.y, 0.0f);
  m[2] = glm::vec4(r[2] * scale.z, 0.0f);
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

}  // namespace glskin::scene
