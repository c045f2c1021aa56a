// KHR_texture_transform as the 3x3 matrix every pass that samples a material texture uses (the colour
// pass, the id pass and the shadow pass), so a MASK texture cuts the same edge in all of them. Internal.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <cmath>

namespace glskin::gpu {

// uv' = T(offset) * R(rotation) * S(scale) * (u, v, 1). R has the columns (cos, -sin, 0) and (sin, cos, 0):
// counter-clockwise as seen in the image, whose v axis points down. (The extension's GLSL sample has the
// transpose; the Khronos TextureTransformTest model shows its red "opposite direction" marker with that one
// and the green one with this; three.js agrees.)
inline glm::mat3 uv_transform(const scene::TextureTransform& t) {
  const float c = std::cos(t.rotation), s = std::sin(t.rotation);
  const glm::mat3 translation(1, 0, 0, 0, 1, 0, t.offset.x, t.offset.y, 1);
  const glm::mat3 rotation(c, -s, 0, s, c, 0, 0, 0, 1);
  const glm::mat3 scale(t.scale.x, 0, 0, 0, t.scale.y, 0, 0, 0, 1);
  return translation * rotation * scale;
}

}  // namespace glskin::gpu
