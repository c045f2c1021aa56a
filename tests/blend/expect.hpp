// Comparisons shared by the blend tests.
#pragma once

#include "scene/asset.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <vector>

namespace blend_test {

inline void expect_vec(const glm::vec3& got, const glm::vec3& want, float eps = 1e-5f) {
  EXPECT_NEAR(got.x, want.x, eps);
  EXPECT_NEAR(got.y, want.y, eps);
  EXPECT_NEAR(got.z, want.z, eps);
}

// The angle between two rotations (q and -q compare equal), from the chord on the unit sphere,
// which unlike acos(q·r) stays accurate for small angles: |q - s·r| = 2 sin(φ/2), angle = 2φ.
inline float rotation_distance(const glm::quat& a, const glm::quat& b) {
  const glm::quat qa = glm::normalize(a);
  glm::quat qb = glm::normalize(b);
  if (glm::dot(qa, qb) < 0.0f) qb = -qb;
  const glm::quat d(qa.w - qb.w, qa.x - qb.x, qa.y - qb.y, qa.z - qb.z);
  const float chord = std::sqrt(d.w * d.w + d.x * d.x + d.y * d.y + d.z * d.z);
  return 4.0f * std::asin(std::fmin(chord / 2.0f, 1.0f));
}

inline void expect_rotation(const glm::quat& got, const glm::quat& want, float eps = 1e-3f) {
  EXPECT_LT(rotation_distance(got, want), eps)
      << "got (" << got.w << ", " << got.x << ", " << got.y << ", " << got.z << ") want (" << want.w << ", "
      << want.x << ", " << want.y << ", " << want.z << ")";
}

inline void expect_matrix(const glm::mat4& got, const glm::mat4& want, float eps = 2e-6f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], eps) << "column " << c << " row " << r;
}

inline void expect_same(const glskin::scene::Transform& a, const glskin::scene::Transform& b) {
  EXPECT_EQ(a.translation, b.translation);
  EXPECT_EQ(a.rotation, b.rotation);
  EXPECT_EQ(a.scale, b.scale);
}

inline void expect_near(const glskin::scene::Transform& a, const glskin::scene::Transform& b,
                        float eps = 1e-5f) {
  expect_vec(a.translation, b.translation, eps);
  expect_rotation(a.rotation, b.rotation, 10 * eps);
  expect_vec(a.scale, b.scale, eps);
}

// The largest translation difference and rotation angle between two poses.
inline float pose_distance(const std::vector<glskin::scene::Transform>& a,
                           const std::vector<glskin::scene::Transform>& b) {
  float d = 0.0f;
  for (size_t j = 0; j < a.size() && j < b.size(); ++j) {
    d = std::fmax(d, glm::length(a[j].translation - b[j].translation));
    d = std::fmax(d, rotation_distance(a[j].rotation, b[j].rotation));
    d = std::fmax(d, glm::length(a[j].scale - b[j].scale));
  }
  return d;
}

}  // namespace blend_test
