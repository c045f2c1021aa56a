#include "anim/blend/blend.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim {

namespace {

float dot4(const glm::quat& a, const glm::quat& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

glm::quat normalized(const glm::quat& q, const glm::quat& fallback) {
  const float n2 = dot4(q, q);
  if (!(n2 > 0.0f) || !std::isfinite(n2)) return fallback;
  const float inv = 1.0f / std::sqrt(n2);
  return glm::quat(q.w * inv, q.x * inv, q.y * inv, q.z * inv);
}

}  // namespace

void blend_poses(std::span<const BlendLayer> layers, std::span<scene::Transform> out, float threshold) {
  const size_t joints = out.size();
  for (size_t j = 0; j < joints; ++j) {
    glm::vec3 t(0.0f), s(0.0f);
    glm::quat q(0.0f, 0.0f, 0.0f, 0.0f);
    float total = 0.0f;
    int count = 0;
    const scene::Transform* only = nullptr;
    for (const BlendLayer& layer : layers) {
      if (j >= layer.pose.size()) continue;
      float w = layer.weight;
      if (!layer.joint_weights.empty()) w *= j < layer.joint_weights.size() ? layer.joint_weights[j] : 0.0f;
      if (!(w > threshold)) continue;
      const scene::Transform& x = layer.pose[j];
      t += w * x.translation;
      s += w * x.scale;
      // Hemisphere correction against the running sum (ozz-animation, BlendingJob).
      const float sign = dot4(q, x.rotation) < 0.0f ? -w : w;
      q = glm::quat(q.w + sign * x.rotation.w, q.x + sign * x.rotation.x, q.y + sign * x.rotation.y,
                    q.z + sign * x.rotation.z);
      total += w;
      if (++count == 1) only = &x;
    }
    if (count == 0) continue;
    if (count == 1) {
      out[j] = *only;
      continue;
    }
    const float inv = 1.0f / total;
    out[j].translation = t * inv;
    out[j].scale = s * inv;
    out[j].rotation = normalized(q, only->rotation);
  }
}

void blend_over(std::span<scene::Transform> base, std::span<const scene::Transform> layer, float weight,
                std::span<const float> mask) {
  const size_t joints = std::min(base.size(), layer.size());
  for (size_t j = 0; j < joints; ++j) {
    float w = weight;
    if (!mask.empty()) w *= j < mask.size() ? mask[j] : 0.0f;
    if (!(w > 0.0f)) continue;
    if (w >= 1.0f) {
      base[j] = layer[j];
      continue;
    }
    scene::Transform& b = base[j];
    const scene::Transform& l = layer[j];
    b.translation += w * (l.translation - b.translation);
    b.scale += w * (l.scale - b.scale);
    const float sign = dot4(b.rotation, l.rotation) < 0.0f ? -w : w;
    const float keep = 1.0f - w;
    const glm::quat q(keep * b.rotation.w + sign * l.rotation.w, keep * b.rotation.x + sign * l.rotation.x,
                      keep * b.rotation.y + sign * l.rotation.y, keep * b.rotation.z + sign * l.rotation.z);
    b.rotation = normalized(q, b.rotation);
  }
}

}  // namespace glskin::anim
