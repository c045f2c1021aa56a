#include "skin/morph.hpp"

#include <algorithm>
#include <cstddef>

namespace glskin::skin {

void morph_primitive(const scene::Primitive& prim, const std::vector<float>& morph_weights,
                     std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals) {
  const size_t count = prim.positions.size();
  const bool with_normals = normals != nullptr && prim.normals.size() == count;
  positions.assign(prim.positions.begin(), prim.positions.end());
  if (normals != nullptr) {
    if (with_normals)
      normals->assign(prim.normals.begin(), prim.normals.end());
    else
      normals->clear();
  }
  const size_t morphs = std::min(prim.targets.size(), morph_weights.size());
  for (size_t t = 0; t < morphs; ++t) {  // target-major: each target's arrays are read in order
    const float w = morph_weights[t];
    if (w == 0.0f) continue;
    const scene::MorphTarget& target = prim.targets[t];
    if (target.positions.size() == count)
      for (size_t v = 0; v < count; ++v) positions[v] += w * target.positions[v];
    if (with_normals && target.normals.size() == count)
      for (size_t v = 0; v < count; ++v) (*normals)[v] += w * target.normals[v];
  }
  if (with_normals)
    for (glm::vec3& n : *normals) {
      const float len = glm::length(n);
      if (len > 0.0f) n /= len;
    }
}

SkinSource skin_source(const scene::Primitive& prim, const std::vector<float>& morph_weights,
                       bool with_normals) {
  const size_t morphs = std::min(prim.targets.size(), morph_weights.size());
  if (std::all_of(morph_weights.begin(), morph_weights.begin() + static_cast<std::ptrdiff_t>(morphs),
                  [](float w) { return w == 0.0f; }))
    return {prim.positions.data(), prim.normals.data()};
  thread_local std::vector<glm::vec3> positions, normals;
  morph_primitive(prim, morph_weights, positions, with_normals ? &normals : nullptr);
  return {positions.data(), normals.data()};
}

}  // namespace glskin::skin
