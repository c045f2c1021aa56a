// Local and world matrix arithmetic for the evaluator, written out for speed.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

namespace glskin::anim {

// T * R * S as one matrix without three mat4 products: the rotation's columns scaled by the scale,
// the translation in column 3. The rotation uses s = 2 / |q|², so a slightly non-unit quaternion
// still gives a pure rotation (the standard quaternion-to-matrix formula).
inline glm::mat4 compose_trs(const scene::Transform& t) {
  const glm::quat& q = t.rotation;
  const float n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  const float s = n > 0.0f ? 2.0f / n : 0.0f;
  const float xx = q.x * q.x * s, yy = q.y * q.y * s, zz = q.z * q.z * s;
  const float xy = q.x * q.y * s, xz = q.x * q.z * s, yz = q.y * q.z * s;
  const float wx = q.w * q.x * s, wy = q.w * q.y * s, wz = q.w * q.z * s;
  glm::mat4 m;
  m[0] = glm::vec4((1.0f - (yy + zz)) * t.scale.x, (xy + wz) * t.scale.x, (xz - wy) * t.scale.x, 0.0f);
  m[1] = glm::vec4((xy - wz) * t.scale.y, (1.0f - (xx + zz)) * t.scale.y, (yz + wx) * t.scale.y, 0.0f);
  m[2] = glm::vec4((xz + wy) * t.scale.z, (yz - wx) * t.scale.z, (1.0f - (xx + yy)) * t.scale.z, 0.0f);
  m[3] = glm::vec4(t.translation, 1.0f);
  return m;
}

// a × b for affine matrices (bottom row 0 0 0 1), as glTF node and inverse-bind matrices are
// (glTF 2.0, 5.25: a node matrix must be decomposable to TRS): 36 multiplies instead of 64.
inline glm::mat4 affine_mul(const glm::mat4& a, const glm::mat4& b) {
  const glm::vec3 a0(a[0]), a1(a[1]), a2(a[2]), a3(a[3]);
  glm::mat4 r;
  for (int c = 0; c < 3; ++c) r[c] = glm::vec4(a0 * b[c].x + a1 * b[c].y + a2 * b[c].z, 0.0f);
  r[3] = glm::vec4(a0 * b[3].x + a1 * b[3].y + a2 * b[3].z + a3, 1.0f);
  return r;
}

}  // namespace glskin::anim
