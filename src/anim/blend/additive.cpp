#include "anim/blend/additive.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim {

void make_additive_delta(std::span<const scene::Transform> pose, std::span<const scene::Transform> reference,
                         std::span<scene::Transform> delta) {
  const size_t n = std::min({pose.size(), reference.size(), delta.size()});
  for (size_t j = 0; j < n; ++j) {
    const scene::Transform& p = pose[j];
    const scene::Transform& r = reference[j];
    scene::Transform& d = delta[j];
    d.translation = p.translation - r.translation;
    // q_ref⁻¹ = conjugate / |q_ref|²; the sampler hands out unit quaternions, so the conjugate.
    d.rotation = glm::conjugate(r.rotation) * p.rotation;
    for (int c = 0; c < 3; ++c) d.scale[c] = r.scale[c] != 0.0f ? p.scale[c] / r.scale[c] : 1.0f;
  }
}

void add_layer(std::span<scene::Transform> base, std::span<const scene::Transform> delta, float weight,
               std::span<const float> mask) {
  const size_t n = std::min(base.size(), delta.size());
  for (size_t j = 0; j < n; ++j) {
    float w = weight;
    if (!mask.empty()) w *= j < mask.size() ? mask[j] : 0.0f;
    if (w == 0.0f || !std::isfinite(w)) continue;
    const scene::Transform& d = delta[j];
    scene::Transform& b = base[j];
    b.translation += w * d.translation;
    b.scale *= glm::vec3(1.0f) + w * (d.scale - glm::vec3(1.0f));
    glm::quat dq = d.rotation;
    if (dq.w < 0.0f) dq = -dq;
    glm::quat q = glm::quat(1.0f - w + w * dq.w, w * dq.x, w * dq.y, w * dq.z);
    const float n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (!(n2 > 0.0f)) continue;
    q *= 1.0f / std::sqrt(n2);
    b.rotation = b.rotation * q;
  }
}

}  // namespace glskin::anim
