#include "math/hermite.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::math {
namespace {

int locate(std::size_t key_count, float u, float& local) {
  const int n = static_cast<int>(key_count) - 1;
  const float clamped = std::clamp(u, 0.0f, static_cast<float>(n));
  const int i = std::min(static_cast<int>(std::floor(clamped)), n - 1);
  local = clamped - static_cast<float>(i);
  return i;
}

// Neighbours with the mirrored ghost keys at both ends.
glm::vec3 previous_key(std::span<const glm::vec3> keys, std::size_t i) {
  return i > 0 ? keys[i - 1] : 2.0f * keys[0] - keys[1];
}
glm::vec3 next_key(std::span<const glm::vec3> keys, std::size_t i) {
  return i + 1 < keys.size() ? keys[i + 1] : 2.0f * keys[i] - keys[i - 1];
}

}  // namespace

glm::vec4 hermite_basis(float t) {
  const float t2 = t * t, t3 = t2 * t;
  return glm::vec4(2.0f * t3 - 3.0f * t2 + 1.0f, -2.0f * t3 + 3.0f * t2, t3 - 2.0f * t2 + t, t3 - t2);
}

glm::vec4 hermite_basis_derivative(float t) {
  const float t2 = t * t;
  return glm::vec4(6.0f * t2 - 6.0f * t, -6.0f * t2 + 6.0f * t, 3.0f * t2 - 4.0f * t + 1.0f,
                   3.0f * t2 - 2.0f * t);
}

glm::vec4 hermite_basis_second_derivative(float t) {
  return glm::vec4(12.0f * t - 6.0f, -12.0f * t + 6.0f, 6.0f * t - 4.0f, 6.0f * t - 2.0f);
}

glm::vec3 hermite_point(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& m0, const glm::vec3& m1,
                        float t) {
  const glm::vec4 h = hermite_basis(t);
  return h.x * p0 + h.y * p1 + h.z * m0 + h.w * m1;
}

glm::vec3 hermite_tangent(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& m0, const glm::vec3& m1,
                          float t) {
  const glm::vec4 h = hermite_basis_derivative(t);
  return h.x * p0 + h.y * p1 + h.z * m0 + h.w * m1;
}

std::vector<glm::vec3> catmull_rom_tangents(std::span<const glm::vec3> keys) {
  std::vector<glm::vec3> m(keys.size(), glm::vec3(0.0f));
  if (keys.size() < 2) return m;
  for (std::size_t i = 0; i < keys.size(); ++i) m[i] = 0.5f * (next_key(keys, i) - previous_key(keys, i));
  return m;
}

std::vector<KeyTangents> kochanek_bartels_tangents(std::span<const glm::vec3> keys, const Tcb& tcb) {
  std::vector<KeyTangents> m(keys.size());
  if (keys.size() < 2) return m;
  const float t = tcb.tension, c = tcb.continuity, b = tcb.bias;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const glm::vec3 before = keys[i] - previous_key(keys, i);
    const glm::vec3 after = next_key(keys, i) - keys[i];
    m[i].outgoing = 0.5f * (1 - t) * (1 + b) * (1 + c) * before + 0.5f * (1 - t) * (1 - b) * (1 - c) * after;
    m[i].incoming = 0.5f * (1 - t) * (1 + b) * (1 - c) * before + 0.5f * (1 - t) * (1 - b) * (1 + c) * after;
  }
  return m;
}

glm::vec3 hermite_spline_position(std::span<const glm::vec3> keys, std::span<const KeyTangents> tangents,
                                  float u) {
  if (keys.size() == 1) return keys[0];
  float t = 0.0f;
  const int i = locate(keys.size(), u, t);
  return hermite_point(keys[i], keys[i + 1], tangents[i].outgoing, tangents[i + 1].incoming, t);
}

glm::vec3 hermite_spline_derivative(std::span<const glm::vec3> keys, std::span<const KeyTangents> tangents,
                                    float u) {
  if (keys.size() == 1) return glm::vec3(0.0f);
  float t = 0.0f;
  const int i = locate(keys.size(), u, t);
  return hermite_tangent(keys[i], keys[i + 1], tangents[i].outgoing, tangents[i + 1].incoming, t);
}

Curve hermite_spline_curve(std::span<const glm::vec3> keys, std::span<const KeyTangents> tangents) {
  std::vector<glm::vec3> k(keys.begin(), keys.end());
  std::vector<KeyTangents> m(tangents.begin(), tangents.end());
  return Curve{[k, m](float u) { return hermite_spline_position(k, m, u); },
               [k, m](float u) { return hermite_spline_derivative(k, m, u); },
               [k, m](float u) {
                 float t = 0.0f;
                 const int i = locate(k.size(), u, t);
                 const glm::vec4 h = hermite_basis_second_derivative(t);
                 return h.x * k[i] + h.y * k[i + 1] + h.z * m[i].outgoing + h.w * m[i + 1].incoming;
               },
               0.0f, static_cast<float>(k.size()) - 1.0f};
}

std::vector<KeyTangents> symmetric_tangents(std::span<const glm::vec3> tangents) {
  std::vector<KeyTangents> m;
  for (const auto& t : tangents) m.push_back({t, t});
  return m;
}

}  // namespace glskin::math
