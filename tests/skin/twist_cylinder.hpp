// A cylinder along +X (radius 0.5, x in [0, 2]) on two joints: joint 0 holds it, joint 1 twists it
// about the X axis (its bone axis); weight of joint 1 = x / 2. Shared by the CPU and GPU DQS tests.
#pragma once

#include "scene/asset.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

namespace glskin::test {

constexpr int kTwistRings = 9;  // x = 0, 0.25, ..., 2: ring 4 is the middle (weights 0.5 / 0.5)
constexpr int kTwistSegments = 16;
constexpr float kTwistRadius = 0.5f;

inline scene::Primitive twist_cylinder() {
  scene::Primitive p;
  for (int ring = 0; ring < kTwistRings; ++ring) {
    const float x = 2.0f * static_cast<float>(ring) / (kTwistRings - 1);
    for (int s = 0; s < kTwistSegments; ++s) {
      const float a = 2.0f * 3.14159265f * static_cast<float>(s) / kTwistSegments;
      p.positions.emplace_back(x, kTwistRadius * std::cos(a), kTwistRadius * std::sin(a));
      p.normals.emplace_back(0.0f, std::cos(a), std::sin(a));
      p.joints0.emplace_back(0, 1, 0, 0);
      p.weights0.emplace_back(1.0f - x / 2.0f, x / 2.0f, 0.0f, 0.0f);
    }
  }
  for (int ring = 0; ring + 1 < kTwistRings; ++ring)
    for (int s = 0; s < kTwistSegments; ++s) {
      const uint32_t a = ring * kTwistSegments + s, b = ring * kTwistSegments + (s + 1) % kTwistSegments;
      p.indices.insert(p.indices.end(),
                       {a, b, a + kTwistSegments, b, b + kTwistSegments, a + kTwistSegments});
    }
  return p;
}

// Joint 0 at rest, joint 1 rotated `degrees` about X; the bind pose is the identity for both.
inline std::vector<glm::mat4> twist_palette(float degrees) {
  return {glm::mat4(1.0f), glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(1, 0, 0))};
}

// The largest distance from the X axis over the vertices of `ring`.
inline float ring_radius(const std::vector<glm::vec3>& positions, int ring, bool smallest = false) {
  float r = smallest ? 1e30f : 0.0f;
  for (int s = 0; s < kTwistSegments; ++s) {
    const glm::vec3& v = positions[static_cast<size_t>(ring * kTwistSegments + s)];
    const float d = std::sqrt(v.y * v.y + v.z * v.z);
    r = smallest ? std::min(r, d) : std::max(r, d);
  }
  return r;
}

}  // namespace glskin::test
