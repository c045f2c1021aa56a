// The rotation demo's keys and its three ways between them, as functions of the sequence parameter
// s in [0, 1] (key i at s = i / (keys - 1)). Keys are Euler angles (radians) in the lecture's order
// ZXY: R = Rz(phi) Rx(theta) Ry(psi).
#pragma once

#include "math/euler.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <functional>
#include <vector>

namespace glskin::demo {

inline constexpr math::EulerOrder kDemoEulerOrder = math::EulerOrder::kZXY;

using Orientation = std::function<glm::quat(float s)>;

// Four keys of the top row.
const std::vector<glm::vec3>& rotation_keys();
// Two keys whose linearly interpolated Euler angles pass through theta = 90 degrees (gimbal lock) at
// s = 0.5, while the two orientations are only 50 degrees apart.
const std::vector<glm::vec3>& gimbal_lock_keys();

// The Euler angles interpolated linearly key to key.
Orientation euler_interpolation(const std::vector<glm::vec3>& keys);
// Quaternion slerp key to key (the shorter arc).
Orientation slerp_interpolation(const std::vector<glm::vec3>& keys);
// Squad through all keys (C1 at the inner keys).
Orientation squad_interpolation(const std::vector<glm::vec3>& keys);

std::vector<glm::quat> key_quaternions(const std::vector<glm::vec3>& keys);

}  // namespace glskin::demo
