#include "skin/lbs.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::skin {

namespace {

// Adds w · m to the blended matrix's top three rows (palettes are affine, the bottom row stays 0 0 0 w).
inline void accumulate(glm::mat4& sum, const glm::mat4& m, float w) {
  for (int c = 0; c < 4; ++c) sum[c] += w * m[c];
}

void add_influences(glm::mat4& sum, const glm::u16vec4& joints, const glm::vec4& weights,
                    const std::vector<glm::mat4>& palette) {
  for (int i = 0; i < 4; ++i)
    if (weights[i] != 0.0f && joints[i] < palette.size()) accumulate(sum, palette[joints[i]], weights[i]);
}

// The inverse-transpose of m's upper 3×3 up to a positive factor: the cofactor matrix (columns
// c1×c2, c2×c0, c0×c1 equal det · M⁻ᵀ), sign-corrected by det so mirrored joints keep normals outward.
inline glm::vec3 transform_normal(const glm::mat4& m, const glm::vec3& n) {
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const glm::vec3 x = glm::cross(c1, c2), y = glm::cross(c2, c0), z = glm::cross(c0, c1);
  const float det = glm::dot(c0, x);
  glm::vec3 r = x * n.x + y * n.y + z * n.z;
  if (det < 0.0f) r = -r;
  const float len = glm::length(r);
  return len > 0.0f ? r / len : r;
}

}  // namespace

void skin_primitive(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                    const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>* normals) {
  const size_t count = prim.positions.size();
  const bool with_normals = normals != nullptr && prim.normals.size() == count;
  positions.resize(count);
  if (normals != nullptr) normals->resize(with_normals ? count : 0);

  const bool skinned = prim.joints0.size() == count && prim.weights0.size() == count;
  const bool eight = skinned && prim.joints1.size() == count && prim.weights1.size() == count;
  const size_t morphs = std::min(prim.targets.size(), morph_weights.size());

  for (size_t v = 0; v < count; ++v) {
    glm::vec3 p = prim.positions[v];
    glm::vec3 n = with_normals ? prim.normals[v] : glm::vec3(0.0f);
    for (size_t t = 0; t < morphs; ++t) {
      const float w = morph_weights[t];
      if (w == 0.0f) continue;
      const scene::MorphTarget& target = prim.targets[t];
      if (target.positions.size() == count) p += w * target.positions[v];
      if (with_normals && target.normals.size() == count) n += w * target.normals[v];
    }

    if (!skinned) {
      positions[v] = p;
      if (with_normals) {
        const float len = glm::length(n);
        (*normals)[v] = len > 0.0f ? n / len : n;
      }
      continue;
    }

    glm::mat4 m(0.0f);
    add_influences(m, prim.joints0[v], prim.weights0[v], palette);
    if (eight) add_influences(m, prim.joints1[v], prim.weights1[v], palette);
    positions[v] = glm::vec3(m[0]) * p.x + glm::vec3(m[1]) * p.y + glm::vec3(m[2]) * p.z + glm::vec3(m[3]);
    if (with_normals) (*normals)[v] = transform_normal(m, n);
  }
}

}  // namespace glskin::skin
