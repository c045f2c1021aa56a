#include "demo/orientation_paths.hpp"

#include "math/quaternion.hpp"

#include <algorithm>

namespace glskin::demo {
namespace {

glm::vec3 degrees(float a, float b, float c) {
  return glm::radians(glm::vec3(a, b, c));
}

// Piecewise: s in [0, 1] → segment i of keys - 1 and the local t in [0, 1].
void segment(size_t keys, float s, size_t& i, float& t) {
  const float u = std::clamp(s, 0.0f, 1.0f) * static_cast<float>(keys - 1);
  i = std::min(static_cast<size_t>(u), keys - 2);
  t = u - static_cast<float>(i);
}

}  // namespace

const std::vector<glm::vec3>& rotation_keys() {
  static const std::vector<glm::vec3> kKeys = {degrees(0, 0, 0), degrees(80, 35, 20), degrees(40, -40, 120),
                                               degrees(150, 20, 200)};
  return kKeys;
}

const std::vector<glm::vec3>& gimbal_lock_keys() {
  // (phi + 180, 180 - theta, psi + 180) is the same rotation as (phi, theta, psi): the second key is
  // (50, 30, 0), a 50-degree turn about Z from the first, written on the far branch, so theta must
  // sweep from 30 to 150 degrees through the lock.
  static const std::vector<glm::vec3> kKeys = {degrees(0, 30, 0), degrees(230, 150, 180)};
  return kKeys;
}

std::vector<glm::quat> key_quaternions(const std::vector<glm::vec3>& keys) {
  std::vector<glm::quat> q;
  for (const glm::vec3& k : keys) q.push_back(math::euler_to_quat(k, kDemoEulerOrder));
  return q;
}

Orientation euler_interpolation(const std::vector<glm::vec3>& keys) {
  return [keys](float s) {
    size_t i;
    float t;
    segment(keys.size(), s, i, t);
    return math::euler_to_quat(keys[i] + t * (keys[i + 1] - keys[i]), kDemoEulerOrder);
  };
}

Orientation slerp_interpolation(const std::vector<glm::vec3>& keys) {
  return [q = key_quaternions(keys)](float s) {
    size_t i;
    float t;
    segment(q.size(), s, i, t);
    return math::slerp(q[i], q[i + 1], t);
  };
}

Orientation squad_interpolation(const std::vector<glm::vec3>& keys) {
  return [spline = math::SquadSpline(key_quaternions(keys))](float s) {
    return spline.evaluate(std::clamp(s, 0.0f, 1.0f) * static_cast<float>(spline.key_count() - 1));
  };
}

}  // namespace glskin::demo
